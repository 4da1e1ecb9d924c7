"""Claims of the chapter "crossbelt" (P1 section 4): the cross-belt modes m > 0, their cut-ons and mobilities."""

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from .. import belt as _belt
from .. import crossbelt as _crossbelt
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
    how="lossless root 2 of m = 2 through k = 0",
    note="As for m = 0 (P1-2.2-rotational-cut-on): the model's m = 2 rotational wave cuts on at the same "
         "{f_rot:.3g kHz} [[rotational-cut-on]].",
    cause="printed",
)
def m2_rotational():
    return _crossbelt.rotational_cut_on_frequency(TABLE_1, m=2)


@claim(
    "P1-4-m2-rotational-higher", "P1 section 4, Figure 10",
    "The m = 2 rotational wave cuts on at a slightly higher frequency than the m = 0 rotational wave.",
    1.0, "-", Kind.GREATER, 0.0,
    how="ratio of the rotational cut-ons of m = 2 and m = 0",
    note="In the package's form the cross-belt stiffness acts on the displacement only, and the ratio is 1. P1 "
         "(44), which adds it to the constant term, puts m = 2 {rot_44_rise:.0%} above m = 0: the paper's "
         "'slightly higher' is a property of that form [[rotational-cut-on]].",
    cause="printed",
)
def m2_rotational_higher():
    return (_crossbelt.rotational_cut_on_frequency(TABLE_1, m=2)
            / _crossbelt.rotational_cut_on_frequency(TABLE_1, m=0))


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
         "= {twice_decay:.2f} at {f_above_centre:.2g kHz}), and the root-2 waves interfere differently; the "
         "ratio wanders between {twice_min:.2f} and {twice_max:.2f} from 500 Hz to 5 kHz.",
    cause="physics",
)
def twice_m0_transfer(f=_ABOVE_CUT_ON, x=1.0):
    return abs(_modal(f, 2, x) / _modal(f, 0, x))


@claim(
    "P1-4-hump-3k", "P1 section 4, Figure 11",
    "At 3 kHz a hump in the m = 2 input mobility indicates the cut-on of the rotational wave.",
    3000.0, "Hz", Kind.ABOUT, ABOUT,
    how="rotational cut-on of m = 2",
    note="The paper's own Figure 10 puts the m = 2 rotational cut-on at 1.5 kHz (P1-4-m2-rotational), the model "
         "at {f_rot:.3g kHz} and P1 (44) as printed at {f_rot_44:.3g kHz} [[rotational-cut-on]].",
    cause="inconsistent",
)
def hump_3k():
    return _crossbelt.rotational_cut_on_frequency(TABLE_1, m=2)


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
def _rot_44_rise():
    return (_crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="paper")
            / _crossbelt.rotational_cut_on_frequency(TABLE_1, m=0, form="paper") - 1)


@fact
def _Ny_for_300():
    return brentq(lambda n: _crossbelt.cut_on_frequency(replace(TABLE_1, tension_y=n), m=2) - 300.0,
                  1e3, 1e6, xtol=1.0)


@fact
def _f_above_centre():
    return twice_m0_transfer.inputs["f"]
