"""The sidewall below its ring frequency, P2 section 2."""

import inspect
import warnings
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose, assert_array_equal
from scipy.integrate import quad

from tyrewave import BAR, derivations, sidewall as sw
from tyrewave.parameters import SIDEWALL_FIG7, SIDEWALL_TABLE_1, Sidewall

S = SIDEWALL_TABLE_1
THETA = np.linspace(0.05, np.pi / 2, 200)


def test_height_and_bulge_of_the_arc():
    t = 0.7
    R = sw.arc_radius(t, S)
    assert_allclose(sw.height(t, S), 2 * R * np.sin(t))  # the chord
    assert_allclose(sw.bulge(t, S), R * (1 - np.cos(t)))  # the sagitta
    assert_allclose(R * 2 * t, S.length)  # inextensible


def test_displacement_ratio_is_the_ratio_of_the_geometric_derivatives():
    h = 1e-6
    for t in (0.2, 0.6, 1.2):
        dh = (sw.height(t + h, S) - sw.height(t - h, S)) / (2 * h)
        db = (sw.bulge(t + h, S) - sw.bulge(t - h, S)) / (2 * h)
        assert_allclose(sw.displacement_ratio(t), db / dh, rtol=1e-7)
    assert_allclose(sw.displacement_ratio(1e-3), -3 / (4 * 1e-3), rtol=1e-4)  # small-angle limit


def test_printed_equation_6_does_not_follow_from_3_to_5():
    derived, printed = derivations.sidewall_displacement_ratio()
    assert sp.simplify(derived - printed) != 0
    assert not np.allclose(sw.displacement_ratio(THETA), sw.displacement_ratio_printed(THETA), rtol=0.1)
    # but (8) is the small-angle form of the printed (6)
    assert_allclose(sw.displacement_ratio_printed(0.05), sw.displacement_ratio_small_angle(0.05), rtol=1e-3)


def test_equilibrium_angle_balances_the_pressure():
    for s in (S, SIDEWALL_FIG7, replace(S, length=0.3)):
        t0 = sw.equilibrium_angle(s)
        assert_allclose(t0 / np.cos(t0), s.length / s.width, rtol=1e-12)
        assert abs(sw.static_force(t0, s)) < 1e-9 * s.pressure * s.width


@pytest.mark.parametrize("bad", [0.5, (S, SIDEWALL_FIG7), SimpleNamespace(length=np.array([0.1, 0.2]), width=0.16),
                                 SimpleNamespace(length=0.1, width=0.0)], ids=["angle", "two", "array", "zero-width"])
def test_equilibrium_angle_takes_one_sidewall_and_says_so(bad):
    # a Sidewall holds scalars; what is not one sidewall gets a ValueError naming the parameter, not an
    # AttributeError or numpy's "truth value of an array" from inside the root finder
    with pytest.raises(ValueError, match="sidewall must be one Sidewall"):
        sw.equilibrium_angle(bad)
    with pytest.raises(ValueError, match="sidewall must be one Sidewall"):
        sw.ring_frequency(bad)  # and so does every function taking theta_0 by default


def test_angle_under_load_takes_one_force_and_says_so():
    with pytest.raises(ValueError, match="force must be one static force"):
        sw.angle_under_load(np.array([0.0, -1e4]), S)
    with pytest.raises(ValueError, match="finite"):
        sw.angle_under_load(np.nan, S)
    assert sw.angle_under_load(np.float64(0.0), S) == sw.angle_under_load(0.0, S)


def test_volume_is_stationary_at_the_equilibrium_angle():
    t0 = sw.equilibrium_angle(S)
    h = 1e-6
    numeric = (sw.cavity_volume(t0 + h, S) - sw.cavity_volume(t0 - h, S)) / (2 * h)
    assert abs(numeric) < 1e-8 * sw.cavity_volume(t0, S)
    assert abs(sw.cavity_volume_slope(t0, S)) < 1e-12
    assert np.all(sw.cavity_volume(t0, S) >= sw.cavity_volume(THETA, S) - 1e-15)  # the maximum
    for t in (0.3, 0.9, 1.4):
        num = (sw.cavity_volume(t + h, S) - sw.cavity_volume(t - h, S)) / (2 * h)
        assert_allclose(sw.cavity_volume_slope(t, S), num, rtol=1e-6)


