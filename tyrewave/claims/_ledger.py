"""The ledger's machinery: the tolerance policy, the judges, claims, facts, templates and tables.

Tolerance policy, fixed before any model value was looked at:

* ``ABOUT`` (20 %): "about", "approximately", a value read off a figure;
* ``ARITHMETIC`` (1 %): a number the text computes from others;
* ``ORDER_OF`` (a factor 2): "of the order of";
* ``PURELY_REAL`` (10 degrees): a mobility said to be real;
* ``EQUAL_PARTS`` (10 degrees about -45): "equal real and imaginary parts";
* ``STIFFNESS_PHASE`` (10 degrees about +90): "a stiffness characteristic";
* ``NO_PROPAGATION`` (1 %): "no propagation": the transfer mobility 1 m away is
  below 1 % of the input mobility;
* ``NO_RESONANCE`` (10 %): "no circumferential resonances": the response of the
  belt closed into a ring stays within 10 % of the infinite belt's.

The measured wave speeds of P1 section 5 are set beside the virtual
experiment of :mod:`tyrewave.measurement` with the paper's set-up: the tyre as a
ring, the pad as a line force (the paper found it "excited the tyre width in
phase"), transducers 0.3 and 0.45 m from the pad, 40 averages, a noise floor of
1 %, seed 0.

A statement about a frequency band is evaluated at the band's geometric
centre, or, where the curve has resonances in the band (the sidewall above its
ring frequency), on its geometric mean over the band; an open band ends at the
spectra's 10 Hz or 10 kHz (``SPECTRUM``).

A regime's edge ("tension waves dominate below 100 Hz") says where the regime
ends: it is a value, set beside the model's crossover with the ``ABOUT``
tolerance, not a bound that any crossover above 100 Hz would meet. A range
given for several values ("the cut-ons of m = 2, 4, 6 lie between 300 Hz and
1.6 kHz") is read as its ends. Only what the wording makes one-sided ("less
than half", "slower", "much less", "higher") is checked as an inequality.

Each claim is a named function of a chapter module, registered by :func:`claim`
with the claim's data; the chapter is the module's name. Its ``how`` and ``note``
are templates: ``{name:fmt}`` quotes one of the evaluator's keyword inputs (in
``how``) or a fact (:func:`fact`), computed from the package, so that no text
states a number the package no longer gives; ``{name:fmt kHz}`` writes an SI
value in the unit named after the format (``UNITS``); ``[[name]]`` in a note leans
on a shared explanation (:func:`explanation`).
"""

import inspect
import re
import string
import warnings
from dataclasses import dataclass
from enum import Enum
from functools import lru_cache
from typing import Callable, Optional

import numpy as np

from ..parameters import BAR

ABOUT = 0.20
ARITHMETIC = 0.01
ORDER_OF = 2.0
PURELY_REAL = 10.0
EQUAL_PARTS = 10.0
STIFFNESS_PHASE = 10.0
NO_PROPAGATION = 0.01
NO_RESONANCE = 0.10

#: The spectra's ends [Hz]: an open band ("above 4 kHz") ends here.
SPECTRUM = (10.0, 1.0e4)

#: The units a template may write a value in, ``{f:.2g kHz}``: the value [SI] is divided by the factor.
UNITS = {"Hz": 1.0, "kHz": 1.0e3, "mm": 1.0e-3, "bar": BAR, "%": 0.01, "degrees": np.pi / 180}


# -- the judges: one function per kind of statement -------------------------------------------------

def _bound_text(ok, value, bound):
    """A bound's verdict in words. A failed bound says what the paper's statement needs ("model 1045; the
    statement needs \u2264 343"), so that it never reads as a false inequality ("1045 <= 343")."""
    return f"model {value:.4g} {bound}" if ok else f"model {value:.4g}; the statement needs {bound}"


def _judge_about(claim, value):
    rel = (value - claim.paper_value) / claim.paper_value
    return abs(rel) <= claim.tolerance, f"{rel:+.0%} (tolerance {claim.tolerance:.0%})"


def _judge_order_of(claim, value):
    ratio = value / claim.paper_value
    return 1 / claim.tolerance <= ratio <= claim.tolerance, f"ratio {ratio:.2f} (tolerance factor {claim.tolerance:g})"


def _judge_at_least(claim, value):
    ok = value >= claim.paper_value
    return ok, _bound_text(ok, value, f"\u2265 {claim.paper_value:.4g}")


def _judge_greater(claim, value):
    ok = value > claim.paper_value
    return ok, _bound_text(ok, value, f"> {claim.paper_value:.4g}")


