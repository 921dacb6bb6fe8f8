"""Answers a designer can act on (issue 10): no hidden instability, modes named from their shapes."""

import copy

import numpy as np
import pytest

from dpflutter import analyze, critical_speeds, load_model
from dpflutter.analysis import Problem, solve
from dpflutter.coupling.participation import participation_basis
from dpflutter.model.load import model_from_data
from dpflutter.model.schema import Model

P2006T = "examples/p2006t.yaml"
GOLAND = "examples/goland.yaml"
STAND_INS = {"axial_stiffness": 1e12, "shear_stiffness": 1e12, "chordwise_bending_stiffness": 1e12}


def variant(path, wing=None, flight=None, **top):
    data = load_model(path).model_dump(mode="json")
    data["wing"].update(wing or {})
    data["flight"].update(flight or {})
    data.update(top)
    return Model.model_validate(data)


def test_an_instability_below_the_range_is_the_critical_speed():
    # The same wing, tabulated from 160 m/s: its divergence at 147.6 m/s is still found (tracking
    # starts at 0 m/s whatever the range), reported as below the range, and critical.
    full = analyze(load_model(P2006T))
    high = analyze(variant(P2006T, flight={"speed_range": [160.0, 300.0]}))
    assert high.critical_type == "divergence"
    assert abs(high.critical_speed - full.critical_speed) <= 2 * full_tolerance(full)
    assert high.summary()["critical_below_range"] is True
    assert high.summary()["crossings"][0]["below_range"] is True
    assert any("below the requested range" in w for w in high.warnings)
    assert high.speeds[0] == 160.0  # tabulated where asked


def full_tolerance(result):
    return 0.01  # analysis.speed_tolerance of the example


#: Found by hypothesis (issue 10): a very flexible 1-element wing, GJ = 1050 N m^2 over 14.7 m.
ONE_ELEMENT = {
    "flight": {"density": 0.870106, "speed_range": [0.0, 72.927], "speed_points": 3},
    "wing": {"semi_span": 14.7173, "elements": 1, "chord": 1.1, "elastic_axis": 0.501207,
             "center_of_gravity": 0.562436, "mass_per_length": [68.9604, 12.9974], "radius_of_gyration": 0.189145,
             "aerodynamic_center": 0.254751,
             "stiffness_matrix": [[7852050.0, 0, 0, 0, 0, 0], [0, 320607.0, 0, 0, 0, 0], [0, 0, 62754.1, 0, 0, 0],
                                  [0, 0, 0, 1049.98, 0, 0], [0, 0, 0, 0, 1000.0, 0], [0, 0, 0, 0, 0, 51995.4]],
             "point_masses": [{"span_position": 0.930414, "mass": 0.15}]},
    "propellers": [],
}


def one_element(elements=1):
    data = copy.deepcopy(ONE_ELEMENT)
    data["wing"]["elements"] = elements
    return model_from_data(data)


def test_the_one_element_model_is_never_called_stable():
    # As discretised (1 element) a mode grows from 0+ m/s: the model is unstable at the lowest
    # speed, reported within the speed tolerance of 0 m/s with the warning that names the discretisation.
    result = analyze(one_element())
    assert result.critical_speed is not None and result.critical_speed <= 0.01
    assert any("grows from 0+ m/s" in w and "discretisation" in w for w in result.warnings)


def test_growth_from_rest_is_told_by_the_damping_slope_at_rest():
    # Where a root is undamped at rest, its growth is first seen where it exceeds the rounding
    # level, which may be several tolerances above 0 m/s: the warning asks the root's own damping
    # slope at 0 m/s (first-order perturbation) instead of the onset's speed. The 1-element wing's
    # onset rises at once. The P2006T's wing-only flutter (177 m/s) is a root that air damps at
    # first: given as a crossing at its root and vector at rest, where the function surely finds
    # it (undamped within rounding there), its slope is -0.036 1/s per m/s, and it does not grow from rest.
    from dataclasses import replace

    from dpflutter.analysis.findings import grows_from_rest

    one = analyze(one_element())
    assert grows_from_rest(one.problem, one.flutter)
    wing = analyze(load_model(P2006T), "wing-only")
    assert wing.flutter is not None and wing.flutter.speed > 100.0
    rest = wing.problem.start
    at_rest = replace(wing.flutter, frequency_hz=rest.roots[wing.flutter.mode].imag / (2 * np.pi),
                      vector=rest.vectors[:, wing.flutter.mode])
    assert not grows_from_rest(wing.problem, at_rest)
    assert not any("grows from 0+" in w for w in wing.warnings)


