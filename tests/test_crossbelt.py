"""Cross-belt modes, P1 section 4: the waveguide, cut-on, modal forces and the point mobility."""

from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, belt, crossbelt, derivations
from tyrewave.conventions import complex_modulus
from tyrewave.foundation import belt_moduli, cross_moduli

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 300)
LOSSLESS = replace(TABLE_1, bending_loss_factor=0.0, shear_loss_factor=0.0, tension_loss_factor=0.0)
MODES = range(0, 7)


@pytest.mark.parametrize("form", ["eliminated", "paper"])
@pytest.mark.parametrize("ks", [0.0, 1e5])
def test_mode_zero_is_the_one_dimensional_belt(form, ks):
    """With a sidewall the modal foundation of m = 0 is 2 K_s / b, the one-dimensional P1 (9)."""
    k2d = belt.wavenumbers(OMEGA, TABLE_1, m=0, sidewall_stiffness=ks, form=form)
    a, b, c = belt.dispersion_coefficients(OMEGA, TABLE_1, sidewall_stiffness=ks, form=form)
    q = np.sqrt(b**2 - 4 * a * c)
    roots = np.stack([(-b + q) / (2 * a), (-b - q) / (2 * a)], axis=-1)
    assert_allclose(np.sort_complex(k2d**2), np.sort_complex(roots), rtol=1e-9, atol=1e-9)
    assert_allclose(crossbelt.modal_mobility(OMEGA, TABLE_1, m=0, sidewall_stiffness=ks, form=form),
                    belt.input_mobility(OMEGA, TABLE_1, sidewall_stiffness=ks, form=form))


def test_mode_zero_foundation_has_no_cross_belt_terms():
    K, dK = crossbelt.modal_stiffness(OMEGA, TABLE_1, m=0, sidewall_stiffness=3e4)
    assert_allclose(K, 2 * 3e4 / TABLE_1.width)
    assert np.all(dK == 0)


@pytest.mark.parametrize("m", MODES)
@pytest.mark.parametrize("form", ["eliminated", "paper"])
def test_dispersion_residual_for_every_mode(m, form):
    k = belt.wavenumbers(OMEGA, TABLE_1, m=m, sidewall_stiffness=5e4, form=form)
    a, b, c = belt.dispersion_coefficients(OMEGA, TABLE_1, m=m, sidewall_stiffness=5e4, form=form)
    res = a[:, None] * k**4 + b[:, None] * k**2 + c[:, None]
    scale = np.abs(a[:, None] * k**4) + np.abs(b[:, None] * k**2) + np.abs(c[:, None])
    assert np.max(np.abs(res) / scale) < 1e-12
    assert np.all(k.imag < 0)


def test_paper_form_is_equation_44_with_a_restoring_sidewall():
    """P1 (44): B'_x k^4 + B'_y ky^4 + T'_x k^2 + T'_y ky^2 - mu' w^2 + K_m = 0, divided by B_x."""
    b, m, ks, w = LOSSLESS, 2, 4e4, 2 * np.pi * 700.0
    ky = m * np.pi / b.width
    phx, phy = b.tension / b.shear_stiffness, b.tension_y / b.shear_stiffness_y
    ksx2, ksy2 = w**2 * b.mass_per_area / b.shear_stiffness, w**2 * b.mass_per_area / b.shear_stiffness_y
    kcx2, kcy2 = w**2 * b.rotary_inertia / b.bending_stiffness, w**2 * b.rotary_inertia_y / b.bending_stiffness_y
    Tx = b.tension - b.bending_stiffness * (ksx2 + kcx2 * (1 + phx))
    Ty = b.tension_y - b.bending_stiffness_y * (ksy2 + kcy2 * (1 + phy))
    mu_p = b.mass_per_area - b.rotary_inertia * ksx2  # the paper drops -rho I_y k_sy^2
    k = belt.wavenumbers(w, b, m=m, sidewall_stiffness=ks, form="paper")
    # (41) with d2/dx2 -> -k^2, d2/dy2 -> -ky^2: -T' d2w/dx2 -> +T' k^2
    eq44 = (b.bending_stiffness * (1 + phx) * k**4 + b.bending_stiffness_y * (1 + phy) * ky**4 + Tx * k**2
            + Ty * ky**2 - mu_p * w**2 + 4 * ks / b.width)
    assert_allclose(np.abs(eq44), 0, atol=1e-6 * b.bending_stiffness * np.abs(k[0]) ** 4)


