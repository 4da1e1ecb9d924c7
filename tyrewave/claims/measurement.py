"""Claims of the chapter "measurement" (P1 sections 5 and 6): the wave speeds measured on the test tyre."""


import numpy as np

from .. import belt as _belt
from .. import measurement as _measurement
from ..parameters import P1_TEST_TYRE, TABLE_1
from ._ledger import ABOUT, NO_RESONANCE, Kind, claim, fact
from ._shared import LOSSY_TENSION, band_centre, hz, phase_speed_at


def _virtual(method, band):
    """The group speed [m/s] of P1 section 5's virtual experiment on the test tyre, fitted over a band [Hz].

    The set-up is the paper's: the tyre as a ring, the pad as a line force, and the transducers, averages
    and noise of :data:`tyrewave.parameters.P1_EXPERIMENT` (the virtual experiment's defaults).
    """
    r = _measurement.virtual_experiment(P1_TEST_TYRE, method=method, ring=True, excitation="line")
    return float(r.group_speed(band)[0])


def _root1_ratio(f, belt):
    """Group over phase speed of root 1 at f [-]."""
    w = hz(f)
    return float(_belt.group_speed(w, belt)[0] / _belt.phase_speed(w, belt)[0])


@claim(
    "P1-5-no-resonance-above-400", "P1 section 5",
    "Circumferential resonances cease above about 400 Hz, where the phase delay method becomes valid.",
    400.0, "Hz", Kind.ABOUT, ABOUT,
    how="lowest frequency above which |Y_ring / Y_infinite - 1| < {tol:.0f %} at the pad",
)
def no_resonance_above_400(tol=NO_RESONANCE):
    return _measurement.ring_ripple_frequency(P1_TEST_TYRE, 0.0, tol=tol)


@claim(
    "P1-5-radial-group", "P1 section 5, Figure 13, eq. (53)",
    "The radial phase gradient (below 700 Hz) gives a group velocity of 148 m/s.",
    148.0, "m/s", Kind.ABOUT, ABOUT,
    how="virtual radial experiment, phase slope fitted over {band[0]:.0f}-{band[1]:.0f Hz}",
)
def radial_group(band=(400.0, 700.0)):
    return _virtual("radial", band)


@claim(
    "P1-5-radial-phase", "P1 section 5, Figure 13, eq. (51)",
    "... or a phase speed of 74 m/s (half the group velocity, as for a bending wave).",
    74.0, "m/s", Kind.ABOUT, ABOUT,
    how="model phase speed of root 1 at {f:.0f Hz}",
    note="The paper halves the group velocity, c_p = c_g / 2, which holds for a pure bending wave. The test "
         "tyre's belt is untensioned (parameters.P1_TEST_TYRE) but shear-flexible: at {f_radial_centre:.0f} Hz "
         "its c_g / c_p is {cg_cp_530:.2f}, not 2. The inflated belt of Table 1 would have a phase speed of "
         "{cp_530_inflated:.0f} m/s there.",
)
def radial_phase(f=band_centre(400, 700)):
    return phase_speed_at(f, P1_TEST_TYRE)


@claim(
    "P1-5-longitudinal-group", "P1 section 5, Figure 15, eqs. (53)-(54)",
    "Below 500 Hz the longitudinal pairs give a group velocity of 140 m/s.",
    140.0, "m/s", Kind.ABOUT, ABOUT,
    how="virtual longitudinal experiment, phase slope fitted over {band[0]:.0f}-{band[1]:.0f Hz}",
)
def longitudinal_group(band=(300.0, 500.0)):
    return _virtual("longitudinal", band)


@claim(
    "P1-5-longitudinal-phase", "P1 section 5, Figure 15",
    "... corresponding to a 70 m/s phase speed for bending.",
    70.0, "m/s", Kind.ABOUT, ABOUT,
    how="model phase speed of root 1 at {f:.0f Hz}",
    note="As for the radial method: the factor 2 between group and phase speed is that of pure bending; the test "
         "tyre's is {cg_cp_387:.2f} at {f_longitudinal_centre:.0f} Hz. The inflated belt of Table 1 would have "
         "{cp_387_inflated:.0f} m/s.",
)
def longitudinal_phase(f=band_centre(300, 500)):
    return phase_speed_at(f, P1_TEST_TYRE)


