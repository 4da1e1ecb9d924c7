"""Claims of the chapter "ring" (P1 sections 3, 5, 6 and its abstract; P2 section 5): the closed belt and the free hub.

The statements the infinite belt cannot check, or checks only by construction, set beside the belt
closed on its circumference (:mod:`tyrewave.ring`): its orders, their modal overlap, the rig's free
30 kg hub and its wheel hop. Where the tyre_test chapter already sets a statement beside the infinite
belt, the claim here is the ring's verdict on it, and its note names the infinite belt's claim.

How each statement is read (the ledger's policy, _ledger):

* "about 400 Hz", "around 20 Hz" are values (``ABOUT``);
* "by 500 Hz", "above this frequency" are one-sided: a frequency at most the paper's (``AT_MOST``),
  as P1-6-no-modal-above-500 reads P1's "above 500 Hz";
* "between 15 and 30 Hz" is a range (``WITHIN``), read at the ends of the pressures it is said of;
* "no attenuation" is a ratio of one, read as tyre_test's P2-5-rigid-body-10Hz reads it (``ABOUT``);
* the modes' overlap is judged at the overlap factor 1 (half-power bandwidth equal to the orders'
  spacing, :func:`tyrewave.ring.modal_overlap`), the resonances' disappearance by the ledger's
  ``NO_RESONANCE`` (the closed belt within 10 % of the infinite one).
"""

from functools import lru_cache

import numpy as np

from .. import coupled as _coupled
from .. import measurement as _measurement
from .. import ring as _ring
from .. import sidewall as _sidewall
from ..parameters import BAR, HUB_MASS, P1_TEST_TYRE, PAD_DIAMETER, SIDEWALL_TABLE_1, TABLE_1, with_table_1_bending
from ._ledger import ABOUT, NO_RESONANCE, Kind, claim, explanation, fact, model_value
from ._shared import LOSSY_TENSION, hz, static_stiffness

#: The frequencies on which a ripple's edge is sought (lowest [Hz], highest [Hz], how many, log-spaced): those of
#: :func:`tyrewave.measurement.ring_ripple_frequency`, on which the measurement chapter's ripple claims are judged.
_RIPPLE_GRID = (10.0, 5000.0, 2000)


def _at(pressure, sidewall=SIDEWALL_TABLE_1):
    """The belt of P1 Table 1 and the sidewall at another pressure [Pa] (belt tension and sidewall alike)."""
    return _coupled.at_pressure(TABLE_1, sidewall, pressure)


@lru_cache(maxsize=None)
def _rig_ripple_edge(sidewall=SIDEWALL_TABLE_1, hub_mass=HUB_MASS, curvature=False, tol=NO_RESONANCE,
                     grid=_RIPPLE_GRID, model="switch", belt=TABLE_1):
    """The lowest frequency [Hz] above which the rig's |a_1 / F| on the closed belt stays within tol of the
    infinite belt's (P2 Figure 20): the ledger's "no circumferential resonances" on P2's rig."""
    f = np.geomspace(*grid)
    closed = _ring.input_accelerance(hz(f), belt, sidewall, hub_mass=hub_mass, curvature=curvature, model=model)
    infinite = _coupled.input_accelerance(hz(f), belt, sidewall, model=model)
    above = np.nonzero(np.abs(closed / infinite - 1) >= tol)[0]
    return float(f[0]) if above.size == 0 else float(f[min(above[-1] + 1, f.size - 1)])


def _pad_stiffness(belt, sidewall, f=0.1):
    """The static stiffness under the pad on the closed belt with the hub held [N/m]: the line force across the
    width per the pad point's displacement, ``i omega b / Y(0)`` at a frequency far below every resonance (f [Hz])."""
    Y = _ring.point_mobility(hz(f), belt, 0.0, sidewall=sidewall, curvature=True, method="images")
    return float(np.real(1j * hz(f) * belt.width / Y))


def _last_distinct_mode(belt, sidewall, n_max=20, level=1.0, hub_mass=HUB_MASS):
    """(frequency [Hz], order) of the highest natural frequency of the rig's curved ring with the free hub at which
    the modal overlap factor is still below ``level``: the last ring resonance that shows apart from its neighbours.
    ``n_max`` = 20 takes the orders well past 400 Hz."""
    f = _ring.natural_frequencies(belt, n_max, sidewall=sidewall, curvature=True, hub_mass=hub_mass)
    elastic = f > 0
    M = np.full(f.shape, np.inf)
    M[elastic] = _ring.modal_overlap(hz(f[elastic]), belt, sidewall=sidewall)
    distinct = np.nonzero(M < level)[0]
    if distinct.size == 0:
        return np.nan, -1
    j = distinct[np.argmax(f[distinct])]
    return float(f[j]), int(j)


