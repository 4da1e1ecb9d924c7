"""The sympy derivations against the printed equations and against the code."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, belt, derivations
from tyrewave.conventions import complex_modulus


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
