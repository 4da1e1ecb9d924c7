"""Figures of the chapter "Closing the belt": ring modes and images, the ring orders, the modal overlap, and
P2's rig rebuilt on the closed belt with the free hub (:mod:`tyrewave.ring`).

The rebuilt counterparts of P2 Figures 20-24 set the closed belt with its free 30 kg hub beside P2's own model
(the infinite belt, the hub held or on the sidewalls under the pad alone, :mod:`tyrewave.figures.tyre_test`) and
beside the numbers P2 measured on the rig: the stiffness under the pad, the wheel hop between 15 and 30 Hz, the
belt resonances from 100 to 400 Hz (shaded), and the cavity's ring mode (marked).
"""

from dataclasses import replace
from functools import lru_cache

import numpy as np

from .. import belt as _belt
from .. import coupled as _coupled
from .. import ring as _ring
from ..parameters import (BAR, HUB_MASS, P1_TEST_TYRE, LOSS_FACTOR, MEASURED_BELT_RESONANCES, MEASURED_PAD_STIFFNESS,
                          MEASURED_WHEEL_HOP, P1_MODAL_LIMIT, P2_MODAL_LIMIT, PAD_DIAMETER, PAD_MASS,
                          SIDEWALL_TABLE_1, TABLE_1)
from ._spec import (DASH_DOT, DASHED, DOTTED, PRESSURE_STYLES, SHORT_DASH, SOLID, Curve, FigureSpec, register,
                    spectrum_axis, style)

__all__ = ["ring_modes_images", "ring_orders", "ring_overlap", "ring_p2_fig20", "ring_p2_fig21", "ring_p2_fig22",
           "ring_p2_fig23", "ring_p2_fig24", "ring_attenuation", "ring_rig", "measured_bands", "cavity_mark", "rig_at",
           "ORDER_MARKS"]

_MOBILITY = "|Y| per width [m s$^{-1}$ / (N m$^{-1}$)]"
#: The closed belt with the free hub, as the rebuilt figures' legends and panel titles name it.
_CLOSED = "closed belt, free {M:g} kg hub"
#: Where P2's model of each rebuilt figure comes from (:mod:`tyrewave.figures.tyre_test`).
_INFINITE = "P2's model: infinite belt"

#: The ring orders the rig figure marks, n = 0 ... ORDER_MARKS (those whose modes overlap are not drawn).
ORDER_MARKS = 12


def _markers(marker, color="black"):
    """The style of a curve drawn as markers only (a modal sum over the lines of the image sum)."""
    return {"linestyle": "none", "marker": marker, "color": color, "markerfacecolor": "none", "markersize": 4.5,
            "markevery": 0.04}


def measured_bands():
    """The shaded bands of the rebuilt figures: what P2 measured on the rig.

    Parameters
    ----------
    None

    Returns
    -------
    tuple
        ``(f_low, f_high, label)`` [Hz]: the wheel hop (P2 section 5.2, Figure 24) and the belt resonances
        (P2 section 5.1, Figures 20, 21) of :mod:`tyrewave.parameters`.
    """
    return ((*MEASURED_WHEEL_HOP, "wheel hop, measured (P2)"),
            (*MEASURED_BELT_RESONANCES, "belt resonances, measured (P2)"))


def cavity_mark(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1):
    """The mark of the air cavity's ring mode n = 1 (:func:`tyrewave.ring.cavity_frequencies`).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`): its radius; P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`): its height; P1 Table 1's by default.

    Returns
    -------
    tuple
        One mark ``(f [Hz], label)``: one acoustic wavelength round the cavity's mean circumference (P2 reads its
        220 Hz feature as this mode; the model does not couple the cavity to the belt).
    """
    return ((float(_ring.cavity_frequencies(belt, sidewall, 1)[1]), "cavity n = 1"),)


