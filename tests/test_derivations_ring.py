"""The curved ring's order matrix and the free hub, derived from the energy, against their limits and the code."""

from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, coupled, derivations, ring
from tyrewave import sidewall as sw
from tyrewave.conventions import complex_modulus
from tyrewave.parameters import SIDEWALL_TABLE_1

R_ = derivations.ring_symbols()
EULER_BELT = replace(TABLE_1, shear_stiffness=np.inf, rotary_inertia=0.0)
OMEGA = 2 * np.pi * np.array([3.0, 25.0, 90.0, 240.0, 700.0, 2500.0])
ORDERS = np.array([1, 2, 3, 5, 12, 40])
HUB_MASS = 30.0  # kg, P2 section 5


@pytest.fixture(scope="module")
def order():
    return derivations.ring_order_matrix()


@pytest.fixture(scope="module")
def hub():
    return derivations.ring_hub_matrix()


def _zero(expr):
    return sp.simplify(expr) == 0


def test_first_order_terms_vanish_with_the_pressure_that_balances_the_hoop_tension(order):
    """p = N / R: the epsilon^1 density is d(N v / 2) / d theta, zero round the ring; any other p leaves (N - pR) w."""
    w, v, _, _ = derivations._ring_fields()
    th, N, p, R = R_["theta"], R_["N"], R_["p"], R_["R"]
    assert _zero(order["first_order"] - sp.diff(N * v / 2, th))
    general = order["first_order_general"]
    assert _zero(general.coeff(w) - (N - p * R))
    assert sp.integrate(order["first_order"].subs(v, sp.sin(R_["n"] * th)).doit(), (th, 0, 2 * sp.pi)) == 0


def test_order_matrix_from_the_energy_is_that_of_the_euler_lagrange_equations(order):
    assert order["residual"] == (0, 0)  # the shapes cos, sin separate the equations
    assert (order["equations"] - order["matrix"]).applyfunc(sp.simplify) == sp.zeros(2, 2)


def test_order_matrix_is_symmetric_with_the_mass_mu_on_both_displacements(order):
    A = order["matrix"]
    assert _zero(A[0, 1] - A[1, 0])
    assert order["mass"] == R_["mu"] * sp.eye(2)


def test_tension_and_pressure_leave_n_squared_on_both_diagonals(order):
    """The second-order tension and follower pressure: N (w'^2 + v'^2 + 2 w v') / (2 R) per radian."""
    N, n, R = R_["N"], R_["n"], R_["R"]
    expected = N / R**2 * sp.Matrix([[n**2, n], [n, n**2]])
    assert sp.diff(order["matrix"], N).applyfunc(sp.simplify) == expected.applyfunc(lambda e: sp.diff(e, N))


def test_order_one_with_w_equal_minus_v_is_the_rigid_translation(order):
    """No strain, no bending, no geometric stiffness: only the foundations and the mass."""
    K, Kt, mu, w = R_["K"], R_["Kt"], R_["mu"], R_["omega"]
    assert _zero(order["rigid_energy"] - (K + Kt - 2 * w**2 * mu))
    free = order["stiffness"].subs({K: 0, Kt: 0, R_["n"]: 1})
    assert (free * sp.Matrix([1, -1])).applyfunc(sp.simplify) == sp.zeros(2, 1)


@pytest.mark.parametrize("n", [2, 3, 4, 7])
def test_orders_from_two_are_bending_modes_with_no_stiffness_free_shape(order, n):
    """Without foundations the strain-free order 1 has a null vector; from n = 2 the ring's stiffness is definite."""
    free = order["stiffness"].subs({R_["K"]: 0, R_["Kt"]: 0, R_["N"]: 0, R_["n"]: n})
    det = sp.factor(free.det())
    B, Em, R = R_["B"], R_["Em"], R_["R"]
    assert _zero(det - B * Em * n**2 * (n**2 - 1) ** 2 / R**6)  # bending times stretching, > 0 for n >= 2
    assert _zero(order["stiffness"].subs({R_["K"]: 0, R_["Kt"]: 0, R_["N"]: 0, R_["n"]: 1}).det())


