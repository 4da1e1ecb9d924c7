"""Drawing, CSV export and notebook display of the figures: the only module of the package that imports
matplotlib or IPython (both imported where they are used, so that the package loads without them).

:func:`render` draws a :class:`~tyrewave.figures.FigureSpec` in the papers' line styles (black and greys
only, so that a greyscale print keeps the curves apart) or a :class:`~tyrewave.figures.Drawing`;
:func:`write_csv` writes a spec's curves; :func:`show` puts either in a notebook as a PNG.
"""

import csv
import io

import numpy as np

from ._spec import ArcLine, Arrow, Drawing, FigureSpec, Label, Line, Shape

__all__ = ["render", "write_csv", "show", "save", "LiveFigure", "display"]


def _draw_beam(ax, spec, panel, thickness=0.18, amplitude=0.35, sections=25):
    """A belt strip over two wavelengths: centreline w and sections rotated by beta (P1 Figure 3)."""
    w, beta, _ = [c for c in spec.curves if c.panel == panel]
    x = spec.x
    wk = np.interp(np.linspace(0, 2, sections), x, w.y) * amplitude
    bk = np.interp(np.linspace(0, 2, sections), x, beta.y) * amplitude * 2 * np.pi
    xs = np.linspace(0, 2, sections)
    ax.plot(x, w.y * amplitude, color="black", lw=1.0)
    for xi, wi, bi in zip(xs, wk, bk, strict=True):
        h = thickness / 2
        ax.plot([xi + h * np.sin(bi) * 0.5, xi - h * np.sin(bi) * 0.5], [wi - h, wi + h], color="0.3", lw=0.8)
    for z in (-thickness / 2, thickness / 2):
        ax.plot(x, w.y * amplitude + z, color="0.6", lw=0.6)
    ax.set_ylim(-0.8, 0.8)
    ax.set_yticks([])


#: The hatches of a spec's shaded bands, band by band (the first band's is the one every figure had).
_HATCHES = ("///", "\\\\\\", "...", "xxx")
#: Heights [axes fraction] of the marks' labels, in turn from left to right, so that close marks stay readable.
_MARK_HEIGHTS = (0.97, 0.91, 0.85)


def _mark_x(x, xscale):
    """A mark's x, or NaN where it cannot be drawn (not finite, or not > 0 on a log axis)."""
    x = float(x)
    return x if np.isfinite(x) and (xscale != "log" or x > 0) else np.nan


def _mark_heights(spec):
    """The height of each mark's label: the drawable marks, from left to right, take the heights in turn."""
    xs = np.array([_mark_x(x, spec.xscale) for x, _ in spec.marks])
    heights = np.full(xs.shape, _MARK_HEIGHTS[0])
    drawn = np.flatnonzero(np.isfinite(xs))
    order = drawn[np.argsort(xs[drawn], kind="stable")]
    heights[order] = np.take(_MARK_HEIGHTS, np.arange(order.size) % len(_MARK_HEIGHTS))
    return heights


def _draw_marks(axes, spec):
    """The spec's marks: a dotted grey line across every panel, its label at the top of the first.

    The axes keep the x range of the curves. The lines of a panel and the labels are made in the
    order of ``spec.marks`` (:class:`LiveFigure` moves them in that order).
    """
    for a in axes:
        lim = a.get_xlim()
        for x, _ in spec.marks:
            a.axvline(_mark_x(x, spec.xscale), color="0.45", lw=0.8, linestyle=":", zorder=1.5, gid="mark")
        a.set_xlim(lim)
    top = axes[0]
    for (x, label), height in zip(spec.marks, _mark_heights(spec), strict=True):
        xv = _mark_x(x, spec.xscale)
        text = top.text(xv if np.isfinite(xv) else top.get_xlim()[0], height, label,
                        transform=top.get_xaxis_transform(), rotation=90, fontsize=7, ha="right", va="top",
                        color="0.3", clip_on=True, gid="mark")
        text.set_visible(bool(np.isfinite(xv)))


