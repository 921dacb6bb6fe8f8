"""critical_speeds (the fast search) against the full 146-point sweep on the three P2006T cases.

Truth: :func:`dpflutter.analysis.analyze` tracks all 146 speeds and refines every crossing to
the model's speed tolerance (0.01 m/s); both refine to it, so they may differ by up to about
one tolerance: the bound is 0.02 m/s. The physics may change (it is the lead's); the truth is
always the full sweep of the same code, not numbers written down here.
"""

from pathlib import Path

import pytest

import dpflutter
from dpflutter.analysis import analyze, critical_speeds

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "p2006t.yaml"
CASES = ("wing-only", "propellers-only", "coupled")
BOUND = 0.02


@pytest.fixture(scope="module")
def model():
    return dpflutter.load_model(EXAMPLE)


@pytest.mark.parametrize("case", CASES)
def test_fast_search_matches_full_sweep(model, case):
    full = analyze(model, case).summary()
    fast = critical_speeds(model, case)
    assert fast["critical_type"] == full["critical_type"]
    assert fast["flutter_mode"] == full["flutter_mode"]
    assert fast["critical_mode"] == full["critical_mode"]
    for key in ("critical_speed", "flutter_speed", "divergence_speed"):
        if full[key] is None:
            assert fast[key] is None
        else:
            assert abs(fast[key] - full[key]) <= BOUND, key
    assert abs(fast["flutter_frequency_hz"] - full["flutter_frequency_hz"]) <= 1e-3


def test_critical_speeds_keys(model):
    assert set(critical_speeds(model, "propellers-only")) == {
        "critical_speed", "critical_type", "critical_frequency_hz", "critical_mode",
        "flutter_speed", "flutter_frequency_hz", "flutter_mode", "divergence_speed",
    }


#: Configurations on which the fast search once disagreed with the full sweep (found by comparing
#: the two on random variants of the P2006T, Goland and HALE models, wide ranges of stiffness,
#: mass, axes, propellers and altitude: benchmarks/fast_vs_full.py); each model's name says what happens in it.
#: The physics of each: docs/theory.md, sec. 6 ("What the fast search must not miss").
REGRESSIONS = sorted((Path(__file__).resolve().parent / "data" / "fast_search").glob("*.yaml"))


@pytest.mark.parametrize("path", REGRESSIONS, ids=lambda p: p.stem)
def test_fast_search_sees_what_the_full_sweep_sees(path):
    """Critical, flutter and divergence speeds of the fast search equal the full sweep's, within
    two speed tolerances (both refine to one). Before the fix, one of their speeds differed by 2-162 m/s."""
    model = dpflutter.load_model(path)
    bound = 2 * model.analysis.speed_tolerance
    full = analyze(model, "coupled").summary()
    fast = critical_speeds(model, "coupled")
    assert fast["critical_type"] == full["critical_type"]
    for key in ("critical_speed", "flutter_speed", "divergence_speed"):
        if full[key] is None:
            assert fast[key] is None, key
        else:
            assert fast[key] is not None and abs(fast[key] - full[key]) <= bound, (key, fast[key], full[key])


def test_sweep_takes_the_spectra_its_basis_search_solved(model, monkeypatch):
    """dpflutter flutter's path: the basis is chosen by fast searches, then the chosen basis is
    swept. The sweep takes the spectra the search solved on that basis instead of solving those
    speeds again, so every grid speed is solved once; the result is identical, to the bit, to a
    sweep of the same basis that solves every speed itself, and the search's spectra are not kept."""
    import numpy as np

    from dpflutter.analysis import search, solve
    from dpflutter.analysis.basis import prepare
    from dpflutter.analysis.problem import Problem
    from dpflutter.analysis.grid import sweep_speeds, tracking_grid

    problem, _, found = prepare(model, "coupled")
    assert found is not None and problem.basis_size is not None
    reused = len(problem.solved_spectra)
    grid = tracking_grid(sweep_speeds(model))[0]
    assert 0 < reused < grid.size - 1
    solved = []
    real_eig = np.linalg.eig
    monkeypatch.setattr(np.linalg, "eig", lambda a: (solved.append(len(a)), real_eig(a))[1])
    swept = solve(problem)
    assert sum(solved) == grid.size - 1 - reused
    assert problem.solved_spectra == {}
    monkeypatch.setattr(np.linalg, "eig", real_eig)
    fresh = solve(Problem(model, "coupled", problem.basis_size))
    np.testing.assert_array_equal(swept.roots, fresh.roots)
    assert swept.summary() == fresh.summary()
    search(problem)  # and a later sweep takes them again
    assert len(problem.solved_spectra) == reused


def test_sixteen_identical_propellers_get_a_reduced_basis_checked_on_the_full_order():
    # Sixteen identical propellers put 30 mount modes within 1 % of 7 Hz. The basis is checked
    # against the full order: its onsets located again there from its roots, by inverse iteration
    # shifted to the basis's root predicted by its slope (with the shift i 2 pi f, which lies among
    # the cluster's roots, the iteration does not settle and every basis up to the full order is
    # refused), and no growing root of the full order one tolerance below them. Truth: the full
    # order's own analysis; the default must be reduced, and within the tolerance of it.
    layout = dpflutter.load_model(Path(__file__).resolve().parent / "data" / "certified" / "sixteen_identical_propellers.yaml")
    default = analyze(layout)
    full = analyze(layout.model_copy(update={"analysis": layout.analysis.model_copy(update={"reduced_modes": "full"})}))
    assert default.basis.modes is not None and default.basis.modes < default.basis.full_modes
    assert default.basis.estimate <= 0.5 * layout.analysis.speed_tolerance
    a, b = default.summary(), full.summary()
    assert a["critical_type"] == b["critical_type"] == "flutter"
    for key in ("critical_speed", "flutter_speed", "divergence_speed"):
        assert (a[key] is None) == (b[key] is None), key
        if a[key] is not None:
            assert abs(a[key] - b[key]) <= layout.analysis.speed_tolerance, key