# -- P1: when the tyre appears infinite ----------------------------------------------------------------

@claim(
    "P1-abstract-ring-infinite-400", "P1 abstract, sections 5 and 6",
    "The model should be valid above about 400 Hz, when for a car tyre the modal behaviour is observed to cease: "
    "the tyre at the input appears to be of infinite extent.",
    400.0, "Hz", Kind.ABOUT, ABOUT,
    how="lowest frequency above which the ring's modal overlap factor 2 R |Im k_1| stays at or above {level:g} "
        "(the orders' half-power bandwidth equal to their spacing): P1's test tyre, the bare untensioned belt "
        "(parameters.P1_TEST_TYRE); 'about 400 Hz' a value",
    note="Which tyre: P1's own, on which the modal behaviour was observed ('above 400 Hz for the tyre used here', "
         "section 5), an empty tyre freely suspended off its rim: no pressure tension and no sidewall foundation, "
         "as in P1's model ('sidewalls could be included but are not considered here'). The measurement "
         "chapter's P1-5-no-resonance-above-400 judges section 5's sentence on the same belt by the ripple of the "
         "input mobility, {ring_ripple_p1_test:.0f} Hz. On a rim with its sidewalls at 0 bar the overlap "
         "factor would reach 1 at {ring_overlap_p1_sidewall:.0f} Hz.",
)
def infinite_above_400(belt=P1_TEST_TYRE, level=1.0):
    return _ring.overlap_frequency(belt, level=level)


@claim(
    "P1-3-ring-modal-above-500", "P1 section 3, Figure 8",
    "Significant additive interference of the waves becomes impossible, eliminating modal behaviour above 500 Hz: "
    "it is adequate to consider the tyre as being of infinite extent.",
    500.0, "Hz", Kind.AT_MOST, 0.0,
    how="lowest frequency above which the modal overlap factor of root 1 stays at or above {level:g}: P1 Table 1's "
        "belt without sidewalls, as in Figure 8; 'above 500 Hz' one-sided, as P1-6-no-modal-above-500 reads "
        "section 6",
    note="The overlap factor grows with root 1's decay, 2 R |Im k_1|, and the preset's tension is lossless "
         "(parameters.TABLE_1 says why): on the inflated belt bending and shear alone carry the loss factor 0.15. "
         "With it on the tension as well (P1's Appendix writes N_x (1 + i eta_3)) the overlap factor reaches 1 "
         "at {ring_overlap_lossy_tension:.0f} Hz, inside the statement. The measurement chapter's "
         "P1-6-no-modal-above-500 finds the same by the ripple of the input mobility.",
    cause="open",
)
def modal_above_500(belt=TABLE_1, level=1.0):
    return _ring.overlap_frequency(belt, level=level)


# -- P2 section 5.1: the rig at 2 bar ------------------------------------------------------------------

@claim(
    "P2-5-ring-rigid-body-10Hz", "P2 section 5.1, Figure 21",
    "At 10 Hz there is no attenuation around the belt because of rigid body motion (measured).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="|a_3 / a_2| at {f:.0f Hz} on P2's rig: the curved ring on its sidewalls with the free {hub_mass:.0f} kg "
        "hub, a_3 at pi R, {sidewall.pressure:.0f bar}; 'no attenuation' a ratio of one, as P2-5-rigid-body-10Hz "
        "reads it",
    note="The ring moves as one body with the hub far below the wheel hop, but at 10 Hz it is already on its way "
         "to it: the pad's local compliance against the inertia of the whole rig holds the pad side back, and "
         "|a_3 / a_2| is about 1 / (1 - (f / f_hop)^2) = {ring_rigid_estimate:.2f} with the ring's wheel hop at "
         "{ring_hop_preset:.1f} Hz. At {ring_f_low:.0f} Hz the ratio is {ring_ratio_low:.2f}. The tyre_test "
         "chapter's P2-5-rigid-body-10Hz sets the same statement beside the infinite belt, which has no rigid-body "
         "motion ({ring_ratio_infinite:.1g}).",
    cause="physics",
)
def rigid_body_10hz(f=10.0, hub_mass=HUB_MASS, sidewall=SIDEWALL_TABLE_1):
    return float(np.abs(_ring.acceleration_ratio(hz(f), TABLE_1, sidewall, hub_mass=hub_mass)))


