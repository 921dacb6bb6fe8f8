"""Design sensitivities: derivatives of the critical, flutter and divergence speeds with respect to model fields.

    >>> import dpflutter
    >>> model = dpflutter.load_model("examples/p2006t.yaml")
    >>> s = dpflutter.sensitivities(model, ["wing.torsional_stiffness", "propellers[0].nacelle_mass"])
    >>> s.derivative("wing.torsional_stiffness", "flutter_speed")   # m/s per N m^2

One critical-speed search finds the onsets; each is located exactly and differentiated from
its left and right eigenvectors and dA/dp (docs/theory.md, sec. 8), so N fields cost about N
state matrices (one per field where it is smooth; a propeller field builds that propeller alone),
not N analyses (benchmarks/sensitivities.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Iterable

import numpy as np

from dpflutter.analysis.basis import BasisChoice, prepare
from dpflutter.analysis.fast import search
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult
from dpflutter.analysis.sweep import solve
from dpflutter.analysis.threads import small_problem_threads
from dpflutter.errors import StudyError
from dpflutter.model.schema import Model
from dpflutter.sensitivity.fields import MatrixSlope, matrix_slope
from dpflutter.sensitivity.onsets import Onset, OnsetSlope, Slope, combine, design_onsets, onset_slope, smooth_minimum
from dpflutter.sensitivity.scales import field_scale
from dpflutter.sensitivity.unset import unset_advice, unset_fields
from dpflutter.studies.paths import check_path, value_of

#: The quantities differentiated, as named in the JSON: (key, onset kinds, what of the onset).
QUANTITIES = (
    ("critical_speed", ("flutter", "divergence"), "speed"),
    ("flutter_speed", ("flutter",), "speed"),
    ("divergence_speed", ("divergence",), "speed"),
    ("flutter_frequency_hz", ("flutter",), "frequency_hz"),
)
#: The speeds among the quantities (for elasticities).
SPEEDS = ("critical_speed", "flutter_speed", "divergence_speed")


@dataclass(frozen=True)
class Sensitivities:
    """The design's located onsets and the derivatives of each quantity with respect to each field.

    values: the fields' values (SI). slopes: {path: {quantity: Slope}} in m/s (Hz) per unit of
    the field. Speeds are the located onsets' (Re s = 0 to rounding; within the speed tolerance
    of the search's, plus rounding / |d Re s/dU|, since the search's onset is where Re s exceeds
    the rounding level); ``result`` is the search itself.
    """

    result: FlutterResult
    onsets: list[Onset]
    values: dict[str, float]
    slopes: dict[str, dict[str, Slope]]
    warnings: list[str] = field(default_factory=list)
    onset_slopes: dict[str, list[OnsetSlope]] = field(default_factory=dict)  # per field, one per onset
    #: fields left out because no derivative can be taken there, with why (``skip_refused``)
    refused: dict[str, str] = field(default_factory=dict)
    #: per field, the scale that ranks it and where it comes from (:mod:`dpflutter.sensitivity.scales`)
    scales: dict[str, tuple[float, str]] = field(default_factory=dict)
    #: the reduced basis the derivatives were taken on (None: not known, e.g. a caller's own problem)
    basis: BasisChoice | None = None

    def smooth_critical(self, rho: float) -> tuple[float | None, dict[str, float]]:
        """The onsets' smooth minimum speed (m/s; :func:`~dpflutter.sensitivity.onsets.smooth_minimum`,
        rho in s/m) and its derivative per field: smooth where the critical onset switches. None
        without onsets. Meant for results with every onset (``differentiate(..., every=True)``)."""
        if not self.onsets:
            return None, {path: 0.0 for path in self.values}
        value, weights = smooth_minimum(np.array([o.speed for o in self.onsets]), rho)
        return value, {path: float(weights @ [s.speed for s in rows]) for path, rows in self.onset_slopes.items()}

    def lowest(self, kinds: tuple[str, ...]) -> Onset | None:
        found = [o for o in self.onsets if o.kind in kinds]
        return min(found, key=lambda o: o.speed) if found else None

    @property
    def critical(self) -> Onset | None:
        return self.lowest(("flutter", "divergence"))

    def quantity(self, key: str) -> float | None:
        """critical_speed, flutter_speed, divergence_speed (m/s) or flutter_frequency_hz (Hz), None if no onset."""
        kinds, what = next((k, w) for q, k, w in QUANTITIES if q == key)
        onset = self.lowest(kinds)
        return None if onset is None else getattr(onset, what)

    def derivative(self, path: str, key: str) -> float | None:
        """d quantity / d field (SI per SI), None where it has none (see :meth:`slope`)."""
        return self.slopes[path][key].value

    def slope(self, path: str, key: str) -> Slope:
        return self.slopes[path][key]

    def elasticity(self, path: str, key: str) -> float | None:
        """% change of the speed ``key`` per 1 % change of the field: (p / V) dV/dp; None if undefined."""
        d, v = self.derivative(path, key), self.quantity(key)
        return None if d is None or not v else d * self.values[path] / v

    def scaled(self, path: str, key: str) -> float | None:
        """% change of the speed ``key`` for a change of the field by 1 % of its scale s: (s / V) dV/dp.

        s is the field's |value| (so this is the elasticity), or where the value is 0 a typical
        size (:mod:`dpflutter.sensitivity.scales`); None where the speed has no derivative."""
        d, v = self.derivative(path, key), self.quantity(key)
        return None if d is None or not v else d * self.scales[path][0] / v

    def ranked(self, key: str | None = None) -> list[str]:
        """The fields by decreasing |scaled derivative| (:meth:`scaled`) of the speed ``key``; by
        default of the critical speed (where it has none: of the flutter, then the divergence
        speed). Fields without one last."""
        def size(path):
            values = [self.scaled(path, k) for k in ((key,) if key else SPEEDS)]
            return -next((abs(v) for v in values if v is not None), -1.0)

        return sorted(self.values, key=size)

    def summary(self) -> dict:
        """JSON-ready: the speeds (m/s), the derivatives, elasticities, one-sided derivatives where a kink is."""
        crit = self.critical
        flutter = self.lowest(("flutter",))
        one_sided = {
            path: {key: s.as_dict() for key, s in row.items() if s.reason in ("switch", "kink")}
            for path, row in self.slopes.items()
        }
        return {
            "name": self.result.name,
            "case": self.result.case,
            "critical_speed": None if crit is None else crit.speed,
            "critical_type": None if crit is None else crit.kind,
            "critical_mode": None if crit is None else crit.name,
            "flutter_speed": self.quantity("flutter_speed"),
            "flutter_frequency_hz": self.quantity("flutter_frequency_hz"),
            "flutter_mode": None if flutter is None else flutter.name,
            "divergence_speed": self.quantity("divergence_speed"),
            "onsets": [{"type": o.kind, "speed": o.speed, "frequency_hz": o.frequency_hz, "name": o.label} for o in self.onsets],
            "values": dict(self.values),
            "derivatives": {path: {key: s.value for key, s in row.items()} for path, row in self.slopes.items()},
            "elasticities": {path: {key: self.elasticity(path, key) for key in SPEEDS} for path in self.slopes},
            "scales": {path: {"scale": s, "from": why} for path, (s, why) in self.scales.items()},
            "scaled": {path: {key: self.scaled(path, key) for key in SPEEDS} for path in self.slopes},
            "ranked": self.ranked(),
            "basis": None if self.basis is None else self.basis.as_dict(),
            "one_sided": {path: row for path, row in one_sided.items() if row},
            "refused": dict(self.refused),
            "warnings": list(self.warnings),
        }


def sensitivities(model: Model, params: Iterable[str], case: str = "coupled", skip_refused: bool = False) -> Sensitivities:
    """Derivatives of the critical, flutter and divergence speeds (m/s per unit) and of the flutter
    frequency (Hz per unit) with respect to each model field in ``params`` (paths such as
    ``wing.torsional_stiffness``, ``propellers[0].span_position``, ``wing.bending_stiffness[1]``).

    Raises StudyError for a path that names no continuous field of the model, before any work,
    and for a field with no derivative here (one that changes the model's coordinates, or has no
    valid model within a step of its value); skip_refused: leave such a field out instead, with a
    warning and its reason in ``refused``, and keep the others (``dpflutter sensitivities --all``).
    """
    params = list(dict.fromkeys(params))
    data = model.model_dump(mode="json")
    unset = set(unset_fields(model))
    refused = {}
    for path in params:
        check_path(model, path, data)
        if path in unset:  # no number to change: say why this one is unset, and what to do
            if not skip_refused:
                raise StudyError(unset_advice(model, path))
            refused[path] = unset_advice(model, path)
            continue
        value_of(data, path)
    problem, choice, result = prepare(model, case, searched=True)  # the basis the analysis itself would use
    found = differentiate(problem, [p for p in params if p not in refused], data, result=result, skip_refused=skip_refused)
    return replace(found, refused=refused | found.refused, basis=choice)


@small_problem_threads
def differentiate(
    problem: Problem, params: list[str], data: dict | None = None, matrices: dict[str, MatrixSlope] | None = None,
    every: bool = False, result: FlutterResult | None = None, skip_refused: bool = False,
) -> Sensitivities:
    """:func:`sensitivities` of a prepared problem; data: its model's ``model_dump(mode="json")``;
    matrices: dA/dp of the fields if already built (:func:`dpflutter.sensitivity.fields.matrix_slope`);
    every: locate and differentiate every onset of the full sweep (:func:`dpflutter.analysis.solve`),
    not only the first of each kind of the fast search (for :meth:`Sensitivities.smooth_critical`);
    result: the fast search on ``problem`` if already done; skip_refused: as for :func:`sensitivities`."""
    data = problem.model.model_dump(mode="json") if data is None else data
    matrices = {} if matrices is None else matrices
    if every:
        result = solve(problem)
    elif result is None:
        result = search(problem)
    onsets, warnings = design_onsets(problem, result, every)
    tolerance = problem.model.analysis.speed_tolerance
    values, slopes, onset_slopes, refused = {}, {}, {}, {}
    for path in params:
        try:
            slope = matrices[path] if path in matrices else matrix_slope(problem, path, data)
        except StudyError as exc:
            if not skip_refused:
                raise
            refused[path] = str(exc)
            warnings.append(f"left out, no derivative: {exc}")
            continue
        values[path] = slope.value
        per_onset = [(o, onset_slope(o, slope)) for o in onsets]
        onset_slopes[path] = [s for _, s in per_onset]
        if slope.one_sided:
            warnings.append(f"{path} = {slope.value:g} is at a bound of its valid range: derivatives from the inside only")
        row = {}
        for key, kinds, what in QUANTITIES:
            mine = [(o, s) for o, s in per_onset if o.kind in kinds]
            low = min((o.speed for o, _ in mine), default=None)
            row[key] = combine([(o, s) for o, s in mine if o.speed <= low + tolerance], what)
        slopes[path] = row
    scales = {path: field_scale(problem.model, path, value) for path, value in values.items()}
    return Sensitivities(result, onsets, values, slopes, warnings + _switch_warnings(slopes), onset_slopes, refused, scales)


def _switch_warnings(slopes: dict[str, dict[str, Slope]]) -> list[str]:
    """One line per quantity whose onsets switch at the design, and per field with a kink."""
    out = []
    switched = {key: s for row in slopes.values() for key, s in row.items() if s.reason == "switch"}
    for key, s in switched.items():
        out.append(f"{key}: two onsets within the speed tolerance ({s.active_increase}; {s.active_decrease}): "
                   "it has a kink here, and one-sided derivatives only (see one_sided)")
    for path, row in slopes.items():
        kinks = [key for key, s in row.items() if s.reason == "kink"]
        if kinks:
            out.append(f"{path}: its effect has a kink at this value (the one-sided derivatives differ): "
                       f"{', '.join(kinks)} have one-sided derivatives only (see one_sided)")
    return out
