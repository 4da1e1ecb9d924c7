"""The sympy derivations against the printed equations and against the code."""

from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import quad

from tyrewave import TABLE_1, belt, derivations, sidewall as sw
from tyrewave.parameters import SIDEWALL_FIG7, SIDEWALL_TABLE_1
from tyrewave.conventions import complex_modulus
from tyrewave.foundation import cross_moduli


def test_equation_8_follows_from_equations_1_to_7():
    derived, printed = derivations.equation_8()
    assert sp.simplify(derived - printed) == 0


def test_equation_16_is_equation_10_in_normalised_parameters():
    from_10, printed_16 = derivations.equation_16()
    assert sp.simplify(from_10 - printed_16) == 0


def test_printed_equation_17_has_the_constant_term_sign_wrong():
    from_16, printed = derivations.equation_17()
    s = derivations.symbols()
    diff = sp.simplify(from_16 - printed)
    assert diff != 0
    kb4 = s["omega"] ** 2 * s["mu"] / s["B"]
    kskc = s["omega"] ** 4 * s["mu"] * s["rhoI"] / (s["S"] * s["B"])
    assert sp.simplify(diff + 2 * (kb4 - kskc - s["K"] / s["B"])) == 0


def test_printed_sign_would_leave_an_euler_beam_without_a_propagating_wave():
    _, printed = derivations.equation_17()
    s = derivations.symbols()
    euler = sp.limit(printed.subs({s["rhoI"]: 0, s["N"]: 0, s["K"]: 0}), s["S"], sp.oo)
    roots = sp.solve(sp.Eq(euler, 0), s["k"])
    assert all(not r.is_real for r in roots)  # k^4 = -k_b^4


def _numeric(expr, omega, ks=0.0):
    s = derivations.symbols()
    b = TABLE_1
    values = {
        s["B"]: complex_modulus(b.bending_stiffness, b.bending_loss_factor),
        s["S"]: complex_modulus(b.shear_stiffness, b.shear_loss_factor),
        s["N"]: complex_modulus(b.tension, b.tension_loss_factor),
        s["mu"]: b.mass_per_area, s["rhoI"]: b.rotary_inertia, s["omega"]: omega,
        s["K"]: 2 * ks / b.width,
    }
    return complex(expr.subs(values))


def test_implemented_coefficients_are_the_derived_ones_with_the_foundation():
    s = derivations.symbols()
    derived = sp.Poly(derivations.foundation_terms()["derived"], s["k"])
    for omega, ks in ((2 * np.pi * 80, 5e4), (2 * np.pi * 3000, 1e6)):
        a, b, c = belt.dispersion_coefficients(omega, TABLE_1, sidewall_stiffness=ks)
        for got, power in ((a, 4), (b, 2), (c, 0)):
            assert_allclose(got, _numeric(derived.coeff_monomial(s["k"] ** power), omega, ks), rtol=1e-12)


def test_paper_form_misses_the_foundation_coupling_terms():
    s = derivations.symbols()
    diff = derivations.foundation_terms()["difference"]
    expected = s["K"] * (s["B"] * s["k"] ** 2 - s["omega"] ** 2 * s["rhoI"]) / (s["B"] * s["S"])
    assert sp.simplify(diff - expected) == 0
    omega, ks = 2 * np.pi * 500, 2e5
    exact = belt.dispersion_coefficients(omega, TABLE_1, sidewall_stiffness=ks)
    paper = belt.dispersion_coefficients(omega, TABLE_1, sidewall_stiffness=ks, form="paper")
    assert_allclose(exact[0], paper[0])
    assert not np.isclose(exact[1], paper[1], rtol=1e-6)


def test_equations_29_31_32_follow_from_the_boundary_conditions():
    for name, (solved, printed) in derivations.shear_angles().items():
        assert sp.simplify(solved - printed) == 0, name


def test_equation_34_is_the_solution_of_the_line_force_problem():
    assert sp.simplify(derivations.line_force_solution() - derivations.equation_34_printed()) == 0


def test_input_mobility_limits_are_equations_35_to_37_and_the_tensioned_shear_limit():
    limits = derivations.input_mobility_limits()
    assert set(limits) == {"sum", "string", "bending", "shear", "high-frequency roots", "high frequency"}
    for name, (derived, expected) in limits.items():
        assert sp.simplify(derived - expected) == 0, name


