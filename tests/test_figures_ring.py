"""The figures of the chapter "Closing the belt" (tyrewave.figures.ring) and the markers they brought (spec marks).

Each figure's curves are the package's calls (compared with tyrewave.ring, belt and coupled directly), and each shows
what the physics says it must: the modal sum on the image sum, the rig moving as one body far below the wheel hop.
"""

import io

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tyrewave import BAR, TABLE_1, belt, coupled, figures, ring
from tyrewave import sidewall as tsw
from tyrewave.figures import ring as fring
from tyrewave.figures.render import LiveFigure
from tyrewave.parameters import (HUB_MASS, MEASURED_BELT_RESONANCES, MEASURED_PAD_STIFFNESS, MEASURED_WHEEL_HOP,
                                 P1_TEST_TYRE, P1_MODAL_LIMIT, P2_MODAL_LIMIT, PAD_DIAMETER, PAD_MASS, SIDEWALL_TABLE_1)

S = SIDEWALL_TABLE_1
#: Far below every resonance of the rig: the wheel hop is above 10 Hz at every pressure of P2's figures (0-3 bar),
#: so at 0.05 Hz the rig's elastic terms are (0.05 / 10)^2 = 2.5e-5 of its inertia or less.
F_RIGID = np.array([0.05, 0.1])
#: A short axis for the figures whose infinite belt is solved by the Fourier integral (seconds per 300 points).
F_SHORT = np.array([0.05, 20.0, 150.0, 600.0])


def _at(p):
    return coupled.at_pressure(TABLE_1, S, p * BAR)


# -- the marks ----------------------------------------------------------------------------------------------------

def _spec(marks, panels=1, xscale="log"):
    x = np.geomspace(10.0, 1000.0, 20)
    curves = tuple(figures.Curve(f"c{p}", "-", x / 100.0, {"linestyle": figures.SOLID, "color": "black"}, panel=p)
                   for p in range(panels))
    return figures.FigureSpec("t", "t", "frequency_Hz", x, curves, "Frequency [Hz]", "y", panels=panels, marks=marks,
                              xscale=xscale)


def _marks_of(fig):
    lines = [[ln for ln in a.get_lines() if ln.get_gid() == "mark"] for a in fig.axes]
    labels = [[t for t in a.texts if t.get_gid() == "mark"] for a in fig.axes]
    return lines, labels


def test_marks_draw_a_line_in_every_panel_and_a_label_in_the_first_without_moving_the_axis():
    marks = ((50.0, "a"), (200.0, "b"), (np.nan, "hidden"), (5e4, "beyond"), (0.0, "not on a log axis"))
    fig = figures.render(_spec(marks, panels=2))
    plain = figures.render(_spec((), panels=2))
    lines, labels = _marks_of(fig)
    assert [len(p) for p in lines] == [len(marks), len(marks)] and [len(p) for p in labels] == [len(marks), 0]
    for panel in lines:
        assert [ln.get_xdata()[0] for ln in panel][:2] == [50.0, 200.0]
        assert all(np.isnan(ln.get_xdata()[0]) for ln in (panel[2], panel[4]))
    assert [t.get_text() for t in labels[0] if t.get_visible()] == ["a", "b", "beyond"]
    assert fig.axes[0].get_xlim() == plain.axes[0].get_xlim()  # a mark beyond the curves does not widen the axis
    assert _marks_of(plain) == ([[], []], [[], []])  # a spec without marks draws none (backwards compatible)


def test_close_marks_get_staggered_labels():
    fig = figures.render(_spec(((100.0, "a"), (101.0, "b"), (102.0, "c"))))
    heights = [t.get_position()[1] for t in _marks_of(fig)[1][0]]
    assert len(set(heights)) == 3


def test_live_figure_moves_and_hides_the_marks():
    live = LiveFigure(_spec(((50.0, "a"), (np.nan, "b")), panels=2))
    live.set_curves(_spec(((80.0, "a"), (300.0, "b")), panels=2))
    lines, labels = _marks_of(live.figure)
    for panel in lines:
        assert [ln.get_xdata()[0] for ln in panel] == [80.0, 300.0]
    assert [t.get_position()[0] for t in labels[0]] == [80.0, 300.0] and all(t.get_visible() for t in labels[0])
    live.set_curves(_spec(((np.nan, "a"), (300.0, "b")), panels=2))
    assert not labels[0][0].get_visible() and np.isnan(lines[1][0].get_xdata()[0])
    assert live.png()[:4] == b"\x89PNG"
    with pytest.raises(ValueError):  # the marks of a live figure are fixed in number
        live.set_curves(_spec(((80.0, "a"),), panels=2))


