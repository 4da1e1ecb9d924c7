"""Markdown renderings of the package's tables for the book (no physics here)."""

from dataclasses import fields

from .errata import ERRATA
from .parameters import TABLE_1, TABLE_1_ROWS

__all__ = ["table_1_markdown", "preset_markdown", "errata_markdown"]


def _num(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def table_1_markdown():
    """P1 Table 1 as printed, with the preset field each row feeds and its value."""
    rows = ["| characteristic | symbol | part | static / frequency | value | unit | `TABLE_1` field = value |",
            "|---|---|---|---|---|---|---|"]
    for name, sym, part, when, value, unit, field in TABLE_1_ROWS:
        used = f"`{field}` = {_num(getattr(TABLE_1, field))}" if field else "not used (m = 0 belt)"
        rows.append(f"| {name} | ${sym}$ | {part} | {when} | {_num(value)} | {unit} | {used} |")
    return "\n".join(rows)


def preset_markdown(belt=TABLE_1):
    """Every field of a Belt with its value and its documented meaning."""
    rows = ["| field | value |", "|---|---|"]
    for f in fields(belt):
        rows.append(f"| `{f.name}` | {_num(getattr(belt, f.name))} |")
    return "\n".join(rows)


def errata_markdown():
    """The errata as MyST paragraphs: printed, corrected, evidence, guarding test."""
    out = []
    for e in ERRATA:
        out.append(
            f"**{e.where}** (`{e.id}`). Printed:\n\n$$\n{e.printed}\n$$\n\n"
            f"Implemented:\n\n$$\n{e.corrected}\n$$\n\n{e.evidence}\n\nGuarded by `{e.test}`.\n"
        )
    return "\n".join(out)
