"""Run every test from the repository root, so that example and doc paths resolve."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def _repository_root(monkeypatch):
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(ROOT / "src"), os.environ.get("PYTHONPATH")])))


@pytest.fixture(autouse=True)
def _table_cache(monkeypatch, tmp_path_factory):
    """The doublet lattice's tables go to one folder of this session, never the user's cache."""
    monkeypatch.setenv("DPFLUTTER_CACHE_DIR", str(tmp_path_factory.getbasetemp() / "dpflutter-cache"))


@pytest.fixture
def refuse_field(monkeypatch):
    """refuse_field(path) makes the derivative of the field ``path`` refused, as that of a field
    that changes the model's coordinates is (no bundled model has one since the reselection of
    kept coordinates), and returns the message it raises."""
    from dpflutter.errors import StudyError
    from dpflutter.sensitivity import design

    real = design.matrix_slope

    def refuse(refused_path: str) -> str:
        message = f"{refused_path}: changes the model's coordinates (its degrees of freedom), so it has no derivative here"

        def slope(problem, path, data=None):
            if path == refused_path:
                raise StudyError(message)
            return real(problem, path, data)

        monkeypatch.setattr(design, "matrix_slope", slope)
        return message

    return refuse


@pytest.fixture(scope="session")
def panelaero():
    """PanelAero's VLM and DLM modules, the reference the doublet lattice's expressions are checked
    against. Importing DLM switches all of NumPy's floating-point warnings off
    (``np.seterr(all='ignore')``); the caller's settings are restored."""
    import numpy as np

    old = np.geterr()
    try:
        from panelaero import DLM, VLM
    finally:
        np.seterr(**old)
    return VLM, DLM
