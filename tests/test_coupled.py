"""The belt on its sidewalls, attenuation around it and force at the hub, P2 sections 4-5."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import quad

from tyrewave import BAR, TABLE_1, belt, coupled, sidewall as sw
from tyrewave.parameters import B_S_TABLE_1, SIDEWALL_TABLE_1

S = SIDEWALL_TABLE_1
F = np.geomspace(10.0, 5000.0, 300)
W = 2 * np.pi * F
MODES = (0, 2, 4, 6)
LOSSLESS_BELT = TABLE_1.lossless()
LOSSLESS_SIDEWALL = replace(S, bending_loss_factor=0.0, tension_loss_factor=0.0)
#: A sidewall that is nearly not there: no pressure, a vanishing bending stiffness, modulus and mass.
GHOST = replace(S, pressure=0.0, bending_stiffness=1e-12, modulus=1e-6, density=1e-12)


# -- reductions ------------------------------------------------------------------------------------


@pytest.mark.parametrize("m", MODES)
@pytest.mark.parametrize("model", coupled.MODELS)
def test_no_sidewall_is_the_belt_of_p1(m, model):
    """K_s -> 0 gives P1's roots and mobilities, with either sidewall model."""
    k = coupled.wavenumbers(W, TABLE_1, GHOST, m=m, model=model)
    assert np.max(np.abs(coupled.sidewall_stiffness(W, TABLE_1, GHOST, m=m, model=model))) < 1e-3
    assert_allclose(k, belt.wavenumbers(W, TABLE_1, m=m), rtol=1e-6)
    assert_allclose(coupled.input_mobility(W, TABLE_1, GHOST, m=m, model=model),
                    coupled._crossbelt.modal_mobility(W, TABLE_1, m=m), rtol=1e-6)


def test_winkler_limit_below_the_resonance():
    """Far below the belt/sidewall resonance the belt is a tensioned beam on springs 2 K_s(0) / b.

    Checked against the static line stiffness of a tensioned Euler beam on a Winkler
    foundation, from the Fourier integral w(0) = (1 / pi) int_0^inf dk / (B k^4 + N k^2 + K).
    """
    b = replace(TABLE_1, shear_stiffness=np.inf, rotary_inertia=0.0).lossless()
    s = LOSSLESS_SIDEWALL
    K = 2 * sw.dynamic_stiffness(0.0, s).real / b.width
    compliance = quad(lambda k: 1 / (b.bending_stiffness * k**4 + b.tension * k**2 + K), 0, np.inf)[0] / np.pi
    w = 2 * np.pi * 1.0
    Y = coupled.input_mobility(w, b, s, model="below")
    assert_allclose(Y, 1j * w * compliance, rtol=1e-4)
    assert coupled.local_stiffness(b, s)["belt"] == pytest.approx(b.width / compliance, rel=1e-4)


def test_equation_64_is_the_cut_on_with_a_massless_sidewall():
    """k = 0 is a root where 2 K_s / b = omega^2 mu_x: (64), once the sidewall lends no mass."""
    light = replace(LOSSLESS_SIDEWALL, density=1e-9)
    assert coupled.belt_sidewall_resonance(TABLE_1, light) == pytest.approx(
        coupled.winkler_resonance(TABLE_1, light), rel=1e-6)


def test_the_sidewall_mass_lowers_the_resonance():
    """With (27) the arcs add their dynamic mass per length to the belt's b mu_x on each side."""
    t0 = sw.equilibrium_angle(S)
    K0, m_dyn = sw.dynamic_stiffness(0.0, LOSSLESS_SIDEWALL).real, sw.dynamic_mass(t0, S)
    expected = np.sqrt(2 * K0 / (TABLE_1.width * TABLE_1.mass_per_area + 2 * m_dyn)) / (2 * np.pi)
    f = coupled.belt_sidewall_resonance(TABLE_1, S)
    assert f == pytest.approx(expected, rel=1e-6)
    assert f < coupled.winkler_resonance(TABLE_1, S)


@pytest.mark.parametrize("m", (2, 4, 6))
def test_cut_on_of_higher_modes_is_a_root(m):
    """Each cut-on is a zero of the lossless constant term with K_s taken at k_x = 0."""
    f = coupled.cut_on_frequencies(TABLE_1, S, m=m)
    assert f.size and np.all(np.diff(f) > 0)
    w = 2 * np.pi * f[0]
    Ks = coupled.sidewall_stiffness(w, LOSSLESS_BELT, LOSSLESS_SIDEWALL, m=m, kx=0.0).real
    c = belt.dispersion_coefficients(w, LOSSLESS_BELT, m=m, sidewall_stiffness=Ks)[2]
    c_free = belt.dispersion_coefficients(w, LOSSLESS_BELT, m=m)[2]
    assert abs(c) < 1e-8 * abs(c_free)


# -- the sidewall seen by the belt ----------------------------------------------------------------