@pytest.mark.parametrize("form", ["eliminated", "plate"])
@pytest.mark.parametrize("m", [1, 2, 3, 4, 6])
def test_cut_on_is_where_the_lossless_root_goes_to_zero(m, form):
    f_c = crossbelt.cut_on_frequency(LOSSLESS, m=m, form=form)
    below, at, above = belt.wavenumbers(2 * np.pi * np.array([0.97, 1.0, 1.03]) * f_c, LOSSLESS, m=m,
                                        form=form)[:, 0]
    assert abs(at) < 1e-5 * abs(above) * 100
    assert abs(below.imag) > abs(below.real) * 0.999 or below.real == 0  # not propagating below
    assert above.imag == 0 and above.real > 0  # propagating above


@pytest.mark.parametrize("m", [1, 2, 4, 6])
def test_cut_on_formula_is_the_root_of_the_paper_form(m):
    assert_allclose(crossbelt.cut_on_frequency(TABLE_1, m=m, form="paper"),
                    crossbelt.cut_on_frequency_formula(TABLE_1, m=m), rtol=1e-8)


@pytest.mark.parametrize("form", ["eliminated", "plate"])
def test_cut_on_rises_with_mode_order_and_with_cross_belt_tension(form):
    f = [crossbelt.cut_on_frequency(TABLE_1, m=m, form=form) for m in range(1, 7)]
    assert np.all(np.diff(f) > 0)
    assert (crossbelt.cut_on_frequency(replace(TABLE_1, tension_y=4e4), m=2, form=form)
            > crossbelt.cut_on_frequency(TABLE_1, m=2, form=form))


@pytest.mark.parametrize("form", ["eliminated", "plate"])
def test_exact_form_keeps_the_rotational_cut_on_of_every_mode(form):
    """A foundation acts on w only: the rotational (x-rotation) cut-on sqrt(S / rho I) is the same for every m."""
    for m in (0, 2, 4):
        assert_allclose(crossbelt.rotational_cut_on_frequency(TABLE_1, m=m, form=form),
                        belt.rotational_cut_on(TABLE_1))
    assert crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="paper") > belt.rotational_cut_on(TABLE_1)


def test_modal_forces_by_projecting_a_smoothed_point_load():
    """P1 (49): project a narrow Gaussian load on the midline onto each mode.

    A Gaussian of width eps projects onto cos(k_y y) as exp(-(k_y eps)^2 / 2) times the
    point load's coefficient; onto sin(k_y y) as 0.
    """
    b = TABLE_1.width
    y = np.linspace(-b / 2, b / 2, 20001)
    eps = b / 400
    load = np.exp(-0.5 * (y / eps) ** 2) / (eps * np.sqrt(2 * np.pi))  # unit force per unit length of x
    for m in range(0, 8):
        phi = crossbelt.mode_shape(y, TABLE_1, m=m)
        P = np.trapezoid(load * phi, y) / np.trapezoid(phi**2, y)
        smoothing = np.exp(-0.5 * (crossbelt.cross_wavenumber(TABLE_1, m=m) * eps) ** 2)
        assert_allclose(b * P, crossbelt.modal_force(m=m) * smoothing, rtol=1e-6, atol=1e-9)


def test_sidewall_modal_stiffness_by_orthogonality():
    """P1 (46): K_s at both edges projected onto mode m, divided by the mode's norm."""
    b = TABLE_1.width
    y = np.linspace(-b / 2, b / 2, 20001)
    for m in range(0, 6):
        phi = crossbelt.mode_shape(y, TABLE_1, m=m)
        edges = crossbelt.mode_shape(np.array([-b / 2, b / 2]), TABLE_1, m=m)
        projected = 1e5 * np.sum(edges**2) / np.trapezoid(phi**2, y)
        assert_allclose(crossbelt.sidewall_modal_stiffness(TABLE_1, 1e5, m=m), projected, rtol=1e-6)


def test_mode_shapes_are_orthogonal_and_largest_at_the_edges():
    b = TABLE_1.width
    y = np.linspace(-b / 2, b / 2, 4001)
    shapes = np.array([crossbelt.mode_shape(y, TABLE_1, m=m) for m in range(6)])
    gram = np.trapezoid(shapes[:, None, :] * shapes[None, :, :], y, axis=-1)
    assert_allclose(gram - np.diag(np.diag(gram)), 0, atol=1e-6)
    assert_allclose(np.abs(shapes[:, [0, -1]]), 1.0, atol=1e-12)


@pytest.mark.parametrize("form", ["eliminated", "plate"])
@pytest.mark.parametrize("m", [0, 2, 4, 6])
def test_modal_input_mobility_is_passive(m, form):
    for ks in (0.0, 1e5):
        assert np.all(crossbelt.modal_mobility(OMEGA, TABLE_1, m=m, sidewall_stiffness=ks, form=form).real >= 0)


