"""Figures of the chapter "The tyre test" (P2 section 5): accelerance, attenuation and transmission to the hub."""

from dataclasses import replace

import numpy as np

from .. import coupled as _coupled
from ..parameters import BAR, HUB_MASS, MEASURED_PAD_STIFFNESS, PAD_DIAMETER, PAD_MASS, SIDEWALL_TABLE_1, TABLE_1
from ._spec import (DASH_DOT, DASHED, DOTTED, PRESSURE_STYLES, SHORT_DASH, SOLID, Curve, FigureSpec, register,
                    spectrum_axis, style)
from .coupled import gap_band

__all__ = ["p2_fig20", "p2_attenuation", "p2_hub", "p2_fig21", "p2_fig22", "p2_fig23", "p2_fig24", "p2_fig25",
           "tyre_transmission"]


@register("P2-20")
def p2_fig20(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pad_mass=PAD_MASS, pad_diameter=PAD_DIAMETER,
             **options):
    """Predicted counterpart of P2 Figure 20: |input accelerance| of the pad on the infinite belt.

    With the stiffness lines ``omega^2 / K`` of the model's two local-stiffness estimates and of
    the stiffness P2 measured (3.16e5 N/m), and the mass line of the pad with the belt under it.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pad_mass : float, optional
        Mass of the pad with the belt under it [kg], > 0; the rig's 0.66 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's 0.15 m by default.
    **options
        Further options of :func:`tyrewave.coupled.input_accelerance`.

    Returns
    -------
    FigureSpec
        |a_1 / F| [m s^-2 / N] and the stiffness and mass lines.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    A = _coupled.input_accelerance(w, belt, sidewall, pad_mass=pad_mass, pad_diameter=pad_diameter, **options)
    local = _coupled.local_stiffness(belt, sidewall, pad_diameter=pad_diameter)

    def grey(ls):
        return style(ls, "0.55", 1.0)
    curves = (
        Curve("model: pad on the infinite belt", "m/s^2/N", np.abs(A), style(SOLID)),
        Curve("omega^2 / K, belt's local stiffness", "m/s^2/N", w**2 / local["belt"], grey(DASHED)),
        Curve("omega^2 / K, sidewalls under the pad 2 b_p K_s", "m/s^2/N", w**2 / local["sidewalls"], grey(DASH_DOT)),
        Curve(f"omega^2 / K, measured {MEASURED_PAD_STIFFNESS:.3g} N/m (P2)".replace("e+0", "e"), "m/s^2/N",
              w**2 / MEASURED_PAD_STIFFNESS, grey(DOTTED)),
        Curve(f"1 / m, pad with belt {pad_mass:g} kg", "m/s^2/N", np.full(f.shape, 1 / pad_mass), grey(SHORT_DASH)),
    )
    return FigureSpec("P2-20", "Input accelerance of the tyre under the pad (predicted)", "frequency_Hz", f,
                      curves, "Frequency [Hz]", "|a$_1$ / F| [m s$^{-2}$ / N]", ylim=(1e-3, 1e2),
                      bands=gap_band(sidewall))


def _pressure_curves(make, pressures_bar, unit):
    def pressure_style(p):
        return style(PRESSURE_STYLES.get(float(p), SOLID), "black" if float(p) in PRESSURE_STYLES else "0.5")
    return tuple(Curve(f"{p:g} bar", unit, make(p), pressure_style(p)) for p in pressures_bar)


#: The titles of the predicted and theoretical figures of P2 section 5, by id.
_TITLES = {
    "P2-21": "Attenuation around the belt a3/a2, 2 bar (predicted)",
    "P2-22": "Attenuation around the belt a3/a2 against pressure (predicted for Figure 22)",
    "P2-23": "Theoretical attenuation around the belt a3/a2",
    "P2-24": "Acceleration ratio from the pad to the hub a4/a1 (predicted)",
    "P2-25": "Theoretical acceleration ratio from the pad to the hub a4/a1",
}


def p2_attenuation(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pressures_bar=(0.0, 1.0, 2.0, 3.0),
                   fig_id="P2-23", distance=None, **options):
    """P2 Figure 23 (and the predicted 21, 22): |a_3 / a_2| around the infinite belt against pressure.

    Pressure acts on the belt's tensions and the sidewall alike (:func:`tyrewave.coupled.at_pressure`).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressures_bar : sequence of float, optional
        Inflation pressures [bar], >= 0, one curve each.
    fig_id : str, optional
        The id the spec carries: "P2-21", "P2-22" or "P2-23".
    distance : float, optional
        Distance of a_3 from the pad round the belt [m]; half the circumference pi R by default.
    **options
        Further options of :func:`tyrewave.coupled.attenuation`.

    Returns
    -------
    FigureSpec
        |a_3 / a_2| [-] per pressure.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f

    def ratio(p):
        b, s = _coupled.at_pressure(belt, sidewall, p * BAR)
        return np.abs(_coupled.attenuation(w, b, s, distance=distance, **options))

    return FigureSpec(fig_id, _TITLES.get(fig_id, "Attenuation around the belt a3/a2"), "frequency_Hz", f,
                      _pressure_curves(ratio, pressures_bar, "-"), "Frequency [Hz]", "|a$_3$ / a$_2$| [-]",
                      ylim=(1e-4, 3.0), bands=gap_band(sidewall))


