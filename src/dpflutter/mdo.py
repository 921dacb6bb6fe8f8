"""OpenMDAO component: critical speeds and a smooth damping constraint with analytic partials.

Optional extra: ``pip install ".[mdo]"`` (OpenMDAO is imported only here; the core never needs it).

    import openmdao.api as om
    from dpflutter.mdo import FlutterComponent

    prob = om.Problem()
    prob.model.add_subsystem("flutter", FlutterComponent(
        model="examples/p2006t.yaml", inputs=["wing.torsional_stiffness", "propellers[0].span_position"],
        required_speed=140.0), promotes=["*"])
    prob.setup(); prob.run_model()
    prob["flutter_speed"], prob.compute_totals("flutter_speed", "wing:torsional_stiffness")

Inputs are named by their field path with ':' separators (``wing:torsional_stiffness``,
``propellers:0:span_position``, ``wing:bending_stiffness:1``) and carry the field's SI unit as an
OpenMDAO unit string (from the schema: docs/model-file.md). Outputs:

- ``critical_speed``, ``flutter_speed``, ``divergence_speed`` (m/s), ``flutter_frequency`` (Hz):
  those of ``dpflutter sensitivities`` (:func:`dpflutter.sensitivities`) at the initial design, on
  the reduced basis the analysis chooses for it (``analysis.reduced_modes``): that basis (its
  in-vacuo modes) is kept for every design, so that outputs and partials are of one smooth
  function. Far from the initial design, check the result with ``dpflutter flutter``. Where there is no onset
  up to the top of the model's speed range, a speed is that top speed (a lower bound, derivative
  0) and the frequency 0. At a kink (two onsets tied, docs/theory.md sec. 8) the partial is the
  one-sided derivative for an increasing field.
- ``critical_speed_ks`` (m/s, only with ``smooth_rho``, s/m): the smooth minimum
  -ln(sum_k exp(-rho V_k)) / rho of every onset speed V_k of the full sweep (every mode, both
  kinds), between min V - ln(n) / rho and min V: the critical speed made smooth where the critical
  mode switches (identical propellers' whirl patterns), for a constraint critical_speed_ks >= V_req.
- ``damping_ks`` (only with ``required_speed``): the KS aggregate of the damping of every root at
  ``ks_points`` speeds from the model's lowest speed to ``required_speed``
  (:mod:`dpflutter.sensitivity.damping`): <= 0 means no flutter and no divergence there, to within
  ln(n) / ks_rho; the constraint for optimisers, smooth across mode switches.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

try:
    import openmdao.api as om
    from openmdao.utils.units import valid_units
except ImportError as exc:  # pragma: no cover - exercised only without the extra
    raise ImportError('dpflutter.mdo needs OpenMDAO: pip install "dpflutter[mdo]" (or ".[mdo]" from a checkout)') from exc

from dpflutter.analysis.basis import prepare
from dpflutter.analysis.problem import Problem
from dpflutter.errors import StudyError
from dpflutter.model.load import load_model
from dpflutter.model.schema import CASES, Model
from dpflutter.sensitivity.damping import DampingRoots
from dpflutter.sensitivity.design import Sensitivities, differentiate
from dpflutter.sensitivity.fields import matrix_slope
from dpflutter.studies.paths import check_path, field_unit, parse_path, value_of, with_values

#: Outputs and their OpenMDAO units; the sensitivities' key of each.
OUTPUTS = {
    "critical_speed": ("m/s", "critical_speed"),
    "flutter_speed": ("m/s", "flutter_speed"),
    "divergence_speed": ("m/s", "divergence_speed"),
    "flutter_frequency": ("Hz", "flutter_frequency_hz"),
}
#: Unit words of the schema that are not units (dimensionless fractions, counts).
DIMENSIONLESS = ("-", "chord fraction", "fraction of the semi-span", "count", "text")


def input_name(path: str) -> str:
    """``propellers[0].span_position`` -> ``propellers:0:span_position`` (OpenMDAO variable name)."""
    return ":".join(str(part) for part in parse_path(path))


def openmdao_units(text: str) -> str | None:
    """The schema's unit text (``N m^2``, ``kg/m^3``, ``rev/min``) as an OpenMDAO unit string, or None."""
    text = text.strip()
    if text in DIMENSIONLESS:
        return None
    units = {"rev/min": "rpm"}.get(text, text.replace(" ", "*").replace("^", "**"))
    return units if valid_units(units) else None