def test_high_frequency_limit_of_the_code_is_below_equation_37_with_tension():
    """(34) tends to 1 / (2 sqrt((S + N) mu)), not to (37) = 1 / (2 sqrt(S mu)), when N > 0."""
    b = TABLE_1.lossless()
    omega = 2 * np.pi * 1e6
    assert_allclose(belt.input_mobility(omega, b), 1 / (2 * np.sqrt((b.shear_stiffness + b.tension) * b.mass_per_area)),
                    rtol=1e-3)


def test_equation_34_numerically_equals_the_code():
    s = derivations.symbols()
    expr = derivations.equation_34_printed()
    for f in (30.0, 800.0, 5000.0):
        omega = 2 * np.pi * f
        k1, k2 = belt.wavenumbers(omega, TABLE_1)
        for x in (0.0, 0.5):
            value = _numeric(expr.subs({s["k1"]: k1, s["k2"]: k2, s["x"]: x, s["F"]: 1}), omega)
            assert_allclose(belt.transfer_mobility(omega, TABLE_1, x), value, rtol=1e-10)


def test_cut_on_of_the_belt_on_a_foundation_factors():
    """k = 0 where K = omega^2 mu (P2 (64) with the belt's mass) or omega^2 = S / rho I, whatever K."""
    s = derivations.symbols()
    K, mu, w, S, rhoI, B = (s[n] for n in ("K", "mu", "omega", "S", "rhoI", "B"))
    got = derivations.foundation_cut_on()
    assert sp.simplify(got["constant"] - (K - mu * w**2) * (S - w**2 * rhoI) / (B * S)) == 0
    b = TABLE_1.lossless()
    Kv, wv = 3.0e7, 2 * np.pi * 300.0
    _, _, c = belt.dispersion_coefficients(wv, b, sidewall_stiffness=Kv * b.width / 2)
    value = got["constant"].subs({K: Kv, mu: b.mass_per_area, w: wv, S: b.shear_stiffness, rhoI: b.rotary_inertia,
                                   B: b.bending_stiffness})
    assert complex(c) == pytest.approx(complex(value), rel=1e-10)


# ------------------------------------------------------------ P2 (10), (27): the inertia of one sidewall


def _mass_at(expr, theta, sidewall):
    p = derivations.sidewall_symbols()
    values = {p["theta"]: sp.Float(theta, 50), p["ls"]: sidewall.length, p["mus"]: sidewall.mass_per_area}
    return float(expr.subs(values).evalf(30))  # 50 digits: the closed form cancels to theta^-4 at small angles


def test_arc_holds_the_hub_and_moves_the_belt_edge_radially():
    """Figure 2: s = 0 at the hub, fixed; s = l_s at the belt edge, at the height (3), moving along the chord."""
    p = derivations.sidewall_symbols()
    t, ls = p["theta"], p["ls"]
    x, y, s = derivations.sidewall_arc_position()
    assert sp.simplify(x.subs(s, 0)) == 0 and sp.simplify(y.subs(s, 0)) == 0
    assert sp.simplify(x.subs(s, ls)) == 0 and sp.simplify(y.subs(s, ls) - ls * sp.sin(t) / t) == 0
    assert sp.simplify(x.subs(s, ls / 2) - ls * (1 - sp.cos(t)) / (2 * t)) == 0  # the bulge (4)
    speed = sp.simplify(sp.diff(x, s) ** 2 + sp.diff(y, s) ** 2)
    assert speed == 1  # s is arc length: inextensible


def test_energy_mass_closed_form_is_the_packages():
    r = derivations.sidewall_dynamic_mass()
    assert sp.simplify(r["lateral"] + r["vertical"] - r["derived"]) == 0
    for s in (SIDEWALL_TABLE_1, SIDEWALL_FIG7):
        # 0.02 and 0.09 take the package's series branch, the others its closed form
        for t in (0.02, 0.09, 0.1, sw.equilibrium_angle(s), 1.0, np.pi / 2):
            assert_allclose(sw.dynamic_mass(t, s), _mass_at(r["derived"], t, s), rtol=1e-10)


