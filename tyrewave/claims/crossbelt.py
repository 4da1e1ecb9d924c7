"""Claims of the chapter "crossbelt" (P1 section 4): the cross-belt modes m > 0, their cut-ons and mobilities."""

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from .. import belt as _belt
from .. import crossbelt as _crossbelt
from ..analysis import local_maxima
from ..parameters import TABLE_1
from ._ledger import ABOUT, NO_PROPAGATION, SPECTRUM, STIFFNESS_PHASE, Kind, claim, fact, model_value
from ._shared import band_centre, hz

#: Below the m = 2 cut-on (P1's 300 Hz) and above it, to the spectrum's end [Hz].
_BELOW_CUT_ON = band_centre(SPECTRUM[0], 300)
_ABOVE_CUT_ON = band_centre(300, SPECTRUM[1])


def _modal(f, m, x=0.0, belt=TABLE_1):
    """The mode-m modal mobility b w_dot_m(x) / F_0 at f [Hz], x [m] from the force (P1 section 4)."""
    return complex(_crossbelt.modal_mobility(hz(f), belt, x, m=m))


def _crossbelt_decay(f):
    """Im k_1 of m = 0 and m = 2 at f, times 1 m [-] (the decay exponents of the two waves)."""
    return [float(_belt.wavenumbers(hz(f), TABLE_1, m=m)[0].imag) for m in (0, 2)]


def _plate_cut_on(m, kind):
    """The plate's lossless k = 0 frequency of that kind for mode m [Hz] (crossbelt.cut_on_frequencies)."""
    return next(c.frequency for c in _crossbelt.cut_on_frequencies(TABLE_1, m=m, form="plate") if c.kind == kind)


#: Where P1-4-hump-3k looks for the hump: above P1's "by 1 kHz" (the m = 2 wave has joined m = 0 there, past
#: its cut-on peak) to the spectrum's end [Hz], on a logarithmic grid.
_HUMP_BAND = (1000.0, SPECTRUM[1], 4000)


def _humps(form="plate", f_low=_HUMP_BAND[0], f_high=_HUMP_BAND[1], n=_HUMP_BAND[2]):
    """The frequencies [Hz] of the local maxima of |b w_dot_2(0) / F_0| from f_low to f_high [Hz], n frequencies."""
    f = np.geomspace(f_low, f_high, int(n))
    return local_maxima(f, _crossbelt.modal_mobility(hz(f), TABLE_1, m=2, form=form))


def _twice_ratio_sweep():
    f = np.geomspace(500.0, 5000.0, 40)
    return [abs(_modal(fi, 2, 1.0) / _modal(fi, 0, 1.0)) for fi in f]


@claim(
    "P1-4-m2-cut-on", "P1 section 4, Figure 10",
    "At 300 Hz one flexural wavelength fits across the belt and the m = 2 wavenumber drops to zero (cut-on).",
    300.0, "Hz", Kind.ABOUT, ABOUT,
    how="lossless root 1 of m = 2 through k = 0, no sidewall, N_y = {belt.tension_y:.0e} N/m",
    note="The cross-belt tension N_y is not given; the preset takes Table 1's sidewall tension N_s = 2e4 N/m. The "
         "cut-on is dominated by N_y k_y^2: 300 Hz needs N_y = {Ny_for_300:.2g} N/m. The chapter shows the "
         "dependence.",
    cause="open",
)
def m2_cut_on(belt=TABLE_1):
    return _crossbelt.cut_on_frequency(belt, m=2)


@claim(
    "P1-4-m2-joins-m0", "P1 section 4, Figure 10",
    "By 1 kHz the m = 2 wave has almost the same axial wavenumber as the m = 0 wave.",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="Re k1(m = 2) / Re k1(m = 0) at {f:.0f kHz}",
)
def m2_joins_m0(f=1000.0):
    return float(_belt.wavenumbers(hz(f), TABLE_1, m=2)[0].real / _belt.wavenumbers(hz(f), TABLE_1, m=0)[0].real)