def test_switch_is_below_then_above_the_ring_frequency():
    f_r = sw.ring_frequency(S)
    Ks = coupled.sidewall_stiffness(W, TABLE_1, S)
    below = F < f_r
    assert_allclose(Ks[below], coupled.sidewall_stiffness(W[below], TABLE_1, S, model="below"))
    assert_allclose(Ks[~below], coupled.sidewall_stiffness(W[~below], TABLE_1, S, model="above"))
    lo, hi = coupled.gap_frequencies(S)
    assert lo < hi == pytest.approx(f_r)


@pytest.mark.parametrize("m", MODES)
def test_the_fixed_point_is_self_consistent(m):
    """Above the ring frequency K_s is the straight sidewall at k_x = Re k_1 of the belt on that K_s."""
    w = W[F > 400]
    Ks = coupled.sidewall_stiffness(w, TABLE_1, S, m=m, model="above", form="eliminated")
    k1 = belt.wavenumbers(w, TABLE_1, m=m, sidewall_stiffness=Ks, form="eliminated")[:, 0]
    free = belt.wavenumbers(w, TABLE_1, m=m, form="eliminated")[:, 0]
    below_cut_on = np.abs(free.imag) > np.abs(free.real)  # no travelling wave: taken at k_x = 0
    kx = np.where(below_cut_on, 0.0, np.abs(k1.real))
    assert_allclose(Ks, sw.straight_stiffness(w, S, kx=kx)[0], rtol=1e-8)
    assert np.any(~below_cut_on)


@pytest.mark.parametrize("m", MODES)
def test_the_plate_fixed_point_is_self_consistent_with_one_of_its_waves(m):
    """The same for the plate strip (the default form), where the wave found may be root 2 (coupled._above's
    step 2): above the pole of K_y both roots of a mode m > 0 travel. At every frequency K_s is the straight
    sidewall at k_x = |Re k| of root 1 or of root 2 of the belt on that K_s; for m = 0 and 2, of root 1."""
    w = W[F > 400]
    Ks = coupled.sidewall_stiffness(w, TABLE_1, S, m=m, model="above")
    k = belt.wavenumbers(w, TABLE_1, m=m, sidewall_stiffness=Ks, form="plate")
    free = belt.wavenumbers(w, TABLE_1, m=m, form="plate")[:, 0]
    below_cut_on = np.abs(free.imag) > np.abs(free.real)  # no travelling wave: taken at k_x = 0
    consistent = [np.isclose(Ks, sw.straight_stiffness(w, S, kx=np.where(below_cut_on, 0.0, np.abs(k[:, j].real)))[0],
                             rtol=1e-8, atol=0) for j in (0, 1)]
    assert np.all(consistent[0] | consistent[1])
    if m in (0, 2):
        assert np.all(consistent[0])
    assert np.any(~below_cut_on)


def _random_tyre(rng):
    """A physical tyre: belt moduli over a decade, sidewall sizes and stiffnesses +-0.3 decade,
    0.3-3.5 bar, losses 0-0.4."""

    def d(half):
        return 10 ** rng.uniform(-half, half)

    width = S.width * d(0.3)
    b = replace(TABLE_1, bending_stiffness=TABLE_1.bending_stiffness * d(0.5),
                shear_stiffness=TABLE_1.shear_stiffness * d(0.5), tension=TABLE_1.tension * d(0.5), width=width,
                bending_loss_factor=rng.uniform(0, 0.4), shear_loss_factor=rng.uniform(0, 0.4),
                tension_loss_factor=rng.uniform(0, 0.4))
    s = replace(S, length=S.length * d(0.3), width=width, thickness=S.thickness * d(0.3),
                bending_stiffness=S.bending_stiffness * d(0.3), modulus=S.modulus * d(0.3),
                pressure=rng.uniform(0.3, 3.5) * BAR, bending_loss_factor=rng.uniform(0, 0.4),
                tension_loss_factor=rng.uniform(0, 0.4))
    return b, s, int(rng.choice([0, 2, 4]))


def test_every_tyre_has_a_self_consistent_passive_fixed_point():
    """1000 random tyres from the ring frequency to 5 kHz: K_s finite, passive, self-consistent; Re Y >= 0.

    Self-consistent: the residual ``|G(q) - q|`` of the k_x = q solved for, G(q) = |Re k| of one of
    the belt's two waves on K_s(q) (q = 0 below a mode's cut-on). The residual is taken in q: K_s of
    a lightly damped sidewall is steep in q near its resonances. With the secant method alone 6 of
    these sets (m = 2, 4) did not converge.
    """
    rng = np.random.default_rng(4)
    for _ in range(1000):
        b, s, m = _random_tyre(rng)
        f_ring = sw.ring_frequency(s)
        w = 2 * np.pi * np.geomspace(f_ring, max(5000.0, 1.5 * f_ring), 60)
        Ks, q = coupled._above(w, b, s, m, coupled.Options())
        G = np.abs(belt.wavenumbers(w, b, m=m, sidewall_stiffness=Ks).real)
        free = belt.wavenumbers(w, b, m=m)[:, 0]
        residual = np.where(np.abs(free.imag) > np.abs(free.real), q, np.min(np.abs(G - q[:, None]), axis=-1))
        Y = coupled.input_mobility(w, b, s, m=m, model="above")
        assert np.all(np.isfinite(Ks)) and np.all(Ks.imag >= 0), (b, s, m)
        assert np.all(residual <= 1e-9 * np.maximum(np.abs(free), q)), (b, s, m)
        assert np.all(np.isfinite(Y)) and np.all(Y.real >= 0), (b, s, m)


