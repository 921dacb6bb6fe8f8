"""The OpenMDAO component: outputs equal the CLI's, partials and totals agree with differences of run_model."""

import json

import numpy as np
import openmdao.api as om
import pytest
from click.testing import CliRunner

import dpflutter
from dpflutter.cli.app import cli
from dpflutter.mdo import FlutterComponent, input_name, openmdao_units

EXAMPLE = "examples/p2006t.yaml"
FIELDS = ["wing.torsional_stiffness", "propellers[0].span_position", "propellers[0].nacelle_mass", "wing.bending_stiffness[1]"]
OUTPUTS = ("critical_speed", "flutter_speed", "divergence_speed", "flutter_frequency", "damping_ks")
#: Required speed of the damping constraint, below the example's onsets (147.6 m/s divergence).
REQUIRED = 140.0


def problem(fields=FIELDS, model=EXAMPLE, **options) -> om.Problem:
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("flutter", FlutterComponent(model=model, inputs=fields, required_speed=REQUIRED, **options),
                             promotes=["*"])
    prob.setup()
    prob.run_model()
    return prob


@pytest.fixture(scope="module")
def prob():
    return problem()


def test_inputs_are_named_by_path_with_units(prob):
    assert input_name("propellers[0].span_position") == "propellers:0:span_position"
    assert input_name("wing.bending_stiffness[1]") == "wing:bending_stiffness:1"
    units = {name: meta["units"] for name, meta in prob.model.flutter.list_inputs(units=True, out_stream=None, prom_name=True)}
    assert units["wing:torsional_stiffness"] == "N*m**2" and units["propellers:0:nacelle_mass"] == "kg"
    assert units["propellers:0:span_position"] is None  # a fraction of the semi-span
    assert openmdao_units("kg/m^3") == "kg/m**3" and openmdao_units("rev/min") == "rpm" and openmdao_units("-") is None


def test_outputs_equal_the_cli(prob):
    """Same numbers as ``dpflutter sensitivities --json`` (the same computation), and within the
    speed tolerance of ``dpflutter flutter`` (the full analysis)."""
    args = ["sensitivities", EXAMPLE, "--json"] + [a for p in FIELDS for a in ("--param", p)]
    cli_out = json.loads(CliRunner().invoke(cli, args).stdout)
    flutter_out = json.loads(CliRunner().invoke(cli, ["flutter", EXAMPLE, "--json"]).stdout)
    tolerance = dpflutter.load_model(EXAMPLE).analysis.speed_tolerance
    for name, key in [("critical_speed", "critical_speed"), ("flutter_speed", "flutter_speed"),
                      ("divergence_speed", "divergence_speed"), ("flutter_frequency", "flutter_frequency_hz")]:
        assert prob[name][0] == cli_out[key]
        assert abs(prob[name][0] - flutter_out[key]) <= (tolerance if "speed" in name else 1e-3 * flutter_out[key])
    for path in FIELDS:
        partial = prob.compute_totals("flutter_speed", input_name(path))[("flutter_speed", input_name(path))]
        assert partial[0, 0] == pytest.approx(cli_out["derivatives"][path]["flutter_speed"], rel=1e-12)


def test_compute_totals_match_central_differences_of_run_model(prob):
    """Truth: (y(x (1 + h)) - y(x (1 - h))) / (2 h x) of run_model, h = 1e-4: truncation ~h^2 x the
    curvature (1.2e-4 relative for the KS of the P2006T, whose many near-neutral roots make it the
    most curved output; converging to the analytic value as h falls, 1e-7 at h = 1e-5), the located
    speeds' own error at rounding. Agreement within 1e-3 of the derivative, or, for an output the
    field does not move (divergence and EI), within 1e-6 of the output per 100 % of the field."""
    totals = prob.compute_totals(list(OUTPUTS), [input_name(p) for p in FIELDS])
    h = 1e-4
    for path in FIELDS:
        name = input_name(path)
        x = float(prob[name][0])
        values = {}
        for sign in (1, -1):
            prob[name] = x * (1 + sign * h)
            prob.run_model()
            values[sign] = {o: float(prob[o][0]) for o in OUTPUTS}
        prob[name] = x
        prob.run_model()
        for output in OUTPUTS:
            numeric = (values[1][output] - values[-1][output]) / (2 * h * x)
            analytic = totals[(output, name)][0, 0]
            floor = 1e-6 * abs(float(prob[output][0])) / abs(x)
            assert abs(analytic - numeric) <= 1e-3 * abs(numeric) + floor, (output, path, analytic, numeric)


