"""The explorer app (``make explore``): served on loopback by Voila, driven in Chromium."""

import html
import re
import signal
import socket
import time
import urllib.request

import ipywidgets as W
import numpy as np
import pytest

from conftest import SCREENSHOTS, alive, external_urls
from tyrewave.__main__ import is_loopback, main
from tyrewave.widgets import EXPLORERS


def test_refuses_a_non_loopback_address(capsys):
    assert main(["explore", "--host", "0.0.0.0"]) == 2
    assert "only a loopback address" in capsys.readouterr().err
    assert not is_loopback("192.168.1.2") and is_loopback("127.0.0.1") and is_loopback("::1")


@pytest.mark.parametrize("port", ["0", "65536", "-1"])
def test_refuses_a_port_out_of_range(capsys, port):
    assert main(["explore", "--port", port, "--no-browser"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "port must be in 1..65535" in err


def test_refuses_a_port_in_use(capsys):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        assert main(["explore", "--port", str(s.getsockname()[1]), "--no-browser"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Address already in use" in err


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT], ids=lambda s: s.name)
def test_a_stop_signal_stops_the_app_and_its_kernels(explorer_app, sig):
    """A page rendered (a kernel runs), then the signal: within 15 s no process of the app and no port remain."""
    urllib.request.urlopen(explorer_app.url + "/voila/render/hub.ipynb", timeout=60).read()
    tree = explorer_app.record()
    assert any("ipykernel" in " ".join(p.cmdline()) for p in tree)
    start = time.monotonic()
    explorer_app.proc.send_signal(sig)
    while time.monotonic() - start < 15 and (explorer_app.proc.poll() is None or alive(tree)
                                             or explorer_app.port_open()):
        time.sleep(0.05)
    assert explorer_app.proc.poll() == 0
    assert not alive(tree)
    assert not explorer_app.port_open()


def test_the_directory_listing_names_no_external_url(app):
    page = urllib.request.urlopen(app + "/", timeout=30).read().decode()
    assert "voila-tree-main" in page and not external_urls(page)


def _open(browser, url):
    ctx = browser.new_context(viewport={"width": 1100, "height": 1400})
    pg = ctx.new_page()
    outside, errors = [], []
    pg.route(lambda u: not u.startswith(("blob:", "data:")),
             lambda r: r.continue_() if r.request.url.startswith("http://127.0.0.1")
             else (outside.append(r.request.url), r.abort()))
    pg.on("pageerror", lambda e: errors.append(str(e)))
    page_html = pg.goto(url, wait_until="load", timeout=60000).text()
    assert not external_urls(page_html), "the page names an external address"
    return ctx, pg, outside, errors


def test_landing_page_lists_every_explorer(browser, app):
    ctx, pg, outside, errors = _open(browser, app + "/voila/render/index.ipynb")
    pg.wait_for_selector("text=tyrewave explorers", timeout=60000)
    links = pg.eval_on_selector_all("a", "els => els.map(e => e.getAttribute('href'))")
    for name in EXPLORERS:
        assert f"{name}.ipynb" in links
    ctx.close()
    assert not outside, "requests left the machine"
    assert not errors


@pytest.mark.parametrize("name", list(EXPLORERS))
def test_each_explorer_renders_with_labelled_controls(browser, app, name):
    ctx, pg, outside, errors = _open(browser, app + f"/voila/render/{name}.ipynb")
    pg.wait_for_selector(".widget-slider", timeout=60000)
    pg.wait_for_function("() => [...document.images].some(i => i.naturalWidth > 300)", timeout=60000)
    labels = pg.eval_on_selector_all(".widget-slider .widget-label", "els => els.map(e => e.textContent.trim())")
    assert labels and all(labels)
    assert pg.locator("text=Download the curves").count() == 1
    assert pg.locator(".jp-OutputArea-output pre:has-text('Traceback')").count() == 0
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(SCREENSHOTS / f"app_{name}.png"), full_page=True)
    ctx.close()
    assert not outside, "requests left the machine"
    assert not errors


def _text(status_html):
    """What a browser shows of a status line: tags dropped, entities resolved."""
    return html.unescape(re.sub(r"<[^>]+>", "", status_html))


@pytest.mark.parametrize("name", list(EXPLORERS))
def test_every_explorer_recomputes_what_the_package_computes(browser, app, name):
    """Two key presses on the first slider; the page must show the package's status line for that value."""
    ex = EXPLORERS[name][2]()
    first = next(c for c in ex.controls.values() if isinstance(c, (W.FloatSlider, W.IntSlider)))
    first.value = first.value + 2 * first.step
    expected = _text(ex.status.value)[:60]
    ctx, pg, outside, errors = _open(browser, app + f"/voila/render/{name}.ipynb")
    pg.wait_for_selector(".widget-slider", timeout=60000)
    pg.wait_for_function("() => [...document.images].some(i => i.naturalWidth > 300)", timeout=60000)
    before = pg.eval_on_selector_all("img", "els => els.map(e => e.src).join()")
    handle = pg.locator(".widget-slider").first.locator(".noUi-handle")
    handle.focus()
    handle.press("ArrowRight")
    handle.press("ArrowRight")
    pg.wait_for_function("t => document.body.innerText.replace(/\\s+/g, ' ').includes(t)",
                         arg=re.sub(r"\s+", " ", expected), timeout=30000)
    # the figure is redrawn too (its message may arrive after the status line's)
    pg.wait_for_function("b => [...document.images].map(e => e.src).join() !== b", arg=before, timeout=30000)
    pg.screenshot(path=str(SCREENSHOTS / f"app_{name}_moved.png"), full_page=True)
    ctx.close()
    assert not outside, "requests left the machine"
    assert not errors


def test_a_bad_value_typed_in_the_app_shows_a_message(browser, app):
    ctx, pg, outside, errors = _open(browser, app + "/voila/render/experiment.ipynb")
    pg.wait_for_selector(".widget-text input", timeout=60000)
    box = pg.locator(".widget-text input").first
    box.fill("fast")
    box.press("Enter")
    pg.wait_for_selector("text=Not drawn", timeout=30000)
    assert pg.locator("text=Traceback").count() == 0
    ctx.close()
    assert not outside, "requests left the machine"
    assert not errors


def test_the_ring_explorers_hub_mass_moves_the_wheel_hop_and_order_one(browser, app):
    """The second slider, the hub mass (a log slider, stepped in its exponent): five key presses, and the page must
    show the whole status line the package gives for that mass: the wheel hop and order 1 (tyre against hub) move."""
    ex = EXPLORERS["ring"][2]()
    before = _text(ex.status.value)
    hub = ex.controls["hub_mass"]
    hub.value = hub.base ** (np.log10(hub.value) + 5 * hub.step)
    expected = _text(ex.status.value)
    assert expected != before
    ctx, pg, outside, errors = _open(browser, app + "/voila/render/ring.ipynb")
    pg.wait_for_selector(".widget-slider", timeout=60000)
    pg.wait_for_function("() => [...document.images].some(i => i.naturalWidth > 300)", timeout=60000)
    handle = pg.locator(".widget-slider").nth(1).locator(".noUi-handle")
    handle.focus()
    for _ in range(5):
        handle.press("ArrowRight")
    pg.wait_for_function("t => document.body.innerText.replace(/\\s+/g, ' ').includes(t)",
                         arg=re.sub(r"\s+", " ", expected), timeout=30000)
    ctx.close()
    assert not outside, "requests left the machine"
    assert not errors