def test_inextensional_limit_is_loves_ring(order):
    assert _zero(order["inextensional"] - order["love"])
    # and the lower root of the full matrix tends to it numerically as E_m grows
    values = {R_["B"]: 12.0, R_["R"]: 0.3, R_["N"]: 6e4, R_["K"]: 4e5, R_["Kt"]: 2e5, R_["mu"]: 12.0, R_["n"]: 3}
    love = float(order["love"].subs(values))
    A = order["matrix"].subs(values)
    errors = []
    for Em in (1e6, 1e8, 1e10):
        stiff = np.array(A.subs({R_["Em"]: Em, R_["omega"]: 0}), dtype=float)
        lowest = np.linalg.eigvalsh(stiff).min() / values[R_["mu"]]  # mass mu I
        errors.append(abs(lowest / love - 1))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-3


def test_levy_buckling_under_external_pressure(order):
    """omega = 0, no foundation: Levy's N = -(n^2 - 1) B / R^2 (3 B / R^2 of compression at n = 2)."""
    B, R, n, Em = R_["B"], R_["R"], R_["n"], R_["Em"]
    assert _zero(order["levy"] + (n**2 - 1) * B / R**2)
    assert _zero(order["levy"].subs(n, 2) + 3 * B / R**2)
    finite = order["levy_finite"]
    A0 = order["matrix"].subs({R_["omega"]: 0, R_["K"]: 0, R_["Kt"]: 0})
    assert _zero(A0.det().subs(R_["N"], finite))  # a root of det A_n at finite E_m
    assert _zero(sp.factor(finite.subs(n, 1), deep=True))  # order 1: the rigid translation needs no load to be free
    value = {B: 12.0, R: 0.3, Em: 3.2e6, n: 2}
    assert float(finite.subs(value)) > float(order["levy"].subs(value))  # stretching lowers the buckling load


def test_high_orders_tend_to_the_flat_belt(order):
    B, N, K, mu, w, k = R_["B"], R_["N"], R_["K"], R_["mu"], R_["omega"], R_["k"]
    assert _zero(order["flat"] - (B * k**4 + N * k**2 + K - w**2 * mu))


def test_timoshenko_ring_is_the_euler_ring_with_b_k4_replaced_by_q(order):
    """The rotation psi eliminated: bending and shear see only the tangent's rotation, so B k^4 -> Q(k) exactly."""
    n, R, B = R_["n"], R_["R"], R_["B"]
    Q = derivations.ring_bending_term()
    replaced = order["matrix"].subs(B, Q * R**4 / n**4)
    assert (order["timoshenko"] - replaced).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert _zero(sp.limit(Q.subs(R_["rhoI"], 0), R_["S"], sp.oo) - B * n**4 / R**4)


# ---------------------------------------------------------------------------------- against tyrewave.ring


def _inputs(belt, omega):
    """The numbers the code's ring uses, from their own functions: K, K_t' [N/m^3], E_m, B, N, S, rho I."""
    Ks = coupled.sidewall_stiffness(omega, belt, SIDEWALL_TABLE_1, m=0)
    return {
        "Ks": Ks,
        "K": 2 * Ks / belt.width,  # both sidewalls per area, m = 0 (P1 (9))
        "Kt": 2 * sw.tangential_stiffness(SIDEWALL_TABLE_1) / belt.width,
        "Em": ring.membrane_stiffness(belt),
        "B": complex_modulus(belt.bending_stiffness, belt.bending_loss_factor),
        "N": complex_modulus(belt.tension, belt.tension_loss_factor),
        "S": complex_modulus(belt.shear_stiffness, belt.shear_loss_factor),
        "rhoI": belt.rotary_inertia,
    }


