"""Claims of the chapter "sidewall_dynamic" (P2 section 3): the sidewall above its ring frequency."""

from dataclasses import replace

import numpy as np

from .. import belt as _belt
from .. import coupled as _coupled
from .. import sidewall as _sidewall
from ..analysis import geometric_mean
from ..parameters import (BAR, BELT_WAVE_SPEED, SIDEWALL_FIG7, SIDEWALL_FIG14, SIDEWALL_TABLE_1, TABLE_1,
                          plate_bending_stiffness)
from ._ledger import ABOUT, ORDER_OF, Kind, claim, explanation, fact
from ._shared import E_S_SECTION_3, hz, regime_bending_stiffness, with_table_1_bending

#: The top of the band [Hz] over which the belt's wave speed is set beside the sidewall's (from its ring frequency).
_BELT_BAND_TOP = 1000.0


def _straight(s, f, *, transfer=False):
    """Input (or transfer) stiffness [N/m^2] of the straightened sidewall under P2's belt wave at f [Hz]."""
    K_in, K_tr = _sidewall.tension_limit_stiffness(hz(f), s)
    return complex(K_tr if transfer else K_in)


def _sidewall_tension_speed():
    """c_T = sqrt(N_y / mu_s) of the P1 Table 1 sidewall at theta_0, P2 after (59) [m/s]."""
    return _sidewall.tension_wave_speed(SIDEWALL_TABLE_1)


def _belt_wave_speed(f_top):
    """Geometric mean of the phase speed of root 1 (m = 0) of the belt on its sidewalls, ring frequency - f_top [m/s].
    """
    w = hz(np.geomspace(float(_sidewall.ring_frequency(SIDEWALL_TABLE_1)), f_top, 40))
    k = _coupled.wavenumbers(w, TABLE_1, SIDEWALL_TABLE_1)[:, 0]
    return geometric_mean(w / k.real)


@claim(
    "P2-3-regime-1300", "P2 section 3.2, eq. (56)",
    "For E_s = 3e7 N/m^2 and 2 bar the change from tension to bending across the sidewall is at 1300 Hz.",
    1300.0, "Hz", Kind.ABOUT, ABOUT,
    how="(56) with B_s = E_s t_s^3 / 12 = {Bs_3e7:.2g} N m (E_s = {E_s:.0e}, t_s = {sidewall.thickness:.0f mm}), "
        "N_y = P l_s / (2 theta_0)",
    note="The paper does not say which B_s it took; with the thin-plate value of its E_s and t_s the change is "
         "below 1300 Hz, which needs B_s = {Bs_for_1300:.2g} N m at the preset's mu_s [[sidewall-regime]].",
    cause="open",
)
def regime_1300(E_s=E_S_SECTION_3, sidewall=SIDEWALL_TABLE_1):
    return float(_sidewall.regime_frequency(replace(
        sidewall, modulus=E_s, bending_stiffness=plate_bending_stiffness(E_s, sidewall.thickness))))


@claim(
    "P2-3-tension-speed-50", "P2 section 3, after eq. (59)",
    "The tension wave speed c_T = sqrt(P l_s / (2 theta_0 mu_s)) is about 50 m/s.",
    50.0, "m/s", Kind.ABOUT, ABOUT,
    how="sqrt(N_y / (rho_s t_s)), P1 Table 1 sidewall, t_s = {sidewall.thickness:.0f mm}",
)
def tension_speed_50(sidewall=SIDEWALL_TABLE_1):
    return _sidewall.tension_wave_speed(sidewall)


@claim(
    "P2-3-longitudinal-speed-150", "P2 section 3, before eq. (61)",
    "The longitudinal wave speed in the sidewall is about 150 m/s.",
    150.0, "m/s", Kind.ABOUT, ABOUT,
    how="sqrt(E_s / rho_s) with the preset's E_s = {sidewall.modulus:.2g} N/m^2",
    note="With the E_s = 3e7 N/m^2 of the same section it is {c_L_3e7:.0f} m/s; P2 uses both moduli.",
    cause="open",
)
def longitudinal_speed_150(sidewall=SIDEWALL_TABLE_1):
    return float(np.sqrt(sidewall.modulus / sidewall.density))


@claim(
    "P2-3-tension-slower-than-belt", "P2 section 3, after eq. (59)",
    "The sidewall's tension wave, c_T = sqrt(P l_s / (2 theta_0 mu_s)), is slower than the wave in the belt.",
    1.0, "-", Kind.GREATER, 0.0,
    how="phase speed omega / Re k_1 of the belt's m = 0 wave on its sidewalls, geometric mean over the sidewall's "
        "ring frequency ({ring_frequency:.0f} Hz) to {f_top:.0f kHz}, over c_T = sqrt(N_y / mu_s)",
)
def tension_slower_than_belt(f_top=_BELT_BAND_TOP):
    return _belt_wave_speed(f_top) / _sidewall_tension_speed()


@claim(
    "P2-3-longitudinal-faster-than-belt", "P2 section 3, before eq. (61)",
    "The longitudinal wave speed in the sidewall is greater than that of the out-of-plane belt wave.",
    1.0, "-", Kind.GREATER, 0.0,
    how="c_L = sqrt(E_s / rho_s) (E_s = {sidewall.modulus:.2g} N/m^2) over the belt's m = 0 phase speed as above",
)
def longitudinal_faster_than_belt(sidewall=SIDEWALL_TABLE_1, f_top=_BELT_BAND_TOP):
    return float(np.sqrt(sidewall.modulus / sidewall.density)) / _belt_wave_speed(f_top)


