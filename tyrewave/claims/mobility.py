"""Claims of the chapter "mobility" (P1 section 3): the belt's input and transfer mobility and its asymptotes."""


import numpy as np

from .. import belt as _belt
from ..parameters import TABLE_1
from ._ledger import ABOUT, EQUAL_PARTS, PURELY_REAL, SPECTRUM, Kind, claim, fact, model_value
from ._shared import LOSSY_TENSION, asymptote_crossing, band_centre, hz


def _phase_deg(f, belt=TABLE_1):
    """arg Y_input [deg] at f [Hz], P1 (34)."""
    return float(np.degrees(np.angle(_belt.input_mobility(hz(f), belt))))


def _regime_bands(belt=TABLE_1):
    """The model's regime bands of the belt [Hz] (P1 sections 2-3), by regime.

    "tension": the spectrum's 10 Hz to the tension-bending crossover; "bending": between the two
    crossovers; "shear": the bending-shear crossover to the spectrum's 10 kHz. Each claim on a
    regime is evaluated at its band's geometric centre.
    """
    f = _belt.crossover_frequencies(belt)
    return {"tension": (SPECTRUM[0], f["tension-bending"]), "bending": (f["tension-bending"], f["bending-shear"]),
            "shear": (f["bending-shear"], SPECTRUM[1])}


_BANDS = _regime_bands()


def _asymptote_ratio(asymptote, f, belt=TABLE_1):
    """|asymptote / Y_input| of P1 (35), (36) or (37) against (34) at f [Hz]."""
    w = hz(f)
    return float(abs(asymptote(w, belt) / _belt.input_mobility(w, belt)))


@claim(
    "P1-3-real-below-100", "P1 section 3, Figure 8",
    "The input mobility is purely real below 100 Hz, where the tension wave dominates.",
    0.0, "deg", Kind.ANGLE, PURELY_REAL,
    how="arg Y_input at {f:.0f Hz}",
    note="With the preset's lossless tension the phase is bending's, whose crossover is at {f_tb:.0f} Hz. With "
         "the loss factor 0.15 on the tension too (P1's Appendix writes N_x (1 + i eta_3)) a damped string alone "
         "would have {string_phase:.1f} deg and the whole {phase_lossy_tension:.1f} deg, outside the tolerance; "
         "the chapter shows both.",
)
def real_below_100(f=band_centre(SPECTRUM[0], 100)):
    return _phase_deg(f)


@claim(
    "P1-3-equal-parts", "P1 section 3, Figure 8, eq. (36)",
    "Between 100 and 2000 Hz the infinite bending beam gives equal real and imaginary parts.",
    -45.0, "deg", Kind.ANGLE, EQUAL_PARTS,
    how="arg Y_input at {f:.0f Hz}",
    note="The tension-bending ({f_tb:.0f} Hz) and bending-shear ({f_bs:.3g kHz}) crossovers are only a factor "
         "S / N = {S_over_N:.1f} apart, so no frequency is bending-controlled alone: the phase stays well short "
         "of the -45 deg of (36).",
    cause="physics",
)
def equal_parts(f=band_centre(100, 2000)):
    return _phase_deg(f)


@claim(
    "P1-3-real-above-2000", "P1 section 3, Figure 8",
    "The input mobility is purely real above 2000 Hz, where the shear wave dominates.",
    0.0, "deg", Kind.ANGLE, PURELY_REAL,
    how="arg Y_input at {f:.2g kHz}",
)
def real_above_2000(f=band_centre(2000, SPECTRUM[1])):
    return _phase_deg(f)


@claim(
    "P1-3-tension-below-100", "P1 section 3, Figure 8, eqs. (35)-(36)",
    "The mobility is that of an infinite beam in tension (35) below 100 Hz, of a beam in bending (36) above.",
    100.0, "Hz", Kind.ABOUT, ABOUT,
    how="where |(35)| = |(36)|, lossless belt: omega = N / (2 sqrt(mu B)), half the tension-bending crossover",
    note="Section 3 speaks of the mobility, so its edges are read where the mobility's asymptotes cross, not "
         "where the wavenumbers do; read against the wavenumbers' tension-bending crossover "
         "(P1-2.3-tension-dominates-200) the 100 Hz would disagree [[regime-edges]].",
)
def tension_below_100():
    return asymptote_crossing(_belt.string_mobility, _belt.bending_mobility)