def test_tension_stiffness_is_force_slope_over_height_slope():
    h = 1e-6
    for t in (0.3, 0.8, 1.3):
        dF = (sw.static_force(t + h, S) - sw.static_force(t - h, S)) / (2 * h)
        dw = (sw.height(t + h, S) - sw.height(t - h, S)) / (2 * h)
        assert_allclose(sw.tension_stiffness(t, S).real, 0.5 * dF / dw, rtol=1e-6)
    r = derivations.sidewall_tension_stiffness()
    assert sp.simplify(r["derived"] - r["printed_17"]) == 0
    assert sp.simplify(r["small_angle"] - r["printed_18"]) == 0


def test_stiffness_minimum_is_p_pi_over_4_at_a_right_angle():
    assert_allclose(sw.tension_stiffness(np.pi / 2, S).real, S.pressure * np.pi / 4)
    K = sw.tension_stiffness(THETA, S).real
    assert np.argmin(K) == THETA.size - 1 and np.all(np.diff(K) < 0)


def test_small_angle_forms_hold_where_the_angle_is_small():
    t = np.linspace(0.05, 0.6, 30)
    rel = sw.tension_stiffness_small_angle(t, S) / sw.tension_stiffness(t, S).real - 1
    assert np.all(np.abs(rel) < 0.15 * t**2)  # the first neglected term of (7) is O(theta^2) relative
    rel_b = sw.arc_bending_stiffness_small_angle(t, S, coefficient=30.0) / sw.arc_bending_stiffness(t, S) - 1
    assert np.all(np.abs(rel_b) < 0.2 * t**2)


def test_cubic_aspect_law_is_the_small_angle_limit():
    for ratio in (0.05, 0.1, 0.2):
        s = replace(S, length=ratio * S.width)
        t0 = sw.equilibrium_angle(s)
        assert_allclose(sw.tension_stiffness(t0, s).real, sw.tension_stiffness_aspect(s), rtol=4 * ratio**2)


def test_arc_bending_stiffness_against_the_strain_energy_integrated_numerically():
    """P2 (22)-(25): w = (R / B) int M dM/dF d theta with M = F R (cos - cos theta_0)."""
    lossless = replace(S, bending_loss_factor=0.0)
    for t0 in (0.2, 0.6, 1.2):
        R = sw.arc_radius(t0, S)
        w = R / S.bending_stiffness * quad(lambda t, R=R, t0=t0: (R * (np.cos(t) - np.cos(t0))) ** 2, -t0, t0)[0]
        assert_allclose(sw.arc_bending_stiffness(t0, lossless).real, 1 / w, rtol=1e-10)
    r = derivations.sidewall_arc_bending()
    assert sp.simplify(r["derived"] - r["printed_25"]) == 0
    assert sp.simplify(r["series"] - 30 * sp.Symbol("B_s", positive=True)
                       / (sp.Symbol("theta", positive=True) ** 2 * sp.Symbol("l_s", positive=True) ** 3)) == 0


def test_angle_under_load():
    t0 = sw.equilibrium_angle(S)
    assert_allclose(sw.angle_under_load(0.0, S), t0)
    t1 = sw.angle_under_load(-0.5 * S.pressure * S.width, S)
    assert t1 > t0 and sw.tension_stiffness(t1, S).real < sw.tension_stiffness(t0, S).real  # load softens
    assert_allclose(sw.static_force(t1, S), -0.5 * S.pressure * S.width)
    assert sw.angle_under_load(2e3, S) < t0  # an outward (centrifugal) force stiffens
    with pytest.raises(ValueError, match="largest compressive load"):
        sw.angle_under_load(-1.01 * S.pressure * S.width, S)


