"""Fixtures for the browser tests: the built book on a loopback HTTP server, the explorer
app (``tyrewave explore``) and Debian's Chromium via Playwright.

The book must have been built (``make book``) into ``_build/html``; ``make test``
builds it first. Without Chromium the browser tests are skipped with the
command to install it, except under ``CI=true``, where they fail.
test_leftovers.py runs last: it checks that the run left no process behind.
"""

import functools
import http.server
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import psutil
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
#: Any absolute or protocol-relative address. Namespace names are names, not requests: the
#: W3C's, and the Creative Commons and Dublin Core ones of SVG metadata (Voila's spinner).
EXTERNAL = re.compile(r"""(?:https?:)?//[\w.-]+\.[a-z]{2,}[^"'\s)<>]*""")
NAMESPACES = ("http://www.w3.org/", "https://www.w3.org/", "http://creativecommons.org/ns#", "http://purl.org/dc/")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"]


def toc_pages():
    """Every page of _toc.yml, as paths relative to the HTML root."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]
    for part in toc["parts"]:
        pages += [c["file"] for c in part["chapters"]]
    return [p + ".html" for p in pages]


def external_urls(text):
    """The external addresses ``text`` names (namespace names left out)."""
    return [h for h in EXTERNAL.findall(text) if not h.startswith(NAMESPACES)]


def pytest_collection_modifyitems(items):
    """test_leftovers.py last, whatever else runs (a stable sort keeps the order of the rest)."""
    items.sort(key=lambda item: item.path.name == "test_leftovers.py")


@pytest.fixture(scope="session")
def html_root():
    if not (HTML / "index.html").exists():
        pytest.fail(f"no built book in {HTML}: run `make book` first (make test does)")
    return HTML


@pytest.fixture(scope="session")
def server(html_root):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(html_root))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        message = ("Chromium is needed for the browser tests: install Debian's package with "
                   "`sudo apt-get install chromium` (never `playwright install`)")
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


def alive(procs):
    """Those of ``procs`` still running (a zombie has exited and holds nothing)."""
    out = []
    for p in procs:
        try:
            if p.is_running() and p.status() != psutil.STATUS_ZOMBIE:
                out.append(p)
        except psutil.NoSuchProcess:
            pass
    return out


class ExplorerApp:
    """``python -m tyrewave explore`` on a free loopback port, and every process of its tree seen."""

    def __init__(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc = subprocess.Popen([sys.executable, "-m", "tyrewave", "explore", "--port", str(self.port),
                                      "--no-browser"], cwd=ROOT, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        self.tree = {self.proc.pid: psutil.Process(self.proc.pid)}

    def record(self):
        """Add the processes now below any recorded one (kernels come and go) and return them all."""
        for p in alive(list(self.tree.values())):
            try:
                for c in p.children(recursive=True):
                    self.tree.setdefault(c.pid, c)
            except psutil.NoSuchProcess:
                pass
        return list(self.tree.values())

    def wait_until_serving(self, timeout=60):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and self.proc.poll() is None:
            try:
                urllib.request.urlopen(self.url + "/", timeout=2)
                return
            except OSError:
                time.sleep(0.2)
        pytest.fail("the explorer app did not start")

    def port_open(self):
        try:
            socket.create_connection(("127.0.0.1", self.port), timeout=1).close()
            return True
        except OSError:
            return False

    def kill(self):
        """Kill every recorded process still running: nothing is left even when a test failed."""
        self.record()
        procs = alive(self.tree.values())
        for p in procs:
            try:
                p.kill()
            except psutil.NoSuchProcess:
                pass
        psutil.wait_procs(procs, timeout=10)
        self.proc.wait(timeout=10)


@pytest.fixture
def explorer_app():
    """A fresh explorer app, serving; its whole recorded tree is killed at the end."""
    app = ExplorerApp()
    try:
        app.wait_until_serving()
        yield app
    finally:
        app.kill()


@pytest.fixture(scope="module")
def app():
    """The explorer app's URL for a module's tests; stopped by SIGTERM, as a service manager does."""
    a = ExplorerApp()
    try:
        a.wait_until_serving()
        yield a.url
        a.record()
        a.proc.terminate()
        a.proc.wait(timeout=20)
    finally:
        a.kill()
