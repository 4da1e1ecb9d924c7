"""Each erratum's guarding test exists, and the ones not covered elsewhere."""

import importlib
from dataclasses import replace

import numpy as np
from numpy.testing import assert_allclose

from tyrewave import BAR, TABLE_1, belt, belt_tension_from_pressure
from tyrewave.errata import ERRATA


def test_every_erratum_names_an_existing_test():
    for e in ERRATA:
        path, func = e.test.split("::")
        module = importlib.import_module(path.replace("/", ".").removesuffix(".py").removeprefix("tests."))
        assert callable(getattr(module, func)), e.id


def test_bending_phase_speed_is_sqrt_omega_times_fourth_root():
    b = replace(TABLE_1, shear_stiffness=np.inf, rotary_inertia=0.0, tension=0.0,
                bending_loss_factor=0.0)
    w = 2 * np.pi * np.geomspace(10, 1e4, 20)
    corrected = np.sqrt(w) * (b.bending_stiffness / b.mass_per_area) ** 0.25
    printed = np.sqrt(w * (b.bending_stiffness / b.mass_per_area) ** 0.25)
    c = belt.phase_speed(w, b)[:, 0]
    assert_allclose(c, corrected, rtol=1e-12)
    assert not np.allclose(c, printed, rtol=0.1)


def test_shear_angle_follows_equation_24_not_30():
    """alpha/beta = (B/S)(k^2 - k_c^2) for each wave: P1 (24), (25); (30) drops k_c^2."""
    b = replace(TABLE_1, bending_loss_factor=0.0, shear_loss_factor=0.0, tension_loss_factor=0.0)
    w = 2 * np.pi * 3000.0
    k = belt.wavenumbers(w, b)
    beta_over_w = belt.rotation_ratio(w, b, k)
    alpha_over_w = -1j * k - beta_over_w  # P1 (5)
    kc2 = w**2 * b.rotary_inertia / b.bending_stiffness
    ratio = alpha_over_w / beta_over_w
    assert_allclose(ratio, b.bending_stiffness / b.shear_stiffness * (k**2 - kc2), rtol=1e-10)
    assert not np.allclose(ratio, b.bending_stiffness / b.shear_stiffness * k**2, rtol=1e-3)


def test_tension_from_pressure():
    assert_allclose(belt_tension_from_pressure(2 * BAR, 0.3), 6.0e4)
    assert abs(belt_tension_from_pressure(2 * BAR, TABLE_1.radius) - TABLE_1.tension) / TABLE_1.tension < 0.02


def test_sidewalls_raise_the_cut_on_of_every_mode():
    """P1 (44) with +K_m: the sidewalls stiffen each mode; the printed -K_m would lower the cut-on."""
    from tyrewave import crossbelt

    for m in (0, 2, 4):
        free = crossbelt.cut_on_frequency(TABLE_1, m)
        held = crossbelt.cut_on_frequency(TABLE_1, m, sidewall_stiffness=1e5)
        assert held > free


def test_the_papers_rotational_cut_on_needs_the_dropped_term():
    """2.18 kHz from the parameters; sqrt(S / (2 rho I)) = 1.54 kHz only with P1 (44) and the y-term of mu'."""
    from tyrewave import crossbelt

    f = np.sqrt(TABLE_1.shear_stiffness / TABLE_1.rotary_inertia) / (2 * np.pi)
    assert_allclose(crossbelt.rotational_cut_on_frequency(TABLE_1, 0), f)
    assert_allclose(crossbelt.rotational_cut_on_frequency(TABLE_1, 0, form="paper", y_rotary_inertia=True),
                    f / np.sqrt(2), rtol=1e-9)
    m2 = crossbelt.rotational_cut_on_frequency(TABLE_1, 2, form="paper", y_rotary_inertia=True)
    assert f / np.sqrt(2) < m2 < 1.2 * f / np.sqrt(2)  # "slightly higher" for m = 2
