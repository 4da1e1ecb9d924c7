"""The run leaves nothing behind (conftest.py makes this module run last)."""

import os
import time

import psutil
import pytest

from conftest import ROOT


def _since():
    """When the outermost ``make`` above this process started, else when this process did."""
    me = psutil.Process()
    makes = [p.create_time() for p in me.parents() if p.name() in ("make", "gmake")]
    return min(makes, default=me.create_time())


def _refers_to_repo(p):
    """Its executable or a word of its command line is a path in this repository.

    An absolute path names the repository; a relative word counts when it is an existing
    path inside the repository as read from the process's working directory.
    """
    root = str(ROOT) + os.sep
    cwd = p.cwd()
    for word in [p.exe(), *p.cmdline()]:
        if root in word + os.sep:
            return True
        path = os.path.normpath(os.path.join(cwd, word))
        if not os.path.isabs(word) and (path + os.sep).startswith(root) and os.path.exists(path):
            return True
    return False


def _leftovers(since):
    me = psutil.Process()
    ours = {me.pid} | {p.pid for p in me.parents()} | {p.pid for p in me.children(recursive=True)}
    found = []
    for p in psutil.process_iter():
        try:
            if p.pid not in ours and p.create_time() >= since and _refers_to_repo(p):
                found.append(f"{p.pid} {' '.join(p.cmdline())[:200]}")
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass  # gone, a zombie, or another user's
    return found


def test_no_process_of_the_run_is_left_running():
    """No process of this run outlives it: none started since the enclosing ``make`` began (or,
    without make, since this pytest process began) whose executable or command line refers to this
    repository (its .venv or its path) is still running, apart from this process, its ancestors
    (make, the shell) and its descendants (the Playwright driver and Chromium, which end with the
    session). Zombies, processes of other users, and other checkouts do not count. Stragglers
    get 10 s to finish stopping. Under xdist the other workers would count, so it is skipped.
    """
    if "PYTEST_XDIST_WORKER" in os.environ:
        pytest.skip("run without xdist (make test-html): the other workers are not ancestors")
    since = _since()
    deadline = time.monotonic() + 10
    while (found := _leftovers(since)) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not found, "processes left behind:\n" + "\n".join(found)