def test_dynamic_stiffness_forms_and_the_resonance():
    w = 2 * np.pi * np.array([0.0, 50.0, 150.0])
    K = sw.dynamic_stiffness(w, S)
    t0 = sw.equilibrium_angle(S)
    assert_allclose(K[0], sw.arc_bending_stiffness(t0, S) + sw.tension_stiffness(t0, S))
    assert np.all(np.diff(K.real) < 0)  # a mass above a spring
    assert np.all(K.imag >= 0)  # passive
    m = sw.dynamic_mass(t0, S)
    assert_allclose(K[2], K[0] - w[2] ** 2 * m)
    paper = sw.dynamic_stiffness(w, S, form="paper")
    assert_allclose(paper[0].real, 32 * S.bending_stiffness / (t0**2 * S.length**3)
                    + sw.tension_stiffness_small_angle(t0, S))


def test_dynamic_mass_forms():
    """The energy mass (default) beside the lumped equilibrium of P2 (1)-(2), (10) and the printed (27)."""
    t = np.array([0.2, sw.equilibrium_angle(S), 1.2])
    m = S.modal_mass
    assert_allclose(sw.dynamic_mass(t, S, form="equilibrium"), m * (1 - sw.displacement_ratio(t) / np.tan(t)))
    assert_allclose(sw.dynamic_mass(t, S, form="paper"), m * (1 + 3 * (6 - 5 * t**2 + t**4) / (t**2 * (6 - t**2))))
    assert_allclose(sw.dynamic_mass(t, S), sw.dynamic_mass(t, S, form="energy"))
    assert np.all(sw.dynamic_mass(t, S) > 2 / 7 * S.mass_per_area * S.length)  # more than the radial motion alone
    with pytest.warns(DeprecationWarning, match="equilibrium"):
        old = sw.dynamic_mass(t, S, form="exact")
    assert_allclose(old, sw.dynamic_mass(t, S, form="equilibrium"))
    with pytest.warns(DeprecationWarning, match="equilibrium"):
        old = sw.dynamic_stiffness(2 * np.pi * 100.0, S, form="exact")
    assert_allclose(old, sw.dynamic_stiffness(2 * np.pi * 100.0, S, form="equilibrium"))
    with pytest.raises(ValueError, match="form must be"):
        sw.dynamic_mass(0.5, S, form="both")


@pytest.mark.parametrize("theta", [0.5, np.linspace(0.05, 1.5, 7), np.full((2, 3), 0.4)])
def test_dynamic_mass_preserves_shape_and_is_continuous_at_the_series_switch(theta):
    assert np.shape(sw.dynamic_mass(theta, S)) == np.shape(theta)
    edge = sw._SERIES_BELOW
    assert_allclose(sw.dynamic_mass(edge * (1 - 1e-12), S), sw.dynamic_mass(edge, S), rtol=1e-10)


def test_stiffness_grows_with_pressure_and_falls_with_aspect_ratio():
    t = [sw.tension_stiffness(sw.equilibrium_angle(replace(S, pressure=p)), replace(S, pressure=p)).real
         for p in (0.5 * BAR, 1 * BAR, 2 * BAR)]
    assert_allclose(np.array(t) / t[0], [1, 2, 4])  # proportional to P at fixed geometry
    k = [sw.tension_stiffness(sw.equilibrium_angle(replace(S, width=b)), replace(S, width=b)).real
         for b in (0.1, 0.15, 0.2)]
    assert np.all(np.diff(k) > 0)


def test_ring_frequency():
    t0 = sw.equilibrium_angle(S)
    assert_allclose(sw.ring_frequency(S), t0 / (np.pi * S.length) * np.sqrt(S.modulus / S.density))


@pytest.mark.parametrize("theta", [0.0, -0.1, np.pi / 2 + 0.01, np.nan])
def test_angles_outside_the_range(theta):
    with pytest.raises(ValueError, match="theta must lie"):
        sw.tension_stiffness(theta, S)


@pytest.mark.parametrize("field, value", [("length", 0.0), ("length", -0.1), ("pressure", -1.0),
                                          ("width", 0.0), ("thickness", -1e-3), ("density", np.nan)])
def test_invalid_sidewall(field, value):
    with pytest.raises(ValueError, match=field):
        replace(S, **{field: value})


def test_sidewall_fields():
    s = Sidewall(length=0.1, width=0.16, pressure=0.0, bending_stiffness=17.0, modulus=6.7e7, density=1.6e3,
                 thickness=7e-3)
    assert_allclose(s.mass_per_area, 11.2)
    assert_allclose(s.modal_mass, 0.56)