def rig_at(pressure_bar, belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, *, loss_factor=None):
    """The belt and the sidewall of P2's rig at a pressure, with one loss factor on the rubber if given.

    Parameters
    ----------
    pressure_bar : float
        Inflation pressure [bar], >= 0, on the belt's tensions and the sidewall alike
        (:func:`tyrewave.coupled.at_pressure`).
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    loss_factor : float or None, optional
        One loss factor [-], >= 0, on the belt's bending and shear and the sidewall's bending (where the presets put
        P1's 0.15, :data:`tyrewave.parameters.LOSS_FACTOR`); None keeps the presets' loss factors.

    Returns
    -------
    tuple
        ``(belt, sidewall)`` at that pressure.
    """
    if loss_factor is not None:
        eta = float(loss_factor)
        if not (np.isfinite(eta) and eta >= 0):
            raise ValueError(f"loss_factor must be a loss factor >= 0 [-], got {loss_factor!r}")
        belt = replace(belt, bending_loss_factor=eta, shear_loss_factor=eta)
        sidewall = replace(sidewall, bending_loss_factor=eta)
    return _coupled.at_pressure(belt, sidewall, pressure_bar * BAR)


# -- waves and modes -----------------------------------------------------------------------------------------------

@register("ring-modes-images")
def ring_modes_images(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1, curvature=False, n_modes=_ring.N_MODES):
    """|Point mobility| of the closed belt at the force and half way round, by ring modes and by images.

    Two panels: the bare belt and the belt on its sidewalls. Lines: the image sum
    (:func:`tyrewave.ring.point_mobility`, ``method="images"``); markers on them: the modal sum over ``n_modes``
    orders (``method="modes"``), the same function; grey: the infinite belt (P1 (34),
    :func:`tyrewave.belt.transfer_mobility`; on the sidewalls :func:`tyrewave.coupled.transfer_mobility`,
    ``method="roots"``). Where a wave that has gone once round is damped out (modal overlap M > 1,
    :func:`tyrewave.ring.modal_overlap`) the ring tends to the infinite belt at the force, and half way round,
    where the waves from both sides arrive together, to twice it.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 2 kHz (300 points) by default.
    sidewall : Sidewall, optional
        The sidewall of the second panel (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    curvature : bool, optional
        The curved ring instead of the flat closure (:func:`tyrewave.ring.point_mobility`); False by default.
    n_modes : int, optional
        Orders of the modal sum, >= 1; 200 by default.

    Returns
    -------
    FigureSpec
        |Y| [m s^-1 / (N m^-1)] at x = 0 and x = pi R, by images, by modes and on the infinite belt, per panel.
    """
    f = spectrum_axis(f, 10.0, 2000.0, 300)
    w = 2 * np.pi * f
    x = np.array([0.0, np.pi * belt.radius])
    unit = "m/s/(N/m)"
    curves = []
    for panel, (name, sw) in enumerate((("bare belt", None), ("on the sidewalls", sidewall))):
        images = _ring.point_mobility(w, belt, x, sidewall=sw, method="images", curvature=curvature, n_modes=n_modes)
        modes = _ring.point_mobility(w, belt, x, sidewall=sw, method="modes", curvature=curvature, n_modes=n_modes)
        if sw is None:
            infinite = _belt.transfer_mobility(w[:, None], belt, x[None, :])
        else:
            infinite = _coupled.transfer_mobility(w[:, None], belt, sw, x[None, :], method="roots")
        for j, (where, ls, marker, grey) in enumerate((("x = 0", SOLID, "o", "black"),
                                                        ("x = pi R", DASHED, "s", "0.4"))):
            curves += [
                Curve(f"{name}, {where}: ring by images", unit, np.abs(images[:, j]), style(ls), panel),
                Curve(f"{name}, {where}: ring by modes", unit, np.abs(modes[:, j]), _markers(marker, grey), panel),
                Curve(f"{name}, {where}: infinite belt", unit, np.abs(infinite[:, j]), style(ls, "0.65", 2.2), panel),
            ]
    closure = "curved ring" if curvature else "flat closure"
    return FigureSpec("ring-modes-images", f"The closed belt by modes and by images ({closure})", "frequency_Hz", f,
                      tuple(curves), "Frequency [Hz]", _MOBILITY, ylim=(1e-6, 1e-1), panels=2,
                      panel_titles=("bare belt", "on its sidewalls"))


