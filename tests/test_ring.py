"""The belt closed on its circumference: modes = images, limits, curvature, the free hub, passivity."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import tyrewave as tw
from tyrewave import belt as tb
from tyrewave import coupled, ring
from tyrewave import sidewall as sw
from tyrewave.parameters import BAR, SIDEWALL_TABLE_1

B, S = tw.TABLE_1, SIDEWALL_TABLE_1
L = 2 * np.pi * B.radius
F = np.geomspace(10.0, 3000.0, 25)
W = 2 * np.pi * F
X = np.array([0.0, 0.2, 0.7, np.pi * B.radius])

CASES = {
    "bare": dict(),
    "sidewall": dict(sidewall=S),
    "curved": dict(sidewall=S, curvature=True),
    "curved, free hub": dict(sidewall=S, curvature=True, hub_mass=30.0),
    "flat, free hub": dict(sidewall=S, hub_mass=30.0),
    "m = 2": dict(m=2, sidewall=S),
    "m = 4, curved": dict(m=4, sidewall=S, curvature=True),
}


@pytest.mark.parametrize("case", CASES)
def test_the_modal_sum_is_the_image_sum(case):
    """Two summations of one response (Poisson): they agree to the truncation of the modal sum."""
    kw = CASES[case]
    modes = ring.point_mobility(W, B, X, method="modes", **kw)
    images = ring.point_mobility(W, B, X, method="images", **kw)
    scale = np.abs(images[:, :1])
    assert np.max(np.abs(modes - images) / scale) < 1e-4


def test_the_modal_sum_converges_as_the_orders_grow():
    """The tail in closed form leaves an error falling faster than the cube of the number of orders."""
    images = ring.point_mobility(W, B, 0.0, method="images")
    errors = [np.max(np.abs(ring.point_mobility(W, B, 0.0, n_modes=n) - images) / np.abs(images))
              for n in (50, 100, 200)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] / errors[2] > 8.0


def test_image_sum_is_the_sum_over_images():
    """The closed form against the arrivals from 2001 images summed one by one (a damped wave)."""
    k = 20.0 - 0.8j
    x = np.linspace(0.0, L, 7)
    j = np.arange(-1000, 1001)[:, None]
    brute = np.sum(np.exp(-1j * k * np.abs(x[None, :] + j * L)), axis=0)
    assert np.allclose(ring.image_sum(k, x, L), brute, rtol=1e-12, atol=1e-12)
    odd = np.sum(np.sign(x[None, :] + j * L + 1e-300) * np.exp(-1j * k * np.abs(x[None, :] + j * L)), axis=0)
    assert np.allclose(ring.image_sum(k, x[1:-1], L, parity=-1), odd[1:-1], rtol=1e-12, atol=1e-12)


def test_the_ring_is_the_infinite_belt_where_the_modes_overlap():
    """Where the modal overlap M is large, the waves returning round the belt are e^(-pi M) weaker.

    For one wave ``Y_ring / Y_inf - 1 = 2 q / (1 - q)`` with ``|q| = exp(-pi M)``; below the rotational
    cut-on (2.2 kHz) root 2 is a near field that does not go round.
    """
    w = 2 * np.pi * np.geomspace(800.0, 2000.0, 30)
    Y_ring = ring.point_mobility(w, B, 0.0, method="images")
    Y_inf = tb.input_mobility(w, B)
    M = ring.modal_overlap(w, B)
    q = np.exp(-np.pi * M)
    assert np.all(M > 1.0)
    assert np.all(np.abs(Y_ring / Y_inf - 1.0) <= 2.2 * q / (1 - q))


def test_modal_overlap_against_the_complex_natural_frequencies():
    """M = 2 R |Im k_1| against bandwidth over spacing of the bare flat ring's complex modes."""
    Bc, s, N = tw.foundation.belt_moduli(B)
    mu, rhoI = B.mass_per_area, B.rotary_inertia
    n = np.arange(30, 61)
    k = n / B.radius
    # D(k, omega) = 0 is a quadratic in Omega = omega^2 (the numerator of B (a k^4 + b k^2 + c) / (1 + s R))
    c2 = mu * s * rhoI
    c1 = k**2 * rhoI + N * k**2 * s * rhoI + mu * (1 + s * Bc * k**2)
    c0 = Bc * k**4 + N * k**2 * (1 + s * Bc * k**2)
    Om = (c1 - np.sqrt(c1**2 - 4 * c2 * c0)) / (2 * c2)
    om = np.sqrt(Om)
    om = np.where(om.imag < 0, -om, om)  # a decaying mode has Im omega > 0 under exp(+i omega t)
    modal = 2 * om.imag[:-1] / np.diff(om.real)
    waves = ring.modal_overlap(om.real[:-1], B)
    assert np.allclose(modal, waves, rtol=0.05)


