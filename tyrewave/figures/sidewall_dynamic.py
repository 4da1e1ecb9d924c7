"""Figures of the chapter "The sidewall, dynamic" (P2 section 3): wavenumbers and stiffness above the ring
frequency."""

from dataclasses import replace

import numpy as np

from .. import sidewall as _sidewall
from ..parameters import BELT_WAVE_SPEED, SIDEWALL_FIG14, SIDEWALL_TABLE_1
from ._spec import DASH_DOT, DASHED, DOTTED, SOLID, Curve, FigureSpec, register, spectrum_axis, style, with_styles

__all__ = ["paper_stiffness", "p2_fig11", "p2_fig12", "p2_fig14", "p2_fig15", "sidewall_stiffness_spectrum"]


def paper_stiffness(f, sidewall, *, belt_wave_speed=BELT_WAVE_SPEED, transfer=False):
    """|K_s| as P2's Figures 7, 8, 14 and 15 plot it: :func:`tyrewave.sidewall.paper_spectrum` at f [Hz].

    Parameters
    ----------
    f : ndarray of float
        Frequencies [Hz], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`).
    belt_wave_speed : float, optional
        c_x [m/s], > 0; P2's 100 m/s (:data:`tyrewave.parameters.BELT_WAVE_SPEED`) by default.
    transfer : bool, optional
        The transfer stiffness K_T (defined above the ring frequency only; NaN below) in place of
        the input stiffness.

    Returns
    -------
    ndarray of float, shape of f
        |K| per unit length of belt [N/m^2].
    """
    K_in, K_tr = _sidewall.paper_spectrum(2 * np.pi * f, sidewall, belt_wave_speed=belt_wave_speed)
    return np.abs(K_tr if transfer else K_in)


@register("P2-11")
def p2_fig11(sidewall=SIDEWALL_TABLE_1, f=None):
    """P2 Figure 11: sidewall wavenumbers in bending and tension, (39)-(42), with the two limits.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default. Drawn
        lossless.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 10 kHz by default.

    Returns
    -------
    FigureSpec
        |Re k_1|, |Im k_2| and the tension (41a) and bending (42a) wavenumbers [rad/m].
    """
    f = spectrum_axis(f, 10.0, 1.0e4, 400)
    w = 2 * np.pi * f
    k = _sidewall.out_of_plane_wavenumbers(w, sidewall.lossless())
    kt = w / _sidewall.tension_wave_speed(sidewall)
    kb = (w**2 * sidewall.mass_per_area / sidewall.bending_stiffness) ** 0.25
    curves = (
        Curve("k_1, travelling (real)", "rad/m", np.abs(k[:, 0].real), style(SOLID)),
        Curve("k_e = |k_2|, evanescent", "rad/m", np.abs(k[:, 1].imag), style(DASHED)),
        Curve("tension k_t (41a)", "rad/m", kt, style(DOTTED, "0.5")),
        Curve("bending k_b (42a)", "rad/m", kb, style(DASH_DOT, "0.5")),
    )
    return FigureSpec("P2-11", "Sidewall wavenumbers due to bending and tension", "frequency_Hz", f, curves,
                      "Frequency [Hz]", "Wavenumber [rad/m]", ylim=(0.1, 1000.0))


@register("P2-12")
def p2_fig12(sidewall=SIDEWALL_TABLE_1, f=None, *, kx=0.0):
    """P2 Figure 12: transfer stiffness above the ring frequency, longitudinal and tension contributions (58).

    P = 2 bar, l_s = 0.1 m, b = 0.16 m, E_s = 6.7e7 N/m^2, t_s = 7 mm, uniform loading (k_x = 0).

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 100 Hz - 10 kHz by default. Below the ring frequency the curves are NaN.
    kx : float, optional
        Wavenumber of the belt motion along the tyre [rad/m]; 0 (uniform loading) by default.

    Returns
    -------
    FigureSpec
        The two contributions of :func:`tyrewave.sidewall.transfer_contributions` [N/m^2].
    """
    f = spectrum_axis(f, 100.0, 1.0e4, 400)
    w = 2 * np.pi * f
    tension, longitudinal = _sidewall.transfer_contributions(w, sidewall, kx=kx)
    above = _sidewall.above_ring_frequency(w, sidewall)
    curves = (
        Curve("longitudinal contribution", "N/m^2", np.where(above, np.abs(longitudinal), np.nan), style(SOLID)),
        Curve("tension contribution", "N/m^2", np.where(above, np.abs(tension), np.nan), style(DASHED)),
    )
    return FigureSpec("P2-12", "Transfer dynamic stiffness above the ring frequency, k_x = 0", "frequency_Hz", f,
                      curves, "Frequency [Hz]", "|K_T| [N/m$^2$]", ylim=(1e4, 1e9))


def _fig14_sidewall(sidewall):
    return SIDEWALL_FIG14 if sidewall is None else sidewall


