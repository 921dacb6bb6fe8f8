"""The requirement of a flutter clearance and the verdict of each case (docs/clearance.md).

- Speed: a case passes when it is free of flutter and divergence up to its required speed,
  factor x V_D (14 CFR 23.629(c): "any rational analysis ... must cover all speeds up to
  1.2 V_D"; 25.629(b)(1): V_D enlarged by 15 % in equivalent airspeed), or failure_factor x V_D
  for a failure case (25.629(b)(2): up to V_D). The required speed is in the measure of V_D:
  EAS by default, since design airspeeds are equivalent airspeeds (23.335, 25.335), converted
  to the true airspeed of the analysis with the case's density: TAS = EAS sqrt(rho0 / rho),
  rho0 the ISA sea-level density. The critical speed is known to ``analysis.speed_tolerance``
  (the refinement of the crossing): it is not credited, so a case passes only when
  critical - tolerance >= required (in TAS).
- Damping (optional, 23.629(b)(3), 25.629(b)(1) "a proper margin of stability ... up to V_D"):
  with a margin G, every tracked mode's g = 2 Re(s)/|s| must stay at or below -G at every
  speed of the model's sweep up to V_D (the grid speeds, and V_D itself by linear
  interpolation between its neighbours).
- The margin of a case is critical / required - 1 (the same in EAS and TAS at one density);
  None when nothing goes unstable up to the top of the sweep, which covers the required speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dpflutter.clearance.matrix import Case
from dpflutter.errors import ClearanceError
from dpflutter.model.atmosphere import density as isa_density
from dpflutter.model.schema import Clearance, Model

#: ISA sea-level density, kg/m^3 (EAS = TAS sqrt(rho / RHO0)).
RHO0 = isa_density(0.0)
MEASURES = ("EAS", "TAS")


@dataclass(frozen=True)
class Requirement:
    """V_D (m/s, in ``measure``), the factors on it, and the optional damping margin (g)."""

    dive_speed: float
    measure: str = "EAS"
    factor: float = 1.2
    failure_factor: float | None = None
    damping_margin: float | None = None

    def __post_init__(self):
        if self.measure not in MEASURES:
            raise ClearanceError(f"speed measure {self.measure!r}: must be EAS or TAS")
        if not (math.isfinite(self.dive_speed) and self.dive_speed > 0):
            raise ClearanceError(f"dive speed {self.dive_speed!r}: must be a speed > 0 m/s")
        for name in ("factor", "failure_factor"):
            value = getattr(self, name)
            if value is not None and not 1.0 <= value <= 2.0:
                raise ClearanceError(f"{name.replace('_', ' ')} {value!r}: must be in [1, 2]")
        if self.damping_margin is not None and not 0.0 < self.damping_margin < 1.0:
            raise ClearanceError(f"damping margin {self.damping_margin!r}: must be a g in (0, 1)")

    @property
    def required_speed(self) -> float:
        """factor x V_D, m/s in ``measure``."""
        return self.factor * self.dive_speed

    def required_for(self, case: Case) -> float:
        """The required speed of ``case`` (m/s in ``measure``): failure cases use failure_factor."""
        factor = self.failure_factor if (case.failure and self.failure_factor is not None) else self.factor
        return factor * self.dive_speed

    def to_tas(self, speed: float, density: float) -> float:
        """A speed in ``measure`` as true airspeed (m/s) at ``density`` (kg/m^3)."""
        return speed if self.measure == "TAS" else speed * math.sqrt(RHO0 / density)

    def from_tas(self, speed: float, density: float) -> float:
        """A true airspeed (m/s) at ``density`` in ``measure``."""
        return speed if self.measure == "TAS" else speed * math.sqrt(density / RHO0)

    def as_dict(self) -> dict:
        return {"dive_speed": self.dive_speed, "speed_measure": self.measure, "factor": self.factor,
                "failure_factor": self.failure_factor if self.failure_factor is not None else self.factor,
                "damping_margin": self.damping_margin, "required_speed": self.required_speed}


def requirement(model: Model, dive_speed: float | None = None, measure: str | None = None, factor: float | None = None,
                failure_factor: float | None = None, damping_margin: float | None = None) -> Requirement:
    """The requirement: each argument given here overrides the model's ``clearance`` section."""
    section = model.clearance or Clearance()
    speed = dive_speed if dive_speed is not None else section.dive_speed
    if speed is None:
        raise ClearanceError("no dive speed: give --dive-speed V_D (m/s) or clearance.dive_speed in the model file")
    return Requirement(
        dive_speed=float(speed),
        measure=(measure or section.speed_measure).upper(),
        factor=factor if factor is not None else section.factor,
        failure_factor=failure_factor if failure_factor is not None else section.failure_factor,
        damping_margin=damping_margin if damping_margin is not None else section.damping_margin,
    )


