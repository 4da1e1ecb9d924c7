"""The belt's cross-section by waveguide finite elements (tyrewave.safe): mesh convergence, the plate strip
under P1's mode shapes (42), the one-dimensional belt, the edges, passivity, locking and bad input."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, belt, crossbelt, safe
from tyrewave.conventions import complex_modulus, outgoing_root

LOSSLESS = TABLE_1.lossless()


def plate_roots(omega, b, m, twist=0.0):
    """The outgoing k_x of the orthotropic Mindlin plate with w ~ cos(k_y y), k_y = m pi / b: the 3x3 system in
    (W, Psi_x, Psi_y) of the plate's equations (module docstring of tyrewave.safe) for a plane wave
    exp(-i k x - i k_y y), its determinant, a polynomial in k^2 of degree 2 (3 with twist), found by
    interpolation at k^2 = 0, 1e4, ... and solved with numpy.roots."""
    ky = m * np.pi / b.width
    eta1, eta2, eta3 = b.bending_loss_factor, b.shear_loss_factor, b.tension_loss_factor
    Bx, By, D = (complex_modulus(x, eta1) for x in (b.bending_stiffness, b.bending_stiffness_y, twist))
    Sx, Sy = (complex_modulus(x, eta2) for x in (b.shear_stiffness, b.shear_stiffness_y))
    Nx, Ny = (complex_modulus(x, eta3) for x in (b.tension, b.tension_y))
    mu, Ix, Iy, w2 = b.mass_per_area, b.rotary_inertia, b.rotary_inertia_y, omega**2

    def system(k):
        return np.array([
            [(Sx + Nx) * k**2 + (Sy + Ny) * ky**2 - w2 * mu, -1j * k * Sx, -1j * ky * Sy],
            [1j * k * Sx, Bx * k**2 + D * ky**2 + Sx - w2 * Ix, D * k * ky],
            [1j * ky * Sy, D * k * ky, By * ky**2 + D * k**2 + Sy - w2 * Iy],
        ])

    degree = 3 if twist > 0 else 2
    lam = np.arange(degree + 1) * 1e4
    coefficients = np.polyfit(lam, [np.linalg.det(system(np.sqrt(q + 0j))) for q in lam], degree)
    return outgoing_root(np.sqrt(np.roots(coefficients) + 0j))


def nearest(k, target):
    """The root of k nearest to each target."""
    k = np.asarray(k)
    return np.array([k[np.argmin(np.abs(k - t))] for t in np.atleast_1d(target)])


@pytest.mark.parametrize("omega", [2 * np.pi * 300.0, 2 * np.pi * np.linspace(10, 3e3, 4), 2 * np.pi * np.ones((2, 3))])
def test_shape_contract(omega):
    k = safe.wavenumbers(omega, TABLE_1, elements=8)
    assert k.shape == np.shape(omega) + (18,)  # 2 (elements + 1) under the default guided edges
    wv = safe.waves(omega, TABLE_1, elements=8)
    assert_allclose(wv.k, k)
    assert wv.y.shape == (9,)
    for f in (wv.w, wv.psi_x, wv.psi_y):
        assert f.shape == np.shape(omega) + (18, 9)


@pytest.mark.parametrize("f", [500.0, 2000.0])
def test_mesh_convergence_is_second_order(f):
    """m = 2 (its roots next to the plate's): the differences between meshes 10, 20, 40, 80, 160 fall as h^2."""
    w = 2 * np.pi * f
    target = plate_roots(w, TABLE_1, 2)
    roots = np.array([nearest(safe.wavenumbers(w, TABLE_1, elements=E), target) for E in (10, 20, 40, 80, 160)])
    diff = np.abs(np.diff(roots, axis=0))
    order = np.log2(diff[1:-1] / diff[2:])  # from 20-40-80 and 40-80-160
    assert np.all((order > 1.8) & (order < 2.3)), order


@pytest.mark.parametrize("m", [0, 1, 2, 4])
@pytest.mark.parametrize("f", [500.0, 2000.0])
def test_default_edges_give_the_plate_strip_with_p1_mode_shapes(m, f):
    """Under guided edges P1's shapes (42) are exact: SAFE converges to the plate with k_y = m pi / b.

    The tolerance is the mesh's own error estimate: for an h^2 method the error of mesh E is about
    |k_E - k_{E/2}| / 3 (Richardson), so it must be below half that difference, and the extrapolated
    (4 k_80 - k_40) / 3 must be ten times closer than k_80 itself."""
    w = 2 * np.pi * f
    exact = plate_roots(w, TABLE_1, m)
    k40, k80 = (nearest(safe.wavenumbers(w, TABLE_1, elements=E), exact) for E in (40, 80))
    if m == 0:  # uniform across the width: the linear elements hold it exactly
        assert_allclose(k40, exact, rtol=1e-10)
        return
    assert np.all(np.abs(k80 - exact) <= 0.5 * np.abs(k80 - k40))
    assert np.all(np.abs((4 * k80 - k40) / 3 - exact) <= 0.1 * np.abs(k80 - exact))


@pytest.mark.parametrize("m", [1, 2, 4])
def test_twist_couples_the_rotations_and_still_gives_the_plate(m):
    """With D_xy > 0 the guided edges keep P1's shapes exact (M_xy vanishes there); three root pairs per m."""
    w, D = 2 * np.pi * 1000.0, 5.0
    exact = plate_roots(w, TABLE_1, m, twist=D)
    assert exact.size == 3
    k40, k80 = (nearest(safe.wavenumbers(w, TABLE_1, elements=E, twist_stiffness=D), exact) for E in (40, 80))
    assert np.all(np.abs(k80 - exact) <= 0.5 * np.abs(k80 - k40))


def test_a_vanishing_twist_tends_to_the_separated_problem():
    """The full pencil (twist) and the separated one (no twist) agree on the common roots as D_xy -> 0."""
    w = 2 * np.pi * np.array([300.0, 2500.0])
    k0 = safe.wavenumbers(w, TABLE_1, elements=12)
    kt = safe.wavenumbers(w, TABLE_1, elements=12, twist_stiffness=1e-6)
    assert kt.shape[-1] == k0.shape[-1] + 11  # the psi_y DOFs inside the guided edges
    for i in range(w.size):
        assert_allclose(nearest(kt[i], k0[i]), k0[i], rtol=1e-5)


@pytest.mark.parametrize("b", [replace(TABLE_1, shear_stiffness_y=np.inf, rotary_inertia_y=0.0), TABLE_1],
                         ids=["rigid-y", "table-1"])
def test_mode_zero_is_the_one_dimensional_belt(b):
    """m = 0 under the guided edges: w uniform, psi_y = 0, and its roots are belt.wavenumbers'."""
    w = 2 * np.pi * np.geomspace(20, 1e4, 9)
    wv = safe.waves(w, b, elements=10)
    k1d = belt.wavenumbers(w, b)
    for i in range(w.size):
        j = [np.argmin(np.abs(wv.k[i] - k)) for k in k1d[i]]
        assert_allclose(wv.k[i, j], k1d[i], rtol=1e-10)
        assert_allclose(wv.psi_y[i, j], 0, atol=1e-8)
        assert_allclose(wv.w[i, j], wv.w[i, j][:, :1] * np.ones(11), rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize("edges", ["guided", "free", "pinned", ("clamped", 3e5), (1e6, lambda w: 1e6 + 0 * w)])
def test_damped_roots_decay_and_lossless_roots_pair(edges):
    w = 2 * np.pi * np.geomspace(10, 1e4, 25)
    k = safe.wavenumbers(w, TABLE_1, elements=12, edges=edges)
    assert np.all(k.imag < 0)
    k = safe.wavenumbers(w, LOSSLESS, elements=12, edges=edges)
    assert np.all(k.imag <= 0)
    lam = k**2
    scale = np.abs(lam).max(axis=-1, keepdims=True)
    complex_ = np.abs(lam.imag) > 1e-9 * scale  # k neither real nor imaginary
    for i in range(w.size):
        c = lam[i, complex_[i]]
        if c.size:  # each complex k^2 comes with its conjugate
            assert np.max(np.abs(nearest(c, np.conj(c)) - np.conj(c))) < 1e-9 * scale[i, 0]


def test_pinned_guided_and_clamped_edges_hold_in_the_shapes():
    wv = safe.waves(2 * np.pi * 800.0, TABLE_1, elements=16, edges=("pinned", "clamped"))
    assert_allclose(wv.w[:, [0, -1]], 0, atol=1e-12)
    assert_allclose(wv.psi_y[:, -1], 0, atol=1e-12)
    assert np.max(np.abs(wv.psi_y[:, 0])) > 1e-3
    wv = safe.waves(2 * np.pi * 800.0, TABLE_1, elements=16)
    assert_allclose(wv.psi_y[:, [0, -1]], 0, atol=1e-12)


def _edge_forces(wv, b, j, E):
    """The y-shear force plus tension Q_y + N_y w_y, and the moment B_y psi_y,y, in the edge elements."""
    h = b.width / E
    By = complex_modulus(b.bending_stiffness_y, b.bending_loss_factor)
    Sy = complex_modulus(b.shear_stiffness_y, b.shear_loss_factor)
    W, Py = wv.w[j], wv.psi_y[j]
    wy = np.diff(W) / h
    force = Sy * (wy - (Py[1:] + Py[:-1]) / 2) + b.tension_y * wy
    return force, By * np.diff(Py) / h


@pytest.mark.parametrize("edges", ["free", "spring"])
def test_natural_edge_conditions_converge(edges):
    """Free: Q_y + N_y w_y = 0 and M_y = 0 at y = +-b/2; spring: Q_y + N_y w_y = -+K_s w. They hold weakly,
    in the edge element to O(h): the residual halves as the mesh doubles (the shear boundary layer,
    sqrt(B_y / S_y) = 3.6 mm, is one element of 40)."""
    ks = 1e6
    w = 2 * np.pi * 1000.0
    e = "free" if edges == "free" else ks
    ref = safe.wavenumbers(w, TABLE_1, elements=160, edges=e)[0]  # the slowest travelling wave
    res = []
    for E in (20, 40, 80, 160):
        wv = safe.waves(w, TABLE_1, elements=E, edges=e)
        j = np.argmin(np.abs(wv.k - ref))
        force, moment = _edge_forces(wv, TABLE_1, j, E)
        spring = 0.0 if edges == "free" else ks * wv.w[j, [0, -1]]
        scale = np.max(np.abs(force)) if edges == "free" else np.abs(spring)
        r_force = np.abs(np.array([-force[0], force[-1]]) + spring) / scale
        r_moment = np.abs(moment[[0, -1]]) / np.max(np.abs(moment))
        res.append(np.concatenate([r_force, r_moment]))
    res = np.array(res)
    assert np.all(res[1:] < 0.65 * res[:-1])
    assert np.all(res[-1] < 0.25)


def test_a_stiff_spring_tends_to_the_pinned_edge():
    w = 2 * np.pi * 700.0
    pinned = safe.wavenumbers(w, TABLE_1, elements=12, edges="pinned")
    gaps = [np.max(np.abs(nearest(safe.wavenumbers(w, TABLE_1, elements=12, edges=ks), pinned) - pinned)
                   / np.abs(pinned)) for ks in (1e9, 1e11, 1e13)]
    assert gaps[1] < 0.02 * gaps[0] and gaps[2] < 0.02 * gaps[1] and gaps[2] < 1e-6


@pytest.mark.parametrize("shear", [1e13, np.inf])
def test_the_thin_belt_does_not_lock(shear):
    """Rigid (or nearly rigid, S h^2 / B ~ 1e8) in shear: SAFE tends to the Kirchhoff plate with rotary inertia,
    B_x k^4 + B_y k_y^4 + N_x k^2 + N_y k_y^2 = omega^2 (mu + rho I_x k^2 + rho I_y k_y^2); a locking element
    would stiffen the m > 0 roots by orders of magnitude."""
    b = replace(LOSSLESS, shear_stiffness=shear, shear_stiffness_y=shear)
    w = 2 * np.pi * 1500.0
    for m in (1, 2, 3):
        ky = m * np.pi / b.width
        inertia = b.mass_per_area + b.rotary_inertia_y * ky**2
        quad = [b.bending_stiffness, b.tension - w**2 * b.rotary_inertia,
                b.bending_stiffness_y * ky**4 + b.tension_y * ky**2 - w**2 * inertia]
        exact = outgoing_root(np.sqrt(np.roots(quad) + 0j))
        k40, k80 = (nearest(safe.wavenumbers(w, b, elements=E), exact) for E in (40, 80))
        assert np.all(np.abs(k80 - exact) <= 0.5 * np.abs(k80 - k40) + 1e-7 * np.abs(exact))
        assert np.all(np.abs(k80 - exact) < 1e-2 * np.abs(exact))


def test_cut_ons_are_the_plate_strip_at_k_zero():
    """At k = 0 the plate's determinant factors: the x-rotation S_x = omega^2 rho I_x, and per m the quadratic
    ((S_y + N_y) k_y^2 - omega^2 mu)(B_y k_y^2 + S_y - omega^2 rho I_y) = k_y^2 S_y^2 (flexural, y-rotation)."""
    b = TABLE_1
    c = safe.cut_on_frequencies(b, elements=80, f_max=3000.0)
    assert np.all(np.diff(c.frequency) >= 0) and c.frequency[0] == pytest.approx(0.0, abs=1e-3)
    assert c.kind[0] == "flexural"
    x_rot = np.sqrt(b.shear_stiffness / b.rotary_inertia) / (2 * np.pi)
    assert_allclose(c.frequency[c.kind == "x-rotation"], x_rot, rtol=1e-10)
    assert np.sum(c.kind == "x-rotation") == 81
    Sy, Ny, By, mu, Iy = b.shear_stiffness_y, b.tension_y, b.bending_stiffness_y, b.mass_per_area, b.rotary_inertia_y
    for m in (1, 2, 3, 4):
        ky = m * np.pi / b.width
        quad = [mu * Iy, -(mu * (By * ky**2 + Sy) + Iy * (Sy + Ny) * ky**2), (Sy + Ny) * ky**2 * (By * ky**2 + Sy)
                - ky**2 * Sy**2]
        f_flex, f_rot = np.sqrt(np.sort(np.roots(quad).real)) / (2 * np.pi)
        flex = c.frequency[c.kind == "flexural"]
        assert flex[np.argmin(np.abs(flex - f_flex))] == pytest.approx(f_flex, rel=2e-3)
        rot = c.frequency[c.kind == "y-rotation"]
        assert rot[np.argmin(np.abs(rot - f_rot))] == pytest.approx(f_rot, rel=2e-3)
        # the shape of the flexural cut-on is P1's (42)
        j = np.argmin(np.abs(c.frequency - f_flex))
        shape = np.cos(ky * c.y) if m % 2 == 0 else np.sin(ky * c.y)
        assert abs(c.w[j] @ shape) / (np.linalg.norm(c.w[j]) * np.linalg.norm(shape)) > 1 - 1e-6


def test_a_callable_spring_is_evaluated_at_each_frequency():
    """A callable K_s(omega) gives what the constant K_s gives at each frequency, and the cut-ons of a constant
    callable are those of the number."""
    w = 2 * np.pi * np.array([200.0, 900.0])

    def ks(om):
        return 1e6 * (1 + om / 1e4)

    k = safe.wavenumbers(w, TABLE_1, elements=8, edges=ks)
    for i in range(w.size):
        assert_allclose(k[i], safe.wavenumbers(w[i], TABLE_1, elements=8, edges=float(ks(w[i]))), rtol=1e-10)
    number = safe.cut_on_frequencies(TABLE_1, elements=6, edges=2e6, f_max=1500.0)
    callable_ = safe.cut_on_frequencies(TABLE_1, elements=6, edges=lambda om: 2e6 + 0 * om, f_max=1500.0)
    assert_allclose(callable_.frequency, number.frequency[number.frequency >= 1.0], rtol=1e-7)


@pytest.mark.parametrize("kwargs, name", [
    ({"elements": 1}, "elements"), ({"elements": 2.5}, "elements"), ({"elements": True}, "elements"),
    ({"edges": ("guided", "sliding")}, "edges"), ({"edges": ("free",)}, "edges"), ({"edges": (1e5, -1e5j)}, "sidewall"),
    ({"twist_stiffness": -1.0}, "twist_stiffness"), ({"twist_stiffness": np.nan}, "twist_stiffness"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        safe.wavenumbers(1000.0, TABLE_1, **kwargs)
    with pytest.raises(ValueError, match=name):
        safe.cut_on_frequencies(TABLE_1, **kwargs)


def test_bad_frequencies():
    with pytest.raises(ValueError, match="omega"):
        safe.wavenumbers(-1.0, TABLE_1)
    with pytest.raises(ValueError, match="f_max"):
        safe.cut_on_frequencies(TABLE_1, f_max=0.0)


@settings(max_examples=25, deadline=None)
@given(
    tension=st.floats(0.0, 1e5), shear=st.floats(1e4, 1e7), bending_y=st.floats(0.5, 50.0),
    tension_y=st.floats(0.0, 5e4), loss=st.floats(0.01, 0.3), f=st.floats(1.0, 1e4),
    edges=st.sampled_from(["guided", "free", "pinned", 1e6]),
)
def test_property_passive_and_mode_zero(tension, shear, bending_y, tension_y, loss, f, edges):
    """Over physical belts: every damped root decays (Im k < 0); under guided edges m = 0 is the 1-D belt."""
    b = replace(TABLE_1, tension=tension, shear_stiffness=shear, shear_stiffness_y=shear, bending_stiffness_y=bending_y,
                tension_y=tension_y, bending_loss_factor=loss, shear_loss_factor=loss)
    k = safe.wavenumbers(2 * np.pi * f, b, elements=6, edges=edges)
    assert np.all(np.isfinite(k)) and np.all(k.imag < 0)
    if edges == "guided":
        k1d = belt.wavenumbers(2 * np.pi * f, b)
        assert_allclose(nearest(k, k1d), k1d, rtol=1e-8)


@pytest.mark.parametrize("twist", [0.0, 5.0])
@pytest.mark.parametrize("m", [1, 2, 4])
def test_safe_converges_to_the_package_plate_strip(m, twist):
    """Under the default (guided) edges P1's mode shapes are exact: every root of the package's plate strip
    (crossbelt.plate_wavenumbers, form="plate") is a SAFE root, to second-order mesh accuracy."""
    from tyrewave import crossbelt

    w = 2 * np.pi * np.array([500.0, 2000.0])
    plate = crossbelt.plate_wavenumbers(w, TABLE_1, m=m, twist_stiffness=twist)
    errors = []
    for n in (40, 80):
        roots = safe.wavenumbers(w, TABLE_1, elements=n, twist_stiffness=twist)
        errors.append(np.array([[np.min(np.abs(roots[i] - k)) / abs(k) for k in plate[i] if np.isfinite(k)]
                                for i in range(w.size)]))
    assert np.all(errors[1] < 2e-2)
    assert np.all(errors[1] < errors[0] / 3)  # order 2: halving the element halves the error twice


# -- the forced response: the residue sum over the outgoing roots ------------------------------------------------

def _biorthogonality(b, edges, twist, E=10, f=900.0):
    """``l_j^T Q z_k`` over every pair of roots, with ``l_j = (W_j, k_j^2 V_j, Psi_y,j)`` built from the right
    eigenvector ``z_j = (W_j, R_j, Psi_y,j)`` as the module docstring derives it (``psi_x = -i k V``,
    ``R = S_x (W - V)``)."""
    wv = safe.waves(2 * np.pi * f, b, elements=E, edges=edges, twist_stiffness=twist)
    _, M, _, G, Mr = safe.mesh(b, elements=E)
    Bx = complex_modulus(b.bending_stiffness, b.bending_loss_factor)
    Sx = complex_modulus(b.shear_stiffness, b.shear_loss_factor)
    Nx = complex_modulus(b.tension, b.tension_loss_factor)
    D = complex_modulus(twist, b.bending_loss_factor)
    W, Py, k = wv.w.T, wv.psi_y.T, wv.k
    V = wv.psi_x.T / (-1j * k)
    R = Sx * (W - V)
    lam = k**2
    return (Nx * W.T @ M @ W + W.T @ M @ R + lam[:, None] * Bx * V.T @ M @ V
            + D * Py.T @ (G.T @ V + Mr @ Py))


@pytest.mark.parametrize("edges, twist", [("guided", 0.0), ("free", 0.0), (("pinned", 2e6), 0.0), ("free", 5.0),
                                          ("guided", 5.0)])
def test_left_eigenvectors_follow_from_the_right_ones(edges, twist):
    """The pencil is diag(1, 1/lambda, 1) times a symmetric one: l_j = (W_j, lambda_j V_j, Psi_y,j) is the left
    eigenvector, so ``l_j^T Q z_k = 0`` for every pair of distinct roots (biorthogonality) and the diagonal,
    the normalisation d_j of the residue sum, is not."""
    d = _biorthogonality(TABLE_1, edges, twist)
    diag = np.abs(np.diag(d))
    off = np.abs(d - np.diag(np.diag(d))) / np.sqrt(np.outer(diag, diag))
    assert np.all(diag > 0)
    assert off.max() < 1e-8


@pytest.mark.parametrize("omega", [2 * np.pi * 300.0, 2 * np.pi * np.linspace(10, 3e3, 4), 2 * np.pi * np.ones((2, 3))])
def test_forced_response_shape_contract(omega):
    assert np.shape(safe.point_mobility(omega, TABLE_1, elements=8)) == np.shape(omega)
    assert np.shape(safe.line_mobility(omega, TABLE_1, 0.1, elements=8)) == np.shape(omega)
    y = np.linspace(-TABLE_1.width / 2, TABLE_1.width / 2, 5)
    assert safe.point_mobility(2 * np.pi * 500.0, TABLE_1, y=y, elements=8).shape == y.shape
    x = np.array([[0.0], [0.1]])
    assert safe.line_mobility(2 * np.pi * np.array([100.0, 900.0, 2e3]), TABLE_1, x, elements=8).shape == (2, 3)


@pytest.mark.parametrize("b", [TABLE_1, replace(TABLE_1, shear_stiffness=np.inf, shear_stiffness_y=np.inf,
                                                rotary_inertia_y=0.0)], ids=["table-1", "rigid-shear"])
def test_line_force_under_guided_edges_is_the_one_dimensional_belt(b):
    """A uniform line force loads only m = 0 (uniform w, held exactly by linear elements): P1 (34), the belt's
    input and transfer mobility (form="eliminated", the plate at m = 0), at every y, to round-off."""
    w = 2 * np.pi * np.geomspace(20, 1e4, 12)
    assert_allclose(safe.line_mobility(w, b, elements=10), belt.input_mobility(w, b), rtol=1e-9)
    for x, y in ((0.05, 0.0), (0.4, 0.07), (1.5, -b.width / 2)):
        assert_allclose(safe.line_mobility(w, b, x, y=y, elements=10), belt.transfer_mobility(w, b, x), rtol=1e-9)


@pytest.mark.parametrize("x", [0.02, 0.1])
def test_point_force_is_the_plate_strips_modal_sum(x):
    """Under guided edges P1's modal sum (47)-(49) with the plate strip's modes (crossbelt.point_mobility,
    form="plate", 80 modes: at x != 0 the terms fall off as exp(-k_y x)) is the SAFE point mobility on the
    midline, to the mesh's accuracy: its error at 80 elements is below half the 40-to-80 difference (an h^2
    method's error is a third of it) and falls at order 2."""
    w = 2 * np.pi * np.geomspace(30, 3e3, 9)
    ref = crossbelt.point_mobility(w, TABLE_1, x, form="plate", m_max=80)
    Y40, Y80 = (safe.point_mobility(w, TABLE_1, x, elements=E) for E in (40, 80))
    assert np.all(np.abs(Y80 - ref) <= 0.5 * np.abs(Y80 - Y40) + 1e-9 * np.abs(ref))
    assert np.all(np.abs(Y80 - ref) <= np.abs(Y40 - ref) / 2.5 + 1e-9 * np.abs(ref))  # 4 asymptotically
    assert np.all(np.abs(Y80 - ref) < 2e-2 * np.abs(ref).max())


@pytest.mark.parametrize("m", [0, 2, 4])
def test_modal_mobility_under_guided_edges_is_the_plate_strips(m):
    """Under guided edges P1's shapes (42) are the strip's own, and SAFE's modal mobility (the load of shape psi_m,
    the response projected on it) is P1 (47)-(49) with the plate strip's roots, crossbelt.modal_mobility
    (form="plate"), to the mesh's accuracy: its error at 80 elements is below half the 40-to-80 difference and
    falls at order 2 (m = 0 is held exactly by the linear elements). At the input, x = 0, as in P1 Figure 11."""
    w = 2 * np.pi * np.geomspace(30, 3e3, 9)
    ref = crossbelt.modal_mobility(w, TABLE_1, m=m, form="plate")
    Y40, Y80 = (safe.modal_mobility(w, TABLE_1, m=m, elements=E) for E in (40, 80))
    assert np.all(np.abs(Y80 - ref) <= 0.5 * np.abs(Y80 - Y40) + 1e-9 * np.abs(ref))
    assert np.all(np.abs(Y80 - ref) <= np.abs(Y40 - ref) / 2.5 + 1e-9 * np.abs(ref))  # 4 asymptotically
    assert np.all(np.abs(Y80 - ref) < 2e-2 * np.abs(ref).max())


def test_modal_mobility_of_mode_zero_is_the_one_dimensional_belt():
    """m = 0 under guided edges: a uniform line load, the width-average response, P1 (34) to round-off."""
    w = 2 * np.pi * np.geomspace(20, 1e4, 12)
    assert_allclose(safe.modal_mobility(w, TABLE_1, m=0, elements=10), belt.input_mobility(w, TABLE_1), rtol=1e-9)
    assert_allclose(safe.modal_mobility(w, TABLE_1, 0.3, m=0, elements=10), belt.transfer_mobility(w, TABLE_1, 0.3),
                    rtol=1e-9)


@settings(max_examples=20, deadline=None)
@given(f=st.floats(5.0, 1e4), m=st.sampled_from([0, 2, 4, 6]), loss=st.floats(0.01, 0.3),
       twist=st.sampled_from([0.0, 3.0]), edges=st.sampled_from(["guided", "free", "pinned", 1e6, ("clamped", "free")]))
def test_modal_input_mobility_is_passive(f, m, loss, twist, edges):
    """With damping power flows in under the load of shape psi_m: Re (b w_dot_m(0) / F_0) >= 0 under any edges."""
    b = replace(TABLE_1, bending_loss_factor=loss, shear_loss_factor=loss, tension_loss_factor=loss)
    Y = safe.modal_mobility(2 * np.pi * f, b, m=m, elements=8, edges=edges, twist_stiffness=twist)
    assert Y.real >= 0


def test_modal_mobility_shape_contract():
    w = 2 * np.pi * np.array([100.0, 900.0, 2e3])
    assert safe.modal_mobility(w, TABLE_1, m=2, elements=8).shape == (3,)
    assert safe.modal_mobility(w, TABLE_1, np.array([[0.0], [0.1]]), m=2, elements=8).shape == (2, 3)


@pytest.mark.parametrize("edges, twist", [("guided", 0.0), ("free", 0.0), ((3e5, "clamped"), 0.0), ("free", 5.0),
                                          (1e6, 2.0)])
def test_reciprocity(edges, twist):
    """Force at (0, y0), response at (x, y) equals force at (0, y), response at (x, y0)."""
    w = 2 * np.pi * np.array([150.0, 1200.0, 4000.0])
    a = safe.point_mobility(w, TABLE_1, 0.07, y=0.061, y0=-0.023, elements=12, edges=edges, twist_stiffness=twist)
    b = safe.point_mobility(w, TABLE_1, 0.07, y=-0.023, y0=0.061, elements=12, edges=edges, twist_stiffness=twist)
    assert_allclose(a, b, rtol=1e-9)
    assert np.all(np.abs(a) > 0)


@settings(max_examples=20, deadline=None)
@given(f=st.floats(5.0, 1e4), y0=st.floats(-0.08, 0.08), loss=st.floats(0.01, 0.3), twist=st.sampled_from([0.0, 3.0]),
       edges=st.sampled_from(["guided", "free", "pinned", 1e6, ("clamped", "free")]))
def test_input_mobility_is_passive(f, y0, loss, twist, edges):
    """With damping power flows in at the drive point: Re Y >= 0, for a point and for a line force."""
    b = replace(TABLE_1, bending_loss_factor=loss, shear_loss_factor=loss, tension_loss_factor=loss)
    w = 2 * np.pi * f
    Y = safe.point_mobility(w, b, y=y0, y0=y0, elements=8, edges=edges, twist_stiffness=twist)
    assert Y.real >= 0
    # a line force's power, int Re(w_dot) f dy, is the width average of Re Y_line
    y = np.linspace(-b.width / 2, b.width / 2, 9)
    Yl = safe.line_mobility(w, b, y=y, elements=8, edges=edges, twist_stiffness=twist)
    assert np.trapezoid(Yl.real, y) >= 0


def test_the_sum_converges_with_elements():
    """The belt held by sidewall springs: a line force now loads every even cross-section mode. The input
    mobility's differences between meshes 20, 40, 80, 160 fall at order 2; so does the point transfer
    mobility (x = 0.05 m) to a force on the edge. (Near 4 kHz the mesh is pre-asymptotic below 160 elements.)"""
    w = 2 * np.pi * np.array([300.0, 1500.0])
    meshes = (20, 40, 80, 160)
    line = np.array([safe.line_mobility(w, TABLE_1, edges=2e6, elements=E) for E in meshes])
    point = np.array([safe.point_mobility(w, TABLE_1, 0.05, y0=TABLE_1.width / 2, edges=2e6, elements=E)
                      for E in meshes])
    for Y in (line, point):
        diff = np.abs(np.diff(Y, axis=0))
        order = np.log2(diff[:-1] / diff[1:])
        assert np.all((order > 1.7) & (order < 2.6)), order


def test_the_drive_point_of_the_mindlin_strip_grows_logarithmically():
    """A point force on a plate with shear flexibility: mode m's term falls as i omega / (m pi sqrt(S'_x S'_y)),
    S'_x = S_x + N_x, S'_y = S_y + N_y (the x-belt on the foundation K_y -> S'_y k_y^2), so doubling the modes
    (P1's sum, crossbelt form="plate") or halving the element (SAFE) adds i omega ln 2 / (2 pi sqrt(S'_x S'_y)):
    the drive-point mobility grows as the log of the mesh. A belt rigid in shear (Kirchhoff) converges there."""
    b = TABLE_1
    w = 2 * np.pi * 1000.0
    Sx = complex_modulus(b.shear_stiffness, b.shear_loss_factor) + b.tension
    Sy = complex_modulus(b.shear_stiffness_y, b.shear_loss_factor) + b.tension_y
    step = 1j * w * np.log(2) / (2 * np.pi * np.sqrt(Sx * Sy))
    sums = np.array([crossbelt.point_mobility(w, b, form="plate", m_max=M, tail=False) for M in (40, 80, 160)])
    d = np.diff(sums)
    assert_allclose(d, step, rtol=2e-2)
    assert abs(d[1] - step) < 0.1 * abs(d[0] - step)  # the terms tend to their asymptote as 1 / m^2
    Y = np.array([safe.point_mobility(w, b, elements=E) for E in (80, 160, 320)])
    assert_allclose(np.diff(Y), step, rtol=0.06)
    assert abs(Y[2] - Y[1] - step) < 0.5 * abs(Y[1] - Y[0] - step)
    kirchhoff = replace(b, shear_stiffness=np.inf, shear_stiffness_y=np.inf, rotary_inertia_y=0.0)
    Yk = np.array([safe.point_mobility(w, kirchhoff, elements=E) for E in (10, 20, 40, 80)])
    dk = np.abs(np.diff(Yk))
    assert np.all(dk[1:] < 0.5 * dk[:-1])


def test_a_stiff_edge_spring_tends_to_the_pinned_edge_in_the_response():
    w = 2 * np.pi * np.array([200.0, 1100.0])
    pinned = safe.line_mobility(w, TABLE_1, 0.05, y=0.03, edges="pinned", elements=12)
    gaps = [np.max(np.abs(safe.line_mobility(w, TABLE_1, 0.05, y=0.03, edges=ks, elements=12) / pinned - 1))
            for ks in (1e9, 1e11, 1e13)]
    assert gaps[1] < 0.02 * gaps[0] and gaps[2] < 0.02 * gaps[1] and gaps[2] < 1e-6


@pytest.mark.parametrize("call, name", [
    (lambda: safe.point_mobility(0.0, TABLE_1), "omega"),
    (lambda: safe.line_mobility(-1.0, TABLE_1), "omega"),
    (lambda: safe.point_mobility(100.0, TABLE_1, y=0.2), "y"),
    (lambda: safe.point_mobility(100.0, TABLE_1, y0=-0.09), "y0"),
    (lambda: safe.point_mobility(100.0, TABLE_1, y0=[0.0, 0.01]), "y0"),
    (lambda: safe.point_mobility(100.0, TABLE_1, np.nan), "x"),
    (lambda: safe.line_mobility(100.0, TABLE_1, elements=1), "elements"),
    (lambda: safe.line_mobility(100.0, TABLE_1, edges="sliding"), "edges"),
    (lambda: safe.point_mobility(100.0, TABLE_1, twist_stiffness=-1.0), "twist_stiffness"),
    (lambda: safe.modal_mobility(100.0, TABLE_1, m=-1), "m"),
    (lambda: safe.modal_mobility(0.0, TABLE_1, m=2), "omega"),
    (lambda: safe.modal_mobility(100.0, TABLE_1, np.inf, m=2), "x"),
    (lambda: safe.modal_mobility(100.0, TABLE_1, m=2, elements=1), "elements"),
])
def test_forced_response_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_mode_overlap_is_one_for_p1s_shape_and_zero_for_another():
    from tyrewave.crossbelt import mode_shape

    y = np.linspace(-TABLE_1.width / 2, TABLE_1.width / 2, 81)
    shapes = np.stack([mode_shape(y, TABLE_1, m=2) * (3 - 2j), mode_shape(y, TABLE_1, m=4), np.zeros_like(y)])
    o = safe.mode_overlap(y, shapes, TABLE_1, m=2)
    assert o[0] == pytest.approx(1.0, abs=1e-12)  # any complex multiple of the shape
    assert o[1] < 1e-3  # orthogonal cosines (trapezoidal rule)
    assert o[2] == 0.0


@pytest.mark.parametrize("m", [0, 1, 2, 4])
def test_guided_safe_waves_have_p1s_shapes_and_the_plate_strips_roots(m):
    """Under guided edges P1's shapes (42) are exact: the picked pair has overlap 1 with mode m, and its roots are
    the plate strip's (form="plate") to the mesh's accuracy (exactly for the uniform m = 0)."""
    w = 2 * np.pi * np.array([300.0, 1500.0, 3000.0])
    wv = safe.waves(w, TABLE_1, elements=40)
    index, overlap = safe.mode_index(wv, TABLE_1, m=m)
    assert np.all(overlap > 1 - 1e-9)
    k = safe.mode_wavenumbers(wv, TABLE_1, m=m)
    assert_allclose(k, belt.wavenumbers(w, TABLE_1, m=m, form="plate"), rtol=1e-8 if m == 0 else 1e-2)
    lam = k**2
    assert np.all(lam[:, 0].real >= lam[:, 1].real)  # root 1 the larger Re k^2, as belt.wavenumbers


def test_sidewall_springs_change_the_shapes_and_keep_the_waves_passive():
    """Held by the static sidewall spring with the rotation free, the shapes leave P1's (overlap < 1) and every
    wave still decays (Im k <= 0: the spring is passive, Im K_s >= 0)."""
    Ks = safe.static_sidewall_spring()
    assert Ks.real > 0 and Ks.imag >= 0
    wv = safe.waves(2 * np.pi * 1000.0, TABLE_1, elements=40, edges=Ks)
    assert np.all(wv.k.imag <= 1e-9)
    for m in (0, 2, 4):
        assert safe.mode_index(wv, TABLE_1, m=m)[1][0] < 0.99


def test_cut_on_orders_give_the_plate_strips_flexural_cut_ons_under_guided_edges():
    from tyrewave import crossbelt

    c = safe.cut_on_frequencies(TABLE_1, elements=40, f_max=1000.0)
    orders = safe.cut_on_orders(c, TABLE_1)
    for m in (1, 2, 3, 4):
        (f,) = c.frequency[(orders == m) & (c.kind == "flexural")]
        assert f == pytest.approx(crossbelt.cut_on_frequency(TABLE_1, m=m, form="plate"), rel=1e-2)
