"""Figures of the chapter "Dispersion" (P1 sections 2.2-2.3): the belt's wavenumbers and phase speeds."""

from dataclasses import replace

import numpy as np

from .. import belt as _belt
from ..analysis import travelling
from ..parameters import TABLE_1
from ._spec import DASH_DOT, DASHED, DOTTED, SOLID, Curve, FigureSpec, register, spectrum_axis, style

__all__ = ["p1_fig4", "p1_fig6", "phase_speed_where_travelling"]


@register("P1-4")
def p1_fig4(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0):
    """P1 Figure 4: wavenumbers of a belt without sidewall, with and without tension, P1 (17).

    Curves [rad/m] against frequency [Hz]: root 1 real, no tension; root 2 imaginary
    (magnitude), no tension; root 2 real, with tension (P1: "with or without"); root 1 real,
    with tension.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default. It supplies the tension.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz (:func:`tyrewave.figures.frequency_axis`) by default.
    sidewall_stiffness : float, optional
        Winkler stiffness of the sidewalls K [N/m^2], >= 0; 0 (no sidewall) by default.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    k0 = _belt.wavenumbers(w, replace(belt, tension=0.0), sidewall_stiffness=sidewall_stiffness)
    kt = _belt.wavenumbers(w, belt, sidewall_stiffness=sidewall_stiffness)
    curves = (
        Curve("root 1, real, no tension", "rad/m", np.abs(k0[:, 0].real), style(DASHED)),
        Curve("root 2, imaginary, no tension", "rad/m", np.abs(k0[:, 1].imag), style(DOTTED)),
        Curve("root 2, real, with tension", "rad/m", np.abs(kt[:, 1].real), style(DASH_DOT)),
        Curve("root 1, real, with tension", "rad/m", np.abs(kt[:, 0].real), style(SOLID)),
    )
    return FigureSpec(
        "P1-4", "Wavenumbers for a belt without a sidewall", "frequency_Hz", f, curves,
        "Frequency [Hz]", "Wavenumber [rad/m]", ylim=(0.1, 1000.0),
    )


def phase_speed_where_travelling(k, omega):
    """Phase speed omega / Re k where a root travels (Re k > |Im k|), NaN elsewhere.

    Parameters
    ----------
    k : array_like of complex
        Wavenumbers [rad/m] of one root, shape of ``omega``.
    omega : array_like
        Angular frequencies [rad/s].

    Returns
    -------
    ndarray of float
        The phase speed [m/s] where the root travels (:func:`tyrewave.analysis.travelling`), NaN
        where it is evanescent, so that a figure draws it only where it is a wave.
    """
    k = np.asarray(k)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(travelling(k), omega / k.real, np.nan)


@register("P1-6")
def p1_fig6(belt=TABLE_1, f=None, *, sidewall_stiffness=0.0):
    """P1 Figure 6: phase speeds of the travelling waves [m/s].

    Root 1 without and with tension, root 2 (with or without tension). A root is drawn only
    where it travels, ``Re k > |Im k|`` (:func:`phase_speed_where_travelling`).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz (:func:`tyrewave.figures.frequency_axis`) by default.
    sidewall_stiffness : float, optional
        Winkler stiffness of the sidewalls K [N/m^2], >= 0; 0 (no sidewall) by default.

    Returns
    -------
    FigureSpec
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    k0 = _belt.wavenumbers(w, replace(belt, tension=0.0), sidewall_stiffness=sidewall_stiffness)
    kt = _belt.wavenumbers(w, belt, sidewall_stiffness=sidewall_stiffness)
    curves = (
        Curve("root 1, real, no tension", "m/s", phase_speed_where_travelling(k0[:, 0], w), style(DASHED)),
        Curve("root 1, real, with tension", "m/s", phase_speed_where_travelling(kt[:, 0], w), style(SOLID)),
        Curve("root 2, real, with tension", "m/s", phase_speed_where_travelling(kt[:, 1], w), style(DASH_DOT)),
    )
    return FigureSpec(
        "P1-6", "Phase speeds of travelling waves", "frequency_Hz", f, curves,
        "Frequency [Hz]", "Phase speed [m/s]", yscale="linear", ylim=(0.0, 400.0),
    )
