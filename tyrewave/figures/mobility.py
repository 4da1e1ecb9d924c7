"""Figures of the chapter "Mobility" (P1 section 3): the belt's input and transfer mobility."""

import numpy as np

from .. import belt as _belt
from .. import crossbelt as _crossbelt
from ..parameters import TABLE_1
from ._spec import DASH_DOT, DASHED, DOTTED, SHORT_DASH, SOLID, Curve, FigureSpec, register, spectrum_axis, style
from ._spec import with_styles

__all__ = ["p1_fig8"]


@register("P1-8")
def p1_fig8(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0, distance=1.0, asymptotes=False, modes=(2, 4)):
    """P1 Figure 8: input mobility modulus and real part (m = 0), transfer at 1 m for m = 0, 2, 4.

    Mobility per width [m s^-1 / (N m^-1)], P1 (34); the modal transfer mobilities of
    ``modes`` are ``b w_dot_m(x) / F_0`` of a point force on the midline, P1 (47)-(49).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz (:func:`tyrewave.figures.frequency_axis`) by default.
    sidewall_stiffness : float, optional
        Winkler stiffness of the sidewalls K [N/m^2], >= 0; 0 (no sidewall) by default.
    distance : float, optional
        Distance x of the transfer mobilities from the force [m], >= 0; 1 m as in P1.
    asymptotes : bool, optional
        Draw the string, bending and shear mobilities (35)-(37) too (grey).
    modes : sequence of int, optional
        Cross-belt modes m > 0 whose transfer mobility is drawn, at most three; P1's 2 and 4.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    y0 = _belt.input_mobility(w, belt, sidewall_stiffness=sidewall_stiffness)
    yx = _belt.transfer_mobility(w, belt, distance, sidewall_stiffness=sidewall_stiffness)
    unit = "m/s/(N/m)"
    curves = [
        Curve("input mobility modulus, m = 0", unit, np.abs(y0), style(DASHED)),
        Curve("input mobility real part, m = 0", unit, y0.real, style(SHORT_DASH)),
        Curve(f"transfer mobility modulus at {distance:g} m, m = 0", unit, np.abs(yx), style(SOLID)),
    ]
    for m, ls in with_styles(modes, (DASH_DOT, DASHED, DOTTED), "modes"):
        ym = _crossbelt.modal_mobility(w, belt, distance, m=m, sidewall_stiffness=sidewall_stiffness)
        curves.append(Curve(f"transfer mobility modulus at {distance:g} m, m = {m}", unit, np.abs(ym),
                            style(ls, color="0.45")))
    if asymptotes:
        def grey(ls):
            return style(ls, color="0.55", lw=1.0)
        if belt.tension > 0:
            curves.append(Curve("string asymptote (35)", unit, np.abs(_belt.string_mobility(w, belt)), grey(DOTTED)))
        curves.append(Curve("bending asymptote (36)", unit, np.abs(_belt.bending_mobility(w, belt)), grey(DASH_DOT)))
        if np.isfinite(belt.shear_stiffness):
            curves.append(Curve("shear asymptote (37)", unit, np.abs(_belt.shear_mobility(w, belt)), grey(SHORT_DASH)))
    return FigureSpec(
        "P1-8", "Input and transfer mobility per width of the belt", "frequency_Hz", f,
        tuple(curves), "Frequency [Hz]", "Mobility per width [m s$^{-1}$ / (N m$^{-1}$)]",
        ylim=(1e-10, 1e-2),
    )
