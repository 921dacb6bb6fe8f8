"""Studies on top of the analysis: convergence, parameter sweeps and maps, multi-engine layouts.

Execution (serial or Dask) and the durable result store are shared by the sweeps and layouts.
Public names are imported on first use (quick start of the command line).
"""

from importlib import import_module

_EXPORTS = {
    "LayoutResult": "dpflutter.studies.layouts",
    "layouts": "dpflutter.studies.layouts",
    "load_store": "dpflutter.studies.store",
    "SweepResult": "dpflutter.studies.sweep",
    "sweep": "dpflutter.studies.sweep",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'dpflutter.studies' has no attribute {name!r}")
