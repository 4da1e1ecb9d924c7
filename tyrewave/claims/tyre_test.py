"""Claims of the chapter "tyre_test" (P2 section 5): the measured tyre on the rig, set beside the model."""

from dataclasses import replace
from functools import lru_cache

import numpy as np

from .. import belt as _belt
from .. import coupled as _coupled
from .. import ring as _ring
from .. import sidewall as _sidewall
from ..analysis import geometric_mean
from ..parameters import (BAR, BELT_MODULUS_X, HUB_MASS, MEASURED_PAD_STIFFNESS, PAD_DIAMETER, RUBBER_DENSITY,
                          SIDEWALL_TABLE_1, TABLE_1)
from ._ledger import ABOUT, ARITHMETIC, NO_RESONANCE, ORDER_OF, Kind, claim, explanation, fact, model_value
from ._shared import E_S_SECTION_3, SPEED_OF_SOUND_AIR, hz, static_stiffness, with_table_1_bending, theta0


def _at(pressure):
    """The belt and the sidewall of P1 Table 1 at another pressure [Pa] (belt tension and sidewall alike)."""
    return _coupled.at_pressure(TABLE_1, SIDEWALL_TABLE_1, pressure)


#: The frequencies on which the dips of |a_3 / a_2| are sought: (lowest [Hz], highest [Hz], how many, log-spaced).
_DIPS_GRID = (400.0, 1000.0, 61)


@lru_cache(maxsize=None)
def _attenuation_dips(sidewall_form="exact", grid=_DIPS_GRID):
    """Frequencies [Hz] of the local minima of |a_3 / a_2| on a grid (P2 Figure 23), 2 bar."""
    f = np.geomspace(*grid)
    a = np.abs(_coupled.attenuation(hz(f), TABLE_1, SIDEWALL_TABLE_1, sidewall_form=sidewall_form))
    return tuple(float(f[j]) for j in range(1, f.size - 1) if a[j] < a[j - 1] and a[j] < a[j + 1])


def _dip_offset(sidewall_form):
    """Relative distance from 700 Hz of the dip of |a_3 / a_2| nearest it (P2 Figure 23) [-]."""
    dips = _attenuation_dips(sidewall_form)
    return min((f / 700.0 - 1 for f in dips), key=abs) if dips else np.nan


def _longitudinal_path(modulus, s=SIDEWALL_TABLE_1):
    """The static longitudinal path of the straight sidewall, E_s t_s / l_s cos^2 theta_0 [N/m^2] (P2 Figure 12)."""
    return float(modulus * s.thickness / s.length * np.cos(theta0(s)) ** 2)


@claim(
    "P2-5-pad-resonance-110", "P2 section 5.1, Figure 20",
    "The fundamental resonance of the belt upon the local sidewall stiffness occurred at about 110 Hz (measured).",
    110.0, "Hz", Kind.ABOUT, ABOUT,
    how="peak of |a_1 / F|, {band[0]:.0f}-{band[1]:.0f Hz}: the 0.66 kg pad (with the belt under it) on the infinite "
        "belt, {sidewall.pressure:.0f bar}",
    note="The pad and the belt under it ride on the sidewalls' local stiffness (P2-5-local-stiffness), which in "
         "the model is stiffer than P2's [[stiff-sidewall]]: the peak lies above the measured 110 Hz.",
    cause="open",
)
def pad_resonance_110(band=(30.0, 400.0), sidewall=SIDEWALL_TABLE_1):
    f = np.geomspace(*band, 800)
    return float(f[np.argmax(np.abs(_coupled.input_accelerance(hz(f), TABLE_1, sidewall)))])