@pytest.mark.parametrize("form", ["eliminated", "plate"])
def test_modes_settle_to_twice_m0_at_the_input(form):
    w = 2 * np.pi * np.array([3000.0, 6000.0, 1e4])
    ratio = np.abs(crossbelt.modal_mobility(w, TABLE_1, m=2, form=form)
                   / crossbelt.modal_mobility(w, TABLE_1, m=0, form=form))
    assert np.all(np.abs(ratio - 2) < 0.2)


def test_point_mobility_terms_fall_as_m_to_the_minus_two():
    w = 2 * np.pi * np.array([200.0, 1000.0, 3000.0])
    terms = crossbelt.point_mobility_terms(w, TABLE_1, m_max=240, form="eliminated")
    slope = np.log(np.abs(terms[120]) / np.abs(terms[60])) / np.log(2.0)  # m = 240 against m = 120
    assert_allclose(slope, -2.0, atol=0.05)


def test_plate_point_mobility_terms_fall_as_one_over_m_and_refuse_a_tail():
    """The plate's foundation is shear-limited, K_y -> S_y k_y^2 for B_y k_y^2 >> S_y (foundation.modal_stiffness):
    a stiffness-controlled mode's line-force mobility on a stiff foundation K is i omega / (2 sqrt(S_x K)) (the
    shear-limited belt), so the terms fall as 1/m and the point mobility at the force grows as ln m_max."""
    w = 2 * np.pi * np.array([200.0, 1000.0, 3000.0])
    terms = crossbelt.point_mobility_terms(w, TABLE_1, m_max=240, form="plate")
    slope = np.log(np.abs(terms[120]) / np.abs(terms[60])) / np.log(2.0)  # m = 240 against m = 120
    assert_allclose(slope, -1.0, atol=0.05)
    K = crossbelt.modal_stiffness(w, TABLE_1, m=240, form="plate")[0]
    assert_allclose(np.abs(terms[120]), crossbelt.modal_force(m=240) * w / (2 * np.sqrt(TABLE_1.shear_stiffness
                                                                                         * np.abs(K))) / TABLE_1.width,
                    rtol=0.1)
    with pytest.raises(ValueError, match="tail"):
        crossbelt.point_mobility(w, TABLE_1)
    # away from the force it converges in few modes below the thickness-shear cut-on sqrt(S_x / rho I_x); above
    # it the modes whose psi_y resonance (the pole of K_y) lies near omega travel too (K_y < 0 just below it)
    low = w[w < 2 * np.pi * belt.rotational_cut_on(TABLE_1)]
    away = crossbelt.point_mobility(low, TABLE_1, 0.5, m_max=20)
    assert_allclose(away, crossbelt.point_mobility(low, TABLE_1, 0.5, m_max=200), rtol=1e-6)


def test_point_mobility_converges_and_its_tail_estimate_works():
    w = 2 * np.pi * np.array([200.0, 1000.0, 3000.0])
    reference = crossbelt.point_mobility(w, TABLE_1, m_max=800, tail=False, form="eliminated")
    reference_tail = crossbelt.point_mobility(w, TABLE_1, m_max=800, form="eliminated")
    assert np.all(np.abs(reference_tail / reference - 1) < 0.01)  # the 800-term sum has converged to 1 %
    plain = crossbelt.point_mobility(w, TABLE_1, m_max=80, tail=False, form="eliminated")
    with_tail = crossbelt.point_mobility(w, TABLE_1, m_max=80, form="eliminated")
    err_plain = np.abs(plain / reference_tail - 1)
    err_tail = np.abs(with_tail / reference_tail - 1)
    assert np.all(err_tail < 0.2 * err_plain)
    assert np.all(err_tail < 2e-3)


def test_point_mobility_away_from_the_force_needs_few_modes():
    w = 2 * np.pi * 1000.0
    a = crossbelt.point_mobility(w, TABLE_1, 0.5, m_max=20, form="eliminated")
    b = crossbelt.point_mobility(w, TABLE_1, 0.5, m_max=200, form="eliminated")
    assert_allclose(a, b, rtol=1e-6)


@pytest.mark.parametrize("form", ["eliminated", "plate"])
def test_odd_modes_are_not_excited_on_the_midline(form):
    assert crossbelt.modal_force(m=3) == 0
    assert np.all(crossbelt.modal_mobility(OMEGA, TABLE_1, m=3, form=form) == 0)


