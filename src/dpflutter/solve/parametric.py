"""Linear systems whose matrices depend on a scalar parameter (the airspeed), and their state form.

A :class:`ParametricMatrix` is A(U) = sum_k f_k(U) A_k with scalar coefficient functions f_k:
the speed-independent matrices A_k are built once and the matrix at any speed is a cheap sum,
vectorised over many speeds at once. Nothing here knows about wings.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Callable, Iterable

import numpy as np

Coefficient = Callable[[np.ndarray], np.ndarray]

#: Relative speed step of :meth:`ParametricMatrix.slope`'s central differences of the coefficients.
SLOPE_STEP = 1e-5


@dataclass(frozen=True)
class Power:
    """Coefficient f(U) = U**p (picklable, comparable, so equal powers merge)."""

    p: int

    def __call__(self, speeds: np.ndarray) -> np.ndarray:
        return np.asarray(speeds, dtype=float) ** self.p

    def curvature(self, speeds: np.ndarray) -> np.ndarray:
        """d^2 f / dU^2 = p (p - 1) U^(p - 2), exact."""
        u = np.asarray(speeds, dtype=float)
        return np.zeros_like(u) if self.p < 2 else self.p * (self.p - 1) * u ** (self.p - 2)


@dataclass(frozen=True)
class ParametricMatrix:
    """A(U) = sum_k coefficients[k](U) * matrices[k]."""

    coefficients: tuple[Coefficient, ...]
    matrices: np.ndarray  # (k, N, N)
    #: n when A is the first-order form of a second-order system in n coordinates: state
    #: [q, q', z], first block row [0, I, 0] (:meth:`SecondOrderSystem.state_matrix`); else None
    second_order: int | None = None

    @property
    def size(self) -> int:
        return self.matrices.shape[1]

    def determinant_sign(self, speeds: np.ndarray | float) -> np.ndarray:
        """Sign of det A(U) at ``speeds`` (s,), from one batched LU (slogdet).

        For the first-order form of a second-order system (``second_order`` = n, N = 2 n + n_lag),
        the Laplace expansion along the first block row [0, I, 0] gives
        det A = (-1)^n det [[A21, A23], [A31, A33]] (rows q' and z, columns q and z): an LU of
        n + n_lag instead of N (generalised Laplace expansion: Horn & Johnson, *Matrix Analysis*,
        2nd ed., sec. 0.8.9; the n rows of the identity block meet the columns n..2n - 1, whose
        sign is (-1)^(n^2) = (-1)^n).
        """
        u = np.atleast_1d(np.asarray(speeds, dtype=float))
        if self.second_order is None:
            return np.linalg.slogdet(self.at(u))[0]
        return (-1.0) ** self.second_order * np.linalg.slogdet(self._determinant_block.at(u))[0]

    @cached_property
    def _determinant_block(self) -> "ParametricMatrix":
        """[[A21, A23], [A31, A33]] of :meth:`determinant_sign`, on the same coefficients."""
        n = self.second_order
        rows = np.arange(n, self.size)
        columns = np.concatenate([np.arange(n), np.arange(2 * n, self.size)])
        return ParametricMatrix(self.coefficients, self.matrices[:, rows][:, :, columns])

    @cached_property
    def term_norms(self) -> np.ndarray:
        """Frobenius norm of each A_k, (k,)."""
        return np.linalg.norm(self.matrices, axis=(1, 2))

    def rounding(self, speeds: np.ndarray | float) -> np.ndarray:
        """Rounding level of the eigenvalues of A(U), 1/s: eps sum_k |f_k(U)| ||A_k||_F >= eps ||A(U)||_F.

        A backward-stable eigensolver (LAPACK's Hessenberg QR) returns the exact eigenvalues of
        A + E with ||E|| of order eps ||A||, so a computed real part (or imaginary part) below
        this level cannot be told from zero: it decides "growing" and "real" (docs/theory.md,
        sec. 6). It scales with the problem: a stiff structure (a large ||M^-1 K||) raises it.
        Measured on stiff stand-in models, the actual error of the low roots is 0.06-0.17 of it.
        """
        u = np.asarray(speeds, dtype=float)
        out = np.finfo(float).eps * np.abs(self._table(np.atleast_1d(u), _coefficient_value)) @ self.term_norms
        return float(out[0]) if u.ndim == 0 else out

    def weights(self, speed: float, derivative: bool = False) -> np.ndarray:
        """The coefficients f_k(U) at one speed (m/s), (k,); derivative: df_k/dU instead (per m/s,
        by :meth:`slope`'s central differences). A(U) = weights(U) @ matrices: a scalar such as
        psi^H A(U) phi needs the k products psi^H A_k phi only, not A(U)."""
        return self._table(np.array([float(speed)]), _coefficient_rate if derivative else _coefficient_value)[0]

    def _table(self, u: np.ndarray, weight: Callable[[Coefficient, np.ndarray], np.ndarray]) -> np.ndarray:
        """weight(f_k, U) of every coefficient at the speeds ``u`` (m/s, at least 1-D): u.shape + (k,)."""
        table = np.empty(u.shape + (len(self.coefficients),))
        for k, f in enumerate(self.coefficients):  # a few coefficients
            table[..., k] = weight(f, u)
        return table

    def at(self, speeds: np.ndarray | float) -> np.ndarray:
        """Matrices at the given speeds: (s, N, N) for an array, (N, N) for a scalar."""
        return self._combined(speeds, _coefficient_value)

    def slope(self, speeds: np.ndarray | float) -> np.ndarray:
        """dA/dU at the given speeds, 1/s per m/s: (s, N, N) for an array, (N, N) for a scalar.

        Central differences of the scalar coefficients f_k (step SLOPE_STEP max(|U|, 1 m/s)):
        exact for the powers U^0..U^2, error ~ SLOPE_STEP^2 for smooth ones, rounding ~ eps / SLOPE_STEP.
        """
        return self._combined(speeds, _coefficient_rate)

    def _combined(self, speeds: np.ndarray | float, weight: Callable[[Coefficient, np.ndarray], np.ndarray]) -> np.ndarray:
        """sum_k weight(f_k, U) A_k at the given speeds, (s, N, N) or (N, N) for a scalar: one matmul."""
        scalar = np.ndim(speeds) == 0
        u = np.atleast_1d(np.asarray(speeds, dtype=float))
        out = (self._table(u, weight) @ self.matrices.reshape(len(self.coefficients), -1)).reshape(u.shape + self.matrices.shape[1:])
        return out[0] if scalar else out

    def curvature(self, speeds: np.ndarray | float) -> np.ndarray:
        """d^2A/dU^2 at the given speeds, 1/s per (m/s)^2: (s, N, N) or (N, N) for a scalar; exact for
        :class:`Power` coefficients, central second differences of the others (step CURVATURE_STEP)."""
        return self._combined(speeds, _coefficient_curvature)

    def dissipative_at_rest(self) -> "ParametricMatrix":
        """This matrix with :func:`dissipative_at_rest`'s change of A(0) added to its constant term
        (the first coefficient is U^0 in every matrix :class:`SecondOrderSystem` builds); itself when none grows."""
        change = dissipative_at_rest(self.at(0.0))
        if not change.any():
            return self
        if self.coefficients[0] != Power(0):
            raise ValueError("the first coefficient is not U^0: no constant term to correct")
        matrices = self.matrices.copy()
        matrices[0] += change
        return ParametricMatrix(self.coefficients, matrices, self.second_order)

    def project(self, left: np.ndarray, right: np.ndarray) -> "ParametricMatrix":
        """The parametric matrix left @ A(U) @ right (for reduced bases)."""
        return ParametricMatrix(self.coefficients, left @ self.matrices @ right)


def dissipative_at_rest(a: np.ndarray) -> np.ndarray:
    """The change of A(0) (N, N) that puts its growing roots on the imaginary axis, exactly in its
    eigenbasis: -sum_g Re(s_g) x_g y_g over the roots s_g with Re s_g above their rounding error
    (:func:`dpflutter.solve.rounding.rounding_errors`; x_g, y_g its right eigenvector and the
    matching row of X^-1); zero when none grows, every other root is left as it is.

    At rest a structure with dissipative and gyroscopic damping, in vacuo or in still air, cannot
    gain energy: no root grows. The finite-volume beam is not variational (its constrained mass
    W^T M Z is not symmetric), and with damping, or two nearly coincident modes, a pair can then
    grow at 0 m/s by a discretisation error (g 2.5e-6 at 113.75 Hz on the P2006T with its c.g. at
    64 % chord), which vanishes as the mesh is refined. That growth, and only that, is removed
    (docs/theory.md, sec. 2): a model without it is left exactly as it is.
    """
    from dpflutter.solve.rounding import growth_margins, rounding_errors  # noqa: PLC0415 (solve.rounding is a leaf; here for one call)

    # States that nothing depends on at rest (identically zero columns: the aerodynamic lag states,
    # whose decay and feedback vanish with the speed) only add zero roots: A(0) is block triangular
    # with them, and its other roots are those of the rest. Solved alone, the rest keeps its own
    # balancing and accuracy (a stiff stand-in with the lag states left in had a 201 Hz root's
    # error bound 27 1/s instead of 3e-3, which hid its growth of 0.07 1/s).
    keep = np.flatnonzero(a.any(axis=0))
    rest = a[np.ix_(keep, keep)]
    values, right = np.linalg.eig(rest)
    try:
        left = np.linalg.inv(right)
    except np.linalg.LinAlgError:
        return np.zeros_like(a)
    growing = growth_margins(values, rounding_errors(rest, right, left)) > 0
    change = np.zeros_like(a)
    if growing.any():
        change[np.ix_(keep, keep)] = -((right[:, growing] * values.real[growing]) @ left[growing]).real
    return change


def _coefficient_value(f: Coefficient, u: np.ndarray) -> np.ndarray:
    return f(u)


def _coefficient_rate(f: Coefficient, u: np.ndarray) -> np.ndarray:
    """df/dU at speeds ``u`` by central differences, step SLOPE_STEP max(|U|, 1 m/s)."""
    h = SLOPE_STEP * np.maximum(np.abs(u), 1.0)
    return (f(u + h) - f(u - h)) / (2 * h)


#: Relative speed step of the central second differences of coefficients that are not powers.
CURVATURE_STEP = 1e-3


def _coefficient_curvature(f: Coefficient, u: np.ndarray) -> np.ndarray:
    """d^2 f/dU^2 at speeds ``u``: the coefficient's own ``curvature`` where it has one, else
    central second differences, step CURVATURE_STEP max(|U|, 1 m/s) (error ~ step^2, rounding ~ eps / step^2)."""
    exact = getattr(f, "curvature", None)
    if exact is not None:
        return exact(u)
    h = CURVATURE_STEP * np.maximum(np.abs(u), 1.0)
    return (f(u + h) - 2 * f(u) + f(u - h)) / (h * h)


@dataclass
class SecondOrderTerm:
    """One coefficient's share of M q'' + C q' + K q - B z = 0,  z' = Zq q + Zv q' + Zz z."""

    coefficient: Coefficient
    stiffness: np.ndarray | None = None
    damping: np.ndarray | None = None
    lag_coupling: np.ndarray | None = None
    lag_from_q: np.ndarray | None = None
    lag_from_rate: np.ndarray | None = None
    lag_decay: np.ndarray | None = None

    def blocks(self) -> dict[str, np.ndarray]:
        """The matrices this term sets, by name (those that are None left out)."""
        return {name: getattr(self, name) for name in _BLOCKS if getattr(self, name) is not None}


#: The matrices of a :class:`SecondOrderTerm`.
_BLOCKS = ("stiffness", "damping", "lag_coupling", "lag_from_q", "lag_from_rate", "lag_decay")


@dataclass
class SecondOrderSystem:
    """M q'' + C(U) q' + K(U) q = B(U) z with lag states z' = Zq(U) q + Zv(U) q' + Zz(U) z.

    M is constant (it does not depend on U). ``labels`` names the n coordinates q.
    """

    mass: np.ndarray
    n_lag: int
    labels: list[str]
    terms: list[SecondOrderTerm] = field(default_factory=list)
    #: the part of ``mass`` that belongs to the parameter-free structure alone (no fluid added
    #: mass), for its natural modes; None when it is all of ``mass``.
    vacuum_mass: np.ndarray | None = None
    #: (n_physical, n) map from these coordinates to the physical ones (``physical_labels``) when
    #: the system was projected (constraints, reduced basis); None: they are the physical ones.
    expansion: np.ndarray | None = None
    physical_labels: list[str] | None = None
    #: (n_lag of the assembled system, n_lag) map from these lag states to the assembled system's
    #: when they were compressed (:func:`dpflutter.solve.reduction.lag_basis`); None: the same.
    lag_expansion: np.ndarray | None = None

    def __post_init__(self):
        if self.physical_labels is None:
            self.physical_labels = list(self.labels)

    @property
    def n(self) -> int:
        return self.mass.shape[0]

    def to_physical(self, q: np.ndarray) -> np.ndarray:
        """Coordinates (n, ...) mapped to the physical coordinates (n_physical, ...)."""
        return q if self.expansion is None else self.expansion @ q

    def add(self, coefficient: Coefficient, **blocks: np.ndarray) -> None:
        """Add matrices to the term of ``coefficient`` (merging with an existing equal one)."""
        for term in self.terms:
            if term.coefficient == coefficient:
                break
        else:
            term = SecondOrderTerm(coefficient)
            self.terms.append(term)
        for name, value in blocks.items():
            current = getattr(term, name)
            setattr(term, name, value if current is None else current + value)

    def add_parts(self, parts: Iterable[tuple["SecondOrderSystem", np.ndarray, float]]) -> None:
        """Add ``factor`` times each ``part``, a system of the coordinates ``index`` (part.n,) of this
        one without lag states, for each (part, index, factor): their masses and their stiffness and
        damping terms, scattered into one matrix per term and block."""
        summed: list[tuple[Coefficient, dict[str, np.ndarray]]] = []
        for part, index, factor in parts:
            cells = np.ix_(index, index)
            self.mass[cells] += factor * part.mass
            for term in part.terms:
                blocks = next((b for c, b in summed if c == term.coefficient), None)
                if blocks is None:
                    blocks = {}
                    summed.append((term.coefficient, blocks))
                for name in ("stiffness", "damping"):
                    block = getattr(term, name)
                    if block is not None:
                        blocks.setdefault(name, np.zeros((self.n, self.n)))[cells] += factor * block
        for coefficient, blocks in summed:
            self.add(coefficient, **blocks)

    def plus(self, change: "SecondOrderSystem") -> "SecondOrderSystem":
        """A new system: this one with ``change`` (the same coordinates, no lag states) added to its
        mass (structural mass: ``change`` carries no air) and to its terms; this one is left as it is."""
        vacuum = None if self.vacuum_mass is None else self.vacuum_mass + change.mass
        out = SecondOrderSystem(self.mass + change.mass, self.n_lag, self.labels, vacuum_mass=vacuum,
                                expansion=self.expansion, physical_labels=self.physical_labels,
                                lag_expansion=self.lag_expansion)
        for term in self.terms + change.terms:
            out.add(term.coefficient, **term.blocks())
        return out

    def scaled(self, factor: float) -> "SecondOrderSystem":
        """A new system: ``factor`` times this one's mass and every block (same coordinates)."""
        vacuum = None if self.vacuum_mass is None else factor * self.vacuum_mass
        out = SecondOrderSystem(factor * self.mass, self.n_lag, self.labels, vacuum_mass=vacuum,
                                expansion=self.expansion, physical_labels=self.physical_labels,
                                lag_expansion=self.lag_expansion)
        for term in self.terms:
            out.add(term.coefficient, **{name: factor * block for name, block in term.blocks().items()})
        return out

    def matrix(self, name: str, speed: float) -> np.ndarray:
        """The summed matrix ``name`` (stiffness, damping, ...) at one speed."""
        shape = {
            "stiffness": (self.n, self.n),
            "damping": (self.n, self.n),
            "lag_coupling": (self.n, self.n_lag),
            "lag_from_q": (self.n_lag, self.n),
            "lag_from_rate": (self.n_lag, self.n),
            "lag_decay": (self.n_lag, self.n_lag),
        }[name]
        out = np.zeros(shape)
        for term in self.terms:
            block = getattr(term, name)
            if block is not None:
                out += float(term.coefficient(np.array([speed]))[0]) * block
        return out

    def minus(self, other: "SecondOrderSystem") -> "SecondOrderSystem":
        """A new system of the differences: this one's mass and blocks less ``other``'s (the same
        coordinates and lag states), e.g. the change of a system when a model field changes."""
        out = SecondOrderSystem(self.mass - other.mass, self.n_lag, self.labels,
                                expansion=self.expansion, physical_labels=self.physical_labels,
                                lag_expansion=self.lag_expansion)
        for term in self.terms:
            out.add(term.coefficient, **term.blocks())
        for term in other.terms:
            out.add(term.coefficient, **{name: -block for name, block in term.blocks().items()})
        return out

    def state_matrix(self) -> ParametricMatrix:
        """First-order form x' = A(U) x, x = [q, q', z] (dimension 2 n + n_lag)."""
        return ParametricMatrix(*self._state_form(np.linalg.inv(self.mass), identity=True), second_order=self.n)

    def state_derivative(self, change: "SecondOrderSystem") -> ParametricMatrix:
        """dA, the first-order change of :meth:`state_matrix` when this system's mass and blocks
        change by those of ``change`` (dM, dK(U), ...: e.g. a difference quotient of systems).

        The lag rows change as their blocks do; the acceleration rows M^-1 X (X = -K, -C, B) by
        M^-1 (dX - dM M^-1 X), since d(M^-1) = -M^-1 dM M^-1. Exact in the inverse: differences of
        whole state matrices instead carry the inverse's curvature, h M^-1 dM M^-1 dM M^-1 K per
        unit, which the stiff high modes of a full-order wing (||A|| ~ 4e8 1/s^2) make large
        beside a low root's derivative: 1.8 % of a flutter speed's derivative with a 1e-7 step
        (a HALE variant's propeller position, benchmarks/sensitivities_vs_differences.py).
        """
        inv_mass = np.linalg.inv(self.mass)
        linear = SecondOrderSystem(self.mass, self.n_lag, self.labels)
        for term in change.terms:
            linear.add(term.coefficient, **term.blocks())
        shift = change.mass @ inv_mass  # dM M^-1
        for term in self.terms:
            linear.add(term.coefficient, **{
                name: -shift @ getattr(term, name)
                for name in ("stiffness", "damping", "lag_coupling") if getattr(term, name) is not None
            })
        return ParametricMatrix(*linear._state_form(inv_mass, identity=False))

    def _state_form(self, inv_mass: np.ndarray, identity: bool) -> tuple[tuple[Coefficient, ...], np.ndarray]:
        """Coefficients and matrices of the first-order form with the given M^-1 (identity: the
        [0, I, 0] first block row, which :meth:`state_derivative` leaves out)."""
        n, m = self.n, self.n_lag
        size = 2 * n + m
        coefficients, matrices = [Power(0)], [np.zeros((size, size))]
        if identity:
            matrices[0][:n, n : 2 * n] = np.eye(n)
        for term in self.terms:
            a = np.zeros((size, size))
            if term.stiffness is not None:
                a[n : 2 * n, :n] = -inv_mass @ term.stiffness
            if term.damping is not None:
                a[n : 2 * n, n : 2 * n] = -inv_mass @ term.damping
            if term.lag_coupling is not None:
                a[n : 2 * n, 2 * n :] = inv_mass @ term.lag_coupling
            if term.lag_from_q is not None:
                a[2 * n :, :n] = term.lag_from_q
            if term.lag_from_rate is not None:
                a[2 * n :, n : 2 * n] = term.lag_from_rate
            if term.lag_decay is not None:
                a[2 * n :, 2 * n :] = term.lag_decay
            if term.coefficient == Power(0):
                matrices[0] = matrices[0] + a
            else:
                coefficients.append(term.coefficient)
                matrices.append(a)
        return tuple(coefficients), np.stack(matrices)