def test_marks_are_written_to_csv_as_comments():
    buf = io.StringIO()
    figures.write_csv(_spec(((216.3, "cavity n = 1"),)), buf)
    assert "# mark 'cavity n = 1': frequency_Hz 216.3" in buf.getvalue().splitlines()


# -- waves and modes ----------------------------------------------------------------------------------------------

def test_modes_images_curves_are_the_ring_and_the_infinite_belt_and_the_modal_sum_is_the_image_sum():
    f = np.geomspace(10.0, 2000.0, 60)
    w = 2 * np.pi * f
    x = np.array([0.0, np.pi * TABLE_1.radius])
    spec = fring.ring_modes_images(f=f)
    for name, sw in (("bare belt", None), ("on the sidewalls", S)):
        images = ring.point_mobility(w, TABLE_1, x, sidewall=sw, method="images")
        infinite = (belt.transfer_mobility(w[:, None], TABLE_1, x[None, :]) if sw is None
                    else coupled.transfer_mobility(w[:, None], TABLE_1, sw, x[None, :], method="roots"))
        for j, where in enumerate(("x = 0", "x = pi R")):
            assert_allclose(spec.curve(f"{name}, {where}: ring by images").y, np.abs(images[:, j]))
            assert_allclose(spec.curve(f"{name}, {where}: infinite belt").y, np.abs(infinite[:, j]))
            # Poisson's summation: the two sums are one function; 200 orders with the tail in closed form
            assert_allclose(spec.curve(f"{name}, {where}: ring by modes").y,
                            spec.curve(f"{name}, {where}: ring by images").y, rtol=1e-4)


@pytest.mark.parametrize("f", [700.0, 1000.0, 2000.0])
def test_the_closed_belt_tends_to_the_infinite_one_where_a_wave_round_the_belt_has_died_out(f):
    """A wave round the ring keeps ``|q| = exp(-pi M)`` of itself. At x = 0 the images add ``2 q / (1 - q)`` of the
    direct wave; at pi R the wave from the other side arrives with it, ``2 e^{-ikL/2} / (1 - q)``: the bare belt
    (its root 1, root 2 being evanescent) is within those of the infinite belt and of twice it."""
    spec = fring.ring_modes_images(f=np.array([f]))
    q = np.exp(-np.pi * ring.modal_overlap(2 * np.pi * np.array([f]), TABLE_1))[0]
    at_force = spec.curve("bare belt, x = 0: ring by images").y / spec.curve("bare belt, x = 0: infinite belt").y
    far = spec.curve("bare belt, x = pi R: ring by images").y / spec.curve("bare belt, x = pi R: infinite belt").y
    assert abs(at_force[0] - 1) <= 2 * q / (1 - q)
    assert abs(far[0] / 2 - 1) <= q / (1 - q)


def test_ring_orders_are_the_natural_frequencies_with_the_rigid_modes_and_curvature_fading_with_order():
    spec = fring.ring_orders()
    assert_allclose(spec.x, np.arange(26))
    for name, sw in (("bare belt", None), ("on the sidewalls", S)):
        for closure, curved in (("flat closure", False), ("curved ring", True)):
            options = {} if sw is None else {"model": "below"}  # the figure's sidewall: the curved membrane
            assert_allclose(spec.curve(f"{name}, {closure}").y,
                            ring.natural_frequencies(TABLE_1, 25, sidewall=sw, curvature=curved, **options))
    on = spec.curve("on the sidewalls, curved ring").y
    assert np.all(np.diff(on[2:]) > 0)  # on the membrane the orders from n = 2 rise one after another
    flat, curved = spec.curve("bare belt, flat closure").y, spec.curve("bare belt, curved ring").y
    assert flat[0] == 0.0 and curved[1] == 0.0  # the free belt's rigid-body modes: uniform n = 0, translation n = 1
    shift = np.abs(curved[2:] / flat[2:] - 1)
    assert shift[-1] < shift[0]  # curvature moves the low orders; the high ones tend to the flat belt


