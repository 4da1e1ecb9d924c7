"""Figures of the chapter "The coupled tyre" (P2 section 4): the belt on its sidewalls."""

import numpy as np

from .. import coupled as _coupled
from .. import crossbelt as _crossbelt
from .. import sidewall as _sidewall
from ..parameters import BAR, BELT_WAVE_SPEED, SIDEWALL_TABLE_1, TABLE_1
from ._spec import (DASH_DOT, DASHED, DOTTED, MODE_STYLES, SHORT_DASH, SOLID, Curve, FigureSpec, register,
                    spectrum_axis, style)
from .crossbelt import mode_roots

__all__ = ["gap_band", "coupled_sidewall_stiffness", "p2_fig17", "p2_fig18", "coupled_mobility", "coupled_methods"]

_MOBILITY = "Mobility per width [m s$^{-1}$ / (N m$^{-1}$)]"


def gap_band(sidewall):
    """The shaded band of the spectra of P2 sections 4-5: where neither sidewall model holds.

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`).

    Returns
    -------
    tuple
        One band ``(f_low, f_high, label)`` [Hz], from :func:`tyrewave.coupled.gap_frequencies`.
    """
    lo, hi = _coupled.gap_frequencies(sidewall)
    return ((lo, hi, "neither sidewall model holds (P2 section 1)"),)


@register("coupled-K")
def coupled_sidewall_stiffness(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None):
    """|K_s| the belt's m = 0 wave sees, both sidewall models across the ring frequency, with the gap shaded.

    Solid: the model the coupled belt uses (the switch at the ring frequency, the belt's own
    wavenumber above it). Dotted: the curved model (27) carried on above, and the straight
    sidewall carried down below, where they do not hold; dashed: P2's straight sidewall in the
    tension limit under a 100 m/s belt wave (Figures 7, 8, 14).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz by default.

    Returns
    -------
    FigureSpec
        |K_s| [N/m^2] of :func:`tyrewave.coupled.sidewall_stiffness` by model.
    """
    f = spectrum_axis(f, 10.0, 5000.0, 400)
    w = 2 * np.pi * f
    f_lo = _coupled.gap_frequencies(sidewall)[0]
    part = f >= f_lo / 2
    below = np.abs(_coupled.sidewall_stiffness(w, belt, sidewall, model="below"))
    above = np.full(f.shape, np.nan)
    above[part] = np.abs(_coupled.sidewall_stiffness(w[part], belt, sidewall, model="above"))
    paper = np.full(f.shape, np.nan)
    paper[part] = np.abs(_sidewall.tension_limit_stiffness(w[part], sidewall, belt_wave_speed=BELT_WAVE_SPEED)[0])
    used = np.abs(_coupled.sidewall_stiffness(w, belt, sidewall))
    straightened = _sidewall.above_ring_frequency(w, sidewall)
    curves = (
        Curve("K_s used by the coupled belt", "N/m^2", used, style(SOLID)),
        Curve("curved sidewall (27), carried above the ring frequency", "N/m^2",
              np.where(straightened, below, np.nan), style(DOTTED, "0.35")),
        Curve("straight sidewall at the belt's wavenumber, carried below", "N/m^2",
              np.where(straightened, np.nan, above), style(DASH_DOT, "0.35")),
        Curve(f"P2: tension limit, belt wave {BELT_WAVE_SPEED:g} m/s", "N/m^2", paper, style(DASHED, "0.5")),
    )
    return FigureSpec("coupled-K", "The sidewall stiffness the belt sees", "frequency_Hz", f, curves,
                      "Frequency [Hz]", "|K_s| [N/m$^2$]", ylim=(1e4, 1e9), bands=gap_band(sidewall))


@register("P2-17")
def p2_fig17(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, modes=(0, 2, 4, 6), **options):
    """P2 Figure 17: Re k of root 1 (solid) and root 2 (dashed), m = 0, 2, 4, 6, belt on its sidewalls.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz by default.
    modes : sequence of int, optional
        Cross-belt mode orders m >= 0.
    **options
        The options of :func:`tyrewave.coupled.wavenumbers` (sidewall model, belt wave speed, ...).

    Returns
    -------
    FigureSpec
        |Re k| [rad/m] of roots 1 and 2 per mode, the gap between the sidewall models shaded.
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    curves = []
    for m in modes:
        curves += mode_roots(_coupled.wavenumbers(w, belt, sidewall, m=m, **options), m)
    return FigureSpec("P2-17", "Real wavenumber roots of a tensioned belt with sidewalls", "frequency_Hz", f,
                      tuple(curves), "Frequency [Hz]", "Re k [rad/m]", ylim=(0.1, 1000.0),
                      bands=gap_band(sidewall))


@register("P2-18")
def p2_fig18(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, modes=(0, 2, 4, 6), method="integral", **options):
    """P2 Figure 18: input mobility moduli of the line-excited belt on its sidewalls, m = 0, 2, 4, 6.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz by default.
    modes : sequence of int, optional
        Cross-belt mode orders m >= 0.
    method : {"integral", "roots"}, optional
        Above the ring frequency the exact solution (``"integral"``, default) or the fast one
        (:func:`tyrewave.coupled.input_mobility`).
    **options
        Further options of :func:`tyrewave.coupled.input_mobility`.

    Returns
    -------
    FigureSpec
        Mobility per width [m s^-1 / (N m^-1)] per mode.
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    curves = tuple(
        Curve(f"m = {m}", "m/s/(N/m)", np.abs(_coupled.input_mobility(w, belt, sidewall, m=m, method=method,
                                                                      **options)),
              style(*MODE_STYLES.get(m, (SOLID, "0.5"))))
        for m in modes
    )
    return FigureSpec("P2-18", "Input mobilities of a line-excited belt with sidewalls", "frequency_Hz", f,
                      curves, "Frequency [Hz]", _MOBILITY, ylim=(1e-8, 1e-2), bands=gap_band(sidewall))


