"""Multi-engine layouts: the paper's scaling (equal disc area, Table 2 masses and lengths ~ R) and placement."""

import math

import numpy as np
import pytest

import dpflutter
from dpflutter.errors import StudyError
from dpflutter.model.atmosphere import speed_of_sound
from dpflutter.studies.layouts import PLACEMENTS, layout_model, parse_engines, span_positions


@pytest.mark.parametrize("engines", [1, 2, 5])
def test_scaling(small_model, engines):
    base = small_model.propellers[0]
    layout = layout_model(small_model, engines)
    s = 1 / math.sqrt(engines)
    assert len(layout.propellers) == engines
    for p in layout.propellers:
        assert engines * p.diameter**2 == pytest.approx(base.diameter**2)  # total disc area kept
        for name in ("blade_chord", "rotor_mass", "nacelle_mass", "rotor_cg", "nacelle_cg"):
            assert getattr(p, name) == pytest.approx(getattr(base, name) * s)
        for name in ("blades", "pitch_frequency", "yaw_frequency", "pitch_damping"):
            assert getattr(p, name) == getattr(base, name)
        tip = p.rpm * 2 * math.pi / 60 * p.diameter / 2  # m/s, rotational tip speed
        assert tip / speed_of_sound(small_model.flight.altitude) == pytest.approx(0.7)
        assert p.advance_ratio is None


@pytest.mark.parametrize("rule", PLACEMENTS)
def test_placements_fit_without_overlap(rule):
    span, d1 = 5.7, 1.524
    for n in range(1, 6):
        d = d1 / math.sqrt(n)
        eta = span_positions(rule, n, span, d, 0.1, 0.31)
        y = eta * span
        assert eta.size == n and np.all(np.diff(y) >= d * 1.1 - 1e-12)
        assert y[0] >= d * 0.55 - 1e-12 or rule == "uniform"
        assert np.all((eta >= 0) & (eta <= 1))
    assert span_positions("centred", 1, span, d1, 0.1, 0.31).tolist() == [0.31]
    assert span_positions("uniform", 2, span, 1.0, 0.1, 0.31).tolist() == [0.25, 0.75]


def test_layout_errors(small_model):
    with pytest.raises(StudyError, match="do not fit"):
        span_positions("inboard", 5, 5.7, 1.0, 0.2, 0.3)
    with pytest.raises(StudyError, match="placement"):
        span_positions("random", 2, 5.7, 1.0, 0.1, 0.3)
    assert parse_engines("1-5") == [1, 2, 3, 4, 5] and parse_engines("1,3") == [1, 3]
    for bad in ("0-2", "a", "3-1"):
        with pytest.raises(StudyError, match="engines"):
            parse_engines(bad)
    clean = small_model.model_copy(update={"propellers": ()})
    with pytest.raises(StudyError, match="at least one propeller"):
        layout_model(clean, 2)


def test_layouts_study(small_model):
    result = dpflutter.layouts(small_model, engines=[1, 2])
    assert result.engines == [1, 2]
    out = result.as_dict()
    assert len(out["critical_speed"]) == 2 and out["placement"] == "uniform"
    direct = dpflutter.critical_speeds(layout_model(small_model, 2))
    assert out["critical_speed"][1] == direct["critical_speed"]