def test_overlap_curves_marks_and_band():
    f = np.geomspace(10.0, 2000.0, 80)
    w = 2 * np.pi * f
    spec = fring.ring_overlap(f=f)
    bare, on = ring.modal_overlap(w, TABLE_1), ring.modal_overlap(w, TABLE_1, sidewall=S)
    assert_allclose(spec.curve("bare belt").y, bare)
    assert_allclose(spec.curve("on the sidewalls").y, on)
    marks = dict((label, x) for x, label in spec.marks)
    assert marks["M > 1, bare"] == ring.overlap_frequency(TABLE_1)
    assert marks["M > 1, sidewalls"] == ring.overlap_frequency(TABLE_1, sidewall=S)
    assert_allclose(spec.curve("P1's test tyre (untensioned), bare").y, ring.modal_overlap(w, P1_TEST_TYRE))
    assert marks["M > 1, test tyre"] == ring.overlap_frequency(P1_TEST_TYRE)
    assert [marks[k] for k in marks if k.startswith("P")] == [P1_MODAL_LIMIT, P2_MODAL_LIMIT]
    for curve, key in ((bare, "M > 1, bare"), (on, "M > 1, sidewalls")):
        assert np.all(curve[f >= marks[key]] >= 1.0)  # above its mark the curve stays at or above M = 1
    assert spec.bands[0][1] == coupled.belt_sidewall_resonance(TABLE_1, S)


# -- P2's rig rebuilt ---------------------------------------------------------------------------------------------

def test_rebuilt_figures_carry_what_p2_measured():
    for fig_id in ("ring-P2-20", "ring-P2-21", "ring-P2-24"):
        spec = figures.figure(fig_id, f=F_SHORT)
        assert spec.bands[0][:2] == MEASURED_WHEEL_HOP and spec.bands[1][:2] == MEASURED_BELT_RESONANCES
        assert spec.marks == ((ring.cavity_frequencies(TABLE_1, S, 1)[1], "cavity n = 1"),)


def test_rebuilt_fig20_is_the_rings_accelerance_and_tends_to_the_whole_rigs_mass():
    spec = fring.ring_p2_fig20(f=F_RIGID)
    w = 2 * np.pi * F_RIGID
    b, s = _at(2.0)
    assert_allclose(spec.curves[0].y, np.abs(ring.input_accelerance(w, b, s)))
    assert_allclose(spec.curves[1].y, np.abs(coupled.input_accelerance(w, b, s)))
    assert_allclose(spec.curves[2].y, w**2 / MEASURED_PAD_STIFFNESS)
    # far below the wheel hop the pad drives hub, belt, the sidewalls' radial inertia (through cos^2 theta) and
    # its own mass beyond the belt under it as one body
    L = 2 * np.pi * b.radius
    rig = (HUB_MASS + b.mass_per_area * b.width * L + tsw.dynamic_mass(tsw.equilibrium_angle(s), s) * L + PAD_MASS
           - b.mass_per_area * b.width * PAD_DIAMETER)
    assert_allclose(spec.curves[3].y, 1 / rig)
    assert_allclose(spec.curves[0].y, 1 / rig, rtol=1e-3)


def test_rebuilt_fig21_goes_to_one_far_below_the_wheel_hop_where_the_infinite_belt_transmits_nothing():
    spec = fring.ring_p2_fig21(f=F_SHORT)
    w = 2 * np.pi * F_SHORT
    b, s = _at(2.0)
    closed, infinite = spec.curves
    assert_allclose(closed.y, np.abs(ring.acceleration_ratio(w, b, s)))
    assert_allclose(infinite.y, np.abs(coupled.attenuation(w, b, s)))
    assert_allclose(closed.y[0], 1.0, rtol=1e-3)  # the whole rig translates: a3 = -a2
    assert infinite.y[0] < 1e-2


@pytest.mark.parametrize("fig_id, pressures", [("ring-P2-22", (0.0, 1.0, 1.5, 3.0)),
                                               ("ring-P2-23", (0.0, 1.0, 2.0, 3.0))])
