"""Explorers without a browser: move a control, check the plotted data."""

from dataclasses import replace

import ipywidgets as W
import numpy as np
import pytest
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, BAR, belt, figures, widgets


def test_tension_slider_moves_the_tension_curve_to_the_right_values():
    ex = widgets.dispersion_explorer()
    before = ex.lines[3].get_ydata().copy()
    ex.controls["tension_kN"].value = 30.0  # 1 bar on R = 0.3 m
    assert "1.00 bar" in ex.status.value
    expected = belt.wavenumbers(2 * np.pi * ex.f, replace(TABLE_1, tension=1.0 * BAR * TABLE_1.radius))[:, 0]
    assert_allclose(ex.lines[3].get_ydata(), np.abs(expected.real))
    assert not np.allclose(before, ex.lines[3].get_ydata())


def test_sidewall_and_rotary_inertia_controls_reach_the_mobility():
    ex = widgets.mobility_explorer()
    ex.controls["sidewall_on"].value = True
    ex.controls["sidewall_stiffness"].value = 1e5
    ex.controls["rotary_inertia_on"].value = False
    b = replace(ex.belt(), rotary_inertia=0.0)
    expected = np.abs(belt.input_mobility(2 * np.pi * ex.f, b, sidewall_stiffness=1e5))
    assert_allclose(ex.lines[0].get_ydata(), expected)
    assert ex.image.value[:4] == b"\x89PNG"


def test_reset_restores_the_paper_curves():
    ex = widgets.mobility_explorer()
    ex.controls["shear_loss"].value = 0.4
    ex.controls["shear_stiffness"].value = 1e6
    ex.reset()
    ref = figures.p1_fig8(TABLE_1, ex.f, modes=())  # the explorer's m = 0 curves, as mobility_explorer draws them
    for line, curve in zip(ex.lines, ref.curves, strict=True):
        assert_allclose(line.get_ydata(), curve.y, rtol=1e-12)


def test_the_controls_start_at_the_paper_belt():
    ex = widgets.dispersion_explorer()
    assert ex.belt() == TABLE_1
    assert ex.sidewall_stiffness() == 0.0


def test_crossbelt_explorer_mode_and_tension():
    from tyrewave import crossbelt

    ex = widgets.crossbelt_explorer()
    ex.controls["m"].value = 4
    ex.controls["tension_y_kN"].value = 30.0
    b = replace(TABLE_1, tension_y=3e4)
    k4 = belt.wavenumbers(2 * np.pi * ex.f, b, m=4)
    assert_allclose(ex.lines[2].get_ydata(), np.abs(k4[:, 0].real))
    assert f"{crossbelt.cut_on_frequency(b, m=4):.0f} Hz" in ex.status.value


def test_sidewall_explorer_load_moves_the_angle():
    from tyrewave import sidewall as sw
    from tyrewave.parameters import SIDEWALL_TABLE_1

    ex = widgets.sidewall_explorer()
    ex.controls["belt_wave_speed"].value = 150.0
    ex.controls["load"].value = -0.5
    s = SIDEWALL_TABLE_1
    t = sw.angle_under_load(-0.5 * s.pressure * s.width, s)
    K = np.abs(sw.dynamic_stiffness(2 * np.pi * ex.f, s, theta=t))
    below = ~sw.above_ring_frequency(2 * np.pi * ex.f, s, theta=t)  # the one switch, as the figure takes it
    assert_allclose(ex.lines[0].get_ydata()[below], K[below])
    assert f"{np.degrees(t):.1f}" in ex.status.value
    w = 2 * np.pi * ex.f
    _, K_tr = sw.straight_stiffness(w, s, theta=t, kx=w / 150.0, bending=False)
    assert_allclose(ex.lines[1].get_ydata()[~below], np.abs(K_tr)[~below])


def test_a_bad_value_in_a_text_field_gets_a_message_not_a_traceback():
    ex = widgets.experiment_explorer()
    good = ex.image.value
    for bad in ("fast", "700-400", "5000-5001"):
        ex.controls["band"].value = bad
        assert "Not drawn" in ex.message.value
        assert ex.image.value == good  # the last good figure stays
    ex.controls["band"].value = "400-700"
    assert ex.message.value == ""


@pytest.mark.parametrize("name", list(widgets.EXPLORERS))
def test_every_slider_swept_end_to_end(name):
    ex = widgets.EXPLORERS[name][2]()
    for key, control in ex.controls.items():
        if not hasattr(control, "min"):
            continue
        if isinstance(control, W.FloatLogSlider):
            values = control.base ** np.linspace(control.min, control.max, 6)
        else:
            values = np.linspace(control.min, control.max, 6)
        for v in values:
            control.value = type(control.value)(v)
            assert ex.message.value == "", (key, v, ex.message.value)
            for line in ex.lines:
                y = np.asarray(line.get_ydata(), dtype=float)
                assert np.any(np.isfinite(y)) and not np.any(np.isinf(y)), (key, v, line.get_label())
        ex.reset()


