"""Figures of the chapter "The belt as a plate" (P1 section 4 solved as a plate strip, and by SAFE).

The plate strip is ``form="plate"`` of :func:`tyrewave.belt.wavenumbers` (the orthotropic Mindlin plate under
P1's mode shapes (42), exact between guided edges); P1 (44) is ``form="paper"``; the one-dimensional
elimination is ``form="eliminated"``; SAFE is :mod:`tyrewave.safe`, the cross-section by waveguide finite
elements. Every figure passes ``form=`` explicitly, so that none depends on the package's default form.

SAFE returns every wave of the strip at once, ordered by ``Re k^2``; :func:`tyrewave.safe.mode_index` picks the two
waves of one cross-belt order m by their shape across the width, the pattern of P1 (42) they are most like.
"""

import numpy as np

from .. import belt as _belt
from .. import crossbelt as _crossbelt
from .. import safe as _safe
from ..parameters import TABLE_1
from ._spec import DASHED, MODE_STYLES, SHORT_DASH, SOLID, Curve, FigureSpec, register, spectrum_axis, style
from .crossbelt import mode_roots

__all__ = ["FORMS", "plate_dispersion", "plate_mode_shapes", "plate_fig10", "plate_fig10_edges", "plate_fig11_edges"]

#: The three closed forms of mode m, as (form, legend name, line grey, line width): the plate strip, P1 (44)
#: and the one-dimensional elimination (drawn wide and light, under the others).
FORMS = (("plate", "plate", "black", 1.3), ("paper", "P1 (44)", "0.45", 1.3), ("eliminated", "eliminated", "0.72", 3.2))

#: SAFE's roots 1 and 2 in the comparisons: markers only, one in every few frequencies.
_SAFE_STYLES = ({"linestyle": "none", "color": "black", "marker": "o", "markersize": 3.5, "fillstyle": "none"},
                {"linestyle": "none", "color": "0.3", "marker": "x", "markersize": 3.5})