def test_rebuilt_attenuation_against_pressure_panel_by_panel(fig_id, pressures):
    spec = figures.figure(fig_id, f=F_SHORT)
    w = 2 * np.pi * F_SHORT
    for p in pressures:
        b, s = _at(p)
        closed = spec.curve(f"{p:g} bar, closed belt")
        assert closed.panel == 0
        assert_allclose(closed.y, np.abs(ring.acceleration_ratio(w, b, s)))
        assert_allclose(closed.y[0], 1.0, rtol=1e-3)
        infinite = spec.curve(f"{p:g} bar, infinite belt")
        assert infinite.panel == 1
        assert_allclose(infinite.y, np.abs(coupled.attenuation(w, b, s)))


def test_rebuilt_fig24_is_the_free_hub_on_the_ring_beside_p2_66():
    spec = fring.ring_p2_fig24(f=F_RIGID)
    w = 2 * np.pi * F_RIGID
    for p in (0.0, 1.0, 2.0):
        b, s = _at(p)
        closed = spec.curve(f"{p:g} bar, closed belt").y
        assert_allclose(closed, np.abs(ring.hub_acceleration_ratio(w, b, s)))
        assert_allclose(closed, 1.0, rtol=1e-3)  # hub and pad move together
        assert_allclose(spec.curve(f"{p:g} bar, P2 (66)").y, np.abs(coupled.hub_acceleration_ratio(w, s)))


# -- the rig figure (the explorer's) ------------------------------------------------------------------------------

def test_rig_at_puts_one_loss_factor_on_the_rubber_and_the_pressure_on_both():
    b, s = fring.rig_at(1.5, loss_factor=0.07)
    b0, s0 = coupled.at_pressure(TABLE_1, S, 1.5 * BAR)
    assert (b.bending_loss_factor, b.shear_loss_factor, s.bending_loss_factor) == (0.07, 0.07, 0.07)
    assert (b.tension, s.pressure, b.tension_loss_factor, s.tension_loss_factor) == (
        b0.tension, s0.pressure, b0.tension_loss_factor, s0.tension_loss_factor)
    assert fring.rig_at(1.5) == (b0, s0)
    with pytest.raises(ValueError, match="loss_factor"):
        fring.rig_at(1.5, loss_factor=-0.1)


def test_rig_figure_is_the_three_ratios_of_the_ring():
    """Away from the paper's values, so that the controls' mapping is checked too; the hub's ratio comes from its
    force through its own equation of motion, F_hub = M a_4: it must be ring.hub_acceleration_ratio."""
    f = np.geomspace(1.0, 1000.0, 40)
    w = 2 * np.pi * f
    spec = fring.ring_rig(f=f, pressure_bar=1.5, hub_mass=60.0, loss_factor=0.1)
    b, s = fring.rig_at(1.5, loss_factor=0.1)
    a32, a41, force = spec.curves
    assert_allclose(a32.y, np.abs(ring.acceleration_ratio(w, b, s, hub_mass=60.0)), rtol=1e-10)
    assert_allclose(a41.y, np.abs(ring.hub_acceleration_ratio(w, b, s, hub_mass=60.0)), rtol=1e-10)
    assert_allclose(force.y, np.abs(ring.hub_force_ratio(w, b, s, hub_mass=60.0)), rtol=1e-10)
    assert (a32.panel, a41.panel, force.panel) == (0, 1, 1)


def test_rig_figure_marks_the_ring_orders_that_stand_apart():
    spec = fring.ring_rig(f=np.geomspace(10.0, 1000.0, 5), pressure_bar=1.0, hub_mass=60.0)
    b, s = fring.rig_at(1.0)
    assert [label for _, label in spec.marks] == [str(n) for n in range(fring.ORDER_MARKS + 1)]
    held = ring.natural_frequencies(b, fring.ORDER_MARKS, sidewall=s, curvature=True)
    free = ring.natural_frequencies(b, 1, sidewall=s, curvature=True, hub_mass=60.0)
    expected = np.concatenate([held[:1], free[1:], held[2:]])
    M = ring.modal_overlap(2 * np.pi * expected, b, sidewall=s)
    x = np.array([x for x, _ in spec.marks])
    assert np.any(M < 1) and np.any(M >= 1)  # both kinds at 1 bar: the test sees a hidden mark and a shown one
    assert_allclose(x[M < 1], expected[M < 1])
    assert np.all(np.isnan(x[M >= 1]))


def test_rig_figure_refuses_a_held_or_massless_hub():
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="hub_mass"):
            fring.ring_rig(f=F_SHORT, hub_mass=bad)
