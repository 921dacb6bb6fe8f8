"""Helpers of the study tests that start real processes: a loopback Dask cluster, the store's row count."""

import json
import sqlite3
import subprocess
import sys
import time
from contextlib import contextmanager


def stored(path) -> int:
    """Rows in the store at ``path`` (0 while it does not exist yet)."""
    try:
        with sqlite3.connect(path) as db:
            return db.execute("SELECT count(*) FROM points").fetchone()[0]
    except sqlite3.Error:
        return 0


def wait_for(condition, seconds: float, process=None) -> None:
    """Poll ``condition`` until true; fail after ``seconds`` or when ``process`` has ended."""
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, "timed out waiting"
        assert process is None or process.poll() is None, process.communicate()[1].decode()[-2000:]
        time.sleep(0.05)


@contextmanager
def dask_cluster(tmp_path, env, workers: int = 1):
    """A ``dask scheduler`` on 127.0.0.1 and ``workers`` single-threaded ``dask worker`` processes;
    yields (address, processes: the scheduler first). Everything is killed at the end."""
    info = tmp_path / "scheduler.json"
    dask = [sys.executable, "-m", "dask"]
    quiet = dict(env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    processes = [subprocess.Popen(dask + ["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                          "--scheduler-file", str(info)], **quiet)]
    try:
        wait_for(lambda: info.exists() and info.read_text().strip(), 60)
        for _ in range(workers):
            processes.append(subprocess.Popen(dask + ["worker", "--scheduler-file", str(info), "--host", "127.0.0.1",
                                                      "--nthreads", "1", "--nworkers", "1", "--no-dashboard"], **quiet))
        yield json.loads(info.read_text())["address"], processes
    finally:
        for process in reversed(processes):
            if process.poll() is None:
                process.kill()
        for process in processes:
            process.wait(timeout=20)
