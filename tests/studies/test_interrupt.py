"""Ctrl-C ends a study, serial or on Dask, with one line and no worker tracebacks; the store keeps every finished point.

A terminal sends SIGINT to the whole foreground process group (the study and its Dask workers):
emulated here by starting the command in its own session and signalling its group once the store
holds some points (polled, not timed: the test does not depend on the machine's speed).
"""

import os
import signal
import subprocess
import sys
import time

import pytest
from dask_processes import stored

POINTS = 4000


@pytest.mark.parametrize("workers", [None, 2])
def test_ctrl_c_stops_with_one_line_and_keeps_the_store(tmp_path, subprocess_env, workers):
    store = tmp_path / "study.sqlite"
    command = [sys.executable, "-m", "dpflutter", "sweep", "examples/p2006t.yaml", "--param", "propellers[0].span_position",
               "--values", f"0.1:0.9:{POINTS}", "--store", str(store), "--no-progress"]
    if workers:
        command += ["--workers", str(workers)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=subprocess_env,
                               start_new_session=True)
    deadline = time.monotonic() + 120
    while stored(store) < 30 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.2)
    assert process.poll() is None, process.communicate()[1].decode()
    os.killpg(process.pid, signal.SIGINT)
    out, err = process.communicate(timeout=120)
    lines = err.decode().strip().splitlines()
    assert process.returncode == 130
    assert [line for line in lines if not line.startswith("warning:")] == [
        "interrupted: stopped at Ctrl-C; every point already finished is in the store, if one was given"]
    assert 30 <= stored(store) < POINTS