def _judge_at_most(claim, value):
    ok = value <= claim.paper_value
    return ok, _bound_text(ok, value, f"\u2264 {claim.paper_value:.4g}")


def _judge_within(claim, value):
    lo, hi = claim.paper_value
    ok = lo <= value <= hi
    return ok, _bound_text(ok, value, f"in [{lo:.4g}, {hi:.4g}]")


def _judge_angle(claim, value):
    d = value - claim.paper_value
    return abs(d) <= claim.tolerance, f"{d:+.1f} deg (tolerance {claim.tolerance:g} deg)"


class Kind(str, Enum):
    """The kind of a statement, which says how the model's value is judged against the paper's.

    A ``str`` enum: ``Kind.ABOUT == "about"``, and the JSON ledger writes ``"about"``.
    """

    ABOUT = "about"  #: relative deviation within the tolerance
    ORDER_OF = "order_of"  #: ratio within a factor of the tolerance
    AT_LEAST = "at_least"  #: model >= paper
    GREATER = "greater"  #: model > paper
    AT_MOST = "at_most"  #: model <= paper
    WITHIN = "within"  #: model in the paper's (low, high)
    ANGLE = "angle"  #: difference in degrees within the tolerance

    def __str__(self):
        return self.value

    def judge(self, claim, value):
        """The verdict on a value of the claim's model.

        Parameters
        ----------
        claim : Claim
            The claim (its paper value and tolerance).
        value : float
            The model's value, in the claim's unit.

        Returns
        -------
        agrees : bool
            Whether the value meets the statement.
        deviation : str
            The measure compared with the tolerance, in words.
        """
        return _JUDGES[self](claim, value)


_JUDGES = {Kind.ABOUT: _judge_about, Kind.ORDER_OF: _judge_order_of, Kind.AT_LEAST: _judge_at_least,
           Kind.GREATER: _judge_greater, Kind.AT_MOST: _judge_at_most, Kind.WITHIN: _judge_within,
           Kind.ANGLE: _judge_angle}


#: Why a claim the model does not reproduce disagrees, by kind of cause (the notes give the detail).
CAUSE_KINDS = {
    "printed": "a printed equation or number that does not follow from the paper's own model (errata)",
    "open": "a parameter the papers leave open or give two values of",
    "inconsistent": "statements of the papers that contradict each other",
    "approximation": "a small-angle or limiting form used beyond its range",
    "physics": "physics the paper's estimate leaves out",
    "scope": "what the model idealises (an infinite belt)",
}


# -- claims -----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    """One checkable statement of a paper, and the function of the package that checks it."""

    id: str  #: short stable identifier, e.g. "P1-2.3-tension-speed"
    where: str  #: paper, section, equation or figure
    statement: str  #: what the paper says, quoted or closely paraphrased
    paper_value: object  #: the paper's number (or (low, high) for a range)
    unit: str
    kind: Kind  #: how the model's value is judged (a ``str`` is turned into its ``Kind``)
    tolerance: float  #: relative, factor, or degrees, by kind
    model: Callable[..., float]  #: computes the model's value from the package; its keyword defaults are its inputs
    #: how the model value is computed; a template: ``{input:fmt}`` quotes one of the model's inputs, ``{fact:fmt}``
    #: a fact (FACTS)
    how: str
    #: the explanation of a disagreement, or a caveat; ``{name:fmt}`` quotes a computed fact (FACTS),
    #: ``[[name]]`` leans on an explanation several claims share (EXPLANATIONS), written once per table
    note: str = ""
    cause: Optional[str] = None  #: the kind of cause of a disagreement (a key of CAUSE_KINDS), chosen from the note

    def __post_init__(self):
        object.__setattr__(self, "kind", Kind(self.kind))
        if self.cause is not None and self.cause not in CAUSE_KINDS:
            raise ValueError(f"cause must be one of {tuple(CAUSE_KINDS)} or None, got {self.cause!r} ({self.id})")

    @property
    def chapter(self):
        """The book chapter that shows the claim: the name of the module its model is defined in."""
        return self.model.__module__.rpartition(".")[2]

    @property
    def inputs(self):
        """The model's keyword inputs and their values, ``{name: default}``, which ``how`` may quote."""
        return {name: p.default for name, p in inspect.signature(self.model).parameters.items()
                if p.default is not inspect.Parameter.empty}

    def __call__(self, **inputs):
        """The model's value, with the model's inputs (or some of them) changed."""
        return float(self.model(**inputs))


#: The claims by chapter, in the order the chapter modules are imported (the book's, tyrewave.claims).
_CHAPTERS = {}


