"""Claims of the chapter "dispersion" (P1 sections 2.2, 2.3 and 6): the belt's wavenumbers and wave speeds."""

from dataclasses import replace

import numpy as np

from .. import belt as _belt
from .. import crossbelt as _crossbelt
from ..analysis import travelling
from ..parameters import BAR, TABLE_1, belt_tension_from_pressure
from ._ledger import ABOUT, ARITHMETIC, SPECTRUM, Kind, claim, explanation, fact, model_value
from ._shared import SPEED_OF_SOUND_AIR, asymptote_crossing, band_centre, crossover, hz, phase_speed_at

_UNTENSIONED = replace(TABLE_1, tension=0.0)


def _log_slope(f, belt, root=0):
    """d ln Re k / d ln omega of a root at f [Hz], by a centred difference of 1 %."""
    k = _belt.wavenumbers(hz([f / 1.01, f * 1.01]), belt)[:, root].real
    return float(np.log(k[1] / k[0]) / np.log(1.01**2))


def _root1_limit(belt=TABLE_1):
    """Root 1's high-frequency phase speed sqrt((S + N) / mu) [m/s] (P1 section 2.3)."""
    return float(np.sqrt((belt.shear_stiffness + belt.tension) / belt.mass_per_area))


@claim(
    "P1-2.2-bending-slope", "P1 section 2.2, Figure 4",
    "Below 1 kHz a bending wave occurs: root 1 increases in proportion to omega^(1/2) (no tension).",
    0.5, "-", Kind.ABOUT, ABOUT,
    how="d ln Re k1 / d ln omega at {f:.0f Hz}, untensioned belt",
)
def bending_slope(f=band_centre(10, 1000), belt=_UNTENSIONED):
    return _log_slope(f, belt)


@claim(
    "P1-2.2-shear-slope", "P1 section 2.2, Figure 4",
    "Above 1.5 kHz the shear wave, whose wavenumber is proportional to frequency, supersedes bending.",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="d ln Re k1 / d ln omega at {f:.2g kHz}, untensioned belt",
)
def shear_slope(f=band_centre(1500, 10000), belt=_UNTENSIONED):
    return _log_slope(f, belt)


@claim(
    "P1-2.2-bending-shear", "P1 section 2.2, Figure 4",
    "Bending below 1 kHz, shear above 1.5 kHz: the transition lies between them.",
    (1000.0, 1500.0), "Hz", Kind.WITHIN, 0.0,
    how="k_b = k_s: omega = S / sqrt(mu B)",
)
def bending_shear():
    return _belt.crossover_frequencies(TABLE_1)["bending-shear"]


@claim(
    "P1-2.2-rotational-cut-on", "P1 section 2.2, Figure 4",
    "The rotational wave (real root 2) cuts on at 1.5 kHz.",
    1500.0, "Hz", Kind.ABOUT, ABOUT,
    how="constant term of (17) zero: omega = sqrt(S / rho I), S = {belt.shear_stiffness:.0e} N/m",
    note="The conclusions' 'about 2 kHz' (P1-6-rotational-2k) agrees with the model's {f_rot:.3g kHz}; this "
         "1.5 kHz does not [[rotational-cut-on]].",
    cause="printed",
)
def rotational_cut_on(belt=TABLE_1):
    return _belt.rotational_cut_on(belt)


@claim(
    "P1-2.3-tension-from-pressure", "P1 section 2.3, eq. (21)",
    "A tyre of 0.3 m radius at 2 bar gives N_x = 5.4e4 N/m.",
    5.4e4, "N/m", Kind.ABOUT, ARITHMETIC,
    how="N_x = P R with P = {P:.0e} Pa, R = {R:g} m",
    note="2e5 Pa x 0.3 m = {tension_2bar:.1e} N/m; Table 1 gives 5.9e4 N/m. An arithmetic slip.",
    cause="printed",
)
def tension_from_pressure(P=2 * BAR, R=0.3):
    return float(belt_tension_from_pressure(P, R))


