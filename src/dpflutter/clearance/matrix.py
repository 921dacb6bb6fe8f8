"""The case matrix of a flutter clearance: the nominal model, then one change at a time.

A case is typed data: its name, and the ``changes`` (model-file field path -> value) that turn
the model into it. Applying the changes to the model file and running ``dpflutter flutter``
reproduces the case (:func:`dpflutter.studies.paths.apply_changes`). The settings come from the
model's optional ``clearance`` section (:class:`dpflutter.model.schema.Clearance`, defaults
there); docs/clearance.md explains each case and the rule it answers.

Mount stiffness enters the model through the non-rotating frequencies, K = I_n (2 pi f)^2
(:func:`dpflutter.coupling.propeller.add_propeller`), so a stiffness factor r is the frequency
factor sqrt(r). The mount damping *ratio* is kept when the stiffness changes (elastomeric
mounts damp in proportion to their stiffness); the minimum-damping case sets it.

A failed mount element: the mount is N equal elements (isolators or struts) spaced evenly round
the thrust axis, each of axial stiffness k at radius a. A rotation theta about an axis in the
disc plane stretches element j (at angle phi_j from that axis) by theta a sin(phi_j), so that
axis' stiffness is k a^2 sum sin^2(phi_j) = k a^2 N / 2 for N >= 3. Losing the element that
lies across the axis (sin^2 = 1) removes k a^2, that is 2/N of the axis' stiffness, and nothing
of the other axis' (cos^2 = 0), with no cross-stiffness (sin cos = 0): the mount stays
diagonal, as Reed's model is. One case per axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

from dpflutter.errors import ClearanceError, StudyError
from dpflutter.io.tables import engineering
from dpflutter.model.schema import Clearance, Model
from dpflutter.studies.paths import apply_changes, validated, value_at

#: Kinds of case, in matrix order.
KINDS = ("nominal", "mount stiffness", "mount damping", "mount failure", "rotational speed", "tolerance")

#: The rule each kind of case answers (docs/clearance.md quotes them).
RULES = {
    "nominal": "14 CFR 23.629(a), (c); 25.629(b)(1)",
    "mount stiffness": "14 CFR 23.629(e)(2): engine-mount stiffness variations",
    "mount damping": "14 CFR 23.629(e)(2): engine-mount damping variations",
    "mount failure": "14 CFR 25.629(d)(4), (d)(5): failure of a single element supporting an engine",
    "rotational speed": "14 CFR 25.629(a), (d)(7): whirl modes at the propeller's operating speeds",
    "tolerance": "14 CFR 23.629(a)(1): tolerances on quantities which affect flutter",
}


@dataclass(frozen=True)
class Case:
    """One case of the matrix.

    changes: model-file field path -> value (number, [root, tip] list, or None to unset a key);
    failure: a failure condition, cleared to ``failure_factor`` x V_D; altitude: m, the ISA
    altitude the case sets (None: the model's own flight condition).
    """

    name: str
    kind: str
    description: str
    changes: dict[str, Any] = field(default_factory=dict)
    failure: bool = False
    altitude: float | None = None

    @property
    def rule(self) -> str:
        return RULES[self.kind]


def percent(factor: float) -> str:
    """0.5 -> '50 %'."""
    return f"{100 * factor:.4g} %"


def mount_cases(index: int, frequencies: tuple[float, float], settings: Clearance) -> list[Case]:
    """Degraded pitch, yaw and both; minimum damping; a failed element on each axis (module docstring).

    frequencies: the propeller's (pitch, yaw) non-rotating frequencies, Hz.
    """
    where = f"propellers[{index}]"
    paths = (f"{where}.pitch_frequency", f"{where}.yaw_frequency")
    r = settings.mount_stiffness_factor
    root = math.sqrt(r)

    def degraded(axes: tuple[int, ...], factor: float) -> dict[str, float]:
        return {paths[a]: frequencies[a] * math.sqrt(factor) for a in axes}

    def said(changes: dict[str, float]) -> str:
        return ", ".join(f"{p.split('.')[-1].split('_')[0]} frequency {frequencies[paths.index(p)]:.4g} -> {v:.4g} Hz"
                         for p, v in changes.items())

    cases = []
    for axes, label in (((0,), "pitch"), ((1,), "yaw"), ((0, 1), "pitch and yaw")):
        changes = degraded(axes, r)
        cases.append(Case(f"{where}: {label} mount stiffness {percent(r)}", "mount stiffness",
                          f"{label} mount stiffness x {r:g} (frequency x {root:.4g}): {said(changes)}", changes))
    zeta = settings.minimum_mount_damping
    cases.append(Case(f"{where}: minimum mount damping {zeta:g}", "mount damping",
                      f"pitch and yaw mount damping ratios set to {zeta:g}",
                      {f"{where}.pitch_damping": zeta, f"{where}.yaw_damping": zeta}))
    n = settings.mount_elements
    kept = 1.0 - 2.0 / n
    for axis, label in ((0, "pitch"), (1, "yaw")):
        changes = degraded((axis,), kept)
        cases.append(Case(
            f"{where}: failed mount element ({label})", "mount failure",
            f"one of {n} mount elements lost, the one across the {label} axis: {label} stiffness x {kept:.4g} "
            f"(2/{n} lost), {said(changes)}", changes, failure=True))
    return cases


def rotor_cases(index: int, settings: Clearance) -> list[Case]:
    """Maximum rpm and windmilling, where the clearance section gives them for this propeller."""
    if index >= len(settings.propellers):
        return []
    where, given = f"propellers[{index}]", settings.propellers[index]
    cases = []
    if given.max_rpm is not None:
        cases.append(Case(f"{where}: maximum rpm {given.max_rpm:g}", "rotational speed",
                          f"fixed rotational speed {given.max_rpm:g} rev/min",
                          {f"{where}.rpm": given.max_rpm, f"{where}.advance_ratio": None}))
    if given.windmilling_advance_ratio is not None:
        j = given.windmilling_advance_ratio
        cases.append(Case(f"{where}: windmilling J = {j:g}", "rotational speed",
                          f"windmilling at advance ratio J = V / (n D) = {j:g} (rpm follows the airspeed)",
                          {f"{where}.advance_ratio": j, f"{where}.rpm": None}))
    return cases


def tolerance_cases(data: dict, tolerances: dict[str, float]) -> list[Case]:
    """Two cases per toleranced field: its value (or each [root, tip] entry) times 1 - t and 1 + t."""
    cases = []
    for path, t in tolerances.items():
        try:
            value = value_at(data, path)
        except StudyError as exc:
            raise ClearanceError(f"clearance.tolerances: {exc}") from None
        numbers = value if isinstance(value, list) else [value]
        if value is None:
            raise ClearanceError(f"clearance.tolerances: {path}: is not set in the model (its default is computed); "
                                 "give its value in the model file to apply a tolerance")
        if not numbers or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in numbers):
            raise ClearanceError(f"clearance.tolerances: {path}: is {value!r}, not a number or a list of numbers")
        for sign in (-1.0, 1.0):
            scaled = [v * (1.0 + sign * t) for v in numbers]
            new = scaled if isinstance(value, list) else scaled[0]
            cases.append(Case(f"{path} {'-' if sign < 0 else '+'}{percent(t)}", "tolerance",
                              f"{path} {engineering(value)} -> {engineering(new)}", {path: new}))
    return cases


#: Tolerances applied when the clearance section gives none (23.629(a)(1): "tolerances on
#: quantities which affect flutter"): +-10 % on the wing's flapwise and torsional stiffness, the
#: quantities flutter and divergence depend on most, and a usual band between a beam model's
#: stiffness and a ground vibration test's (+-10 % in stiffness is +-5 % in frequency).
DEFAULT_TOLERANCES = {"wing.bending_stiffness": 0.1, "wing.torsional_stiffness": 0.1}
#: Altitude added when the clearance section and the command give none: ISA sea level, the bottom
#: of every flight envelope, besides the model's own flight condition (the envelope's ceiling is
#: the aircraft's: give it with clearance.altitudes or --altitudes).
DEFAULT_ALTITUDES = (0.0,)


def default_tolerances(model: Model) -> dict[str, float]:
    """:data:`DEFAULT_TOLERANCES` of the fields the model gives (none with a 6x6 stiffness_matrix)."""
    wing = model.wing
    return {path: t for path, t in DEFAULT_TOLERANCES.items() if getattr(wing, path.split(".")[1]) is not None}


def altitude_changes(model: Model, altitude: float) -> dict[str, Any]:
    """Changes that put the model at an ISA altitude (m); a model given by density loses it."""
    return {"flight.altitude": altitude} | ({"flight.density": None} if model.flight.density is not None else {})


def case_matrix(model: Model, altitudes: Sequence[float] | None = None) -> list[Case]:
    """Every case, in order: nominal, each propeller's mount and rotor cases, tolerances; then the same at each altitude.

    altitudes: m, ISA altitudes of the envelope (default: the clearance section's, else
    :data:`DEFAULT_ALTITUDES`). The model's own flight condition comes first and is not repeated.
    Tolerances: the clearance section's (``{}``: none), else :func:`default_tolerances`. A case that changes
    nothing (a damping already at its minimum) is left out.
    """
    settings = model.clearance or Clearance()
    data = model.model_dump(mode="json")
    base = [Case("nominal", "nominal", "the model as given")]
    for i, p in enumerate(model.propellers):
        base += mount_cases(i, (p.pitch_frequency, p.yaw_frequency), settings)
        base += rotor_cases(i, settings)
    given = "tolerances" in settings.model_fields_set  # tolerances: {} in the file means none
    base += tolerance_cases(data, dict(settings.tolerances) if given else default_tolerances(model))
    base = [c for c in base if c.kind == "nominal" or apply_changes(data, c.changes) != data]
    heights = (settings.altitudes or DEFAULT_ALTITUDES) if altitudes is None else tuple(altitudes)
    cases = list(base)
    for h in dict.fromkeys(float(h) for h in heights):
        if model.flight.altitude is not None and h == model.flight.altitude:
            continue
        extra = altitude_changes(model, h)
        cases += [Case(f"{c.name} at {h:g} m", c.kind, f"{c.description}; ISA altitude {h:g} m",
                       c.changes | extra, c.failure, h) for c in base]
    return cases


def case_models(model: Model, cases: Sequence[Case]) -> list[Model]:
    """The validated model of each case; ClearanceError naming the case if one is not a valid model."""
    data = model.model_dump(mode="json")
    out = []
    for case in cases:
        try:
            out.append(validated(apply_changes(data, case.changes), f"case '{case.name}'"))
        except StudyError as exc:
            raise ClearanceError(str(exc)) from None
    return out
