"""Shared fixtures: a small, fast P2006T model and a subprocess environment that finds dpflutter."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

import dpflutter

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "p2006t.yaml"

# The Ctrl-C tests send SIGINT to the processes they start, as a terminal would. A shell that runs
# the suite in the background (``cmd &`` without job control, nohup) starts it with SIGINT ignored,
# and an ignored signal stays ignored in every child: those commands would never see the Ctrl-C.
# A handled signal is reset to its default in a child at exec, so handling it here restores it.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def small_model() -> dpflutter.Model:
    """The bundled example with 2 elements and 40 airspeeds: same physics, ~40 ms a point."""
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["wing"]["elements"] = 2
    data["flight"]["speed_points"] = 40
    return dpflutter.Model.model_validate(data)


@pytest.fixture(scope="session")
def small_file(small_model, tmp_path_factory) -> Path:
    """``small_model`` as a model file (JSON is valid YAML)."""
    path = tmp_path_factory.mktemp("model") / "small.yaml"
    path.write_text(small_model.model_dump_json(), encoding="utf-8")
    return path


@pytest.fixture(scope="session")
def subprocess_env() -> dict:
    """This environment, with the directory dpflutter was imported from first on PYTHONPATH."""
    env = dict(os.environ)
    source = str(Path(dpflutter.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (source, env.get("PYTHONPATH")) if p)
    return env