def test_energy_mass_small_angle_limit():
    """m_dyn -> mu_s l_s (3 / (10 theta^2) + 61/350): the leading term is the bulge's modal mass times (w_s/w)^2.

    At small angles the arc is a parabola of midpoint amplitude w_s; its modal mass is
    mu_s l_s int_0^1 (4u(1 - u))^2 du = (8/15) mu_s l_s, and w_s / w -> -3 / (4 theta).
    """
    p = derivations.sidewall_symbols()
    t, ls, mu = p["theta"], p["ls"], p["mus"]
    r = derivations.sidewall_dynamic_mass()
    lead = sp.limit(r["derived"] * t**2 / (mu * ls), t, 0)
    assert lead == sp.Rational(3, 10)
    assert lead == sp.Rational(8, 15) * sp.Rational(3, 4) ** 2
    assert sp.limit(r["derived"] / (mu * ls) - lead / t**2, t, 0) == sp.Rational(61, 350)
    assert sp.limit(r["vertical"] / (mu * ls), t, 0) == sp.Rational(2, 7)
    series = r["series"].removeO()
    assert sp.simplify(series - mu * ls * (sp.Rational(3, 10) / t**2 + sp.Rational(61, 350)
                                           + sp.Rational(143, 15750) * t**2)) == 0


def test_energy_mass_against_the_kinetic_energy_integrated_numerically():
    """Independent of sympy: the arc built from its chord and radius, differenced in theta, integrated by quad."""

    def point(s_len, t, ls):
        R = ls / (2 * t)
        h = 2 * R * np.sin(t)  # the chord, from the hub (0, 0) to the belt edge (0, h)
        cx = -np.sqrt(R**2 - (h / 2) ** 2)  # the centre, opposite the bulge
        a = -np.arcsin(h / (2 * R)) + s_len / R  # the angle at the centre, from the hub
        return np.array([cx + R * np.cos(a), h / 2 + R * np.sin(a)])

    d = 1e-6
    for s in (SIDEWALL_TABLE_1, SIDEWALL_FIG7):
        ls = s.length
        for t in (0.3, sw.equilibrium_angle(s), 1.2):
            def v2(s_len, t=t, ls=ls):
                return np.sum(((point(s_len, t + d, ls) - point(s_len, t - d, ls)) / (2 * d)) ** 2)

            dh = (sw.height(t + d, s) - sw.height(t - d, s)) / (2 * d)
            m = s.mass_per_area * quad(v2, 0.0, ls, epsabs=0, epsrel=1e-11)[0] / dh**2
            assert_allclose(sw.dynamic_mass(t, s), m, rtol=1e-6)


def test_printed_mass_of_27_is_not_one_sidewalls_kinetic_energy():
    """(27) adds the inertia of (10), both sidewalls' and with the misprinted (6), to one sidewall's K_s.

    Its leading term is 3 m_s / theta^2 = (3/2) mu_s l_s / theta^2, five times one arc's
    kinetic energy (3/10) mu_s l_s / theta^2; halving it for one sidewall still leaves 2.5.
    """
    p = derivations.sidewall_symbols()
    t = p["theta"]
    r = derivations.sidewall_dynamic_mass()
    assert sp.simplify(r["derived"] - r["printed_27"]) != 0
    assert sp.limit(r["printed_27"] / r["derived"], t, 0) == 5
    assert sp.limit(r["equilibrium"] / r["derived"], t, 0) == sp.Rational(5, 4)
    for s in (SIDEWALL_TABLE_1, SIDEWALL_FIG7):
        t0 = sw.equilibrium_angle(s)
        energy = sw.dynamic_mass(t0, s)
        assert_allclose(energy, _mass_at(r["derived"], t0, s), rtol=1e-10)
        assert sw.dynamic_mass(t0, s, form="paper") / 2 > 1.9 * energy  # the printed (27), even halved
        assert_allclose(sw.dynamic_mass(t0, s, form="paper"), _mass_at(r["printed_27"], t0, s), rtol=1e-12)
        assert_allclose(sw.dynamic_mass(t0, s, form="equilibrium"), _mass_at(r["equilibrium"], t0, s), rtol=1e-12)