def test_y_rotary_inertia_term_is_an_option():
    w = 2 * np.pi * 3000.0
    k0 = belt.wavenumbers(w, TABLE_1, m=2, form="eliminated")
    k1 = belt.wavenumbers(w, TABLE_1, m=2, form="eliminated", y_rotary_inertia=True)
    assert not np.allclose(k0, k1)


@pytest.mark.parametrize("bad", [-1, 1.5, "2", None])
def test_invalid_mode_order(bad):
    with pytest.raises(ValueError, match="m must be"):
        crossbelt.modal_mobility(100.0, TABLE_1, m=bad)


def test_mode_shape_outside_the_belt():
    with pytest.raises(ValueError, match="y must lie"):
        crossbelt.mode_shape(0.2, TABLE_1, m=2)


def test_the_old_name_exact_warns_and_means_eliminated():
    """form="exact" was renamed: it is a one-dimensional elimination, not the exact plate strip."""
    with pytest.warns(DeprecationWarning, match="eliminated"):
        old = crossbelt.modal_mobility(OMEGA, TABLE_1, m=2, sidewall_stiffness=5e4, form="exact")
    assert_allclose(old, crossbelt.modal_mobility(OMEGA, TABLE_1, m=2, sidewall_stiffness=5e4, form="eliminated"))
    with pytest.raises(ValueError, match="eliminated"):  # an unknown form ("plate" is the exact strip now)
        belt.wavenumbers(OMEGA, TABLE_1, form="membrane")


def test_a_high_mode_cuts_on_above_the_rotational_wave():
    """In the eliminated form the constant term is (1 - w^2 rho I / S)(K_m - w^2 mu) / B: for m = 16 on the
    160 mm belt the mode's factor vanishes above sqrt(S / rho I), so the first zero is the rotational cut-on."""
    e = {"form": "eliminated"}
    f_mode, f_rot = crossbelt.cut_on_frequency(TABLE_1, m=16, **e), crossbelt.rotational_cut_on_frequency(TABLE_1, m=16,
                                                                                                         **e)
    assert f_mode > f_rot
    assert_allclose(f_rot, belt.rotational_cut_on(TABLE_1))
    assert_allclose(sorted(crossbelt.cut_on_frequencies(TABLE_1, m=16, **e)[:2]), [f_rot, f_mode], rtol=1e-9)
    for m in range(1, 13):  # below it the mode's zero comes first, as before
        assert_allclose(crossbelt.cut_on_frequency(TABLE_1, m=m, **e), crossbelt.cut_on_frequencies(TABLE_1, m=m,
                                                                                                    **e)[0],
                        rtol=1e-9)


def test_a_high_plate_mode_cuts_on_above_the_x_rotation():
    """The same for the plate: for m = 16 its flexural k = 0 lies above the x-rotation sqrt(S_x / rho I_x)."""
    cut_ons = crossbelt.cut_on_frequencies(TABLE_1, m=16, form="plate")
    assert [c.kind for c in cut_ons][:2] == ["x-rotation", "flexural"]
    assert_allclose(cut_ons[0].frequency, belt.rotational_cut_on(TABLE_1))
    for m in range(1, 13):  # below it the mode's zero comes first
        assert crossbelt.cut_on_frequencies(TABLE_1, m=m, form="plate")[0].kind == "flexural"


# ---------------------------------------------------- m keyword-only; the old positional calls for one release
@pytest.mark.parametrize("old, new", [
    (lambda: crossbelt.cut_on_frequency(TABLE_1, 2), lambda: crossbelt.cut_on_frequency(TABLE_1, m=2)),
    (lambda: crossbelt.cut_on_frequencies(TABLE_1, 2, form="eliminated"),
     lambda: crossbelt.cut_on_frequencies(TABLE_1, m=2, form="eliminated")),
    (lambda: [c.frequency for c in crossbelt.cut_on_frequencies(TABLE_1, 2)],
     lambda: [c.frequency for c in crossbelt.cut_on_frequencies(TABLE_1, m=2)]),
    (lambda: crossbelt.rotational_cut_on_frequency(TABLE_1, 2, form="paper"),
     lambda: crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="paper")),
    (lambda: crossbelt.cut_on_frequency_formula(TABLE_1, 4), lambda: crossbelt.cut_on_frequency_formula(TABLE_1, m=4)),
    (lambda: crossbelt.cross_wavenumber(2, TABLE_1), lambda: crossbelt.cross_wavenumber(TABLE_1, m=2)),
    (lambda: crossbelt.mode_shape(0.01, 3, TABLE_1), lambda: crossbelt.mode_shape(0.01, TABLE_1, m=3)),
    (lambda: crossbelt.sidewall_modal_stiffness(2, TABLE_1, 1e5),
     lambda: crossbelt.sidewall_modal_stiffness(TABLE_1, 1e5, m=2)),
    (lambda: crossbelt.modal_stiffness(OMEGA, TABLE_1, 2)[0],
     lambda: crossbelt.modal_stiffness(OMEGA, TABLE_1, m=2)[0]),
    (lambda: crossbelt.modal_force(2), lambda: crossbelt.modal_force(m=2)),
    (lambda: crossbelt.modal_mobility(OMEGA, TABLE_1, 2, 0.3),
     lambda: crossbelt.modal_mobility(OMEGA, TABLE_1, 0.3, m=2)),
    (lambda: crossbelt.point_mobility_terms(OMEGA, TABLE_1, 6, 0.3),
     lambda: crossbelt.point_mobility_terms(OMEGA, TABLE_1, 0.3, m_max=6)),
])
def test_positional_m_still_works_and_warns(old, new):
    with pytest.warns(DeprecationWarning, match="as a keyword"):
        value = old()
    assert_allclose(value, new())


