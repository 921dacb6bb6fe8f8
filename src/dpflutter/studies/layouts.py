"""Multi-engine layouts (paper Figs. 8-9): N scaled copies of the model's first propeller.

Scaling (paper, "Multi-Engine Layouts"), with s = 1 / sqrt(N) so that the total disc area is kept:

- diameter, blade chord, rotor and nacelle CG distances (lengths of Table 2): times s;
- rotor and nacelle masses (Table 2): times s;
- rotor polar inertia and nacelle inertia, when the model gives them: times s^3 (mass x length^2);
  when it does not, the schema defaults compute them from the scaled masses and lengths, which is
  the same s^3;
- rotational speed: a fixed ``rpm`` giving the rotational blade-tip Mach number ``tip_mach``
  (Omega R = tip_mach * a, ISA speed of sound a at the model's altitude). It replaces a windmilling
  ``advance_ratio``, so N = 1 is not the model's own verification case. The helical tip Mach
  would make the rpm depend on the airspeed of the sweep; the rotational one is the same at every
  speed, as a constant-speed propeller is;
- kept: the number of blades, the non-rotating pitch and yaw frequencies (the mount stiffness
  follows the s^3 inertia), damping ratios, blade lift slope, sense of rotation, and the pivot
  offsets from the elastic axis (they locate the wing's hard point, not the propeller).

The model's other propellers are dropped; its point masses stay. Placement rules: see
:func:`span_positions`.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

from dpflutter.errors import StudyError
from dpflutter.model.atmosphere import speed_of_sound
from dpflutter.model.schema import MAX_ITEMS, Model
from dpflutter.studies.execution import RESULT_FIELDS, Execution, run_points
from dpflutter.studies.sweep import as_model

PLACEMENTS = ("uniform", "inboard", "outboard", "centred")


def scaled_propeller(propeller: dict, engines: int, sound_speed: float, tip_mach: float) -> dict:
    """The propeller (a model-file dict) scaled for ``engines`` engines; see the module docstring.

    sound_speed: m/s. Returns a new dict with a fixed ``rpm`` and no ``advance_ratio``.
    """
    s = 1.0 / math.sqrt(engines)
    scaled = dict(propeller)
    for name in ("diameter", "blade_chord", "rotor_cg", "nacelle_cg", "rotor_mass", "nacelle_mass"):
        scaled[name] = propeller[name] * s
    for name in ("rotor_polar_inertia", "nacelle_inertia"):
        if propeller.get(name) is not None:
            scaled[name] = propeller[name] * s**3
    omega = tip_mach * sound_speed / (0.5 * scaled["diameter"])  # rad/s
    scaled["rpm"] = omega * 60.0 / (2.0 * math.pi)
    scaled["advance_ratio"] = None
    return scaled


def span_positions(rule: str, engines: int, semi_span: float, diameter: float, clearance: float, first: float) -> np.ndarray:
    """Spanwise positions (fractions of the semi-span, root to tip) of ``engines`` discs.

    diameter: m, of one disc; clearance: gap between neighbouring discs as a fraction of the
    diameter, so centres are at least ``pitch = diameter (1 + clearance)`` apart; first: span
    fraction of the model's first propeller. Rules:

    - ``uniform``: centres of N equal strips of the semi-span, ``(k + 1/2) / N``;
    - ``inboard``: packed from the root at the minimum pitch, the first centre ``pitch / 2`` out;
    - ``outboard``: packed from the tip inwards in the same way;
    - ``centred``: packed at the minimum pitch around ``first`` (N = 1 is the model's own
      position), shifted as little as needed to stay within ``[pitch / 2, semi_span - pitch / 2]``.

    Raises StudyError when the discs do not fit on the semi-span without overlapping.
    """
    pitch = diameter * (1.0 + clearance)
    if rule not in PLACEMENTS:
        raise StudyError(f"placement = {rule!r}: must be one of {', '.join(PLACEMENTS)}")
    if engines * pitch > semi_span * (1 + 1e-12):
        raise StudyError(
            f"{engines} engines of {diameter:.3f} m diameter with {clearance:g} clearance do not fit on "
            f"the {semi_span:g} m semi-span ({rule} placement)"
        )
    k = np.arange(engines)
    if rule == "uniform":
        y = (k + 0.5) * semi_span / engines
    elif rule == "inboard":
        y = (k + 0.5) * pitch
    elif rule == "outboard":
        y = semi_span - (k + 0.5) * pitch
    else:
        y = first * semi_span + (k - (engines - 1) / 2) * pitch
        y += np.clip(y[0], pitch / 2, None) - y[0]
        y -= np.clip(y[-1] - (semi_span - pitch / 2), 0.0, None)
    return np.sort(y) / semi_span


def layout_model(model: Model, engines: int, rule: str = "uniform", tip_mach: float = 0.7, clearance: float = 0.1) -> Model:
    """The model with its propellers replaced by ``engines`` scaled copies of the first one, placed by ``rule``."""
    if not model.propellers:
        raise StudyError("a layout study needs a model with at least one propeller (the one it scales)")
    if model.flight.altitude is None:
        raise StudyError("a layout study needs flight.altitude (for the speed of sound of the tip Mach number)")
    if not (isinstance(engines, (int, np.integer)) and engines >= 1):
        raise StudyError(f"engines = {engines!r}: must be a whole number >= 1")
    if not (0.0 < tip_mach < 1.5):
        raise StudyError(f"tip_mach = {tip_mach!r}: must be in (0, 1.5)")
    data = model.model_dump(mode="json")
    first = data["propellers"][0]
    prop = scaled_propeller(first, int(engines), speed_of_sound(model.flight.altitude), tip_mach)
    positions = span_positions(rule, int(engines), model.wing.semi_span, prop["diameter"], clearance, first["span_position"])
    data["propellers"] = [prop | {"span_position": float(eta)} for eta in positions]
    return Model.model_validate(data)


def parse_engines(text: str) -> list[int]:
    """``"1-5"`` or ``"1,2,4"`` -> engine counts."""
    try:
        if "-" in text:
            lo, hi = (int(v) for v in text.split("-"))
            counts = list(range(lo, min(hi, MAX_ITEMS + 1) + 1))  # never builds more than the schema allows
        else:
            counts = [int(v) for v in text.split(",")]
    except ValueError:
        counts = []
    if not counts or min(counts) < 1:
        raise StudyError(f"engines {text!r}: expected a range like 1-5 or a comma list of whole numbers >= 1")
    if max(counts) > MAX_ITEMS:
        raise StudyError(f"engines {text!r}: at most {MAX_ITEMS} propellers per model (the schema's limit)")
    return counts


@dataclass(frozen=True)
class LayoutResult:
    """Critical speeds (m/s) of each layout; ``models[i]`` has ``engines[i]`` propellers."""

    engines: list[int]
    placement: str
    case: str
    models: list[Model]
    records: list[dict]
    computed: int
    reused: int
    seconds: float

    def to_dataframe(self) -> "pd.DataFrame":
        """One row per layout: engines, diameter (m), rpm, span positions, then the result fields."""
        import pandas as pd  # here: pandas costs 0.2 s of start-up to every command

        frame = pd.DataFrame({
            "engines": self.engines,
            "diameter": [m.propellers[0].diameter for m in self.models],
            "rpm": [m.propellers[0].rpm for m in self.models],
            "span_positions": [[p.span_position for p in m.propellers] for m in self.models],
        })
        return pd.concat([frame, pd.DataFrame.from_records(self.records, columns=list(RESULT_FIELDS))], axis=1)

    def as_dict(self) -> dict:
        """JSON-ready: lists in the order of ``engines``."""
        frame = self.to_dataframe()
        columns = {c: frame[c].tolist() for c in ("diameter", "rpm", "span_positions")}
        return {
            "engines": self.engines, "placement": self.placement, "case": self.case, **columns,
            **{f: [r[f] for r in self.records] for f in RESULT_FIELDS},
            "computed": self.computed, "reused": self.reused, "seconds": self.seconds,
        }


def layouts(
    model: Model | str | os.PathLike,
    engines: Sequence[int] = (1, 2, 3, 4, 5),
    placement: str = "uniform",
    case: str = "coupled",
    *,
    tip_mach: float = 0.7,
    clearance: float = 0.1,
    workers: int | None = None,
    scheduler: str | None = None,
    store: str | os.PathLike | None = None,
    progress: bool = False,
    patience: float | None = None,
) -> LayoutResult:
    """Critical speeds of the layouts with each number of ``engines`` (paper Fig. 9).

    Execution options as in :func:`dpflutter.sweep`.
    """
    base = as_model(model)
    counts = [int(n) for n in engines]
    models = [layout_model(base, n, placement, tip_mach, clearance) for n in counts]
    labels = [{"engines": n, "placement": placement} for n in counts]
    execution = Execution(workers=workers, scheduler=scheduler, store=store, progress=progress, patience=patience)
    outcome = run_points(models, labels, case, execution, description="layouts")
    return LayoutResult(counts, placement, case, models, outcome.results, outcome.computed, outcome.reused, outcome.seconds)
