"""Figure specs, rendering, CSV export and the command line."""

import csv
import functools

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tyrewave import TABLE_1, belt, figures
from tyrewave.__main__ import main

#: Each registered figure built once per test process at its defaults (the SAFE figures take tens of seconds);
#: the specs are frozen and no test changes them.
default_figure = functools.lru_cache(maxsize=None)(figures.figure)


@pytest.mark.parametrize("fig_id", sorted(figures.FIGURES))
def test_every_figure_has_curves_on_its_axis(fig_id):
    spec = default_figure(fig_id)
    assert spec.id == fig_id
    for c in spec.curves:
        assert c.y.shape == spec.x.shape
        assert np.any(np.isfinite(c.y))


def test_figure_curves_are_the_package_values():
    spec = figures.p1_fig8()
    w = 2 * np.pi * spec.x
    assert_allclose(spec.curve("input mobility modulus, m = 0").y, np.abs(belt.input_mobility(w, TABLE_1)))
    assert_allclose(spec.curve("transfer mobility modulus at 1 m, m = 0").y,
                    np.abs(belt.transfer_mobility(w, TABLE_1, 1.0)))


def test_bending_pattern_has_rotation_equal_to_slope_and_shear_pattern_has_little():
    spec = figures.p1_fig3()
    bending = [c for c in spec.curves if c.panel == 0]
    shear = [c for c in spec.curves if c.panel == 1]
    assert_allclose(bending[1].y, bending[2].y, atol=0.1)  # beta ~ dw/dx: thin-beam bending
    assert np.max(np.abs(shear[1].y)) < 0.2 * np.max(np.abs(shear[2].y))  # beta << dw/dx: shear


def test_unknown_figure_id():
    with pytest.raises(ValueError, match="unknown figure id"):
        figures.figure("P9-9")


