"""The same study gives identical numbers serially, on a local Dask cluster and on a separate scheduler.

The separate cluster is ``dask scheduler`` + ``dask worker`` started here as subprocesses on
127.0.0.1 only, and torn down at the end. Identical means equal floats, not approximately equal:
every backend runs the same function on the same validated model.
"""

import re

from dask_processes import dask_cluster

import dpflutter
from dpflutter.studies import execution

GRID = {"propellers[0].span_position": [0.15, 0.45, 0.75], "wing.torsional_stiffness": [1.6e5, 2.4e5]}


def test_serial_local_and_remote_are_identical(small_model, subprocess_env, tmp_path, monkeypatch):
    monkeypatch.setattr(execution, "DASK_STARTUP", 0.0)  # the study is small: use the workers all the same
    serial = dpflutter.sweep(small_model, GRID)
    local = dpflutter.sweep(small_model, GRID, workers=2)
    with dask_cluster(tmp_path, subprocess_env) as (address, _):
        assert address.startswith("tcp://127.0.0.1:")
        remote = dpflutter.sweep(small_model, GRID, scheduler=address, store=tmp_path / "remote.sqlite")
    assert serial.records == local.records == remote.records
    assert remote.computed == 6 and all(r["critical_speed"] for r in remote.records)


def test_a_cluster_that_does_not_start_is_one_clear_error(small_model, monkeypatch):
    # An unguarded script (no `if __name__ == "__main__":`) kills Dask's spawned workers while they
    # import it, and LocalCluster raises "Nanny failed to start." (seen with the README snippet run
    # as a script); the study says what to do instead. Simulated here: a real run takes seconds.
    import distributed
    import pytest

    from dpflutter.errors import StudyError

    def fail(*args, **kwargs):
        raise RuntimeError("Nanny failed to start.")

    monkeypatch.setattr(distributed, "LocalCluster", fail)
    monkeypatch.setattr(execution, "DASK_STARTUP", 0.0)
    with pytest.raises(StudyError, match=r'workers = 2: .*Nanny failed to start.*if __name__ == "__main__"'):
        dpflutter.sweep(small_model, {"propellers[0].span_position": [0.2, 0.5, 0.8]}, workers=2)


def test_a_small_study_runs_serially_and_says_so(small_model, caplog):
    # 6 points of a few ms: starting 2 workers (DASK_STARTUP) would cost more than it saves. That is
    # how the job runs, not a problem with the model: a note on the "dpflutter" logger, no warning.
    import logging
    import warnings

    with warnings.catch_warnings(), caplog.at_level(logging.INFO, logger="dpflutter"):
        warnings.simplefilter("error")
        study = dpflutter.sweep(small_model, GRID, workers=2)
    assert any(re.search(r"6 points of .* ms run here, serially .* starting 2 Dask workers", r.getMessage())
               for r in caplog.records)
    assert study.records == dpflutter.sweep(small_model, GRID).records