# ---------------------------------------------------------------- above the ring frequency (P2 section 3)
from tyrewave.conventions import complex_modulus  # noqa: E402

W = 2 * np.pi * np.array([20.0, 300.0, 1000.0, 3000.0])


def test_out_of_plane_roots_solve_equation_39():
    k = sw.out_of_plane_wavenumbers(W, S)
    t0 = sw.equilibrium_angle(S)
    B = complex_modulus(S.bending_stiffness, S.bending_loss_factor)
    chi = sw.sidewall_tension(t0, S) / B
    kb4 = W[:, None] ** 2 * S.mass_per_area / B
    assert np.max(np.abs(k**4 + chi * k**2 - kb4) / np.abs(kb4 + np.abs(chi * k**2))) < 1e-10
    assert np.all(k.imag <= 0)


def test_equation_50_corrected_is_the_exact_strip():
    KQ, KQT = sw.out_of_plane_stiffness(W, S)
    k = sw.out_of_plane_wavenumbers(W, S)
    k1, ke = k[:, 0], 1j * k[:, 1]
    B = complex_modulus(S.bending_stiffness, S.bending_loss_factor)
    chi = sw.sidewall_tension(sw.equilibrium_angle(S), S) / B
    a = np.exp(-2j * k1 * S.length)
    corrected = B * k1 * ke * (1j * ke * (1 + a) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - a))
                               - k1 * (ke**2 - chi) / (ke**2 + k1**2))
    assert_allclose(KQ, corrected, rtol=1e-4)
    printed, printed_T = sw.out_of_plane_stiffness(W, S, form="paper")
    assert np.max(np.abs(printed / KQ - 1)) > 0.2  # the printed (50)
    assert_allclose(printed_T[1:], KQT[1:], rtol=2e-3)  # (53) holds once the far evanescent wave has died


def test_string_and_static_limits_of_the_strip():
    t0 = sw.equilibrium_angle(S)
    N = sw.sidewall_tension(t0, S)
    KQ, KQT = sw.out_of_plane_stiffness(2 * np.pi * 0.5, S)
    assert_allclose(KQ.real, N / S.length, rtol=1e-3)
    assert_allclose(KQT.real, -N / S.length, rtol=1e-3)
    soft = replace(S, bending_stiffness=1e-6)
    w = 2 * np.pi * np.array([100.0, 400.0])
    assert_allclose(sw.out_of_plane_stiffness(w, soft)[0], sw.out_of_plane_limits(w, soft)[0], rtol=1e-2)

def test_bending_limit_of_the_strip_is_half_of_equation_55():
    """A pinned beam end driven by a displacement: K = (i B k^3 / 2)(1 + i) when semi-infinite; (55) lacks the 1/2."""
    stiff = replace(S, pressure=1.0)  # bending only
    w = 2 * np.pi * np.array([3000.0, 6000.0])
    KQ, KQT = sw.out_of_plane_stiffness(w, stiff)
    assert_allclose(KQ, 0.5 * sw.out_of_plane_limits(w, stiff)[1], rtol=1e-5)
    B = S.bending_stiffness * (1 + 1j * S.bending_loss_factor)
    kb = (w**2 * S.mass_per_area / B) ** 0.25
    a = np.exp(-2j * kb * S.length)
    printed_T = -1j * w**2 * S.mass_per_area / kb * 2 * np.exp(-1j * kb * S.length) / (1 - a)
    assert_allclose(KQT, 0.5 * printed_T, rtol=1e-5)


def test_longitudinal_rod_limits_and_reciprocity():
    KN, KNT = sw.longitudinal_stiffness(2 * np.pi * 0.1, replace(S, bending_loss_factor=0.0))
    assert_allclose(KN.real, S.modulus * S.thickness / S.length, rtol=1e-4)
    assert_allclose(KNT.real, -S.modulus * S.thickness / S.length, rtol=1e-4)
    lossless = replace(S, bending_loss_factor=0.0, tension_loss_factor=0.0)
    kL = sw.longitudinal_wavenumber(W, lossless)
    KN, KNT = sw.longitudinal_stiffness(W, lossless)
    # blocked rod: K = E t k cot(k l), K_T = -E t k / sin(k l); |K_T|^2 - |K|^2 = (E t k)^2 (reciprocal, lossless)
    Etk = S.modulus * S.thickness * kL.real
    assert_allclose(KN.real, Etk / np.tan(kL.real * S.length), rtol=1e-9)
    assert_allclose(KNT.real, -Etk / np.sin(kL.real * S.length), rtol=1e-9)