def _numeric(matrix, belt, omega, n, values):
    """A derived matrix at omega (array) and order n, as an array omega.shape + matrix.shape."""
    names = ("R", "N", "Em", "B", "K", "Kt", "KT", "Kh", "mu", "omega", "n", "M", "b", "S", "rhoI")
    args = dict(R=belt.radius, mu=belt.mass_per_area, omega=omega, n=n, M=HUB_MASS, b=belt.width,
                KT=values.get("KT", values["K"]), Kh=values.get("Kh", values["K"]),
                **{k: values[k] for k in ("N", "Em", "B", "K", "Kt", "S", "rhoI")})
    if not np.isfinite(args["S"]):
        args["S"] = 1.0  # the Euler matrix has no S
    out = np.empty(np.shape(omega) + matrix.shape, dtype=complex)
    for (i, j), entry in np.ndenumerate(np.array(matrix.tolist(), dtype=object)):
        f = sp.lambdify([R_[s] for s in names], entry, "numpy")
        out[..., i, j] = f(*(args[s] for s in names))
    return out


@pytest.mark.parametrize("n", ORDERS)
def test_code_curved_matrix_is_the_derived_one_on_an_euler_belt(order, n):
    values = _inputs(EULER_BELT, OMEGA)
    A = _numeric(order["matrix"], EULER_BELT, OMEGA, n, values)
    Aww, Awv, Avv = ring._curved_matrix(OMEGA, EULER_BELT, n, 0, values["Ks"], values["Kt"], values["Em"], "plate")
    assert_allclose(Aww, A[:, 0, 0], rtol=1e-10)
    assert_allclose(Awv, A[:, 0, 1], rtol=1e-10)
    assert_allclose(Avv, A[:, 1, 1], rtol=1e-10)


@pytest.mark.parametrize("n", ORDERS)
def test_code_curved_matrix_is_the_derived_timoshenko_ring_on_table_1(order, n):
    values = _inputs(TABLE_1, OMEGA)
    A = _numeric(order["timoshenko"], TABLE_1, OMEGA, n, values)
    Aww, Awv, Avv = ring._curved_matrix(OMEGA, TABLE_1, n, 0, values["Ks"], values["Kt"], values["Em"], "plate")
    assert_allclose(Aww, A[:, 0, 0], rtol=1e-9)
    assert_allclose(Awv, A[:, 0, 1], rtol=1e-9)
    assert_allclose(Avv, A[:, 1, 1], rtol=1e-9)


def test_held_order_receptance_is_the_inverse_of_the_derived_matrix(order):
    n_max = 30
    values = _inputs(TABLE_1, OMEGA)
    got = ring.order_receptance(OMEGA, TABLE_1, n_max, sidewall=SIDEWALL_TABLE_1, curvature=True)
    for n in range(1, n_max + 1):
        A = _numeric(order["timoshenko"], TABLE_1, OMEGA, n, values)
        assert_allclose(got[:, n], np.linalg.inv(A)[:, 0, 0], rtol=1e-9)


# ---------------------------------------------------------------------------------- the free hub


def test_hub_couples_to_order_one_only(hub):
    cw, cv = hub["coupling"]
    assert [cw.subs(R_["n"], n) for n in (2, 3, 10)] == [0, 0, 0]
    assert [cv.subs(R_["n"], n) for n in (2, 3, 10)] == [0, 0, 0]
    assert (cw.subs(R_["n"], 1), cv.subs(R_["n"], 1)) == (-R_["K"], R_["Kt"])


def test_hub_block_holds_order_one_and_the_hub_mass_per_width(hub):
    H = hub["matrix"]
    assert (H[:2, :2] - hub["order_matrix"]).applyfunc(sp.simplify) == sp.zeros(2, 2)
    R, b, w = R_["R"], R_["b"], R_["omega"]
    assert _zero(sp.diff(H[2, 2], w, 2).subs(w, 0) / -2 - R_["M"] / (sp.pi * R * b))


