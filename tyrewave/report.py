"""Markdown renderings of the package's tables for the book (no physics here)."""

from dataclasses import fields

from .errata import ERRATA
from .parameters import TABLE_1, TABLE_1_ROWS

__all__ = ["table_1_markdown", "preset_markdown", "errata_markdown", "erratum_markdown"]


def _num(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


#: Where a row of Table 1 that feeds no ``Belt`` field is used, by (symbol, static / frequency).
_OTHER_USES = {
    ("E_x", "Static"): "P1 (15) and the virtual experiment's longitudinal axis wave",
    ("E_y", "Static"): "not used",
    ("B_s", "700 Hz"): "`B_S_TABLE_1`, shown beside the sidewall presets' thin plate",
    ("S_x", "100 Hz"): "not used (the 1 kHz value, P1 section 2.2)",
    ("S_x", "5000 Hz"): "not used (the 1 kHz value, P1 section 2.2)",
    ("eta_2", "Dynamic"): "not used (0.15, P1 section 6); the mobility chapter shows it",
    ("I", "Note"): "`rotary_inertia` = rho I",
    ("rho", "Note"): "`rotary_inertia` = rho I; `Sidewall.density`",
    ("l_s", "Note"): "`SIDEWALL_TABLE_1.length`",
}


def _tex(symbol):
    """A Table 1 symbol as TeX: eta_1 -> \\eta_1, mu_x -> \\mu_x, rho -> \\rho."""
    head, _, tail = symbol.partition("_")
    head = "\\" + head if head in ("eta", "mu", "rho") else head
    return f"{head}_{{{tail}}}" if tail else head


def table_1_markdown():
    """P1 Table 1 as printed, with where each row is used: the preset field it feeds and its value.

    Returns
    -------
    str
        A Markdown table, one row per row of :data:`tyrewave.parameters.TABLE_1_ROWS`
        (characteristic, symbol in TeX, part, static or frequency, value, unit, use), values in SI
        units with four significant figures.
    """
    rows = ["| characteristic | symbol | part | static / frequency | value | unit | used as |",
            "|---|---|---|---|---|---|---|"]
    for name, sym, part, when, value, unit, field in TABLE_1_ROWS:
        used = f"`{field}` = {_num(getattr(TABLE_1, field))}" if field else _OTHER_USES.get((sym, when), "not used")
        rows.append(f"| {name} | ${_tex(sym)}$ | {part} | {when} | {_num(value)} | {unit} | {used} |")
    return "\n".join(rows)


def preset_markdown(belt=TABLE_1):
    """Every field of a Belt with its value, as a Markdown table.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); ``TABLE_1`` by default.

    Returns
    -------
    str
        A Markdown table of field name and value (SI units, four significant figures; each
        field's unit is in its documentation, :class:`tyrewave.parameters.Belt`).
    """
    rows = ["| field | value |", "|---|---|"]
    for f in fields(belt):
        rows.append(f"| `{f.name}` | {_num(getattr(belt, f.name))} |")
    return "\n".join(rows)


def errata_markdown():
    """The errata as MyST paragraphs: printed, corrected, evidence, guarding test.

    Returns
    -------
    str
        One paragraph group per erratum of :data:`tyrewave.errata.ERRATA`, in order: where, the id,
        the printed and the implemented form as display math, the evidence and the test.
    """
    out = []
    for e in ERRATA:
        out.append(
            f"**{e.where}** (`{e.id}`). Printed:\n\n$$\n{e.printed}\n$$\n\n"
            f"Implemented:\n\n$$\n{e.corrected}\n$$\n\n{e.evidence}\n\nGuarded by `{e.test}`.\n"
        )
    return "\n".join(out)


def erratum_markdown(id, tag=None):
    """One erratum as a MyST warning admonition, for the page where its equation is used.

    The admonition is a dropdown: its title names the erratum where the derivation uses the
    equation, and a click shows the printed and the corrected forms, so that the derivation reads
    on without a break.

    Parameters
    ----------
    id : str
        The erratum's ``id`` in :data:`tyrewave.errata.ERRATA`, e.g. ``"P1-eq17-sign"``
        (``ValueError`` for another).
    tag : str, optional
        The paper's equation number, e.g. ``"P1.17"``. Given, the printed form is tagged
        "(P1.17, printed)" and the corrected one "(P1.17, corrected)", so both carry the paper's
        number and neither can be taken for the other.

    Returns
    -------
    str
        The MyST admonition (``:::{admonition}`` ... ``:::``), ending with a link to the errata
        appendix.
    """
    by_id = {e.id: e for e in ERRATA}
    if id not in by_id:
        raise ValueError(f"id must be one of the errata ids {sorted(by_id)}, got {id!r}")
    e = by_id[id]
    printed = f"\\tag{{{tag}, printed}}" if tag else ""
    corrected = f"\\tag{{{tag}, corrected}}" if tag else ""
    return (
        f":::{{admonition}} Erratum: {e.where}, as printed and as corrected\n:class: warning dropdown\n\n"
        f"As printed:\n\n$$\n{e.printed} {printed}\n$$\n\n"
        f"As derived, and as the package implements it:\n\n$$\n{e.corrected} {corrected}\n$$\n\n"
        f"{e.evidence}\n\nThe test `{e.test}` fails with the printed form. All errata: "
        f"{{doc}}`the errata appendix </book/errata>`.\n:::\n"
    )