def test_the_input_stiffness_of_the_damped_strip_is_passive():
    """-Im(K) / omega is the drive point's resistance to velocity; it must not feed power in:
    with exp(+i omega t), F = K w and v = i omega w, the power is Re(F conj(v)) / 2 = omega Im(K) |w|^2 / 2 >= 0."""
    KQ, _ = sw.out_of_plane_stiffness(W, S)
    KN, _ = sw.longitudinal_stiffness(W, S)
    assert np.all(KQ.imag >= 0) and np.all(KN.imag >= 0)


def test_oblique_evanescent_rod_is_a_stiffness_not_the_printed_mass():
    """Above k_L the in-plane field across the sidewall is exp(-k_e y), k_e = (k_x^2 - k_L^2)^(1/2).

    The blocked rod then has K_N = E t k_e coth(k_e l) and K_NT = -E t k_e / sinh(k_e l):
    a stiffness. P2 (62) prints the mass -omega^2 mu_s / k_e (form="paper").
    """
    lossless = replace(S, bending_loss_factor=0.0)
    w = 2 * np.pi * 2000.0
    kL = sw.longitudinal_wavenumber(w, lossless).real
    kx = 3 * kL
    ke = np.sqrt(kx**2 - kL**2)
    Et, l = S.modulus * S.thickness, S.length
    KN, KNT = sw.longitudinal_stiffness(w, lossless, kx=kx)
    assert_allclose(KN, Et * ke / np.tanh(ke * l), rtol=1e-9)
    assert_allclose(KNT, -Et * ke / np.sinh(ke * l), rtol=1e-9)
    assert abs(KNT) < 1e-3 * abs(KN)  # the evanescent wave does not reach the hub
    printed, _ = sw.longitudinal_stiffness(w, lossless, kx=kx, form="paper")
    assert_allclose(printed, -w**2 * S.mass_per_area / ke, rtol=1e-6)
    assert printed.real < 0 < KN.real


@pytest.mark.parametrize("c_x", [40.0, 100.0, 300.0])
def test_oblique_membrane_and_rod_are_the_exact_strip_without_bending(c_x):
    """The pinned tensioned strip solved exactly, with B_s -> 0, is the membrane/rod form of (57)-(58) at any k_x.

    c_x = 40 m/s puts k_x above the tension wave's k_t (both fields evanescent), 100 m/s
    between k_t and k_L, 300 m/s below both. The paper's i omega^2 mu / k' misses by far.
    """
    soft = replace(S, bending_stiffness=1e-9)
    w = 2 * np.pi * np.geomspace(500.0, 3000.0, 9)
    kx = w / c_x
    membrane = sw.straight_stiffness(w, soft, kx=kx, bending=False)
    strip = sw.straight_stiffness(w, soft, kx=kx, bending=True)
    for exact, approx in zip(strip, membrane, strict=True):
        assert_allclose(exact, approx, rtol=1e-3)
    printed = sw.straight_stiffness(w, soft, kx=kx, bending=False, form="paper")
    assert np.max(np.abs(printed[0] / membrane[0] - 1)) > 0.3
    # at k_x = 0 the printed and consistent forms are the same expression
    assert_allclose(sw.straight_stiffness(w, soft, bending=False, form="paper")[0],
                    sw.straight_stiffness(w, soft, bending=False)[0], rtol=1e-12)


def test_straight_stiffness_combines_the_two_paths():
    t0 = sw.equilibrium_angle(S)
    Kin, Ktr = sw.straight_stiffness(W, S)
    KN, KNT = sw.longitudinal_stiffness(W, S)
    KQ, KQT = sw.out_of_plane_stiffness(W, S)
    assert_allclose(Kin, KQ * np.sin(t0) ** 2 + KN * np.cos(t0) ** 2)
    assert_allclose(Ktr, -(KQT * np.sin(t0) ** 2 + KNT * np.cos(t0) ** 2))


