"""Divergence, grid-free: no real root crosses zero below the certified critical speed.

Truth: :func:`polynomial.singular_speeds`, every speed where the full-order state matrix is
singular (the real eigenvalues of the polynomial eigenvalue problem in U), whatever the number or
parity of the real roots crossing there. At the lowest one after which a real root grows, the
model has diverged: the default critical speed may not lie above it by more than the speed
tolerance, and the certified divergence onset is that speed unless a growing pair reached the real
axis before it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import dpflutter
from dpflutter.analysis import Problem, critical_speeds
from polynomial import singular_speeds

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from certified_vs_brute import family_variant  # noqa: E402
from fast_vs_full import variants  # noqa: E402

DATA = ROOT / "tests" / "data"
#: m/s above a singular speed at which the root that crossed is checked to grow: a small fraction
#: of the speed tolerance, so that no other onset can come between.
PROBE = 0.1


def first_divergence(model: dpflutter.Model) -> float | None:
    """The lowest singular speed of the full order after which a real root grows, m/s."""
    problem = Problem(model, "coupled", None)
    matrix, tolerance = problem.full_matrix, model.analysis.speed_tolerance
    speeds = singular_speeds(matrix, model.flight.speed_range[1])
    assert speeds is not None, "the bundled models' matrices are polynomials in U"
    for u in speeds:
        values = np.linalg.eigvals(matrix.at(u + PROBE * tolerance))
        scale = np.abs(values).max()
        if np.any((np.abs(values.imag) <= 1e-9 * scale) & (values.real > 1e-12 * scale)):
            return float(u)
    return None


def case_models():
    yield "identical pair", dpflutter.load_model(DATA / "certified" / "identical_pair_divergence.yaml")
    yield "pair between complex ends", dpflutter.load_model(DATA / "certified" / "pair_diverges_between_complex_ends.yaml")
    yield "P2006T", dpflutter.load_model(ROOT / "examples" / "p2006t.yaml")
    data = dpflutter.load_model(ROOT / "examples" / "p2006t.yaml").model_dump(mode="json")
    data["wing"]["center_of_gravity"] = 0.643
    yield "P2006T, c.g. 64 %", dpflutter.Model.model_validate(data)
    for i, _, base, rng in variants(7, 12):
        family = ("identical", "distinct")[i % 2]
        try:
            yield f"variant {i} ({family})", dpflutter.Model.model_validate(family_variant(family, base, rng))
        except ValueError:  # a variant outside the schema's ranges
            continue


@pytest.mark.parametrize("name, model", list(case_models()), ids=lambda x: x if isinstance(x, str) else "")
def test_no_divergence_below_the_critical_speed(name, model):
    truth = first_divergence(model)
    answer = critical_speeds(model)
    tolerance = model.analysis.speed_tolerance
    if truth is None:
        return
    assert answer["critical_speed"] is not None and answer["critical_speed"] <= truth + tolerance, (answer, truth)
    assert answer["divergence_speed"] is not None and answer["divergence_speed"] <= truth + tolerance, (answer, truth)