@dataclass(frozen=True)
class Verdict:
    """The verdict of one case; speeds in m/s (``*_tas``: true airspeed, others in the requirement's measure)."""

    required_speed: float
    required_speed_tas: float
    critical_speed: float | None
    margin: float | None
    passed: bool
    reason: str
    damping: dict | None = None  # highest g up to V_D: {"limit", "highest_g", "speed_tas", "mode" (from 1), "mode_name_at_0"}


def damping_check(record: dict, dive_tas: float, margin: float) -> dict:
    """Highest g of any tracked mode over the sweep's speeds up to ``dive_tas`` (m/s), with where and which mode."""
    speeds = np.asarray(record["speeds"], dtype=float)
    g = np.array([np.nan if v is None else v for v in record["g_max"]], dtype=float)
    inside = np.flatnonzero(speeds <= dive_tas)
    candidates = [(float(g[k]), float(speeds[k]), record["g_max_mode"][k]) for k in inside if np.isfinite(g[k])]
    if speeds[0] <= dive_tas <= speeds[-1] and np.all(np.isfinite(g)):
        k = int(np.clip(np.searchsorted(speeds, dive_tas), 1, speeds.size - 1))
        share = (dive_tas - speeds[k - 1]) / (speeds[k] - speeds[k - 1])
        mode = record["g_max_mode"][k if share >= 0.5 else k - 1]
        candidates.append((float(np.interp(dive_tas, speeds, g)), float(dive_tas), mode))
    if not candidates:
        return {"limit": -margin, "highest_g": None, "speed_tas": None, "mode": None, "mode_name_at_0": None, "passed": True}
    highest, speed, mode = max(candidates, key=lambda c: c[0])
    names = {m["mode"]: m["name_at_0"] for m in record.get("tracked_modes") or []}
    name = names.get(mode)
    return {"limit": -margin, "highest_g": highest, "speed_tas": speed, "mode": mode, "mode_name_at_0": name,
            "passed": highest <= -margin}


def judge(case: Case, record: dict, requirement: Requirement, tolerance: float) -> Verdict:
    """The verdict of ``case`` from its analysis ``record`` (see the module docstring); tolerance: m/s."""
    rho = record.get("density")
    required = requirement.required_for(case)
    if record.get("error") or rho is None:
        return Verdict(required, math.nan, None, None, False, f"analysis failed: {record.get('error')}")
    required_tas = requirement.to_tas(required, rho)
    critical_tas = record.get("critical_speed")
    critical = None if critical_tas is None else requirement.from_tas(critical_tas, rho)
    margin = None if critical is None else critical / required - 1.0
    speed_ok = critical_tas is None or critical_tas - tolerance >= required_tas
    if critical_tas is None:
        reason = f"no flutter or divergence up to {record['speeds'][-1]:g} m/s TAS (top of the sweep)"
    else:
        reason = (f"{record.get('critical_type')} at {critical:.2f} m/s {requirement.measure}, "
                  f"{'above' if speed_ok else 'below'} the required {required:.2f} m/s")
    damping = None
    if requirement.damping_margin is not None:
        damping = damping_check(record, requirement.to_tas(requirement.dive_speed, rho), requirement.damping_margin)
        if not damping["passed"]:
            reason += (f"; g = {damping['highest_g']:.4f} above -{requirement.damping_margin:g} at "
                       f"{damping['speed_tas']:.1f} m/s TAS (mode {damping['mode']}, {damping['mode_name_at_0']} at 0 m/s)")
    passed = speed_ok and (damping is None or damping["passed"])
    return Verdict(required, required_tas, critical, margin, passed, reason, damping)


def governing(verdicts: list[Verdict]) -> int:
    """Index of the governing case: a failed case before any passed one, then the least margin, then matrix order."""
    def key(i: int):
        v = verdicts[i]
        return (v.passed, math.inf if v.margin is None else v.margin, i)

    return min(range(len(verdicts)), key=key)


def sweep_covers(model: Model, cases: list[Case], models: list[Model], requirement: Requirement) -> None:
    """ClearanceError unless the sweep of every case reaches its required true airspeed."""
    from dpflutter.coupling.system import air_density

    top = model.flight.speed_range[1]
    worst = max(((requirement.to_tas(requirement.required_for(c), air_density(m)), c) for c, m in zip(cases, models)),
                key=lambda t: t[0])
    if worst[0] > top:
        speed, case = worst
        raise ClearanceError(
            f"flight.speed_range: value {list(model.flight.speed_range)}: the sweep must reach the required speed of every "
            f"case; case '{case.name}' needs {speed:.2f} m/s TAS ({requirement.required_for(case):.2f} m/s "
            f"{requirement.measure}); raise the upper bound to at least that")
