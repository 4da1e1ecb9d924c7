"""Command line: ``python -m tyrewave figure P1-4 --png F --csv F``, ``figures --out DIR``, ``claims``."""

import argparse
import json
import sys
from pathlib import Path

from . import claims as _claims
from . import figures as _figures


def _write(fig_id, png=None, csv=None, dpi=100):
    spec = _figures.figure(fig_id)
    if png:
        _figures.render(spec).savefig(png, dpi=dpi)
    if csv:
        _figures.write_csv(spec, csv)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m tyrewave", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    one = sub.add_parser("figure", help="write one reproduced figure")
    one.add_argument("id", choices=sorted(_figures.FIGURES), help="figure id, e.g. P1-4")
    one.add_argument("--png", help="PNG file to write")
    one.add_argument("--csv", help="CSV file of the plotted curves")
    one.add_argument("--dpi", type=int, default=100)
    every = sub.add_parser("figures", help="write every reproduced figure (PNG and CSV)")
    every.add_argument("--out", required=True, help="directory")
    every.add_argument("--dpi", type=int, default=100)
    led = sub.add_parser("claims", help="print the claims ledger")
    led.add_argument("--json", action="store_true", help="machine-readable output")
    led.add_argument("--chapter", help="only this chapter's claims")
    args = parser.parse_args(argv)

    if args.command == "figure":
        if not (args.png or args.csv):
            parser.error("figure: give --png and/or --csv")
        _write(args.id, args.png, args.csv, args.dpi)
    elif args.command == "figures":
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        for fig_id in _figures.FIGURES:
            _write(fig_id, out / f"{fig_id}.png", out / f"{fig_id}.csv", args.dpi)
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
                print(f"{mark} {c.id:34s} paper {_claims._fmt(c.paper_value):>12s} "
                      f"model {v.model_value:10.4g} {c.unit:5s} {v.deviation}")
            n = sum(v.agrees for v in verdicts)
            print(f"{n} of {len(verdicts)} claims agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
