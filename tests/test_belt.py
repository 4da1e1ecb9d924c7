"""Physics of the m = 0 belt: limits, residuals, passivity, continuity, shapes."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, Belt, belt
from tyrewave.conventions import complex_modulus

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 300)
LOSSLESS = replace(TABLE_1, bending_loss_factor=0.0, shear_loss_factor=0.0, tension_loss_factor=0.0)


def euler(b, tension=0.0):
    """The belt with no shear flexibility and no rotary inertia: an Euler-Bernoulli beam."""
    return replace(b, shear_stiffness=np.inf, rotary_inertia=0.0, tension=tension)


@pytest.mark.parametrize("omega", [300.0, np.linspace(10, 1e4, 7), np.ones((2, 3)) * 900.0])
def test_shape_is_preserved(omega):
    assert belt.wavenumbers(omega, TABLE_1).shape == np.shape(omega) + (2,)
    assert belt.phase_speed(omega, TABLE_1).shape == np.shape(omega) + (2,)
    assert belt.group_speed(omega, TABLE_1).shape == np.shape(omega) + (2,)
    assert belt.input_mobility(omega, TABLE_1).shape == np.shape(omega)
    assert belt.transfer_mobility(omega, TABLE_1, 1.0).shape == np.shape(omega)


def test_sidewall_stiffness_may_be_a_frequency_array():
    ks = np.linspace(1e4, 1e5, OMEGA.size)
    k = belt.wavenumbers(OMEGA, TABLE_1, sidewall_stiffness=ks)
    k_each = np.array([belt.wavenumbers(w, TABLE_1, sidewall_stiffness=s) for w, s in zip(OMEGA, ks, strict=True)])
    assert_allclose(k, k_each, rtol=1e-10, atol=1e-12)


def test_roots_do_not_depend_on_the_other_frequencies_asked_for():
    f = np.array([50.0, 200.0, 1000.0, 4000.0, 8000.0])  # a coarse axis
    k = belt.wavenumbers(2 * np.pi * f, TABLE_1)
    for i, fi in enumerate(f):
        assert_allclose(k[i], belt.wavenumbers(2 * np.pi * fi, TABLE_1))
    assert np.all(k[3:, 0].real > k[3:, 1].real)  # root 1 the shear wave, root 2 the rotational


def test_tensionless_belt_without_shear_is_an_euler_beam():
    b = euler(LOSSLESS)
    k_b = (b.mass_per_area * OMEGA**2 / b.bending_stiffness) ** 0.25
    k = belt.wavenumbers(OMEGA, b)
    assert_allclose(k[:, 0], k_b, rtol=1e-12)
    assert_allclose(k[:, 1], -1j * k_b, rtol=1e-12)


def test_tensioned_euler_beam():
    """k^2 = (-N/B +- sqrt((N/B)^2 + 4 k_b^4)) / 2 for a tensioned Euler beam."""
    b = euler(LOSSLESS, tension=5.9e4)
    chi, kb4 = b.tension / b.bending_stiffness, b.mass_per_area * OMEGA**2 / b.bending_stiffness
    k1 = np.sqrt((-chi + np.sqrt(chi**2 + 4 * kb4)) / 2)
    assert_allclose(belt.wavenumbers(OMEGA, b)[:, 0], k1, rtol=1e-9)


def test_nearly_flexible_belt_is_a_string():
    b = replace(LOSSLESS, bending_stiffness=1e-10, shear_stiffness=np.inf, rotary_inertia=0.0)
    k_t = OMEGA * np.sqrt(b.mass_per_area / b.tension)
    assert_allclose(belt.wavenumbers(OMEGA, b)[:, 0], k_t, rtol=1e-3)


def test_belt_rigid_in_bending_is_a_shear_beam():
    b = replace(LOSSLESS, bending_stiffness=1e12, tension=0.0, rotary_inertia=0.0)
    k_s = OMEGA * np.sqrt(b.mass_per_area / b.shear_stiffness)
    assert_allclose(belt.wavenumbers(OMEGA, b)[:, 0], k_s, rtol=1e-6)


def test_timoshenko_roots_against_numpy_roots_of_the_determinant():
    """An independent route: the 2x2 system of P1 (3)-(7) as matrix polynomials in k."""
    b = TABLE_1
    B = complex_modulus(b.bending_stiffness, b.bending_loss_factor)
    S = complex_modulus(b.shear_stiffness, b.shear_loss_factor)
    N = complex_modulus(b.tension, b.tension_loss_factor)
    K = 2 * 4e4 / b.width
    P = np.polynomial.Polynomial
    for w in OMEGA[::30]:
        a11 = P([K - w**2 * b.mass_per_area, 0, S + N])  # (S+N) k^2 + K - w^2 mu
        a22 = P([S - w**2 * b.rotary_inertia, 0, B])
        det = a11 * a22 - P([0, 0, S**2])  # (-ikS)(ikS) = k^2 S^2
        roots = det.roots()
        keep = roots[roots.imag < 0]
        got = belt.wavenumbers(w, b, sidewall_stiffness=4e4)
        assert_allclose(np.sort_complex(got), np.sort_complex(keep), rtol=1e-9)


def test_roots_satisfy_the_dispersion_polynomial():
    for ks in (0.0, 5e4, 2e6):
        k = belt.wavenumbers(OMEGA, TABLE_1, sidewall_stiffness=ks)
        a, b, c = belt.dispersion_coefficients(OMEGA, TABLE_1, sidewall_stiffness=ks)
        residual = a[:, None] * k**4 + b[:, None] * k**2 + c[:, None]
        scale = np.abs(a[:, None] * k**4) + np.abs(b[:, None] * k**2) + np.abs(c[:, None])
        assert np.max(np.abs(residual) / scale) < 1e-12


def test_damped_roots_decay_away_from_the_source():
    k = belt.wavenumbers(OMEGA, TABLE_1)
    assert np.all(k.imag < 0)


def test_lossless_propagating_root_is_real_and_positive():
    k = belt.wavenumbers(OMEGA, LOSSLESS)[:, 0]
    assert np.all(k.real > 0)
    assert np.all(np.abs(k.imag) <= 1e-12 * k.real)


def test_branches_are_continuous_on_a_fine_axis():
    """k^2 of each branch moves smoothly wherever a wave travels; the pair of roots moves smoothly everywhere.

    On a sidewall foundation root 1 cuts on at the belt/sidewall resonance, where its
    k^2 crosses zero even with damping (the foundation term and the inertia share the
    factor 1/B): there k ~ sqrt(omega - omega_0) has an infinite slope, so its steps are
    measured in k^2, and k is only required not to flip its sign. Below it, on a stiff
    foundation, both waves decay faster than they turn and with the preset's lossless
    tension their Re k^2 can meet: the labels may swap there (the module docstring),
    but the two roots as a pair still move smoothly.
    """
    w = 2 * np.pi * np.geomspace(1, 2e4, 4000)  # 0.25 % steps
    for belt_ in (TABLE_1, replace(TABLE_1, tension_loss_factor=0.15)):
        for ks in (0.0, 1e4, 1e5, 1e6, 3e6):
            k = belt.wavenumbers(w, belt_, sidewall_stiffness=ks)
            k2 = k**2
            scale = np.abs(k2[1:]).sum(axis=-1, keepdims=True)
            step = np.abs(np.diff(k2, axis=0)) / scale
            swapped = np.abs(k2[1:, ::-1] - k2[:-1]) / scale  # the same pair, labels exchanged
            pair_step = np.minimum(step.max(axis=-1), swapped.max(axis=-1))
            assert np.max(pair_step) < 0.02
            travels = np.any(np.abs(k.imag) < np.abs(k.real), axis=-1)
            near_fields = ~(travels[1:] & travels[:-1])
            assert np.max(step[~near_fields]) < 0.02
            # no sign flip k -> -k between neighbours: a flip turns k by 180 deg, a cut-on by 90
            turn = np.angle(k[1:] * np.conj(k[:-1]), deg=True)
            assert np.max(np.abs(turn[~near_fields])) < 120


def test_root_two_cuts_on_at_the_rotational_cut_on():
    f_c = belt.rotational_cut_on(LOSSLESS)
    k2 = belt.wavenumbers(2 * np.pi * np.array([0.99, 1.01]) * f_c, LOSSLESS)[:, 1]
    assert k2[0].real == 0 and k2[0].imag < 0  # evanescent just below
    assert k2[1].imag == 0 and k2[1].real > 0  # propagating just above


def test_cut_on_is_where_root_two_vanishes():
    f_c = belt.rotational_cut_on(LOSSLESS)
    k2 = belt.wavenumbers(2 * np.pi * f_c, LOSSLESS)[1]
    k1 = belt.wavenumbers(2 * np.pi * f_c, LOSSLESS)[0]
    assert abs(k2) < 1e-6 * abs(k1)


def test_zero_frequency_is_a_limit_not_a_nan():
    k = belt.wavenumbers(0.0, TABLE_1)
    assert k[0] == 0
    chi_over_a = (TABLE_1.tension / TABLE_1.bending_stiffness) / (1 + TABLE_1.tension / TABLE_1.shear_stiffness)
    assert_allclose(abs(k[1]), np.sqrt(chi_over_a), rtol=0.02)  # complex moduli: |.| within losses
    assert np.all(belt.wavenumbers(0.0, replace(TABLE_1, tension=0.0)) == 0)


def test_group_speed_is_d_omega_dk():
    w = OMEGA[50:-50]
    h = 1e-6 * w
    k_plus = belt.wavenumbers(w + h, LOSSLESS)
    k_minus = belt.wavenumbers(w - h, LOSSLESS)
    dkdw = (k_plus - k_minus).real / (2 * h[:, None])
    cg = belt.group_speed(w, LOSSLESS)
    travelling = np.abs(belt.wavenumbers(w, LOSSLESS).imag) == 0
    assert_allclose(cg[travelling], 1 / dkdw[travelling], rtol=1e-5)


def test_group_speed_of_a_bending_wave_is_twice_its_phase_speed():
    b = euler(LOSSLESS)
    assert_allclose(belt.group_speed(OMEGA, b)[:, 0], 2 * belt.phase_speed(OMEGA, b)[:, 0], rtol=1e-10)


def test_group_speed_accounts_for_a_frequency_dependent_sidewall():
    w = 2 * np.pi * np.geomspace(300, 3000, 50)
    slope = 20.0  # dK_s/d omega [N m^-2 s]

    def ks(om):
        return 1e5 + slope * om

    h = 1e-6 * w
    dk = (belt.wavenumbers(w + h, LOSSLESS, sidewall_stiffness=ks(w + h))
          - belt.wavenumbers(w - h, LOSSLESS, sidewall_stiffness=ks(w - h))).real[:, 0] / (2 * h)
    cg = belt.group_speed(w, LOSSLESS, sidewall_stiffness=ks(w), sidewall_stiffness_slope=slope)[:, 0]
    assert_allclose(cg, 1 / dk, rtol=1e-5)


# -- mobility --------------------------------------------------------------------------------


def test_euler_beam_input_mobility_is_equation_36():
    b = euler(TABLE_1)
    assert_allclose(belt.input_mobility(OMEGA, b), belt.bending_mobility(OMEGA, b), rtol=1e-10)


def test_string_input_mobility_is_equation_35():
    b = replace(TABLE_1, bending_stiffness=1e-10, shear_stiffness=np.inf, rotary_inertia=0.0)
    assert_allclose(belt.input_mobility(OMEGA, b), belt.string_mobility(OMEGA, b), rtol=1e-3)


def test_shear_beam_input_mobility_is_equation_37():
    b = replace(TABLE_1, bending_stiffness=1e12, tension=0.0, rotary_inertia=0.0)
    assert_allclose(belt.input_mobility(OMEGA, b), belt.shear_mobility(OMEGA, b), rtol=1e-5)


def test_asymptotes_hold_at_the_ends_of_the_paper_belt():
    lo, hi = 2 * np.pi * 2.0, 2 * np.pi * 5e4
    assert_allclose(belt.input_mobility(lo, TABLE_1), belt.string_mobility(lo, TABLE_1), rtol=0.02)
    assert_allclose(belt.input_mobility(hi, TABLE_1), belt.shear_mobility(hi, TABLE_1), rtol=0.1)


def test_high_frequency_limit_of_equation_34_carries_the_tension():
    """k_1^2 -> omega^2 mu / (S + N), k_2^2 -> k_c^2: (34) -> 1 / (2 sqrt((S + N) mu)), not (37) unless N = 0."""
    b = TABLE_1.lossless()
    w = 2 * np.pi * 1e7
    limit = 1 / (2 * np.sqrt((b.shear_stiffness + b.tension) * b.mass_per_area))
    assert_allclose(belt.input_mobility(w, b), limit, rtol=1e-6)
    # (37) is 8.6 % above it with Table 1's tension: sqrt(S / (S + N)) = 0.914
    assert_allclose(limit / belt.shear_mobility(w, b).real, np.sqrt(3.0e5 / (3.0e5 + 5.9e4)), rtol=1e-12)
    assert_allclose(belt.input_mobility(w, replace(b, tension=0.0)), belt.shear_mobility(w, b), rtol=1e-6)


def test_input_mobility_is_passive():
    for ks in (0.0, 3e4, 1e6):
        assert np.all(belt.input_mobility(OMEGA, TABLE_1, sidewall_stiffness=ks).real >= 0)


def test_static_limits():
    assert_allclose(belt.input_mobility(0.0, TABLE_1), belt.string_mobility(0.0, TABLE_1))
    assert belt.input_mobility(0.0, TABLE_1, sidewall_stiffness=1e5) == 0
    assert np.isinf(belt.input_mobility(0.0, replace(TABLE_1, tension=0.0)))
    near = belt.input_mobility(2 * np.pi * 1e-3, TABLE_1)
    assert_allclose(near, belt.input_mobility(0.0, TABLE_1), rtol=1e-4)


def test_transfer_mobility_is_symmetric_and_equals_input_at_zero():
    assert_allclose(belt.transfer_mobility(OMEGA, TABLE_1, -0.7), belt.transfer_mobility(OMEGA, TABLE_1, 0.7))
    assert_allclose(belt.transfer_mobility(OMEGA, TABLE_1, 0.0), belt.input_mobility(OMEGA, TABLE_1))


def test_transfer_mobility_broadcasts_over_positions():
    x = np.linspace(0, 2, 5)
    Y = belt.transfer_mobility(OMEGA[:, None], TABLE_1, x[None, :])
    assert Y.shape == (OMEGA.size, 5)
    assert_allclose(Y[:, 3], belt.transfer_mobility(OMEGA, TABLE_1, x[3]))


def test_characteristic_wavenumbers():
    k = belt.characteristic_wavenumbers(OMEGA, LOSSLESS)
    b = LOSSLESS
    assert_allclose(k.tension, OMEGA * np.sqrt(b.mass_per_area / b.tension))
    assert_allclose(k.bending**4, OMEGA**2 * b.mass_per_area / b.bending_stiffness)
    assert_allclose(k.shear, OMEGA * np.sqrt(b.mass_per_area / b.shear_stiffness))
    assert_allclose(k.rotational, OMEGA * np.sqrt(b.rotary_inertia / b.bending_stiffness))
    assert np.all(np.isinf(belt.characteristic_wavenumbers(OMEGA, replace(b, tension=0.0)).tension))


def test_crossovers_are_where_the_characteristic_wavenumbers_meet():
    f = belt.crossover_frequencies(LOSSLESS)
    k = belt.characteristic_wavenumbers(2 * np.pi * f["tension-bending"], LOSSLESS)
    assert_allclose(k.tension, k.bending)
    k = belt.characteristic_wavenumbers(2 * np.pi * f["bending-shear"], LOSSLESS)
    assert_allclose(k.bending, k.shear)


# -- property-based ----------------------------------------------------------------------------

belts = st.builds(
    Belt,
    bending_stiffness=st.floats(10, 1000),
    shear_stiffness=st.floats(3e4, 1e7),
    tension=st.floats(0, 1.5e5),
    mass_per_area=st.floats(5, 50),
    rotary_inertia=st.floats(0, 1e-2),
    width=st.floats(0.1, 0.3),
    radius=st.floats(0.2, 0.4),
    bending_loss_factor=st.floats(0.01, 0.5),
    shear_loss_factor=st.floats(0.01, 0.5),
    tension_loss_factor=st.floats(0.0, 0.5),
)


@settings(max_examples=150, deadline=None)
@given(b=belts, ks=st.floats(0, 3e6), f=st.floats(1, 2e4))
def test_any_damped_belt_decays_and_absorbs_power(b, ks, f):
    w = 2 * np.pi * np.array([f, 1.1 * f])
    k = belt.wavenumbers(w, b, sidewall_stiffness=ks)
    assert np.all(k.imag <= 0)
    assert np.all(belt.input_mobility(w, b, sidewall_stiffness=ks).real >= 0)
    a, bb, c = belt.dispersion_coefficients(w, b, sidewall_stiffness=ks)
    res = a[:, None] * k**4 + bb[:, None] * k**2 + c[:, None]
    scale = np.abs(a[:, None] * k**4) + np.abs(bb[:, None] * k**2) + np.abs(c[:, None])
    assert np.all(np.abs(res) <= 1e-9 * scale)


plates = st.builds(
    replace,
    belts,
    bending_stiffness_y=st.floats(0.5, 50),
    shear_stiffness_y=st.floats(3e4, 1e7),
    tension_y=st.floats(0, 5e4),
    rotary_inertia_y=st.floats(1e-5, 1e-2),
)


@settings(max_examples=150, deadline=None)
@given(b=plates, m=st.integers(0, 8), ks=st.floats(0, 3e6), f=st.floats(1, 2e4))
def test_any_damped_plate_strip_decays_and_absorbs_power(b, m, ks, f):
    """form="plate" over physical ranges: Im k <= 0, Re Y >= 0 at the input, the roots solve their relation."""
    w = 2 * np.pi * np.array([f, 1.1 * f])
    k = belt.wavenumbers(w, b, m=m, sidewall_stiffness=ks, form="plate")
    assert np.all(k.imag <= 0)
    assert np.all(belt.input_mobility(w, b, m=m, sidewall_stiffness=ks, form="plate").real >= 0)
    a, bb, c = belt.dispersion_coefficients(w, b, m=m, sidewall_stiffness=ks, form="plate")
    res = a[:, None] * k**4 + bb[:, None] * k**2 + c[:, None]
    scale = np.abs(a[:, None] * k**4) + np.abs(bb[:, None] * k**2) + np.abs(c[:, None])
    assert np.all(np.abs(res) <= 1e-9 * scale)


@pytest.mark.parametrize("omega", [300.0, np.linspace(10, 1e4, 7), np.ones((2, 3)) * 900.0])
def test_plate_form_preserves_the_shape(omega):
    assert np.shape(belt.wavenumbers(omega, TABLE_1, m=2, form="plate")) == np.shape(omega) + (2,)
    assert np.shape(belt.input_mobility(omega, TABLE_1, m=2, form="plate")) == np.shape(omega)
    assert np.shape(belt.transfer_mobility(omega, TABLE_1, 0.5, m=2, form="plate")) == np.shape(omega)


def test_plate_form_takes_a_frequency_dependent_sidewall():
    w = np.linspace(100, 5e4, 40)
    ks = 1e5 + 2e4j + 0.3 * w
    k = belt.wavenumbers(w, TABLE_1, m=2, sidewall_stiffness=ks, form="plate")
    one = [belt.wavenumbers(wi, TABLE_1, m=2, sidewall_stiffness=ki, form="plate")
           for wi, ki in zip(w, ks, strict=True)]
    assert_allclose(k, np.array(one), rtol=1e-12)


def test_plate_static_mobility_is_zero_on_its_cross_belt_foundation():
    assert belt.input_mobility(0.0, TABLE_1, m=2, form="plate") == 0


# -- bad input -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "field, value",
    [("bending_stiffness", 0.0), ("bending_stiffness", -1.0), ("mass_per_area", 0.0), ("width", -0.1),
     ("shear_stiffness", 0.0), ("tension", -1.0), ("rotary_inertia", -1e-3), ("bending_loss_factor", -0.1),
     ("mass_per_area", np.nan), ("tension", np.inf), ("radius", "big")],
)
def test_invalid_belt_names_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        replace(TABLE_1, **{field: value})


@pytest.mark.parametrize("omega", [-1.0, np.nan, np.inf, [10.0, -5.0]])
def test_invalid_frequency(omega):
    with pytest.raises(ValueError, match="omega"):
        belt.wavenumbers(omega, TABLE_1)
    with pytest.raises(ValueError, match="omega"):
        belt.input_mobility(omega, TABLE_1)


def test_speeds_need_positive_frequency():
    with pytest.raises(ValueError, match=r"omega.*\(0, inf\)"):
        belt.phase_speed(0.0, TABLE_1)


@pytest.mark.parametrize("ks", [np.nan, np.inf, 1e5 - 1j])
def test_invalid_sidewall_stiffness(ks):
    with pytest.raises(ValueError, match="sidewall_stiffness"):
        belt.wavenumbers(100.0, TABLE_1, sidewall_stiffness=ks)


@pytest.mark.parametrize("m", [-1, 0.5, "0", True])
def test_invalid_mode_order(m):
    with pytest.raises(ValueError, match="m must be"):
        belt.wavenumbers(100.0, TABLE_1, m=m)


def test_invalid_position():
    with pytest.raises(ValueError, match="x must be"):
        belt.transfer_mobility(100.0, TABLE_1, np.nan)


def test_the_rotational_wave_of_a_symmetric_homogeneous_section_travels_at_the_rod_speed():
    """P1 (15): for B = E I and rho I of one homogeneous section, sqrt(B / rho I) = sqrt(E / rho)."""
    E, rho, second_moment = 3.2e8, 1.6e3, 1.0e-6
    b = replace(TABLE_1, bending_stiffness=E * second_moment, rotary_inertia=rho * second_moment)
    assert belt.longitudinal_wave_speed(E, rho) == pytest.approx(np.sqrt(b.bending_stiffness / b.rotary_inertia))
    assert belt.longitudinal_wave_speed() == pytest.approx(np.sqrt(3.2e8 / 1.6e3))  # P1 Table 1's E_x and rho
    with pytest.raises(ValueError, match="modulus"):
        belt.longitudinal_wave_speed(-1.0, rho)
    with pytest.raises(ValueError, match="density"):
        belt.longitudinal_wave_speed(E, 0.0)