def test_both_paths_push_the_hub_the_same_way_statically():
    """Near 0 Hz the strip is a tensioned string plus a rod: F_T / w = N/l sin^2 + E t / l cos^2 > 0."""
    t0 = sw.equilibrium_angle(S)
    lossless = replace(S, bending_loss_factor=0.0)
    w = 2 * np.pi * 0.01
    _, Ktr = sw.straight_stiffness(w, lossless, bending=False)
    N = sw.sidewall_tension(t0, lossless)
    expected = N / S.length * np.sin(t0) ** 2 + S.modulus * S.thickness / S.length * np.cos(t0) ** 2
    assert_allclose(Ktr.real, expected, rtol=1e-4)
    tension, longitudinal = sw.transfer_contributions(w, lossless)
    assert tension.real > 0 and longitudinal.real > 0


def test_regime_frequency_is_where_tension_and_bending_wavenumbers_meet():
    f = sw.regime_frequency(S)
    t0 = sw.equilibrium_angle(S)
    w = 2 * np.pi * f
    kt = w * np.sqrt(S.mass_per_area / sw.sidewall_tension(t0, S))
    kb = (w**2 * S.mass_per_area / S.bending_stiffness) ** 0.25
    assert_allclose(kt, kb)


def test_strip_stiffness_matrix_is_reciprocal_and_holds_k_q():
    K = sw.out_of_plane_stiffness_matrix(W, S)
    assert_allclose(K[..., 0, 1], K[..., 1, 0], rtol=1e-9)  # reciprocity, with damping
    KQ, KQT = sw.out_of_plane_stiffness(W, S)
    assert_allclose(K[..., 0, 0], KQ)
    assert_allclose(K[..., 1, 1], KQ)  # a uniform strip looks the same from either end
    assert_allclose(K[..., 1, 0], KQT)


def test_approximate_wavenumbers_43_in_their_limits():
    lossless = replace(S, bending_loss_factor=0.0, tension_loss_factor=0.0)
    exact = sw.out_of_plane_wavenumbers(W, lossless)
    approx = sw.out_of_plane_wavenumbers_approx(W, lossless)
    f_r = sw.regime_frequency(lossless)
    far = (W / (2 * np.pi) < f_r / 10) | (W / (2 * np.pi) > f_r * 10)
    assert_allclose(approx[far], exact[far], rtol=0.05)
    assert np.all(np.abs(approx / exact - 1) < 0.3)  # a fair interpolation in between
    printed = sw.out_of_plane_wavenumbers_approx(W, lossless, printed=True)
    assert np.max(np.abs(printed[far, 1] / exact[far, 1] - 1)) > 0.5  # the printed (43b) swaps its limits


def test_approximate_sidewall_roots_are_finite_at_rest_and_equal_43a():
    """P2 (43a) written without 0 / 0: k_1 = 0 at omega = 0, and k_t^2 k_b^2 / (k_t^2 + k_b^2) elsewhere."""
    s = SIDEWALL_TABLE_1
    w = 2 * np.pi * np.array([0.0, 10.0, 300.0, 3000.0])
    k = sw.out_of_plane_wavenumbers_approx(w, s)
    assert np.all(np.isfinite(k)) and k[0, 0] == 0
    t0 = sw.equilibrium_angle(s)
    N, mu, B = sw.sidewall_tension(t0, s), s.mass_per_area, s.bending_stiffness
    kt2, kb2 = w[1:] ** 2 * mu / N, w[1:] * np.sqrt(mu / B)
    assert_allclose(k[1:, 0].real ** 2, kt2 * kb2 / (kt2 + kb2), rtol=1e-12)


# ------------------------------------------------------------------ the one switch between the two sidewall models
def test_above_ring_frequency_is_the_switch_with_the_ring_frequency_on_the_straightened_side():
    w_r = 2 * np.pi * sw.ring_frequency(S)
    assert sw.above_ring_frequency(w_r, S)  # the boundary: straightened, inclusive
    assert not sw.above_ring_frequency(np.nextafter(w_r, 0), S)
    assert sw.above_ring_frequency(np.nextafter(w_r, np.inf), S)
    w = np.array([0.0, 0.5 * w_r, w_r, 2 * w_r])
    assert sw.above_ring_frequency(w, S).tolist() == [False, False, True, True]


