"""A model and case prepared for solving: the assembled system, its state matrix, modes and their names."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from dpflutter.coupling.participation import Participation, ParticipationBasis, participation, participation_basis
from dpflutter.coupling.system import build_system, in_selection_of
from dpflutter.errors import AnalysisError
from dpflutter.model.resources import memory_problem
from dpflutter.model.schema import Model
from dpflutter.solve.assignment import assignment
from dpflutter.solve.critical import is_real
from dpflutter.solve.parametric import ParametricMatrix, SecondOrderSystem
from dpflutter.solve.inverse import left_eigenvector
from dpflutter.solve.tracking import spectra
from dpflutter.structure.modes import Modes, natural_modes


@dataclass(frozen=True)
class Start:
    """The tracked modes at 0 m/s: roots (m,), unit right eigenvectors (N, m), every eigenvalue (N,),
    and unit left eigenvectors (N, m; NaN where inverse iteration did not settle)."""

    roots: np.ndarray
    vectors: np.ndarray
    every: np.ndarray
    left: np.ndarray

    def left_of(self, k: int) -> np.ndarray | None:
        return None if np.isnan(self.left[0, k]) else self.left[:, k]


@dataclass(frozen=True)
class Problem:
    """A model and case prepared for solving: state matrix and in-vacuo modes (built once).

    modes: the number of in-vacuo modes the structure is projected on, None for full order, or
    "model" (the default): the model's ``analysis.reduced_modes`` when it is a number, else full
    order. The 'auto' choice is made by :func:`dpflutter.analysis.basis.prepare`, which tries
    several sizes on problems that share one assembly (:meth:`reduced`).
    """

    model: Model
    case: str = "coupled"
    modes: int | str | None = "model"
    #: spectra of :attr:`matrix` a fast search solved, by speed (m/s): a full sweep of this problem
    #: takes them (and empties this) instead of solving those speeds again (:func:`dpflutter.analysis.solve`)
    solved_spectra: dict = field(default_factory=dict, repr=False, compare=False)
    #: the certified onsets a fast search found on :attr:`matrix`, by top speed (m/s): a full sweep of
    #: this problem over the same speeds takes them (:class:`dpflutter.solve.certified.Certified`)
    certified: dict = field(default_factory=dict, repr=False, compare=False)
    #: the model whose choice of kept coordinates the system takes (a wing with rigid components:
    #: :func:`dpflutter.coupling.system.in_selection_of`); None: this model's own
    coordinates_of: Model | None = field(default=None, repr=False, compare=False)

    def reduced(self, modes: int | None) -> "Problem":
        """The same problem on a basis of ``modes`` in-vacuo modes (None: full order), sharing the
        assembled system and its modes. A cluster of near-coincident modes is never cut."""
        if modes is not None:
            freqs = self.vacuum_modes.frequencies_hz
            modes = min(modes, freqs.size)
            while modes < freqs.size and freqs[modes] < (1 + CLUSTER) * freqs[modes - 1]:
                modes += 1
            if modes == freqs.size:
                modes = None
        other = Problem(self.model, self.case, modes, coordinates_of=self.coordinates_of)
        for name in ("system", "full_matrix", "vacuum_modes", "basis"):
            if name in self.__dict__:
                other.__dict__[name] = self.__dict__[name]
        return other

    def on_basis_of(self, other: "Problem") -> "Problem":
        """This problem's model on ``other``'s reduced basis: its size and its in-vacuo modes, not
        the ones of this model (which a change of the model would change). A fixed basis for a
        design that moves (docs/theory.md, sec. 8); ``other`` at full order gives full order."""
        problem = Problem(self.model, self.case, other.basis_size, coordinates_of=other.coordinate_model)
        if other.basis_size is not None:
            if problem.system.labels != other.system.labels:  # the modes' rows are other's coordinates
                raise AnalysisError("the design has other coordinates than the one whose basis it keeps "
                                    "(another mesh, or another rank of the rigid-component constraints)")
            problem.__dict__["vacuum_modes"] = other.vacuum_modes  # as reduced() shares its cache
        return problem

    @property
    def coordinate_model(self) -> Model:
        """The model whose choice of kept coordinates :attr:`system` takes: :attr:`coordinates_of`, or this one."""
        return self.model if self.coordinates_of is None else self.coordinates_of

    @property
    def basis_size(self) -> int | None:
        """Modes of the reduced basis in use (None: full order)."""
        setting = self.model.analysis.reduced_modes if self.modes == "model" else self.modes
        return setting if isinstance(setting, int) else None

    def __post_init__(self):
        problem = memory_problem(self.model)
        if problem:
            raise AnalysisError(f"wing.elements: value {self.model.wing.elements}: {problem}")

    @cached_property
    def system(self) -> SecondOrderSystem:
        """The assembled system (rigid law components eliminated, in the coordinates that
        :attr:`coordinates_of` keeps), full order."""
        system = build_system(self.model, self.case)
        if self.coordinates_of is None:
            return system
        kept = in_selection_of(system, self.model, self.coordinates_of, self.case)
        if kept is None:
            raise AnalysisError("the design has other coordinates than the one whose choice it keeps "
                                "(another mesh, or another rank of the rigid-component constraints)")
        return kept

    @cached_property
    def full_matrix(self) -> ParametricMatrix:
        """State matrix of the full (unreduced) system, with no root growing at rest
        (:meth:`~dpflutter.solve.parametric.ParametricMatrix.dissipative_at_rest`)."""
        return self.system.state_matrix().dissipative_at_rest()

    @cached_property
    def solver_system(self) -> SecondOrderSystem:
        """The system the solvers use: the full one, or its projection on :attr:`basis_size` modes
        with the lag states that those modes drive (:attr:`lag_basis`)."""
        if not self._reduces:
            return self.system
        from dpflutter.solve.reduction import on_lag_basis

        return on_lag_basis(*self._own_projection)

    def on_solver_basis(self, system: SecondOrderSystem) -> SecondOrderSystem:
        """``system`` (in the coordinates of :attr:`system`, e.g. a changed model's) on this problem's solver basis.

        The basis is this problem's, not one found again for ``system``: a reduced model's eigenvalues
        depend on its basis, so differences of state matrices need one fixed basis (docs/theory.md, sec. 8).
        The same holds for the lag states kept (:attr:`lag_basis`).
        """
        if not self._reduces:
            return system
        if system is self.system:
            return self.solver_system
        from dpflutter.solve.reduction import on_lag_basis

        return on_lag_basis(self._on_modes(system), self.lag_basis)

    @property
    def lag_basis(self) -> np.ndarray | None:
        """The lag states that the motion on the reduced basis drives (:func:`dpflutter.solve.reduction.lag_basis`
        of this problem's own system; the same for every system put on this basis); None: all of them."""
        return self._own_projection[1] if self._reduces else None

    @property
    def _reduces(self) -> bool:
        size = self.basis_size
        return size is not None and size < self.system.n

    def _on_modes(self, system: SecondOrderSystem) -> SecondOrderSystem:
        from dpflutter.solve.reduction import modal_reduction

        modes = self.vacuum_modes
        return modal_reduction(system, modes.shapes, self.basis_size, modes.left)

    @cached_property
    def _own_projection(self) -> tuple[SecondOrderSystem, np.ndarray | None]:
        """This problem's system on the modes, all lag states kept, and its driven lag states."""
        from dpflutter.solve.reduction import lag_basis

        projected = self._on_modes(self.system)
        return projected, lag_basis(projected)

    @cached_property
    def matrix(self) -> ParametricMatrix:
        """State matrix the solvers use (of :attr:`solver_system`), with no root growing at rest."""
        return self.full_matrix if self.solver_system is self.system else self.solver_system.state_matrix().dissipative_at_rest()

    @cached_property
    def vacuum_modes(self) -> Modes:
        """Natural modes without air: the structure's stiffness at U = 0 with its own mass."""
        system = self.system
        mass = system.mass if system.vacuum_mass is None else system.vacuum_mass
        return natural_modes(system.matrix("stiffness", 0.0), mass)

    @cached_property
    def named_vacuum_modes(self) -> Modes:
        """:attr:`vacuum_modes` on the physical DOFs (``system.physical_labels``), each named from its shape."""
        modes = self.vacuum_modes
        names = [p.name for p in self.mode_participation(modes)]
        return Modes(modes.frequencies_hz, self.system.to_physical(modes.shapes), names)

    @cached_property
    def frequency_limit(self) -> float:
        """The aerodynamic model's range of validity, rad/s: ``analysis.frequency_limit``, or by default
        LIMIT_FACTOR times the in-vacuo frequency of the (tracked_modes + 2 x propellers)-th mode
        (each propeller adds a pitch and a yaw mount mode, so the tracked_modes lowest wing modes lie
        below it). Strip theory and Reed's derivatives describe the low modes that the beam resolves;
        a root far above them (an unresolved kHz beam mode) growing is outside the model."""
        given = self.model.analysis.frequency_limit
        if given is not None:
            return 2 * np.pi * float(given)
        freqs = self.vacuum_modes.frequencies_hz
        propellers = 0 if self.case == "wing-only" else len(self.model.propellers)
        index = min(self.model.analysis.tracked_modes + 2 * propellers, freqs.size) - 1
        return 2 * np.pi * LIMIT_FACTOR * float(freqs[index])

    @cached_property
    def basis(self) -> ParticipationBasis:
        """The named basis that modes are described in (wing in-vacuo modes, propeller angles)."""
        return participation_basis(self.model, self.case)

    def physical(self, vector: np.ndarray) -> np.ndarray:
        """Physical coordinates (nodal DOFs, propeller angles) of a state vector of :attr:`matrix`."""
        system = self.solver_system
        return system.to_physical(vector[: system.n])

    @cached_property
    def members(self) -> np.ndarray:
        """B: the basis members' amplitudes from the solver's coordinates, b = B q."""
        system = self.solver_system
        expansion = system.expansion if system.expansion is not None else np.eye(system.n)
        return self.basis.amplitudes(expansion)

    def participation(self, vector: np.ndarray, left: np.ndarray | None) -> Participation:
        """What the mode with right and left state vectors ``vector``, ``left`` (exp(s t), Im s >= 0)
        is made of (coupling.participation). The dual is the mode's second-order left eigenvector
        psi (psi^H (s^2 M + s C + K) = 0), M^-H times the left state vector's velocity part, taken
        to the basis like a displacement: psi = phi for an undamped symmetric structure."""
        system = self.solver_system
        n = system.n
        dual = None if left is None else self.members @ np.linalg.solve(system.mass.conj().T, left[n : 2 * n])
        return participation(self.basis, self.members @ vector[:n], dual)

    def mode_participation(self, modes: Modes) -> list[Participation]:
        """Composition of in-vacuo modes of :attr:`system`: right shapes, and their left modes as duals."""
        system = self.system
        expansion = system.expansion if system.expansion is not None else np.eye(system.n)
        b = self.basis.amplitudes(expansion)
        right = b @ modes.shapes
        duals = None if modes.left is None else b @ modes.left
        return [participation(self.basis, right[:, k], None if duals is None else duals[:, k]) for k in range(right.shape[1])]

    @cached_property
    def start(self) -> Start:
        """The lowest ``analysis.tracked_modes`` oscillatory roots at 0 m/s (ascending frequency),
        with the rest of a cluster of near-coincident roots the last one belongs to (CLUSTER).

        Oscillatory: not real within the rounding level (the Wagner lag states are real roots, at 0).
        Their eigenvectors are taken just above 0 m/s (at START_OFFSET of the speed tolerance): at
        0 m/s identical propellers have exactly coincident roots, whose eigenvectors are any
        combination; as soon as air flows the roots split and the vectors become those the
        tracking follows (first-order degenerate perturbation), so they are the ones to start from.
        """
        matrix = self.matrix
        spectrum = spectra(matrix, np.array([0.0]))[0]
        rounding = matrix.rounding(0.0)
        oscillatory = ~is_real(spectrum.values, rounding) & (spectrum.values.imag > 0)
        index = np.flatnonzero(oscillatory)
        index = index[np.argsort(spectrum.values[index].imag)]
        count = min(self.model.analysis.tracked_modes, index.size)
        while count < index.size and spectrum.values[index[count]].imag < (1 + CLUSTER) * spectrum.values[index[count - 1]].imag:
            count += 1  # a cluster of near-coincident roots is tracked whole
        index = index[:count]
        roots = spectrum.values[index]
        offset = START_OFFSET * self.model.analysis.speed_tolerance
        above = spectra(matrix, np.array([offset]))[0]
        rows, cols = assignment(np.abs(roots[:, None] - above.values[None, :]))
        chosen = cols[np.argsort(rows)]
        a = matrix.at(offset)
        lefts = [left_eigenvector(a, value) for value in above.values[chosen]]
        left = np.stack([y if y is not None else np.full(matrix.size, np.nan, dtype=complex) for y in lefts], axis=1) \
            if lefts else np.zeros((matrix.size, 0), dtype=complex)
        return Start(roots, above.vectors[:, chosen], spectrum.every, left)


#: The default frequency limit is this many times the frequency of the highest mode it must keep:
#: an octave of margin above the modes the analysis is built to resolve (a choice, docs/theory.md
#: sec. 6; analysis.frequency_limit sets it).
LIMIT_FACTOR = 2.0
#: Roots within this relative frequency of the last tracked one are tracked with it: cutting a
#: cluster of near-coincident roots (identical propellers) would make which ones are tracked
#: arbitrary, and an untracked member could take a tracked one's place.
CLUSTER = 0.01
#: Speed (a share of analysis.speed_tolerance) at which the tracked modes' starting eigenvectors
#: are taken: far below any speed that matters, far above rounding for the roots to split.
START_OFFSET = 0.1
