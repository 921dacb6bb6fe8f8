"""The case matrix: which cases, and that each one's changes mean what its name says.

Truths: the assembled mount stiffness (coupling.system, K = I_n (2 pi f)^2) for the stiffness
cases; the geometry of N elements on a ring, summed numerically, for the failed element; the
model file's own fields for rotor, tolerance and altitude cases.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import dpflutter
from dpflutter.clearance.matrix import case_matrix, case_models
from dpflutter.coupling.system import build_system
from dpflutter.errors import ClearanceError

EXAMPLE = Path("examples/p2006t.yaml")


def model_with(**clearance) -> dpflutter.Model:
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["clearance"] = clearance
    return dpflutter.Model.model_validate(data)


def mount_stiffness(model: dpflutter.Model) -> np.ndarray:
    """(pitch, yaw) diagonal of the assembled stiffness on propeller 0's mount DOFs, N m/rad."""
    system = build_system(model)
    k = system.matrix("stiffness", 0.0)
    i = system.labels.index("prop0.pitch")
    return np.array([k[i, i], k[i + 1, i + 1]])


def test_default_matrix_of_the_example():
    model = dpflutter.load_model(EXAMPLE)
    cases = case_matrix(model)
    assert cases[0].name == "nominal" and cases[0].changes == {}
    kinds = [c.kind for c in cases]
    assert kinds.count("mount stiffness") == 3 * 2 and kinds.count("mount failure") == 2 * 2  # at two altitudes
    assert kinds.count("mount damping") == 1 * 2 and "rotational speed" not in kinds  # the file gives J only
    assert len({c.name for c in cases}) == len(cases)
    assert [c.failure for c in cases] == [k == "mount failure" for k in kinds]
    # by default also +-10 % on EI and GJ (23.629(a)(1)) and every case again at ISA sea level
    tolerances = {c.name: c.changes for c in cases if c.kind == "tolerance" and c.altitude is None}
    expected = {"wing.bending_stiffness -10 %": ("wing.bending_stiffness", 630000.0),
                "wing.bending_stiffness +10 %": ("wing.bending_stiffness", 770000.0),
                "wing.torsional_stiffness -10 %": ("wing.torsional_stiffness", 180000.0),
                "wing.torsional_stiffness +10 %": ("wing.torsional_stiffness", 220000.0)}  # EI 7e5, GJ 2e5 x (1 -+ 0.1)
    assert set(tolerances) == set(expected)
    for name, (path, value) in expected.items():
        assert tolerances[name] == {path: pytest.approx(value, rel=1e-15)}
    here = [c for c in cases if c.altitude is None]
    assert [c.altitude for c in cases] == [None] * len(here) + [0.0] * len(here)
    assert [c.name for c in cases[len(here):]] == [f"{c.name} at 0 m" for c in here]
    only_here = case_matrix(model, altitudes=[model.flight.altitude])  # the model's own altitude: no repeat
    assert [c.name for c in only_here] == [c.name for c in here]


def test_degraded_mount_halves_the_assembled_stiffness():
    model = dpflutter.load_model(EXAMPLE)
    cases = case_matrix(model)
    models = case_models(model, cases)
    nominal = mount_stiffness(models[0])
    expected = {"pitch mount stiffness 50 %": (0.5, 1.0), "yaw mount stiffness 50 %": (1.0, 0.5),
                "pitch and yaw mount stiffness 50 %": (0.5, 0.5)}
    for case, m in zip(cases, models):
        label = case.name.removeprefix("propellers[0]: ")
        if label in expected:
            # stiffness is linear in the data: equal to rounding of the square of sqrt(0.5)
            np.testing.assert_allclose(mount_stiffness(m) / nominal, expected[label], rtol=1e-12)
            assert m.propellers[0].pitch_damping == model.propellers[0].pitch_damping  # damping ratio kept


@pytest.mark.parametrize("elements", [3, 4, 6, 8])
def test_failed_element_removes_its_share_of_one_axis(elements):
    # N equal axial elements on a ring at phi_j = pi/2 + 2 pi j / N (element 0 across the pitch
    # axis); rotation theta about the pitch axis stretches element j by theta a sin(phi_j).
    phi = math.pi / 2 + 2 * math.pi * np.arange(elements) / elements
    k = np.array([[np.sum(np.sin(phi) ** 2), np.sum(np.sin(phi) * np.cos(phi))],
                  [np.sum(np.sin(phi) * np.cos(phi)), np.sum(np.cos(phi) ** 2)]])
    kept = k - np.array([[np.sin(phi[0]) ** 2, np.sin(phi[0]) * np.cos(phi[0])],
                         [np.sin(phi[0]) * np.cos(phi[0]), np.cos(phi[0]) ** 2]])
    assert abs(kept[0, 1]) < 1e-12  # no cross-stiffness: Reed's diagonal mount holds
    model = model_with(mount_elements=elements)
    cases = case_matrix(model)
    failed = [(c, m) for c, m in zip(cases, case_models(model, cases)) if c.name.endswith("failed mount element (pitch)")]
    [(case, failed_model)] = failed
    ratio = mount_stiffness(failed_model) / mount_stiffness(case_models(model, cases[:1])[0])
    np.testing.assert_allclose(ratio, [kept[0, 0] / k[0, 0], kept[1, 1] / k[1, 1]], rtol=1e-12, atol=1e-14)
    assert case.failure