def test_where_the_labels_swap_the_fixed_point_follows_the_travelling_wave():
    """Both waves decay nearly as fast as they turn: root 1 (the larger Re k^2) swaps with root 2 as k_x moves.

    A stiff, shear-soft belt on a short, thick sidewall, m = 4 (one of the property test's random sets,
    rounded): k_x is the trace wavenumber of the more travelling wave, root 2 below about 800 Hz and
    root 1 above, and grows smoothly through the swap.
    """
    b = replace(TABLE_1, bending_stiffness=271.17, shear_stiffness=1.9776e5, tension=1.07604e5, width=0.10483,
                bending_loss_factor=0.2602, shear_loss_factor=0.0661, tension_loss_factor=0.00385)
    s = replace(S, length=0.09549, width=0.10483, thickness=9.931e-3, bending_stiffness=1.1542, modulus=1.01861e8,
                pressure=0.92814 * BAR, bending_loss_factor=0.14956, tension_loss_factor=0.04938)
    w = 2 * np.pi * np.linspace(786.0, 830.0, 20)
    Ks = coupled.sidewall_stiffness(w, b, s, m=4, model="above", form="eliminated")
    k = belt.wavenumbers(w, b, m=4, sidewall_stiffness=Ks, form="eliminated")
    j = np.argmax(np.abs(k.real) / np.abs(k), axis=-1)
    kx = np.abs(k[np.arange(w.size), j].real)
    assert j[0] == 1 and j[-1] == 0
    assert_allclose(Ks, sw.straight_stiffness(w, s, kx=kx)[0], rtol=1e-7)
    assert np.all(np.diff(kx) > 0) and np.max(np.abs(np.diff(kx, 2))) < 0.1 * np.min(np.diff(kx))


@pytest.mark.parametrize("m, form", [(m, "eliminated") for m in MODES] + [(0, "plate"), (2, "plate")])
def test_the_fixed_point_is_continuous_along_a_sweep(m, form):
    """Where the self-consistent branch goes on, the solution follows it; it jumps only where the branch ends.

    On a fine sweep, k_x changes between neighbours by a few times the step in ln omega, except near
    a fold, where the branch meets another and both end (near the sidewall's resonances). At every
    larger step no self-consistent wave may lie nearer the neighbour's k_x than the one taken (a
    dense scan of h = |Re k| - q for both waves, independent of the solver). P1 Table 1's
    sidewall (B_s = 17 N m) over the ring frequency to 5 kHz; the preset's is the next test. The plate (the
    default form) holds it for m = 0 and 2; for m = 4 and 6 its branch jumps near the poles of K_y, where
    root 2 travels too and the wave followed may change (the previous tests).
    """
    s = replace(S, bending_stiffness=B_S_TABLE_1)
    w = 2 * np.pi * np.geomspace(sw.ring_frequency(s), 5000.0, 2000)
    Ks = coupled.sidewall_stiffness(w, TABLE_1, s, m=m, model="above", form=form)
    k1 = belt.wavenumbers(w, TABLE_1, m=m, sidewall_stiffness=Ks, form=form)[:, 0]
    free = belt.wavenumbers(w, TABLE_1, m=m, form=form)[:, 0]
    travelling = np.abs(free.imag) <= np.abs(free.real)  # below it k_x = 0, the mode's cut-on
    assert np.all(travelling[np.argmax(travelling):])
    kx, wt = np.abs(k1.real[travelling]), w[travelling]
    jumps = np.flatnonzero(np.abs(np.diff(np.log(kx))) > 4 * np.log(w[1] / w[0]))
    for n in jumps:  # no self-consistent wave nearer the neighbour's k_x than the one taken
        step = 0.999 * abs(kx[n + 1] - kx[n])
        q = np.linspace(kx[n] - step, kx[n] + step, 2001)
        Kq = sw.straight_stiffness(np.full(q.shape, wt[n + 1]), s, kx=q)[0]
        k = belt.wavenumbers(np.full(q.shape, wt[n + 1]), TABLE_1, m=m, sidewall_stiffness=coupled._passive(Kq),
                             form=form)
        h = np.abs(k.real) - q[:, None]
        assert not np.any(np.sign(h[1:]) != np.sign(h[:-1])), (m, wt[n + 1] / (2 * np.pi))