@claim(
    "P2-5-fig12-1.5e6", "P2 section 5.1, Figure 12",
    "The low-frequency prediction of the stiffness below a pad is given from Figure 12 as 1.5e6 N/m/m.",
    1.5e6, "N/m^2", Kind.ABOUT, ABOUT,
    how="static limit of the straight sidewall's transfer stiffness at k_x = 0 (Figure 12's two paths), E_s = "
        "{sidewall.modulus:.2g} N/m^2, t_s = {sidewall.thickness:.0f mm}",
    note="The longitudinal path alone is E_s t_s / l_s cos^2 theta_0 = {long_path:.2g} N/m^2 with Figure 12's E_s "
         "= 6.7e7; with E_s = 3e7 N/m^2, the value P2 uses for its regime frequency (56), it is "
         "{long_path_3e7:.2g} N/m^2, near P2's 1.5e6.",
    cause="open",
)
def fig12_1_5e6(sidewall=SIDEWALL_TABLE_1):
    return float(np.real(_sidewall.straight_stiffness(hz(0.01), sidewall, bending=False)[1]))


@claim(
    "P2-5-estimate-4.5e5", "P2 section 5.1",
    "This predicted value multiplied by twice the pad diameter gives 4.5e5 N/m.",
    4.5e5, "N/m", Kind.ABOUT, ARITHMETIC,
    how="{K:.2g} N/m^2 x 2 x {pad:g} m",
)
def estimate_4_5e5(K=1.5e6, pad=PAD_DIAMETER):
    return K * 2 * pad


@claim(
    "P2-5-rigid-body-10Hz", "P2 section 5.1, Figure 21",
    "At 10 Hz there is no attenuation around the belt because of rigid body motion (measured).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="|a_3 / a_2| at {f:.0f Hz}, infinite belt on its sidewalls, {sidewall.pressure:.0f bar}",
    note="By construction: the infinite belt has no rigid-body motion, and far below the belt/sidewall resonance "
         "its response is an evanescent near field that does not reach the far side (P2 says the same of its "
         "Figure 23).",
    cause="scope",
)
def rigid_body_10hz(f=10.0, sidewall=SIDEWALL_TABLE_1):
    return float(np.abs(_coupled.attenuation(hz(f), TABLE_1, sidewall)))


@claim(
    "P2-5-bending-cut-on-110", "P2 section 5.1, Figure 21",
    "The bending waves cut on at about 110 Hz (measured, 2 bar).",
    110.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {sidewall.pressure:.0f bar}",
    note="The model's cut-on is the belt/sidewall resonance of P2-4-cut-on-150 (coupled chapter), which agrees "
         "with P2's own theory of Figure 17 but lies above the measured 110 Hz [[stiff-sidewall]].",
    cause="open",
)
def bending_cut_on_110(sidewall=SIDEWALL_TABLE_1):
    return _coupled.belt_sidewall_resonance(TABLE_1, sidewall)


@claim(
    "P2-5-belt-ring-400", "P2 section 5.1, Figure 21",
    "The sharp peak at 400 Hz is likely related either to a resonance of the hub, or the belt ring frequency.",
    400.0, "Hz", Kind.ABOUT, ABOUT,
    how="ring frequency of the belt, sqrt(E_x / rho) / (2 pi R), P1 Table 1 (E_x = {E_x:.2g} N/m^2, rho = {rho:.2g} "
        "kg/m^3)",
    note="The belt's in-plane ring frequency from P1 Table 1 is {belt_ring:.0f} Hz, well below the peak: of P2's "
         "two readings the hub's resonance is the one left.",
    cause="physics",
)
def belt_ring_400(E_x=BELT_MODULUS_X, rho=RUBBER_DENSITY):
    return _belt.longitudinal_wave_speed(E_x, rho) / (2 * np.pi * TABLE_1.radius)


@claim(
    "P2-5-pad-mass-lowers", "P2 section 5.1, Figures 18, 20",
    "The mean point acceleration is dominated by the pad mass, giving a lower value than expected from Figure 18.",
    1.0, "-", Kind.AT_MOST, 0.0,
    how="geometric mean over {band[0]:.0f}-{band[1]:.0f Hz} of |a_1 / F| with the 0.66 kg pad over that of the bare "
        "belt (line mobility of Figure 18 per width)",
)
def pad_mass_lowers(band=(200.0, 600.0)):
    w = hz(np.geomspace(*band, 50))
    return geometric_mean(_coupled.input_accelerance(w, TABLE_1, SIDEWALL_TABLE_1)
                          / _coupled.input_accelerance(w, TABLE_1, SIDEWALL_TABLE_1, pad_mass=0.0))


