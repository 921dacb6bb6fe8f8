"""Studies on top of the analysis: convergence, parameter sweeps and maps, multi-engine layouts.

Execution (serial or Dask) and the durable result store are shared by the sweeps and layouts.
"""

from dpflutter.studies.layouts import LayoutResult, layouts
from dpflutter.studies.store import load_store
from dpflutter.studies.sweep import SweepResult, sweep

__all__ = ["LayoutResult", "SweepResult", "layouts", "load_store", "sweep"]
