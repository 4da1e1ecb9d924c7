"""What a figure is, as data, and the registry of every figure the package builds.

A figure function returns a :class:`FigureSpec` (curves on one x axis, exportable as CSV) or a
:class:`Drawing` (a schematic made of lines, polygons, arrows and text). Neither knows matplotlib:
:mod:`tyrewave.figures.render` draws both. Each figure function is registered under its id by
the :func:`register` decorator; the command line and the book take their choices from
:data:`REGISTRY`.
"""

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "Curve", "FigureSpec", "Drawing", "Panel", "Line", "Shape", "Arrow", "ArcLine", "Label", "Entry",
    "REGISTRY", "register", "figure", "frequency_axis", "spectrum_axis", "style", "with_styles",
    "SOLID", "DASHED", "SHORT_DASH", "DASH_DOT", "DOTTED", "MODE_STYLES", "MODE_GREYS", "PRESSURE_STYLES",
]

#: Line styles of the papers' captions: solid, long dash, short dash, dash-dot, dotted.
SOLID, DASHED, SHORT_DASH, DASH_DOT, DOTTED = "-", (0, (8, 4)), (0, (3, 3)), "-.", ":"

#: Line style and grey of each cross-belt mode where one curve is drawn per mode (P1 Figure 11).
MODE_STYLES = {0: (SOLID, "black"), 2: (DASHED, "black"), 4: (DASH_DOT, "0.35"), 6: (DOTTED, "0.35")}
#: Greys of the modes where root 1 and root 2 take the line styles (P1 Figure 10, P2 Figure 17).
MODE_GREYS = {0: "black", 2: "0.25", 4: "0.45", 6: "0.62"}
#: One line style per pressure [bar] in every figure of P2 section 5 (P2 Figure 23's: 2 bar solid).
PRESSURE_STYLES = {0.0: DOTTED, 1.0: DASH_DOT, 1.5: SHORT_DASH, 2.0: SOLID, 3.0: DASHED}


def frequency_axis(f_min=10.0, f_max=1.0e4, n=400):
    """The logarithmic frequency axis of the reproduced spectra.

    Parameters
    ----------
    f_min, f_max : float, optional
        First and last frequency [Hz], ``0 < f_min < f_max``; 10 Hz and 10 kHz by default.
    n : int, optional
        Number of frequencies, >= 2; 400 by default.

    Returns
    -------
    ndarray of float, shape (n,)
        Frequencies [Hz], evenly spaced on a logarithmic scale.
    """
    if not 0 < f_min < f_max:
        raise ValueError(f"f_min and f_max must satisfy 0 < f_min < f_max, got {f_min!r} and {f_max!r}")
    if int(n) != n or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    return np.geomspace(f_min, f_max, int(n))


def spectrum_axis(f=None, f_min=10.0, f_max=1.0e4, n=400):
    """The frequencies a spectrum is drawn at: ``f`` as given, or :func:`frequency_axis` by default.

    Parameters
    ----------
    f : array_like or None
        Frequencies [Hz], > 0; None for the default axis.
    f_min, f_max, n
        The default axis (:func:`frequency_axis`): first and last frequency [Hz], number of points.

    Returns
    -------
    ndarray of float
        The frequencies [Hz].
    """
    if f is None:
        return frequency_axis(f_min, f_max, n)
    f = np.asarray(f, dtype=float)
    if not np.all(f > 0):
        raise ValueError("f must be frequencies > 0 [Hz]")
    return f


def style(ls, color="black", lw=1.4):
    """The matplotlib keywords of one curve: line style, grey and width.

    Parameters
    ----------
    ls : str or tuple
        A matplotlib line style, one of :data:`SOLID`, :data:`DASHED`, :data:`SHORT_DASH`,
        :data:`DASH_DOT`, :data:`DOTTED`.
    color : str, optional
        ``"black"`` or a grey as a string of a number in [0, 1] (the figures print in greyscale).
    lw : float, optional
        Line width [pt].

    Returns
    -------
    dict
        ``{"linestyle": ls, "color": color, "linewidth": lw}``.
    """
    return {"linestyle": ls, "color": color, "linewidth": lw}


def with_styles(items, styles, what):
    """Pairs (item, line style), one curve per item; ``ValueError`` if there are more items than styles.

    Parameters
    ----------
    items : iterable
        The values a figure draws one curve for (modes, pressures, widths).
    styles : tuple
        The figure's line styles, in the paper's order.
    what : str
        What the items are, for the error message.

    Returns
    -------
    zip
        ``zip(items, styles[:len(items)], strict=True)``: no curve is dropped silently.
    """
    items = tuple(items)
    if len(items) > len(styles):
        raise ValueError(f"at most {len(styles)} {what} (one per line style of the figure), got {len(items)}")
    return zip(items, styles[:len(items)], strict=True)


@dataclass(frozen=True)
class Curve:
    """One plotted curve: legend label, unit, y values, matplotlib style, panel."""

    label: str
    unit: str
    y: np.ndarray
    style: dict = field(default_factory=dict)
    panel: int = 0

    @property
    def column(self):
        """The CSV column name: the legend entry with its unit."""
        return f"{self.label} [{self.unit}]"