@register("P2-14")
def p2_fig14(sidewall=None, f=None, *, belt_wave_speed=BELT_WAVE_SPEED):
    """P2 Figure 14: |input| and |transfer| stiffness, l_s = 0.08 m, b = 0.16 m, 2 bar, belt wave 100 m/s.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); by default P1 Table 1's with
        l_s = 0.08 m, as P2 Figure 14.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz by default.
    belt_wave_speed : float, optional
        c_x [m/s], > 0; P2's 100 m/s by default.

    Returns
    -------
    FigureSpec
        :func:`paper_stiffness`, input and transfer [N/m^2].
    """
    sidewall = _fig14_sidewall(sidewall)
    f = spectrum_axis(f, 10.0, 5000.0, 400)
    curves = (
        Curve("transfer", "N/m^2", paper_stiffness(f, sidewall, belt_wave_speed=belt_wave_speed, transfer=True),
              style(SOLID)),
        Curve("input", "N/m^2", paper_stiffness(f, sidewall, belt_wave_speed=belt_wave_speed), style(DOTTED)),
    )
    return FigureSpec("P2-14", "Input and transfer dynamic stiffness of the sidewall", "frequency_Hz", f, curves,
                      "Frequency [Hz]", "|K| [N/m$^2$]", ylim=(1e4, 1e9))


@register("P2-15")
def p2_fig15(sidewall=None, f=None, *, belt_wave_speed=BELT_WAVE_SPEED, widths=(0.2, 0.1)):
    """P2 Figure 15: |transfer| stiffness for two belt widths, l_s = 0.08 m, 2 bar, belt wave 100 m/s.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); by default P1 Table 1's with
        l_s = 0.08 m, as P2 Figure 15.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz by default.
    belt_wave_speed : float, optional
        c_x [m/s], > 0; P2's 100 m/s by default.
    widths : sequence of float, optional
        Belt widths b [m], at most two.

    Returns
    -------
    FigureSpec
        :func:`paper_stiffness`, transfer [N/m^2], one curve per width.
    """
    sidewall = _fig14_sidewall(sidewall)
    f = spectrum_axis(f, 10.0, 5000.0, 400)
    curves = tuple(
        Curve(f"b = {b:g} m", "N/m^2", paper_stiffness(f, replace(sidewall, width=b),
                                                       belt_wave_speed=belt_wave_speed, transfer=True), style(ls))
        for b, ls in with_styles(widths, (SOLID, DOTTED), "widths")
    )
    return FigureSpec("P2-15", "Transfer dynamic stiffness against aspect ratio", "frequency_Hz", f, curves,
                      "Frequency [Hz]", "|K_T| [N/m$^2$]", ylim=(1e4, 1e9))


@register("sidewall-K")
def sidewall_stiffness_spectrum(sidewall=SIDEWALL_TABLE_1, f=None, *, load=0.0, belt_wave_speed=BELT_WAVE_SPEED):
    """Input and transfer stiffness of one sidewall across its ring frequency, at the angle a load sets.

    Below the ring frequency (28): (27) with the exact geometry, and as printed; above it: the
    straightened sidewall (34)-(35) in the tension limit under a belt wave of speed
    ``belt_wave_speed`` (P2 (57)-(62)). The sidewall explorer's figure.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz (300 points) by default.
    load : float, optional
        The static force per length as a fraction of P b (P2 (19)); 0, the unloaded tyre, by
        default. It sets the angle (:func:`tyrewave.sidewall.angle_under_load`).
    belt_wave_speed : float, optional
        c_x [m/s], > 0; P2's 100 m/s by default.

    Returns
    -------
    FigureSpec
        |K_s| (exact below, tension limit above), |K_T| above, and (27) as printed below [N/m^2].
    """
    f = spectrum_axis(f, 10.0, 5000.0, 300)
    t = _sidewall.angle_under_load(load * sidewall.pressure * sidewall.width, sidewall) if sidewall.pressure > 0 \
        else _sidewall.equilibrium_angle(sidewall)
    w = 2 * np.pi * f
    below = ~_sidewall.above_ring_frequency(w, sidewall, theta=t)
    K_in, K_tr = _sidewall.paper_spectrum(w, sidewall, belt_wave_speed=belt_wave_speed, theta=t)
    paper = np.abs(_sidewall.dynamic_stiffness(w, sidewall, theta=t, form="paper"))
    curves = (
        Curve("input |K_s|", "N/m^2", np.abs(K_in), style(SOLID)),
        Curve("transfer |K_T| (above the ring frequency)", "N/m^2", np.abs(K_tr), style(DOTTED, "0.4")),
        Curve("input, P2 (27) as printed (below)", "N/m^2", np.where(below, paper, np.nan), style(DASHED)),
    )
    return FigureSpec("sidewall-K", "Input and transfer dynamic stiffness of one sidewall", "frequency_Hz", f,
                      curves, "Frequency [Hz]", "|K| [N/m$^2$]", ylim=(1e4, 1e9))
