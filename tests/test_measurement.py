"""The virtual wave-speed experiment of P1 section 5."""

from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tyrewave import P1_TEST_TYRE, TABLE_1, belt, measurement, widgets


def test_known_non_dispersive_speed_is_recovered_within_its_uncertainty():
    f = np.linspace(8.0, 6400.0, 800)
    w = 2 * np.pi * f
    c, dx = 120.0, 0.15
    H = np.stack([np.ones_like(w), np.exp(-1j * w * dx / c)], axis=1)  # a synthetic wave exp(-i w x / c)
    for seed in range(5):
        H21, coh = measurement.analyser_estimate(H, averages=20, noise=0.3, seed=seed)
        phi = measurement.phase_delay(H21)
        c_fit, sigma = measurement.fit_phase_slope(f, phi, dx, (200.0, 3000.0), weights=coh)
        assert abs(c_fit - c) < 4 * sigma
        assert sigma < 0.02 * c
    assert_allclose(measurement.phase_speed_from_phase(f, phi, dx)[100:], c, rtol=0.05)


def test_more_averages_shrink_the_uncertainty():
    f = np.linspace(8.0, 6400.0, 800)
    H = np.stack([np.ones_like(f), np.exp(-2j * np.pi * f * 0.15 / 120.0)], axis=1)
    sig = [measurement.fit_phase_slope(f, measurement.phase_delay(measurement.analyser_estimate(
        H, averages=n, noise=0.5, seed=1)[0]), 0.15, (200.0, 3000.0))[1] for n in (4, 64)]
    assert sig[1] < 0.5 * sig[0]


def test_coherence_is_one_without_noise_and_falls_with_it():
    H = np.stack([np.ones(50), 2j * np.ones(50)], axis=1)
    _, clean = measurement.analyser_estimate(H, averages=5, noise=0.0)
    _, noisy = measurement.analyser_estimate(H, averages=50, noise=1.0)
    assert_allclose(clean, 1.0)
    assert np.all(noisy < 0.9)


def test_the_model_speed_comes_back_from_the_models_signals():
    """Infinite belt, line force, little noise: the phase slope is the group speed of root 1."""
    for method in ("radial", "longitudinal"):
        r = measurement.virtual_experiment(TABLE_1, method=method, ring=False, excitation="line", noise=1e-4)
        band = (800.0, 1200.0)
        c, sigma = r.group_speed(band)
        cg = belt.group_speed(2 * np.pi * np.array([800.0, 1000.0, 1200.0]), TABLE_1)[:, 0]
        assert cg.min() * 0.97 < c < cg.max() * 1.03


def test_radial_phase_of_the_infinite_belt_is_root_one_once_root_two_has_died():
    r = measurement.virtual_experiment(TABLE_1, ring=False, noise=0.0, averages=1)
    sel = (r.f > 300) & (r.f < 2000)
    wrapped = np.angle(np.exp(1j * (r.phase[sel] - r.model_phase[sel])))
    assert np.max(np.abs(wrapped)) < 0.1


def test_ring_images_reduce_to_the_infinite_belt_when_damping_is_strong():
    heavy = replace(TABLE_1, bending_loss_factor=0.6, shear_loss_factor=0.6, tension_loss_factor=0.6)
    w = 2 * np.pi * np.array([2000.0, 4000.0])
    assert np.all(measurement.ring_ripple(w, heavy, [0.3]) < 1e-3)


def test_ring_response_is_symmetric_about_the_far_side():
    L = 2 * np.pi * TABLE_1.radius
    w = 2 * np.pi * np.array([150.0, 700.0])
    x = np.array([0.4, L - 0.4])
    Y = measurement.radial_mobility(w, TABLE_1, x, ring=True)
    assert_allclose(Y[:, 0], Y[:, 1], rtol=1e-10)
    b = measurement.rotation_response(w, TABLE_1, x, ring=True)
    assert_allclose(b[:, 0], -b[:, 1], rtol=1e-10)  # the rotation is odd


def test_the_difference_signal_cancels_the_neutral_axis_motion():
    a = measurement.virtual_experiment(TABLE_1, method="longitudinal", common_mode=0.0, noise=0.0, averages=1)
    b = measurement.virtual_experiment(TABLE_1, method="longitudinal", common_mode=5.0, noise=0.0, averages=1)
    assert_allclose(a.phase, b.phase, atol=1e-9)