@claim(
    "P2-5-local-stiffness", "P2 section 5.1",
    "The estimate under the pad is a reasonable estimate of the measured 3.16e5 N/m.",
    MEASURED_PAD_STIFFNESS, "N/m", Kind.ORDER_OF, ORDER_OF,
    how="2 b_p Re K_s(0), b_p = 0.15 m, (27) at {sidewall.pressure:.0f bar} ('reasonable' as within a factor 2)",
    note="The sidewalls alone give {local_over_measured:.1f} times the measured stiffness [[stiff-sidewall]]. The "
         "belt spreads the load beyond the pad: its own static line stiffness times b is {local_belt:.2g} N/m. "
         "With P1 Table 1's B_s the sidewalls alone give {local_table:.2g} N/m.",
    cause="open",
)
def local_stiffness(sidewall=SIDEWALL_TABLE_1):
    return _coupled.local_stiffness(TABLE_1, sidewall)["sidewalls"]


@claim(
    "P2-5-damped-by-500", "P2 section 5.1",
    "The resonances of waves around the belt have completely disappeared by 500 Hz due to the high damping.",
    NO_RESONANCE, "-", Kind.AT_MOST, 0.0,
    how="|exp(-i k_1 2 pi R)| at {f:.0f Hz}: what a wave keeps after one circuit of the tyre (at most 10 %)",
)
def damped_by_500(f=500.0):
    return float(np.exp(_coupled.wavenumbers(hz(f), TABLE_1, SIDEWALL_TABLE_1)[0].imag
                        * 2 * np.pi * TABLE_1.radius))


@claim(
    "P2-5-wheel-hop-0bar", "P2 section 5.2, Figure 24",
    "The wheel hop resonance, when K_s = omega^2 M, is seen between 15 and 30 Hz: 0 bar.",
    (15.0, 30.0), "Hz", Kind.WITHIN, 0.0,
    how="2 b_p Re K_s(0) = omega^2 M, M = 30 kg, b_p = 0.15 m, {pressure:.0f bar}",
    note="The hop falls below P2's band; P1 Table 1's B_s would put it inside [[zero-bar]].",
    cause="open",
)
def wheel_hop_0bar(pressure=0.0):
    return _coupled.wheel_hop_frequency(_at(pressure)[1])


@claim(
    "P2-5-wheel-hop-2bar", "P2 section 5.2, Figure 24",
    "The wheel hop resonance is seen between 15 and 30 Hz: 2 bar.",
    (15.0, 30.0), "Hz", Kind.WITHIN, 0.0,
    how="as above, {pressure:.0f bar}",
    note="The hop goes as the square root of the stiffness under the pad, so it agrees although the model's "
         "sidewall is stiffer than P2's [[stiff-sidewall]]: with P2's own estimate of 4.5e5 N/m "
         "(P2-5-estimate-4.5e5) it would be {wheel_hop_p2:.0f} Hz, also inside the band.",
)
def wheel_hop_2bar(pressure=2 * BAR):
    return _coupled.wheel_hop_frequency(_at(pressure)[1])


@claim(
    "P2-5-cut-on-0bar-measured", "P2 section 5.2, Figure 22",
    "The lowest belt mode cuts on at the belt/sidewall resonance at 80 Hz for the 0 bar tyre (measured).",
    80.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {pressure:.0f bar} (belt and sidewall tension zero, bending only)",
    note="The model's resonance lies below P2's theory too (60 Hz, P2-5-cut-on-0bar-theory): the preset's arc is "
         "softer still [[zero-bar]].",
    cause="open",
)
def cut_on_0bar_measured(pressure=0.0):
    return _coupled.belt_sidewall_resonance(*_at(pressure))