def test_m_is_keyword_only():
    with pytest.raises(TypeError):
        crossbelt.cut_on_frequency(TABLE_1, 2, 3)  # more positional arguments than the old form had
    with pytest.raises(TypeError):
        crossbelt.modal_mobility(OMEGA, TABLE_1, 0.3, 2, m=2)


def test_the_foundation_is_re_exported_by_crossbelt():
    from tyrewave import foundation

    for name in ("cross_wavenumber", "modal_stiffness", "sidewall_modal_stiffness"):
        assert getattr(crossbelt, name) is getattr(foundation, name)


# -- the exact plate strip, form="plate" ---------------------------------------------------------


def _plate_matrix(belt_, m, ks=0.0, twist=0.0):
    """The plate's 3x3 system A(k, omega) of tyrewave.derivations (sympy, lambdified), with complex moduli."""
    p = derivations.plate_symbols()
    B, s, N = (complex(v) for v in belt_moduli(belt_))
    By, sy, Ny = (complex(v) for v in cross_moduli(belt_))
    values = {p["B"]: B, p["S"]: 1 / s, p["N"]: N, p["mu"]: belt_.mass_per_area, p["rhoI"]: belt_.rotary_inertia,
              p["By"]: By, p["Sy"]: 1 / sy, p["Ny"]: Ny, p["rhoIy"]: belt_.rotary_inertia_y,
              p["ky"]: m * np.pi / belt_.width, p["K"]: (2.0 if m == 0 else 4.0) * ks / belt_.width,
              p["Dxy"]: twist * (1 + 1j * belt_.bending_loss_factor)}
    A = derivations.plate_mode_system(True)["matrix"].subs(values)
    f = sp.lambdify((p["k"], p["omega"]), A, "numpy")

    def matrix(k, omega):
        return np.array(f(complex(k), float(omega)), dtype=complex)

    return matrix


def _relative_det(A):
    """|det A| over the product of its rows' norms: 0 for a singular matrix, 1 for orthogonal rows."""
    return abs(np.linalg.det(A)) / np.prod(np.linalg.norm(A, axis=1))


@pytest.mark.parametrize("ks", [0.0, 1e5])
def test_plate_form_of_mode_zero_is_the_one_dimensional_belt(ks):
    assert_allclose(belt.wavenumbers(OMEGA, TABLE_1, m=0, sidewall_stiffness=ks, form="plate"),
                    belt.wavenumbers(OMEGA, TABLE_1, m=0, sidewall_stiffness=ks), rtol=1e-12)
    assert_allclose(crossbelt.modal_mobility(OMEGA, TABLE_1, m=0, sidewall_stiffness=ks, form="plate"),
                    belt.input_mobility(OMEGA, TABLE_1, sidewall_stiffness=ks), rtol=1e-12)


@pytest.mark.parametrize("m", [1, 2, 4, 6])
def test_plate_without_cross_shear_or_y_rotary_inertia_is_the_eliminated_form(m):
    """S_y = inf, rho I_y = 0: K_y = B_y k_y^4 + N_y k_y^2, P1's K_m in that limit (derivations)."""
    stiff = replace(TABLE_1, shear_stiffness_y=np.inf, rotary_inertia_y=0.0)
    for f in (crossbelt.modal_mobility, belt.wavenumbers):
        assert_allclose(f(OMEGA, stiff, m=m, sidewall_stiffness=3e4, form="plate"),
                        f(OMEGA, stiff, m=m, sidewall_stiffness=3e4), rtol=1e-10)


