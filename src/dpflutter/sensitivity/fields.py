"""dA/dp for a model field p: differences of the assembled systems on one fixed basis, made exact in M^-1.

A field is named by its path (:mod:`dpflutter.studies.paths`). The model is rebuilt with the
field at p + h (and, where needed, p - h), validated again by the schema; each assembled system
is put on the unperturbed problem's solver basis (:meth:`dpflutter.analysis.Problem.on_solver_basis`)
and differenced from the problem's own, matrix by matrix (M, K(U), C(U), the lag blocks): S_+ - S.
A difference quotient dS of those is turned into dA by the derivative of the state form
(:meth:`dpflutter.solve.parametric.SecondOrderSystem.state_derivative`), exact in the inverse
mass: d(M^-1 X) = M^-1 (dX - dM M^-1 X). Then, at any speed:

- **smooth here** (the usual case): dS = (S_+ - S) / h with the smaller FORWARD_STEP, one
  build. The error is h |S''| / 2: none where the matrices are linear in p (EI, GJ, masses, the
  lift slopes, damping ratios), and for positions (through the shape functions) of order
  FORWARD_STEP times the field's curvature. Differencing the state matrices A = M^-1 ... instead
  adds the inverse's curvature, which the stiff high modes of a full-order wing make large beside
  a low root's derivative: 1.8 % of a flutter speed's derivative, measured on a random HALE variant
  (a propeller's span position; tests/sensitivity/test_fields.py).
- **a kink may lie within the step** (:func:`breakpoints`: a span position at an element end,
  where the shape functions are only C0; an altitude at the tropopause, where the ISA lapse
  rate changes): central, dS = (S_+ - S_-) / (2 h), and the one-sided (S_+ - S) / h and
  (S - S_-) / h, whose disagreement shows the kink (two builds).
- **at a bound of the field's valid range** (span_position 1, a zero nacelle mass; p - h or
  p + h fails validation, which costs no build): from the inside, (-3 S + 4 S_1 - S_2) / (2 h)
  with S_k at p + k h (or - k h).

A change of propeller fields only builds the changed propellers' parts, which are the change
itself on that basis (:func:`dpflutter.coupling.system.propeller_change`); any other change is
assembled whole. One build per smooth field instead of the two of a central difference brings N
derivatives to about 1.04 + 0.07 N searches on the P2006T and 1.04 + 0.03 N on the
six-propeller wing (benchmarks/sensitivities.py, docs/optimization.md).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from dpflutter.analysis.problem import Problem
from dpflutter.coupling.system import in_selection_of, propeller_change
from dpflutter.errors import StudyError
from dpflutter.model.atmosphere import TROPOPAUSE
from dpflutter.model.schema import Model
from dpflutter.solve.parametric import ParametricMatrix, SecondOrderSystem
from dpflutter.studies.paths import value_of, with_values

#: Relative step h / |p| of the central and one-sided-from-inside differences (h = STEP in the
#: field's SI unit below one unit: :func:`field_step`). Their truncation error is O(h^2), so the
#: step is set by rounding (eps ||A|| / h; the optimum of a central difference is near
#: eps^(1/3) ~ 6e-6: Nocedal & Wright, *Numerical Optimization*, 2nd ed., sec. 8.1). Measured on
#: the P2006T (tests/sensitivity/test_fields.py): central differences agree with those of a 10 x
#: larger step to 1e-7, and one-sided differences at a kink-free point differ by STEP times the
#: curvature, 2e-4 of the derivative for the propeller's span position, far below the kink test
#: (KINK in :mod:`dpflutter.sensitivity.onsets`).
STEP = 1e-6
#: Relative step of the forward difference (smooth fields, one build). Its truncation error is
#: h |A''| / 2, so a smaller step than STEP pays (the optimum is near sqrt(eps) ~ 1.5e-8, same
#: reference); 1e-7 keeps rounding 10 x below that optimum's. Measured over the example's 35
#: fields: forward against central differences at most 7.8e-5 of the norm of dA/dp (the rotor's
#: c.g., where rounding and truncation are alike); the speed derivative of the span position
#: 5.5e-5 from central differences of the whole analysis (3.2e-4 with 1e-6).
FORWARD_STEP = 1e-7


@dataclass(frozen=True)
class MatrixSlope:
    """dA/dp of one field at any speed: path, value p, step h (SI units of the field), ``rate``
    the (central or from-the-inside) dA/dp, and the one-sided dA/dp for increasing and for
    decreasing p (``rate`` itself where the field is smooth; None outside the valid range);
    ``builds``: the changed models assembled for it (1 for a forward difference)."""

    path: str
    value: float
    step: float
    rate: ParametricMatrix
    increase: ParametricMatrix | None
    decrease: ParametricMatrix | None
    builds: int = 1

    @property
    def one_sided(self) -> bool:
        """The field sits at a bound of its valid range: derivatives from the inside only."""
        return self.increase is None or self.decrease is None

    def at(self, speed: float) -> tuple[np.ndarray, tuple[np.ndarray | None, np.ndarray | None]]:
        """dA/dp (N, N) at ``speed`` (m/s), and the one-sided dA/dp for increasing and for
        decreasing p (None outside the range; the very array of dA/dp where the field is smooth)."""
        rate = self.rate.at(speed)
        return rate, tuple(None if side is None else rate if side is self.rate else side.at(speed)
                           for side in (self.increase, self.decrease))

    def central(self, speed: float) -> np.ndarray:
        """dA/dp (N, N) at ``speed`` (m/s) (see :meth:`at`)."""
        return self.rate.at(speed)

    def sides(self, speed: float) -> tuple[np.ndarray | None, np.ndarray | None]:
        """One-sided dA/dp for increasing and decreasing p at ``speed`` (None outside the range)."""
        return self.at(speed)[1]


#: Span-position fields: a body located on the beam through the element's shape functions.
_SPAN_POSITION = re.compile(r"(propellers\[\d+\]|wing\.point_masses\[\d+\])\.span_position")


def breakpoints(model: Model, path: str) -> np.ndarray:
    """Values of the field ``path`` where the model's matrices may have a kink (SI units of the field).

    A span position (a propeller, a point mass) is interpolated by the shape functions of the
    element it lies in (paper Eq. 12), which are only C0 across element ends: the ends, as
    fractions of the semi-span, are kinks (tests/sensitivity/test_design.py shows one). The ISA
    lapse rate jumps at the tropopause, so the density's slope does. No other field enters the
    matrices through a piecewise function: their matrices are smooth (analytic) in the field.
    """
    if _SPAN_POSITION.fullmatch(path):
        return np.arange(model.wing.elements + 1) / model.wing.elements
    if path == "flight.altitude":
        return np.array([TROPOPAUSE])
    return np.zeros(0)


def field_step(value: float, relative: float = STEP) -> float:
    """The difference step h for a field of value ``value``, in its SI unit: relative max(|p|, 1).

    Relative to the value, except below one SI unit, where a relative step would shrink with the
    value while rounding (eps ||A|| / h) would not: a 1e-4 kg nacelle is differenced with 1e-6 kg,
    not 1e-10 kg. One metre, kilogram or unit fraction is a natural scale for a wing's lengths,
    masses, chord and span fractions and damping ratios: none changes A on a scale below 1e-2 of
    it, so the central difference stays exact to ~1e-8 there.
    """
    return relative * max(abs(value), 1.0)


def matrix_slope(problem: Problem, path: str, data: dict | None = None) -> MatrixSlope:
    """dA/dp of the field ``path`` of ``problem``'s model on ``problem``'s solver basis.

    data: ``problem.model.model_dump(mode="json")`` if already at hand. Raises StudyError for a
    path that names no continuous field, or a field no valid model can be built around.
    """
    data = problem.model.model_dump(mode="json") if data is None else data
    value = value_of(data, path)
    h = field_step(value)
    base = problem.solver_system

    def model_at(offset: float):  # the changed model, or None outside the valid range (no build)
        try:
            return with_values(data, {path: value + offset})
        except StudyError:
            return None

    def rate(change, step: float) -> ParametricMatrix:  # dA for the system difference ``change`` over ``step``
        return base.state_derivative(change.scaled(1.0 / step))

    def taken(offset: float) -> float:  # the step actually taken: p + h is rounded
        return (value + offset) - value

    if not np.any(np.abs(breakpoints(problem.model, path) - value) <= h):  # smooth here
        h_f = field_step(value, FORWARD_STEP)
        ahead, behind = model_at(h_f), model_at(-h_f)  # behind: is p not at a bound? (no build)
        if ahead is not None and behind is not None:
            forward = rate(system_change(problem, ahead, path), taken(h_f))
            return MatrixSlope(path, value, taken(h_f), forward, forward, forward)
    up, down = model_at(h), model_at(-h)
    if up is not None and down is not None:
        plus, minus = system_change(problem, up, path), system_change(problem, down, path)
        step = 0.5 * (taken(h) - taken(-h))
        return MatrixSlope(path, value, step, rate(plus.minus(minus), 2 * step), rate(plus, taken(h)),
                           rate(minus, taken(-h)), builds=2)
    if up is None and down is None:
        raise StudyError(f"{path}: no valid model within {h:g} of its value {value:g} on either side; cannot differentiate")
    sign = 1.0 if up is not None else -1.0
    further = model_at(2 * sign * h)
    if further is None:
        raise StudyError(f"{path}: the valid range around {value:g} is narrower than {2 * h:g}; cannot differentiate")
    near = system_change(problem, up if up is not None else down, path)
    # (-3 S + 4 S_1 - S_2) / (2 h) = (4 (S_1 - S) - (S_2 - S)) / (2 h), h signed
    inside = rate(near.scaled(4.0).minus(system_change(problem, further, path)), 2 * taken(sign * h))
    return MatrixSlope(path, value, abs(taken(sign * h)), inside, inside if up is not None else None,
                       inside if up is None else None, builds=2)


def system_change(problem: Problem, model, path: str = "the change") -> SecondOrderSystem:
    """The change of ``problem``'s solver system when its model becomes ``model`` (same case), on
    ``problem``'s solver basis: ``model``'s system less the problem's (:meth:`SecondOrderSystem.minus`).

    A change of propeller fields only is the changed propellers' parts alone
    (:func:`dpflutter.coupling.system.propeller_change`); any other change is assembled whole and
    put in the problem's choice of kept coordinates (:func:`dpflutter.coupling.system.in_selection_of`).
    Raises StudyError when no coordinates are shared (another mesh, another rank of the
    constraints): then no difference of matrices is a derivative.
    """
    change = propeller_change(problem.model, model, problem.case)
    if change is not None:
        return problem.on_solver_basis(change)
    changed = in_selection_of(Problem(model, problem.case).system, model, problem.coordinate_model, problem.case)
    if changed is None or changed.labels != problem.system.labels:
        raise StudyError(f"{path}: changes the model's coordinates (its degrees of freedom), so it has no derivative here")
    return problem.on_solver_basis(changed).minus(problem.solver_system)


def state_matrix_on_basis(problem: Problem, model, path: str = "the change") -> ParametricMatrix:
    """State matrix of ``model`` (same case as ``problem``) on ``problem``'s solver basis: the
    problem's solver system plus :func:`system_change`."""
    return problem.solver_system.plus(system_change(problem, model, path)).state_matrix()
