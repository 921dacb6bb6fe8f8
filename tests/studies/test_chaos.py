"""Chaos on real Dask processes: a study never hangs, ends in one line, keeps its store, and resumes.

Everything runs on 127.0.0.1: a local cluster (``--workers``) or a ``dask scheduler`` and ``dask
worker`` started here. Failures are injected by killing real processes (SIGKILL) and by Ctrl-C
(SIGINT to the process group, as a terminal sends it). Each test is bounded in time: a hang fails
it by the subprocess timeout. ``--patience`` is short (10 s) so that a dead cluster is declared
quickly; the default (60 s) only changes how long that takes.

Truth: the contract of studies/execution.py (exit code 2 and one ``error:`` line naming the
cause and what was kept; 130 after Ctrl-C) and of the store (every row passes its checksum, a
resume computes exactly the missing points).
"""

import json
import os
import signal
import subprocess
import sys
import time
import warnings

import psutil
import pytest
from dask_processes import dask_cluster, stored, wait_for

from dpflutter.studies.store import load_store

POSITION = "propellers[0].span_position"
POINTS = 120  # of the small model (~40 ms each): enough for the Dask path (more than DASK_STARTUP serially)
PATIENCE = "10"  # s: short, yet longer than a loaded machine takes to import dpflutter in a new worker


def study(small_file, store, *extra, env, values=f"0.05:0.95:{POINTS}"):
    command = [sys.executable, "-m", "dpflutter", "sweep", str(small_file), "--param", POSITION, "--values", values,
               "--store", str(store), "--no-progress", "--patience", PATIENCE, *extra]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, start_new_session=True)


def errors(stderr: bytes) -> list[str]:
    return [line for line in stderr.decode().splitlines() if not line.startswith("warning:")]


def store_is_intact(store) -> int:
    """Every stored row passes its checksum (a failing one warns); returns their number."""
    before = stored(store)
    assert before < POINTS
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        frame = load_store(store)
    assert len(frame) == before and frame["key"].is_unique
    return before


def store_is_intact_and_resumes(small_file, store, env) -> None:
    """The store is intact, and a serial rerun computes exactly the rest."""
    before = store_is_intact(store)
    rerun = subprocess.run([sys.executable, "-m", "dpflutter", "sweep", str(small_file), "--param", POSITION,
                            "--values", f"0.05:0.95:{POINTS}", "--store", str(store), "--no-progress", "--json"],
                           capture_output=True, env=env, timeout=120)
    assert rerun.returncode == 0, rerun.stderr.decode()
    out = json.loads(rerun.stdout)
    assert (out["computed"], out["reused"]) == (POINTS - before, before)
    assert stored(store) == POINTS


def workers_of(pid: int) -> list[psutil.Process]:
    """The Dask worker processes under ``pid`` (spawned by multiprocessing)."""
    try:
        children = psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    out = []
    for child in children:
        try:
            if "multiprocessing.spawn" in " ".join(child.cmdline()):
                out.append(child)
        except psutil.Error:
            pass
    return out


def test_local_cluster_listens_on_loopback_only():
    from dpflutter.studies.execution import Execution, _client

    with _client(Execution(workers=1)) as client:
        processes = [psutil.Process(), *psutil.Process().children(recursive=True)]
        listening = [c.laddr for p in processes for c in p.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN]
        assert client.scheduler_info()["workers"]
    assert listening and all(address.ip == "127.0.0.1" for address in listening), listening


