"""Figures of the chapter "Cross-belt modes" (P1 section 4): mode shapes, roots and modal mobilities."""

import numpy as np

from .. import belt as _belt
from .. import crossbelt as _crossbelt
from ..parameters import TABLE_1
from ._spec import (DASH_DOT, DASHED, DOTTED, MODE_GREYS, MODE_STYLES, SHORT_DASH, SOLID, Curve, FigureSpec,
                    register, spectrum_axis, style, with_styles)

__all__ = ["p1_fig9", "p1_fig10", "p1_fig11", "mode_roots", "plate_roots"]


def mode_roots(k, m):
    """The two curves of one mode in a wavenumber figure: Re k of root 1 (solid) and root 2 (dashed).

    Parameters
    ----------
    k : ndarray of complex, shape (n, 2)
        Roots 1 and 2 [rad/m] at n frequencies (:func:`tyrewave.belt.wavenumbers`).
    m : int
        The cross-belt mode order, which sets the grey (:data:`tyrewave.figures.MODE_GREYS`).

    Returns
    -------
    tuple of Curve
        ``|Re k|`` of root 1 and of root 2 [rad/m].
    """
    colour = MODE_GREYS.get(m, "0.5")
    return (Curve(f"m = {m}, root 1", "rad/m", np.abs(k[:, 0].real), style(SOLID, colour)),
            Curve(f"m = {m}, root 2", "rad/m", np.abs(k[:, 1].real), style(DASHED, colour)))


@register("P1-9")
def p1_fig9(belt=TABLE_1, modes=(0, 1, 2, 3, 4), n=201):
    """P1 Figure 9: cross-belt mode shapes against y / b, P1 (42).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default (it sets the width b).
    modes : sequence of int, optional
        Mode orders m >= 0, at most five; P1's 0 to 4.
    n : int, optional
        Points across the width.

    Returns
    -------
    FigureSpec
        The shapes w_m(y) of :func:`tyrewave.crossbelt.mode_shape` [-] against y / b [-].
    """
    y = np.linspace(-belt.width / 2, belt.width / 2, n)
    styles = (SOLID, DASHED, DASH_DOT, DOTTED, SHORT_DASH)
    curves = tuple(
        Curve(f"m = {m}", "-", _crossbelt.mode_shape(y, belt, m=m), style(ls, "black" if m % 2 == 0 else "0.45"))
        for m, ls in with_styles(modes, styles, "modes")
    )
    return FigureSpec("P1-9", "Belt modal deformation patterns across the width", "y_per_width", y / belt.width,
                      curves, "y / b [-]", "mode shape w_m(y), P1 (42) [-]", xscale="linear", yscale="linear",
                      ylim=(-1.1, 1.1))


@register("P1-10")
def p1_fig10(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0, modes=(0, 2, 4, 6)):
    """P1 Figure 10: real part of root 1 (solid) and root 2 (dashed) for m = 0, 2, 4, 6, no sidewall, P1 (44).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz (:func:`tyrewave.figures.frequency_axis`) by default.
    sidewall_stiffness : float, optional
        Winkler stiffness of the sidewalls K [N/m^2], >= 0; 0 (no sidewall) by default.
    modes : sequence of int, optional
        Mode orders m >= 0.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    curves = []
    for m in modes:
        curves += mode_roots(_belt.wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness), m)
    return FigureSpec("P1-10", "Real wavenumber roots for a tensioned belt with no sidewall", "frequency_Hz", f,
                      tuple(curves), "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0))


@register("P1-11")
def p1_fig11(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0, modes=(0, 2, 4, 6)):
    """P1 Figure 11: modal input mobility modulus per width ``b w_dot_m(0) / F_0``, m = 0, 2, 4, 6, P1 (47)-(49).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz (:func:`tyrewave.figures.frequency_axis`) by default.
    sidewall_stiffness : float, optional
        Winkler stiffness of the sidewalls K [N/m^2], >= 0; 0 (no sidewall) by default.
    modes : sequence of int, optional
        Mode orders m >= 0.

    Returns
    -------
    FigureSpec
        Mobility per width [m s^-1 / (N m^-1)] against frequency [Hz].
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    curves = tuple(
        Curve(f"m = {m}", "m/s/(N/m)",
              np.abs(_crossbelt.modal_mobility(w, belt, m=m, sidewall_stiffness=sidewall_stiffness)),
              style(*MODE_STYLES.get(m, (SHORT_DASH, "0.5"))))
        for m in modes
    )
    return FigureSpec("P1-11", "Input mobility modulus per width for a tensioned belt without a sidewall",
                      "frequency_Hz", f, curves, "Frequency [Hz]",
                      "Mobility per width [m s$^{-1}$ / (N m$^{-1}$)]", ylim=(1e-7, 1e-2))


@register("plate-roots")
def plate_roots(belt=TABLE_1, f=None, *, m=2, twist_stiffness=0.0):
    """Real part of root 1 (solid) and root 2 (dashed) of cross-belt mode m of the exact plate strip.

    The orthotropic Mindlin plate under P1's mode shapes (42), with an optional twist stiffness D_xy
    (not in the papers): :func:`tyrewave.crossbelt.plate_wavenumbers`. With twist the plate has a third
    root pair, the psi_y wave (root 3), which comes down from ``k = inf`` as D_xy grows; it is not drawn
    (it is infinite without twist and above 1000 rad/m for a few N m over most of the band).

    Parameters
    ----------
    belt, f
        As for :func:`p1_fig10`: the belt (P1 Table 1 by default) and the frequencies [Hz], > 0.
    m : int, optional
        Cross-belt mode order, an integer >= 0; 2 by default.
    twist_stiffness : float, optional
        D_xy [N m], finite and >= 0; 0 (P1 (38)) by default.

    Returns
    -------
    FigureSpec
        ``|Re k|`` of roots 1 and 2 [rad/m] against frequency [Hz].
    """
    f = spectrum_axis(f)
    k = _crossbelt.plate_wavenumbers(2 * np.pi * f, belt, m=m, twist_stiffness=twist_stiffness)
    curves = (Curve("plate, root 1", "rad/m", np.abs(k[:, 0].real), style(SOLID)),
              Curve("plate, root 2", "rad/m", np.abs(k[:, 1].real), style(DASHED)))
    return FigureSpec("plate-roots", "Real wavenumber roots of a cross-belt mode of the plate strip", "frequency_Hz",
                      f, curves, "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0))
