"""The wait on Dask futures is bounded: each way a cluster can stop serving ends in one ClusterError.

Fakes of a Dask client and its futures stand in for the cluster (the real processes are in
test_chaos.py), so that every branch runs in milliseconds with a patience of 0.2 s. Truth: the
contract of ``execution._run_batches``: a stalled cluster, one without workers and a lost
scheduler raise, finished batches are stored first.
"""

import time

import distributed  # noqa: F401 - imported here, not timed below (its import takes seconds)
import pytest

from dpflutter.errors import ClusterError
from dpflutter.studies import execution


class Future:
    def __init__(self, key, results=None, cancelled=False):
        self.key, self._results, self._cancelled = key, results, cancelled

    def done(self):
        return self._results is not None or self._cancelled

    def cancelled(self):
        return self._cancelled

    def result(self, timeout=None):
        return self._results

    class _state:
        exception = "scheduler-connection-lost"


class Client:
    """A client whose futures finish as ``outcomes`` says: a list of results, "cancelled" or None (never)."""

    def __init__(self, outcomes, workers=1, status="running"):
        self.outcomes, self.status = outcomes, status
        self._scheduler_identity = {"n_workers": workers}
        self.scheduler = type("Rpc", (), {"address": "tcp://127.0.0.1:1"})()

    def map(self, function, work, points, key):
        return [Future(k, None if o in (None, "cancelled") else o, o == "cancelled") for k, o in zip(key, self.outcomes)]

    def cancel(self, futures, force=False):
        pass


def batches(n):
    return [[(f"key{i}", ("model", "coupled"))] for i in range(n)]


def run(client, n, patience=0.2):
    stored = {}
    start = time.monotonic()
    with pytest.raises(ClusterError) as caught:
        execution._run_batches(client, batches(n), lambda key, result: stored.setdefault(key, result), patience=patience)
    assert time.monotonic() - start < 5 * patience + 1  # bounded: never a hang
    return caught.value.problems[0], stored


def test_a_stalled_cluster_stops_after_its_patience():
    line, stored = run(Client([[{"x": 1}], None]), 2)
    assert line == "no task finished for 0 s on the Dask cluster (stalled)" and stored == {"key0": {"x": 1}}


def test_no_worker_for_the_patience_stops():
    line, stored = run(Client([None, None], workers=0), 2)
    assert line.startswith("no Dask worker connected for 0 s") and stored == {}


def test_a_lost_scheduler_stops_and_finished_batches_are_stored_first():
    line, stored = run(Client([[{"x": 1}], "cancelled", [{"x": 3}]]), 3)
    assert line == "lost the Dask scheduler: its tasks were cancelled (scheduler-connection-lost)"
    assert stored == {"key0": {"x": 1}, "key2": {"x": 3}}
    line, _ = run(Client([None], status="closed"), 1)
    assert line == "lost the Dask scheduler tcp://127.0.0.1:1 (client closed)"


def test_patience_must_be_a_positive_duration():
    with pytest.raises(Exception, match="patience = -1"):
        execution.Execution(workers=2, patience=-1)
