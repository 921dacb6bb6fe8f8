"""A study killed part-way (SIGKILL) and started again: every point once, nothing finished recomputed.

The study runs in a subprocess whose ``critical_speeds`` is wrapped to log each point it computes
(one log file per run) and to take 0.3 s, so that the kill lands while points remain.
"""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from dpflutter.errors import StoreError
from dpflutter.studies.store import load_store

POSITION = "propellers[0].span_position"
VALUES = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]

DRIVER = """
import sys, time
from dpflutter import analysis
computed = analysis.critical_speeds
log = sys.argv.pop(1)

def logged(model, case):
    result = computed(model, case)
    time.sleep(0.3)
    with open(log, "a") as f:
        f.write(repr(model.propellers[0].span_position) + "\\n")
    return result

analysis.critical_speeds = logged
from dpflutter.cli import main
sys.argv[0] = "dpflutter"
main()
"""


def _study(small_file, store, log, env, **kwargs):
    args = [sys.executable, "-c", DRIVER, str(log), "sweep", str(small_file), "--param", POSITION,
            "--values", ",".join(map(str, VALUES)), "--store", str(store), "--json", "--no-progress"]
    return subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def _logged(path):
    return [float(v) for v in path.read_text().split()] if path.exists() else []


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs SIGKILL")
def test_killed_study_resumes_without_recomputing(small_file, subprocess_env, tmp_path):
    store = tmp_path / "study.sqlite"
    first = _study(small_file, store, tmp_path / "run1.log", subprocess_env)
    deadline = time.monotonic() + 60
    stored = []
    while time.monotonic() < deadline and len(stored) < 3:
        time.sleep(0.05)
        try:
            stored = load_store(store).to_dict("records")
        except StoreError:  # not created yet
            continue
        assert first.poll() is None, first.communicate()
    os.kill(first.pid, signal.SIGKILL)
    first.communicate()
    before = {r["key"]: r for r in load_store(store).to_dict("records")}
    assert 3 <= len(before) < len(VALUES), "the kill must land part-way"

    second = _study(small_file, store, tmp_path / "run2.log", subprocess_env)
    out, err = second.communicate(timeout=120)
    assert second.returncode == 0, err
    after = load_store(store).to_dict("records")
    assert sorted(r[POSITION] for r in after) == VALUES  # every point present once
    for key, row in before.items():  # finished points kept as they were, not recomputed
        assert next(r for r in after if r["key"] == key) == row
    recomputed = _logged(tmp_path / "run2.log")
    done_before = {r[POSITION] for r in before.values()}
    assert not done_before & set(recomputed)
    assert sorted(recomputed) == sorted(set(VALUES) - done_before)
    report = json.loads(out)
    assert (report["computed"], report["reused"]) == (len(VALUES) - len(before), len(before))
    assert report["values"] == VALUES and None not in report["critical_speed"]