@pytest.mark.parametrize("m", [1, 2, 4, 6])
def test_plate_foundation_is_k_y_plus_the_sidewalls(m):
    """K_y of issue 13 as printed there (with S_y, not its compliance), and its slope by finite differences."""
    b = TABLE_1
    ky = m * np.pi / b.width
    By, Sy, Ny = (complex_modulus(v, e) for v, e in ((b.bending_stiffness_y, b.bending_loss_factor),
                                                     (b.shear_stiffness_y, b.shear_loss_factor),
                                                     (b.tension_y, b.tension_loss_factor)))
    w = OMEGA
    A = By * ky**2 - b.rotary_inertia_y * w**2
    K, dK = crossbelt.modal_stiffness(w, b, m=m, sidewall_stiffness=2e4, form="plate")
    assert_allclose(K, ky**2 * Sy * A / (Sy + A) + Ny * ky**2 + 4 * 2e4 / b.width, rtol=1e-12)
    h = 1e-6 * w  # central differences; the pole of K_y is sharp with a loss factor of 0.15
    Kp, _ = crossbelt.modal_stiffness(w + h, b, m=m, sidewall_stiffness=2e4, form="plate")
    Km, _ = crossbelt.modal_stiffness(w - h, b, m=m, sidewall_stiffness=2e4, form="plate")
    assert_allclose(dK, (Kp - Km) / (2 * h), rtol=1e-6)


@pytest.mark.parametrize("m", [1, 2, 4, 6])
@pytest.mark.parametrize("ks", [0.0, 5e4])
def test_plate_roots_satisfy_the_reduced_relation_and_the_3x3_determinant(m, ks):
    w = 2 * np.pi * np.geomspace(10, 1e4, 25)
    k = belt.wavenumbers(w, TABLE_1, m=m, sidewall_stiffness=ks, form="plate")
    a, b, c = belt.dispersion_coefficients(w, TABLE_1, m=m, sidewall_stiffness=ks, form="plate")
    res = a[:, None] * k**4 + b[:, None] * k**2 + c[:, None]
    scale = np.abs(a[:, None] * k**4) + np.abs(b[:, None] * k**2) + np.abs(c[:, None])
    assert np.max(np.abs(res) / scale) < 1e-12
    assert np.all(k.imag < 0)
    A = _plate_matrix(TABLE_1, m, ks)
    assert max(_relative_det(A(kp, wi)) for wi, pair in zip(w, k, strict=True) for kp in pair) < 1e-9


@pytest.mark.parametrize("m", [0, 1, 2, 4, 6])
@pytest.mark.parametrize("ks, twist", [(0.0, 0.0), (5e4, 0.0), (0.0, 2.0)])
def test_plate_cut_ons_are_zeros_of_the_3x3_determinant_at_k_zero(m, ks, twist):
    cut_ons = crossbelt.cut_on_frequencies(LOSSLESS, m=m, sidewall_stiffness=ks, form="plate", twist_stiffness=twist)
    assert [c.frequency for c in cut_ons] == sorted(c.frequency for c in cut_ons)
    A = _plate_matrix(LOSSLESS, m, ks, twist)

    def det(f):  # lossless: real; for m = 0 psi_y = P_y sin(0) vanishes, its row and column are not in the mode
        M = A(0.0, 2 * np.pi * f)
        return np.linalg.det(M[:2, :2] if m == 0 else M).real

    for c in cut_ons:
        if c.frequency == 0:
            assert det(0.0) == 0, c
        else:  # a simple zero: the determinant changes sign across it
            assert det(c.frequency * (1 - 1e-7)) * det(c.frequency * (1 + 1e-7)) < 0, c
    # and nowhere else: it changes sign only there (w, psi_x, psi_y are all there is)
    changes = np.count_nonzero(np.diff(np.sign([det(f) for f in np.geomspace(1.0, 2e4, 3000)])))
    assert changes == sum(1 for c in cut_ons if c.frequency > 1.0)