def test_equations_9_and_10_follow_from_1_and_2_with_the_ratio_8():
    """(1)-(2) with w_s'' = (w_s/w) w'': the printed (9)-(10) carry the printed (8); the derived (8) is a quarter."""
    p = derivations.sidewall_symbols()
    t, ls, b, P = p["theta"], p["ls"], p["b"], p["P"]
    r = derivations.sidewall_forces()
    a, ms = r["a"], r["ms"]
    assert sp.simplify(r["ratio_8"] + (3 / t - t) / 4) == 0
    assert sp.simplify(r["force_10_printed_8"] - r["printed_10"]) == 0
    assert sp.simplify(r["tension_9"].subs(a, 0) - P * ls / (2 * t)) == 0  # static: N_y = P R
    assert sp.simplify(r["force_10"].subs(a, 0) - P * (ls * sp.cos(t) / t - b)) == 0  # (11)

    def inertia(F):  # the sidewall's share of the inertia
        return sp.diff(F, a) - ms

    assert sp.simplify(inertia(r["printed_10"]) / inertia(r["force_10"])) == 4
    assert sp.simplify((r["printed_9"] - P * ls / (2 * t)) / (r["tension_9"] - P * ls / (2 * t))) == 4
    # the exact ratio: the mass m_s (1 - (w_s/w) cot theta) of form="equilibrium"
    ratio, _ = derivations.sidewall_displacement_ratio()
    assert sp.simplify(sp.diff(r["force"], a) - ms * (1 - ratio * sp.cos(t) / sp.sin(t))) == 0


# ------------------------------------------------------------ P2 section 3: the straightened sidewall


def test_equations_34_35_follow_from_29_to_33():
    r = derivations.straight_sidewall_paths()
    t = sp.Symbol("theta", positive=True)
    KQ, KN, KQT, KNT = sp.symbols("K_Q K_N K_QT K_NT")
    assert sp.simplify(r["input"] - (KQ * sp.sin(t) ** 2 + KN * sp.cos(t) ** 2)) == 0  # (34)
    assert sp.simplify(r["transfer_printed"] - (-KQT * sp.sin(t) ** 2 + KNT * sp.cos(t) ** 2)) == 0  # (35)
    # with both K_QT, K_NT the force the hub puts in (statically -N_y/l_s, -E_s t_s/l_s) both paths add
    N, Et, ls = sp.symbols("N_y E_t l_s", positive=True)
    static = r["transfer"].subs({KQT: -N / ls, KNT: -Et / ls})
    assert sp.simplify(static - (N * sp.sin(t) ** 2 + Et * sp.cos(t) ** 2) / ls) == 0


def test_line_strip_is_equation_36_and_the_oblique_membrane():
    r = derivations.line_strip()
    s = r["symbols"]
    assert r["held_end"] == 0
    assert sp.simplify((r["input"] - r["input_formula"]).rewrite(sp.exp)) == 0
    assert sp.simplify((r["transfer"] - r["transfer_formula"]).rewrite(sp.exp)) == 0
    assert r["static"] == s["T"] / s["l"] and r["static_transfer"] == -s["T"] / s["l"]
    assert sp.simplify(r["evanescent"] - s["T"] * s["ke"] / sp.tanh(s["ke"] * s["l"])) == 0
    # the printed i omega^2 mu / k' is the derived one times k^2 / k'^2: equal only at normal incidence
    assert sp.simplify(r["input_printed"] / r["input_formula"] - s["k"] ** 2 / s["kp"] ** 2) == 0
    # and against the package: the rod of P2 (36) at k_x = 0, E_s t_s k_L cot(k_L l_s)
    lossless = replace(SIDEWALL_TABLE_1, bending_loss_factor=0.0)
    w = 2 * np.pi * np.array([200.0, 700.0, 1500.0])
    kL = w * np.sqrt(lossless.density / lossless.modulus)
    T = lossless.modulus * lossless.thickness
    values = [complex(r["input"].subs({s["T"]: T, s["kp"]: k, s["l"]: lossless.length})) for k in kL]
    assert_allclose(sw.longitudinal_stiffness(w, lossless)[0], values, rtol=1e-10)