def claim(id, where, statement, paper_value, unit, kind, tolerance, *, how, note="", cause=None):
    """Decorator: register the decorated function of a chapter module as the model of a claim.

    Parameters
    ----------
    id : str
        The claim's stable identifier, e.g. ``"P1-2.3-tension-speed"``; unique in the ledger.
    where : str
        Paper, section, equation or figure.
    statement : str
        What the paper says, quoted or closely paraphrased.
    paper_value : float or tuple of float
        The paper's number, in ``unit`` (``(low, high)`` for ``Kind.WITHIN``).
    unit : str
        The unit of the paper's and the model's values (``"-"`` for none).
    kind : Kind or str
        How the model's value is judged.
    tolerance : float
        Relative (``ABOUT``), a factor (``ORDER_OF``) or degrees (``ANGLE``); 0 for the bounds.
    how : str
        How the model value is computed: a template that quotes the function's keyword inputs and facts.
    note : str, optional
        The explanation of a disagreement, or a caveat: a template of facts and shared explanations.
    cause : str, optional
        The kind of cause of a disagreement, a key of ``CAUSE_KINDS``.

    Returns
    -------
    callable
        The decorator. It returns the :class:`Claim`, whose ``model`` is the function and whose chapter is
        the function's module.
    """
    def register(function):
        if not function.__module__.startswith(__package__ + ".") or function.__module__.rpartition(".")[2][0] == "_":
            raise ValueError(f"a claim's model must be defined in a chapter module of {__package__}, "
                             f"not in {function.__module__} ({id})")
        if any(c.id == id for claims in _CHAPTERS.values() for c in claims):
            raise ValueError(f"the claim id {id!r} is registered twice")
        c = Claim(id, where, statement, paper_value, unit, kind, tolerance, function, how, note, cause)
        _CHAPTERS.setdefault(c.chapter, []).append(c)
        return c

    return register


def chapters():
    """The chapters that have claims, in the book's order.

    Returns
    -------
    tuple of str
        The chapter modules' names, which are the chapters' notebooks' names.
    """
    return tuple(_CHAPTERS)


def all_claims():
    """Every registered claim, chapter by chapter in the book's order.

    Returns
    -------
    tuple of Claim
    """
    return tuple(c for claims in _CHAPTERS.values() for c in claims)


@lru_cache(maxsize=None)
def model_value(claim):
    """The model's value of a claim, computed once per process (the claims are frozen and deterministic).

    Parameters
    ----------
    claim : Claim
        The claim.

    Returns
    -------
    float
        The model's value, in the claim's unit.
    """
    return claim()


# -- facts and templates ----------------------------------------------------------------------------

#: The numbers the notes and how texts quote, by name: each computed from the package when a text first
#: needs it (``{name:.3g}``), so that a text never states a number the package no longer gives.
FACTS = {}


def fact(function=None, *, name=None):
    """Register a function of no arguments as a fact that notes and how texts may quote.

    Parameters
    ----------
    function : callable
        Computes the fact's value from the package (a float).
    name : str, optional
        The name the templates quote; by default the function's name without its leading underscore
        (facts are private functions of the chapter modules).

    Returns
    -------
    callable
        The function, unchanged (or, without ``function``, a decorator that registers it).
    """
    def register(func):
        key = name or func.__name__.lstrip("_")
        if key in FACTS:
            raise ValueError(f"the fact {key!r} is registered twice")
        FACTS[key] = func
        return func

    return register if function is None else register(function)


class _Facts(dict):
    def __missing__(self, name):
        if name not in FACTS:
            raise KeyError(f"a claim's note quotes the fact {name!r}, which is not registered")
        value = self[name] = float(FACTS[name]())
        return value


_FACT_VALUES = _Facts()


class _Fill(dict):
    """A claim's inputs, then the facts: what a ``how`` template may quote."""

    def __missing__(self, name):
        return _FACT_VALUES[name]


class _Formatter(string.Formatter):
    def format_field(self, value, format_spec):
        number, _, unit = format_spec.rpartition(" ")
        if unit in UNITS:  # "{f:.2g kHz}": the SI value written in kHz, then the unit
            return f"{format(value / UNITS[unit], number)} {unit}"
        return format(value, format_spec)


_FORMATTER = _Formatter()


def _fill(template, values):
    """A template with its fields filled (exponents written as 2.5e6, not 2.5e+06)."""
    return re.sub(r"e\+0*(\d)", r"e\1", _FORMATTER.vformat(template, (), values)).strip()


def _how(claim):
    """The claim's ``how`` with its inputs and facts filled in."""
    return _fill(claim.how, _Fill(claim.inputs))