def test_tyre_and_hub_translating_together_is_a_null_vector_at_zero_frequency(hub):
    """W = -V = u: the rig moves as one body, with no force in the sidewalls; det H carries omega^2."""
    assert hub["null_vector"] == sp.zeros(3, 1)
    det, w = hub["determinant"], R_["omega"]
    assert _zero(det.subs(w, 0))
    reduced = sp.simplify(det / w**2).subs(w, 0)
    positive = {s: 1 for s in (R_["B"], R_["Em"], R_["K"], R_["Kt"], R_["mu"], R_["M"], R_["b"], R_["R"], R_["N"])}
    assert reduced.subs(positive) != 0  # a simple root: one rigid-body mode


def _two_port(belt, omega):
    """The radial sidewalls' transfer and hub-end stiffness per area at k_x = 0 [N/m^3] (P2 (65))."""
    _, K_tr, K_hub = coupled.pad_stiffness(omega, SIDEWALL_TABLE_1, pad_diameter=0.5)  # 2 b_p = 1: per length
    return 2 * K_tr / belt.width, 2 * K_hub / belt.width


def _hub_inverse(hub, omega):
    values = _inputs(TABLE_1, omega)
    # the Timoshenko order 1 in the upper block (B k^4 -> Q, exact: see the test above), the sidewall a two-port
    order = derivations.ring_order_matrix()
    H = hub["two_port"].copy()
    H[:2, :2] = order["timoshenko"].subs(R_["n"], 1)
    K_tr, K_hub = _two_port(TABLE_1, omega)
    return np.linalg.inv(_numeric(H, TABLE_1, omega, 1, {**values, "KT": K_tr, "Kh": K_hub}))


def test_the_two_port_is_the_spring_when_its_three_stiffnesses_are_one(hub):
    """K_T = K_h = K: the sidewall without inertia, the spring (1/2) K (w - w_rim)^2; and so it is at 0 Hz."""
    assert (hub["two_port"].subs({R_["KT"]: R_["K"], R_["Kh"]: R_["K"]}) - hub["matrix"]).applyfunc(
        sp.simplify) == sp.zeros(3, 3)
    K_tr, K_hub = _two_port(TABLE_1, np.array([0.0]))
    K0 = 2 * sw.dynamic_stiffness(0.0, SIDEWALL_TABLE_1) / TABLE_1.width
    assert_allclose([K_tr[0], K_hub[0]], [K0, K0], rtol=1e-12)


def test_order_receptance_with_the_free_hub_is_the_derived_3x3(hub):
    got = ring.order_receptance(OMEGA, TABLE_1, 3, sidewall=SIDEWALL_TABLE_1, curvature=True, hub_mass=HUB_MASS)
    assert_allclose(got[:, 1], _hub_inverse(hub, OMEGA)[:, 0, 0], rtol=1e-9)
    held = ring.order_receptance(OMEGA, TABLE_1, 3, sidewall=SIDEWALL_TABLE_1, curvature=True)
    assert_allclose(got[:, 2:], held[:, 2:], rtol=1e-12)  # the hub moves order 1 only


def test_point_mobility_with_the_free_hub_differs_from_the_held_by_order_one(hub, order):
    L = 2 * np.pi * TABLE_1.radius
    x = np.array([0.0, 0.25 * L, 0.5 * L])
    kw = dict(sidewall=SIDEWALL_TABLE_1, curvature=True, method="images", n_modes=40)
    free = ring.point_mobility(OMEGA, TABLE_1, x, hub_mass=HUB_MASS, **kw)
    held = ring.point_mobility(OMEGA, TABLE_1, x, **kw)
    r_free = _hub_inverse(hub, OMEGA)[:, 0, 0]
    r_held = np.linalg.inv(_numeric(order["timoshenko"], TABLE_1, OMEGA, 1, _inputs(TABLE_1, OMEGA)))[:, 0, 0]
    expected = 1j * OMEGA[:, None] * (2 / L) * (r_free - r_held)[:, None] * np.cos(x / TABLE_1.radius)[None, :]
    assert_allclose(free - held, expected, rtol=1e-8, atol=1e-12 * np.abs(held).max())


