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

import asyncio
import math
import os
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterator, Sequence

import numpy as np

from dpflutter.errors import ClusterError, DpflutterError, StudyError, log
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

#: Seconds a Dask study waits with no worker connected, or with no task finishing, before it stops
#: with ClusterError (unless a task is expected to take longer: then ten tasks' time). A local
#: worker starts in 2-4 s and a restarted one as fast; a task holds TASK_SECONDS of work: a minute
#: without either is a cluster that is not coming back, not a slow one.
PATIENCE = 60.0
#: What a timed-out Dask call raises (the same class from Python 3.11).
TIMEOUTS = (TimeoutError, asyncio.TimeoutError)
#: Seconds between two looks at the futures and the cluster while waiting.
POLL = 0.1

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
    ``patience``: seconds a Dask study waits with no worker or no finished task before it stops
    (default :data:`PATIENCE`, or ten times a task's expected duration when that is longer).
    """

    workers: int | None = None
    scheduler: str | None = None
    store: str | os.PathLike | None = None
    progress: bool = False
    patience: float | None = None

    def __post_init__(self):
        if self.workers is not None and self.scheduler is not None:
            raise StudyError("give either workers (a local cluster) or scheduler (an existing one), not both")
        if self.workers is not None and not (isinstance(self.workers, int) and self.workers >= 1):
            raise StudyError(f"workers = {self.workers!r}: must be a whole number >= 1")
        if self.patience is not None and not (isinstance(self.patience, (int, float)) and 0 < self.patience < 1e6):
            raise StudyError(f"patience = {self.patience!r}: must be a number of seconds in (0, 1e6)")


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
                try:
                    _compute([(models[i], case) for _, i in todo], [k for k, _ in todo], execution, finish, point)
                except ClusterError as exc:
                    raise ClusterError(f"{exc.problems[0]}; {_kept(len(done), len(pending), execution.store)}") from None
    return Outcome([done[k] for k in keys], len(todo), len(pending) - len(todo), time.perf_counter() - start)


def _kept(done: int, total: int, store) -> str:
    """What a study that stopped early kept: its finished points, in the store if there is one."""
    if store is None:
        return f"{done} of {total} points were finished; without a store they are not kept"
    return f"{done} of {total} points are in the store {store}; run again with it to compute the rest"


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
    size = max(1, round(TASK_SECONDS / max(seconds, 1e-6)))
    patience = execution.patience or max(PATIENCE, 10 * size * seconds)
    with _client(execution, patience) as client:
        slots = max(1, sum(w["nthreads"] for w in client.scheduler_info()["workers"].values()))
        rest = list(zip(keys[1:], items[1:]))
        size = min(size, math.ceil(len(rest) / (4 * slots)))
        batches = [rest[i:i + size] for i in range(0, len(rest), size)]
        _run_batches(client, batches, finish, point, patience, shared=execution.scheduler is not None)


def _run_batches(client, batches: list[list[tuple[str, tuple[Model, str]]]], finish, point: Point | None = None,
                 patience: float = PATIENCE, shared: bool = False) -> None:
    """Send the batches, store each result as it arrives; never wait forever.

    Raises ClusterError (one line) when the scheduler is lost, a task's workers kept dying
    (Dask's KilledWorker), no worker is connected for ``patience`` seconds, or no task finishes
    for ``patience`` seconds. ``shared``: the cluster outlives the study (a scheduler it was given),
    so the tasks left are cancelled when the study stops; a local cluster is closed whole instead.
    """
    names = [f"dpflutter-{batch[0][0][:16]}-{len(batch)}" for batch in batches]
    work = [[item for _, item in batch] for batch in batches]
    futures = client.map(evaluate_batch, work, [point] * len(work), key=names)
    batch_of = {future.key: batch for future, batch in zip(futures, batches)}
    pending = set(futures)
    progress = workers_seen = time.monotonic()
    try:
        while pending:
            done = [future for future in pending if future.done()]
            failed = []
            for future in done:  # every finished batch is stored before a failed one stops the study
                pending.discard(future)
                try:
                    results = _result(future, patience)
                except ClusterError as exc:
                    failed.append(exc)
                    continue
                for (key, _), result in zip(batch_of[future.key], results):
                    finish(key, result)
            if failed:
                raise failed[0]
            now = time.monotonic()
            if done:
                progress = now
            if client.status != "running":
                raise ClusterError(f"lost the Dask scheduler {_address(client)} (client {client.status})")
            if _workers(client):
                workers_seen = now
            elif now - workers_seen > patience:
                raise ClusterError(f"no Dask worker connected for {patience:.0f} s (they died or never started)")
            if now - progress > patience:
                raise ClusterError(f"no task finished for {patience:.0f} s on the Dask cluster (stalled)")
            if not done:
                time.sleep(POLL)
    except BaseException:
        if shared and client.status == "running":
            try:  # a shared cluster keeps running: release its workers now (a local one is closed whole)
                client.cancel(list(pending), force=True)
            except Exception:  # noqa: BLE001 - a scheduler going away while we leave: nothing left to cancel
                pass
        raise


def _workers(client) -> int:
    """Workers connected, from the client's cached view of the scheduler (refreshed by the client
    every few seconds): no round trip, so a lost scheduler cannot block the wait."""
    identity = getattr(client, "_scheduler_identity", None) or {}
    return int(identity.get("n_workers", len(identity.get("workers") or {})))


def _result(future, patience: float = PATIENCE) -> list[dict]:
    """The results of a finished batch; a cancelled or killed one as ClusterError, a bug as itself.

    Fetching them is bounded by ``patience``: they live on the worker that computed them, and when
    that worker has died Dask computes them again, which on a failing cluster may never end.
    """
    from distributed import KilledWorker
    from distributed.comm.core import CommClosedError

    if future.cancelled():
        raise ClusterError(f"lost the Dask scheduler: its tasks were cancelled ({_reason(future)})")
    try:
        return future.result(timeout=patience)
    except TIMEOUTS:
        raise ClusterError(f"the results of a finished batch could not be fetched within {patience:.0f} s "
                           "(the worker holding them died, and Dask could not compute them again)") from None
    except CommClosedError:  # the scheduler died between the batch finishing and its results' fetch
        raise ClusterError("lost the Dask scheduler while fetching a finished batch's results "
                           "(its connection closed)") from None
    except KilledWorker as exc:
        tries = exc.args[2] + 1 if len(exc.args) > 2 and isinstance(exc.args[2], int) else "several"
        raise ClusterError(
            f"Dask workers died {tries} times running the same batch of points (KilledWorker; Dask's "
            "distributed.scheduler.allowed-failures): a point may need more memory than a worker has"
        ) from None


def _reason(future) -> str:
    exc = future._state.exception  # the FutureCancelledError, which says why
    return " ".join(str(getattr(exc, "reason", None) or exc or "cancelled").split())


def _address(client) -> str:
    return str(getattr(client.scheduler, "address", None) or "")


@contextmanager
def _workers_deaf_to_ctrl_c():
    """Every process multiprocessing spawns meanwhile starts with SIGINT blocked (the signal mask
    survives fork and exec, and Python does not unblock it): Dask's worker processes, spawned from
    its own threads, then never see a terminal's Ctrl-C (sent to the whole process group). Only
    the study process does, at any moment, the cluster's start included; it cancels the work and
    closes the cluster, with no traceback from every worker. (Setting SIGINT to SIG_IGN instead,
    which children inherit too, would make the study itself deaf while the cluster starts.)"""
    import multiprocessing.util as util
    import signal

    if not hasattr(signal, "pthread_sigmask"):  # Windows: no process groups, no such Ctrl-C
        yield
        return
    original = util.spawnv_passfds

    def spawn(*args, **kwargs):
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        try:
            return original(*args, **kwargs)
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)

    util.spawnv_passfds = spawn
    try:
        yield
    finally:
        util.spawnv_passfds = original


def _start_local(execution: Execution, patience: float):
    """A new LocalCluster, started in a helper thread so that this (main) thread stays free to take a
    Ctrl-C at once: an interrupted start raises KeyboardInterrupt within POLL seconds, and the
    cluster is closed in the background as soon as it exists."""
    import logging
    import threading

    from distributed import LocalCluster

    made: dict = {}

    def start() -> None:
        try:
            # everything on 127.0.0.1: the scheduler, the workers and Dask's HTTP servers (dashboard on a
            # free port: a second study's default 8787 would be taken)
            made["cluster"] = LocalCluster(
                n_workers=execution.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0",
                silence_logs=logging.CRITICAL, env=ONE_THREAD, timeout=patience,
            )
        except BaseException as exc:  # noqa: BLE001 - reported by the waiting thread
            made["error"] = exc
        if made.get("abandoned") and "cluster" in made:
            try:
                made["cluster"].close()
            except BaseException:  # noqa: BLE001 - the process is exiting under it: its exit closes the workers
                pass

    thread = threading.Thread(target=start, name="dpflutter-cluster-start", daemon=True)
    thread.start()
    try:
        while thread.is_alive():
            thread.join(POLL)
    except KeyboardInterrupt:
        made["abandoned"] = True
        if "cluster" in made:
            made["cluster"].close()
        raise
    error = made.get("error")
    if error is None:
        return made["cluster"]
    if isinstance(error, TIMEOUTS):
        raise ClusterError(f"workers = {execution.workers}: the local Dask workers did not start within "
                           f"{patience:.0f} s") from None
    if isinstance(error, RuntimeError):  # Dask's "Nanny failed to start": a worker process died starting
        raise StudyError(
            f"workers = {execution.workers}: the local Dask cluster did not start ({error}): a worker process died "
            "while starting; from a script, call the study under 'if __name__ == \"__main__\":' (Dask starts each "
            "worker by importing the script again)"
        ) from error
    raise error


@contextmanager
def _quiet_dask():
    """Dask's own log records (and asyncio's, for Dask's tasks) off while a study uses it: its
    reconnection attempts and lost-scheduler errors print tracebacks; the study reports what
    happened in one line of its own."""
    import logging

    import distributed  # noqa: F401 - its loggers (each with its own level, from Dask's config) exist from here

    # asyncio: a fetch abandoned at its time-out leaves a Dask task whose error nobody retrieves
    names = ["asyncio", "distributed"] + [n for n in logging.root.manager.loggerDict if n.startswith("distributed.")]
    previous = {name: logging.getLogger(name).level for name in names}
    for name in names:
        logging.getLogger(name).setLevel(logging.CRITICAL)
    yield  # not restored on an error: a client that lost its scheduler keeps trying, and logging, in its thread
    for name, level in previous.items():
        logging.getLogger(name).setLevel(level)


@contextmanager
def _client(execution: Execution, patience: float = PATIENCE):
    """A Dask client on a new local cluster (closed afterwards) or on the given scheduler."""
    with _quiet_dask():
        with _connected(execution, patience) as client:
            yield client


@contextmanager
def _connected(execution: Execution, patience: float):
    from distributed import Client

    if execution.scheduler is not None:
        try:
            client = Client(execution.scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise StudyError(f"scheduler {execution.scheduler}: cannot connect ({exc})") from None
        try:
            if not client.scheduler_info()["workers"]:
                try:
                    client.wait_for_workers(1, timeout=patience)
                except TIMEOUTS:
                    raise ClusterError(f"scheduler {execution.scheduler}: no worker joined within {patience:.0f} s") from None
            yield client
        finally:
            _close(client)
        return
    with _workers_deaf_to_ctrl_c():
        cluster = _start_local(execution, patience)
        try:
            client = Client(cluster)
            try:
                yield client
            finally:
                _close(client)
        finally:
            cluster.close()  # no time limit: a local cluster always closes, and a cut-short close leaves workers behind


def _close(thing) -> None:
    """Close a Dask client or cluster, bounded in time, whatever state its scheduler is in."""
    try:
        thing.close(timeout=5)
    except TypeError:  # a close() without a timeout
        thing.close()
    except Exception:  # noqa: BLE001 - a lost scheduler: nothing to close cleanly
        pass