@register("plate-dispersion")
def plate_dispersion(belt=TABLE_1, f=None, *, modes=(0, 2, 4, 6), elements=40, edges=_safe.DEFAULT_EDGES,
                     n_markers=25):
    """Re k of roots 1 and 2 of each mode by the plate strip, P1 (44), the 1-D elimination and SAFE, a panel per m.

    Parameters
    ----------
    belt, f
        As for :func:`plate_fig10`: the belt, P1 Table 1 by default; frequencies [Hz] > 0, 10 Hz - 10 kHz at 200
        points by default.
    modes : sequence of int, optional
        Mode orders m >= 0, one panel each; P1 Figure 10's 0, 2, 4, 6 by default.
    elements : int, optional
        SAFE's elements across the width, ``>= 2``; 40 by default.
    edges : optional
        SAFE's edges (:func:`tyrewave.safe.wavenumbers`); guided, under which P1's shapes are exact, by default.
    n_markers : int, optional
        About how many SAFE markers per curve, ``>= 1``.

    Returns
    -------
    FigureSpec
        ``|Re k|`` [rad/m] against frequency [Hz]: per panel the three closed forms (root 1 solid, root 2
        dashed; plate black, P1 (44) grey, eliminated wide light grey) and SAFE's roots (circles, crosses).
    """
    f = spectrum_axis(f, n=200)
    w = 2 * np.pi * f
    wv = _safe.waves(w, belt, elements=elements, edges=edges)
    every = max(1, f.size // int(n_markers))
    curves = []
    for panel, m in enumerate(modes):
        for form, name, grey, lw in FORMS[::-1]:  # the wide light curve first, under the others
            k = _belt.wavenumbers(w, belt, m=m, form=form)
            curves += [Curve(f"m = {m}, {name}, root {r + 1}", "rad/m", np.abs(k[:, r].real),
                             style((SOLID, DASHED)[r], grey, lw), panel) for r in range(2)]
        k = _safe.mode_wavenumbers(wv, belt, m=m)
        curves += [Curve(f"m = {m}, SAFE, root {r + 1}", "rad/m", np.abs(k[:, r].real),
                         {**_SAFE_STYLES[r], "markevery": (r * every // 2, every)}, panel) for r in range(2)]
    return FigureSpec("plate-dispersion", "Roots of the cross-belt modes: plate strip, P1 (44), eliminated and SAFE",
                      "frequency_Hz", f, tuple(curves), "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0),
                      panels=len(modes), panel_titles=tuple(f"m = {m}" for m in modes))


@register("plate-mode-shapes")
def plate_mode_shapes(belt=TABLE_1, frequency=500.0, *, modes=(0, 2, 4, 6), elements=40, edges=None):
    """The w of root 1 of each mode across the width by SAFE, beside P1's shape (42), under the tyre's edges.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    frequency : float, optional
        The frequency [Hz], > 0; 500 Hz by default.
    modes : sequence of int, optional
        Mode orders m >= 0, one panel each; 0, 2, 4, 6 by default.
    elements : int, optional
        SAFE's elements across the width, ``>= 2``; 40 by default.
    edges : optional
        SAFE's edges (:func:`tyrewave.safe.wavenumbers`); None (default) for the sidewall spring
        :func:`tyrewave.safe.static_sidewall_spring` on both edges, rotation free.

    Returns
    -------
    FigureSpec
        Against y / b [-], a panel per mode: P1's shape (42) (thin black) and SAFE's w [-] (wide grey), SAFE's
        scaled so that its projection on P1's shape has the coefficient 1, and its real part taken.
    """
    edges = _safe.static_sidewall_spring(belt) if edges is None else edges
    wv = _safe.waves(2 * np.pi * float(frequency), belt, elements=elements, edges=edges)
    y = wv.y
    weights = _safe.node_weights(y)
    curves = []
    for panel, m in enumerate(modes):
        psi = _crossbelt.mode_shape(y, belt, m=m)
        s = wv.w[_safe.mode_index(wv, belt, m=m)[0][0]]
        s = s * np.sum(weights * psi**2) / (s @ (weights * psi))  # its projection on P1's shape: 1
        curves += [Curve(f"m = {m}, P1 (42)", "-", psi, style(SOLID, "black", 1.0), panel),
                   Curve(f"m = {m}, SAFE", "-", s.real, style(SOLID, "0.6", 3.0), panel)]
    return FigureSpec("plate-mode-shapes", "Cross-belt shapes under sidewall springs (SAFE) and P1's shapes",
                      "y_per_width", y / belt.width, tuple(curves), "y / b [-]", "w [-]", xscale="linear",
                      yscale="linear", panels=len(modes), panel_titles=tuple(f"m = {m}" for m in modes))


@register("plate-P1-10")
def plate_fig10(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0, modes=(0, 2, 4, 6)):
    """P1 Figure 10 by the plate strip (``form="plate"``): Re k of root 1 (solid) and root 2 (dashed) per mode.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz at 200 points by default.
    sidewall_stiffness : complex, optional
        K_s of one sidewall [N/m^2], projected on each mode as P1 (46) does; 0 (guided edges) by default.
    modes : sequence of int, optional
        Mode orders m >= 0.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f, n=200)
    w = 2 * np.pi * f
    curves = []
    for m in modes:
        curves += mode_roots(_belt.wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, form="plate"), m)
    return FigureSpec("plate-P1-10", "Real wavenumber roots of the plate strip", "frequency_Hz", f, tuple(curves),
                      "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0))


@register("plate-P1-10-edges")
def plate_fig10_edges(belt=TABLE_1, f=None, *, edges=None, modes=(0, 2, 4, 6), elements=40):
    """P1 Figure 10 by SAFE under the tyre's edges: Re k of root 1 (solid) and root 2 (dashed) of each pattern.

    Parameters
    ----------
    belt, f
        As for :func:`plate_fig10` (the belt; frequencies [Hz] > 0).
    edges : optional
        SAFE's edges (:func:`tyrewave.safe.wavenumbers`); None (default) for the sidewall spring
        :func:`tyrewave.safe.static_sidewall_spring` on both edges, rotation free.
    modes : sequence of int, optional
        Mode orders m >= 0: the SAFE patterns most like P1's shapes (:func:`tyrewave.safe.mode_index`).
    elements : int, optional
        SAFE's elements across the width, ``>= 2``; 40 by default.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f, n=200)
    edges = _safe.static_sidewall_spring(belt) if edges is None else edges
    wv = _safe.waves(2 * np.pi * f, belt, elements=elements, edges=edges)
    curves = []
    for m in modes:
        curves += mode_roots(_safe.mode_wavenumbers(wv, belt, m=m), m)
    return FigureSpec("plate-P1-10-edges", "Real wavenumber roots of the belt held by sidewall springs (SAFE)",
                      "frequency_Hz", f, tuple(curves), "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0))


@register("plate-P1-11-edges")
def plate_fig11_edges(belt=TABLE_1, f=None, *, edges=None, modes=(0, 2, 4, 6), elements=40):
    """P1 Figure 11 by SAFE under the tyre's edges: the modal input mobility per width ``b w_dot_m(0) / F_0``.

    Parameters
    ----------
    belt, f
        As for :func:`plate_fig10` (the belt; frequencies [Hz] > 0, 10 Hz - 10 kHz at 200 points by default).
    edges : optional
        SAFE's edges (:func:`tyrewave.safe.modal_mobility`); None (default) for the sidewall spring
        :func:`tyrewave.safe.static_sidewall_spring` on both edges, rotation free.
    modes : sequence of int, optional
        Mode orders m >= 0: the load of P1's shape (42) and the response projected on it.
    elements : int, optional
        SAFE's elements across the width, ``>= 2``; 40 by default.

    Returns
    -------
    FigureSpec
        ``|b w_dot_m(0) / F_0|`` [m s^-1 / (N m^-1)] against frequency [Hz], per mode: SAFE under the edges (the
        mode's line style and grey, P1 Figure 11's) over the plate strip between guided edges,
        :func:`tyrewave.crossbelt.modal_mobility` with ``form="plate"`` (the same line style, wide and light).
    """
    f = spectrum_axis(f, n=200)
    w = 2 * np.pi * f
    edges = _safe.static_sidewall_spring(belt) if edges is None else edges
    curves = []
    for m in modes:
        ls, grey = MODE_STYLES.get(m, (SHORT_DASH, "0.5"))
        curves += [Curve(f"m = {m}, plate (guided)", "m/s/(N/m)",
                         np.abs(_crossbelt.modal_mobility(w, belt, m=m, form="plate")), style(ls, "0.75", 3.0)),
                   Curve(f"m = {m}, SAFE", "m/s/(N/m)",
                         np.abs(_safe.modal_mobility(w, belt, m=m, elements=elements, edges=edges)), style(ls, grey))]
    return FigureSpec("plate-P1-11-edges", "Modal input mobility per width of the belt held by sidewall springs (SAFE)",
                      "frequency_Hz", f, tuple(curves), "Frequency [Hz]",
                      "Mobility per width [m s$^{-1}$ / (N m$^{-1}$)]", ylim=(1e-7, 1e-2))