@claim(
    "P2-5-ring-resonances-gone-500", "P2 section 5.1, Figure 20",
    "The acceleration above 100 Hz displays resonances associated with waves propagating around the belt, which "
    "have completely disappeared by 500 Hz due to the high damping.",
    500.0, "Hz", Kind.AT_MOST, 0.0,
    how="lowest frequency above which the pad's |a_1 / F| on the closed belt (the flat closure, the free "
        "{hub_mass:.0f} kg hub, the 0.66 kg pad, {sidewall.pressure:.0f bar}) stays within {tol:.0f %} of the infinite "
        "belt's (the ledger's 'no circumferential resonances'); 'by 500 Hz' one-sided",
    note="The flat closure is the infinite belt with its images: it differs from it only by the waves' return "
         "round the tyre, the resonances. The curved ring stays within the tolerance only above "
         "{ring_ripple_curved:.0f} Hz, because curvature also shifts the whole response: at 400 Hz its |a_1 / F| "
         "lies {ring_curved_offset_400:.0%} above the infinite belt's, without a resonance's ripple. The tyre_test "
         "chapter's P2-5-damped-by-500 judges the same sentence by what the infinite belt's wave keeps after one "
         "circuit. [[sidewall-switch]]",
)
def resonances_gone_500(hub_mass=HUB_MASS, sidewall=SIDEWALL_TABLE_1, tol=NO_RESONANCE):
    return _rig_ripple_edge(sidewall, hub_mass, False, tol)


@claim(
    "P2-5-ring-modal-model-500", "P2 section 5.1, Figure 20",
    "A modal model would no longer be appropriate above this frequency (500 Hz).",
    500.0, "Hz", Kind.AT_MOST, 0.0,
    how="lowest frequency above which the modal overlap factor 2 R |Im k_1| of the belt on its sidewalls stays at "
        "or above {level:g}, {sidewall.pressure:.0f bar}; 'above this frequency' one-sided",
    note="[[sidewall-switch]]",
)
def modal_model_500(level=1.0, sidewall=SIDEWALL_TABLE_1):
    return _ring.overlap_frequency(TABLE_1, sidewall=sidewall, level=level)


@claim(
    "P2-5-ring-modes-until-400", "P2 section 5.1, Figure 21",
    "Some resonances associated with modes around the belt are seen until 400 Hz; the attenuation due to damping "
    "is clear above this frequency.",
    400.0, "Hz", Kind.ABOUT, ABOUT,
    how="the highest natural frequency of the rig's ring (curved, the free {hub_mass:.0f} kg hub, "
        "{sidewall.pressure:.0f bar}) at which the modal overlap factor is below {level:g}, the last resonance "
        "that shows apart from its neighbours; 'until 400 Hz' a value",
    note="The last such resonance is order n = {ring_last_order:.0f}, with an overlap factor of "
         "{ring_last_overlap:.2f}: the last order below the sidewall's ring frequency, above which the overlap "
         "factor stays above 1 [[sidewall-switch]]. The cut-on just before the statement is tyre_test's "
         "P2-5-bending-cut-on-110.",
)
def modes_until_400(hub_mass=HUB_MASS, sidewall=SIDEWALL_TABLE_1, level=1.0):
    return _last_distinct_mode(TABLE_1, sidewall, level=level, hub_mass=hub_mass)[0]


# -- P2 section 5.2: the wheel hop of the free hub -----------------------------------------------------