@register("coupled-Y")
def coupled_mobility(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1, m=0, pressure_bar=None):
    """Input mobility of mode m of the belt on its sidewalls beside the belt alone (the tyre explorer).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    m : int, optional
        Cross-belt mode order, >= 0.
    pressure_bar : float, optional
        Inflation pressure [bar], >= 0, acting on belt and sidewall alike
        (:func:`tyrewave.coupled.at_pressure`); by default the belt and sidewall as given.

    Returns
    -------
    FigureSpec
        Modulus and real part of the coupled mobility and the modulus of the belt's alone (P1 (47))
        [m s^-1 / (N m^-1)].
    """
    f = spectrum_axis(f)
    w = 2 * np.pi * f
    if pressure_bar is not None:
        belt, sidewall = _coupled.at_pressure(belt, sidewall, pressure_bar * BAR)
    y = _coupled.input_mobility(w, belt, sidewall, m=m)
    unit = "m/s/(N/m)"
    curves = (
        Curve(f"input mobility modulus, m = {m}, with sidewalls", unit, np.abs(y), style(SOLID)),
        Curve(f"input mobility real part, m = {m}, with sidewalls", unit, y.real, style(SHORT_DASH)),
        Curve(f"input mobility modulus, m = {m}, belt alone (P1)", unit,
              np.abs(_crossbelt.modal_mobility(w, belt, m=m)), style(DASH_DOT, "0.45")),
    )
    return FigureSpec("coupled-Y", f"Input mobility of mode m = {m} with and without sidewalls", "frequency_Hz", f,
                      curves, "Frequency [Hz]", _MOBILITY, ylim=(1e-8, 1e-2))


@register("coupled-methods")
def coupled_methods(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1):
    """The two solutions of the line-excited belt on its straightened sidewalls, side by side.

    ``"integral"``: the sidewall taken at every wavenumber of the belt's response (exact);
    ``"roots"``: the sidewall at the belt wave's own wavenumber, for both waves (fast); and P2's
    choice, the sidewall under a 100 m/s belt wave.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; the ring frequency to 5 kHz (120 points) by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.

    Returns
    -------
    FigureSpec
        Panel 0: |input mobility| [m s^-1 / (N m^-1)]; panel 1: |a_3 / a_2| at pi R [-].
    """
    f = spectrum_axis(f, float(_sidewall.ring_frequency(sidewall)), 5000.0, 120)
    w = 2 * np.pi * f
    unit = "m/s/(N/m)"
    Yi = _coupled.input_mobility(w, belt, sidewall, model="above", method="integral")
    Yr = _coupled.input_mobility(w, belt, sidewall, model="above")
    Yc = _coupled.input_mobility(w, belt, sidewall, model="above", belt_wave_speed=BELT_WAVE_SPEED)

    def att(**kw):
        return np.abs(_coupled.attenuation(w, belt, sidewall, model="above", **kw))
    curves = (
        Curve("input mobility, integral (exact)", unit, np.abs(Yi), style(SOLID)),
        Curve("input mobility, roots (fixed point)", unit, np.abs(Yr), style(DASHED)),
        Curve(f"input mobility, roots, belt wave {BELT_WAVE_SPEED:g} m/s (P2)", unit, np.abs(Yc),
              style(DOTTED, "0.45")),
        Curve("a3 / a2, integral (exact)", "-", att(method="integral"), style(SOLID), panel=1),
        Curve("a3 / a2, roots (fixed point)", "-", att(method="roots"), style(DASHED), panel=1),
        Curve(f"a3 / a2, roots, belt wave {BELT_WAVE_SPEED:g} m/s (P2)", "-",
              att(method="roots", belt_wave_speed=BELT_WAVE_SPEED), style(DOTTED, "0.45"), panel=1),
    )
    return FigureSpec("coupled-methods", "Two solutions of the belt on its straightened sidewalls", "frequency_Hz", f,
                      curves, "Frequency [Hz]", "|Y| [m s$^{-1}$ / (N m$^{-1}$)], |a$_3$ / a$_2$| [-]", panels=2,
                      panel_titles=("input mobility per width", "a3 / a2 at half the circumference"),
                      panel_ylabels=("|Y| [m s$^{-1}$ / (N m$^{-1}$)]", "|a$_3$ / a$_2$| [-]"))