@claim(
    "P1-4-m2-rotational", "P1 section 4, Figure 10",
    "The m = 2 rotational wave cuts on at 1.5 kHz.",
    1500.0, "Hz", Kind.ABOUT, ABOUT,
    how="the plate's lossless y-rotation k = 0 frequency of m = 2 (the wave P1 names, see P1-4-m2-rotational-higher)",
    note="The m = 2 rotational wave of P1 Figure 10 is the plate's y-rotation-coupled cut-on (why: the note on "
         "P1-4-m2-rotational-higher), above the pole of K_y ({f_pole_m2:.3g kHz}); the plate's x-rotation of m = 2 "
         "lies at m = 0's {f_rot:.3g kHz}. Neither is near 1.5 kHz: as for m = 0 (P1-2.2-rotational-cut-on), "
         "P1's figure matches (44) with the term of mu' (39) that the paper says it drops ({f_rot_mu_m2:.0f} Hz) "
         "[[rotational-cut-on]].",
    cause="printed",
)
def m2_rotational():
    return _plate_cut_on(2, "y-rotation")


@claim(
    "P1-4-m2-rotational-higher", "P1 section 4, Figure 10",
    "The m = 2 rotational wave cuts on at a slightly higher frequency than the m = 0 rotational wave.",
    1.0, "-", Kind.GREATER, 0.0,
    how="the plate's y-rotation k = 0 frequency of m = 2 over the rotational (x-rotation) cut-on of m = 0",
    note="Which of the plate's k = 0 frequencies is 'the m = 2 rotational wave'? The exact plate strip has three "
         "for m = 2: the flexural cut-on ({f_flex_m2:.0f} Hz), the x-rotation sqrt(S_x / rho I_x) ({f_rot:.4g "
         "kHz}, the same for every m: at k = 0 nothing across the width acts on psi_x) and a y-rotation-coupled "
         "cut-on above the pole of K_y. P1 drew Figure 10 from (44), one equation in w whose two k = 0 "
         "frequencies are the plate's flexural and y-rotation ones ((44) puts its second at {f_rot_44:.4g kHz}, "
         "the plate its y-rotation at {f_yrot_m2:.4g kHz}). The x-rotation of m = 2 is not in P1's equation, so "
         "the wave P1 drew and named is the y-rotation-coupled one; as k_y -> 0 it tends to sqrt(S_y / rho I_y), "
         "which Table 1's S_y = S_x and rho I_y = rho I_x make m = 0's rotational cut-on: P1's continuation from "
         "m = 0 to m = 2. Taken as the plate's x-rotation instead, the ratio would be exactly 1 "
         "[[rotational-cut-on]].",
    cause="printed",
)
def m2_rotational_higher():
    return _plate_cut_on(2, "y-rotation") / _crossbelt.rotational_cut_on_frequency(TABLE_1, m=0, form="plate")


@claim(
    "P1-4-stiffness-below-cut-on", "P1 section 4, Figure 11",
    "Below its 300 Hz cut-on the m = 2 input mobility has a stiffness characteristic.",
    90.0, "deg", Kind.ANGLE, STIFFNESS_PHASE,
    how="arg of b w_dot_2(0)/F_0 at {f:.0f Hz}",
)
def stiffness_below_cut_on(f=_BELOW_CUT_ON):
    return float(np.degrees(np.angle(_modal(f, 2))))


@claim(
    "P1-4-no-propagation-below-cut-on", "P1 section 4, Figure 8",
    "Below the m = 2 cut-on the transfer mobility shows that there is no propagation.",
    NO_PROPAGATION, "-", Kind.AT_MOST, 0.0,
    how="|Y_2({x:g} m)| / |Y_2(0)| at {f:.0f Hz}",
)
def no_propagation_below_cut_on(f=_BELOW_CUT_ON, x=1.0):
    return abs(_modal(f, 2, x) / _modal(f, 2))


@claim(
    "P1-4-twice-m0-input", "P1 section 4, Figure 11, eq. (49)",
    "Above the cut-on the m > 0 input mobilities settle to twice the m = 0 value.",
    2.0, "-", Kind.ABOUT, ABOUT,
    how="|b w_dot_2(0)/F_0| / |b w_dot_0(0)/F_0| at {f:.2g kHz}",
)
def twice_m0_input(f=_ABOVE_CUT_ON):
    return abs(_modal(f, 2) / _modal(f, 0))