def test_a_steep_stretch_of_the_branch_is_resolved_by_a_finer_sweep():
    """The preset's m = 0 branch is steep near 548 Hz, not broken: four times finer, four times smaller steps."""
    steps = []
    for n in (40, 160):
        w = 2 * np.pi * np.geomspace(540.0, 556.0, n)
        Ks = coupled.sidewall_stiffness(w, TABLE_1, S, model="above")
        kx = np.abs(belt.wavenumbers(w, TABLE_1, sidewall_stiffness=Ks)[:, 0].real)
        steps.append(np.max(np.abs(np.diff(np.log(kx)))))
    assert steps[1] < 0.3 * steps[0]


def test_a_fixed_belt_wave_speed_is_p2s_choice():
    w = W[F > 400]
    Ks = coupled.sidewall_stiffness(w, TABLE_1, S, model="above", belt_wave_speed=100.0, bending=False)
    assert_allclose(Ks, sw.straight_stiffness(w, S, kx=w / 100.0, bending=False)[0])


def test_the_coupled_sidewall_without_bending_is_the_oblique_membrane_and_rod():
    """Through coupled: with B_s -> 0 the exact strip on the belt's own k_x is the (57)/(62) form, corrected."""
    soft = replace(S, bending_stiffness=1e-9)
    w = W[F > 600]
    for c_x in (60.0, 100.0):
        exact = coupled.sidewall_stiffness(w, TABLE_1, soft, model="above", belt_wave_speed=c_x)
        membrane = coupled.sidewall_stiffness(w, TABLE_1, soft, model="above", belt_wave_speed=c_x, bending=False)
        assert_allclose(exact, membrane, rtol=1e-3)
    # on the belt's own wave (B_s = 1e-7 N m: softer strips are too near their poles for round-off)
    soft = replace(S, bending_stiffness=1e-7)
    _, kx = coupled._above(w, TABLE_1, soft, 0, coupled.Options())
    assert np.all(kx > 0)
    own = coupled.sidewall_stiffness(w, TABLE_1, soft, model="above")
    assert_allclose(own, sw.straight_stiffness(w, soft, kx=kx, bending=False)[0], rtol=1e-2)


def test_gap_lower_edge_is_the_first_across_sidewall_resonance():
    lo, _ = coupled.gap_frequencies(S)
    k1 = sw.out_of_plane_wavenumbers(2 * np.pi * lo, LOSSLESS_SIDEWALL)[0].real
    assert k1 * S.length == pytest.approx(np.pi)
    # a tension-only sidewall: the string's first mode c_t / (2 l_s)
    string = replace(S, bending_stiffness=1e-9)
    c_t = np.sqrt(sw.sidewall_tension(sw.equilibrium_angle(S), S) / S.mass_per_area)
    assert coupled.gap_frequencies(string)[0] == pytest.approx(c_t / (2 * S.length), rel=1e-4)


# -- passivity and decay ----------------------------------------------------------------------------


@pytest.mark.parametrize("pressure_bar", (0.0, 1.0, 2.0, 3.0))
@pytest.mark.parametrize("m", MODES)
def test_every_input_mobility_is_passive(pressure_bar, m):
    b, s = coupled.at_pressure(TABLE_1, S, pressure_bar * BAR)
    Ks = coupled.sidewall_stiffness(W, b, s, m=m)
    assert np.all(Ks.imag >= 0)
    assert np.all(coupled.input_mobility(W, b, s, m=m).real >= 0)
    assert np.all(coupled.wavenumbers(W, b, s, m=m).imag <= 1e-12)


@settings(max_examples=40, deadline=None)
@given(p=st.floats(0.0, 3.5), length=st.floats(0.06, 0.14), width=st.floats(0.1, 0.25),
       eta=st.floats(0.02, 0.3), f=st.floats(5.0, 5000.0))
def test_any_tyre_absorbs_power(p, length, width, eta, f):
    b, s = coupled.at_pressure(replace(TABLE_1, width=width), replace(S, length=length, width=width,
                                                                      bending_loss_factor=eta), p * BAR)
    w = 2 * np.pi * np.array([f, 1.05 * f])
    assert np.all(coupled.input_mobility(w, b, s).real >= 0)
    assert np.all(np.abs(coupled.attenuation(w, b, s)) <= 1.0 + 1e-9)


# -- attenuation around the belt --------------------------------------------------------------------


def test_attenuation_limits():
    """1 beside the force, tiny below the resonance (no wave propagates), decays with distance above it."""
    assert_allclose(coupled.attenuation(W, TABLE_1, S, distance=0.0), 1.0)
    f0 = coupled.belt_sidewall_resonance(TABLE_1, S)
    low = F < f0 / 2
    assert np.all(np.abs(coupled.attenuation(W[low], TABLE_1, S)) < 1e-4)
    high = (F > 2 * f0) & (F < sw.ring_frequency(S))
    near, far = (np.abs(coupled.attenuation(W[high], TABLE_1, S, distance=x)) for x in (0.3, 0.9))
    assert np.all(far < near)


