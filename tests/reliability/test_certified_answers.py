"""The default critical speed is never less safe than a brute-force sweep of the full-order model.

Truth: :func:`brute_force.lowest_onset` (every eigenvalue of the full order on a uniform grid, the
first growing speed bisected), which can only miss a hump narrower than its step, so it lies at
or above the true onset. The default path (:func:`dpflutter.critical_speeds`, basis chosen,
certified search) must not be above it by more than the model's speed tolerance. Cases: what
independent checks found non-conservative before the certified search, and random variants of
every family of ``benchmarks/certified_vs_brute.py`` (its figures on 500 variants are in
docs/reliability.md; here a few, on a coarser grid, to keep the suite fast).
"""

from __future__ import annotations

import copy
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import dpflutter
from brute_force import lowest_onset
from dpflutter.analysis import Problem, analyze, critical_speeds

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from certified_vs_brute import FAMILIES, compare, family_variant, non_conservative  # noqa: E402
from fast_vs_full import variants  # noqa: E402

EXAMPLES = ROOT / "examples"
DATA = ROOT / "tests" / "data"


def with_changes(path: Path, **wing) -> dpflutter.Model:
    data = dpflutter.load_model(path).model_dump(mode="json")
    for key, value in wing.items():
        section, _, field = key.partition("__")
        data[section][field] = value
    return dpflutter.Model.model_validate(data)


def test_identical_propellers_diverging_in_pairs():
    # every path reported no instability up to 350 m/s: the pair of real roots left det A's sign alone
    model = dpflutter.load_model(DATA / "certified" / "identical_pair_divergence.yaml")
    answer = critical_speeds(model)
    truth = lowest_onset(Problem(model, "coupled", None), 170.0, 1.0)
    assert answer["critical_type"] == "divergence"
    assert abs(answer["critical_speed"] - truth) <= model.analysis.speed_tolerance
    assert analyze(model).critical_speed == answer["critical_speed"]


def test_a_graze_before_the_onset_on_the_widened_range():
    # a hump from 29.48 to 29.85 m/s (peak g 9e-4) comes before the onset at 30.157 m/s
    model = with_changes(DATA / "fast_search" / "graze_before_onset.yaml", flight__speed_range=[0.0, 150.0])
    truth = lowest_onset(Problem(model, "coupled", None), 31.0, 0.25)  # the hump is 0.37 m/s wide
    assert truth < 29.6
    for answer in (critical_speeds(model)["critical_speed"], analyze(model).critical_speed):
        assert answer <= truth + model.analysis.speed_tolerance


@pytest.mark.parametrize("path, physical, stand_in", [
    (EXAMPLES / "goland.yaml", {}, {"wing__chordwise_bending_stiffness": 1.0e15}),
    (EXAMPLES / "goland.yaml", {"analysis__reduced_modes": "full"},
     {"wing__chordwise_bending_stiffness": 1.0e15, "analysis__reduced_modes": "full"}),
    (EXAMPLES / "hale.yaml", {"wing__elements": 4}, {"wing__elements": 4, "wing__chordwise_bending_stiffness": 1.0e15}),
    (EXAMPLES / "hale.yaml", {"analysis__reduced_modes": "full"},
     {"wing__chordwise_bending_stiffness": 1.0e15, "analysis__reduced_modes": "full"}),
])
def test_stand_in_stiffness_gives_the_physical_critical_speed(path, physical, stand_in):
    # a 1e15 chordwise stiffness raised eps ||A|| and hid the low roots' growth (+8 to +11 %);
    # each root's own error bound does not: the same answer as the physical value
    base, stiff = with_changes(path, **physical), with_changes(path, **stand_in)
    a, b = critical_speeds(base), critical_speeds(stiff)
    assert a["critical_type"] == b["critical_type"]
    assert abs(a["critical_speed"] - b["critical_speed"]) <= base.analysis.speed_tolerance


def test_every_command_gives_one_answer_on_a_model_with_nearly_coincident_modes():
    # the P2006T with its c.g. at 64 % chord: two torsion modes at 113.75 Hz became a growing
    # pair at rest (critical 0.00 m/s from `flutter`, 147.59 m/s from `sensitivities`)
    model = with_changes(EXAMPLES / "p2006t.yaml", wing__center_of_gravity=0.643)
    fast = critical_speeds(model)
    full = analyze(model)
    sens = dpflutter.sensitivities(model, ["wing.torsional_stiffness"]).summary()
    study = dpflutter.sweep(model, {"wing.torsional_stiffness": [model.wing.torsional_stiffness]}).to_dataframe()
    assert fast["critical_type"] == "divergence" and abs(fast["critical_speed"] - 147.59) <= 0.01 * 147.59
    for value in (full.critical_speed, sens["critical_speed"], float(study["critical_speed"].iloc[0])):
        assert value == pytest.approx(fast["critical_speed"], abs=model.analysis.speed_tolerance)
    limit = full.problem.frequency_limit / (2 * np.pi)
    assert all(c.frequency_hz <= limit for c in full.crossings)