@register("ring-orders")
def ring_orders(belt=TABLE_1, *, sidewall=SIDEWALL_TABLE_1, n_max=25, model="below", **options):
    """The ring's natural frequencies against order n, flat and curved closure, bare and on the sidewalls.

    :func:`tyrewave.ring.natural_frequencies` (lossless): order n fits n whole wavelengths round the belt. A
    rigid-body mode is at 0 Hz (the bare flat belt's n = 0, the bare curved ring's n = 1); on the sidewalls
    n = 0 is the whole belt bouncing on them (flat) or breathing against its hoop stiffness (curved). The
    sidewall is the curved membrane of P2 section 2 at every order (``model="below"``): above its ring frequency
    the straightened sidewall's own resonances give every order roots of their own, and the lowest is then a
    sidewall's mode, not the belt's (:func:`tyrewave.ring.natural_frequencies`).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    n_max : int, optional
        The highest order, >= 1; 25 by default.
    model : {"below", "switch", "above"}, optional
        The sidewall model (:class:`tyrewave.coupled.Options`); ``"below"`` by default (above).
    **options
        The sidewall's other options (:class:`tyrewave.coupled.Options`).

    Returns
    -------
    FigureSpec
        f_n [Hz] against n (x = the order), four curves.
    """
    n = np.arange(int(n_max) + 1)
    curves = []
    for name, sw, ls, grey, opts in (("bare belt", None, DASHED, "0.45", {}),
                                     ("on the sidewalls", sidewall, SOLID, "black", {"model": model, **options})):
        for closure, curved, marker in (("flat closure", False, "s"), ("curved ring", True, "o")):
            fn = _ring.natural_frequencies(belt, int(n_max), sidewall=sw, curvature=curved, **opts)
            # the curved ring's open circles round the flat closure's squares: where they coincide both show
            st = {**style(ls if curved else DOTTED, grey, 1.0), "marker": marker, "markersize": 6.5 if curved else 3.5,
                  "markerfacecolor": "none" if curved else grey}
            curves.append(Curve(f"{name}, {closure}", "Hz", fn, st))
    return FigureSpec("ring-orders", "Natural frequencies of the closed belt by ring order", "order_n", n,
                      tuple(curves), "Ring order n (whole wavelengths round the belt)", "Natural frequency [Hz]",
                      xscale="linear", yscale="linear")


@register("ring-overlap")
def ring_overlap(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1, test_tyre=P1_TEST_TYRE, **options):
    """The modal overlap factor M(f) of the closed belt, bare and on its sidewalls, and of P1's test tyre, bare.

    :func:`tyrewave.ring.modal_overlap`: a ring mode's half-power bandwidth over the spacing of the orders,
    ``2 R |Im k_1|``. Where M > 1 the modes merge and the closed belt responds as the infinite one. Marked: where
    each M stays above 1 (:func:`tyrewave.ring.overlap_frequency`), P1's "above about 400 Hz" and P2's "by 500 Hz".
    Shaded: below the belt/sidewall resonance root 1 does not travel on the sidewalls, and the large M there means
    no mode at all.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 2 kHz (300 points) by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    test_tyre : Belt, optional
        P1's empty test tyre of section 5 (:data:`tyrewave.parameters.P1_TEST_TYRE`, untensioned) by default.
    **options
        The sidewall's options (:class:`tyrewave.coupled.Options`).

    Returns
    -------
    FigureSpec
        M [-] of the test tyre, bare and on the sidewalls, and the line M = 1.
    """
    f = spectrum_axis(f, 10.0, 2000.0, 300)
    w = 2 * np.pi * f
    curves = (
        Curve("P1's test tyre (untensioned), bare", "-", _ring.modal_overlap(w, test_tyre), style(DASH_DOT, "0.45")),
        Curve("bare belt", "-", _ring.modal_overlap(w, belt), style(DASHED)),
        Curve("on the sidewalls", "-", _ring.modal_overlap(w, belt, sidewall=sidewall, **options), style(SOLID)),
        Curve("M = 1: the modes merge", "-", np.ones(f.shape), style(DOTTED, "0.45", 1.0)),
    )
    marks = ((_ring.overlap_frequency(test_tyre), "M > 1, test tyre"), (_ring.overlap_frequency(belt), "M > 1, bare"),
             (_ring.overlap_frequency(belt, sidewall=sidewall, **options), "M > 1, sidewalls"),
             (P1_MODAL_LIMIT, f"P1, {P1_MODAL_LIMIT:g} Hz"), (P2_MODAL_LIMIT, f"P2, {P2_MODAL_LIMIT:g} Hz"))
    cut_on = _coupled.belt_sidewall_resonance(belt, sidewall)
    return FigureSpec("ring-overlap", "Modal overlap factor of the closed belt", "frequency_Hz", f, curves,
                      "Frequency [Hz]", "Modal overlap factor M [-]", ylim=(1e-3, 30.0),
                      bands=((float(f[0]), cut_on, "on the sidewalls: below the belt/sidewall resonance, no mode"),),
                      marks=marks)


