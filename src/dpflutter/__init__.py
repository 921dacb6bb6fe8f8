"""dpflutter: minimum-complexity aeroelastic analysis of distributed-propulsion aircraft.

Wing flutter, propeller whirl flutter and divergence of a cantilever wing with any number of
propellers (finite-volume beam, Wagner strip aerodynamics, Reed's whirl model). SI units.
"""

from dpflutter.analysis import FlutterResult, Problem, analyze, critical_speeds
from dpflutter.errors import DpflutterError, ModelError
from dpflutter.model import Model, load_model
from dpflutter.studies import LayoutResult, SweepResult, layouts, load_store, sweep

__all__ = [
    "DpflutterError", "FlutterResult", "LayoutResult", "Model", "ModelError", "Problem", "SweepResult",
    "analyze", "critical_speeds", "layouts", "load_model", "load_store", "sweep",
]
__version__ = "0.1.0"