def _mark_artists(figure):
    """The marks' artists of a rendered spec, per axes: ``[(lines, labels), ...]``, each in the marks' order."""
    return [([ln for ln in a.get_lines() if ln.get_gid() == "mark"], [t for t in a.texts if t.get_gid() == "mark"])
            for a in figure.axes]


def _move_marks(figure, spec):
    """Set the marks' lines and labels of a rendered spec to a new spec's marks (same marks, new x)."""
    for lines, labels in _mark_artists(figure):
        for line, (x, _) in zip(lines, spec.marks, strict=True):
            xv = _mark_x(x, spec.xscale)
            line.set_xdata([xv, xv])
        if labels:
            for text, (x, _), height in zip(labels, spec.marks, _mark_heights(spec), strict=True):
                xv = _mark_x(x, spec.xscale)
                text.set_visible(bool(np.isfinite(xv)))
                if np.isfinite(xv):
                    text.set_position((xv, height))


def _frequency_ticks(ax):
    """Plain numbers on a logarithmic frequency axis (100, 1000, not 10^2, 10^3); over a span of less
    than 1.5 decades also 2 and 5 in each decade, so that a short axis still reads, and never the
    crowded 3, 4, 6 of matplotlib's default."""
    from matplotlib.ticker import FuncFormatter, NullFormatter

    lo, hi = ax.get_xlim()
    plain = FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    if np.log10(hi / lo) <= 1.5:
        decades = 10.0 ** np.arange(np.floor(np.log10(lo)), np.ceil(np.log10(hi)) + 1)
        ax.xaxis.set_minor_formatter(FuncFormatter(
            lambda v, _: f"{v:g}" if any(np.isclose(v, s * decades).any() for s in (2.0, 5.0)) else ""))
    else:
        ax.xaxis.set_minor_formatter(NullFormatter())


def _render_spec(spec, ax, reference, legend):
    from matplotlib.figure import Figure

    entries = max(sum(c.panel == i for c in spec.curves) for i in range(spec.panels)) + len(spec.bands)
    outside = legend and ax is None and spec.kind == "lines" and entries > 4  # a long legend beside the axes
    if ax is None:
        width = 6.4 + (2.9 if outside else 0.0)
        fig = Figure(figsize=(width, 2.2 * spec.panels + 1.8 if spec.panels > 1 else 4.2), dpi=100)
        axes = fig.subplots(spec.panels, 1, squeeze=False)[:, 0]
    else:
        axes = np.atleast_1d(ax)
        fig = axes[0].figure
    for i, a in enumerate(axes):
        if reference is not None:
            for c in reference.curves:
                if c.panel == i:
                    a.plot(reference.x, c.y, color="0.82", lw=2.5, zorder=0)
        if spec.kind == "beam":
            _draw_beam(a, spec, i)
        for j, (lo, hi, label) in enumerate(spec.bands):
            a.axvspan(lo, hi, facecolor="0.88", edgecolor="0.6", hatch=_HATCHES[j % len(_HATCHES)], lw=0.0, zorder=0,
                      label=label)
        for c in spec.curves:
            if c.panel == i and spec.kind == "lines":
                a.plot(spec.x, c.y, label=c.label, **c.style)
        a.set_xscale(spec.xscale)
        a.set_yscale(spec.yscale)
        if spec.ylim and spec.kind == "lines":
            a.set_ylim(*spec.ylim)
        if spec.panel_titles:
            a.set_title(spec.panel_titles[i], fontsize=9, loc="left")
        a.grid(True, which="major", color="0.9", lw=0.6)
        if spec.kind == "lines":
            a.set_ylabel(spec.panel_ylabels[i] if spec.panel_ylabels else spec.ylabel)
        if spec.kind == "lines" and spec.xscale == "log" and "Hz" in spec.xlabel:
            _frequency_ticks(a)
        if legend and spec.kind == "lines":
            if outside:
                a.legend(fontsize=8, frameon=False, loc="upper left", bbox_to_anchor=(1.01, 1.0))
            else:
                a.legend(fontsize=8, frameon=False)
    if spec.marks and spec.kind == "lines":
        _draw_marks(axes, spec)
    axes[-1].set_xlabel(spec.xlabel)
    fig.tight_layout()
    return fig