def test_the_download_holds_the_parameters_and_the_curves():
    import base64

    ex = widgets.mobility_explorer()
    ex.controls["tension_kN"].value = 30.0
    data = base64.b64decode(ex.download.value.split("base64,")[1].split('"')[0]).decode()
    assert "Belt.tension = 30000.0" in data
    assert data.splitlines()[len(ex.parameter_lines()) + 1].startswith("frequency_Hz,")


def test_hub_explorer_hub_mass_and_pad_reach_the_wheel_hop():
    from tyrewave import coupled
    from tyrewave.parameters import SIDEWALL_TABLE_1

    ex = widgets.EXPLORERS["hub"][2]()
    ex.controls["hub_mass"].value = 120.0
    ex.controls["pad_mm"].value = 60.0
    hop = coupled.wheel_hop_frequency(SIDEWALL_TABLE_1, hub_mass=120.0, pad_diameter=0.06)
    assert f"wheel hop {hop:.1f} Hz" in ex.status.value
    expected = np.abs(coupled.hub_acceleration_ratio(2 * np.pi * ex.f, SIDEWALL_TABLE_1, hub_mass=120.0,
                                                     pad_diameter=0.06))
    np.testing.assert_allclose(ex.lines[1].get_ydata(), expected)


def test_tyre_explorer_mode_and_pressure_reach_the_mobility():
    from tyrewave import BAR, coupled
    from tyrewave.parameters import SIDEWALL_TABLE_1, TABLE_1

    ex = widgets.EXPLORERS["tyre"][2]()
    ex.controls["m"].value = 4
    ex.controls["pressure_bar"].value = 1.0
    b, s = coupled.at_pressure(TABLE_1, SIDEWALL_TABLE_1, 1.0 * BAR)
    expected = np.abs(coupled.input_mobility(2 * np.pi * ex.f, b, s, m=4))
    np.testing.assert_allclose(ex.lines[0].get_ydata(), expected)
    assert f"m = 4 cuts on at {coupled.cut_on_frequency(b, s, m=4):.0f} Hz" in ex.status.value


@pytest.mark.parametrize("name", list(widgets.EXPLORERS))
def test_log_sliders_start_on_their_grid(name):
    """A browser snaps a log slider's exponent to min + n step: the paper's value must lie on it."""
    ex = widgets.EXPLORERS[name][2]()
    for key, c in ex.controls.items():
        if isinstance(c, W.FloatLogSlider):
            n = (np.log10(c.value) - c.min) / c.step
            assert abs(n - round(n)) < 1e-6, (key, c.value, c.min, c.step)


def test_sidewall_explorer_thickness_and_modulus_move_the_bending_stiffness():
    """B_s follows E_s and t_s (the thin plate): doubling t_s stiffens the arc's bending K_b eightfold."""
    from tyrewave import sidewall as sw
    from tyrewave.parameters import SIDEWALL_TABLE_1, plate_bending_stiffness

    ex = widgets.sidewall_explorer()
    s0, _ = ex.figure_args()
    assert_allclose(s0.bending_stiffness, SIDEWALL_TABLE_1.bending_stiffness)
    ex.controls["thickness_mm"].value = 2 * SIDEWALL_TABLE_1.thickness * 1e3
    s, _ = ex.figure_args()
    assert_allclose(s.bending_stiffness, 8 * SIDEWALL_TABLE_1.bending_stiffness)
    t = sw.equilibrium_angle(s)
    assert_allclose(sw.arc_bending_stiffness(t, s), 8 * sw.arc_bending_stiffness(t, SIDEWALL_TABLE_1))
    assert f"{sw.arc_bending_stiffness(t, s).real:.3g}" in ex.status.value
    with pytest.raises(ValueError, match="thickness"):
        plate_bending_stiffness(6.7e7, 0.0)