def test_hub_force_is_the_hubs_inertia_from_the_derived_3x3(hub):
    """Newton on the hub: F_hub = -omega^2 M u, u = (2 / L) F [H^-1]_31 / b per force F = p b on the belt."""
    h31 = _hub_inverse(hub, OMEGA)[:, 2, 0]
    expected = -(OMEGA**2) * HUB_MASS * h31 / (np.pi * TABLE_1.radius * TABLE_1.width)
    got = ring.hub_force_ratio(OMEGA, TABLE_1, SIDEWALL_TABLE_1, hub_mass=HUB_MASS)
    assert_allclose(got, expected, rtol=1e-9)


def test_far_below_the_wheel_hop_the_hub_takes_its_share_of_a_rigid_body(hub):
    """omega -> 0: tyre and hub accelerate together, F_hub / F -> M / (M + mu 2 pi R b + m_dyn pi R 2).

    The sidewalls' radial inertia m_dyn per length (in their input stiffness K_s(0) - omega^2 m_dyn, the
    transfer and hub-end stiffness being K_s(0)) rides with the belt's edge, seen through cos^2 theta.
    """
    omega = 2 * np.pi * np.array([1e-3, 1e-2])
    h31 = _hub_inverse(hub, omega)[:, 2, 0]
    ratio = -(omega**2) * HUB_MASS * h31 / (np.pi * TABLE_1.radius * TABLE_1.width)
    L = 2 * np.pi * TABLE_1.radius
    rig = HUB_MASS + TABLE_1.mass_per_area * L * TABLE_1.width + sw.dynamic_mass(
        sw.equilibrium_angle(SIDEWALL_TABLE_1), SIDEWALL_TABLE_1) * L
    assert_allclose(ratio, HUB_MASS / rig, rtol=1e-6)


@pytest.mark.parametrize("hub_mass", [None, HUB_MASS])
def test_curved_natural_frequencies_are_roots_of_the_derived_determinant(hub_mass):
    """Lossless, the sidewall taken at k_x = n / R as the code's natural_frequencies documents: det changes sign."""
    b0 = TABLE_1.lossless()
    s0 = replace(SIDEWALL_TABLE_1, bending_loss_factor=0.0, tension_loss_factor=0.0)
    f = ring.natural_frequencies(b0, 6, sidewall=SIDEWALL_TABLE_1, curvature=True, hub_mass=hub_mass)
    order, two_port = derivations.ring_order_matrix()["timoshenko"], derivations.ring_hub_matrix()["two_port"]
    for n in range(1, 7):
        omega = 2 * np.pi * f[n] * np.array([1 - 1e-7, 1 + 1e-7])
        Ks = coupled.sidewall_stiffness(omega, b0, s0, m=0, kx=np.full(2, n / b0.radius))
        values = {**_inputs(b0, omega), "Ks": Ks, "K": 2 * Ks / b0.width,
                  "Kt": 2 * sw.tangential_stiffness(s0) / b0.width, "Em": ring.membrane_stiffness(b0).real}
        if hub_mass is not None and n == 1:
            H = two_port.copy()
            H[:2, :2] = order.subs(R_["n"], 1)
            _, K_tr, K_hub = coupled.pad_stiffness(omega, s0, pad_diameter=0.5)
            values = {**values, "KT": 2 * K_tr / b0.width, "Kh": 2 * K_hub / b0.width}
        else:
            H = order
        det = np.linalg.det(_numeric(H, b0, omega, n, values))
        assert np.all(np.abs(det.imag) <= 1e-9 * np.abs(det.real))
        assert det[0].real * det[1].real < 0, n