def _draw_item(ax, item):
    from matplotlib.patches import Arc, FancyArrowPatch, Polygon

    if isinstance(item, Line):
        ax.plot(item.x, item.y, **item.style)
    elif isinstance(item, Shape):
        edge = item.face if item.edge == "none" and item.hatch else item.edge
        ax.add_patch(Polygon(item.points, closed=True, facecolor=item.face, edgecolor=edge,
                             lw=0.0 if item.edge == "none" else item.lw, hatch=item.hatch or None))
    elif isinstance(item, Arrow):
        ax.add_patch(FancyArrowPatch(item.start, item.end, arrowstyle=item.head, mutation_scale=item.size,
                                     color=item.color))
    elif isinstance(item, ArcLine):
        ax.add_patch(Arc(item.centre, *item.size, theta1=item.theta1, theta2=item.theta2, color=item.color))
    elif isinstance(item, Label):
        ax.text(item.x, item.y, item.text, fontsize=item.size, ha=item.ha, color=item.color)
    else:
        raise TypeError(f"a drawing cannot hold {type(item).__name__}")


def _render_drawing(drawing):
    from matplotlib.figure import Figure

    fig = Figure(figsize=drawing.size, dpi=100)
    axes = np.atleast_1d(fig.subplots(1, len(drawing.panels)))
    for ax, panel in zip(axes, drawing.panels, strict=True):
        for item in panel.items:
            _draw_item(ax, item)
        if panel.xlim is not None:
            ax.set_xlim(*panel.xlim)
        if panel.ylim is not None:
            ax.set_ylim(*panel.ylim)
        if panel.title:
            ax.set_title(panel.title, fontsize=8)
        ax.set_aspect("equal")
        ax.axis("off")
    fig.tight_layout()
    return fig