def test_cli_writes_png_and_csv(tmp_path):
    png, out = tmp_path / "f.png", tmp_path / "f.csv"
    assert main(["figure", "P1-4", "--png", str(png), "--csv", str(out)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.reader(out.open()))
    spec = figures.figure("P1-4")
    assert rows[0] == ["frequency_Hz"] + [f"{c.label} [{c.unit}]" for c in spec.curves]
    assert len(rows) == 1 + spec.x.size
    assert_allclose(float(rows[5][4]), spec.curves[3].y[4], rtol=1e-9)


def test_cli_writes_all_figures(tmp_path):
    assert main(["figures", "--out", str(tmp_path)]) == 0
    assert sorted(p.stem for p in tmp_path.glob("*.png")) == sorted(figures.REGISTRY)
    assert sorted(p.stem for p in tmp_path.glob("*.csv")) == sorted(figures.FIGURES)


def test_cli_lists_the_registry(capsys):
    assert main(["figures", "--list"]) == 0
    rows = capsys.readouterr().out.splitlines()
    assert [r.split()[0] for r in rows] == list(figures.REGISTRY)
    assert all(r.split()[1] == figures.REGISTRY[r.split()[0]].chapter for r in rows)


def test_cli_refuses_a_csv_of_a_drawing(tmp_path):
    with pytest.raises(SystemExit):
        main(["figure", "element-forces", "--csv", str(tmp_path / "x.csv")])
    assert not (tmp_path / "x.csv").exists()
    with pytest.raises(ValueError, match="drawing"):
        figures.write_csv(figures.element_forces(), str(tmp_path / "y.csv"))


def test_every_figure_is_registered_once_in_its_chapter():
    """The registry holds every figure function the package exports, under the id its spec carries,
    and each chapter is a chapter of the book, in the book's order."""
    from pathlib import Path

    exported = {getattr(figures, n) for n in figures.__all__ if n.startswith(("p1_", "p2_fig"))}
    registered = {e.function for e in figures.REGISTRY.values()}
    assert exported - {figures.p2_attenuation, figures.p2_hub} <= registered
    book = Path(__file__).parent.parent / "book"
    chapters = [e.chapter for e in figures.REGISTRY.values()]
    assert all((book / f"{c}.ipynb").exists() for c in chapters)
    toc = (book.parent / "_toc.yml").read_text()
    order = [toc.index(f"book/{c}\n") for c in chapters]
    assert order == sorted(order)
    for fig_id, entry in figures.REGISTRY.items():
        built = default_figure(fig_id)
        assert built.id == fig_id
        assert isinstance(built, figures.FigureSpec if entry.exportable else figures.Drawing)


def test_an_id_registers_once():
    with pytest.raises(ValueError, match="registered twice"):
        figures.register("P1-4")(lambda: None)
    assert figures.REGISTRY["P1-4"].function is figures.p1_fig4


@pytest.mark.parametrize("fig_id", sorted(figures.DRAWINGS))
def test_drawings_render_with_their_alt_text(fig_id):
    drawing = default_figure(fig_id)
    fig = figures.render(drawing)
    assert len(fig.axes) == len(drawing.panels)
    assert len(drawing.alt) > 40  # says what is drawn
    assert all(len(p.items) > 3 for p in drawing.panels)


@pytest.mark.parametrize("fig_id", sorted(figures.FIGURES))
def test_curves_survive_a_greyscale_print(fig_id):
    """Black and greys only, and no two curves of a panel with the same line style and grey."""
    spec = default_figure(fig_id)
    for panel in range(spec.panels):
        styles = [(str(c.style.get("linestyle")), str(c.style.get("color"))) for c in spec.curves if c.panel == panel]
        for _, colour in styles:
            assert colour == "black" or 0.0 <= float(colour) <= 1.0
        if spec.kind == "lines":
            assert len(set(styles)) == len(styles)


def test_more_curves_than_line_styles_is_an_error_not_a_dropped_curve():
    with pytest.raises(ValueError, match="at most 4 pressures"):
        figures.p2_fig7(f=np.geomspace(10.0, 100.0, 5), pressures_bar=(2.0, 1.5, 1.0, 0.5, 0.25))
    spec = figures.p2_fig7(f=np.geomspace(10.0, 100.0, 5), pressures_bar=(2.0, 1.0))
    assert [c.label for c in spec.curves] == ["2 bar", "1 bar"]


# -- the chapter "The belt as a plate" (tyrewave.figures.plate) ---------------------------------------------------

def test_plate_dispersion_curves_are_the_three_forms_and_safe_near_the_plate():
    """Each closed-form curve is the package's root for that form; SAFE's (guided edges) is the plate's within
    its mesh error (linear elements, 40 across the width: well under 1 % for m = 2, tests/test_safe.py)."""
    from tyrewave import safe
    from tyrewave.figures import plate

    f = np.geomspace(500.0, 4000.0, 9)
    w = 2 * np.pi * f
    spec = plate.plate_dispersion(f=f, modes=(2,), elements=40)
    for form, name, *_ in plate.FORMS:
        k = belt.wavenumbers(w, TABLE_1, m=2, form=form)
        for r in range(2):
            assert_allclose(spec.curve(f"m = 2, {name}, root {r + 1}").y, np.abs(k[:, r].real))
    k_safe = safe.mode_wavenumbers(safe.waves(w, TABLE_1, elements=40), TABLE_1, m=2)
    assert_allclose(spec.curve("m = 2, SAFE, root 1").y, np.abs(k_safe[:, 0].real))
    k_plate = belt.wavenumbers(w, TABLE_1, m=2, form="plate")
    assert_allclose(k_safe, k_plate, rtol=1e-2)


def test_plate_fig10_is_the_plate_strip_and_the_held_belt_tends_to_it_when_guided():
    from tyrewave.figures import plate

    f = np.geomspace(1000.0, 2000.0, 6)
    spec = plate.plate_fig10(f=f)
    for m in (0, 2, 4, 6):
        k = belt.wavenumbers(2 * np.pi * f, TABLE_1, m=m, form="plate")
        assert_allclose(spec.curve(f"m = {m}, root 1").y, np.abs(k[:, 0].real))
        assert_allclose(spec.curve(f"m = {m}, root 2").y, np.abs(k[:, 1].real))
    guided = plate.plate_fig10_edges(f=f, edges="guided", modes=(0, 2))
    for m in (0, 2):
        assert_allclose(guided.curve(f"m = {m}, root 1").y, spec.curve(f"m = {m}, root 1").y, rtol=1e-2)


def test_plate_mode_shapes_are_p1s_under_guided_edges():
    from tyrewave.figures import plate

    spec = plate.plate_mode_shapes(edges="guided", modes=(0, 2, 4))
    for m in (0, 2, 4):
        assert_allclose(spec.curve(f"m = {m}, SAFE").y, spec.curve(f"m = {m}, P1 (42)").y, atol=1e-6)


def test_plate_fig11_edges_is_safe_under_the_sidewall_springs_over_the_guided_plate_strip():
    from tyrewave import crossbelt, safe
    from tyrewave.figures import plate

    f = np.geomspace(100.0, 3000.0, 5)
    w = 2 * np.pi * f
    spec = plate.plate_fig11_edges(f=f, modes=(0, 2), elements=12)
    ks = safe.static_sidewall_spring(TABLE_1)
    for m in (0, 2):
        assert_allclose(spec.curve(f"m = {m}, SAFE").y,
                        np.abs(safe.modal_mobility(w, TABLE_1, m=m, elements=12, edges=(ks, ks))))
        assert_allclose(spec.curve(f"m = {m}, plate (guided)").y,
                        np.abs(crossbelt.modal_mobility(w, TABLE_1, m=m, form="plate")))
