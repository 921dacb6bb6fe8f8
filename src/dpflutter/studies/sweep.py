"""Parameter sweeps and maps: critical speeds over a grid of values of one or more model fields.

    >>> import numpy as np, dpflutter
    >>> result = dpflutter.sweep("examples/p2006t.yaml", {"propellers[0].span_position": np.linspace(0.05, 0.95, 19)})
    >>> result.to_dataframe()

Each grid point is the model with the fields set, validated again by the schema. A value that
makes the model invalid stops the study before anything runs, with one line naming the paths and
values (a study is checked whole, so that an hour-long map does not fail at its last point).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

from dpflutter.errors import StudyError
from dpflutter.model.load import load_model
from dpflutter.model.schema import Model
from dpflutter.studies.execution import NUMERIC_FIELDS, RESULT_FIELDS, Execution, run_points
from dpflutter.studies.paths import check_path, with_values


def parse_values(text: str, model: Model | None = None) -> np.ndarray:
    """``"start:stop:count"`` (inclusive, ``np.linspace``) or ``"v1,v2,..."`` -> values.

    Grid values are rounded to 12 significant digits, so 0.1:0.9:5 gives 0.3, not 0.30000000000000004.
    model: the swept model; a count too large for a study of it in this machine's memory is
    refused before anything is made (:func:`dpflutter.model.resources.study_problem`).
    """
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            if len(count) > 30 or int(count) < 1:
                raise ValueError
            if model is not None:
                _check_size(model, int(count), f"--values {text}")
            grid = np.linspace(float(start), float(stop), int(count))
            return np.array([float(f"{v:.12g}") for v in grid])
        return np.array([float(v) for v in text.split(",")])
    except ValueError:
        raise StudyError(f"values {text!r}: expected start:stop:count (count >= 1) or a comma list of numbers") from None


def _check_size(model: Model, points: int, what: str) -> None:
    from dpflutter.model.resources import study_problem

    problem = study_problem(model, points)
    if problem:
        raise StudyError(f"{what}: {problem}")


def as_model(model: Model | str | os.PathLike) -> Model:
    """A Model, or the model file at that path."""
    return model if isinstance(model, Model) else load_model(Path(model))


@dataclass(frozen=True)
class SweepResult:
    """Critical speeds over the grid ``values[0] x values[1] x ...`` of the fields ``params``.

    ``records`` holds one result dict per point in C order (last parameter fastest); speeds in
    m/s, frequencies in Hz, None where there is none in the model's speed range.
    """

    params: tuple[str, ...]
    values: tuple[np.ndarray, ...]
    case: str
    records: list[dict]
    computed: int
    reused: int
    seconds: float

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(v.size for v in self.values)

    def grid(self, field: str) -> np.ndarray:
        """``field`` over the grid (shape ``self.shape``): floats with NaN for None, or objects for text."""
        column = [r[field] for r in self.records]
        if field in NUMERIC_FIELDS:
            array = np.array([np.nan if v is None else v for v in column], dtype=float)
        else:
            array = np.array(column, dtype=object)
        return array.reshape(self.shape)

    def to_dataframe(self) -> "pd.DataFrame":
        """One row per point: a column per parameter path, then the result fields."""
        import pandas as pd  # here: pandas costs 0.2 s of start-up to every command

        mesh = np.meshgrid(*self.values, indexing="ij")
        frame = pd.DataFrame({p: m.ravel() for p, m in zip(self.params, mesh)})
        return pd.concat([frame, pd.DataFrame.from_records(self.records, columns=list(RESULT_FIELDS))], axis=1)

    def to_xarray(self):
        """The sweep as an ``xarray.Dataset``, one dimension per parameter: :func:`dpflutter.io.labelled.sweep_dataset`."""
        from dpflutter.io.labelled import sweep_dataset

        return sweep_dataset(self)

    def as_dict(self) -> dict:
        """JSON-ready: 1-D ``param`` (str) and ``values`` (list); N-D lists of them and nested result lists."""
        one = len(self.params) == 1
        nested = {f: np.array([r[f] for r in self.records], dtype=object).reshape(self.shape).tolist() for f in RESULT_FIELDS}
        return {
            "param": self.params[0] if one else list(self.params),
            "values": self.values[0].tolist() if one else [v.tolist() for v in self.values],
            "case": self.case,
            **nested,
            "points": len(self.records),
            "computed": self.computed,
            "reused": self.reused,
            "seconds": self.seconds,
        }


def grid_models(model: Model, params: Mapping[str, Sequence[float]]) -> tuple[tuple[str, ...], tuple[np.ndarray, ...], list[Model], list[dict]]:
    """Validated models and their coordinates over the grid of ``params`` (C order)."""
    if not params:
        raise StudyError("a sweep needs at least one parameter (path: values)")
    paths = tuple(params)
    for path in paths:
        check_path(model, path)
    values = tuple(np.atleast_1d(np.asarray(params[p])) for p in paths)
    for path, v in zip(paths, values):
        if v.ndim != 1 or v.size == 0 or not np.issubdtype(v.dtype, np.number):
            raise StudyError(f"{path}: values must be a non-empty list of numbers, got {params[path]!r}")
    _check_size(model, int(np.prod([v.size for v in values], dtype=float)), "the grid " + " x ".join(
        f"{v.size:,} {p}" for p, v in zip(paths, values)))
    data = model.model_dump(mode="json")
    models, labels = [], []
    for index in np.ndindex(*(v.size for v in values)):
        point = {p: v[i].item() for p, v, i in zip(paths, values, index)}
        models.append(with_values(data, point))
        labels.append(point)
    return paths, values, models, labels


def sweep(
    model: Model | str | os.PathLike,
    params: Mapping[str, Sequence[float]],
    case: str = "coupled",
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    store: str | os.PathLike | None = None,
    progress: bool = False,
    patience: float | None = None,
) -> SweepResult:
    """Critical speeds over the grid of ``params`` ({field path: values}; two paths make a map).

    workers: run on a local Dask cluster of that many processes; scheduler: address of an
    existing Dask scheduler (``tcp://host:8786``); neither: serially here. store: SQLite file
    where each finished point is kept (a rerun with the same store computes only what is missing).
    patience: seconds a Dask study waits with no worker or no finished task before it stops with
    one line (ClusterError; default 60 s, or ten tasks' expected time if longer).
    """
    paths, values, models, labels = grid_models(as_model(model), params)
    execution = Execution(workers=workers, scheduler=scheduler, store=store, progress=progress, patience=patience)
    outcome = run_points(models, labels, case, execution, description="sweep")
    return SweepResult(paths, values, case, outcome.results, outcome.computed, outcome.reused, outcome.seconds)