def test_natural_frequencies_fit_whole_wavelengths_of_root_1():
    """Flat closure: Re k_1 = n / R at f_n, the lossless belt, bare and on the (k-independent) sidewall."""
    n = np.arange(1, 16)
    f = ring.natural_frequencies(B, 15)[1:]
    k1 = tb.wavenumbers(2 * np.pi * f, B.lossless())[:, 0]
    assert np.allclose(k1.real, n / B.radius, rtol=1e-8)
    b0, s0 = B.lossless(), replace(S, bending_loss_factor=0.0)
    f = ring.natural_frequencies(B, 15, sidewall=S, model="below")[1:]
    k1 = coupled.wavenumbers(2 * np.pi * f, b0, s0, model="below")[:, 0]
    assert np.allclose(k1.real, n / B.radius, rtol=1e-7)


def test_natural_frequencies_rigid_body_modes_and_the_flat_limit():
    flat, curved = ring.natural_frequencies(B, 40), ring.natural_frequencies(B, 40, curvature=True)
    assert flat[0] == 0.0  # the bare straight belt's uniform motion
    assert curved[1] == 0.0  # the bare ring's translation
    c_L = tb.longitudinal_wave_speed()
    assert curved[0] == pytest.approx(c_L / L, rel=1e-9)  # breathing: the hoop wave once round
    ratio = curved[2:] / flat[2:]
    assert np.all(ratio < 1.0)  # curvature lowers every bending order ...
    assert np.all(np.diff(ratio) > 0) and ratio[-1] > 0.99  # ... less and less as n grows


def test_curvature_limits_love_and_levy():
    """E_m -> inf: Love's inextensional ring; an external pressure (N < 0) buckles order n (Levy)."""
    euler = replace(B, shear_stiffness=np.inf, rotary_inertia=0.0).lossless()
    Kt = 2 * 1.0e6 / B.width  # a tangential foundation only: the bare ring's radial orders on it
    n = np.arange(2, 9)
    f = ring.natural_frequencies(euler, 8, curvature=True, membrane_stiffness=1e10,
                                 tangential_stiffness=1.0e6, sidewall=None)
    R, Bx, N, mu = euler.radius, euler.bending_stiffness, euler.tension, euler.mass_per_area
    love = n**2 * (Bx * (n**2 - 1) ** 2 / R**4 + N * (n**2 - 1) / R**2 + Kt / n**2) / (mu * (n**2 + 1))
    assert np.allclose((2 * np.pi * f[2:]) ** 2, love, rtol=1e-4)  # E_m/R^2 is 1e5 times the bending
    for order in (2, 3, 4):
        buckled = replace(euler, tension=0.0)
        Ncr = (order**2 - 1) * Bx / R**2
        Aww, Awv, Avv = ring._curved_matrix(0.0, buckled, order, 0, 0.0, 0.0, 1e14, "plate")
        Aww, Awv, Avv = (a - Ncr * c / R**2 for a, c in zip((Aww, Awv, Avv), (order**2, order, order**2), strict=True))
        assert abs(Aww * Avv - Awv**2) < 1e-8 * abs(Aww * Avv)