def test_rotor_tolerance_and_altitude_cases():
    model = model_with(propellers=[{"max_rpm": 2388.0, "windmilling_advance_ratio": 2.5}],
                       tolerances={"wing.mass_per_length": 0.1, "propellers[0].rotor_mass": 0.05},
                       altitudes=[0.0, 2440.0, 3000.0])
    cases = case_matrix(model)
    base = [c for c in cases if c.altitude is None]
    names = [c.name for c in base]
    assert "propellers[0]: maximum rpm 2388" in names and "propellers[0]: windmilling J = 2.5" in names
    models = dict(zip(names, case_models(model, base)))
    fast = models["propellers[0]: maximum rpm 2388"].propellers[0]
    assert fast.rpm == 2388.0 and fast.advance_ratio is None
    assert models["wing.mass_per_length -10 %"].wing.mass_per_length == pytest.approx(18.0, rel=1e-15)
    assert models["propellers[0].rotor_mass +5 %"].propellers[0].rotor_mass == pytest.approx(8.4, rel=1e-15)
    # 2440 m is the model's own altitude: not repeated; 0 m and 3000 m repeat every case
    at_altitude = [c for c in cases if c.altitude is not None]
    assert len(at_altitude) == 2 * len(base) and {c.altitude for c in at_altitude} == {0.0, 3000.0}
    assert all(c.changes["flight.altitude"] == c.altitude and "flight.density" not in c.changes for c in at_altitude)


def test_a_model_given_by_density_loses_it_at_an_altitude():
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["flight"] |= {"altitude": None, "density": 1.0}
    data["clearance"] = {"altitudes": [1000.0]}
    model = dpflutter.Model.model_validate(data)
    cases = case_matrix(model)
    high = [c for c in cases if c.altitude == 1000.0]
    assert high and all(c.changes["flight.density"] is None for c in high)
    assert case_models(model, high[:1])[0].flight.altitude == 1000.0


def test_a_case_that_changes_nothing_is_left_out():
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["propellers"][0] |= {"pitch_damping": 0.0, "yaw_damping": 0.0}
    cases = case_matrix(dpflutter.Model.model_validate(data))
    assert "mount damping" not in [c.kind for c in cases]


@pytest.mark.parametrize("tolerances, message", [
    ({"wing.mass_per_lenght": 0.1}, "no such field"),
    ({"propellers[0].rotor_polar_inertia": 0.1}, "is not set in the model"),
    ({"propellers[0].rotation": 0.1}, "not a number"),
])
def test_bad_tolerances_are_refused(tolerances, message):
    with pytest.raises(ClearanceError, match=message):
        case_matrix(model_with(tolerances=tolerances))


def test_a_case_that_makes_an_invalid_model_is_named():
    model = model_with(tolerances={"propellers[0].span_position": 0.5})  # 0.31 x 1.5 is on the span, ...
    case_models(model, case_matrix(model))
    model = model_with(tolerances={"propellers[0].blades": 0.1})  # ... 2.7 blades is not
    with pytest.raises(ClearanceError, match=r"case 'propellers\[0\].blades -10 %': makes an invalid model"):
        case_models(model, case_matrix(model))


def test_cases_run_on_dask_like_serially(tmp_path, monkeypatch):
    # the point function travels to worker processes (it must import there) and gives the same
    # numbers: both run with one BLAS thread (dpflutter.studies.execution)
    from dpflutter.clearance import flutter_clearance
    from dpflutter.studies import execution

    monkeypatch.setattr(execution, "DASK_STARTUP", 0.0)  # a small matrix: use the workers all the same
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["wing"]["elements"] = 2
    data["flight"]["speed_points"] = 40
    model = dpflutter.Model.model_validate(data)
    here = [model.flight.altitude]  # one altitude: a small matrix is enough here
    serial = flutter_clearance(model, 110.0, altitudes=here)
    local = flutter_clearance(model, 110.0, altitudes=here, workers=2, store=tmp_path / "store.sqlite")
    assert local.computed == len({json.dumps(c.changes, sort_keys=True) for c in local.cases})
    assert [r["critical_speed"] for r in local.records] == [r["critical_speed"] for r in serial.records]
    assert [v.passed for v in local.verdicts] == [v.passed for v in serial.verdicts]


def test_clearance_section_is_checked_and_stays_hashable(tmp_path):
    from dpflutter.errors import ModelError

    model = model_with(tolerances={"wing.mass_per_length": 0.1}, altitudes=[0.0])
    assert hash(model) == hash(dpflutter.Model.model_validate(model.model_dump(mode="json")))  # frozen, like every section
    assert model.model_dump(mode="json")["clearance"]["tolerances"] == {"wing.mass_per_length": 0.1}  # a mapping, as written
    text = EXAMPLE.read_text()
    for section, fragment in (("  tolerances: {wing.mass_per_length: 1.5}", "a relative tolerance must be in (0, 1)"),
                              ("  tolerances: {wing.mass_per_length: heavy}", "wing.mass_per_length: must be a number"),
                              ("  altitudes: [0, 30000]", "clearance.altitudes[1]"),
                              ("  mount_elements: 2", "clearance.mount_elements"),
                              ("  colour: red", "unknown key")):
        path = tmp_path / "model.yaml"
        path.write_text(text + f"\nclearance:\n{section}\n")
        with pytest.raises(ModelError) as info:
            dpflutter.load_model(path)
        [line] = info.value.problems
        assert fragment in line and "clearance" in line, line
