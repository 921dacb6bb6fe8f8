"""Flutter and divergence analysis of a model: the Python API behind ``dpflutter flutter``.

    >>> import dpflutter
    >>> model = dpflutter.load_model("examples/p2006t.yaml")
    >>> result = dpflutter.analyze(model, case="coupled")
    >>> result.critical_speed, result.critical_type

Modules, each importing only those before it: :mod:`.problem` (a model prepared for solving),
:mod:`.findings` (what the crossings mean for the user), :mod:`.result` (the result type, built
from crossings), :mod:`.grid` (the speeds solved at), :mod:`.fast` (the fast critical-speed
search), :mod:`.basis` (the reduced basis chosen with it), :mod:`.critical` (critical speeds of
one configuration: design studies), :mod:`.sweep` (the full sweep of ``dpflutter flutter``);
:mod:`.threads` (BLAS policy).
"""

from dpflutter.analysis.critical import CRITICAL_KEYS, critical_speeds
from dpflutter.analysis.fast import search
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult
from dpflutter.analysis.sweep import analyze, solve
from dpflutter.solve.threads import blas_controller

__all__ = ["CRITICAL_KEYS", "FlutterResult", "Problem", "analyze", "blas_controller", "critical_speeds", "search", "solve"]