def test_order_one_translates_rigidly_on_the_foundations():
    """W = -V is the translation: the curved order 1 has only foundation and mass in it."""
    w = 2 * np.pi * np.array([5.0, 50.0, 500.0])
    Ks = sw.dynamic_stiffness(w, S)
    Kt = 2 * sw.tangential_stiffness(S) / B.width
    Aww, Awv, Avv = ring._curved_matrix(w, B, 1, 0, Ks, Kt, ring.membrane_stiffness(B), "plate")
    K = 2 * Ks / B.width
    assert np.allclose(Aww - 2 * Awv + Avv, K + Kt - 2 * w**2 * B.mass_per_area, rtol=1e-10)


def test_free_hub_low_frequency_limits():
    """Far below the wheel hop the rig moves as one body: |a3/a2| -> 1, a4/a1 -> 1, F_hub = M a."""
    w = 2 * np.pi * np.array([0.2, 0.5])
    a32 = ring.acceleration_ratio(w, B, S)
    a41 = ring.hub_acceleration_ratio(w, B, S)
    assert np.allclose(a32, -1.0, atol=2e-3)  # radial accelerometers: the far side moves inwards
    assert np.allclose(a41, 1.0, atol=2e-3)
    tyre = B.mass_per_area * B.width * L
    m_dyn = sw.dynamic_mass(sw.equilibrium_angle(S), S)  # the sidewalls' radial inertia, through cos^2 theta
    assert ring.rig_mass(B, S) == pytest.approx(30.0 + tyre + m_dyn * L)
    assert np.allclose(ring.hub_force_ratio(w, B, S), 30.0 / ring.rig_mass(B, S), rtol=2e-3)
    held = ring.hub_force_ratio(w, B, S, hub_mass=None)
    assert np.allclose(held, 1.0, atol=2e-3)  # statically the rim takes all the force
    assert np.allclose(ring.hub_force_ratio(w, B, S, hub_mass=np.inf), held)
    assert np.allclose(ring.hub_force_ratio(w, B, S, hub_mass=0.0), 0.0, atol=1e-9)


def test_free_hub_high_frequency_decay_and_wheel_hop():
    f = np.geomspace(5.0, 1000.0, 400)
    a41 = np.abs(ring.hub_acceleration_ratio(2 * np.pi * f, B, S))
    hop = ring.wheel_hop_frequency(B, S)
    assert a41.max() > 3.0
    assert f[np.argmax(a41)] == pytest.approx(hop, rel=0.05)
    assert a41[-1] < 0.02 * a41.max()
    a32 = np.abs(ring.acceleration_ratio(2 * np.pi * f, B, S))
    assert np.exp(np.mean(np.log(a32[f > 500]))) < 0.3


def test_the_flat_free_hub_has_no_rigid_body_mode():
    """The straight belt bent round carries B / R^4 + N / R^2 at n = 1: no rigid-body motion."""
    w = 2 * np.pi * np.array([0.2])
    assert abs(ring.acceleration_ratio(w, B, S, curvature=False)[0] + 1.0) > 0.1


def test_natural_frequency_with_the_free_hub():
    """Order 1 with the hub free: the hub against the belt, above the translation with the hub held."""
    held = ring.natural_frequencies(B, 4, sidewall=S, curvature=True, model="below")
    free = ring.natural_frequencies(B, 4, sidewall=S, curvature=True, model="below", hub_mass=30.0)
    assert free[1] > held[1]
    assert np.allclose(np.delete(free, 1), np.delete(held, 1))


@settings(max_examples=25, deadline=None)
@given(p=st.floats(0.0, 3.0), M=st.floats(1.0, 100.0), eta=st.floats(0.01, 0.3),
       f=st.floats(5.0, 2000.0), curvature=st.booleans())
def test_the_rig_is_passive(p, M, eta, f, curvature):
    """Re Y >= 0 at the pad: the closed belt with the free hub absorbs power at every frequency."""
    b, s = coupled.at_pressure(replace(B, bending_loss_factor=eta, shear_loss_factor=eta),
                               replace(S, bending_loss_factor=eta), p * BAR)
    Y = ring.point_mobility(2 * np.pi * f, b, 0.0, sidewall=s, hub_mass=M, curvature=curvature, method="images")
    assert Y.real >= 0