def test_pinned_strip_derivation_gives_the_corrected_50_and_the_printed_53():
    r = derivations.pinned_strip()
    s = r["symbols"]
    assert sp.simplify(r["B_over_A"] - (s["k1"] / s["ke"]) ** 2 * (1 - s["h"] ** 2)) == 0  # (47)
    assert sp.simplify(r["K_Q"] - r["corrected_50"]) == 0
    assert sp.simplify(r["K_Q"] - r["printed_50"]) != 0
    assert sp.simplify(r["K_QT"] - r["printed_53"]) == 0
    assert r["tension_limit"] == 1  # (54)
    assert sp.simplify(r["bending_K_Q"] / r["printed_55"]) == sp.Rational(1, 2)  # (55) is twice


def test_printed_equation_44_reflected_wave_does_not_vanish_at_the_hub():
    """(44) writes the reflected wave r alpha A e^{-i k_1 y}: with r = -1 it cannot hold the pinned hub; (45) does."""
    r = derivations.pinned_strip()
    assert r["hub_45"] == 0
    assert sp.simplify(r["hub_44"]) != 0


def test_strip_dispersion_roots_and_limits_41_to_43():
    r = derivations.strip_dispersion()
    s = r["symbols"]
    k, chi, kb = s["k"], s["chi"], s["kb"]
    assert sp.expand(r["equation_39"] - (k**4 + chi * k**2 - kb**4)) == 0
    assert r["sum"] == -chi and r["product"] == -kb**4
    lim = r["limits"]
    assert lim["41a"][0] == 1 and lim["41b"][0] == 1  # tension dominates
    assert lim["42a"][1] == 1 and lim["42b"][1] == 1  # bending dominates
    assert lim["43a"] == (1, 1) and lim["43b corrected"] == (1, 1)
    assert lim["43b printed"] == (0, 0)  # P2-eq43b-limits: the printed (43b) has neither limit


# -- P1 section 4: the orthotropic Mindlin plate strip ------------------------------------------


@pytest.mark.parametrize("twist", [False, True])
def test_plate_mode_shapes_separate_the_equations_of_motion(twist):
    """P1 (42) with psi_x of w's shape and psi_y of w_y's: every equation is its shape times a constant."""
    assert all(sp.simplify(r) == 0 for r in derivations.plate_mode_system(twist)["residual"])


def test_plate_equations_without_y_are_p1_timoshenko_belt():
    """w, psi_x independent of y and psi_y = 0: the plate's first two equations are P1 (3)-(7)."""
    p = derivations.plate_symbols()
    A = derivations.plate_mode_system()["matrix"].subs(p["ky"], 0)
    vertical, rotational, W, Bt = derivations._harmonic_system(True)
    assert sp.simplify(A[0, 0] - vertical.coeff(W)) == 0 and sp.simplify(A[0, 1] - vertical.coeff(Bt)) == 0
    assert sp.simplify(A[1, 0] - rotational.coeff(W)) == 0 and sp.simplify(A[1, 1] - rotational.coeff(Bt)) == 0
    assert A[0, 2] == A[1, 2] == 0


@pytest.mark.parametrize("parity", ["even", "odd"])
def test_plate_mode_shapes_are_exact_between_guided_edges(parity):
    """At y = +-b/2: no slope, no psi_y, no edge force, no twisting moment; the edge moves and a moment holds psi_y."""
    edges = derivations.plate_mode_edges()[parity]
    for side in ("", " at -b/2"):
        for zero in ("w_y", "psi_y", "edge_force", "twisting_moment"):
            assert edges[zero + side] == 0, zero + side
        assert sp.simplify(edges["w" + side] ** 2 - derivations.plate_symbols()["W"] ** 2) == 0
        assert edges["moment" + side] != 0


def test_eliminating_psi_y_gives_the_foundation_of_issue_13():
    red = derivations.plate_reduction()
    assert sp.simplify(red["K_y"] - red["K_y_issue"]) == 0
    # the reduced relation is the one-dimensional belt's (the package's eliminated form) on K + K_y
    assert sp.simplify(red["relation"] - red["belt_relation"]) == 0


def test_plate_foundation_without_cross_shear_or_y_rotary_inertia_is_p1_cross_stiffness():
    """S_y -> inf and rho I_y -> 0 give B_y k_y^4 + N_y k_y^2, the eliminated form's K_m in that limit."""
    p = derivations.plate_symbols()
    K_y = derivations.plate_reduction()["K_y"]
    stiff = sp.limit(K_y.subs(p["rhoIy"], 0), p["Sy"], sp.oo)
    assert sp.simplify(stiff - (p["By"] * p["ky"] ** 4 + p["Ny"] * p["ky"] ** 2)) == 0


