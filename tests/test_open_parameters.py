"""The registry of the parameters the papers leave open: ranges, presets, the map to and from the unit cube."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tyrewave import open_parameters as op
from tyrewave.parameters import B_S_TABLE_1, SIDEWALL_TABLE_1, TABLE_1


def test_the_presets_are_the_presets():
    """Applying the registry's presets changes nothing: TABLE_1 and SIDEWALL_TABLE_1 come back."""
    assert op.apply(op.presets()) == (TABLE_1, SIDEWALL_TABLE_1)


def test_every_parameter_reaches_its_field_and_nothing_else():
    for p in op.OPEN_PARAMETERS:
        value = p.high if p.preset != p.high else p.low
        belt, sidewall = op.apply({p.name: value})
        changed = belt if p.part == "belt" else sidewall
        preset = TABLE_1 if p.part == "belt" else SIDEWALL_TABLE_1
        assert getattr(changed, p.field) == value
        other = sidewall if p.part == "belt" else belt
        assert other == (SIDEWALL_TABLE_1 if p.part == "belt" else TABLE_1)
        diff = [f for f in preset.__dataclass_fields__ if getattr(changed, f) != getattr(preset, f)]
        assert diff == [p.field]


def test_each_range_holds_its_preset_and_quotes_its_source():
    assert len(set(op.names())) == len(op.OPEN_PARAMETERS)
    for p in op.OPEN_PARAMETERS:
        assert p.low <= p.preset <= p.high and p.low < p.high
        assert ("P1" in p.source or "P2" in p.source) and "'" in p.source  # a quoted sentence, with where
        assert p.reason
    # the two values of the papers at either end
    assert op.parameter("sidewall_bending_stiffness").high == B_S_TABLE_1
    assert op.bounds(["shear_stiffness"]).tolist() == [[3.0e5, 1.0e6]]


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(0.0, 1.0), min_size=len(op.OPEN_PARAMETERS), max_size=len(op.OPEN_PARAMETERS)))
def test_the_unit_cube_maps_onto_the_ranges_and_back(u):
    x = op.from_unit(u)
    lo, hi = op.bounds().T
    assert np.all((lo <= x) & (x <= hi))
    assert np.allclose(op.to_unit(x), u, atol=1e-12)
    op.apply(dict(zip(op.names(), x, strict=True)))  # every point of the cube is a valid rig


def test_logarithmic_ranges_put_the_geometric_mean_in_the_middle():
    p = op.parameter("shear_stiffness")
    j = op.names().index("shear_stiffness")
    u = np.full(len(op.names()), 0.5)
    assert op.from_unit(u)[j] == pytest.approx(np.sqrt(p.low * p.high))


@pytest.mark.parametrize("call, name", [
    (lambda: op.apply({"shear_stiffness": 2.0e6}), "shear_stiffness"),
    (lambda: op.apply({"sidewall_modulus": float("nan")}), "sidewall_modulus"),
    (lambda: op.apply({"tread_depth": 1.0}), "tread_depth"),
    (lambda: op.parameter("nonsense"), "nonsense"),
    (lambda: op.from_unit([0.5, 0.5]), "coordinates"),
    (lambda: op.from_unit(np.full(len(op.names()), 1.5)), "unit cube"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