# -- shared explanations ----------------------------------------------------------------------------

#: The explanations that several claims' notes share, by name: (a title, the text), each written once.
#: A note leans on one with ``[[name]]`` where the reader should turn to it; a table of verdicts
#: (markdown_table) writes each explanation its claims lean on once, as a note of its own, and the
#: note's ``[[name]]`` becomes "(note n)". The text quotes facts as the notes do.
EXPLANATIONS = {}


def explanation(name, title, text):
    """Register an explanation that several claims' notes lean on with ``[[name]]``.

    Parameters
    ----------
    name : str
        The name the notes write between double brackets.
    title : str
        A few words, lower case: the explanation's title in a table and in "(see the shared note: ...)".
    text : str
        The explanation: a template of facts, as a note.

    Returns
    -------
    tuple of str
        ``(title, text)``, as held in ``EXPLANATIONS``.
    """
    if name in EXPLANATIONS:
        raise ValueError(f"the explanation {name!r} is registered twice")
    EXPLANATIONS[name] = (title, text)
    return EXPLANATIONS[name]


#: ``[[name]]`` in a note: the note leans on the shared explanation ``name`` of EXPLANATIONS.
_LEANS_ON = re.compile(r"\s*\[\[([\w-]+)\]\]")


def _shared(note):
    """The names of the shared explanations (EXPLANATIONS) that a note leans on, in order."""
    names = tuple(dict.fromkeys(_LEANS_ON.findall(note)))
    for name in names:
        if name not in EXPLANATIONS:
            raise KeyError(f"a claim's note leans on the explanation {name!r}, which is not in EXPLANATIONS")
    return names


def _render(note, refer=None):
    """A note with its quoted facts filled in (exponents written as 2.5e6, not 2.5e+06).

    Each ``[[name]]`` becomes ``refer(name)`` (by default the explanation's title in words,
    "(see the shared note: ...)"), so that the explanation itself is written once.
    """
    def see(name):
        return f" (see the shared note: {EXPLANATIONS[name][0]})"

    _shared(note)
    note = _LEANS_ON.sub(lambda m: (refer or see)(m.group(1)), note)
    return _fill(note, _FACT_VALUES)


def _explanation(name):
    """A shared explanation rendered as a note of its own: its title in bold, then the text."""
    title, text = EXPLANATIONS[name]
    return f"**{title[:1].upper() + title[1:]}.** {_render(text)}"


# -- verdicts, the ledger and its tables -------------------------------------------------------------

@dataclass(frozen=True)
class Verdict:
    """A claim with the model's value and the computed verdict."""

    claim: Claim
    model_value: float
    agrees: bool
    deviation: str  #: the measure compared with the tolerance, in words
    note: str = ""  #: the claim's note with its facts filled in
    shared: tuple = ()  #: the names of the shared explanations (EXPLANATIONS) the note leans on
    how: str = ""  #: the claim's how text with its inputs and facts filled in

    def as_dict(self):
        """The verdict as plain data, as ``python -m tyrewave claims --json`` writes it.

        Returns
        -------
        dict
            The claim's fields, the model's value, the verdict ("agrees" or "disagrees"), the deviation,
            the note and the shared explanations it leans on, rendered.
        """
        c = self.claim
        return {
            "id": c.id, "chapter": c.chapter, "where": c.where, "statement": c.statement,
            "paper_value": c.paper_value, "unit": c.unit, "model_value": self.model_value,
            "kind": c.kind.value, "tolerance": c.tolerance, "how": self.how,
            "verdict": "agrees" if self.agrees else "disagrees", "deviation": self.deviation,
            "note": self.note, "shared_notes": [_explanation(name) for name in self.shared],
        }


#: Chapters renamed, old name: new name (the old names work for one release and warn).
_RENAMED = {"sidewall": "sidewall_static"}


def _chapter(name):
    """The chapter's module name; ``ValueError`` for an unknown one, a ``DeprecationWarning`` for an old one."""
    if name in _RENAMED:
        warnings.warn(f'the chapter "{name}" is now "{_RENAMED[name]}", named as its notebook (tyrewave 0.2); '
                      f'"{name}" will be removed in the next release', DeprecationWarning, stacklevel=3)
        return _RENAMED[name]
    if name not in _CHAPTERS:
        raise ValueError(f"chapter must be one of {', '.join(_CHAPTERS)} (a chapter module of tyrewave.claims), "
                         f"got {name!r}")
    return name