def test_the_answer_does_not_depend_on_the_speed_tolerance_beyond_it():
    # the Goland wing on the modified strip reported 1.28 m/s at tolerance 1e-6 (an 8,895 Hz
    # beam mode, far beyond strip theory's range): at both tolerances the physical flutter
    model = with_changes(EXAMPLES / "goland.yaml", wing__aerodynamic_model="modified-strip")
    fine = with_changes(EXAMPLES / "goland.yaml", wing__aerodynamic_model="modified-strip", analysis__speed_tolerance=1e-6)
    a, b = critical_speeds(model), critical_speeds(fine)
    assert a["critical_type"] == b["critical_type"] == "flutter" and a["critical_speed"] > 100.0
    assert abs(a["critical_speed"] - b["critical_speed"]) <= model.analysis.speed_tolerance


@pytest.mark.parametrize("family", FAMILIES)
def test_random_variants_are_never_less_safe_than_brute_force(family):
    # two variants a family (seed 7), brute force on a 2 m/s grid: the figures of the 500-variant
    # runs are in docs/reliability.md
    compared = 0
    for _, _, data, rng in variants(7, 40):
        rng.integers(len(FAMILIES))  # the draw that picks the family in the benchmark
        try:
            model = dpflutter.Model.model_validate(family_variant(family, data, rng))
        except ValueError:
            continue
        if model.wing.elements > 10:
            continue
        answer, truth = compare(model, 2.0)
        assert not non_conservative(answer, truth, model.analysis.speed_tolerance), (answer, truth)
        compared += 1
        if compared == 2:
            break
    assert compared == 2


#: Models a random variant once answered non-conservatively (benchmarks/certified_vs_brute.py), each
#: with what the search lacked; the file's header says more.
REGRESSIONS = {
    # seed 4, hump, variant 24: a pair meets the real axis at 143.6 m/s, diverges at 145.86 m/s and
    # parts again at 152.5 m/s inside the coarse interval 142-162 m/s, complex and stable at both
    # ends; the search answered its 0.013 Hz flutter at 152.51 m/s
    "pair_diverges_between_complex_ends.yaml": "a pair that meets the real axis inside an interval",
    # seed 31, distinct, variant 340: a 14-mode basis confirmed within the whole tolerance on 28
    # modes answered 209.281 m/s against the full order's 209.2705 m/s
    "basis_error_beyond_tolerance.yaml": "the basis spending the whole tolerance",
    # seed 33, stand-in, variant 323: a 201 Hz beam pair grows by 0.07 1/s at 0+ m/s; at exactly 0 m/s
    # the lag states' zero columns inflated its error bound to 27 1/s, so it was not removed (answer
    # 255.69 m/s, growth from 0.001 m/s)
    "standin_growth_hidden_at_rest.yaml": "growth at rest beside the lag states",
    # seed 43, stand-in, variant 434: the root to locate had Re s = 0.47 1/s at the bracket's start,
    # within its own error there but above the interval's threshold: Brent had no bracket (an error)
    "neutral_root_at_bracket_start.yaml": "a root neutral within its error at a bracket's start",
    # seed 91, stand-in, variant 13: a 14-mode basis answered 196.576 m/s against the full order's
    # 196.428 m/s; the check of the basis on the full order used the global rounding level, which the
    # stand-in raises above the full order's whirl root's growth (0.0016 1/s at 196.476 m/s)
    "standin_basis_checked_at_global_rounding.yaml": "a basis checked against a global rounding level",
    # benchmarks/run.py's 6-propeller wing: a 16-mode basis answered 103.649 m/s, confirmed on the full
    # order for its own root; the full order's other whirl root grows from 103.628 m/s, between the
    # check for growing roots (10 tolerances below the answer) and the answer
    "identical_whirl_roots_within_the_bracket.yaml": "another root growing just below the basis's onset",
}


@pytest.mark.parametrize("name", sorted(REGRESSIONS))
def test_a_case_once_answered_non_conservatively(name):
    model = dpflutter.load_model(DATA / "certified" / name)
    answer, truth = compare(model, 1.0)
    assert answer is not None or truth is None, REGRESSIONS[name]
    assert not non_conservative(answer, truth, model.analysis.speed_tolerance), (REGRESSIONS[name], answer, truth)


def test_a_cluster_of_noisy_real_roots_is_not_growth():
    # benchmarks/certified_vs_brute.py --seed 43 --family stand-in, variant 394: at full order the stand-ins
    # leave a cluster of real roots at +6 to +14 1/s whose error disks overlap (bounds 4 to 1.4e4 1/s)
    # and reach into Re s < 0: which of them is where is unknown, so none is counted as growing
    # (dpflutter.solve.rounding.growth_margins). The physical model (the reduced basis, without the
    # stand-ins' stiff modes) has no onset up to 300 m/s.
    from dpflutter.solve.rounding import growth_margins, rounding_errors

    model = dpflutter.load_model(DATA / "certified" / "noise_cluster_of_real_roots.yaml")
    a = Problem(model, "coupled", None).full_matrix.at(200.0)
    values, right = np.linalg.eig(a)
    errors = rounding_errors(a, right, np.linalg.inv(right))
    noisy = (np.abs(values.imag) < 1e-9) & (values.real > errors)
    assert noisy.any()  # a per-root test would call these growth
    assert not np.any(growth_margins(values, errors)[noisy] > 0)
    answer, truth = compare(model, 2.0)
    assert answer is None and truth is None
