"""Figures of the chapter "The sidewall, static" (P2 section 2): geometry, volume and stiffness of the arc."""

from dataclasses import replace

import numpy as np

from .. import sidewall as _sidewall
from ..parameters import BAR, SIDEWALL_FIG7, SIDEWALL_TABLE_1
from ._spec import (DASH_DOT, DASHED, DOTTED, SOLID, Arrow, Curve, Drawing, FigureSpec, Label, Line, Panel,
                    register, spectrum_axis, style, with_styles)
from .sidewall_dynamic import paper_stiffness

__all__ = ["sidewall_arcs", "p2_fig4", "p2_fig5", "p2_fig7", "p2_fig8"]


@register("sidewall-arcs", kind="drawing")
def sidewall_arcs(sidewall=SIDEWALL_TABLE_1, angles=None):
    """A drawing in the spirit of P2 Figures 2, 3 and 6: the half section at several sidewall angles.

    Each sidewall is the inextensible arc of length l_s at half-angle theta (radius
    l_s / (2 theta), P2 (1)) from the hub line to the belt edge; the belt spans b between the
    two. The dots are the arcs' centres; their signed distance O-O = l_s cos(theta) / theta - b
    is the effective length on which the pressure acts in (11): zero at the equilibrium angle
    (12), where the two arcs lie on one circle, negative under a compressive load.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    angles : sequence of float, optional
        Half-angles theta [rad] in (0, pi/2], one panel each; by default half the equilibrium
        angle theta_0, theta_0 and 1.6 theta_0 (at most 1.5 rad).

    Returns
    -------
    Drawing
        One panel per angle, 7.0 x 2.4 inch.
    """
    t0 = _sidewall.equilibrium_angle(sidewall)
    angles = (0.5 * t0, t0, min(1.6 * t0, 1.5)) if angles is None else tuple(angles)
    b = sidewall.width
    panels = []
    for t in angles:
        h = _sidewall.height(t, sidewall)
        R = _sidewall.arc_radius(t, sidewall)
        phi = np.linspace(-t, t, 60)
        items = []
        for side in (-1, 1):  # the arc from (side b/2, 0) to (side b/2, h), bulging outwards
            cx = side * (b / 2 - R * np.cos(t))
            items.append(Line(tuple(cx + side * R * np.cos(phi)), tuple(h / 2 + R * np.sin(phi)),
                              {"color": "black", "linewidth": 1.6}))
        items.append(Line((-b / 2, b / 2), (h, h), {"color": "black", "linewidth": 3.0}))
        items.append(Line((-b / 2 - 0.02, b / 2 + 0.02), (0.0, 0.0), {"color": "0.5", "linewidth": 1.0}))
        oo = sidewall.length * np.cos(t) / t - b  # O-O, the effective length of (11): between the arc centres
        centres = (-(b / 2 - R * np.cos(t)), b / 2 - R * np.cos(t))
        items.append(Line(centres, (h / 2, h / 2), {"color": "0.3", "linestyle": "none", "marker": "o",
                                                    "markersize": 3}))
        if abs(oo) > 1e-6:
            items.append(Arrow((centres[1], h / 2), (centres[0], h / 2), head="<->", color="0.4"))
        items.append(Label(0.0, h * 0.62, f"O-O = {oo * 1e3:+.0f} mm", 7.0, ha="center", color="0.3"))
        label = "equilibrium" if np.isclose(t, t0) else ("loaded (compression)" if t > t0 else "pulled out")
        panels.append(Panel(tuple(items), title=f"$\\theta$ = {np.degrees(t):.0f}°\n{label}"))
    return Drawing("sidewall-arcs", "The sidewall arcs at three angles", tuple(panels), (7.0, 2.4),
                   alt="The belt's half section with both sidewall arcs at " + ", ".join(
                       f"{np.degrees(t):.0f}" for t in angles) + " degrees, and the distance O-O between the "
                   "arcs' centres.")


@register("P2-4")
def p2_fig4(sidewall=SIDEWALL_TABLE_1, n=300):
    """P2 Figure 4: cavity volume (13) against theta / cos(theta), normalised by its value at theta_0.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    n : int, optional
        Points in theta over 0.05 - 1.45 rad.

    Returns
    -------
    FigureSpec
        V / V(theta_0) [-] against theta / cos(theta) [-].
    """
    t = np.linspace(0.05, 1.45, n)
    V = _sidewall.cavity_volume(t, sidewall)
    V0 = _sidewall.cavity_volume(_sidewall.equilibrium_angle(sidewall), sidewall)
    curves = (Curve("cavity volume V / V(theta_0)", "-", V / V0, style(SOLID)),)
    return FigureSpec("P2-4", "Cavity volume as a function of angle", "theta_over_cos_theta", t / np.cos(t), curves,
                      "theta / cos(theta) [-]  (equilibrium where it equals l_s / b)", "V / V(theta_0) [-]",
                      xscale="linear", yscale="linear")