def test_the_one_element_growth_is_the_discretisation_and_its_physics_is_torsional():
    # Physics of these data: strip-theory divergence of a uniform clamped wing,
    # q_D = (pi / 2L)^2 GJ / (a0 c e) (Hodges & Pierce sec. 3.1), U_D = sqrt(2 q_D / rho) = 3.84 m/s,
    # and bending-torsion flutter just below it. Refined meshes converge to that and show no
    # growth at all below 1 m/s: the 1-element growth from 0+ is the non-symmetric element's
    # (aerodynamic damping is dissipative at V -> 0), not the physics. (Four elements have an
    # artefact of their own: a pair of near-coincident 11th and 12th chordwise bending modes at
    # 21 Hz that grows at rest, g = 9e-3, as assembled; the state matrix at rest has that growth
    # removed in its eigenbasis, so four elements show the physics too, on both paths.)
    w = ONE_ELEMENT["wing"]
    e = (w["elastic_axis"] - w["aerodynamic_center"]) * w["chord"]
    q_d = (np.pi / (2 * w["semi_span"])) ** 2 * 1049.98 / (2 * np.pi * w["chord"] * e)
    exact = np.sqrt(2 * q_d / ONE_ELEMENT["flight"]["density"])
    one = analyze(one_element())
    assert abs(one.divergence.speed / exact - 1) < 0.03  # 1 element: 1.7 % below
    for elements in (8, 16):
        result = analyze(one_element(elements))
        assert abs(result.divergence.speed / exact - 1) < 3e-3, elements
        assert result.critical_type == "flutter" and 0.9 * exact < result.critical_speed < result.divergence.speed
        assert not any(c.onset and c.speed < 1.0 for c in result.crossings)
        assert not any("discretisation" in w for w in result.warnings)
    four = analyze(one_element(4))
    assert four.critical_speed == critical_speeds(one_element(4))["critical_speed"]
    assert four.critical_type == "flutter" and 0.9 * exact < four.critical_speed < four.divergence.speed
    assert not any(c.onset and c.speed < 1.0 for c in four.crossings)


def test_a_growing_mode_beyond_the_tracked_ones_is_not_hidden():
    """Goland's flutter mode is its first torsion (11.0 Hz at the onset, 137.3 m/s). Tracking only
    the first mode (first bending), the tracked root never grows; the certified search counts every
    root of the spectrum, tracked or not, so the sweep alone and the analysis both report the
    flutter at the default's speed, the same number."""
    data = load_model(GOLAND).model_dump(mode="json")
    data["analysis"]["tracked_modes"] = 1
    narrow = Model.model_validate(data)
    default = analyze(load_model(GOLAND))
    assert abs(default.critical_speed - 137.29) < 0.01
    for answer in (solve(Problem(narrow, "coupled")), analyze(narrow)):
        assert answer.critical_type == "flutter"
        assert abs(answer.critical_speed - default.critical_speed) <= 0.01
        assert answer.flutter.frequency_hz == pytest.approx(11.04, abs=0.01)


def test_six_propellers_whose_lowest_roots_are_mount_modes_show_their_torsion_flutter():
    """A random six-propeller variant: its ten lowest roots are mostly the propellers' mount modes,
    and the flutter of the first torsion with two propellers' pitch (137.5 m/s) lay beyond them, so
    a divergence at 168.1 m/s was reported as critical. Truth: the full sweep with 40 tracked modes.
    The study's search and the analysis now both track 20 and find it."""
    model = load_model("tests/data/hidden_mode_six_propellers.yaml")
    data = model.model_dump(mode="json")
    data["analysis"]["tracked_modes"] = 40
    truth = analyze(Model.model_validate(data))
    assert truth.critical_type == "flutter" and truth.critical_speed < 140.0
    fast = critical_speeds(model)
    full = analyze(model)
    for answer in (fast, full.summary()):
        assert answer["critical_type"] == "flutter"
        assert abs(answer["critical_speed"] - truth.critical_speed) <= 2 * model.analysis.speed_tolerance