@claim(
    "P2-5-cut-on-3bar-measured", "P2 section 5.2, Figure 22",
    "... and 120 Hz for the 3 bar tyre (measured).",
    120.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {pressure:.0f bar}",
    note="The measured 120 Hz lies below P2's own theory as well (150 Hz, P2-5-cut-on-3bar-theory); with P1 Table "
         "1's B_s the model gives {f3bar_table:.0f} Hz [[stiff-sidewall]].",
    cause="open",
)
def cut_on_3bar_measured(pressure=3 * BAR):
    return _coupled.belt_sidewall_resonance(*_at(pressure))


@claim(
    "P2-5-cut-on-0bar-theory", "P2 section 5.2, Figure 23",
    "Transmission only begins above the belt sidewall resonance, at 60 Hz for 0 bar (theory).",
    60.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {pressure:.0f bar}",
    note="P2 calls its own 0 bar value 'rather low because a pinned-pinned sidewall value was assumed'; the "
         "preset's thinner plate on the same pinned arc (25) gives less still [[zero-bar]].",
    cause="open",
)
def cut_on_0bar_theory(pressure=0.0):
    return _coupled.belt_sidewall_resonance(*_at(pressure))


@claim(
    "P2-5-cut-on-3bar-theory", "P2 section 5.2, Figure 23",
    "... and at 150 Hz for 3 bar (theory).",
    150.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {pressure:.0f bar}",
    note="From 2 to 3 bar the model's cut-on rises by {cut_on_rise_2_3:.0%}, close to the sqrt(3/2) of a "
         "stiffness proportional to the pressure; it stays above P2's theory because its sidewall is stiffer "
         "[[stiff-sidewall]].",
    cause="open",
)
def cut_on_3bar_theory(pressure=3 * BAR):
    return _coupled.belt_sidewall_resonance(*_at(pressure))


@claim(
    "P2-5-pressure-transmission", "P2 section 5.2, Figures 22, 23",
    "At higher frequencies the attenuation decreases with increasing pressure (transmission around the belt "
    "increases).",
    1.0, "-", Kind.GREATER, 0.0,
    how="geometric mean of |a_3 / a_2| over {band[0]:.0f Hz} - {band[1]:.0f kHz} at {high:.0f bar} over that at "
        "{low:.0f bar} (exact integral solution)",
)
def pressure_transmission(low=0.0, high=3 * BAR, band=(400.0, 1000.0)):
    return _coupled.band_attenuation(*_at(high), *band) / _coupled.band_attenuation(*_at(low), *band)


@claim(
    "P2-5-absorber-dip", "P2 section 5.2, Figure 23",
    "The dips noted around 500 and 700 Hz correspond to sidewall resonances acting as a vibration absorber: a dip "
    "near 700 Hz.",
    1.0, "-", Kind.AT_LEAST, 0.0,
    how="number of local minima of |a_3 / a_2| within {tol:.0f %} of 700 Hz (the 'about' tolerance), 2 bar, exact "
        "integral solution",
    note="The model's dip lies {dip_off_700:+.0%} from 700 Hz, just outside the tolerance; with P2's section 3 as "
         "printed it lies {dip_off_700_paper:+.0%} from it [[absorber-dips]].",
    cause="printed",
)
def absorber_dip(tol=ABOUT):
    return float(sum(abs(f / 700.0 - 1) <= tol for f in _attenuation_dips()))


@claim(
    "P2-5-absorber-two-dips", "P2 section 5.2, Figure 23",
    "The dips noted around 500 and 700 Hz (two dips).",
    2.0, "-", Kind.AT_LEAST, 0.0,
    how="number of local minima of |a_3 / a_2| on {grid[2]:.0f} log-spaced frequencies over {grid[0]:.0f Hz} - "
        "{grid[1]:.0f kHz}, 2 bar",
    note="[[absorber-dips]]",
    cause="physics",
)
def absorber_two_dips(grid=_DIPS_GRID):
    return float(len(_attenuation_dips("exact", grid)))