@claim(
    "P1-5-longitudinal-rotational", "P1 section 5, Figure 15",
    "Above 500 Hz a 140 m/s phase speed or group velocity is recorded for the non-dispersive rotational waves.",
    140.0, "m/s", Kind.ABOUT, ABOUT,
    how="virtual longitudinal experiment, phase slope fitted over {band[0]:.0f Hz} - {band[1]:.0f kHz}",
    note="The number agrees, the wave type does not: in the model the rotational wave cuts on only at "
         "{f_rot:.0f Hz}; between 500 Hz and 2 kHz the longitudinal pairs see the rotation of root 1 "
         "(bending giving way to shear), whose group speed is {cg_test_min:.0f}-{cg_test_max:.0f} m/s on the test "
         "tyre.",
)
def longitudinal_rotational(band=(500.0, 3000.0)):
    return _virtual("longitudinal", band)


@claim(
    "P1-6-speeds-70", "P1 section 6",
    "Wave speeds at about 70 m/s were measured and predicted below 500 Hz.",
    70.0, "m/s", Kind.ABOUT, ABOUT,
    how="model phase speed of root 1 at {f:.0f Hz}",
)
def speeds_70(f=band_centre(100, 500)):
    return phase_speed_at(f, P1_TEST_TYRE)


@claim(
    "P1-6-speeds-140", "P1 section 6",
    "Wave speeds of about 140 m/s were measured and predicted around 2 kHz.",
    140.0, "m/s", Kind.ABOUT, ABOUT,
    how="model phase speed of root 1 at {f:.0f kHz}",
)
def speeds_140(f=2000.0):
    return phase_speed_at(f, P1_TEST_TYRE)


@claim(
    "P1-6-no-modal-above-500", "P1 section 6",
    "Loss factors of 0.15 suggest that no modal behaviour around the belt could occur above 500 Hz.",
    500.0, "Hz", Kind.AT_MOST, 0.0,
    how="lowest frequency above which the ring's input mobility stays within {tol:.0f %} of the infinite belt's",
    note="With the preset's lossless tension the tension waves keep the ring's resonances alive to higher "
         "frequency. With the loss factor 0.15 on the tension as well, which is how P1 reads 'loss factors of "
         "0.15' (its Appendix gives N_x (1 + i eta_3)), they cease at {ripple_lossy_tension:.0f} Hz and the "
         "statement holds. The preset takes the pressure's tension as lossless (parameters.TABLE_1 says why).",
    cause="open",
)
def no_modal_above_500(tol=NO_RESONANCE):
    return _measurement.ring_ripple_frequency(TABLE_1, 0.0, tol=tol)


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _ripple_lossy_tension():
    return _measurement.ring_ripple_frequency(LOSSY_TENSION, 0.0,
                                              tol=no_modal_above_500.inputs["tol"])


@fact
def _f_radial_centre():
    return radial_phase.inputs["f"]


@fact
def _cg_cp_530():
    return _root1_ratio(radial_phase.inputs["f"], P1_TEST_TYRE)


@fact
def _cp_530_inflated():
    return phase_speed_at(radial_phase.inputs["f"], TABLE_1)


@fact
def _f_longitudinal_centre():
    return longitudinal_phase.inputs["f"]


@fact
def _cg_cp_387():
    return _root1_ratio(longitudinal_phase.inputs["f"], P1_TEST_TYRE)


@fact
def _cp_387_inflated():
    return phase_speed_at(longitudinal_phase.inputs["f"], TABLE_1)


def _test_group_speeds():
    """Group speeds [m/s] of root 1 of the test tyre over 500 Hz - 2 kHz."""
    return _belt.group_speed(hz(np.geomspace(500.0, 2000.0, 50)), P1_TEST_TYRE)[:, 0]


@fact
def _cg_test_min():
    return float(np.min(_test_group_speeds()))


@fact
def _cg_test_max():
    return float(np.max(_test_group_speeds()))