def test_check_partials_agrees():
    """OpenMDAO's own check (central differences, relative step 1e-4) on the six-propeller layout's
    mount frequencies, where the damping constraint is active (KS near 0): same criterion as above."""
    import sys

    sys.path.insert(0, "benchmarks")
    from run import distributed

    base = distributed(dpflutter.load_model(EXAMPLE), 6)
    fields = ["propellers[0].pitch_frequency", "propellers[4].pitch_frequency", "propellers[2].yaw_frequency"]
    prob = problem(fields, base)
    data = prob.check_partials(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    for (output, name), entry in data["flutter"].items():
        analytic, numeric = entry["J_fwd"][0, 0], entry["J_fd"][0, 0]
        floor = 1e-6 * abs(float(prob[output][0])) / abs(float(prob[name][0]))
        assert abs(analytic - numeric) <= 1e-3 * abs(numeric) + floor, (output, name, analytic, numeric)


def test_check_partials_agrees_for_a_field_that_moves_the_constraints():
    """The HALE wing eliminates its rigid law components; its semi-span moves the constraint
    matrix, and the pivoted QR's choice of kept DOFs flips with the smallest change (a tie). The
    component keeps the initial design's basis and, since this test was written, its choice of
    coordinates (Problem.coordinates_of): before, every design's own choice was projected on the
    initial modes with mismatched rows, and the derivative was refused ("changes the model's
    coordinates"). OpenMDAO's central differences (relative step 1e-4) to 1e-4: measured 6e-8."""
    model = dpflutter.load_model("examples/hale.yaml")
    prob = problem(["wing.semi_span"], model)
    data = prob.check_partials(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    for (output, name), entry in data["flutter"].items():
        analytic, numeric = entry["J_fwd"][0, 0], entry["J_fd"][0, 0]
        assert abs(analytic - numeric) <= 1e-4 * abs(numeric), (output, name, analytic, numeric)


def test_damping_constraint_sees_flutter_below_the_required_speed():
    """KS > 0 exactly when some root grows below the required speed: with mounts softened to 5 Hz
    the whirl flutter of the six-propeller layout falls to 74 m/s (< 140): KS > 0; stiff mounts
    (12 Hz) keep it above: KS < 0 (the layout diverges at 148 m/s, above the required speed)."""
    import sys

    sys.path.insert(0, "benchmarks")
    from run import distributed
    from dpflutter.studies.paths import with_values

    base = distributed(dpflutter.load_model(EXAMPLE), 6).model_dump(mode="json")
    for frequency, unstable in ((5.0, True), (12.0, False)):
        model = with_values(base, {f"propellers[{i}].{k}_frequency": frequency for i in range(6) for k in ("pitch", "yaw")})
        prob = problem(["wing.torsional_stiffness"], model)
        assert (prob["damping_ks"][0] > 0) == unstable
        assert (prob["critical_speed"][0] < REQUIRED) == unstable


def test_invalid_point_is_an_analysis_error(prob):
    prob["propellers:0:span_position"] = 1.5
    with pytest.raises(om.AnalysisError, match="span_position"):
        prob.run_model()
    prob["propellers:0:span_position"] = 0.31
    prob.run_model()
    assert np.isfinite(prob["critical_speed"][0])


def test_a_trial_point_is_not_differentiated():
    """A driver's line search evaluates outputs only: the component then builds no field slope
    and no derivative; asked for partials at the same point, it adds them without changing the
    outputs (the same search, the same onsets and roots)."""
    prob = problem(fields=FIELDS[:1])
    point = prob.model.flutter._cache[1]
    assert point.values is not None and point.slopes is None and point.partials is None
    before = {name: prob[name][0] for name in OUTPUTS}
    prob.compute_totals("damping_ks", input_name(FIELDS[0]))
    assert prob.model.flutter._cache[1] is point and point.partials is not None
    assert {name: prob[name][0] for name in OUTPUTS} == before