@claim(
    "P2-3-longitudinal-order-of-magnitude", "P2 section 3, Figure 12",
    "Above the ring frequency (at 500 Hz) the longitudinal component of the transfer stiffness is about an order "
    "of magnitude greater than the pressure (tension) component.",
    10.0, "-", Kind.ORDER_OF, ORDER_OF,
    how="geometric mean over {band[0]:.0f Hz} - {band[1]:.0f kHz} of |K_NT cos^2| / |K_QT sin^2|, k_x = 0 (P2 (58))",
)
def longitudinal_order_of_magnitude(band=(500.0, 2000.0)):
    tension, longitudinal = _sidewall.transfer_contributions(hz(np.geomspace(*band, 200)), SIDEWALL_TABLE_1)
    return geometric_mean(np.abs(longitudinal) / np.abs(tension))


@claim(
    "P2-3-mass-loading", "P2 section 3, eq. (62)",
    "Under a belt wave slower than the sidewall's longitudinal wave, the evanescent longitudinal wave gives a "
    "mass loading of approximately mu_s / k_x.",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="Re K_N / (-omega^2 mu_s / k_x) at {f:.0f kHz}, belt wave {c_x:.0f} m/s",
    note="The evanescent in-plane field across the sidewall is a stiffness, E_s t_s k_e coth(k_e l_s), not a "
         "mass: its edge force is E_s t_s dw/dy. P2's (62) keeps the normal-incidence i omega^2 mu_s / k' for the "
         "oblique wave, which turns it into a mass (errata, P2-eq57-oblique). Hence the negative ratio; its size "
         "is k_e^2 / k_L^2 = c_L^2 / c_x^2 - 1 times coth(k_e l_s) k_e / k_x.",
    cause="printed",
)
def mass_loading(f=2000.0, c_x=BELT_WAVE_SPEED):
    w = hz(f)
    return float(np.real(_sidewall.longitudinal_stiffness(w, SIDEWALL_TABLE_1, kx=w / c_x)[0])
                 / (-w ** 2 * SIDEWALL_TABLE_1.mass_per_area / (w / c_x)))


@claim(
    "P2-3-input-pressure-independent", "P2 section 3, Figure 7",
    "Above the ring frequency the input dynamic stiffness is independent of pressure.",
    0.1, "-", Kind.AT_MOST, 0.0,
    how="|d ln |K_s| / d ln P| between {pressures[0]:.0f bar} and {pressures[1]:.0f bar}, geometric mean over "
        "{band[0]:.0f Hz} - {band[1]:.0f kHz}, belt wave 100 m/s; 'independent' taken as at most 0.1",
)
def input_pressure_independent(pressures=(1 * BAR, 2 * BAR), band=(600.0, 3000.0)):
    low, high = (replace(SIDEWALL_FIG7, pressure=p) for p in pressures)
    return float(abs(np.mean([np.log(abs(_straight(high, f)) / abs(_straight(low, f)))
                              for f in np.geomspace(*band, 40)]) / np.log(pressures[1] / pressures[0])))


@claim(
    "P2-3-broad-belt-transmits-less", "P2 section 3, Figure 15",
    "Above the ring frequency the broad belt (b = 0.2 m) transmits less force than the narrow one (b = 0.1 m).",
    1.0, "-", Kind.GREATER, 0.0,
    how="geometric mean over {band[0]:.0f Hz} - {band[1]:.0f kHz} of |K_T(b = 0.1)| / |K_T(b = 0.2)|, l_s = 0.08 m, "
        "belt wave 100 m/s",
)
def broad_belt_transmits_less(band=(600.0, 3000.0)):
    narrow, broad = (replace(SIDEWALL_FIG14, width=b) for b in (0.1, 0.2))
    return geometric_mean([abs(_straight(narrow, f, transfer=True)) / abs(_straight(broad, f, transfer=True))
                           for f in np.geomspace(*band, 40)])


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _Bs_3e7():
    return float(plate_bending_stiffness(E_S_SECTION_3, SIDEWALL_TABLE_1.thickness))


@fact
def _regime_preset():
    return float(_sidewall.regime_frequency(SIDEWALL_TABLE_1))


@fact
def _regime_table():
    return float(_sidewall.regime_frequency(with_table_1_bending(SIDEWALL_TABLE_1)))


@fact
def _Bs_for_1300():
    return regime_bending_stiffness(1300.0)


@fact
def _c_L_3e7():
    return _belt.longitudinal_wave_speed(E_S_SECTION_3, SIDEWALL_TABLE_1.density)


# -- the explanation the notes of this chapter and of "coupled" lean on (EXPLANATIONS) ----------------------

explanation(
    "sidewall-regime", "the sidewall's change from tension to bending",
    "(56) puts the change from tension to bending across the sidewall where their wavenumbers are equal, omega = "
    "N_y / sqrt(mu_s B_s), so it falls as 1 / sqrt(B_s): with the preset's thin-plate B_s = {Bs:.2g} N m (E_s = "
    "6.7e7 N/m^2) it is at {regime_preset:.0f} Hz, with P1 Table 1's {Bs_table:.0f} N m at {regime_table:.0f} Hz, "
    "where bending would not be negligible at all.",
)