@claim(
    "P1-2.3-tension-speed", "P1 section 2.3, eq. (22)",
    "For the chosen parameters, the speed of a tension wave is approximately 60 m/s.",
    60.0, "m/s", Kind.ABOUT, ABOUT,
    how="c_t = sqrt(N_x / mu_x), Table 1",
)
def tension_speed():
    return float(np.sqrt(TABLE_1.tension / TABLE_1.mass_per_area))


@claim(
    "P1-2.3-tension-dominates-200", "P1 section 2.3, Figure 4",
    "The tension wave dominates below 200 Hz.",
    200.0, "Hz", Kind.ABOUT, ABOUT,
    how="k_t = k_b: omega = N / sqrt(mu B)",
)
def tension_dominates_200():
    return _belt.crossover_frequencies(TABLE_1)["tension-bending"]


@claim(
    "P1-2.3-phase-speed-tension", "P1 section 2.3, Figure 6",
    "The tension wave travels with a phase speed of about 60 m/s below 200 Hz.",
    60.0, "m/s", Kind.ABOUT, ABOUT,
    how="omega / Re k1 at {f:.0f Hz}, Table 1 with losses",
)
def phase_speed_tension(f=band_centre(10, 200)):
    return phase_speed_at(f)


@claim(
    "P1-2.3-phase-speed-bending", "P1 section 2.3, Figure 6",
    "Between 200 Hz and 4 kHz the bending wave dominates with a phase speed of about 100 m/s.",
    100.0, "m/s", Kind.ABOUT, ABOUT,
    how="omega / Re k1 at {f:.0f Hz}",
)
def phase_speed_bending(f=band_centre(200, 4000)):
    return phase_speed_at(f)


@claim(
    "P1-2.3-shear-above-4000", "P1 section 2.3, Figure 6",
    "Between 200 Hz and 4 kHz the bending wave dominates; above 4 kHz the shear and rotation waves dominate.",
    4000.0, "Hz", Kind.ABOUT, ABOUT,
    how="bending-shear crossover k_b = k_s: omega = S / sqrt(mu B), the edge of the shear regime",
    note="4 kHz is a factor {f4k_over_bs:.1f} above the bending-shear crossover; there root 1's phase speed "
         "(Figure 6) is {c4k_short:.1%} short of its high-frequency limit sqrt((S + N) / mu) = {c_limit:.0f} m/s "
         "[[regime-edges]].",
    cause="inconsistent",
)
def shear_above_4000():
    return _belt.crossover_frequencies(TABLE_1)["bending-shear"]


@claim(
    "P1-2.3-phase-speed-shear", "P1 section 2.3, Figure 6",
    "Above 4 kHz the shear wave (root 1) travels at approximately 200 m/s.",
    200.0, "m/s", Kind.ABOUT, ABOUT,
    how="omega / Re k1 at {f:.2g kHz}",
    note="Root 1 tends to sqrt((S + N) / mu) = {c_limit:.0f} m/s (the shear speed sqrt(S / mu) = {c_shear:.0f} "
         "m/s of the untensioned belt, raised by the tension); 200 m/s is nearer the mean of root 1's and root "
         "2's limits, {c_limits_mean:.0f} m/s.",
    cause="physics",
)
def phase_speed_shear(f=band_centre(4000, SPECTRUM[1])):
    return phase_speed_at(f)


@claim(
    "P1-2.3-phase-speed-rotational", "P1 section 2.3, Figure 6",
    "Above 4 kHz the rotational wave (root 2) travels at approximately 200 m/s.",
    200.0, "m/s", Kind.ABOUT, ABOUT,
    how="omega / Re k2 at {f:.2g kHz}",
    note="Root 2 tends to sqrt(B / rho I) = {c_c:.0f} m/s from above.",
    cause="physics",
)
def phase_speed_rotational(f=band_centre(4000, SPECTRUM[1])):
    return phase_speed_at(f, root=1)


@claim(
    "P1-2.3-untensioned-slower", "P1 section 2.3, Figure 6",
    "Without tension the wave speed below 200 Hz is rather slower (than the 60 m/s tension wave).",
    60.0, "m/s", Kind.AT_MOST, 0.0,
    how="omega / Re k1 at {f:.0f Hz}, tension = 0",
)
def untensioned_slower(f=band_centre(SPECTRUM[0], 200)):
    return phase_speed_at(f, _UNTENSIONED)