def test_attenuation_is_the_travelling_wave_when_damping_is_light():
    """Well above cut-on with little damping the far side sees root 1: |a3/a2| -> |V_1| / |V_1 + V_2|."""
    b = replace(TABLE_1, bending_loss_factor=1e-4, shear_loss_factor=1e-4, tension_loss_factor=1e-4)
    s = replace(S, bending_loss_factor=1e-4)
    w = 2 * np.pi * np.array([250.0, 300.0])
    Ks = coupled.sidewall_stiffness(w, b, s)
    k, V = belt.line_force_waves(w, b, sidewall_stiffness=Ks)
    a = coupled.attenuation(w, b, s)
    assert_allclose(np.abs(a), np.abs(V[:, 0]) / np.abs(V.sum(axis=1)), rtol=2e-2)


def test_pressure_acts_on_belt_and_sidewall():
    b, s = coupled.at_pressure(TABLE_1, S, 2 * BAR)
    assert b.tension == pytest.approx(2 * BAR * TABLE_1.radius)
    assert b.tension_y == pytest.approx(sw.sidewall_tension(sw.equilibrium_angle(S), s))
    b0, s0 = coupled.at_pressure(TABLE_1, S, 0.0)
    assert b0.tension == 0 and b0.tension_y == 0 and s0.pressure == 0
    K = [sw.dynamic_stiffness(0.0, coupled.at_pressure(TABLE_1, S, p * BAR)[1]).real for p in (0, 1, 2, 3)]
    assert np.all(np.diff(K) > 0)


# -- the hub -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("model", coupled.MODELS)
def test_equation_66_is_the_two_mass_model(model):
    """Pad and hub masses on the sidewall two-port, solved directly: w_4 / w_1 is (66)."""
    w = W if model != "above" else W[F > 400]
    mp, M = 0.66, coupled.HUB_MASS
    K_in, K_T, K_hub = coupled.pad_stiffness(w, S, model=model)
    A = np.zeros(w.shape + (2, 2), complex)
    A[:, 0, 0], A[:, 0, 1] = K_in - w**2 * mp, -K_T
    A[:, 1, 0], A[:, 1, 1] = -K_T, K_hub - w**2 * M
    x = np.linalg.solve(A, np.stack([np.ones_like(w), np.zeros_like(w)], -1)[..., None])[..., 0]
    assert_allclose(coupled.hub_acceleration_ratio(w, S, model=model), x[:, 1] / x[:, 0], rtol=1e-10)


def test_straight_two_port_is_reciprocal_and_symmetric():
    """Above the ring frequency the hub end's stiffness is the belt end's: the 2 x 2 strip matrix."""
    w = W[F > 400]
    Km = sw.out_of_plane_stiffness_matrix(w, S)
    assert_allclose(Km[:, 0, 1], Km[:, 1, 0], rtol=1e-8)
    assert_allclose(Km[:, 1, 1], Km[:, 0, 0], rtol=1e-8)


def test_hub_follows_the_pad_at_low_frequency_and_hops():
    assert abs(coupled.hub_acceleration_ratio(2 * np.pi * 0.1, S)) == pytest.approx(1.0, rel=1e-3)
    f_hop = coupled.wheel_hop_frequency(LOSSLESS_SIDEWALL)
    f = np.geomspace(5, 100, 2001)
    r = np.abs(coupled.hub_acceleration_ratio(2 * np.pi * f, LOSSLESS_SIDEWALL))
    assert f[np.argmax(r)] == pytest.approx(f_hop, rel=2e-3)
    heavy = np.abs(coupled.hub_acceleration_ratio(2 * np.pi * 200.0, S, hub_mass=1e6))
    assert heavy < 1e-4


def test_force_through_the_whole_belt_peaks_at_the_belt_sidewall_resonance():
    """F_hub / F -> 1 statically and has its pole at the lossless m = 0 cut-on."""
    assert abs(coupled.hub_force_ratio(2 * np.pi * 0.01, TABLE_1, S)) == pytest.approx(1.0, rel=1e-3)
    f0 = coupled.belt_sidewall_resonance(TABLE_1, S)
    f = np.geomspace(f0 / 1.5, f0 * 1.5, 3001)
    r = np.abs(coupled.hub_force_ratio(2 * np.pi * f, LOSSLESS_BELT, LOSSLESS_SIDEWALL))
    assert f[np.argmax(r)] == pytest.approx(f0, rel=1e-3)


def test_input_accelerance_limits():
    """Low frequency: omega^2 over the belt's local stiffness; high frequency: bounded by the pad mass."""
    w = 2 * np.pi * 1.0
    A = coupled.input_accelerance(w, TABLE_1, S)
    assert_allclose(np.real(-w**2 / A), coupled.local_stiffness(TABLE_1, S)["belt"], rtol=1e-3)
    heavy = coupled.input_accelerance(2 * np.pi * 1000.0, TABLE_1, S, pad_mass=1e3)  # mass law
    extra = 1e3 - TABLE_1.mass_per_area * TABLE_1.width * coupled.PAD_DIAMETER
    assert_allclose(heavy, 1 / extra, rtol=1e-3)