def render(spec, ax=None, *, reference=None, legend=True):
    """Draw a figure with matplotlib.

    Parameters
    ----------
    spec : FigureSpec or Drawing
        The figure (:func:`tyrewave.figures.figure`).
    ax : matplotlib Axes or sequence of Axes, optional
        Where to draw a spec (one Axes per panel); a new figure otherwise. A drawing always gets
        a figure of its own.
    reference : FigureSpec, optional
        The same figure at the paper's values, drawn thin and light grey behind (the explorers
        use it).
    legend : bool, optional
        Draw the legend (beside the axes where it has more than four entries).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if isinstance(spec, Drawing):
        if ax is not None or reference is not None:
            raise ValueError("a Drawing is rendered on a figure of its own: ax and reference must be None")
        return _render_drawing(spec)
    if not isinstance(spec, FigureSpec):
        raise TypeError(f"spec must be a FigureSpec or a Drawing, got {type(spec).__name__}")
    return _render_spec(spec, ax, reference, legend)


def save(spec, path, *, dpi=100):
    """Render a figure and write it as an image (the format from the file name: .png, .svg, .pdf).

    Parameters
    ----------
    spec : FigureSpec or Drawing
        The figure.
    path : str or path-like
        The image file to write.
    dpi : int, optional
        Resolution [dots per inch] of a raster image.

    Returns
    -------
    None
    """
    render(spec).savefig(path, dpi=dpi)


def write_csv(spec, path, *, comments=()):
    """Write the plotted curves: the x column, then one column per curve (label [unit]).

    Parameters
    ----------
    spec : FigureSpec
        The figure; a :class:`~tyrewave.figures.Drawing` has no curves and is a ``ValueError``.
    path : str, path-like or text file
        A file name or an open text file.
    comments : sequence of str, optional
        Lines written first, each starting with ``#`` (the explorers put their parameter set there).

    Returns
    -------
    None
    """
    if not isinstance(spec, FigureSpec):
        raise ValueError(f"only a FigureSpec has curves to write as CSV; {getattr(spec, 'id', spec)!r} is a drawing")
    if hasattr(path, "write"):
        _write_rows(spec, path, comments)
    else:
        with open(path, "w", newline="") as fh:
            _write_rows(spec, fh, comments)


def _write_rows(spec, fh, comments):
    for line in comments:
        fh.write(f"# {line}\n")
    for lo, hi, label in spec.bands:
        fh.write(f"# shaded band: {label}: {spec.x_name} {lo:.6g} to {hi:.6g}\n")
    for x, label in spec.marks:
        fh.write(f"# mark {label!r}: {spec.x_name} {x:.6g}\n")
    out = csv.writer(fh)
    out.writerow([spec.x_name] + [c.column for c in spec.curves])
    for i, xv in enumerate(spec.x):
        out.writerow([f"{xv:.10g}"] + [f"{c.y[i]:.10g}" for c in spec.curves])


def show(spec_or_figure, dpi=160, **kwargs):
    """Display a figure in a notebook as a PNG.

    Saved at ``dpi`` (a 6.4 inch figure is 1024 px wide: sharp on any screen and in print) and
    displayed at the width it has at 100 dpi.

    Parameters
    ----------
    spec_or_figure : FigureSpec, Drawing or matplotlib.figure.Figure
        The figure; a spec or drawing is rendered first (:func:`render`).
    dpi : int, optional
        Resolution of the PNG [dots per inch].
    **kwargs
        Passed to :func:`render` (``reference``, ``legend``).

    Returns
    -------
    None
    """
    from IPython.display import Image, display

    rendered = isinstance(spec_or_figure, (FigureSpec, Drawing))
    fig = render(spec_or_figure, **kwargs) if rendered else spec_or_figure
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    display(Image(buf.getvalue(), width=int(round(fig.get_figwidth() * 100))))


class LiveFigure:
    """A rendered spec whose curves are redrawn in place, fast: the explorers' figure.

    The axes, ticks, legend and reference curves are drawn once; :meth:`set_curves` sets the
    curves' data (and moves the spec's marks) and :meth:`png` redraws only the curves and the
    marks (blitting) and encodes the image.

    Parameters
    ----------
    spec : FigureSpec
        The figure as first drawn.
    reference : FigureSpec, optional
        The same figure at the paper's values, drawn light grey behind and never redrawn.
    """

    def __init__(self, spec, reference=None):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        self.figure = render(spec, reference=reference)
        self.canvas = FigureCanvasAgg(self.figure)
        # the curves' lines, panel by panel as render draws them (the reference's have no label)
        self.lines = [ln for a in self.figure.axes for ln in a.get_lines() if not ln.get_label().startswith("_")]
        self.marks = [artist for lines, labels in _mark_artists(self.figure) for artist in (*lines, *labels)]
        for line in self.lines + self.marks:
            line.set_animated(True)
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.figure.bbox)

    def set_curves(self, spec):
        """Set the lines' data to a new spec's curves (same curves, new values) and move its marks; nothing is drawn.

        Parameters
        ----------
        spec : FigureSpec
            The figure recomputed, with the curves (and the marks) of the first one in the same order.

        Returns
        -------
        None
        """
        for line, curve in zip(self.lines, sorted(spec.curves, key=lambda c: c.panel), strict=True):
            line.set_ydata(curve.y)
        if self.marks:
            _move_marks(self.figure, spec)

    def png(self):
        """Redraw the curves over the stored background and encode the figure.

        Returns
        -------
        bytes
            The figure as a PNG (fast compression: the explorers redraw on every move).
        """
        from PIL import Image

        self.canvas.restore_region(self.background)
        for artist in self.lines + self.marks:
            artist.axes.draw_artist(artist)
        buf = io.BytesIO()
        Image.frombuffer("RGBA", self.canvas.get_width_height(), self.canvas.buffer_rgba()).save(
            buf, format="png", compress_level=1)
        return buf.getvalue()


def display(obj):
    """Display an object in the notebook (IPython's ``display``), for the explorers.

    Parameters
    ----------
    obj : object
        Anything IPython can display (a widget).

    Returns
    -------
    None
    """
    from IPython.display import display as _display

    _display(obj)