@claim(
    "P2-5-ring-wheel-hop-0bar", "P2 section 5.2, Figure 24",
    "The wheel hop resonance, when transmission to the hub is greatest, is seen between 15 and 30 Hz: 0 bar.",
    (15.0, 30.0), "Hz", Kind.WITHIN, 0.0,
    how="the lowest antiresonance of the pad on the closed belt with the free {hub_mass:.0f} kg hub (the curved "
        "ring, ring.wheel_hop_frequency), {pressure:.0f bar}; Figure 24's pressures 0, 1, 2 bar read at their ends",
    note="The ring puts the hop above P2 (66)'s on the sidewalls under the pad alone ({ring_hop_66_0bar:.1f} Hz, "
         "tyre_test's P2-5-wheel-hop-0bar): on the soft 0 bar sidewall the belt's bending spreads the pad's hold "
         "round the ring, and the static stiffness under the pad is {ring_pad_spread_0bar:.1f} times P2 (65)'s "
         "2 b_p K_s(0). It stays below P2's band; with P1 Table 1's B_s the ring's hop would be "
         "{ring_hop_0bar_table:.1f} Hz, inside it [[zero-bar]].",
    cause="open",
)
def wheel_hop_0bar(hub_mass=HUB_MASS, pressure=0.0):
    return _ring.wheel_hop_frequency(*_at(pressure), hub_mass=hub_mass)


@claim(
    "P2-5-ring-wheel-hop-2bar", "P2 section 5.2, Figure 24",
    "The wheel hop resonance is seen between 15 and 30 Hz: 2 bar.",
    (15.0, 30.0), "Hz", Kind.WITHIN, 0.0,
    how="as above, {pressure:.0f bar}",
    note="Here the ring's hop lies below P2 (66)'s ({ring_hop_66_2bar:.1f} Hz, tyre_test's P2-5-wheel-hop-2bar): "
         "the stiffness under the pad is P2 (65)'s to {ring_pad_spread_2bar:.1%}, but at the hop the pad stands "
         "still and the tyre swings with the hub, so the belt and the sidewalls' share of their radial inertia, "
         "{ring_tyre_mass:.2g} kg (ring.rig_mass less the hub), add to the hub's mass; (66) with that mass added "
         "gives {ring_hop_66_2bar_tyre:.1f} Hz.",
)
def wheel_hop_2bar(hub_mass=HUB_MASS, pressure=2 * BAR):
    return _ring.wheel_hop_frequency(*_at(pressure), hub_mass=hub_mass)


@claim(
    "P2-5-ring-wheel-hop-around-20", "P2 section 5.2, Figure 22",
    "The ratio a_3 / a_2 is unity at low frequencies until the wheel hop frequency around 20 Hz (0, 1, 1.5, 3 bar): "
    "3 bar.",
    20.0, "Hz", Kind.ABOUT, ABOUT,
    how="ring.wheel_hop_frequency with the free {hub_mass:.0f} kg hub, {pressure:.0f bar}: the end of Figure 22's "
        "pressures that Figure 24 does not have (its 0 bar end is P2-5-ring-wheel-hop-0bar); 'around 20 Hz' a value",
    note="The model's hop rises with the pressure, from {ring_hop_0bar:.1f} Hz at 0 bar to {ring_hop_1bar:.1f} Hz at "
         "1 bar and {ring_hop_3bar:.1f} Hz at 3 bar, roughly as the square root of a sidewall stiffness that grows "
         "with the pressure; P2 sees the hop near 20 Hz at every pressure although it finds the sidewall stiffness "
         "'strongly pressure-dependent' [[stiff-sidewall]].",
    cause="open",
)
def wheel_hop_around_20(hub_mass=HUB_MASS, pressure=3 * BAR):
    return _ring.wheel_hop_frequency(*_at(pressure), hub_mass=hub_mass)


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _ring_ripple_p1_test():
    return _measurement.ring_ripple_frequency(P1_TEST_TYRE, 0.0, tol=NO_RESONANCE)


@fact
def _ring_overlap_p1_sidewall():
    return _ring.overlap_frequency(P1_TEST_TYRE, sidewall=_at(0.0)[1], level=infinite_above_400.inputs["level"])


@fact
def _ring_overlap_lossy_tension():
    return _ring.overlap_frequency(LOSSY_TENSION, level=modal_above_500.inputs["level"])


@fact
def _ring_hop_preset():
    return _ring.wheel_hop_frequency(TABLE_1, rigid_body_10hz.inputs["sidewall"], hub_mass=HUB_MASS)


@fact
def _ring_rigid_estimate():
    return 1.0 / (1.0 - (rigid_body_10hz.inputs["f"] / _ring_hop_preset()) ** 2)


@fact
def _ring_f_low():
    return rigid_body_10hz.inputs["f"] / 2


@fact
def _ring_ratio_low():
    return rigid_body_10hz(f=_ring_f_low())