@pytest.mark.parametrize("omega", [300.0, np.linspace(10.0, 2e4, 7), np.ones((2, 3)) * 3e3])
def test_above_ring_frequency_keeps_the_shape(omega):
    mask = sw.above_ring_frequency(omega, S)
    assert np.shape(mask) == np.shape(omega) and mask.dtype == bool


def test_above_ring_frequency_follows_the_angle():
    t = 1.3 * sw.equilibrium_angle(S)
    w = 2 * np.pi * np.geomspace(10.0, 5e3, 50)
    assert_allclose(sw.above_ring_frequency(w, S, theta=t), w >= 2 * np.pi * sw.ring_frequency(S, theta=t))
    with pytest.raises(ValueError):
        sw.above_ring_frequency(-1.0, S)


def test_theta_is_keyword_only_for_the_ring_frequency_and_the_switch_and_the_positional_form_warns():
    t = 1.3 * sw.equilibrium_angle(S)
    w = 2 * np.pi * np.geomspace(10.0, 5e3, 50)
    with pytest.warns(DeprecationWarning, match="theta as a positional argument"):
        old = sw.ring_frequency(S, t)
    assert old == sw.ring_frequency(S, theta=t) != sw.ring_frequency(S)
    with pytest.warns(DeprecationWarning, match="theta as a positional argument"):
        old_mask = sw.above_ring_frequency(w, S, t)
    assert_array_equal(old_mask, sw.above_ring_frequency(w, S, theta=t))
    assert not np.array_equal(old_mask, sw.above_ring_frequency(w, S))  # the angle does move the switch here
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the keyword and the default forms do not warn
        sw.ring_frequency(S, theta=t), sw.ring_frequency(S), sw.above_ring_frequency(w, S, theta=t)
    for f in (sw.ring_frequency, sw.above_ring_frequency):
        assert inspect.signature(f).parameters["theta"].kind is inspect.Parameter.KEYWORD_ONLY


def test_longitudinal_stiffness_takes_no_angle_and_the_old_keyword_warns():
    # the in-plane rod (E_s, t_s, rho_s, l_s) does not depend on the angle: theta was accepted and ignored
    assert "theta" not in inspect.signature(sw.longitudinal_stiffness).parameters
    kx = W / 100.0
    with pytest.warns(DeprecationWarning, match="theta is not used"):
        old = sw.longitudinal_stiffness(W, S, theta=0.3, kx=kx)
    new = sw.longitudinal_stiffness(W, S, kx=kx)
    assert_array_equal(old[0], new[0])
    assert_array_equal(old[1], new[1])
    with pytest.raises(TypeError):
        sw.longitudinal_stiffness(W, S, thetaa=0.3)  # any other keyword is still an error


def test_tension_limit_stiffness_is_the_straight_sidewall_under_a_100_m_per_s_belt_wave():
    w = 2 * np.pi * np.geomspace(600.0, 3000.0, 9)
    assert_allclose(np.stack(sw.tension_limit_stiffness(w, S)),
                    np.stack(sw.straight_stiffness(w, S, kx=w / 100.0, bending=False)))  # P2 Figures 14, 15
    t = 0.8
    assert_allclose(np.stack(sw.tension_limit_stiffness(w, S, belt_wave_speed=60.0, theta=t)),
                    np.stack(sw.straight_stiffness(w, S, theta=t, kx=w / 60.0, bending=False)))


@pytest.mark.parametrize("form", ["energy", "equilibrium", "paper"])
@pytest.mark.parametrize("s", [S, SIDEWALL_FIG7], ids=["table1", "fig7"])
def test_own_resonance_in_a_form_is_the_zero_of_that_forms_dynamic_stiffness(form, s):
    # form names K_s as dynamic_stiffness does: for "paper" the printed (26) + (18) with the printed mass of (27),
    # not the exact (25) + (17) on the printed mass
    f0 = sw.own_resonance(s, form=form)
    assert abs(sw.dynamic_stiffness(2 * np.pi * f0, s, form=form).real) < 1e-9 * abs(sw.dynamic_stiffness(0.0, s))