# -- bad input ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("call, match", [
    (lambda: coupled.at_pressure(TABLE_1, S, -1.0), "pressure"),
    (lambda: coupled.at_pressure(TABLE_1, S, np.nan), "pressure"),
    (lambda: coupled.at_pressure(TABLE_1, S, "two bar"), "pressure"),
    (lambda: coupled.sidewall_stiffness(W, TABLE_1, S, model="middle"), "model"),
    (lambda: coupled.sidewall_stiffness(W, TABLE_1, S, belt_wave_speed=0.0), "belt_wave_speed"),
    (lambda: coupled.sidewall_stiffness(0.0, TABLE_1, S, model="above"), "omega"),
    (lambda: coupled.input_mobility(np.nan, TABLE_1, S), "omega"),
    (lambda: coupled.input_mobility(W, TABLE_1, S, m=-2), "m"),
    (lambda: coupled.attenuation(0.0, TABLE_1, S), "omega"),
    (lambda: coupled.attenuation(W, TABLE_1, S, distance=np.inf), "x"),
    (lambda: coupled.pad_stiffness(W, S, pad_diameter=0.0), "pad_diameter"),
    (lambda: coupled.hub_acceleration_ratio(W, S, hub_mass=-30.0), "hub_mass"),
    (lambda: coupled.wheel_hop_frequency(S, hub_mass=np.nan), "hub_mass"),
    (lambda: coupled.input_accelerance(W, TABLE_1, S, pad_mass=-1.0), "pad_mass"),
    (lambda: coupled.band_attenuation(TABLE_1, S, 1000.0, 400.0), "band"),
    (lambda: coupled.pad_stiffness(W, S, model="middle"), "model"),
])
def test_bad_input_is_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_shapes_follow_omega():
    w = W.reshape(20, 15)
    assert coupled.sidewall_stiffness(w, TABLE_1, S).shape == w.shape
    assert coupled.wavenumbers(w, TABLE_1, S).shape == w.shape + (2,)
    assert coupled.input_mobility(w, TABLE_1, S).shape == w.shape
    assert np.shape(coupled.hub_acceleration_ratio(2 * np.pi * 50.0, S)) == ()
    assert np.shape(coupled.sidewall_stiffness(2 * np.pi * 500.0, TABLE_1, S)) == ()


# -- the exact line-force solution: a Fourier integral over k with the sidewall at every k ---------------


def test_integral_without_a_sidewall_is_equation_34():
    """The quadrature (Filon's rule through the poles) against P1 (34), near and far from the force."""
    w = 2 * np.pi * np.array([400.0, 1000.0, 3000.0])
    for x in (0.0, 0.3, np.pi * TABLE_1.radius):
        exact = coupled.transfer_mobility(w, TABLE_1, GHOST, x, model="above", method="integral")
        assert_allclose(exact, belt.transfer_mobility(w, TABLE_1, x), rtol=5e-3)


@pytest.mark.parametrize("m", (2, 6))
def test_integral_of_a_cross_belt_mode_without_a_sidewall_is_p1(m):
    w = 2 * np.pi * np.array([400.0, 2000.0])
    exact = coupled.input_mobility(w, TABLE_1, GHOST, m=m, model="above", method="integral")
    assert_allclose(exact, coupled._crossbelt.modal_mobility(w, TABLE_1, m=m), rtol=5e-3)


def test_integral_below_the_ring_frequency_is_the_roots():
    w = W[F < sw.ring_frequency(S)]
    assert_allclose(coupled.input_mobility(w, TABLE_1, S, method="integral"), coupled.input_mobility(w, TABLE_1, S))


def test_integral_is_passive_and_converged(monkeypatch):
    w = 2 * np.pi * np.array([360.0, 700.0, 1500.0, 4000.0])
    Y = coupled.input_mobility(w, TABLE_1, S, method="integral")
    a = coupled.attenuation(w, TABLE_1, S)
    assert np.all(Y.real >= 0) and np.all(np.abs(a) <= 1)
    monkeypatch.setattr(coupled, "_N_LINEAR", 2 * coupled._N_LINEAR)
    monkeypatch.setattr(coupled, "_N_TAIL", 2 * coupled._N_TAIL)
    monkeypatch.setattr(coupled, "_K_MAX", 2 * coupled._K_MAX)
    assert_allclose(coupled.input_mobility(w, TABLE_1, S, method="integral"), Y, rtol=1e-2)
    assert_allclose(coupled.attenuation(w, TABLE_1, S), a, rtol=2e-2)


@pytest.mark.parametrize("call", [
    lambda: coupled.input_mobility(W, TABLE_1, S, method="residues"),
    lambda: coupled.attenuation(W, TABLE_1, S, method="exact"),
    lambda: coupled.attenuation(W, TABLE_1, S, belt_wave_speed=100.0),
])
def test_bad_method_is_named(call):
    with pytest.raises(ValueError, match="method|belt_wave_speed"):
        call()