def test_plate_m2_has_the_three_cut_ons_of_issue_13():
    """Flexural, x-rotation sqrt(S_x / rho I_x) / 2 pi (2179 Hz, issue 13) and a y-rotation above the pole of K_y."""
    b = TABLE_1
    cut_ons = crossbelt.cut_on_frequencies(b, m=2, form="plate")
    assert [c.kind for c in cut_ons] == ["flexural", "x-rotation", "y-rotation"]
    assert_allclose(cut_ons[1].frequency, np.sqrt(b.shear_stiffness / b.rotary_inertia) / (2 * np.pi), rtol=1e-12)
    ky = 2 * np.pi / b.width
    pole = np.sqrt((b.shear_stiffness_y + b.bending_stiffness_y * ky**2) / b.rotary_inertia_y) / (2 * np.pi)
    assert cut_ons[2].frequency > pole > cut_ons[1].frequency
    assert crossbelt.cut_on_frequency(b, m=2, form="plate") == cut_ons[0].frequency
    assert crossbelt.rotational_cut_on_frequency(b, m=2, form="plate") == cut_ons[1].frequency
    # the other forms keep their return type, an array of frequencies; the default is the plate's
    assert isinstance(crossbelt.cut_on_frequencies(b, m=2, form="eliminated"), np.ndarray)
    assert crossbelt.cut_on_frequencies(b, m=2) == cut_ons


@pytest.mark.parametrize("m", [1, 2, 4, 6])
def test_plate_cut_on_is_where_the_lossless_root_goes_to_zero(m):
    f_c = crossbelt.cut_on_frequency(LOSSLESS, m=m, form="plate")
    below, at, above = belt.wavenumbers(2 * np.pi * np.array([0.97, 1.0, 1.03]) * f_c, LOSSLESS, m=m,
                                        form="plate")[:, 0]
    assert abs(at) < 1e-3 * abs(above)
    assert abs(below.imag) > abs(below.real) * 0.999 or below.real == 0  # not propagating below
    assert above.imag == 0 and above.real > 0  # propagating above


def test_plate_without_rotary_inertia_has_only_the_flexural_cut_on():
    b = replace(TABLE_1, rotary_inertia=0.0, rotary_inertia_y=0.0)
    assert [c.kind for c in crossbelt.cut_on_frequencies(b, m=2, form="plate")] == ["flexural"]


@pytest.mark.parametrize("m", [0, 2, 4, 6])
def test_plate_modal_input_mobility_is_passive(m):
    Y = crossbelt.modal_mobility(OMEGA, TABLE_1, m=m, form="plate", sidewall_stiffness=2e4)
    assert np.all(Y.real >= 0)


@pytest.mark.parametrize("m", [1, 2, 4])
def test_plate_line_force_waves_meet_the_plate_conditions_at_the_force(m):
    """P1 (34) with the plate's roots against the plate's own 3x3: each wave's (W, P_x, P_y) is the null vector of
    A(k_p); at x = 0 the bending rotation vanishes (P1 (28)) and the edge force is F / 2 (P1 (27))."""
    b = TABLE_1
    w = 2 * np.pi * np.array([120.0, 800.0, 2100.0, 2300.0, 5000.0])
    k, V = belt.line_force_waves(w, b, m=m, form="plate")
    A = _plate_matrix(b, m)
    S = complex_modulus(b.shear_stiffness, b.shear_loss_factor)
    N = complex_modulus(b.tension, b.tension_loss_factor)
    for wi, kk, VV in zip(w, k, V, strict=True):
        psi, force = 0.0, 0.0
        for kp, Vp in zip(kk, VV, strict=True):
            null = np.linalg.svd(A(kp, wi))[2][-1].conj()
            W, Px, _ = null * (Vp / (1j * wi)) / null[0]
            psi += Px
            force += -(S * (-1j * kp * W - Px) + N * (-1j * kp * W))  # -(Q + N w') at x = 0+
        assert abs(psi) < 1e-8 * max(abs(Vp / (1j * wi) * kp) for kp, Vp in zip(kk, VV, strict=True))
        assert_allclose(force, 0.5, rtol=1e-8)


def test_plate_point_mobility_sums_the_plate_modes():
    Y = crossbelt.point_mobility(OMEGA, TABLE_1, m_max=6, form="plate", tail=False)
    terms = sum(crossbelt.modal_mobility(OMEGA, TABLE_1, m=m, form="plate") for m in (0, 2, 4, 6)) / TABLE_1.width
    assert_allclose(Y, terms, rtol=1e-12)
    assert np.all(Y.real >= 0)


# -- twist stiffness: three root pairs ------------------------------------------------------------


@pytest.mark.parametrize("omega", [900.0, np.linspace(10, 1e4, 7), np.ones((2, 3)) * 9e3])
def test_plate_wavenumbers_shape(omega):
    assert np.shape(crossbelt.plate_wavenumbers(omega, TABLE_1, m=2, twist_stiffness=1.0)) == np.shape(omega) + (3,)
    assert np.shape(crossbelt.plate_wavenumbers(omega, TABLE_1, m=2)) == np.shape(omega) + (3,)
    assert np.shape(belt.wavenumbers(omega, TABLE_1, m=2, form="plate")) == np.shape(omega) + (2,)


