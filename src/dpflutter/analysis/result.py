"""The result of a flutter analysis: tracked roots, every crossing, the critical speed, what the modes are."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from dpflutter.analysis.findings import findings
from dpflutter.coupling.participation import Participation
from dpflutter.coupling.system import air_density, lattice_summary
from dpflutter.solve.certified import Certified
from dpflutter.solve.critical import Crossing, first_onset

if TYPE_CHECKING:
    from dpflutter.analysis.basis import BasisChoice
    from dpflutter.analysis.problem import Problem


@dataclass(frozen=True)
class FlutterResult:
    """Tracked roots over the requested speeds and every crossing from 0 m/s to the top speed.

    roots: (s, m) complex eigenvalues (1/s) of the m tracked modes at ``speeds`` (m/s), the
    requested range. crossings: every flutter and divergence crossing found from 0 m/s up to the
    top of the range, including those below it (:meth:`below_range`): the range says where to
    tabulate and plot, not where an instability may be. Damping conventions (docs/theory.md):
    g = 2 Re(root)/|root| (V-g convention, positive = unstable) and damping_ratio =
    -Re(root)/|root| (positive = stable), so g = -2 damping_ratio. Modes are numbered from 1 in
    everything a user sees (tables, JSON, plots); ``Crossing.mode`` is the 0-based index.

    Two names per mode, never to be mixed up: ``mode_names[m]`` is tracked mode m's shape at
    0 m/s (how the table lists it), :meth:`crossing_name` a crossing's shape at the crossing
    (a flutter mode's shape at onset is a coalescence of several, so it differs).
    """

    name: str
    case: str
    density: float
    speeds: np.ndarray
    roots: np.ndarray
    mode_names: list[str]
    natural_frequencies_hz: np.ndarray
    start_frequencies_hz: np.ndarray  # of the tracked modes at 0 m/s (with the air's apparent mass)
    crossings: list[Crossing] = field(default_factory=list)
    participations: list[Participation | None] = field(default_factory=list)  # per crossing
    mode_participations: list[Participation] = field(default_factory=list)  # per tracked mode, at 0 m/s
    warnings: list[str] = field(default_factory=list)
    basis: "BasisChoice | None" = None  # the reduced basis used and its convergence estimate
    #: the prepared problem the result was solved from (for the mode shapes of :meth:`to_xarray`)
    problem: "Problem | None" = field(default=None, repr=False, compare=False)

    @property
    def frequency_hz(self) -> np.ndarray:
        return np.abs(self.roots.imag) / (2 * np.pi)

    @property
    def g(self) -> np.ndarray:
        return 2.0 * self.roots.real / np.maximum(np.abs(self.roots), 1e-300)

    @property
    def damping_ratio(self) -> np.ndarray:
        return -0.5 * self.g

    @property
    def critical(self) -> Crossing | None:
        """The lowest onset of any kind, wherever it lies below the top speed."""
        return first_onset(self.crossings)

    @property
    def flutter(self) -> Crossing | None:
        return first_onset(self.crossings, "flutter")

    @property
    def divergence(self) -> Crossing | None:
        return first_onset(self.crossings, "divergence")

    @property
    def critical_speed(self) -> float | None:
        return self.critical.speed if self.critical else None

    @property
    def critical_type(self) -> str | None:
        return self.critical.kind if self.critical else None

    @property
    def aerodynamics(self) -> dict | None:
        """The wing's aerodynamic model and the compressibility correction the result was computed
        with; for the doublet lattice also its panels, lag poles and fit error
        (:func:`dpflutter.coupling.system.lattice_summary`)."""
        if self.problem is None:
            return None
        model = self.problem.model
        out = {"model": model.wing.aerodynamic_model, "compressibility": model.flight.compressibility}
        if model.wing.aerodynamic_model == "doublet-lattice" and self.case != "propellers-only":
            out["lattice"] = lattice_summary(model)
        return out

    def below_range(self, crossing: Crossing) -> bool:
        """Whether a crossing lies below the lowest requested speed."""
        return bool(crossing.speed < self.speeds[0])

    def participation_of(self, crossing: Crossing | None) -> Participation | None:
        if crossing is None or not self.participations:
            return None
        return self.participations[self.crossings.index(crossing)]

    def crossing_name(self, crossing: Crossing | None) -> str | None:
        """The crossing mode's shape at the crossing (participation), else its tracked name (its shape at 0 m/s)."""
        if crossing is None:
            return None
        part = self.participation_of(crossing)
        if part is not None:
            return part.name
        return self.mode_names[crossing.mode] if crossing.mode is not None else None

    def to_xarray(self):
        """The result as an ``xarray.Dataset`` (speed x mode; crossings and their mode shapes): :mod:`dpflutter.io.labelled`."""
        from dpflutter.io.labelled import flutter_dataset

        return flutter_dataset(self)

    def summary(self) -> dict:
        """JSON-ready summary: critical speeds (m/s), frequencies (Hz), what the modes are, all crossings.

        Every ``mode`` number counts from 1, as in the tables and plots: ``tracked_modes`` lists
        each tracked mode with its number, its shape at 0 m/s (``name_at_0``) and its frequency
        there. ``critical_mode``, ``flutter_mode``, ``divergence_mode`` and each crossing's
        ``shape_at_crossing`` are the shapes at the crossing; a crossing's ``mode_name_at_0`` is
        its tracked mode's name in ``tracked_modes``. ``whirl`` (``critical_whirl``) is given only
        for a flutter mode in which propellers whirl (forward or backward).
        """
        crit, flut, div = self.critical, self.flutter, self.divergence

        def shares(c):
            part = self.participation_of(c)
            return part.as_list() if part is not None else None

        def whirl(c):
            part = self.participation_of(c)
            return part.whirl if part is not None and c.kind == "flutter" else None

        def crossing(c):
            number = {k: v for k, v in c.as_dict().items() if k != "mode_name"}
            return {
                **number,
                "mode_name_at_0": self.mode_names[c.mode] if c.mode is not None else None,
                "shape_at_crossing": self.crossing_name(c),
                "participation": shares(c),
                **({"whirl": whirl(c)} if whirl(c) else {}),
                "below_range": self.below_range(c),
            }

        return {
            "name": self.name,
            "case": self.case,
            "density": self.density,
            "aerodynamics": self.aerodynamics,
            "critical_speed": crit.speed if crit else None,
            "critical_type": crit.kind if crit else None,
            "critical_frequency_hz": crit.frequency_hz if crit else None,
            "critical_mode": self.crossing_name(crit),
            "critical_participation": shares(crit),
            **({"critical_whirl": whirl(crit)} if crit is not None and whirl(crit) else {}),
            "critical_below_range": self.below_range(crit) if crit else None,
            "flutter_speed": flut.speed if flut else None,
            "flutter_frequency_hz": flut.frequency_hz if flut else None,
            "flutter_mode": self.crossing_name(flut),
            "divergence_speed": div.speed if div else None,
            "divergence_mode": self.crossing_name(div),
            "natural_frequencies_hz": [float(f) for f in self.natural_frequencies_hz],
            "tracked_modes": [
                {"mode": m + 1, "name_at_0": name, "frequency_hz_at_0": float(f)}
                for m, (name, f) in enumerate(zip(self.mode_names, self.start_frequencies_hz))
            ],
            "crossings": [crossing(c) for c in self.crossings],
            "speed_range": [float(self.speeds[0]), float(self.speeds[-1])],
            "basis": self.basis.as_dict() if self.basis is not None else None,
            "warnings": list(self.warnings),
        }


def from_crossings(problem: "Problem", speeds: np.ndarray, roots: np.ndarray, found: list, name_modes: bool = True,
           certified: Certified | None = None) -> FlutterResult:
    """The result of an analysis from its crossings: names of the tracked modes and of each crossing from their shapes, warnings.

    name_modes: False leaves the tracked modes numbered only (the fast search of design studies
    reports the crossings' modes, which are still named from their shapes); certified: the
    certified search's result (growth beyond the frequency limit is warned about). roots with
    no column: no mode was tracked (nor is one listed, nor are the roots at 0 m/s solved for it).
    """
    model = problem.model
    if roots.shape[1] == 0:
        modes, names, start_frequencies = [], [], np.zeros(0)
    else:
        start = problem.start
        modes = [problem.participation(start.vectors[:, k], start.left_of(k)) for k in range(start.roots.size)] if name_modes else []
        names = [p.name for p in modes] if name_modes else [f"mode {k + 1}" for k in range(start.roots.size)]
        start_frequencies = np.abs(start.roots.imag) / (2 * np.pi)
    crossings, warnings = findings(problem, found, speeds, certified)
    return FlutterResult(
        name=model.name,
        case=problem.case,
        density=air_density(model),
        speeds=speeds,
        roots=roots,
        mode_names=names,
        natural_frequencies_hz=problem.vacuum_modes.frequencies_hz,
        start_frequencies_hz=start_frequencies,
        crossings=crossings,
        participations=[problem.participation(c.vector, c.left) if c.vector is not None else None for c in crossings],
        mode_participations=modes,
        warnings=warnings,
        problem=problem,
    )
