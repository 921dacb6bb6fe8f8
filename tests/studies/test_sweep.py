"""Sweeps and maps: each point is exactly critical_speeds() of the modified model."""

import numpy as np
import pytest

import dpflutter
from dpflutter.errors import StudyError
from dpflutter.studies.paths import with_values
from dpflutter.studies.sweep import parse_values

POSITION = "propellers[0].span_position"


def test_parse_values():
    assert parse_values("0.1:0.9:5").tolist() == [0.1, 0.3, 0.5, 0.7, 0.9]  # rounded to 12 digits
    assert parse_values("1,2.5,4e5").tolist() == [1.0, 2.5, 4e5]
    for bad in ("0:1", "0:1:0", "a,b", "0:1:2.5"):
        with pytest.raises(StudyError, match="expected start:stop:count"):
            parse_values(bad)


def test_1d_sweep_matches_direct_analysis(small_model):
    values = [0.1, 0.5, 0.9]
    result = dpflutter.sweep(small_model, {POSITION: values})
    data = small_model.model_dump(mode="json")
    for value, record in zip(values, result.records):
        direct = dpflutter.critical_speeds(with_values(data, {POSITION: value}))
        # studies pin BLAS to one thread; a direct call may use more, which changes the
        # summation order: equal to round-off, not to the bit
        assert record["critical_speed"] == pytest.approx(direct["critical_speed"], rel=1e-12)
        assert record["critical_type"] == direct["critical_type"]
        assert record["flutter_speed"] == pytest.approx(direct["flutter_speed"], rel=1e-12)
    out = result.as_dict()
    assert out["param"] == POSITION and out["values"] == values
    assert out["critical_speed"] == [r["critical_speed"] for r in result.records]
    assert set(out["critical_type"]) <= {"flutter", "divergence", None}
    frame = result.to_dataframe()
    assert frame[POSITION].tolist() == values and len(frame) == 3


def test_2d_map_is_nested_in_order(small_model):
    stiffness = [5e5, 9e5]
    result = dpflutter.sweep(small_model, {POSITION: [0.2, 0.8], "wing.torsional_stiffness": stiffness})
    out = result.as_dict()
    assert out["param"] == [POSITION, "wing.torsional_stiffness"]
    assert np.shape(out["critical_speed"]) == (2, 2)
    frame = result.to_dataframe()
    assert frame["wing.torsional_stiffness"].tolist() == stiffness * 2  # last parameter fastest
    assert out["critical_speed"][1][0] == frame["critical_speed"][2]
    assert result.grid("critical_speed").shape == (2, 2)


def test_invalid_point_stops_before_computing(small_model):
    with pytest.raises(StudyError, match=r"propellers\[0\].span_position = 1.2"):
        dpflutter.sweep(small_model, {POSITION: [0.5, 1.2]})
    with pytest.raises(StudyError, match="values must be a non-empty list of numbers"):
        dpflutter.sweep(small_model, {POSITION: []})
    with pytest.raises(StudyError, match="case"):
        dpflutter.sweep(small_model, {POSITION: [0.5]}, case="both")
