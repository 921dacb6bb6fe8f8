"""``dpflutter clearance`` on the bundled example: the issue's acceptance criteria, each against an
independent run of ``dpflutter flutter`` on the model file with the case's changes applied.

Equalities are to 1e-12 relative, not to the bit: every case runs with one BLAS thread (the
study machinery pins it), ``dpflutter flutter`` with one thread for small problems (so the
example is in fact bit-identical); on larger models the summation order, and only it, may differ.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

import dpflutter
from dpflutter.model.atmosphere import density
from dpflutter.studies.paths import apply_changes

from example_case import DIVE_SPEED, EXAMPLE, run_cli


def flutter_json(path):
    result = run_cli("flutter", path, "--json")
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_required_speed_and_consistent_verdicts(example_run):
    data = example_run.data
    model = dpflutter.load_model(EXAMPLE)
    assert data["required_speed"] == pytest.approx(1.2 * DIVE_SPEED, rel=1e-15)  # 132 m/s, 14 CFR 23.629(c)
    assert data["speed_measure"] == "EAS" and data["factor"] == 1.2
    tolerance = model.analysis.speed_tolerance
    for case in data["cases"]:
        assert case["required_speed"] == pytest.approx(data["required_speed"], rel=1e-15)  # failure factor defaults to 1.2
        if case["critical_speed"] is None:
            assert case["margin"] is None and case["passed"]
            continue
        assert case["margin"] == pytest.approx(case["critical_speed"] / case["required_speed"] - 1, rel=1e-12)
        free = case["critical_speed_tas"] - tolerance >= case["required_speed_tas"]
        assert case["passed"] == free, case["name"]
        # EAS = TAS sqrt(rho / rho0): ISA at the model's 2440 m, and 1.225 kg/m^3 at sea level (ISO 2533, 4 digits)
        assert case["density"] == pytest.approx(density(model.flight.altitude), rel=1e-15)
        assert case["critical_speed"] == pytest.approx(case["critical_speed_tas"] * math.sqrt(case["density"] / 1.225), rel=1e-4)
    assert data["passed"] == all(c["passed"] for c in data["cases"])
    assert example_run.exit_code == (0 if data["passed"] else 1)
    worst = min(data["cases"], key=lambda c: (c["passed"], math.inf if c["margin"] is None else c["margin"]))
    assert data["governing_case"] == worst["name"]


def test_nominal_case_equals_dpflutter_flutter(example_run):
    nominal = example_run.data["cases"][0]
    assert nominal["name"] == "nominal" and nominal["changes"] == {}
    direct = flutter_json(EXAMPLE)
    assert nominal["critical_speed_tas"] == pytest.approx(direct["critical_speed"], rel=1e-12)
    assert nominal["critical_type"] == direct["critical_type"] and nominal["critical_mode"] == direct["critical_mode"]
    assert nominal["flutter_speed_tas"] == pytest.approx(direct["flutter_speed"], rel=1e-12)
    assert nominal["divergence_speed_tas"] == pytest.approx(direct["divergence_speed"], rel=1e-12)


def test_mount_cases_for_the_propeller(example_run):
    names = [c["name"] for c in example_run.data["cases"]]
    for label in ("pitch mount stiffness 50 %", "yaw mount stiffness 50 %", "pitch and yaw mount stiffness 50 %",
                  "minimum mount damping 0", "failed mount element (pitch)", "failed mount element (yaw)"):
        assert f"propellers[0]: {label}" in names


def test_every_case_is_reproduced_from_its_changes(example_run, tmp_path):
    raw = yaml.safe_load(EXAMPLE.read_text())  # the model file as written, not the validated dump
    for i, case in enumerate(example_run.data["cases"]):
        path = tmp_path / f"case{i}.yaml"
        path.write_text(json.dumps(apply_changes(raw, case["changes"])))  # JSON is YAML; floats round-trip exactly
        direct = flutter_json(path)
        for key, theirs in (("critical_speed_tas", "critical_speed"), ("flutter_speed_tas", "flutter_speed"),
                            ("divergence_speed_tas", "divergence_speed"), ("critical_frequency_hz", "critical_frequency_hz")):
            assert case[key] == pytest.approx(direct[theirs], rel=1e-12), (case["name"], key)
        assert (case["critical_type"], case["critical_mode"]) == (direct["critical_type"], direct["critical_mode"]), case["name"]


def test_resume_from_the_store_and_true_airspeed(example_run):
    # the same matrix again from the store: nothing is computed, and in TAS the same critical speeds clear
    result = run_cli("clearance", EXAMPLE, "--dive-speed", DIVE_SPEED, "--altitudes", "2440", "--speed-measure", "tas", "--json",
                     "--store", example_run.store, "--no-progress")
    data = json.loads(result.stdout)
    unique = {json.dumps(c["changes"], sort_keys=True) for c in data["cases"]}  # failed elements = 50 % cases here
    assert data["computed"] == 0 and data["reused"] == len(unique) == len(data["cases"]) - 2
    eas = {c["name"]: c for c in example_run.data["cases"]}
    for case in data["cases"]:
        assert case["critical_speed"] == case["critical_speed_tas"] == eas[case["name"]]["critical_speed_tas"]
    assert result.exit_code == (0 if data["passed"] else 1)


def test_netcdf_is_readable_without_dpflutter(example_run):
    from scipy.io import netcdf_file

    with netcdf_file(example_run.netcdf, mmap=False) as f:
        names = [b"".join(row).decode() for row in f.variables["case_name"].data]
        margin = f.variables["margin"].data.copy()
        required = f.variables["required_speed"].data.copy()
        units = f.variables["required_speed"].units.decode()
    cases = example_run.data["cases"]
    assert names == [c["name"] for c in cases] and units == "m/s"
    for m, r, case in zip(margin, required, cases):
        assert r == case["required_speed"]
        assert (math.isnan(m) and case["margin"] is None) or m == case["margin"]


def test_bad_input_is_one_line_exit_2(tmp_path):
    result = run_cli("clearance", EXAMPLE)
    assert result.exit_code == 2 and result.stderr.strip().startswith("error: no dive speed")
    short = tmp_path / "short.yaml"
    short.write_text(EXAMPLE.read_text().replace("speed_range: [10, 300]", "speed_range: [10, 140]"))
    result = run_cli("clearance", short, "--dive-speed", DIVE_SPEED)
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 2 and len(lines) == 1 and lines[0].startswith("error: flight.speed_range")
    result = run_cli("clearance", EXAMPLE, "--dive-speed", DIVE_SPEED, "--altitudes", "0:1")
    assert result.exit_code == 2 and "expected start:stop:count" in result.stderr


def test_damping_margin_reads_the_flutter_curves(example_run):
    # from the store: the damping rule needs no new analysis; its highest g is that of the
    # tracked modes of `dpflutter flutter` over the sweep up to V_D (TAS), V_D interpolated
    result = run_cli("clearance", EXAMPLE, "--dive-speed", DIVE_SPEED, "--altitudes", "2440", "--damping-margin", "0.001", "--json",
                     "--store", example_run.store, "--no-progress")
    data = json.loads(result.stdout)
    assert data["computed"] == 0 and data["damping_margin"] == 0.001
    nominal = data["cases"][0]
    curves = dpflutter.analyze(dpflutter.load_model(EXAMPLE))
    dive_tas = DIVE_SPEED * math.sqrt(1.2250 / nominal["density"])
    inside = curves.speeds <= dive_tas
    g = curves.g.max(axis=1)
    expected = max(g[inside].max(), float(np.interp(dive_tas, curves.speeds, g)))
    assert nominal["damping"]["highest_g"] == pytest.approx(expected, rel=1e-3)  # rho0 to 5 digits above
    for case in data["cases"]:
        speed_ok = case["critical_speed_tas"] - 0.01 >= case["required_speed_tas"]
        assert case["passed"] == (speed_ok and case["damping"]["highest_g"] <= -0.001)


def test_an_instability_below_the_sweep_is_not_cleared(tmp_path):
    # the speed range says where to tabulate, not where an instability may be: the
    # example diverges at 147.6 m/s TAS whatever range it is swept over
    path = tmp_path / "high.yaml"
    path.write_text(EXAMPLE.read_text().replace("speed_range: [10, 300]", "speed_range: [160, 300]")
                    + "clearance:\n  tolerances: {}\n")  # the nominal and mount cases are enough here
    result = run_cli("clearance", path, "--dive-speed", DIVE_SPEED, "--speed-measure", "TAS", "--altitudes", "2440", "--json",
                     "--no-progress")
    nominal = json.loads(result.stdout)["cases"][0]
    # another grid brackets the crossing differently: the same speed within the refinement tolerance
    tolerance = dpflutter.load_model(EXAMPLE).analysis.speed_tolerance
    assert nominal["critical_speed_tas"] == pytest.approx(flutter_json(EXAMPLE)["critical_speed"], abs=tolerance)
    assert nominal["critical_type"] == "divergence" and nominal["passed"]  # 147.6 > 132 m/s TAS: above, yet found
    result = run_cli("clearance", path, "--dive-speed", 125.0, "--speed-measure", "TAS", "--altitudes", "2440", "--json",
                     "--no-progress")
    assert not json.loads(result.stdout)["cases"][0]["passed"] and result.exit_code == 1  # 1.2 x 125 = 150 > 147.6
