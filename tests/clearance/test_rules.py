"""Verdict rules on synthetic analysis records (their truth is the rule as docs/clearance.md states it)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import dpflutter
from dpflutter.clearance.matrix import Case
from dpflutter.clearance.rules import RHO0, Requirement, governing, judge, requirement
from dpflutter.errors import ClearanceError
from dpflutter.model.atmosphere import density

NOMINAL = Case("nominal", "nominal", "the model as given")
FAILURE = Case("failed", "mount failure", "one element lost", {"x": 1.0}, failure=True)
TOLERANCE = 0.01  # m/s, the analysis' speed tolerance in these records


def record(critical=None, rho=RHO0, g=None):
    speeds = np.linspace(10.0, 200.0, 96)
    return {"density": rho, "critical_speed": critical, "critical_type": None if critical is None else "flutter",
            "speeds": speeds.tolist(), "g_max": (np.full(96, -0.05) if g is None else g).tolist(),
            "g_max_mode": [1] * 96, "tracked_modes": [{"mode": 1, "name_at_0": "1st bending", "frequency_hz_at_0": 3.0}]}


def test_eas_and_tas_have_the_same_dynamic_pressure():
    rule = Requirement(110.0)
    rho = density(2440.0)
    tas = rule.to_tas(132.0, rho)
    assert 0.5 * rho * tas**2 == pytest.approx(0.5 * RHO0 * 132.0**2, rel=1e-14)
    assert rule.from_tas(tas, rho) == pytest.approx(132.0, rel=1e-14)
    assert RHO0 == pytest.approx(1.2250, abs=5e-5)  # ISA sea level, ISO 2533
    assert Requirement(110.0, "TAS").to_tas(132.0, rho) == 132.0


def test_required_speed_and_failure_factor():
    rule = Requirement(110.0, factor=1.2, failure_factor=1.0)
    assert rule.required_speed == pytest.approx(132.0, rel=1e-15)
    assert rule.required_for(NOMINAL) == rule.required_speed and rule.required_for(FAILURE) == 110.0
    assert Requirement(110.0).required_for(FAILURE) == Requirement(110.0).required_speed  # default: same factor


def test_speed_verdict_does_not_credit_the_tolerance():
    rule = Requirement(100.0, "TAS")
    assert judge(NOMINAL, record(None), rule, TOLERANCE).passed  # stable over the sweep
    above = judge(NOMINAL, record(120.0 + 2 * TOLERANCE), rule, TOLERANCE)
    assert above.passed and above.margin == pytest.approx(2 * TOLERANCE / 120.0, rel=1e-9)
    inside = judge(NOMINAL, record(120.0 + TOLERANCE / 2), rule, TOLERANCE)
    assert not inside.passed and inside.margin > 0  # within the refinement: not shown free of flutter
    below = judge(NOMINAL, record(119.0), rule, TOLERANCE)
    assert not below.passed and below.margin == pytest.approx(119.0 / 120.0 - 1, rel=1e-12)
    failed = judge(NOMINAL, {"error": "LinAlgError: boom", "density": None}, rule, TOLERANCE)
    assert not failed.passed and "analysis failed" in failed.reason


def test_margin_is_the_same_in_eas_and_tas():
    rho = density(3000.0)
    critical_tas = 150.0
    eas = judge(NOMINAL, record(critical_tas, rho), Requirement(100.0, "EAS"), TOLERANCE)
    assert eas.critical_speed == pytest.approx(critical_tas * math.sqrt(rho / RHO0), rel=1e-14)
    assert eas.margin == pytest.approx(eas.critical_speed / 120.0 - 1, rel=1e-14)
    assert eas.required_speed_tas == pytest.approx(120.0 * math.sqrt(RHO0 / rho), rel=1e-14)
    assert eas.margin == pytest.approx(critical_tas / eas.required_speed_tas - 1, rel=1e-12)


def test_damping_margin_up_to_vd():
    rule = Requirement(100.0, "TAS", damping_margin=0.03)
    speeds = np.linspace(10.0, 200.0, 96)  # 2 m/s steps: V_D = 100 is a grid speed
    g = np.where(speeds <= 100.0, -0.05, 0.5)  # a hump beyond V_D is not part of the damping rule
    verdict = judge(NOMINAL, record(None, g=g), rule, TOLERANCE)
    assert verdict.passed and verdict.damping["highest_g"] == pytest.approx(-0.05)
    g = np.where(np.abs(speeds - 60.0) < 1.0, -0.02, -0.05)  # one speed below V_D with too little damping
    verdict = judge(NOMINAL, record(None, g=g), rule, TOLERANCE)
    assert not verdict.passed and verdict.damping["speed_tas"] == 60.0 and verdict.damping["mode"] == 1
    assert verdict.damping["mode_name_at_0"] == "1st bending"
    # V_D between grid speeds: g there is interpolated from its neighbours
    rule = Requirement(101.0, "TAS", damping_margin=0.03)
    g = np.where(speeds > 100.0, 0.0, -0.05)  # jumps from -0.05 at 100 to 0 at 102: -0.025 at 101
    verdict = judge(NOMINAL, record(None, g=g), rule, TOLERANCE)
    assert verdict.damping["highest_g"] == pytest.approx(-0.025) and not verdict.passed


def test_governing_case_is_a_failed_one_then_the_least_margin():
    rule = Requirement(100.0, "TAS")
    verdicts = [judge(NOMINAL, record(c), rule, TOLERANCE) for c in (150.0, None, 130.0, 125.0)]
    assert governing(verdicts) == 3
    verdicts.append(judge(NOMINAL, record(None, g=np.zeros(96)), Requirement(100.0, "TAS", damping_margin=0.01), TOLERANCE))
    assert governing(verdicts) == 4  # fails on damping, margin None: a failed case governs
    assert governing([judge(NOMINAL, record(None), rule, TOLERANCE)] * 2) == 0


def test_requirement_overrides_the_section_and_needs_a_dive_speed():
    small_model = dpflutter.load_model("examples/p2006t.yaml")
    with pytest.raises(ClearanceError, match="no dive speed"):
        requirement(small_model)
    data = small_model.model_dump(mode="json") | {"clearance": {"dive_speed": 90.0, "speed_measure": "TAS", "factor": 1.15}}
    model = dpflutter.Model.model_validate(data)
    assert requirement(model) == Requirement(90.0, "TAS", 1.15)
    assert requirement(model, 100.0, "eas", 1.2, 1.0, 0.02) == Requirement(100.0, "EAS", 1.2, 1.0, 0.02)
    for bad in ({"dive_speed": -1.0}, {"measure": "CAS"}, {"factor": 0.9}, {"damping_margin": 1.5}):
        with pytest.raises(ClearanceError):
            Requirement(**({"dive_speed": 100.0} | bad))


def test_divergence_in_eas_does_not_depend_on_altitude():
    # Static divergence is a dynamic pressure, q_D = 1/2 rho V^2 (strip theory: q_D = pi^2 GJ /
    # (4 L^2 e c a) for a uniform wing): its EAS is the same at every altitude. Clean wing (no
    # propeller, whose windmilling rpm follows the true airspeed), at its own altitude, 0 m and 3000 m.
    from dpflutter.clearance import flutter_clearance

    data = dpflutter.load_model("examples/p2006t.yaml").model_dump(mode="json")
    data["propellers"] = []
    data["wing"]["elements"] = 2
    data["clearance"] = {"tolerances": {}}  # the nominal case only, at each altitude
    result = flutter_clearance(dpflutter.Model.model_validate(data), 110.0, altitudes=[0.0, 3000.0])
    eas = [r["divergence_speed"] * math.sqrt(r["density"] / RHO0) for r in result.records]
    assert [c.altitude for c in result.cases] == [None, 0.0, 3000.0]
    tolerance = 2 * result.models[0].analysis.speed_tolerance / min(eas)  # each is refined to the tolerance
    assert max(eas) / min(eas) - 1 < tolerance
