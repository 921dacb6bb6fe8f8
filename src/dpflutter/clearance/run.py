"""Run a flutter clearance: every case of the matrix is a point of a study (serial, Dask, store).

    >>> import dpflutter
    >>> result = dpflutter.flutter_clearance("examples/p2006t.yaml", dive_speed=110.0)
    >>> result.passed, result.governing.name

Each case is analysed by :func:`case_point`: the full ``dpflutter flutter`` analysis
(:func:`dpflutter.analyze`) of the case's model, so a case's numbers are the ones that command
prints for the model with the case's changes. Its stored result is the JSON summary of that
analysis (less the in-vacuo frequency list) and, per speed of the sweep, the highest g of any
tracked mode (for the damping margin).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

if TYPE_CHECKING:
    import xarray as xr

    from dpflutter.analysis import FlutterResult

from dpflutter.clearance.matrix import Case, case_matrix, case_models
from dpflutter.clearance.rules import Requirement, Verdict, governing, judge, requirement, sweep_covers
from dpflutter.model.schema import Model
from dpflutter.studies.execution import Execution, run_points
from dpflutter.studies.sweep import as_model

#: The analysis case of every clearance case: the whole aircraft (wing and propellers).
CASE = "coupled"


def case_point(model: Model, case: str) -> dict:
    """One clearance case: :meth:`FlutterResult.summary` of the full analysis, plus the g envelope.

    ``speeds`` (m/s TAS) is the sweep; ``g_max[k]`` the highest g of the tracked modes at
    ``speeds[k]`` and ``g_max_mode[k]`` that mode's number (from 1, as in ``tracked_modes``).
    """
    from dpflutter.analysis import analyze

    result = analyze(model, case)
    summary = {k: v for k, v in result.summary().items() if k != "natural_frequencies_hz"}
    g = result.g
    finite = np.where(np.isfinite(g), g, -np.inf)
    has_modes = g.shape[1] > 0
    worst = np.argmax(finite, axis=1) if has_modes else np.zeros(g.shape[0], dtype=int)
    peak = finite[np.arange(g.shape[0]), worst] if has_modes else np.full(g.shape[0], -np.inf)
    return summary | {
        "speeds": result.speeds.tolist(),
        "g_max": [float(v) if np.isfinite(v) else None for v in peak],
        "g_max_mode": [int(k) + 1 if has_modes else None for k in worst],
    }


@dataclass(frozen=True)
class ClearanceResult:
    """Cases, their analysis records (:func:`case_point`) and verdicts, in matrix order."""

    name: str
    requirement: Requirement
    cases: list[Case]
    models: list[Model]
    records: list[dict]
    verdicts: list[Verdict]
    computed: int
    reused: int
    seconds: float

    @property
    def passed(self) -> bool:
        """Every case passed."""
        return all(v.passed for v in self.verdicts)

    @property
    def governing_index(self) -> int:
        return governing(self.verdicts)

    @property
    def governing(self) -> Case:
        """The case with the least margin (a failed one first, see :func:`~dpflutter.clearance.rules.governing`)."""
        return self.cases[self.governing_index]

    def case_dict(self, i: int) -> dict:
        """JSON-ready summary of case ``i``; speeds in m/s (``*_tas``: true airspeed, others in the requirement's measure)."""
        case, record, verdict = self.cases[i], self.records[i], self.verdicts[i]
        return {
            "name": case.name,
            "changes": dict(case.changes),
            "critical_speed": verdict.critical_speed,
            "critical_type": record.get("critical_type"),
            "critical_mode": record.get("critical_mode"),
            "margin": verdict.margin,
            "passed": verdict.passed,
            "kind": case.kind,
            "failure": case.failure,
            "description": case.description,
            "rule": case.rule,
            "altitude": case.altitude,
            "density": record.get("density"),
            "required_speed": verdict.required_speed,
            "required_speed_tas": verdict.required_speed_tas,
            "critical_speed_tas": record.get("critical_speed"),
            "critical_frequency_hz": record.get("critical_frequency_hz"),
            "flutter_speed_tas": record.get("flutter_speed"),
            "divergence_speed_tas": record.get("divergence_speed"),
            **({"critical_whirl": record["critical_whirl"]} if record.get("critical_whirl") else {}),
            "damping": verdict.damping,
            "verdict": verdict.reason,
            "warnings": record.get("warnings") or [],
            "error": record.get("error"),
        }

    def as_dict(self) -> dict:
        """JSON-ready: the requirement, the verdict, the governing case and every case (:meth:`case_dict`)."""
        return {
            "name": self.name,
            **self.requirement.as_dict(),
            "passed": self.passed,
            "governing_case": self.governing.name,
            "cases": [self.case_dict(i) for i in range(len(self.cases))],
            "computed": self.computed,
            "reused": self.reused,
            "seconds": self.seconds,
        }

    def flutter_result(self, i: int) -> "FlutterResult":
        """The full analysis of case ``i`` (run again here: the store keeps summaries, not curves)."""
        from dpflutter.analysis import analyze

        return analyze(self.models[i], CASE)

    def to_xarray(self) -> "xr.Dataset":
        """The clearance as an ``xarray.Dataset`` (:func:`dpflutter.io.labelled.clearance_dataset`)."""
        from dpflutter.io.labelled import clearance_dataset

        return clearance_dataset(self)


def flutter_clearance(
    model: Model | str | os.PathLike,
    dive_speed: float | None = None,
    *,
    measure: str | None = None,
    factor: float | None = None,
    failure_factor: float | None = None,
    damping_margin: float | None = None,
    altitudes: Sequence[float] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    store: str | os.PathLike | None = None,
    progress: bool = False,
    patience: float | None = None,
) -> ClearanceResult:
    """Clear the model for flutter, whirl flutter and divergence (docs/clearance.md).

    dive_speed: V_D, m/s in ``measure`` ("EAS" or "TAS"); it, the factors, the damping margin (g)
    and the altitudes (m) override the model's ``clearance`` section. Execution options as in
    :func:`dpflutter.sweep`. Every case is checked to be a valid model, and the sweep to reach
    every required speed, before anything runs.
    """
    base = as_model(model)
    rules = requirement(base, dive_speed, measure, factor, failure_factor, damping_margin)
    cases = case_matrix(base, altitudes)
    models = case_models(base, cases)
    sweep_covers(base, cases, models, rules)
    execution = Execution(workers=workers, scheduler=scheduler, store=store, progress=progress, patience=patience)
    labels = [{"clearance_case": c.name} for c in cases]
    outcome = run_points(models, labels, CASE, execution, description="clearance", point=case_point)
    tolerance = base.analysis.speed_tolerance
    verdicts = [judge(c, r, rules, tolerance) for c, r in zip(cases, outcome.results)]
    return ClearanceResult(base.name, rules, cases, models, outcome.results, verdicts,
                           outcome.computed, outcome.reused, outcome.seconds)