@pytest.mark.parametrize("belt", [TABLE_1, replace(TABLE_1, tension_loss_factor=0.15), P1_TEST_TYRE])
def test_a_one_per_cent_noise_floor_does_not_bury_the_longitudinal_pairs(belt):
    """The axis motion is as large as the rotation line by line, so the 1 % floor stays 1 % in every band:
    the ring's lightly damped lowest resonances must not set the noise in the 300-500 Hz band."""
    clean = measurement.virtual_experiment(belt, method="longitudinal", noise=0.0)
    noisy = measurement.virtual_experiment(belt, method="longitudinal", noise=0.01)
    band = (noisy.f >= 300) & (noisy.f <= 500)
    assert np.min(noisy.coherence[band]) > 0.99
    c, sigma = noisy.group_speed((300.0, 500.0))
    assert abs(c - clean.group_speed((300.0, 500.0))[0]) < sigma


def test_point_excitation_adds_the_cross_belt_modes():
    w = 2 * np.pi * np.array([100.0, 1000.0])
    line = measurement.radial_mobility(w, TABLE_1, [0.3], excitation="line")
    point = measurement.radial_mobility(w, TABLE_1, [0.3], excitation="point", m_max=0)
    assert_allclose(point, line / TABLE_1.width)  # m = 0 alone: the line force spread over the width
    full = measurement.radial_mobility(w, TABLE_1, [0.3], excitation="point")
    assert abs(full[1, 0] / point[1, 0] - 1) > 0.05  # above cut-ons the modes count


def test_seed_makes_it_deterministic():
    a = measurement.virtual_experiment(TABLE_1, seed=3)
    b = measurement.virtual_experiment(TABLE_1, seed=3)
    c = measurement.virtual_experiment(TABLE_1, seed=4)
    assert np.array_equal(a.phase, b.phase) and not np.array_equal(a.phase, c.phase)


def test_resonances_cease_where_the_ring_meets_the_infinite_belt():
    f0 = measurement.ring_ripple_frequency(TABLE_1, 0.0)
    w = 2 * np.pi * np.geomspace(f0 * 1.01, 5000.0, 200)
    assert np.all(measurement.ring_ripple(w, TABLE_1, [0.0]) < 0.1)
    lossy = replace(TABLE_1, bending_loss_factor=0.3, shear_loss_factor=0.3, tension_loss_factor=0.3)
    assert measurement.ring_ripple_frequency(lossy, 0.0) < f0


@pytest.mark.parametrize("kwargs, match", [
    ({"spacing": 0.0}, "spacing"), ({"spacing": -0.1}, "spacing"), ({"first": -0.1}, "first"),
    ({"averages": 0}, "averages"), ({"averages": 2.5}, "averages"), ({"noise": -1.0}, "noise"),
    ({"method": "optical"}, "method"), ({"excitation": "hammer"}, "excitation"),
])
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        measurement.virtual_experiment(TABLE_1, **kwargs)


def test_fit_needs_a_band_and_a_spacing():
    f = np.linspace(10, 100, 10)
    with pytest.raises(ValueError, match="band"):
        measurement.fit_phase_slope(f, f, 0.1, (200.0, 300.0))
    with pytest.raises(ValueError, match="dx"):
        measurement.fit_phase_slope(f, f, 0.0, (10.0, 100.0))


def test_experiment_explorer_spacing_moves_the_phase():
    ex = widgets.experiment_explorer()
    ex.controls["spacing_mm"].value = 300.0
    r = measurement.virtual_experiment(P1_TEST_TYRE, spacing=0.3, first=0.3, noise=0.01, averages=40, ring=True,
                                       excitation="line")
    assert_allclose(ex.lines[0].get_ydata(), r.phase)
    assert "m/s" in ex.status.value


def test_fit_phase_slope_takes_weights_as_a_keyword_and_the_old_positional_call_warns():
    f = np.linspace(8.0, 6400.0, 800)
    w = 2 * np.pi * f
    H = np.stack([np.ones_like(w), np.exp(-1j * w * 0.15 / 120.0)], axis=1)
    H21, coh = measurement.analyser_estimate(H, averages=8, noise=0.3, seed=2)
    phi = measurement.phase_delay(H21)
    weighted = measurement.fit_phase_slope(f, phi, 0.15, (200.0, 3000.0), weights=coh)
    with pytest.warns(DeprecationWarning, match="as a keyword"):
        old = measurement.fit_phase_slope(f, phi, 0.15, (200.0, 3000.0), coh)
    assert old == weighted
    # the weights matter: with equal weights the noisy lines pull the fit elsewhere
    assert measurement.fit_phase_slope(f, phi, 0.15, (200.0, 3000.0)) != weighted
