"""Design sensitivities against central differences of the whole analysis (issue 11's acceptance)."""

import copy
import json

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

import dpflutter
from dpflutter.analysis import critical_speeds
from dpflutter.cli.app import cli
from dpflutter.errors import StudyError
from dpflutter.model.schema import Model
from dpflutter.sensitivity.onsets import Onset, OnsetSlope, combine
from dpflutter.studies.paths import with_values

#: Tight speed tolerance (m/s) of the finite-difference runs: a 1 % step moves the speeds by
#: 0.05-1.5 m/s, so the analysis' own error (half the tolerance) is below 1e-5 of the difference.
TIGHT = 1e-6
FIELDS = ("wing.torsional_stiffness", "wing.bending_stiffness", "propellers[0].span_position", "propellers[0].nacelle_mass")


@pytest.fixture(scope="module")
def tight_data():
    data = dpflutter.load_model("examples/p2006t.yaml").model_dump(mode="json")
    data["analysis"]["speed_tolerance"] = TIGHT
    return data


def flutter_cli(tmp_path, data, name) -> dict:
    """``dpflutter flutter FILE --json`` on the model ``data`` (the full analysis, every crossing)."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    run = CliRunner().invoke(cli, ["flutter", str(path), "--json"])
    assert run.exit_code == 0, run.output
    return json.loads(run.stdout)


@pytest.mark.parametrize("path", FIELDS)
def test_derivatives_match_central_differences_of_dpflutter_flutter(tmp_path, tight_data, path):
    """Truth: (V(1.01 p) - V(0.99 p)) / (0.02 p) of ``dpflutter flutter`` with a 1e-6 m/s tolerance.

    Agreement within 1 % (issue 11), or, for a speed that does not depend on the field (the
    divergence of this strip-theory wing does not depend on EI: its lift follows twist alone), within
    the differences' own resolution, the tolerance over the step (1e-6 m/s / 0.02 p).
    """
    model = dpflutter.Model.model_validate(tight_data)
    result = dpflutter.sensitivities(model, [path])
    value = result.values[path]
    up = flutter_cli(tmp_path, with_values(tight_data, {path: 1.01 * value}).model_dump(mode="json"), "up")
    down = flutter_cli(tmp_path, with_values(tight_data, {path: 0.99 * value}).model_dump(mode="json"), "down")
    for key in ("flutter_speed", "divergence_speed"):
        numeric = (up[key] - down[key]) / (0.02 * value)
        resolution = TIGHT / (0.02 * value)
        assert abs(result.derivative(path, key) - numeric) <= 0.01 * abs(numeric) + resolution, (key, numeric)


def test_speeds_are_the_analysis_speeds_located_exactly(tight_data):
    """The sensitivities' speeds are the search's onsets put on Re s = 0: within the speed tolerance
    of ``dpflutter.critical_speeds`` (same basis), and equal to a search with a 1e-6 m/s tolerance
    on the same basis to 1e-5 m/s (the located speeds are exact for their basis)."""
    from dpflutter.analysis import Problem, search

    example = dpflutter.load_model("examples/p2006t.yaml")
    s = dpflutter.sensitivities(example, ["wing.torsional_stiffness"])
    default = critical_speeds(example)
    tight = search(Problem(dpflutter.Model.model_validate(tight_data), "coupled", s.result.problem.basis_size)).summary()
    for key in ("critical_speed", "flutter_speed", "divergence_speed"):
        assert abs(s.quantity(key) - default[key]) <= example.analysis.speed_tolerance
        assert abs(s.quantity(key) - tight[key]) <= 1e-5
    assert s.summary()["critical_type"] == default["critical_type"] == "divergence"


def test_kink_of_a_propeller_on_an_element_boundary(tight_data):
    """At 40 % of the semi-span the propeller sits on the boundary of elements 2 and 3, where the
    shape functions are only C0: the speeds have a kink. The derivative is refused, and each
    one-sided derivative matches a one-sided difference of the analysis (step 1e-4, truncation
    ~1e-4 x the curvature: within 2 %)."""
    data = with_values(tight_data, {"propellers[0].span_position": 0.4}).model_dump(mode="json")
    s = dpflutter.sensitivities(dpflutter.Model.model_validate(data), ["propellers[0].span_position"])
    h = 1e-4
    speeds = {d: critical_speeds(with_values(data, {"propellers[0].span_position": 0.4 + d})) for d in (-h, 0.0, h)}
    for key in ("flutter_speed", "divergence_speed"):
        slope = s.slope("propellers[0].span_position", key)
        assert slope.value is None and slope.reason == "kink"
        up = (speeds[h][key] - speeds[0.0][key]) / h
        down = (speeds[0.0][key] - speeds[-h][key]) / h
        assert slope.increase == pytest.approx(up, rel=2e-2) and slope.decrease == pytest.approx(down, rel=2e-2)
    assert any("kink" in w for w in s.warnings)
    assert "propellers[0].span_position" in s.summary()["one_sided"]


def test_flutter_and_divergence_tied_give_one_sided_derivatives(tight_data):
    """Moving the pivot aft lowers flutter (-30 m/s per m) and barely moves divergence: at some offset
    (found by the secant method on the analysis' own speeds) they tie. There the critical speed is
    the minimum of the two, with a kink: for an increasing offset flutter, which falls, is the
    active onset; for a decreasing one divergence."""
    path = "propellers[0].pivot_offset_aft"

    def gap(offset):
        speeds = critical_speeds(with_values(tight_data, {path: offset}))
        return speeds["flutter_speed"] - speeds["divergence_speed"]

    a, b = 0.6, 0.9
    for _ in range(8):
        ga, gb = gap(a), gap(b)
        a, b = b, b - gb * (b - a) / (gb - ga)
        if abs(b - a) < 1e-7:
            break
    data = with_values(tight_data, {path: b, "analysis.speed_tolerance": 1e-3})
    s = dpflutter.sensitivities(data, [path])
    assert abs(s.quantity("flutter_speed") - s.quantity("divergence_speed")) < 1e-3
    crit = s.slope(path, "critical_speed")
    flutter, divergence = s.derivative(path, "flutter_speed"), s.derivative(path, "divergence_speed")
    assert crit.value is None and crit.reason == "switch"
    assert flutter < divergence
    assert crit.increase == pytest.approx(flutter) and crit.active_increase.startswith("flutter")
    assert crit.decrease == pytest.approx(divergence) and crit.active_decrease.startswith("divergence")
    assert any("critical_speed: two onsets" in w for w in s.warnings)


def test_combine_picks_the_onset_that_becomes_lowest_on_each_side():
    """min(V1, V2) at a tie: for dp > 0 the least slope, for dp < 0 the largest (a V-shaped kink)."""
    def onset(name):
        return Onset("flutter", None, None, name)

    falling = (onset("a"), OnsetSlope(-2.0, 0.1, (-2.0, -2.0), (0.1, 0.1)))
    rising = (onset("b"), OnsetSlope(3.0, 0.2, (3.0, 3.0), (0.2, 0.2)))
    both = combine([falling, rising], "speed")
    assert (both.value, both.increase, both.decrease) == (None, -2.0, 3.0)
    assert (both.active_increase, both.active_decrease) == ("flutter (a)", "flutter (b)")
    freq = combine([falling, rising], "frequency_hz")
    assert (freq.increase, freq.decrease) == (0.1, 0.2)
    alone = combine([falling], "speed")
    assert alone.value == alone.increase == alone.decrease == -2.0
    assert combine([], "speed").reason == "no onset"


def test_unknown_or_integer_fields_are_refused_before_any_work():
    example = dpflutter.load_model("examples/p2006t.yaml")
    with pytest.raises(StudyError, match="wing.elements: is a whole number"):
        dpflutter.sensitivities(example, ["wing.torsional_stiffness", "wing.elements"])
    with pytest.raises(StudyError, match="no such field"):
        dpflutter.sensitivities(example, ["propellers[1].span_position"])


def test_no_onset_and_instability_at_zero_have_no_derivative(tight_data):
    """Up to 100 m/s the example has no onset: every derivative is None ("no onset")."""
    data = with_values(tight_data, {"flight.speed_range[1]": 100.0})
    s = dpflutter.sensitivities(data, ["wing.torsional_stiffness"])
    assert s.quantity("critical_speed") is None
    assert all(v is None for v in s.summary()["derivatives"]["wing.torsional_stiffness"].values())
    assert s.slope("wing.torsional_stiffness", "flutter_speed").reason == "no onset"
    assert np.isfinite(s.values["wing.torsional_stiffness"])


def test_position_derivative_on_a_stiff_full_order_wing():
    """Regression (benchmarks/sensitivities_vs_differences.py --seed 2, variant 5): a HALE variant
    whose flutter speed moves 1.74 m/s per unit span position of its third propeller. Differencing
    whole state matrices, A = M^-1 ..., gave 1.771 (1.8 % off): the inverse's curvature, large in
    the stiff high modes (||A|| ~ 4e8 1/s^2), against a low root's small derivative. Differenced
    as systems and made exact in M^-1 (SecondOrderSystem.state_derivative), the error is the
    matrices' own curvature times the 1e-7 step. Truth: central differences of the search with a
    1e-4 step at the model's 1e-6 m/s tolerance (resolution 5e-3 m/s per unit, 0.3 %; curvature
    ~h^2 V''' / 6, far below it); checked to 0.5 %.
    """
    model = dpflutter.load_model("tests/data/sensitivity/hale_propeller_position.yaml")
    path = "propellers[2].span_position"
    s = dpflutter.sensitivities(model, [path])
    data, p, h = model.model_dump(mode="json"), s.values[path], 1e-4
    up, down = (critical_speeds(with_values(data, {path: p + d}))["flutter_speed"] for d in (h, -h))
    numeric = (up - down) / (2 * h)
    assert abs(s.derivative(path, "flutter_speed") - numeric) <= 5e-3 * abs(numeric), numeric


def test_semi_span_of_a_wing_with_rigid_components():
    """The HALE wing eliminates its rigid law components exactly; a change of semi-span moves the
    constraint matrix, and the pivoted QR then kept other DOFs (a tie of equal column norms), so
    the field was refused ("changes the model's coordinates") and ``--all`` failed on the bundled
    example. Put in the problem's selection (coupling.system.in_selection_of), the derivative
    exists. Truths: central differences of the search (1e-3 relative step, 1e-6 m/s tolerance:
    resolution 3e-5 m/s per m), to 1 %; and the divergence of a uniform strip-theory wing,
    q_D = (pi/2)^2 GJ / (e c a l^2) (Bisplinghoff, Ashley & Halfman, *Aeroelasticity*, sec. 8-2),
    so V_D ~ 1/l: elasticity -1, to 1e-3.
    """
    data = dpflutter.load_model("examples/hale.yaml").model_dump(mode="json")
    data["analysis"]["speed_tolerance"] = TIGHT
    model = dpflutter.Model.model_validate(data)
    path = "wing.semi_span"
    s = dpflutter.sensitivities(model, [path])
    assert abs(s.elasticity(path, "divergence_speed") + 1.0) < 1e-3
    p = s.values[path]
    h = 1e-3 * p
    up, down = (critical_speeds(with_values(data, {path: p + d})) for d in (h, -h))
    for key in ("flutter_speed", "divergence_speed"):
        numeric = (up[key] - down[key]) / (2 * h)
        assert abs(s.derivative(path, key) - numeric) <= 0.01 * abs(numeric), (key, numeric)


def test_an_onset_at_zero_speed_is_not_reported_where_nothing_grows_at_rest():
    """Regression (benchmarks/sensitivities_vs_differences.py --seed 9 --modified-strip, variant 35):
    a root of this Goland variant grew from 0 m/s as assembled, the non-symmetric element's
    artefact, and the flutter speed was reported at 0 m/s. The state matrix at rest has that growth
    removed (no root grows at rest), so the flutter is the physics', away from 0, and it has a
    derivative that agrees with central differences of the critical speeds."""
    model = dpflutter.load_model("tests/data/sensitivity/goland_onset_at_zero.yaml")
    speed = critical_speeds(model)["flutter_speed"]
    assert speed > 100.0
    s = dpflutter.sensitivities(model, ["wing.elastic_axis"])
    slope = s.derivative("wing.elastic_axis", "flutter_speed")
    step = 1e-4
    data = model.model_dump(mode="json")
    speeds = []
    for sign in (1, -1):
        changed = copy.deepcopy(data)
        changed["wing"]["elastic_axis"] += sign * step
        speeds.append(critical_speeds(Model.model_validate(changed))["flutter_speed"])
    assert slope == pytest.approx((speeds[0] - speeds[1]) / (2 * step), rel=1e-2)


def test_a_refused_field_stops_the_call_or_is_left_out_when_asked(refuse_field):
    """A field with no derivative raises, as before; with skip_refused (``--all``) it is left out
    with its reason and a warning, and the other fields' derivatives are those of a call without it."""
    model = dpflutter.load_model("examples/p2006t.yaml")
    kept = ["wing.torsional_stiffness", "propellers[0].nacelle_mass"]
    alone = dpflutter.sensitivities(model, kept)
    message = refuse_field("wing.semi_span")
    with pytest.raises(StudyError, match="changes the model's coordinates"):
        dpflutter.sensitivities(model, [kept[0], "wing.semi_span", kept[1]])
    s = dpflutter.sensitivities(model, [kept[0], "wing.semi_span", kept[1]], skip_refused=True)
    assert s.refused == {"wing.semi_span": message} and list(s.values) == kept
    assert s.summary()["refused"] == {"wing.semi_span": message}
    assert any(w.startswith("left out, no derivative: wing.semi_span:") for w in s.warnings)
    for path in kept:
        assert s.derivative(path, "critical_speed") == alone.derivative(path, "critical_speed")
