"""Flutter and divergence analysis of a model: the Python API behind ``dpflutter flutter``.

    >>> import dpflutter
    >>> model = dpflutter.load_model("examples/p2006t.yaml")
    >>> result = dpflutter.analyze(model, case="coupled")
    >>> result.critical_speed, result.critical_type

Modules: :mod:`.problem` (a model prepared for solving), :mod:`.sweep` (the full sweep),
:mod:`.fast` (the fast critical-speed search of design studies), :mod:`.findings` (what the
crossings mean for the user), :mod:`.result` (the result type), :mod:`.threads` (BLAS policy).
"""

from dpflutter.analysis.fast import CRITICAL_KEYS, critical_speeds, search
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult
from dpflutter.analysis.sweep import analyze, solve
from dpflutter.solve.threads import blas_controller

__all__ = ["CRITICAL_KEYS", "FlutterResult", "Problem", "analyze", "blas_controller", "critical_speeds", "search", "solve"]