@pytest.mark.parametrize("mass_form", ["energy", "equilibrium", "paper"])
def test_own_resonance_with_a_mass_form_keeps_the_static_stiffness_as_the_winkler_resonance_does(mass_form):
    from tyrewave import coupled
    from tyrewave.parameters import TABLE_1

    # both are the static K_s(0) of (25) + (17) on a mass: one sidewall's, or the belt's line mass b mu_x and its two
    # sidewalls' (P2 (64)), so 1 / f_w^2 = 1 / f_w(massless sidewalls)^2 + 1 / f_own^2
    f_own = sw.own_resonance(S, mass_form=mass_form)
    f_w, f_w0 = coupled.winkler_resonance(TABLE_1, S, mass_form=mass_form), coupled.winkler_resonance(TABLE_1, S)
    assert_allclose(1 / f_w**2, 1 / f_w0**2 + 1 / f_own**2, rtol=1e-12)
    K0 = sw.dynamic_stiffness(0.0, S)  # the exact static stiffness (25) + (17), whatever the mass
    assert abs((K0 - (2 * np.pi * f_own) ** 2 * sw.dynamic_mass(sw.equilibrium_angle(S), S, form=mass_form)).real) \
        < 1e-9 * abs(K0)


def test_own_resonance_forms_differ_for_the_printed_27_only_through_its_static_stiffness():
    assert sw.own_resonance(S, form="paper") != sw.own_resonance(S, mass_form="paper")
    for form in ("energy", "equilibrium"):
        assert sw.own_resonance(S, form=form) == sw.own_resonance(S, mass_form=form)
    assert sw.own_resonance(S) == sw.own_resonance(S, form="energy")
    with pytest.raises(ValueError, match="not both"):
        sw.own_resonance(S, form="paper", mass_form="paper")
    with pytest.raises(ValueError, match="mass_form must be one of"):
        sw.own_resonance(S, mass_form="printed")
    with pytest.raises(ValueError, match="form must be"):
        sw.own_resonance(S, form="printed")


def test_paper_spectrum_is_the_curved_sidewall_below_and_the_tension_limit_above():
    """P2's Figures 7, 8, 14, 15: (27) below the ring frequency (28), (57)-(62) from it, one switch."""
    s = SIDEWALL_TABLE_1
    f_r = float(sw.ring_frequency(s))
    w = 2 * np.pi * np.array([0.5 * f_r, 0.99 * f_r, f_r, 2.0 * f_r])
    K_in, K_tr = sw.paper_spectrum(w, s)
    assert_allclose(K_in[:2], sw.dynamic_stiffness(w[:2], s))
    assert np.all(np.isnan(K_tr[:2]))
    K_in_above, K_tr_above = sw.tension_limit_stiffness(w[2:], s)
    assert_allclose(K_in[2:], K_in_above)
    assert_allclose(K_tr[2:], K_tr_above)
    assert_allclose(sw.paper_spectrum(w, s, belt_wave_speed=50.0)[0][2:],
                    sw.tension_limit_stiffness(w[2:], s, belt_wave_speed=50.0)[0])
    with pytest.raises(ValueError, match="belt_wave_speed"):
        sw.paper_spectrum(w, s, belt_wave_speed=0.0)


def test_the_tension_wave_speed_is_the_membrane_limit_of_the_sidewall_wavenumber():
    """c_T = (N_y / mu_s)^(1/2): the travelling root of (39) tends to omega / c_T as B_s -> 0."""
    s = replace(SIDEWALL_TABLE_1, bending_stiffness=1e-9, bending_loss_factor=0.0, tension_loss_factor=0.0)
    w = 2 * np.pi * np.array([300.0, 1000.0])
    k1 = sw.out_of_plane_wavenumbers(w, s)[:, 0]
    assert_allclose(k1.real, w / sw.tension_wave_speed(s), rtol=1e-6)
    theta = 0.9 * sw.equilibrium_angle(s)
    assert sw.tension_wave_speed(s, theta=theta) == pytest.approx(
        np.sqrt(sw.sidewall_tension(theta, s) / s.mass_per_area))
