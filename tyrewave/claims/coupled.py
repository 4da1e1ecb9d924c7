"""Claims of the chapter "coupled" (P2 sections 4 and 6): the belt on its sidewalls, its cut-ons and resonance."""

import numpy as np

from .. import belt as _belt
from .. import coupled as _coupled
from .. import crossbelt as _crossbelt
from .. import sidewall as _sidewall
from ..analysis import geometric_mean
from ..parameters import SIDEWALL_TABLE_1, TABLE_1
from ._ledger import ABOUT, ORDER_OF, Kind, claim, explanation, fact, model_value
from ._shared import hz, regime_bending_stiffness, static_stiffness, with_table_1_bending, theta0


def _cut_on_change(m, sidewall=SIDEWALL_TABLE_1):
    """Relative change of the cut-on of mode m that the sidewall makes, against P1's belt alone."""
    with_sidewall = _coupled.cut_on_frequency(TABLE_1, sidewall, m=m)
    return abs(with_sidewall / _crossbelt.cut_on_frequency(TABLE_1, m=m) - 1)


@claim(
    "P2-4-eq64", "P2 section 4, eq. (64)",
    "The belt sidewall resonance (64), below which no energy propagates along the belt, is at 130 Hz.",
    130.0, "Hz", Kind.ABOUT, ABOUT,
    how="(64) with the belt's b mu_x = {belt_line_mass:.3g} kg/m and Re K_s(0) of (27), {sidewall.pressure:.0f bar}",
    note="(64) is sqrt(2 K_s(0) / (b mu_x)) / 2 pi, so it goes as the square root of the sidewalls' stiffness: "
         "the model's 2 K_s(0) is {Ks_over_130:.1f} times what 130 Hz needs [[stiff-sidewall]].",
    cause="open",
)
def eq64(sidewall=SIDEWALL_TABLE_1):
    return _coupled.winkler_resonance(TABLE_1, sidewall)


@claim(
    "P2-4-cut-on-150", "P2 section 4, Figure 17",
    "The sidewall only significantly affects the m = 0 wave below the travelling-wave cut-on at about 150 Hz.",
    150.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on from the roots, K_s(omega) after (27) with each arc's kinetic-energy mass",
    note="The sidewalls' dynamic mass ({m_dyn:.3g} kg/m each, from the arc's kinetic energy, beside the belt's "
         "{belt_line_mass:.3g}) brings (64)'s {f64:.0f} Hz down to {f_cut0:.0f} Hz; with (27)'s printed mass, "
         "which counts both arcs in each sidewall (see the errata), it would be {f_cut0_paper_mass:.0f} Hz. With "
         "P1 Table 1's B_s = {Bs_table:.0f} N m it is {f_cut0_table:.0f} Hz.",
)
def cut_on_150():
    return _coupled.belt_sidewall_resonance(TABLE_1, SIDEWALL_TABLE_1)


@claim(
    "P2-4-cut-on-m2-lowest", "P2 section 4, Figure 18",
    "The cut-on frequencies of the m = 2, 4, 6 bending waves lie between 300 Hz and 1.6 kHz (printed '1.6 Hz'): "
    "the lowest, m = 2, at about 300 Hz.",
    300.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 2 cut-on with K_s at k_x = 0; the range of three cut-ons read as its ends",
    note="Without a sidewall m = 2 cuts on at {m2_free:.0f} Hz with the preset's N_y = 2e4 N/m (P1 Figure 10); "
         "300 Hz needs N_y = {Ny_for_300:.2g} N/m (P1-4-m2-cut-on). P2's 'bending wave' cuts on at the plate's "
         "flexural k = 0, the first root in every form; the plate's x- and y-rotations of m = 2 lie above "
         "{f_rot:.3g kHz}. The thin-plate sidewall is past its own "
         "resonance there, a mass on the belt's edges, and lowers it a little; P1 Table 1's B_s = {Bs_table:.0f} "
         "N m would raise it to {m2_table:.0f} Hz.",
    cause="open",
)
def cut_on_m2_lowest():
    return float(_coupled.cut_on_frequency(TABLE_1, SIDEWALL_TABLE_1, m=2))