# -- P2's rig rebuilt -------------------------------------------------------------------------------------------

def _pressure_style(p):
    return style(PRESSURE_STYLES.get(float(p), SOLID), "black" if float(p) in PRESSURE_STYLES else "0.5")


def _rebuilt(fig_id, title, ylabel, ylim, closed, infinite, infinite_name, pressures_bar, belt, sidewall, hub_mass,
             f, infinite_label="infinite belt"):
    """A rebuilt figure: per pressure, the closed belt with the free hub in panel 0 and P2's model in panel 1."""
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    curves = []
    for p in pressures_bar:
        b, s = rig_at(p, belt, sidewall)
        curves.append(Curve(f"{p:g} bar, closed belt", "-", np.abs(closed(w, b, s)), _pressure_style(p), 0))
    for p in pressures_bar:
        b, s = rig_at(p, belt, sidewall)
        curves.append(Curve(f"{p:g} bar, {infinite_label}", "-", np.abs(infinite(w, b, s)), _pressure_style(p), 1))
    return FigureSpec(fig_id, title, "frequency_Hz", f, tuple(curves), "Frequency [Hz]", ylabel, ylim=ylim, panels=2,
                      panel_titles=(_CLOSED.format(M=hub_mass), infinite_name), bands=measured_bands(),
                      marks=cavity_mark(belt, sidewall))