@claim(
    "P1-2.3-subsonic", "P1 section 2.3",
    "All the wave speeds are less than the speed of sound in air.",
    SPEED_OF_SOUND_AIR, "m/s", Kind.AT_MOST, 0.0,
    how="largest omega / Re k of a travelling root (Re k > |Im k|), {band[0]:.0f Hz} - {band[1]:.0f kHz}",
    note="True of root 1 (at most {cp1_max:.0f} m/s) and of root 2 well above its cut-on; just above its "
         "{f_rot:.2g kHz} cut-on the rotational wave's phase speed is supersonic (it is infinite at cut-on, "
         "as for any waveguide mode), while its group speed is small.",
    cause="physics",
)
def subsonic(band=SPECTRUM):
    w = hz(np.geomspace(*band, 400))
    k = _belt.wavenumbers(w, TABLE_1)
    return float(np.max(np.where(travelling(k), w[:, None] / k.real, 0.0)))


@claim(
    "P1-6-tension-below-100", "P1 section 6",
    "Tension waves tend to dominate below 100 Hz.",
    100.0, "Hz", Kind.ABOUT, ABOUT,
    how="tension-bending crossover k_t = k_b: omega = N / sqrt(mu B), the edge of the tension regime",
    note="The conclusions take section 3's 100 Hz, where the mobility asymptotes (35) and (36) cross, for the "
         "edge of the tension waves, which section 2.3 puts at 200 Hz with the wavenumbers' crossover "
         "(P1-2.3-tension-dominates-200); the paper's edges disagree with each other [[regime-edges]]. Checked as "
         "a bound (crossover at or above 100 Hz) the statement would hold for any crossover above 100 Hz.",
    cause="inconsistent",
)
def tension_below_100():
    return _belt.crossover_frequencies(TABLE_1)["tension-bending"]


@claim(
    "P1-6-shear-above-2000", "P1 section 6",
    "Shear waves dominate above 2 kHz.",
    2000.0, "Hz", Kind.ABOUT, ABOUT,
    how="bending-shear crossover k_b = k_s: omega = S / sqrt(mu B), the edge of the shear regime",
    note="The crossover lies inside section 2.2's 'bending below 1 kHz, shear above 1.5 kHz' "
         "(P1-2.2-bending-shear); 2 kHz is a factor {f2k_over_bs:.1f} above it [[regime-edges]].",
    cause="inconsistent",
)
def shear_above_2000():
    return _belt.crossover_frequencies(TABLE_1)["bending-shear"]


@claim(
    "P1-6-rotational-2k", "P1 section 6",
    "There is also a rotational wave that cuts in at about 2 kHz.",
    2000.0, "Hz", Kind.ABOUT, ABOUT,
    how="omega = sqrt(S / rho I)",
)
def rotational_2k():
    return _belt.rotational_cut_on(TABLE_1)


@claim(
    "P1-6-rotational-longitudinal", "P1 section 6, eq. (15)",
    "The rotational wave travels at speeds close to that of a longitudinal wave.",
    _belt.longitudinal_wave_speed(), "m/s", Kind.ABOUT, ABOUT,
    how="c_c = sqrt(B / rho I) against c_l = sqrt(E_x / rho) = {c_l:.0f} m/s",
    note="Equal only for a symmetric homogeneous section, as P1 (15) says; the treaded belt's rho I (neutral axis "
         "in the wires) makes c_c = {c_c:.0f} m/s, {cc_below_cl:.0%} below c_l.",
    cause="physics",
)
def rotational_longitudinal():
    return float(np.sqrt(TABLE_1.bending_stiffness / TABLE_1.rotary_inertia))


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _f_tb():
    return crossover("tension-bending")


@fact
def _f_bs():
    return crossover("bending-shear")


@fact
def _S_over_N():
    return crossover("bending-shear") / crossover("tension-bending")


@fact
def _f_35_36():
    return asymptote_crossing(_belt.string_mobility, _belt.bending_mobility)


@fact
def _f_36_37():
    return asymptote_crossing(_belt.bending_mobility, _belt.shear_mobility)


@fact
def _f4k_over_bs():
    return 4000.0 / crossover("bending-shear")