@dataclass(frozen=True)
class FigureSpec:
    """A reproduced figure as data: the x axis and the curves on it."""

    id: str
    title: str
    x_name: str  #: CSV name of the x column, e.g. "frequency_Hz"
    x: np.ndarray
    curves: tuple
    xlabel: str
    ylabel: str
    xscale: str = "log"
    yscale: str = "log"
    ylim: tuple = None
    panels: int = 1
    kind: str = "lines"  #: "lines", or "beam" for the deformation patterns of P1-3
    panel_titles: tuple = ()
    panel_ylabels: tuple = ()  #: one y label per panel where the panels show different quantities
    bands: tuple = ()  #: shaded x ranges ``(low, high, label)``, e.g. where a model does not hold
    #: vertical markers ``(x, label)`` across every panel, labelled in the first, e.g. natural frequencies;
    #: an x that is not finite (or not > 0 on a log axis) is not drawn
    marks: tuple = ()

    def curve(self, label):
        """The curve with this legend label.

        Parameters
        ----------
        label : str
            The curve's legend label.

        Returns
        -------
        Curve
            The first curve with that label; ``KeyError`` if there is none.
        """
        for c in self.curves:
            if c.label == label:
                return c
        raise KeyError(label)


# -- drawings: schematics as data ------------------------------------------------------------------------

@dataclass(frozen=True)
class Line:
    """A polyline through the points ``(x[i], y[i])``, with matplotlib line keywords (``style``)."""

    x: tuple
    y: tuple
    style: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Shape:
    """A closed polygon (``points``: a sequence of (x, y)) or, with ``band``, the strip between two heights.

    ``face`` and ``edge`` are greys ("none" for no edge), ``hatch`` a matplotlib hatch pattern.
    """

    points: tuple
    face: str = "0.9"
    edge: str = "none"
    lw: float = 1.0
    hatch: str = ""


@dataclass(frozen=True)
class Arrow:
    """An arrow from ``start`` to ``end`` (points (x, y)); ``head`` a matplotlib arrow style ("-|>", "<->")."""

    start: tuple
    end: tuple
    head: str = "-|>"
    color: str = "black"
    size: float = 12.0


@dataclass(frozen=True)
class ArcLine:
    """An elliptic arc about ``centre``, of width and height ``size``, from ``theta1`` to ``theta2`` [deg]."""

    centre: tuple
    size: tuple
    theta1: float
    theta2: float
    color: str = "black"


@dataclass(frozen=True)
class Label:
    """Text (matplotlib mathtext allowed) at (x, y)."""

    x: float
    y: float
    text: str
    size: float = 9.0
    ha: str = "left"
    color: str = "black"


@dataclass(frozen=True)
class Panel:
    """One panel of a drawing: its items in drawing order, its limits (None: fitted to the items), a title."""

    items: tuple
    xlim: tuple = None
    ylim: tuple = None
    title: str = ""


@dataclass(frozen=True)
class Drawing:
    """A schematic: one or more panels of lines, shapes, arrows and labels, on equal axes, no frame.

    ``alt`` says in words what the drawing shows (the book's alternative text).
    """

    id: str
    title: str
    panels: tuple
    size: tuple  #: figure size [inch]
    alt: str = ""


# -- the registry ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Entry:
    """A registered figure: its id, the function that builds it, its book chapter, and what it returns."""

    id: str
    function: object
    chapter: str
    kind: str  #: "spec" (a FigureSpec, exportable as CSV) or "drawing"

    @property
    def exportable(self):
        """True for a figure whose curves can be written as CSV."""
        return self.kind == "spec"


#: Every figure the package builds, by id, in the order the book shows them.
REGISTRY = {}


def register(fig_id, *, kind="spec"):
    """Register a figure function under ``fig_id``; its chapter is the name of its module.

    Parameters
    ----------
    fig_id : str
        The figure's id: ``"P1-4"`` for P1 Figure 4, or a name for a figure of the book's own
        (``"coupled-K"``). Unique.
    kind : {"spec", "drawing"}, optional
        What the function returns: a :class:`FigureSpec` (default) or a :class:`Drawing`.

    Returns
    -------
    callable
        The decorator; it returns the function unchanged.
    """
    if kind not in ("spec", "drawing"):
        raise ValueError(f"kind must be 'spec' or 'drawing', got {kind!r}")

    def decorate(func):
        if fig_id in REGISTRY:
            raise ValueError(f"figure id {fig_id!r} is registered twice")
        REGISTRY[fig_id] = Entry(fig_id, func, func.__module__.rsplit(".", 1)[-1], kind)
        return func
    return decorate


def figure(fig_id, **kwargs):
    """Build a registered figure by its id.

    Parameters
    ----------
    fig_id : str
        A key of :data:`REGISTRY`, e.g. ``"P1-4"``.
    **kwargs
        Passed to the figure's function (see its docstring).

    Returns
    -------
    FigureSpec or Drawing
    """
    try:
        entry = REGISTRY[fig_id]
    except KeyError:
        raise ValueError(f"unknown figure id {fig_id!r}; known: {', '.join(REGISTRY)}") from None
    return entry.function(**kwargs)