def ledger(chapter=None):
    """Evaluate the claims (all, or one chapter's) and compute their verdicts.

    Parameters
    ----------
    chapter : str, optional
        A chapter module's name (``"dispersion"``, ``"sidewall_static"``, ...; see ``chapters()``); all the
        claims, in the book's order, when None. The old name ``"sidewall"`` works for one release and warns.

    Returns
    -------
    list of Verdict
        One verdict per claim, in the ledger's order.
    """
    names = chapters() if chapter is None else (_chapter(chapter),)
    out = []
    for c in (c for name in names for c in _CHAPTERS[name]):
        v = model_value(c)
        ok, dev = c.kind.judge(c, v)
        out.append(Verdict(c, v, bool(ok), dev, _render(c.note), _shared(c.note), _how(c)))
    return out


def format_value(value):
    """A paper's or model's value as the tables and the command line write it.

    Parameters
    ----------
    value : float or tuple of float
        A number, or a range ``(low, high)``.

    Returns
    -------
    str
        Three significant digits; a range as ``"low - high"``.
    """
    if isinstance(value, tuple):
        return " - ".join(format_value(x) for x in value)
    return f"{value:.3g}"


def summary(verdicts):
    """One line: how many claims agree, and the kinds of cause of those that do not.

    Parameters
    ----------
    verdicts : list of Verdict
        The verdicts of a ledger (all, or one chapter's).

    Returns
    -------
    str
        A Markdown sentence (the count in bold), then the causes of the disagreements by kind, most first.
    """
    off = [v for v in verdicts if not v.agrees]
    line = f"**{len(verdicts) - len(off)} of {len(verdicts)}** of these claims agree with the model."
    if not off:
        return line
    counts = {}
    for v in off:
        kind = v.claim.cause or "unexplained"
        counts[kind] = counts.get(kind, 0) + 1
    parts = [f"{n} from {CAUSE_KINDS.get(k, 'a cause not yet classified')}"
             for k, n in sorted(counts.items(), key=lambda kn: -kn[1])]
    parts[0] = parts[0].replace(" from ", " come from ", 1)
    return line + f" Of the {len(off)} that do not, " + "; ".join(parts) + ". The notes explain each one."


def markdown_table(verdicts, *, fold=True):
    """The verdicts as a Markdown table (where, statement, paper, model, verdict), then the notes.

    A shared explanation (EXPLANATIONS) is written once, as a note of its own that the rows
    leaning on it refer to, and so is a note shared by several claims.

    Parameters
    ----------
    verdicts : list of Verdict
        The verdicts of a ledger (all, or one chapter's).
    fold : bool, optional
        True (a chapter's claims): the summary line first, the table and the notes in a dropdown.
        False: the table and the notes alone (the ledger's appendix).

    Returns
    -------
    str
        Markdown (MyST, for the dropdown).
    """
    rows = ["| where | the paper says | paper | model | verdict |", "|---|---|---|---|---|"]
    numbered = {}  # ("own", a claim's note) or ("shared", a name): its number, in order of first use
    for v in verdicts:
        c = v.claim
        unit = "" if c.unit == "-" else f" {c.unit}"
        mark = "agrees" if v.agrees else "**disagrees**"
        keys = ([("own", c.note)] if _render(c.note, refer=lambda name: "") else [])
        keys += [("shared", name) for name in v.shared]
        numbers = [numbered.setdefault(key, len(numbered) + 1) for key in keys]
        ref = ""
        if numbers:
            ref = f" (note{'s' if len(numbers) > 1 else ''} {', '.join(map(str, numbers))})"
        rows.append(
            f"| {c.where} | {c.statement} | {format_value(c.paper_value)}{unit} | {format_value(v.model_value)}{unit} "
            f"| {mark}: {v.deviation}{ref} |"
        )

    def refer(name):
        return f" (note {numbered[('shared', name)]})"

    listed = [f"{n}. {_render(text, refer) if kind == 'own' else _explanation(text)}"
              for (kind, text), n in numbered.items()]
    body = "\n".join(rows + ([""] + listed if listed else []))
    if not fold:
        return body
    return f"{summary(verdicts)}\n\n:::{{dropdown}} The claims one by one, with the notes\n{body}\n:::"


def method_table(verdicts):
    """How each model value is computed, by claim id, as a Markdown table.

    Parameters
    ----------
    verdicts : list of Verdict
        The verdicts of a ledger.

    Returns
    -------
    str
        A Markdown table: the claim's id and its how text, filled in.
    """
    rows = ["| claim | how the model value is computed |", "|---|---|"]
    rows += [f"| `{v.claim.id}` | {v.how} |" for v in verdicts]
    return "\n".join(rows)