def test_plate_explorer_draws_the_plate_strips_roots():
    """m, N_y, S_y and D_xy reach crossbelt.plate_wavenumbers; the status line lists its cut-ons with their kinds."""
    from tyrewave import crossbelt

    ex = widgets.plate_explorer()
    ex.controls["m"].value = 4
    ex.controls["tension_y_kN"].value = 30.0
    ex.controls["shear_y"].value = 1e6
    ex.controls["twist"].value = 5.0
    b = replace(TABLE_1, tension_y=3e4, shear_stiffness_y=1e6)
    k = crossbelt.plate_wavenumbers(2 * np.pi * ex.f, b, m=4, twist_stiffness=5.0)
    for line, root in zip(ex.lines, (0, 1), strict=True):
        assert_allclose(line.get_ydata(), np.abs(k[:, root].real), rtol=1e-12)
    cut_ons = crossbelt.cut_on_frequencies(b, m=4, form="plate", twist_stiffness=5.0, f_max=ex.f[-1])
    assert len(cut_ons) == 3
    for c in cut_ons:
        assert f"{c.frequency:.0f} Hz ({c.kind})" in ex.status.value
    # the twist stiffens the x-rotation cut-on, sqrt((S_x + D_xy k_y^2) / rho I_x) / (2 pi)
    x_rot = next(c.frequency for c in cut_ons if c.kind == "x-rotation")
    ky = 4 * np.pi / TABLE_1.width
    assert_allclose(x_rot, np.sqrt((TABLE_1.shear_stiffness + 5.0 * ky**2) / TABLE_1.rotary_inertia) / (2 * np.pi))


def test_plate_explorer_reset_and_a_bad_value():
    """Reset gives back the paper's plate (D_xy = 0); a value the physics refuses is reported, not raised."""
    ex = widgets.plate_explorer()
    ex.controls["twist"].value = 12.0
    ex.controls["m"].value = 6
    ex.reset()
    ref = figures.plate_roots(TABLE_1, ex.f)
    for line, curve in zip(ex.lines, ref.curves, strict=True):
        assert_allclose(line.get_ydata(), curve.y, rtol=1e-12)
    assert ex.values()["twist"] == 0.0 and ex.belt() == TABLE_1
    good = ex.image.value
    ex.controls["twist"].min = -5.0  # a lecturer's widened slider: the plate refuses a negative twist stiffness
    ex.controls["twist"].value = -2.0
    assert "Not drawn" in ex.message.value and "twist_stiffness" in ex.message.value
    assert ex.image.value == good
    ex.controls["twist"].value = 1.0
    assert ex.message.value == ""


def test_ring_explorer_controls_reach_the_rig_and_move_the_ring_orders():
    """Pressure, hub mass and loss factor reach tyrewave.ring on the rig they describe; the marks follow the orders."""
    from tyrewave import ring
    from tyrewave.figures import ring as fring
    from tyrewave.parameters import HUB_MASS, LOSS_FACTOR

    ex = widgets.EXPLORERS["ring"][2]()
    assert ex.values() == {"pressure_bar": 2.0, "hub_mass": HUB_MASS, "loss_factor": LOSS_FACTOR}

    def marks():
        return [ln.get_xdata()[0] for ln in ex.live.figure.axes[0].get_lines() if ln.get_gid() == "mark"]

    before = marks()
    ex.controls["pressure_bar"].value = 1.0
    ex.controls["hub_mass"].value = 60.0
    ex.controls["loss_factor"].value = 0.08
    b, s = fring.rig_at(1.0, loss_factor=0.08)
    w = 2 * np.pi * ex.f
    for line, ratio in zip(ex.lines, (ring.acceleration_ratio, ring.hub_acceleration_ratio, ring.hub_force_ratio),
                           strict=True):
        assert_allclose(line.get_ydata(), np.abs(ratio(w, b, s, hub_mass=60.0, n_modes=widgets.EXPLORER_ORDERS)),
                        rtol=1e-10)
        # and the explorer's 40 orders of curvature corrections are the chapter's 200 to within 2e-3
        assert_allclose(line.get_ydata(), np.abs(ratio(w, b, s, hub_mass=60.0)), rtol=2e-3)
    expected = fring.ring_rig(f=ex.f[:2], pressure_bar=1.0, hub_mass=60.0, loss_factor=0.08).marks
    assert [label for _, label in ex.spec.marks] == [label for _, label in expected]
    assert_allclose([x for x, _ in ex.spec.marks], [x for x, _ in expected])  # NaN where not drawn, in both
    assert_allclose(marks(), [x for x, _ in expected])
    assert not np.allclose(marks(), before, equal_nan=True)  # the softer sidewall at 1 bar lowers the orders
    for x, label in expected:
        assert (f"n = {label}: {x:.0f}" in ex.status.value) == bool(np.isfinite(x))
    assert "Belt.tension = 30000.0" in ex.csv_text()  # the rig drawn: N_x = P R at 1 bar, not Table 1's
    assert "Sidewall.bending_loss_factor = 0.08" in ex.csv_text()
    ex.reset()
    for line, curve in zip(ex.lines, ex.reference.curves, strict=True):
        assert_allclose(line.get_ydata(), curve.y, rtol=1e-12)
    assert_allclose(marks(), [x for x, _ in ex.reference.marks])