def test_workers_killed_over_and_over_end_the_study_in_one_line(small_file, tmp_path, subprocess_env):
    store = tmp_path / "study.sqlite"
    process = study(small_file, store, "--workers", "2", env=subprocess_env)
    start = time.monotonic()
    wait_for(lambda: stored(store) >= 3, 60, process)  # the first point runs here, the next ones on the workers
    kills = 0
    while process.poll() is None and time.monotonic() - start < 50:
        for worker in workers_of(process.pid):
            try:
                worker.send_signal(signal.SIGKILL)
                kills += 1
            except psutil.Error:
                pass
        time.sleep(0.3)
    out, err = process.communicate(timeout=30)
    lines = errors(err)
    assert process.returncode == 2, err.decode()[-3000:]
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert "Traceback" not in err.decode()
    causes = ("KilledWorker", "no Dask worker connected", "no task finished", "could not be fetched")
    assert any(cause in lines[0] for cause in causes), lines[0]
    assert f"of {POINTS} points are in the store {store}; run again with it" in lines[0]
    assert kills >= 2
    store_is_intact_and_resumes(small_file, store, subprocess_env)


def test_scheduler_killed_mid_study_is_one_line(small_file, tmp_path, subprocess_env):
    store = tmp_path / "study.sqlite"
    with dask_cluster(tmp_path, subprocess_env) as (address, processes):
        process = study(small_file, store, "--scheduler", address, env=subprocess_env)
        wait_for(lambda: stored(store) >= 10, 60, process)
        processes[0].kill()  # the scheduler
        out, err = process.communicate(timeout=45)
    lines = errors(err)
    assert process.returncode == 2, err.decode()[-3000:]
    assert len(lines) == 1 and "lost the Dask scheduler" in lines[0], lines
    assert "Traceback" not in err.decode() and "not iterable" not in err.decode()
    store_is_intact_and_resumes(small_file, store, subprocess_env)


def test_a_scheduler_lost_while_results_are_fetched_is_one_line():
    # The race the test above meets on a loaded machine: the batch has finished, and the scheduler
    # dies before its results arrive (Dask raises CommClosedError from the fetch).
    from distributed.comm.core import CommClosedError

    from dpflutter.studies.execution import ClusterError, _result

    class Finished:
        def cancelled(self):
            return False

        def result(self, timeout=None):
            raise CommClosedError("in <TCP (closed) ConnectionPool.gather>: Stream is closed")

    with pytest.raises(ClusterError, match="lost the Dask scheduler"):
        _result(Finished(), 1.0)


def test_scheduler_without_workers_is_one_line(small_file, tmp_path, subprocess_env):
    store = tmp_path / "study.sqlite"
    with dask_cluster(tmp_path, subprocess_env, workers=0) as (address, _):
        process = study(small_file, store, "--scheduler", address, env=subprocess_env)
        out, err = process.communicate(timeout=45)
    lines = errors(err)
    assert process.returncode == 2, err.decode()[-3000:]
    assert lines == [f"error: scheduler {address}: no worker joined within 10 s; 1 of {POINTS} points are in the store "
                     f"{store}; run again with it to compute the rest"]


def test_a_worker_death_with_no_allowed_failures_is_one_line(small_file, tmp_path, subprocess_env):
    store = tmp_path / "study.sqlite"
    env = dict(subprocess_env, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0")
    with dask_cluster(tmp_path, env) as (address, processes):
        process = study(small_file, store, "--scheduler", address, env=subprocess_env)
        wait_for(lambda: stored(store) >= 10, 60, process)
        for worker in workers_of(processes[1].pid):
            worker.kill()
        out, err = process.communicate(timeout=45)
    lines = errors(err)
    assert process.returncode == 2, err.decode()[-3000:]
    assert len(lines) == 1 and "KilledWorker" in lines[0], lines
    store_is_intact(store)


def test_ctrl_c_while_the_cluster_starts_stops_within_seconds(small_file, tmp_path, subprocess_env):
    store = tmp_path / "study.sqlite"
    process = study(small_file, store, "--workers", "2", env=subprocess_env)
    wait_for(lambda: workers_of(process.pid), 60, process)  # worker processes are starting
    sent = time.monotonic()
    os.killpg(process.pid, signal.SIGINT)
    out, err = process.communicate(timeout=30)
    assert time.monotonic() - sent < 15
    assert process.returncode == 130, err.decode()[-3000:]
    assert errors(err) == ["interrupted: stopped at Ctrl-C; every point already finished is in the store, if one was given"]
    assert stored(store) < POINTS