@fact
def _ring_ratio_infinite():
    f = rigid_body_10hz.inputs["f"]
    return float(np.abs(_coupled.attenuation(hz(f), TABLE_1, rigid_body_10hz.inputs["sidewall"])))


@fact
def _ring_ripple_curved():
    return _rig_ripple_edge(curvature=True)


@fact
def _ring_curved_offset_400():
    sidewall, w = resonances_gone_500.inputs["sidewall"], hz(400.0)
    closed = _ring.input_accelerance(w, TABLE_1, sidewall, curvature=True)
    return float(np.abs(closed / _coupled.input_accelerance(w, TABLE_1, sidewall)) - 1)


@fact
def _ring_sidewall_ring_frequency():
    return _sidewall.ring_frequency(modal_model_500.inputs["sidewall"])


def _overlap_at_switch(side):
    """The modal overlap factor just below (side -1) or above (+1) the sidewall's ring frequency, 2 bar [-]."""
    sidewall = modal_model_500.inputs["sidewall"]
    f = _sidewall.ring_frequency(sidewall) * (1 + side * 1e-6)
    return float(_ring.modal_overlap(hz(f), TABLE_1, sidewall=sidewall))


@fact
def _ring_overlap_below_switch():
    return _overlap_at_switch(-1)


@fact
def _ring_overlap_above_switch():
    return _overlap_at_switch(+1)


@fact
def _ring_pad_spread_0bar():
    return _pad_stiffness(*_at(0.0)) / (2 * PAD_DIAMETER * static_stiffness(_at(0.0)[1]))


@fact
def _ring_pad_spread_2bar():
    return abs(_pad_stiffness(*_at(2 * BAR)) / (2 * PAD_DIAMETER * static_stiffness(_at(2 * BAR)[1])) - 1)


@fact
def _ring_overlap_below():
    return _ring.overlap_frequency(TABLE_1, sidewall=modal_model_500.inputs["sidewall"],
                                   level=modal_model_500.inputs["level"], model="below")


@fact
def _ring_ripple_below():
    return _rig_ripple_edge(model="below")


@fact
def _ring_last_order():
    return _last_distinct_mode(TABLE_1, modes_until_400.inputs["sidewall"], level=modes_until_400.inputs["level"])[1]


@fact
def _ring_last_overlap():
    return float(_ring.modal_overlap(hz(model_value(modes_until_400)), TABLE_1,
                                     sidewall=modes_until_400.inputs["sidewall"]))


@fact
def _ring_hop_66_0bar():
    return _coupled.wheel_hop_frequency(_at(0.0)[1])


@fact
def _ring_hop_66_2bar():
    return _coupled.wheel_hop_frequency(_at(2 * BAR)[1])


@fact
def _ring_hop_0bar_table():
    return _ring.wheel_hop_frequency(*_at(0.0, with_table_1_bending(SIDEWALL_TABLE_1)))


@fact
def _ring_hop_0bar():
    return model_value(wheel_hop_0bar)


@fact
def _ring_hop_1bar():
    return wheel_hop_around_20(pressure=1 * BAR)


@fact
def _ring_hop_3bar():
    return model_value(wheel_hop_around_20)


@fact
def _ring_hop_66_2bar_tyre():
    return _coupled.wheel_hop_frequency(_at(2 * BAR)[1], hub_mass=HUB_MASS + _ring_tyre_mass())


@fact
def _ring_tyre_mass():
    return _ring.rig_mass(*_at(2 * BAR), hub_mass=HUB_MASS) - HUB_MASS


# -- the explanations the chapter's notes share (EXPLANATIONS) ---------------------------------------------

explanation(
    "sidewall-switch", "the sidewall's ring frequency on the rig",
    "On the rig at 2 bar the modes stop showing at the sidewall's ring frequency, {ring_sidewall_ring_frequency:.0f} "
    "Hz, where the model changes from P2 section 2's sidewall to section 3's (sidewall.above_ring_frequency): "
    "there root 1's decay jumps, and the modal overlap factor with it, from {ring_overlap_below_switch:.2f} just "
    "below to {ring_overlap_above_switch:.2f} just above. With section 2's "
    "sidewall throughout (model='below') the modal overlap factor would reach 1 only at {ring_overlap_below:.0f} "
    "Hz, and the closed belt would come within the tolerance of the infinite one at {ring_ripple_below:.0f} Hz.",
)