@claim(
    "P2-4-cut-on-m6-highest", "P2 section 4, Figure 18",
    "The cut-on frequencies of the m = 2, 4, 6 bending waves lie between 300 Hz and 1.6 kHz: the highest, m = 6, "
    "at about 1.6 kHz.",
    1600.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 6 cut-on with K_s at k_x = 0; the range of three cut-ons read as its ends",
    note="Without the sidewall m = 6 cuts on at {m6_free:.0f} Hz, half of P2's upper end. Above the ring "
         "frequency ({ring_frequency:.0f} Hz) the straightened sidewall at k_x = 0 has resonances across its "
         "length (its tension wave crosses at {c_T:.0f} m/s), between which its stiffness takes every value, and "
         "the lossless constant term of each mode has a root beside each: the first m = 6 root falls at one of "
         "them. With P1 Table 1's B_s = {Bs_table:.0f} N m it is at {m6_table:.0f} Hz. Read as 'each cut-on lies "
         "in 300 Hz - 1.6 kHz' the statement would accept any m = 6 cut-on in a factor 5 band.",
    cause="open",
)
def cut_on_m6_highest():
    return float(_coupled.cut_on_frequency(TABLE_1, SIDEWALL_TABLE_1, m=6))


@claim(
    "P2-4-cut-on-unchanged", "P2 section 4, Figure 18 against P1 Figure 10",
    "The cut-on frequencies of m = 2, 4, 6 are almost unchanged from the belt without sidewall.",
    ABOUT, "-", Kind.AT_MOST, 0.0,
    how="largest |f_cut-on with sidewall / without - 1| over m = 2, 4, 6; 'almost unchanged' as within 20 %",
    note="The m = 2 cut-on moves little; the m = 4 and 6 ones fall on the straightened sidewall's resonances "
         "above the ring frequency (note on P2-4-cut-on-m6-highest), which move them far. With P1 Table 1's B_s = "
         "{Bs_table:.0f} N m the largest change is {unchanged_table:.0%}.",
    cause="open",
)
def cut_on_unchanged():
    return max(_cut_on_change(m) for m in (2, 4, 6))


@claim(
    "P2-4-rotational-3-5k", "P2 section 4, Figure 18",
    "The cut-on of the 'rotational waves' is also seen between 3 and 5 kHz as before.",
    (3000.0, 5000.0), "Hz", Kind.WITHIN, 0.0,
    how="the m = 0 cut-on with the sidewall nearest sqrt(S / rho I)",
    note="'As before' holds exactly: for m = 0 the constant term factors as (1 - omega^2 rho I / S)(K - omega^2 "
         "mu), so the rotational cut-on sqrt(S / rho I) does not move with the foundation. It stays at P1's "
         "{f_rot:.3g kHz} with S = 3e5 N/m, below P2's 3-5 kHz (P1-2.2-rotational-cut-on, dispersion chapter).",
    cause="inconsistent",
)
def rotational_3_5k():
    f = _coupled.cut_on_frequencies(TABLE_1, SIDEWALL_TABLE_1, m=0)
    return float(f[np.argmin(np.abs(f - _belt.rotational_cut_on(TABLE_1)))])


@claim(
    "P2-6-belt-wave-transfer", "P2 section 6",
    "For the unloaded belt elsewhere the sidewall transfer stiffness becomes much less than in the contact patch.",
    1 / ORDER_OF, "-", Kind.AT_MOST, 0.0,
    how="geometric mean over {band[0]:.0f Hz} - {band[1]:.0f kHz} of |K_T(k_x = Re k_1)| / |K_T(k_x = 0)|, "
        "self-consistent belt wave "
        "('much less' as at most half)",
)
def belt_wave_transfer(band=(600.0, 2000.0)):
    w = hz(np.geomspace(*band, 60))
    kx = _coupled.wavenumbers(w, TABLE_1, SIDEWALL_TABLE_1, model="above")[:, 0].real
    travelling = _sidewall.straight_stiffness(w, SIDEWALL_TABLE_1, kx=kx)[1]
    in_phase = _sidewall.straight_stiffness(w, SIDEWALL_TABLE_1, kx=0.0)[1]
    return geometric_mean(travelling / in_phase)


