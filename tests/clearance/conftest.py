"""One clearance of the bundled example, run once through the command line and shared by the tests."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pytest

from example_case import DIVE_SPEED, EXAMPLE, run_cli


@dataclass(frozen=True)
class Run:
    exit_code: int
    data: dict
    report: Path
    netcdf: Path
    store: Path
    stderr: str


@pytest.fixture(scope="session")
def example_run(tmp_path_factory) -> Run:
    """``dpflutter clearance examples/p2006t.yaml --dive-speed 110 --altitudes 2440 --json --report --netcdf --store``."""
    out = tmp_path_factory.mktemp("clearance")
    report, netcdf, store = out / "report.html", out / "cases.nc", out / "store.sqlite"
    # at the model's own altitude only (the default adds sea level, twice the cases: test_case_matrix.py)
    result = run_cli("clearance", EXAMPLE, "--dive-speed", DIVE_SPEED, "--altitudes", "2440", "--json", "--report", report,
                     "--netcdf", netcdf, "--store", store, "--no-progress")
    return Run(result.exit_code, json.loads(result.stdout), report, netcdf, store, result.stderr)