def test_the_printed_sidewall_forms_are_an_option_of_the_coupled_model():
    """sidewall_form="paper" takes P2 section 3 as printed; at k_x = 0 (a cut-on) both forms of (57) agree."""
    w = W[(F > 500) & (F < 2000)]
    exact = coupled.sidewall_stiffness(w, TABLE_1, S, model="above", belt_wave_speed=100.0, bending=False)
    paper = coupled.sidewall_stiffness(w, TABLE_1, S, model="above", belt_wave_speed=100.0, bending=False,
                                       sidewall_form="paper")
    assert_allclose(paper, sw.straight_stiffness(w, S, kx=w / 100.0, bending=False, form="paper")[0])
    assert np.max(np.abs(paper / exact - 1)) > 0.3
    at_cut_on = [coupled.sidewall_stiffness(w, TABLE_1, S, model="above", kx=0.0, bending=False, sidewall_form=f)
                 for f in ("exact", "paper")]
    assert_allclose(*at_cut_on)
    with pytest.raises(ValueError, match="sidewall_form"):
        coupled.sidewall_stiffness(w, TABLE_1, S, sidewall_form="printed")


def test_the_resonance_with_the_sidewalls_mass_is_the_cut_on():
    """(64) with the two sidewalls' energy mass added is the m = 0 cut-on below the ring frequency; the sidewall's
    own resonance is where its K_s of (27) passes through zero."""
    assert_allclose(coupled.winkler_resonance(TABLE_1, S, mass_form="energy"),
                    coupled.belt_sidewall_resonance(TABLE_1, S), rtol=1e-6)
    assert coupled.winkler_resonance(TABLE_1, S, mass_form="paper") < coupled.winkler_resonance(TABLE_1, S)
    f0 = sw.own_resonance(S)
    assert abs(sw.dynamic_stiffness(2 * np.pi * f0, S).real) < 1e-9 * abs(sw.dynamic_stiffness(0.0, S))


def test_coupled_cut_ons_take_m_as_a_keyword_and_the_old_positional_call_warns():
    s = SIDEWALL_TABLE_1
    new = coupled.cut_on_frequency(TABLE_1, s, m=2)
    with pytest.warns(DeprecationWarning, match="as a keyword"):
        old = coupled.cut_on_frequency(TABLE_1, s, 2)
    assert old == new
    with pytest.warns(DeprecationWarning, match="as a keyword"):
        assert_allclose(coupled.cut_on_frequencies(TABLE_1, s, 0), coupled.cut_on_frequencies(TABLE_1, s, m=0))
    assert coupled.cut_on_frequency(TABLE_1, s) == coupled.cut_on_frequency(TABLE_1, s, m=0)


# -- signatures: kx, the options, one route to the mobility -----------------------------------------


@pytest.mark.parametrize("bad", ["fast", np.nan, np.inf, 1.0 + 2.0j, [100.0, None]])
def test_a_bad_kx_is_named_kx(bad):
    w = 2 * np.pi * np.array([500.0, 1000.0])
    with pytest.raises(ValueError, match=r"^kx must be (real|finite) wavenumbers along the belt \[rad/m\]"):
        coupled.sidewall_stiffness(w, TABLE_1, S, kx=bad)
    with pytest.raises(ValueError, match=r"^kx must be"):
        sw.straight_stiffness(w, S, kx=bad)  # and in the sidewall module, where every kx goes through k'
    # a real kx of either sign is a trace wavenumber: the sidewall sees k_x^2
    assert_allclose(coupled.sidewall_stiffness(w, TABLE_1, S, kx=-w / 100.0),
                    coupled.sidewall_stiffness(w, TABLE_1, S, kx=w / 100.0))


#: One cheap call of every public function of coupled that takes ``**options``, with an unknown keyword added.
_OPTION_CALLS = {
    "sidewall_stiffness": lambda **kw: coupled.sidewall_stiffness(W[:3], TABLE_1, S, **kw),
    "wavenumbers": lambda **kw: coupled.wavenumbers(W[:3], TABLE_1, S, **kw),
    "transfer_mobility": lambda **kw: coupled.transfer_mobility(W[:3], TABLE_1, S, 0.1, **kw),
    "input_mobility": lambda **kw: coupled.input_mobility(W[:3], TABLE_1, S, **kw),
    "attenuation": lambda **kw: coupled.attenuation(W[:3], TABLE_1, S, **kw),
    "band_attenuation": lambda **kw: coupled.band_attenuation(TABLE_1, S, 100.0, 200.0, n=3, **kw),
    "input_accelerance": lambda **kw: coupled.input_accelerance(W[:3], TABLE_1, S, **kw),
    "cut_on_frequencies": lambda **kw: coupled.cut_on_frequencies(TABLE_1, S, f_max=200.0, **kw),
    "cut_on_frequency": lambda **kw: coupled.cut_on_frequency(TABLE_1, S, f_max=200.0, **kw),
    "belt_sidewall_resonance": lambda **kw: coupled.belt_sidewall_resonance(TABLE_1, S, f_max=200.0, **kw),
}


def _takes_options(f):
    import inspect

    return any(p.kind is inspect.Parameter.VAR_KEYWORD for p in inspect.signature(f).parameters.values())


