"""Run the points of a study: serially, on a local Dask cluster, or on an existing Dask scheduler.

Every point is one call of :func:`dpflutter.analysis.critical_speeds` on its own validated model.
The study process (never a worker) writes each result into the store the moment it arrives, so
workers need no shared file system and a killed worker or study loses no finished point. Points
already in the store, and duplicates within the study, are not computed again.

On Dask, points travel in batches sized so that one task holds about ``TASK_SECONDS`` of work
(measured on the first point, which the study process computes itself): that keeps the
scheduler's per-task overhead small when a point takes milliseconds, and gives one point per
task when a point takes longer. Workers use one BLAS thread each. Results are identical on every
backend (tests/studies/test_backends.py): the same function runs on the same validated model.
"""

from __future__ import annotations

import math
import os
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterator, Sequence

import numpy as np

from dpflutter.errors import DpflutterError, StudyError, log
from dpflutter.model.schema import CASES, Model, case_problem
from dpflutter.studies.progress import progress_bar
from dpflutter.studies.store import Store, point_key

#: Fields of a point's result, in the order of tables and CSV files.
RESULT_FIELDS = (
    "critical_speed", "critical_type", "critical_frequency_hz", "critical_mode",
    "flutter_speed", "flutter_frequency_hz", "flutter_mode", "divergence_speed", "error",
)

#: The numeric ones (m/s, Hz); the others are text or None.
NUMERIC_FIELDS = ("critical_speed", "critical_frequency_hz", "flutter_speed", "flutter_frequency_hz", "divergence_speed")

#: Target duration (s) of one Dask task.
TASK_SECONDS = 0.5
#: Start-up of a local Dask cluster, s (2 workers on this kind of machine: 2-4 s measured): a
#: study whose remaining points take less than this serially is run serially.
DASK_STARTUP = 3.0

#: Environment that pins BLAS/OpenMP to one thread (as Dask's nanny does for its workers).
ONE_THREAD = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


#: A point function: (model, case) -> JSON-ready dict with (at least) the RESULT_FIELDS it knows.
Point = Callable[[Model, str], dict]


def evaluate(model: Model, case: str, point: Point | None = None) -> dict:
    """Critical speeds (m/s) and frequencies (Hz) of one point, as plain JSON-ready values.

    point: the function evaluated, default :func:`dpflutter.critical_speeds`; fields it returns
    beyond RESULT_FIELDS are kept. A model the analysis refuses (DpflutterError) or a failed
    eigen solve becomes a result with ``error`` set and no speeds: it is stored like any
    finished point, since it would fail again.
    """
    if point is None:
        from dpflutter.analysis import critical_speeds as point  # here, not at import: quick CLI start

    try:
        found = point(model, case)
    except (DpflutterError, np.linalg.LinAlgError) as exc:
        return {name: None for name in RESULT_FIELDS} | {"error": f"{type(exc).__name__}: {exc}"}
    plain = {k: (float(v) if isinstance(v, (int, float, np.floating)) else v) for k, v in found.items()}
    return {name: plain.get(name) for name in RESULT_FIELDS} | {k: v for k, v in plain.items() if k not in RESULT_FIELDS}


def evaluate_batch(batch: Sequence[tuple[Model, str]], point: Point | None = None) -> list[dict]:
    """:func:`evaluate` on each (model, case) of a batch: the unit of work sent to a Dask worker.

    BLAS runs on one thread, wherever the batch runs: the summation order, hence every bit of
    the result, is then the same serially, on local workers and on any cluster (and one thread
    is also the faster choice for these matrix sizes, docs/performance.md).
    """
    from dpflutter.solve.threads import one_blas_thread

    with one_blas_thread():
        return [evaluate(model, case, point) for model, case in batch]


def point_name(point: Point | None) -> str | None:
    """The importable name of a point function (None for the default), as the store keys it."""
    return None if point is None else f"{point.__module__}.{point.__qualname__}"


@dataclass(frozen=True)
class Execution:
    """Where points run: ``workers`` local Dask processes, or the Dask scheduler at ``scheduler``.

    Neither (the default): serially in this process. ``store``: path of the result store.
    """

    workers: int | None = None
    scheduler: str | None = None
    store: str | os.PathLike | None = None
    progress: bool = False

    def __post_init__(self):
        if self.workers is not None and self.scheduler is not None:
            raise StudyError("give either workers (a local cluster) or scheduler (an existing one), not both")
        if self.workers is not None and not (isinstance(self.workers, int) and self.workers >= 1):
            raise StudyError(f"workers = {self.workers!r}: must be a whole number >= 1")


@dataclass(frozen=True)
class Outcome:
    """Results in the order of the points; ``computed``: points run now, ``reused``: found in the store."""

    results: list[dict]
    computed: int
    reused: int
    seconds: float