@claim(
    "P2-6-tension-until-1k", "P2 section 6",
    "The tension wave in the sidewall is dominant, at least until 1 kHz when bending becomes a major factor.",
    1000.0, "Hz", Kind.ABOUT, ABOUT,
    how="(56) at {sidewall.pressure:.0f bar} with the preset's B_s = E_s t_s^3 / 12",
    note="1 kHz needs B_s = {Bs_for_1k:.2g} N m [[sidewall-regime]].",
    cause="open",
)
def tension_until_1k(sidewall=SIDEWALL_TABLE_1):
    return float(_sidewall.regime_frequency(sidewall))


@claim(
    "P2-6-resonance-100", "P2 section 6",
    "The sidewall only seems to affect belt vibration below the resonance of the belt upon the sidewall at about "
    "100 Hz.",
    100.0, "Hz", Kind.ABOUT, ABOUT,
    how="first lossless m = 0 cut-on, {sidewall.pressure:.0f bar}",
    note="P2 gives this resonance three values: 130 Hz from (64) (P2-4-eq64), about 150 Hz from Figure 17 "
         "(P2-4-cut-on-150) and about 100 Hz here. The model's cut-on agrees with the second [[stiff-sidewall]].",
    cause="open",
)
def resonance_100(sidewall=SIDEWALL_TABLE_1):
    return _coupled.belt_sidewall_resonance(TABLE_1, sidewall)


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _Ks0():
    return static_stiffness(SIDEWALL_TABLE_1)


@fact
def _Ks0_pressure():
    return float(_sidewall.tension_stiffness(theta0(), SIDEWALL_TABLE_1).real)


@fact
def _Ks0_bending():
    return float(_sidewall.arc_bending_stiffness(theta0(), SIDEWALL_TABLE_1).real)


@fact
def _Ks0_table():
    return static_stiffness(with_table_1_bending(SIDEWALL_TABLE_1))


@fact
def _belt_line_mass():
    return TABLE_1.width * TABLE_1.mass_per_area


@fact
def _Ks_130():
    return hz(130.0) ** 2 * TABLE_1.width * TABLE_1.mass_per_area


@fact
def _m_dyn():
    return float(_sidewall.dynamic_mass(theta0(), SIDEWALL_TABLE_1))


@fact
def _f64():
    return model_value(eq64)


@fact
def _f_cut0():
    return model_value(cut_on_150)


@fact
def _f_cut0_paper_mass():
    return _coupled.winkler_resonance(TABLE_1, SIDEWALL_TABLE_1, mass_form="paper")


@fact
def _f_cut0_table():
    return _coupled.belt_sidewall_resonance(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1))


@fact
def _Bs_for_1k():
    return regime_bending_stiffness(1000.0)


@fact
def _m2_free():
    return float(_crossbelt.cut_on_frequency(TABLE_1, m=2))


@fact
def _m6_free():
    return float(_crossbelt.cut_on_frequency(TABLE_1, m=6))


@fact
def _m2_table():
    return float(_coupled.cut_on_frequency(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1), m=2))


@fact
def _m6_table():
    return float(_coupled.cut_on_frequency(TABLE_1, with_table_1_bending(SIDEWALL_TABLE_1), m=6))


@fact
def _unchanged_table():
    return max(_cut_on_change(m, with_table_1_bending(SIDEWALL_TABLE_1)) for m in (2, 4, 6))


@fact
def _c_T():
    return _sidewall.tension_wave_speed(SIDEWALL_TABLE_1)


@fact
def _Ks_over_130():
    return 2 * static_stiffness(SIDEWALL_TABLE_1) / (hz(130.0) ** 2 * TABLE_1.width * TABLE_1.mass_per_area)


# -- the explanation the notes of this chapter and of "tyre_test" lean on (EXPLANATIONS) --------------------

explanation(
    "stiff-sidewall", "the model's stiffer sidewall",
    "The model's sidewall is stiffer than P2's: K_s(0) = {Ks0:.2g} N/m^2 per sidewall at 2 bar, of which the "
    "pressure gives {Ks0_pressure:.2g} (17) and the preset's thin-plate B_s = {Bs:.2g} N m {Ks0_bending:.2g} "
    "(25). P2's own estimate under a pad is 1.5e6 N/m^2, and its 130 Hz of (64) needs 2 K_s = {Ks_130:.2g} N/m^2 "
    "on the belt's {belt_line_mass:.3g} kg/m. With P1 Table 1's B_s = {Bs_table:.0f} N m, K_s(0) = "
    "{Ks0_table:.2g} N/m^2.",
)