@claim(
    "P1-4-twice-m0-transfer", "P1 section 4, Figure 8, eq. (49)",
    "Above the cut-on the m > 0 transfer mobilities settle to twice the m = 0 value.",
    2.0, "-", Kind.ABOUT, ABOUT,
    how="|b w_dot_2({x:g} m)/F_0| / |b w_dot_0({x:g} m)/F_0| at {f:.2g kHz}",
    note="At the input the factor 2 of (49) holds ({twice_input:.2f}). A metre away it does not: the m = 2 wave "
         "has a larger wavenumber and, with the same loss factors, decays faster (exp of (Im k_2 - Im k_0) x 1 m "
         "= {twice_decay:.2g} at {f_above_centre:.2g kHz}), most near the pole of the plate's K_y "
         "({f_pole_m2:.3g kHz}), where the cross-section's y-rotation resonates with the belt's loss factors and "
         "makes the foundation lossy; and the root-2 waves interfere differently. The ratio wanders between "
         "{twice_min:.2g} and {twice_max:.2f} from 500 Hz to 5 kHz.",
    cause="physics",
)
def twice_m0_transfer(f=_ABOVE_CUT_ON, x=1.0):
    return abs(_modal(f, 2, x) / _modal(f, 0, x))


@claim(
    "P1-4-hump-3k", "P1 section 4, Figure 11",
    "At 3 kHz a hump in the m = 2 input mobility indicates the cut-on of the rotational wave.",
    3000.0, "Hz", Kind.ABOUT, ABOUT,
    how="the first local maximum of |b w_dot_2(0)/F_0| from {f_low:.0f} Hz to {f_high:.0f kHz} ({n:.0f} "
        "frequencies)",
    note="Judged from the mobility curve itself, as P1 reads the hump from Figure 11, and not from a cut-on: the "
         "hump is what is seen, the cut-on P1's reading of it. The plate's hump lies just above its m = 2 "
         "y-rotation cut-on ({f_yrot_m2:.3g kHz}, the m = 2 rotational wave of P1-4-m2-rotational-higher), where "
         "root 2 travels again and adds its wave at the force, so P1's reading holds; just below it, the pole of "
         "K_y ({f_pole_m2:.3g kHz}) puts a dip. The paper's own Figure 10 puts the m = 2 rotational cut-on at 1.5 "
         "kHz (P1-4-m2-rotational), so its two figures disagree. P1 (44) as printed has its hump at "
         "{f_hump_44:.3g kHz}; the eliminated form, without the y-rotation, has {humps_eliminated:.0f} local "
         "maxima in the band [[rotational-cut-on]].",
    cause="inconsistent",
)
def hump_3k(f_low=_HUMP_BAND[0], f_high=_HUMP_BAND[1], n=_HUMP_BAND[2]):
    humps = _humps("plate", f_low, f_high, n)
    return float(humps[0]) if humps.size else np.nan


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _twice_input():
    return model_value(twice_m0_input)


@fact
def _twice_decay():
    return float(np.exp(np.diff(_crossbelt_decay(twice_m0_transfer.inputs["f"]))[0]))


@fact
def _twice_min():
    return min(_twice_ratio_sweep())


@fact
def _twice_max():
    return max(_twice_ratio_sweep())


@fact
def _f_flex_m2():
    return _plate_cut_on(2, "flexural")


@fact
def _f_yrot_m2():
    return _plate_cut_on(2, "y-rotation")


@fact
def _f_pole_m2():
    return _crossbelt.y_rotation_pole_frequency(TABLE_1, m=2)


@fact
def _f_hump_44():
    return float(_humps("paper")[0])


@fact
def _humps_eliminated():
    return _humps("eliminated").size


@fact
def _Ny_for_300():
    return brentq(lambda n: _crossbelt.cut_on_frequency(replace(TABLE_1, tension_y=n), m=2) - 300.0,
                  1e3, 1e6, xtol=1.0)


@fact
def _f_above_centre():
    return twice_m0_transfer.inputs["f"]