def test_every_public_function_with_options_is_checked_here():
    public = {name for name in coupled.__all__ if callable(getattr(coupled, name))
              and not isinstance(getattr(coupled, name), type)}
    assert {name for name in public if _takes_options(getattr(coupled, name))} == set(_OPTION_CALLS)


@pytest.mark.parametrize("name", sorted(_OPTION_CALLS))
def test_an_unknown_option_is_a_value_error_naming_it_and_the_valid_ones(name):
    with pytest.raises(ValueError, match=rf"^{name}\(\) got unknown keyword\(s\) 'modle'; the valid ones are "
                                         r"model, belt_wave_speed, bending, sidewall_form"):
        _OPTION_CALLS[name](modle="above")


@pytest.mark.parametrize("name", sorted(_OPTION_CALLS))
def test_the_docstring_of_a_function_with_options_lists_them(name):
    from dataclasses import fields

    doc = getattr(coupled, name).__doc__
    assert all(f"``{f.name}``" in doc for f in fields(coupled.Options)), name


def test_options_annotate_an_optional_belt_wave_speed():
    from typing import get_type_hints

    assert get_type_hints(coupled.Options)["belt_wave_speed"] == float | None


def test_cut_on_with_a_belt_wave_speed_is_where_that_models_root_passes_through_zero():
    """The cut-on honours belt_wave_speed as wavenumbers does: the sidewall at k_x = omega / c_x, not at 0."""
    c = 100.0
    f_default = coupled.cut_on_frequency(TABLE_1, S, m=4)
    f_c = coupled.cut_on_frequency(TABLE_1, S, m=4, belt_wave_speed=c)
    assert f_c > sw.ring_frequency(S)  # where k_x matters: the straightened sidewall
    assert abs(f_c / f_default - 1) > 0.1  # P2's choice moves this cut-on by a fifth
    assert_allclose(coupled.cut_on_frequencies(TABLE_1, S, m=4, belt_wave_speed=c)[0], f_c)

    def root_1(f, **kw):
        return abs(coupled.wavenumbers(2 * np.pi * f, LOSSLESS_BELT, LOSSLESS_SIDEWALL, m=4, **kw)[0])

    # the lossless root of the same model goes through k = 0 there, and not at the other model's cut-on
    # (just above a cut-on k grows as the square root of the distance to it: 1e-9 of it gives a few per cent of k)
    assert root_1(f_c * (1 + 1e-9), belt_wave_speed=c) < 1e-2 * root_1(f_c * 1.001, belt_wave_speed=c)
    assert root_1(f_default * (1 + 1e-9), belt_wave_speed=c) > 0.5 * root_1(f_c * 1.001, belt_wave_speed=c)
    # below the ring frequency the sidewall does not see k_x: the m = 0 cut-on stays
    assert coupled.belt_sidewall_resonance(TABLE_1, S, belt_wave_speed=c) == coupled.belt_sidewall_resonance(TABLE_1, S)


def test_the_mobility_has_one_route_and_the_attenuation_is_its_ratio(monkeypatch):
    """input_mobility, transfer_mobility and attenuation (method="roots") reach P1 (34) through one function,
    the modal mobility, on a sidewall solved once; a_3 / a_2 is exactly Y(x) / Y(0)."""
    from tyrewave import crossbelt

    x = np.pi * TABLE_1.radius
    w = W[::15]
    calls, solves = [], []
    modal, solve = crossbelt.modal_mobility, coupled._solve
    monkeypatch.setattr(crossbelt, "modal_mobility", lambda *a, **k: calls.append(k["m"]) or modal(*a, **k))
    monkeypatch.setattr(coupled, "_solve", lambda *a, **k: solves.append(1) or solve(*a, **k))
    ratio = coupled.attenuation(w, TABLE_1, S, method="roots")
    assert calls == [0, 0] and len(solves) == 1  # both distances on one sidewall solution
    Y0 = coupled.input_mobility(w, TABLE_1, S)
    Yx = coupled.transfer_mobility(w, TABLE_1, S, x)
    assert calls == [0, 0, 0, 0] and len(solves) == 3
    np.testing.assert_array_equal(ratio, Yx / Y0)
    assert_allclose(coupled.input_accelerance(w, TABLE_1, S, pad_mass=0.0),
                    1j * w * Y0 / TABLE_1.width)  # no pad mass: the accelerance is i omega Y / b


def test_a_lossless_sidewall_has_an_answer_above_its_ring_frequency():
    """Near the straightened sidewall's resonances in k_x |K_s| reaches 1e16 N/m^2; lossless, it stays real."""
    b0, s0 = TABLE_1.lossless(), replace(SIDEWALL_TABLE_1, bending_loss_factor=0.0)
    w = 2 * np.pi * np.geomspace(300.0, 1500.0, 100)
    Ks = coupled.sidewall_stiffness(w, b0, s0)
    assert np.all(np.isfinite(Ks)) and np.all(Ks.imag == 0)
    assert np.all(np.isfinite(coupled.wavenumbers(w, b0, s0)))