def p2_hub(sidewall=SIDEWALL_TABLE_1, f=None, *, pressures_bar=(0.0, 2.0), fig_id="P2-25", hub_mass=HUB_MASS,
           pad_diameter=PAD_DIAMETER, **options):
    """P2 Figure 25 (and the predicted 24): |a_4 / a_1|, hub per pad acceleration, (65)-(66).

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressures_bar : sequence of float, optional
        Inflation pressures [bar], >= 0, one curve each.
    fig_id : str, optional
        The id the spec carries: "P2-24" or "P2-25".
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's 0.15 m by default.
    **options
        Further options of :func:`tyrewave.coupled.hub_acceleration_ratio`.

    Returns
    -------
    FigureSpec
        |a_4 / a_1| [-] per pressure.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f

    def ratio(p):
        s = replace(sidewall, pressure=p * BAR)
        return np.abs(_coupled.hub_acceleration_ratio(w, s, hub_mass=hub_mass, pad_diameter=pad_diameter,
                                                      **options))

    return FigureSpec(fig_id, _TITLES.get(fig_id, "Acceleration ratio a4/a1"), "frequency_Hz", f,
                      _pressure_curves(ratio, pressures_bar, "-"), "Frequency [Hz]", "|a$_4$ / a$_1$| [-]",
                      ylim=(1e-4, 30.0), bands=gap_band(sidewall))


_AS_P2_ATTENUATION = """
    Parameters
    ----------
    **kwargs
        The parameters of :func:`p2_attenuation` other than ``pressures_bar`` and ``fig_id``.

    Returns
    -------
    FigureSpec
    """
_AS_P2_HUB = _AS_P2_ATTENUATION.replace("p2_attenuation", "p2_hub")


@register("P2-21")
def p2_fig21(**kwargs):
    return p2_attenuation(pressures_bar=(2.0,), fig_id="P2-21", **kwargs)


@register("P2-22")
def p2_fig22(**kwargs):
    return p2_attenuation(pressures_bar=(0.0, 1.0, 1.5, 3.0), fig_id="P2-22", **kwargs)


@register("P2-23")
def p2_fig23(**kwargs):
    return p2_attenuation(pressures_bar=(0.0, 1.0, 2.0, 3.0), fig_id="P2-23", **kwargs)


@register("P2-24")
def p2_fig24(**kwargs):
    return p2_hub(pressures_bar=(0.0, 1.0, 2.0), fig_id="P2-24", **kwargs)


@register("P2-25")
def p2_fig25(**kwargs):
    return p2_hub(pressures_bar=(0.0, 2.0), fig_id="P2-25", **kwargs)


p2_fig21.__doc__ = "Predicted counterpart of P2 Figure 21: |a_3 / a_2| at 2 bar.\n" + _AS_P2_ATTENUATION
p2_fig22.__doc__ = ("Predicted counterpart of P2 Figure 22: |a_3 / a_2| at the measured pressures 0, 1, 1.5, "
                    "3 bar.\n" + _AS_P2_ATTENUATION)
p2_fig23.__doc__ = "P2 Figure 23: theoretical |a_3 / a_2| at 0, 1, 2, 3 bar.\n" + _AS_P2_ATTENUATION
p2_fig24.__doc__ = ("Predicted counterpart of P2 Figure 24: |a_4 / a_1| at the measured pressures 0, 1, 2 bar.\n"
                    + _AS_P2_HUB)
p2_fig25.__doc__ = "P2 Figure 25: theoretical |a_4 / a_1| at 0 and 2 bar.\n" + _AS_P2_HUB


@register("tyre-transmission")
def tyre_transmission(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1, pressure_bar=2.0, hub_mass=HUB_MASS,
                      pad_diameter=PAD_DIAMETER, method="integral"):
    """Around the belt and to the hub at one pressure: |a_3 / a_2|, |a_4 / a_1| (66) and the whole belt's hub force.

    The hub explorer's figure (with the fast ``method="roots"`` for a_3 / a_2).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    pressure_bar : float, optional
        Inflation pressure [bar], >= 0, on belt and sidewall alike (:func:`tyrewave.coupled.at_pressure`).
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's 0.15 m by default.
    method : {"integral", "roots"}, optional
        The solution for a_3 / a_2 (:func:`tyrewave.coupled.attenuation`).

    Returns
    -------
    FigureSpec
        Two panels of ratios [-]: a_3 / a_2 round the belt; a_4 / a_1 and F_hub / F to the hub.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    b, s = _coupled.at_pressure(belt, sidewall, pressure_bar * BAR)
    curves = (
        Curve("a3 / a2 around the belt (infinite belt)", "-", np.abs(_coupled.attenuation(w, b, s, method=method)),
              style(SOLID)),
        Curve("a4 / a1 hub per pad (66)", "-", np.abs(_coupled.hub_acceleration_ratio(
            w, s, hub_mass=hub_mass, pad_diameter=pad_diameter)), style(DASHED), panel=1),
        Curve("F_hub / F through the whole belt, hub held", "-", np.abs(_coupled.hub_force_ratio(w, b, s)),
              style(DOTTED, "0.35"), panel=1),
    )
    return FigureSpec("tyre-transmission", "Transmission around the belt and to the hub", "frequency_Hz", f,
                      curves, "Frequency [Hz]", "Ratio [-]", ylim=(1e-4, 30.0), panels=2,
                      panel_titles=("around the belt: acceleration ratio", "to the hub: acceleration and force ratios"),
                      panel_ylabels=("|a$_3$ / a$_2$| [-]", "|a$_4$ / a$_1$|, |F$_{hub}$ / F| [-]"),
                      bands=gap_band(s))