@claim(
    "P1-3-shear-above-2000", "P1 section 3, Figure 8, eqs. (36)-(37)",
    "The mobility is that of a beam in bending (36) below 2000 Hz, of an infinite belt in shear (37) above.",
    2000.0, "Hz", Kind.ABOUT, ABOUT,
    how="where |(36)| = |(37)|, lossless belt: omega = S / (2 sqrt(mu B)), half the bending-shear crossover",
    note="Neither the asymptotes' crossing nor the wavenumbers' ({f_bs:.3g kHz}) is near 2 kHz "
         "[[regime-edges]]. Above 2 kHz the mobility is real, as the paper says (P1-3-real-above-2000).",
    cause="inconsistent",
)
def shear_above_2000():
    return asymptote_crossing(_belt.bending_mobility, _belt.shear_mobility)


@claim(
    "P1-3-eq35-tension-regime", "P1 section 3, eqs. (34)-(35)",
    "Below 100 Hz the mobility is that of an infinite beam in tension, (35): k_t / (2 omega mu).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="|(35) / (34)| at {f:.0f Hz}, the geometric centre of the model's tension band ({band[0]:.0f Hz} to "
        "the {band[1]:.0f Hz} crossover)",
)
def eq35_tension_regime(band=_BANDS["tension"], f=band_centre(*_BANDS["tension"])):
    return _asymptote_ratio(_belt.string_mobility, f)


@claim(
    "P1-3-eq36-bending-regime", "P1 section 3, eqs. (34), (36)",
    "Between 100 and 2000 Hz the mobility is that of an infinite beam in bending, (36): k_b (1 - i) / (4 omega "
    "mu).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="|(36) / (34)| at {f:.0f Hz}, the geometric centre of the model's bending band ({band[0]:.0f Hz} to "
        "{band[1]:.3g kHz})",
    note="The modulus agrees; the phase does not ({phase_bending:.0f} deg against (36)'s -45 deg, "
         "P1-3-equal-parts).",
)
def eq36_bending_regime(band=_BANDS["bending"], f=band_centre(*_BANDS["bending"])):
    return _asymptote_ratio(_belt.bending_mobility, f)


@claim(
    "P1-3-eq37-shear-regime", "P1 section 3, eqs. (34), (37)",
    "Above 2000 Hz the belt behaves as an infinite belt in shear, (37): k_s / (2 omega mu).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="|(37) / (34)| at {f:.2g kHz}, the geometric centre of the model's shear band ({band[0]:.3g kHz} to "
        "{band[1]:.0f kHz})",
    note="(37) is the high-frequency limit of (34) only without tension. With it the limit is 1 / (2 sqrt((S + N) "
         "mu)): k_1^2 tends to omega^2 mu / (S + N), k_2^2 to k_c^2, and only the k_1 term of (34) grows with "
         "frequency, so (37) is sqrt((S + N) / S) = {eq37_factor:.4g} times the limit (the limit "
         "{eq37_limit_below:.1%} below (37) with Table 1's tension). At {f_shear_centre:.2g kHz} (37) is "
         "{eq37_above:.0%} above (34).",
)
def eq37_shear_regime(band=_BANDS["shear"], f=band_centre(*_BANDS["shear"])):
    return _asymptote_ratio(_belt.shear_mobility, f)


@claim(
    "P1-3-transfer-half", "P1 section 3, Figure 8",
    "By 500 Hz the transfer mobility at 1 m is less than half the input mobility.",
    0.5, "-", Kind.AT_MOST, 0.0,
    how="|Y({x:g} m)| / |Y(0)| at {f:.0f Hz}",
)
def transfer_half(f=500.0, x=1.0):
    return float(abs(_belt.transfer_mobility(hz(f), TABLE_1, x) / _belt.input_mobility(hz(f), TABLE_1)))


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _phase_lossy_tension():
    return _phase_deg(real_below_100.inputs["f"], LOSSY_TENSION)


@fact
def _string_phase():
    return float(-0.5 * np.degrees(np.arctan(LOSSY_TENSION.tension_loss_factor)))


@fact
def _phase_bending():
    return model_value(equal_parts)


@fact
def _eq37_factor():
    return np.sqrt((TABLE_1.shear_stiffness + TABLE_1.tension) / TABLE_1.shear_stiffness)


@fact
def _eq37_limit_below():
    return 1 - np.sqrt(TABLE_1.shear_stiffness / (TABLE_1.shear_stiffness + TABLE_1.tension))


@fact
def _f_shear_centre():
    return eq37_shear_regime.inputs["f"]


@fact
def _eq37_above():
    return model_value(eq37_shear_regime) - 1