@pytest.mark.parametrize("m", [0, 2, 4])
def test_zero_twist_is_the_plate_form_plus_an_infinite_psi_y_branch(m):
    k = crossbelt.plate_wavenumbers(OMEGA, TABLE_1, m=m, sidewall_stiffness=2e4)
    assert_allclose(k[..., :2], belt.wavenumbers(OMEGA, TABLE_1, m=m, sidewall_stiffness=2e4, form="plate"),
                    rtol=1e-14)
    assert np.all(np.isinf(k[..., 2])) and np.all(k[..., 2].imag < 0)


@pytest.mark.parametrize("m", [2, 4])
def test_small_twist_tends_to_the_plate_and_its_psi_y_branch_to_the_limit(m):
    b, D = TABLE_1, 1e-4
    k = crossbelt.plate_wavenumbers(OMEGA, b, m=m, twist_stiffness=D)
    k_plate = belt.wavenumbers(OMEGA, b, m=m, form="plate")
    assert np.max(np.abs(k[..., :2] - k_plate) / np.abs(k_plate)) < 1e-3
    ky = m * np.pi / b.width
    Dy = (complex_modulus(b.shear_stiffness_y, b.shear_loss_factor)
          + complex_modulus(b.bending_stiffness_y, b.bending_loss_factor) * ky**2 - b.rotary_inertia_y * OMEGA**2)
    Dc = D * (1 + 1j * b.bending_loss_factor)
    assert_allclose(k[..., 2] ** 2 * Dc, -Dy, rtol=1e-2)


@pytest.mark.parametrize("m", [1, 2, 6])
@pytest.mark.parametrize("twist", [0.5, 5.0, 50.0])
def test_twisted_plate_roots_satisfy_the_3x3_determinant_and_decay(m, twist):
    w = 2 * np.pi * np.geomspace(10, 1e4, 15)
    k = crossbelt.plate_wavenumbers(w, TABLE_1, m=m, twist_stiffness=twist, sidewall_stiffness=1e4)
    assert np.all(k.imag < 0)
    A = _plate_matrix(TABLE_1, m, 1e4, twist)
    assert max(_relative_det(A(kp, wi)) for wi, roots in zip(w, k, strict=True) for kp in roots) < 1e-8


def test_twist_raises_the_x_rotation_cut_on():
    f0 = crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="plate")
    f1 = crossbelt.rotational_cut_on_frequency(TABLE_1, m=2, form="plate", twist_stiffness=5.0)
    assert f1 > f0
    assert crossbelt.rotational_cut_on_frequency(TABLE_1, m=0, form="plate", twist_stiffness=5.0) == f0


@pytest.mark.parametrize("bad", [-1.0, np.nan, np.inf, "stiff"])
def test_bad_twist_stiffness_names_it(bad):
    with pytest.raises(ValueError, match="twist_stiffness"):
        crossbelt.plate_wavenumbers(OMEGA, TABLE_1, m=2, twist_stiffness=bad)
    with pytest.raises(ValueError, match="twist_stiffness"):
        crossbelt.cut_on_frequencies(TABLE_1, m=2, form="plate", twist_stiffness=bad)


def test_twist_needs_the_plate_form_and_a_finite_shear():
    with pytest.raises(ValueError, match="twist_stiffness"):
        crossbelt.cut_on_frequencies(TABLE_1, m=2, twist_stiffness=1.0, form="eliminated")
    with pytest.raises(ValueError, match="shear_stiffness_y"):
        crossbelt.plate_wavenumbers(OMEGA, replace(TABLE_1, shear_stiffness_y=np.inf), m=2, twist_stiffness=1.0)


@pytest.mark.parametrize("call", [
    lambda: belt.wavenumbers(OMEGA, TABLE_1, m=2, form="plate", y_rotary_inertia=True),
    lambda: crossbelt.cut_on_frequencies(TABLE_1, m=2, form="plate", y_rotary_inertia=True),
])
def test_the_plate_keeps_rho_i_y_and_refuses_the_paper_option(call):
    with pytest.raises(ValueError, match="y_rotary_inertia"):
        call()


@pytest.mark.parametrize("form", ["Plate", "mindlin", None])
def test_unknown_form_names_the_parameter(form):
    with pytest.raises(ValueError, match="form must be one of"):
        crossbelt.modal_mobility(OMEGA, TABLE_1, m=2, form=form)
