"""Command line: ``python -m tyrewave figure ID --png F --csv F``, ``figures --out DIR``, ``figures --list``,
``claims [--json] [--chapter C]`` and ``explore``."""

import argparse
import errno
import ipaddress
import json
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

from . import claims as _claims
from . import figures as _figures

#: The signals on which ``explore`` stops Voila and its kernels, then exits.
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


def _write(fig_id, png=None, csv=None, dpi=100):
    spec = _figures.figure(fig_id)
    if png:
        _figures.save(spec, png, dpi=dpi)
    if csv:
        _figures.write_csv(spec, csv)


def main(argv=None):
    """The command line: ``figure``, ``figures``, ``claims`` and ``explore`` (``--help`` lists the options).

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name; ``sys.argv[1:]`` by default.

    Returns
    -------
    int
        The exit status: 0 on success (argparse exits with 2 on a bad command line).
    """
    parser = argparse.ArgumentParser(prog="python -m tyrewave", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    one = sub.add_parser("figure", help="write one reproduced figure")
    one.add_argument("id", choices=list(_figures.REGISTRY), metavar="ID",
                     help="figure id, e.g. P1-4; `figures --list` lists them")
    one.add_argument("--png", help="image file to write (PNG; .svg or .pdf by its name)")
    one.add_argument("--csv", help="CSV file of the plotted curves (not for a drawing)")
    one.add_argument("--dpi", type=int, default=100)
    every = sub.add_parser("figures", help="write every figure (PNG, and CSV of its curves)")
    every.add_argument("--out", help="directory")
    every.add_argument("--list", action="store_true", help="list the figure ids, chapters and kinds")
    every.add_argument("--dpi", type=int, default=100)
    led = sub.add_parser("claims", help="print the claims ledger")
    led.add_argument("--json", action="store_true", help="machine-readable output")
    led.add_argument("--chapter", help="only this chapter's claims")
    app = sub.add_parser("explore", help="serve the explorer app (Voila) on this machine only")
    app.add_argument("--host", default="127.0.0.1", help="a loopback address (127.0.0.1, ::1 or localhost)")
    app.add_argument("--port", type=int, default=8866)
    app.add_argument("--no-browser", action="store_true")
    args = parser.parse_args(argv)

    if args.command == "explore":
        return explore(args.host, args.port, open_browser=not args.no_browser)

    if args.command == "figure":
        if not (args.png or args.csv):
            parser.error("figure: give --png and/or --csv")
        if args.csv and not _figures.REGISTRY[args.id].exportable:
            parser.error(f"figure: {args.id} is a drawing, it has no curves to write as CSV")
        _write(args.id, args.png, args.csv, args.dpi)
    elif args.command == "figures":
        if args.list:
            for fig_id, entry in _figures.REGISTRY.items():
                print(f"{fig_id:18s} {entry.chapter:20s} {'curves' if entry.exportable else 'drawing'}")
            return 0
        if not args.out:
            parser.error("figures: give --out DIR (or --list)")
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        for fig_id, entry in _figures.REGISTRY.items():
            _write(fig_id, out / f"{fig_id}.png", out / f"{fig_id}.csv" if entry.exportable else None, args.dpi)
            print(out / f"{fig_id}.png")
    else:
        verdicts = _claims.ledger(args.chapter)
        if args.json:
            json.dump([v.as_dict() for v in verdicts], sys.stdout, indent=1)
            print()
        else:
            for v in verdicts:
                c = v.claim
                mark = "agrees   " if v.agrees else "DISAGREES"
                print(f"{mark} {c.id:34s} paper {_claims.format_value(c.paper_value):>12s} "
                      f"model {v.model_value:10.4g} {c.unit:5s} {v.deviation}")
            n = sum(v.agrees for v in verdicts)
            print(f"{n} of {len(verdicts)} claims agree")
    return 0


def is_loopback(host):
    """Whether a host name or address is this machine only.

    Parameters
    ----------
    host : str
        A host name or an IPv4 or IPv6 address.

    Returns
    -------
    bool
        True for 'localhost' and for addresses in 127.0.0.0/8 or ::1.
    """
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class _Stop(Exception):
    """A stop signal (SIGINT, SIGTERM or SIGHUP) reached ``tyrewave explore``."""


def _raise_stop(signum, frame):
    raise _Stop(signum)


def _port_error(host, port):
    """Why Voila could not listen on ``host:port``, or None: the port is bound here as Tornado binds it."""
    for family, kind, proto, _, addr in socket.getaddrinfo(host, port, type=socket.SOCK_STREAM):
        with socket.socket(family, kind, proto) as s:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            try:
                s.bind(addr)
            except OSError as e:  # like Tornado, 'localhost' may go without ::1
                if not (e.errno == errno.EADDRNOTAVAIL and host == "localhost" and addr[0] == "::1"):
                    return e.strerror or str(e)
    return None


def _stop_tree(pid, grace=8.0, term=3.0):
    """Stop Voila (``pid``, leading its own session) and every process it started, within 15 s.

    On SIGTERM Voila stops serving and shuts its kernels down. The kernels lead sessions
    of their own, so the tree is snapshot first; whatever of it outlives ``grace`` seconds
    is terminated, and killed if still there ``term`` seconds later.
    """
    import psutil

    try:
        root = psutil.Process(pid)
        tree = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return
    try:
        os.killpg(pid, signal.SIGTERM)
    except ProcessLookupError:
        pass
    _, alive = psutil.wait_procs(tree, timeout=grace)
    for end, wait in ((psutil.Process.terminate, term), (psutil.Process.kill, 2.0)):
        for p in alive:
            try:
                end(p)
            except psutil.NoSuchProcess:
                pass
        _, alive = psutil.wait_procs(alive, timeout=wait)


def explore(host="127.0.0.1", port=8866, *, open_browser=True):
    """Serve the explorers of ``app/`` with Voila on a loopback address.

    Ctrl-C, SIGTERM and SIGHUP stop Voila and its kernels, then the command exits.

    Parameters
    ----------
    host : str, optional
        A loopback address (127.0.0.1, ::1 or localhost); any other is refused.
    port : int, optional
        The TCP port, in 1..65535.
    open_browser : bool, optional
        Open the app in the default browser.

    Returns
    -------
    int
        The exit status: Voila's, 0 after a stop signal, 2 for a refused host or port.
    """
    if not is_loopback(host):
        print(f"tyrewave explore: refusing to serve on {host!r}: only a loopback address "
              "(127.0.0.1, ::1, localhost) is allowed", file=sys.stderr)
        return 2
    if not 0 < port < 65536:
        print(f"tyrewave explore: port must be in 1..65535, got {port}", file=sys.stderr)
        return 2
    error = _port_error(host, port)
    if error:
        print(f"tyrewave explore: cannot serve on {host} port {port}: {error}", file=sys.stderr)
        return 2
    app = Path(__file__).resolve().parent.parent / "app"
    cmd = [sys.executable, "-m", "voila", str(app), f"--Voila.ip={host}", f"--port={port}",
           "--Voila.port_retries=0", "--Voila.root_dir=" + str(app), "--template=tyrewave",
           "--VoilaConfiguration.show_tracebacks=False"]
    if not open_browser:
        cmd.append("--no-browser")
    # the template of app/.jupyter/voila/templates/tyrewave: Voila's lab template without CDN links
    env = dict(os.environ, JUPYTER_PATH=os.pathsep.join(
        filter(None, [str(app / ".jupyter"), os.environ.get("JUPYTER_PATH")])))
    print(f"tyrewave explorers at http://{host}:{port}/voila/render/index.ipynb (Ctrl-C stops)")
    previous = {sig: signal.signal(sig, _raise_stop) for sig in STOP_SIGNALS}
    proc = None
    try:
        proc = subprocess.Popen(cmd, env=env, start_new_session=True)
        return proc.wait()
    except _Stop:
        for sig in STOP_SIGNALS:
            signal.signal(sig, signal.SIG_IGN)
        if proc is not None:
            _stop_tree(proc.pid)
        return 0
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


if __name__ == "__main__":
    sys.exit(main())