def test_plate_mode_zero_is_p1_belt_equation_17():
    """k_y = 0 (m = 0): the plate's reduced relation is P1 (17) with its sign corrected, exactly; on a sidewall
    foundation it is the derived form of errata P1-eq10-foundation, not the printed (10)."""
    p = derivations.plate_symbols()
    rel = derivations.plate_reduction()["relation"].subs(p["ky"], 0)
    from_16, _ = derivations.equation_17()
    assert sp.simplify((rel - from_16).subs(p["K"], 0)) == 0
    assert sp.simplify(rel - derivations.foundation_terms()["derived"]) == 0


def test_plate_determinant_is_the_reduced_relation_times_the_psi_y_factor():
    p = derivations.plate_symbols()
    red = derivations.plate_reduction()
    factor = -p["B"] * p["S"] * (p["Sy"] + p["By"] * p["ky"] ** 2 - p["rhoIy"] * p["omega"] ** 2)
    assert sp.simplify(red["factor"] - factor) == 0
    assert sp.simplify(red["determinant"] - factor * red["relation"]) == 0
    # the pole of K_y is the zero of that factor
    assert sp.simplify(factor.subs(p["omega"] ** 2, red["pole"])) == 0


@pytest.mark.parametrize("twist", [False, True])
def test_plate_k0_determinant_factors_into_x_rotation_and_w_psi_y(twist):
    p = derivations.plate_symbols()
    c = derivations.plate_cut_ons(twist)
    D = p["Dxy"] if twist else 0
    x_rot = p["rhoI"] * p["omega"] ** 2 - p["S"] - D * p["ky"] ** 2
    assert sp.simplify(c["determinant"] - x_rot * c["w_psi_y"]) == 0
    assert sp.simplify(c["x_rotation"] - (p["S"] + D * p["ky"] ** 2) / p["rhoI"]) == 0
    for root in c["quadratic"]:
        assert sp.simplify(c["w_psi_y"].subs(p["omega"], sp.sqrt(root))) == 0


def test_twist_cubic_is_the_plate_at_zero_twist():
    p = derivations.plate_symbols()
    tw = derivations.plate_twist_dispersion()
    c3, c2, c1, c0 = tw["coefficients"]
    assert sp.simplify(c3 + p["B"] * p["Dxy"] * (p["S"] + p["N"])) == 0
    at_zero = tw["determinant"].subs(p["Dxy"], 0).subs(tw["q"], p["k"] ** 2)
    assert sp.simplify(at_zero - derivations.plate_reduction()["determinant"]) == 0


def test_package_plate_coefficients_are_the_derived_relation():
    """belt.dispersion_coefficients(form="plate") against the sympy relation, at lossy values (complex moduli)."""
    p = derivations.plate_symbols()
    b = replace(TABLE_1, tension_loss_factor=0.05)
    m, ks, w = 4, 3e4, 2 * np.pi * np.array([150.0, 900.0, 2300.0, 6000.0])
    B, s, N = (complex(v) for v in belt._moduli(b))
    By, sy, Ny = (complex(v) for v in cross_moduli(b))
    rel = sp.Poly(derivations.plate_reduction()["relation"], p["k"])
    values = {p["B"]: B, p["S"]: 1 / s, p["N"]: N, p["mu"]: b.mass_per_area, p["rhoI"]: b.rotary_inertia,
              p["By"]: By, p["Sy"]: 1 / sy, p["Ny"]: Ny, p["rhoIy"]: b.rotary_inertia_y,
              p["ky"]: m * np.pi / b.width, p["K"]: 4 * ks / b.width}
    coefficients = [sp.lambdify(p["omega"], rel.coeff_monomial(p["k"] ** n).subs(values), "numpy")(w)
                    for n in (4, 2, 0)]
    a, bb, c = belt.dispersion_coefficients(w, b, m=m, sidewall_stiffness=ks, form="plate")
    for got, want in zip((a, bb, c), coefficients, strict=True):
        assert_allclose(got, np.broadcast_to(want, w.shape), rtol=1e-10)