@register("P2-5")
def p2_fig5(sidewall=SIDEWALL_TABLE_1, n=300):
    """P2 Figure 5: normalised stiffness K_T / P (17) and static force F / (P b) (19) against theta.

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    n : int, optional
        Points in theta over 0.1 - pi/2 rad.

    Returns
    -------
    FigureSpec
        K_T / P [m^-1, drawn as a number] and F / (P b) [-], the force split into tension and
        compression, against theta [rad].
    """
    t = np.linspace(0.1, np.pi / 2, n)
    F = _sidewall.static_force(t, sidewall) / (sidewall.pressure * sidewall.width)
    curves = (
        Curve("normalised sidewall stiffness K_T / P", "-", _sidewall.tension_stiffness(t, sidewall).real
              / sidewall.pressure, style(SOLID)),
        Curve("normalised force F / (P b), tension", "-", np.where(F >= 0, F, np.nan), style(DOTTED)),
        Curve("normalised force F / (P b), compression", "-", np.where(F < 0, F, np.nan), style(DASH_DOT)),
    )
    return FigureSpec("P2-5", "Sidewall stiffness and static load as a function of angle", "theta_rad", t, curves,
                      "theta [rad]", "K_T / P [-] and F / (P b) [-]", xscale="linear", yscale="linear",
                      ylim=(-1.5, 12.0))


@register("P2-7")
def p2_fig7(sidewall=SIDEWALL_FIG7, f=None, *, pressures_bar=(2.0, 1.0, 0.5, 0.25)):
    """P2 Figure 7: |K_s| for several pressures (b = 0.2 m, l_s = 0.08 m).

    Below the ring frequency (28), (27) with the exact geometry and one sidewall's
    kinetic-energy mass; above it the straightened sidewall of P2 section 3 under a belt wave
    of 100 m/s: the evanescent in-plane field's stiffness (corrected (62)), where P2 sees a mass
    loading in Figures 7, 8 and 14 (:func:`tyrewave.figures.paper_stiffness`).

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); that of P2 Figure 7 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz by default.
    pressures_bar : sequence of float, optional
        Inflation pressures [bar], at most four.

    Returns
    -------
    FigureSpec
        |K_s| [N/m^2] against frequency [Hz], one curve per pressure.
    """
    f = spectrum_axis(f, 10.0, 5000.0, 400)
    styles = (DOTTED, DASH_DOT, SOLID, DASHED)
    curves = tuple(
        Curve(f"{p:g} bar", "N/m^2", paper_stiffness(f, replace(sidewall, pressure=p * BAR)), style(ls))
        for p, ls in with_styles(pressures_bar, styles, "pressures")
    )
    return FigureSpec("P2-7", "Input sidewall dynamic stiffness against pressure",
                      "frequency_Hz", f, curves, "Frequency [Hz]", "|K_s| [N/m$^2$]", ylim=(1e4, 1e8))


@register("P2-8")
def p2_fig8(sidewall=SIDEWALL_FIG7, f=None, *, widths=(0.2, 0.15, 0.1)):
    """P2 Figure 8: |K_s| for several belt widths at 2 bar, l_s = 0.08 m (as :func:`p2_fig7`).

    Parameters
    ----------
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); that of P2 Figure 7 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 5 kHz by default.
    widths : sequence of float, optional
        Belt widths b [m], at most three.

    Returns
    -------
    FigureSpec
        |K_s| [N/m^2] against frequency [Hz], one curve per width.
    """
    f = spectrum_axis(f, 10.0, 5000.0, 400)
    styles = (DASHED, SOLID, DOTTED)
    curves = tuple(
        Curve(f"l_s = {sidewall.length:g} m, b = {b:g} m", "N/m^2", paper_stiffness(f, replace(sidewall, width=b)),
              style(ls))
        for b, ls in with_styles(widths, styles, "widths")
    )
    return FigureSpec("P2-8", "Input sidewall dynamic stiffness against aspect ratio",
                      "frequency_Hz", f, curves, "Frequency [Hz]", "|K_s| [N/m$^2$]", ylim=(1e4, 1e8))