class FlutterComponent(om.ExplicitComponent):
    """Critical, flutter and divergence speeds of a dpflutter model, and a KS damping constraint,
    as functions of the model fields named in ``inputs`` (module docstring)."""

    def initialize(self):
        self.options.declare("model", desc="model file path or dpflutter.Model")
        self.options.declare("inputs", types=(list, tuple), desc="field paths, e.g. wing.torsional_stiffness")
        self.options.declare("case", default="coupled", values=CASES)
        self.options.declare("required_speed", default=None, allow_none=True, desc="m/s; top of the damping constraint")
        self.options.declare("ks_points", default=20, types=int, desc="speeds of the damping constraint")
        self.options.declare("ks_rho", default=1000.0, types=float, desc="KS aggregation parameter")
        self.options.declare("ks_band", default=None, allow_none=True,
                             desc="Hz; edge of the frequency window (default: highest tracked mode at 0 m/s)")
        self.options.declare("smooth_rho", default=None, allow_none=True,
                             desc="s/m; adds critical_speed_ks, the smooth minimum of every onset speed")

    def setup(self):
        model = self.options["model"]
        model = model if isinstance(model, Model) else load_model(Path(model))
        self._data = model.model_dump(mode="json")
        self._paths = list(self.options["inputs"])
        for path in self._paths:
            check_path(model, path, self._data)
            self.add_input(input_name(path), val=value_of(self._data, path), units=openmdao_units(field_unit(model, path)))
        for name, (units, _) in OUTPUTS.items():
            self.add_output(name, val=0.0, units=units)
        # the reduced basis the analysis chooses for the initial design (its size and its in-vacuo
        # modes), kept for every design: a basis found again at each point would change the outputs
        # by up to the speed tolerance between neighbouring points and make the partials (taken on a
        # fixed basis, docs/theory.md sec. 8) those of another function
        initial, _, _ = prepare(model, self.options["case"])
        self._initial = initial
        if self.options["smooth_rho"] is not None:
            self.add_output("critical_speed_ks", val=0.0, units="m/s")
        if self.options["required_speed"] is not None:
            self.add_output("damping_ks", val=0.0)
            lo = model.flight.speed_range[0]
            self._ks_speeds = np.linspace(lo, self.options["required_speed"], self.options["ks_points"])
            # floor of |s| (1/s): 10 % of the lowest tracked mode's |s| at 0 m/s; band edge (Hz): the
            # highest tracked mode's frequency there. Both of the initial design, fixed for the whole
            # optimisation (so that they add no derivative of their own)
            start = np.abs(initial.start.roots)
            self._floor = 0.1 * float(start.min())
            band = self.options["ks_band"]
            self._band = float(start.max()) / (2 * np.pi) if band is None else float(band)
        self.declare_partials("*", "*")
        self._cache = (None, None)

    def _point(self, inputs) -> "_Point":
        """The design at ``inputs``, analysed once (compute and compute_partials share it)."""
        x = tuple(float(inputs[input_name(p)][0]) for p in self._paths)
        if self._cache[0] == x:
            return self._cache[1]
        try:
            model = with_values(self._data, dict(zip(self._paths, x)))
            problem = Problem(model, self.options["case"]).on_basis_of(self._initial)
            data = model.model_dump(mode="json")
            point = _Point(model, problem, data, differentiate(problem, [], data, {}))  # the search and its onsets, no field
        except StudyError as exc:
            raise om.AnalysisError(str(exc)) from None
        if self.options["required_speed"] is not None:
            point.damping = DampingRoots.of(problem.matrix, self._ks_speeds, self.options["ks_rho"], self._floor, self._band)
        self._cache = (x, point)
        return point

    def _values(self, inputs) -> dict[str, float]:
        """The outputs at ``inputs``: the search's speeds and the aggregates, no derivatives (a
        line search's trial points need none); the same values as :meth:`_partials`' design."""
        point = self._point(inputs)
        if point.values is not None:
            return point.values
        top = point.model.flight.speed_range[1]
        values = {}
        for name, (_, key) in OUTPUTS.items():
            quantity = point.result.quantity(key)
            values[name] = (0.0 if key == "flutter_frequency_hz" else top) if quantity is None else quantity
        if self.options["smooth_rho"] is not None:
            self._smooth(point)
            values["critical_speed_ks"] = top if point.smooth[0] is None else point.smooth[0]
        if point.damping is not None:
            values["damping_ks"] = point.damping.value
        point.values = values
        return values

    def _smooth(self, point: "_Point") -> None:
        """The smooth minimum of every onset and its derivatives (a full sweep), once per point."""
        if point.smooth is None:
            try:
                every = differentiate(point.problem, self._paths, point.data, self._slopes(point), every=True)
            except StudyError as exc:
                raise om.AnalysisError(str(exc)) from None
            point.smooth = every.smooth_critical(self.options["smooth_rho"])

    def _slopes(self, point: "_Point") -> dict:
        if point.slopes is None:
            point.slopes = {path: matrix_slope(point.problem, path, point.data) for path in self._paths}
        return point.slopes

    def _partials(self, inputs) -> dict:
        """The partials at ``inputs``: of the speeds (the search's onsets, differentiated) and of the aggregates."""
        point = self._point(inputs)
        if point.partials is not None:
            return point.partials
        try:
            slopes = self._slopes(point)
            result = differentiate(point.problem, self._paths, point.data, slopes, result=point.result.result)
        except StudyError as exc:
            raise om.AnalysisError(str(exc)) from None
        partials = {}
        for name, (_, key) in OUTPUTS.items():
            for path in self._paths:
                slope = result.slope(path, key)
                value = slope.value if slope.value is not None else slope.increase
                partials[name, input_name(path)] = 0.0 if result.quantity(key) is None or value is None else value
        if self.options["smooth_rho"] is not None:
            self._smooth(point)
            for path in self._paths:
                partials["critical_speed_ks", input_name(path)] = point.smooth[1][path]
        if point.damping is not None:
            derivatives = point.damping.derivatives(slopes)
            for path in self._paths:
                partials["damping_ks", input_name(path)] = derivatives[path]
        point.partials = partials
        return partials

    def compute(self, inputs, outputs):
        for name, value in self._values(inputs).items():
            outputs[name] = value

    def compute_partials(self, inputs, partials):
        for key, value in self._partials(inputs).items():
            partials[key] = value


@dataclass
class _Point:
    """One design the driver asked for, and what has been computed of it."""

    model: Model
    problem: Problem
    data: dict
    result: Sensitivities  # of no field: the search and its onsets
    damping: DampingRoots | None = None
    values: dict | None = None
    slopes: dict | None = None
    smooth: tuple | None = None
    partials: dict | None = None