def test_shapes():
    assert np.shape(ring.point_mobility(100.0, B, 0.1)) == ()
    assert ring.point_mobility(W, B, X).shape == (W.size, X.size)
    assert ring.acceleration_ratio(W[:3], B, S).shape == (3,)
    assert ring.order_receptance(W[:3], B, 5).shape == (3, 6)
    assert ring.natural_frequencies(B, 5).shape == (6,)
    assert ring.point_mobility(100.0, B, L + 0.1) == pytest.approx(ring.point_mobility(100.0, B, 0.1))


def test_cavity_and_tangential_stiffness():
    f = ring.cavity_frequencies(B, S, 3)
    h = sw.height(sw.equilibrium_angle(S), S)
    c = tw.parameters.SPEED_OF_SOUND_AIR
    assert c / (2 * np.pi * B.radius) < f[1] < c / (2 * np.pi * (B.radius - h))
    assert np.allclose(f, np.arange(4) * f[1])
    K0 = sw.tangential_stiffness(replace(S, pressure=0.0))
    assert K0.real == pytest.approx(S.modulus / 3 * S.thickness / S.length)
    assert sw.tangential_stiffness(S).real > K0.real and sw.tangential_stiffness(S).imag >= 0


@pytest.mark.parametrize("call, name", [
    (lambda: ring.natural_frequencies(B, 0), "n_max"),
    (lambda: ring.point_mobility(W, B, 0.0, method="fourier"), "method"),
    (lambda: ring.point_mobility(W, B, 0.0, hub_mass=-1.0), "hub_mass"),
    (lambda: ring.acceleration_ratio(W, B, S, hub_mass=-30.0), "hub_mass"),
    (lambda: ring.point_mobility(W, B, 0.0, n_modes=0), "n_modes"),
    (lambda: ring.point_mobility(W, B, 0.0, model="below"), "sidewall"),
    (lambda: ring.point_mobility(W, B, 0.0, m=2, sidewall=S, hub_mass=30.0), "m = 0"),
    (lambda: ring.point_mobility(W, B, 0.0, sidewall=S, curvature=True, tangential_stiffness=-1.0),
     "tangential_stiffness"),
    (lambda: ring.cavity_frequencies(B, S, speed_of_sound=0.0), "speed_of_sound"),
    (lambda: ring.point_mobility(0.0, B, 0.0), "omega"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_natural_frequencies_do_not_depend_on_n_max():
    """The scan's grid has a fixed step: an order's frequency is the same whatever the highest order asked for."""
    few = ring.natural_frequencies(B, 12, sidewall=S)
    many = ring.natural_frequencies(B, 40, sidewall=S)
    assert np.array_equal(few, many[:13])


def test_rig_response_is_the_four_functions_in_one_pass():
    w = 2 * np.pi * np.geomspace(5.0, 1000.0, 40)
    rig = ring.rig_response(w, B, S, hub_mass=45.0)
    assert np.allclose(rig.attenuation, ring.acceleration_ratio(w, B, S, hub_mass=45.0), rtol=1e-12)
    assert np.allclose(rig.hub_acceleration, ring.hub_acceleration_ratio(w, B, S, hub_mass=45.0), rtol=1e-12)
    assert np.allclose(rig.hub_force, ring.hub_force_ratio(w, B, S, hub_mass=45.0), rtol=1e-12)
    Y = ring.point_mobility(w, B, 0.0, sidewall=S, hub_mass=45.0, curvature=True, method="images")
    assert np.allclose(rig.mobility, Y, rtol=1e-12)
    # Newton on the hub: its force is its mass times its acceleration, -omega^2 M u
    u = rig.hub_acceleration * rig.mobility / (1j * w)
    assert np.allclose(rig.hub_force, -(w**2) * 45.0 * u / B.width, rtol=1e-10)