def run_points(
    models: Sequence[Model], labels: Sequence[dict], case: str, execution: Execution = Execution(),
    description: str = "points", point: Point | None = None,
) -> Outcome:
    """Critical speeds of every model (``labels``: the study coordinates stored with each point).

    point: the function evaluated on each model (a module-level function, so that Dask workers
    can import it); default :func:`dpflutter.critical_speeds`.
    """
    if case not in CASES:
        raise StudyError(f"case = {case!r}: must be one of {', '.join(CASES)}")
    problem = next(filter(None, (case_problem(m, case) for m in models)), None)
    if problem:
        raise StudyError(problem)
    start = time.perf_counter()
    keys = [point_key(m, case, point_name(point)) for m in models]
    pending: dict[str, int] = {}
    for i, key in enumerate(keys):
        pending.setdefault(key, i)
    with _opened(execution.store) as store:
        done = store.results(keys) if store else {}
        todo = [(key, i) for key, i in pending.items() if key not in done]

        def finish(key: str, result: dict) -> None:
            index = pending[key]
            if store:
                store.put(key, case, models[index], labels[index], result)
            done[key] = result
            bar.advance()

        with progress_bar(len(pending), len(pending) - len(todo), description, execution.progress) as bar:
            if todo:
                _compute([(models[i], case) for _, i in todo], [k for k, _ in todo], execution, finish, point)
    return Outcome([done[k] for k in keys], len(todo), len(pending) - len(todo), time.perf_counter() - start)


@contextmanager
def _opened(path) -> Iterator[Store | None]:
    if path is None:
        yield None
        return
    with Store(path) as store:
        yield store


def _compute(items: list[tuple[Model, str]], keys: list[str], execution: Execution,
             finish: Callable[[str, dict], None], point: Point | None = None) -> None:
    """Evaluate ``items`` and call ``finish(key, result)`` for each, as soon as it is known."""
    if execution.workers is None and execution.scheduler is None:
        for key, item in zip(keys, items):
            finish(key, evaluate_batch([item], point)[0])
        return
    first = time.perf_counter()
    finish(keys[0], evaluate_batch([items[0]], point)[0])  # also measures the cost of a point
    if len(items) == 1:
        return
    seconds = time.perf_counter() - first
    serial = seconds * (len(items) - 1)
    if execution.scheduler is None and serial < DASK_STARTUP:
        log.info(
            "%d points of %.0f ms run here, serially (about %.1f s): starting %s Dask workers takes about %g s, "
            "more than they would save.", len(items), 1e3 * seconds, serial, execution.workers, DASK_STARTUP,
        )
        for key, item in zip(keys[1:], items[1:]):
            finish(key, evaluate_batch([item], point)[0])
        return
    with _client(execution) as client:
        slots = max(1, sum(w["nthreads"] for w in client.scheduler_info()["workers"].values()))
        rest = list(zip(keys[1:], items[1:]))
        size = max(1, min(round(TASK_SECONDS / max(seconds, 1e-6)), math.ceil(len(rest) / (4 * slots))))
        batches = [rest[i:i + size] for i in range(0, len(rest), size)]
        _run_batches(client, batches, finish, point)


def _run_batches(client, batches: list[list[tuple[str, tuple[Model, str]]]], finish, point: Point | None = None) -> None:
    from distributed import as_completed

    names = [f"dpflutter-{batch[0][0][:16]}-{len(batch)}" for batch in batches]
    work = [[item for _, item in batch] for batch in batches]
    futures = client.map(evaluate_batch, work, [point] * len(work), key=names)
    batch_of = {future.key: batch for future, batch in zip(futures, batches)}
    try:
        for future, results in as_completed(futures, with_results=True):
            for (key, _), result in zip(batch_of[future.key], results):
                finish(key, result)
    finally:
        client.cancel(futures)


@contextmanager
def _interrupts_ignored():
    """SIGINT ignored while processes start: they inherit the disposition (Python keeps an ignored
    SIGINT ignored), so a terminal's Ctrl-C, sent to the whole process group, reaches only the study
    process, which cancels the work and closes the cluster: no traceback from every worker."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextmanager
def _client(execution: Execution):
    """A Dask client on a new local cluster (closed afterwards) or on the given scheduler."""
    import logging

    from distributed import Client, LocalCluster

    if execution.scheduler is not None:
        try:
            client = Client(execution.scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise StudyError(f"scheduler {execution.scheduler}: cannot connect ({exc})") from None
        with client:
            if not client.scheduler_info()["workers"]:
                client.wait_for_workers(1, timeout=60)
            yield client
        return
    try:
        with _interrupts_ignored():  # the worker processes inherit it: Ctrl-C stops the study, not them
            # dashboard_address ":0": its HTTP server, which Dask starts even without a dashboard,
            # on a free port; the default 8787 of a second study running at the same time is taken,
            # and Dask then writes a warning to stderr
            cluster = LocalCluster(
                n_workers=execution.workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                silence_logs=logging.ERROR, env=ONE_THREAD,
            )
    except RuntimeError as exc:  # Dask's "Nanny failed to start": a worker process died starting
        raise StudyError(
            f"workers = {execution.workers}: the local Dask cluster did not start ({exc}); from a script, call the "
            "study under 'if __name__ == \"__main__\":' (Dask starts each worker by importing the script again)"
        ) from exc
    with cluster, Client(cluster) as client:
        yield client