@register("ring-P2-20")
def ring_p2_fig20(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pressure_bar=2.0, hub_mass=HUB_MASS,
                  pad_mass=PAD_MASS, pad_diameter=PAD_DIAMETER):
    """Rebuilt P2 Figure 20: |input accelerance| of the pad on the closed belt with the free hub.

    :func:`tyrewave.ring.input_accelerance` beside P2's model (the pad on the infinite belt,
    :func:`tyrewave.coupled.input_accelerance`), with the stiffness line ``omega^2 / K`` of the stiffness P2
    measured under the pad and the mass line of the whole rig moving as one body, ``1 / (m_rig + m_pad)``
    (:func:`tyrewave.ring.rig_mass`: hub, belt and the sidewalls' share; the pad beyond the belt under it)
    (hub, belt ring ``mu_x b 2 pi R`` and the pad's mass beyond the belt under it), to which the closed belt tends
    far below the wheel hop.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressure_bar : float, optional
        Inflation pressure [bar], >= 0; P2 Figure 20's 2 bar by default.
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    pad_mass : float, optional
        Mass of the pad with the belt under it [kg], >= 0; the rig's 0.66 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's 0.15 m by default.

    Returns
    -------
    FigureSpec
        |a_1 / F| [m s^-2 / N]: closed belt, infinite belt, the measured stiffness line and the rig's mass line.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    b, s = rig_at(pressure_bar, belt, sidewall)
    pad = dict(pad_mass=pad_mass, pad_diameter=pad_diameter)
    closed = _ring.input_accelerance(w, b, s, hub_mass=hub_mass, **pad)
    infinite = _coupled.input_accelerance(w, b, s, **pad)
    rig_mass = _ring.rig_mass(b, s, hub_mass=hub_mass) + _coupled.added_pad_mass(b, **pad)
    unit = "m/s^2/N"
    curves = (
        Curve(_CLOSED.format(M=hub_mass), unit, np.abs(closed), style(SOLID)),
        Curve(f"{_INFINITE} (hub held)", unit, np.abs(infinite), style(SOLID, "0.6", 2.2)),
        Curve(f"omega^2 / K, measured {MEASURED_PAD_STIFFNESS:.3g} N/m (P2)".replace("e+0", "e"), unit,
              w**2 / MEASURED_PAD_STIFFNESS, style(DOTTED, "0.35")),
        Curve(f"1 / m, the rig as one body {rig_mass:.1f} kg", unit, np.full(f.shape, 1 / rig_mass),
              style(SHORT_DASH, "0.35")),
    )
    return FigureSpec("ring-P2-20", f"Input accelerance under the pad, closed belt with free hub, {pressure_bar:g} bar "
                      "(rebuilt Figure 20)", "frequency_Hz", f, curves, "Frequency [Hz]",
                      "|a$_1$ / F| [m s$^{-2}$ / N]", ylim=(1e-3, 1e2), bands=measured_bands(),
                      marks=cavity_mark(belt, sidewall))


def _attenuation_args(hub_mass, distance):
    def closed(w, b, s):
        return _ring.acceleration_ratio(w, b, s, hub_mass=hub_mass, distance=distance)

    def infinite(w, b, s):
        return _coupled.attenuation(w, b, s, distance=distance)
    return closed, infinite, f"{_INFINITE}, no rigid-body motion"


@register("ring-P2-21")
def ring_p2_fig21(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pressure_bar=2.0, hub_mass=HUB_MASS,
                  distance=None):
    """Rebuilt P2 Figure 21: |a_3 / a_2| round the closed belt with the free hub, 2 bar, beside the infinite belt.

    :func:`tyrewave.ring.acceleration_ratio` (solid) and P2's model, :func:`tyrewave.coupled.attenuation` (grey).
    Far below the wheel hop the rig moves as one body and ``|a_3 / a_2| -> 1``; the infinite belt has no such
    motion.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressure_bar : float, optional
        Inflation pressure [bar], >= 0; P2 Figure 21's 2 bar by default.
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    distance : float, optional
        Distance of a_3 round the belt [m]; pi R (the far side) by default.

    Returns
    -------
    FigureSpec
        |a_3 / a_2| [-]: the closed belt and the infinite belt.
    """
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    b, s = rig_at(pressure_bar, belt, sidewall)
    closed, infinite, infinite_name = _attenuation_args(hub_mass, distance)
    curves = (Curve(_CLOSED.format(M=hub_mass), "-", np.abs(closed(w, b, s)), style(SOLID)),
              Curve(infinite_name, "-", np.abs(infinite(w, b, s)), style(SOLID, "0.6", 2.2)))
    return FigureSpec("ring-P2-21", f"Attenuation around the closed belt a3/a2, {pressure_bar:g} bar "
                      "(rebuilt Figure 21)", "frequency_Hz", f, curves, "Frequency [Hz]", "|a$_3$ / a$_2$| [-]",
                      ylim=(1e-4, 30.0), bands=measured_bands(), marks=cavity_mark(belt, sidewall))


def ring_attenuation(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pressures_bar=(0.0, 1.0, 2.0, 3.0),
                     fig_id="ring-P2-23", hub_mass=HUB_MASS, distance=None):
    """|a_3 / a_2| against pressure: the closed belt with the free hub (panel 0) beside P2's infinite belt (panel 1).

    :func:`tyrewave.ring.acceleration_ratio` and :func:`tyrewave.coupled.attenuation`, pressure on the belt and
    the sidewall alike (:func:`tyrewave.coupled.at_pressure`).

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressures_bar : sequence of float, optional
        Inflation pressures [bar], >= 0, one curve each per panel.
    fig_id : str, optional
        The id the spec carries: "ring-P2-22" or "ring-P2-23".
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    distance : float, optional
        Distance of a_3 round the belt [m]; pi R (the far side) by default.

    Returns
    -------
    FigureSpec
        |a_3 / a_2| [-] per pressure, two panels.
    """
    closed, infinite, infinite_name = _attenuation_args(hub_mass, distance)
    title = {"ring-P2-22": "(rebuilt Figure 22)", "ring-P2-23": "(rebuilt theoretical Figure 23)"}.get(fig_id, "")
    return _rebuilt(fig_id, f"Attenuation around the closed belt a3/a2 against pressure {title}".strip(),
                    "|a$_3$ / a$_2$| [-]", (1e-4, 30.0), closed, infinite, infinite_name, pressures_bar, belt, sidewall,
                    hub_mass, f)


@register("ring-P2-22")
def ring_p2_fig22(**kwargs):
    return ring_attenuation(pressures_bar=(0.0, 1.0, 1.5, 3.0), fig_id="ring-P2-22", **kwargs)


@register("ring-P2-23")
def ring_p2_fig23(**kwargs):
    return ring_attenuation(pressures_bar=(0.0, 1.0, 2.0, 3.0), fig_id="ring-P2-23", **kwargs)


_AS_RING_ATTENUATION = """
    Parameters
    ----------
    **kwargs
        The parameters of :func:`ring_attenuation` other than ``pressures_bar`` and ``fig_id``.

    Returns
    -------
    FigureSpec
    """
ring_p2_fig22.__doc__ = ("Rebuilt P2 Figure 22: |a_3 / a_2| at the measured pressures 0, 1, 1.5, 3 bar, closed belt "
                         "with the free hub beside the infinite belt.\n" + _AS_RING_ATTENUATION)
ring_p2_fig23.__doc__ = ("Rebuilt theoretical P2 Figure 23: |a_3 / a_2| at 0, 1, 2, 3 bar, closed belt with the free "
                         "hub beside P2's infinite belt.\n" + _AS_RING_ATTENUATION)


@register("ring-P2-24")
def ring_p2_fig24(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1, f=None, *, pressures_bar=(0.0, 1.0, 2.0),
                  hub_mass=HUB_MASS, pad_diameter=PAD_DIAMETER):
    """Rebuilt P2 Figure 24: |a_4 / a_1| from the pad to the free hub on the closed belt, beside P2 (66).

    :func:`tyrewave.ring.hub_acceleration_ratio` (panel 0: the pad drives the closed belt, order 1 carries the hub)
    and :func:`tyrewave.coupled.hub_acceleration_ratio` (panel 1: P2 (66), the hub on the sidewalls under the pad
    alone), at P2's measured pressures.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    pressures_bar : sequence of float, optional
        Inflation pressures [bar], >= 0, one curve each per panel; P2 Figure 24's 0, 1, 2 bar by default.
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0, of P2 (66); the rig's 0.15 m by default.

    Returns
    -------
    FigureSpec
        |a_4 / a_1| [-] per pressure, two panels.
    """
    def closed(w, b, s):
        return _ring.hub_acceleration_ratio(w, b, s, hub_mass=hub_mass)

    def infinite(w, b, s):
        return _coupled.hub_acceleration_ratio(w, s, hub_mass=hub_mass, pad_diameter=pad_diameter)

    return _rebuilt("ring-P2-24", "Acceleration ratio from the pad to the free hub a4/a1 (rebuilt Figure 24)",
                    "|a$_4$ / a$_1$| [-]", (1e-4, 30.0), closed, infinite,
                    "P2 (66): the hub on the sidewalls under the pad", pressures_bar, belt, sidewall, hub_mass, f,
                    infinite_label="P2 (66)")


# -- the explorer's figure ------------------------------------------------------------------------------------------

def _lossless(belt, sidewall):
    """The rig without loss (the natural frequencies do not depend on it): the key of the caches below."""
    return belt.lossless(), sidewall.lossless()


#: The sidewall model of the marks' natural frequencies: the curved membrane (P2 section 2) at every order. Below
#: the sidewall's ring frequency it is the rig's own; above it the marks are the belt's roots on the membrane
#: continued, not the straightened sidewall's own resonances (:func:`tyrewave.ring.natural_frequencies`), and
#: they are shown only where the modal overlap is below 1. It is also the faster search, for the explorer.
_MARKS_MODEL = "below"


@lru_cache(maxsize=256)
def _held_orders(belt, sidewall, n_max):
    """Natural frequencies [Hz] of the curved ring on its sidewalls, hub held, orders 0 ... n_max (lossless rig)."""
    return tuple(_ring.natural_frequencies(belt, n_max, sidewall=sidewall, curvature=True, model=_MARKS_MODEL))


@lru_cache(maxsize=256)
def _hub_order(belt, sidewall, hub_mass):
    """Natural frequency [Hz] of order 1 of the curved ring with the free hub (lossless rig)."""
    return float(_ring.natural_frequencies(belt, 1, sidewall=sidewall, curvature=True, hub_mass=hub_mass,
                                           model=_MARKS_MODEL)[1])


@lru_cache(maxsize=256)
def _overlap_at(belt, sidewall, frequencies):
    """The modal overlap factor [-] of the ring on its sidewalls at natural frequencies [Hz] (NaN where not > 0)."""
    f = np.array(frequencies)
    M = np.full(f.shape, np.nan)
    M[f > 0] = _ring.modal_overlap(2 * np.pi * f[f > 0], belt, sidewall=sidewall)
    return tuple(M)


def _order_marks(belt, sidewall, hub_mass, n_max=ORDER_MARKS):
    """The marks of the ring orders n = 0 ... n_max (curved ring, free hub), NaN where the modes overlap (M >= 1).

    Only order 1 couples to the hub (:mod:`tyrewave.ring`): the other orders are the held ring's. The natural
    frequencies are cached on the lossless rig and the overlap factors on the rig, so that a move of one control
    does not search again what it does not change.
    """
    key = _lossless(belt, sidewall)
    fn = np.array(_held_orders(*key, n_max))
    M = np.array(_overlap_at(belt, sidewall, tuple(fn)))
    if hub_mass is not None:
        fn[1] = _hub_order(*key, float(hub_mass))
        M[1] = _overlap_at(belt, sidewall, (fn[1],))[0]
    shown = np.where(M < 1.0, fn, np.nan)  # NaN compares False: a mode at 0 Hz is not marked either
    return tuple((float(x), f"{n}") for n, x in enumerate(shown))


@register("ring-rig")
def ring_rig(belt=TABLE_1, f=None, *, sidewall=SIDEWALL_TABLE_1, pressure_bar=2.0, hub_mass=HUB_MASS,
             loss_factor=LOSS_FACTOR, n_modes=_ring.N_MODES):
    """P2's rig on the closed belt: |a_3 / a_2| round the belt, |a_4 / a_1| and |F_hub / F| to the free hub.

    The ring explorer's figure: :func:`tyrewave.ring.acceleration_ratio`, :func:`tyrewave.ring.hub_acceleration_ratio`
    and :func:`tyrewave.ring.hub_force_ratio` (curved ring, free hub, by images) in one pass
    (:func:`tyrewave.ring.rig_response`), with the ring orders n = 0 ...
    :data:`ORDER_MARKS` marked at their natural frequencies (:func:`tyrewave.ring.natural_frequencies`, curved,
    lossless; order 1 with the hub) where they stand apart as resonances: an order whose modal overlap factor is
    1 or more (:func:`tyrewave.ring.modal_overlap`) has merged with its neighbours and is not marked.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    f : array_like, optional
        Frequencies [Hz], > 0; 10 Hz - 1 kHz (300 points) by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); P1 Table 1's by default.
    pressure_bar : float, optional
        Inflation pressure [bar], >= 0, on belt and sidewall alike; 2 bar by default.
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's 30 kg by default.
    loss_factor : float, optional
        Loss factor [-], >= 0, on the belt's bending and shear and the sidewall's bending; P1's 0.15 by default.
    n_modes : int, optional
        Orders of the curved ring's corrections to the image sum, >= 1 (:func:`tyrewave.ring.point_mobility`);
        200 by default.

    Returns
    -------
    FigureSpec
        Two panels of ratios [-], the ring orders as marks [Hz].
    """
    M = float(hub_mass)
    if not (np.isfinite(M) and M > 0):
        raise ValueError(f"hub_mass must be a positive mass [kg] (the free hub), got {hub_mass!r}")
    f = spectrum_axis(f, 10.0, 1000.0, 300)
    w = 2 * np.pi * f
    b, s = rig_at(pressure_bar, belt, sidewall, loss_factor=loss_factor)
    rig = _ring.rig_response(w, b, s, hub_mass=M, n_modes=n_modes)  # the sidewall solved once for all three
    curves = (
        Curve("a3 / a2 round the closed belt", "-", np.abs(rig.attenuation), style(SOLID)),
        Curve("a4 / a1 hub per pad", "-", np.abs(rig.hub_acceleration), style(DASHED), panel=1),
        Curve("F_hub / F into the free hub", "-", np.abs(rig.hub_force), style(DASH_DOT, "0.35"), panel=1),
    )
    return FigureSpec("ring-rig", f"P2's rig on the closed belt with a free {hub_mass:g} kg hub, {pressure_bar:g} bar",
                      "frequency_Hz", f, curves, "Frequency [Hz]", "Ratio [-]", ylim=(1e-4, 30.0), panels=2,
                      panel_titles=("round the belt: acceleration ratio (marked: the ring orders n that stand apart)",
                                    "to the hub: acceleration and force ratios"),
                      panel_ylabels=("|a$_3$ / a$_2$| [-]", "|a$_4$ / a$_1$|, |F$_{hub}$ / F| [-]"),
                      marks=_order_marks(b, s, hub_mass))