@claim(
    "P2-5-cavity-220", "P2 section 5.2, Figure 24",
    "The feature at about 220 Hz is the air cavity's resonance when the circumference equals one acoustic "
    "wavelength.",
    220.0, "Hz", Kind.ABOUT, ABOUT,
    how="c_air / (2 pi (R - h/2)): one wavelength round the cavity's mean circumference, between the belt (R = "
        "{R:g} m) and the rim (R - h, h the sidewall height P2 (3)); the belt's circumference would give c_air / (2 "
        "pi R) = {f:.0f Hz}",
)
def cavity_220(R=TABLE_1.radius, f=SPEED_OF_SOUND_AIR / (2 * np.pi * TABLE_1.radius)):
    return float(_ring.cavity_frequencies(replace(TABLE_1, radius=R), SIDEWALL_TABLE_1, 1)[1])


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _f0bar_table():
    return _coupled.belt_sidewall_resonance(*_coupled.at_pressure(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1), 0.0))


@fact
def _f3bar_table():
    return _coupled.belt_sidewall_resonance(*_coupled.at_pressure(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1),
                                                                  3.0 * BAR))


@fact
def _local_belt():
    return _coupled.local_stiffness(TABLE_1, SIDEWALL_TABLE_1)["belt"]


@fact
def _wheel_hop_0bar_table():
    return _coupled.wheel_hop_frequency(replace(with_table_1_bending(SIDEWALL_TABLE_1), pressure=0.0))


@fact
def _n_dips():
    return len(_attenuation_dips())


@fact
def _dip_first():
    return (_attenuation_dips() or (np.nan,))[0]


@fact
def _n_dips_paper():
    return len(_attenuation_dips("paper"))


@fact
def _dip_first_paper():
    return (_attenuation_dips("paper") or (np.nan,))[0]


@fact
def _local_table():
    return _coupled.local_stiffness(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1))["sidewalls"]


@fact
def _long_path():
    return _longitudinal_path(SIDEWALL_TABLE_1.modulus)


@fact
def _long_path_3e7():
    return _longitudinal_path(E_S_SECTION_3)


@fact
def _belt_ring():
    return model_value(belt_ring_400)


@fact
def _local_over_measured():
    return model_value(local_stiffness) / local_stiffness.paper_value


@fact
def _wheel_hop_p2():
    return float(np.sqrt(estimate_4_5e5.paper_value / HUB_MASS) / (2 * np.pi))


@fact
def _cut_on_rise_2_3():
    return _coupled.belt_sidewall_resonance(*_at(3 * BAR)) / _coupled.belt_sidewall_resonance(*_at(2 * BAR)) - 1


@fact
def _Ks_0bar():
    return static_stiffness(_at(0.0)[1])


@fact
def _dip_off_700():
    return _dip_offset("exact")


@fact
def _dip_off_700_paper():
    return _dip_offset("paper")


# -- the explanations the chapter's notes share (EXPLANATIONS) ---------------------------------------------

explanation(
    "zero-bar", "the sidewall at 0 bar",
    "At 0 bar only the arcs' bending holds the belt and the hub: the preset's thin-plate B_s = {Bs:.2g} N m on "
    "the pinned arc (25) gives K_s(0) = {Ks_0bar:.2g} N/m^2, too soft. P1 Table 1's {Bs_table:.0f} N m gives a "
    "belt/sidewall resonance of {f0bar_table:.0f} Hz and a wheel hop of {wheel_hop_0bar_table:.0f} Hz. The "
    "measured tyre's sidewall holds more at 0 bar than a pinned arc: P2 says the same of its own 60 Hz.",
)


explanation(
    "absorber-dips", "the dips of a_3 / a_2",
    "Local minima of the model's a_3 / a_2 between 400 Hz and 1 kHz: {n_dips:.0f}, the lowest at {dip_first:.0f} "
    "Hz. With P2's section 3 as printed (sidewall_form='paper', the oblique waves' mass of (62) among it): "
    "{n_dips_paper:.0f}, the lowest at {dip_first_paper:.0f} Hz.",
)