@fact
def _f2k_over_bs():
    return 2000.0 / crossover("bending-shear")


fact(_root1_limit, name="c_limit")


@fact
def _c4k_short():
    return 1 - phase_speed_at(4000.0) / _root1_limit()


@fact
def _c_shear():
    return float(np.sqrt(TABLE_1.shear_stiffness / TABLE_1.mass_per_area))


@fact
def _c_c():
    return float(np.sqrt(TABLE_1.bending_stiffness / TABLE_1.rotary_inertia))


@fact
def _c_l():
    return _belt.longitudinal_wave_speed()


@fact
def _c_limits_mean():
    return (_root1_limit() + np.sqrt(TABLE_1.bending_stiffness / TABLE_1.rotary_inertia)) / 2


@fact
def _cc_below_cl():
    return 1 - np.sqrt(TABLE_1.bending_stiffness / TABLE_1.rotary_inertia) / _belt.longitudinal_wave_speed()


@fact
def _cp1_max():
    return float(np.max(_belt.phase_speed(hz(np.geomspace(*SPECTRUM, 400)), TABLE_1)[:, 0]))


@fact
def _tension_2bar():
    return model_value(tension_from_pressure)


@fact
def _f_rot():
    return float(_belt.rotational_cut_on(TABLE_1))


@fact
def _S_for_1500():
    return float(hz(1500.0) ** 2 * TABLE_1.rotary_inertia)


@fact
def _f_rot_mu():
    return _crossbelt.rotational_cut_on_frequency(TABLE_1, m=0, form="paper", y_rotary_inertia=True)


@fact
def _f_rot_mu_m2():
    return _crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="paper", y_rotary_inertia=True)


@fact
def _f_rot_44():
    return _crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="paper")


# -- the explanations the notes of several chapters lean on (EXPLANATIONS) ---------------------------------

explanation(
    "regime-edges", "the paper's regime edges",
    "P1 places the edges of its three wave regimes differently in different sections: section 2.2 puts bending "
    "below 1 kHz and shear above 1.5 kHz (the untensioned belt), section 2.3 tension below 200 Hz and shear above "
    "4 kHz, sections 3 and 6 tension below 100 Hz and shear above 2 kHz (see the errata, "
    "P1-regime-boundaries-inconsistent). The model's waves have one pair of edges, where the characteristic "
    "wavenumbers meet: k_t = k_b at {f_tb:.0f} Hz and k_b = k_s at {f_bs:.3g kHz}, a factor S / N = "
    "{S_over_N:.1f} apart. The mobility's asymptotes (35)-(37) cross at half of each, {f_35_36:.0f} Hz and "
    "{f_36_37:.0f} Hz. Section 2.3's 200 Hz is the first wavenumber crossover and section 2.2's range holds the "
    "second; section 3's 100 Hz is the first crossing of the asymptotes; no edge of the model is near 2 kHz or 4 "
    "kHz.",
)

explanation(
    "rotational-cut-on", "the rotational cut-on",
    "The rotational wave (root 2) cuts on where the constant term of P1 (17) vanishes, at sqrt(S / rho I) / 2 pi "
    "= {f_rot:.3g kHz} with Table 1's 1 kHz shear stiffness S = 3e5 N/m: the rotation psi_x resonating against "
    "the shear. In the exact plate strip (the package's default form for m > 0), as in the eliminated form, this "
    "x-rotation cut-on is the same for every m and every foundation: at k = 0 nothing across the width acts on "
    "psi_x. A plate mode m > 0 has a second one, the y-rotation psi_y coupled with w, above the pole of K_y; P1 "
    "(44) as printed keeps that one and not the x-rotation, and puts it where the plate does ({f_rot_44:.4g kHz} "
    "for m = 2, the plate {f_yrot_m2:.4g kHz}). P1's 1.5 kHz would need S = {S_for_1500:.2g} N/m, below all "
    "three of Table 1's values; it is what P1 (44) gives if the term of mu' (39) that the paper says it drops is "
    "kept: {f_rot_mu:.0f} Hz for m = 0 and {f_rot_mu_m2:.0f} Hz for m = 2 (see the errata, P1-fig4-cut-on).",
)