@pytest.mark.parametrize("path", [GOLAND, P2006T])
def test_large_stand_in_stiffnesses_give_no_false_growth_warnings(path):
    # EA = GA = edgewise EI = 1e12 (a common stand-in for rigid) makes K ill-conditioned, but the
    # pencil is the rigid beam's: the growth threshold scales with the rounding of the solve.
    default = analyze(load_model(path))
    stiff = analyze(variant(path, wing=STAND_INS))
    assert not any("grows" in w or "discretisation" in w for w in stiff.warnings), stiff.warnings
    assert abs(stiff.critical_speed - default.critical_speed) < 0.05
    assert stiff.critical_type == default.critical_type


def test_goland_flutter_mode_is_first_torsion_and_first_bending():
    result = analyze(load_model(GOLAND))
    shares = result.summary()["critical_participation"]
    top = {item["mode"] for item in shares[:2]}
    assert top == {"1st torsion", "1st bending"}
    assert shares[0]["share"] + shares[1]["share"] > 0.9
    assert "1st torsion" in result.summary()["critical_mode"] and "1st bending" in result.summary()["critical_mode"]


def test_an_isolated_propellers_whirl_mode_is_all_propeller_and_backward():
    summary = analyze(load_model(P2006T), "propellers-only").summary()
    shares = summary["critical_participation"]
    assert all(item["mode"].startswith("prop 0") for item in shares)
    assert sum(item["share"] for item in shares) == pytest.approx(1.0, abs=1e-12)
    assert summary["critical_whirl"] == "backward"
    assert summary["critical_mode"] == "prop 0 backward whirl"


def test_shares_are_positive_and_sum_to_one():
    problem = Problem(load_model(P2006T))
    basis = problem.basis
    rng = np.random.default_rng(3)
    for _ in range(5):
        right, dual = (problem.members @ (rng.normal(size=problem.system.n) + 1j * rng.normal(size=problem.system.n))
                       for _ in range(2))
        shares = basis.shares(right, dual)
        assert np.all(shares >= 0) and shares.sum() == pytest.approx(1.0, abs=1e-12)


def test_a_straight_wings_divergence_is_torsion():
    # Its left eigenvector has no bending part: the bending of the wing under the lift of its twist
    # does not change the angle of attack (strip theory, no sweep), so the root does not depend on
    # the bending stiffness. Truth: the divergence speed does not move when EI changes, and the name
    # says torsion although bending holds most of the right vector's strain energy.
    summary = analyze(load_model(P2006T), "wing-only").summary()
    assert summary["divergence_mode"] == "1st torsion"
    stiffer = analyze(variant(P2006T, wing={"bending_stiffness": 1.4e6}), "wing-only").summary()
    assert abs(stiffer["divergence_speed"] - summary["divergence_speed"]) < 0.02


def test_wing_only_in_vacuo_modes_are_named_by_themselves():
    # Each in-vacuo mode of the clean wing is one member of the basis: 100 % itself.
    model = load_model(P2006T)
    problem = Problem(model, "wing-only")
    names = [p.name for p in problem.mode_participation(problem.vacuum_modes)][:6]
    assert names == list(participation_basis(model, "wing-only").wing_names[:6])


def test_identical_propellers_are_named_by_their_symmetric_and_antisymmetric_combinations():
    # Two identical propellers: their mount modes are near-degenerate; named by pattern, the
    # names do not depend on which one the file lists first.
    def names(order):
        data = load_model(P2006T).model_dump(mode="json")
        prop = data["propellers"][0]
        data["propellers"] = [dict(prop, span_position=s) for s in order]
        result = analyze(Model.model_validate(data), speeds=np.array([10.0, 20.0]))
        return sorted(n for n in result.mode_names if "props 0+1" in n)

    first, swapped = names([0.31, 0.7]), names([0.7, 0.31])
    assert any("symmetric" in n and "antisymmetric" not in n for n in first)
    assert any("antisymmetric" in n for n in first)
    assert first == swapped
