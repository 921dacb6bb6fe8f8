"""From the solver's crossings to what a designer is told: instabilities at 0 m/s, below the range, warnings."""

from __future__ import annotations

import numpy as np

from dpflutter.analysis.problem import Problem
from dpflutter.solve.certified import Certified
from dpflutter.solve.critical import Crossing
from dpflutter.solve.inverse import nearest_eigenpair

#: Damping resolution (g) below which the analysis warns that the model's conditioning limits it:
#: structural damping is g ~ 0.01-0.03, so onsets resolved more coarsely than 1e-3 are in doubt.
RESOLUTION_WARNING = 1e-3


def findings(
    problem: Problem, crossings: list[Crossing], speeds: np.ndarray, certified: Certified | None = None,
) -> tuple[list[Crossing], list[str]]:
    """Every crossing from 0 m/s (sorted by speed) and the warnings.

    speeds: the requested sweep speeds (m/s); certified: the
    certified search's result, whose growth beyond the frequency limit is warned about when it
    comes below the critical speed. An onset at 0 m/s is an instability without airflow: no
    aerodynamic energy input, so the structure's own (statically unstable, or an artefact).
    """
    crossings = sorted(crossings, key=lambda c: c.speed)
    warnings = []
    for c in crossings:
        if c.onset and c.speed == 0.0:
            warnings.append(
                f"{'a real root is' if c.kind == 'divergence' else f'a mode at {c.frequency_hz:.3f} Hz is'} already "
                "growing at 0 m/s, without airflow: the structure is unstable on its own")
    tolerance = problem.model.analysis.speed_tolerance
    for c in crossings:
        if c.kind == "flutter" and c.onset and c.speed > 0.0 and (c.speed <= tolerance or grows_from_rest(problem, c)):
            warnings.append(
                f"a mode at {c.frequency_hz:.3f} Hz grows from 0+ m/s, as soon as air flows: aerodynamic damping is "
                "dissipative at V -> 0, so this is not aeroelastic but the discretisation; refine wing.elements")
    onsets = [c.speed for c in crossings if c.onset]
    outside = certified.outside if certified is not None else None
    if outside is not None and (not onsets or outside.speed < min(onsets)):
        limit = problem.frequency_limit / (2 * np.pi)
        warnings.append(
            f"a root at {outside.frequency_hz:.0f} Hz, above the aerodynamic model's range of validity "
            f"({limit:.0f} Hz, analysis.frequency_limit), grows from {outside.speed:.2f} m/s: outside the model, "
            "not taken as an onset (raise wing.elements to resolve it, or analysis.frequency_limit to count it)")
    below = [c for c in crossings if c.onset and 0 < c.speed < speeds[0]]
    if below:
        listed = ", ".join(f"{c.kind} at {c.speed:.2f} m/s" for c in below)
        warnings.append(f"below the requested range ({speeds[0]:g}-{speeds[-1]:g} m/s): {listed}; "
                        "the critical speed is the lowest instability wherever it lies")
    resolution = damping_resolution(certified, problem.frequency_limit) if certified is not None else 0.0
    if resolution > RESOLUTION_WARNING:
        warnings.append(
            f"the model's stiffnesses span so many orders of magnitude that damping is resolved only to "
            f"g = {resolution:.1e} (rounding error of the eigenvalue solve at 0 m/s); leave out shear_stiffness and "
            "axial_stiffness for an exactly rigid (constrained) beam rather than giving very large values")
    return crossings, warnings


def grows_from_rest(problem: Problem, onset: Crossing) -> bool:
    """Whether a flutter onset's root grows from 0+ m/s: followed back to 0 m/s (inverse iteration
    from its vector), it is undamped there (|Re s| within the rounding level of A(0)) and its damping
    rises at once, Re s'(0) > 0 with s' = y^H A'(0) x / y^H x (first-order perturbation, Wilkinson,
    *The Algebraic Eigenvalue Problem*, sec. 2.8) beyond the slope's own rounding,
    eps ||A'(0)||_F / |y^H x| (unit x and y). Such a root's growth is first seen where it exceeds
    the rounding level, some tolerances above 0 m/s, but it starts at 0+. False also where inverse
    iteration from the onset does not settle on one root at rest (an onset far from rest, whose root
    has moved among others)."""
    if onset.vector is None:
        return False
    matrix = problem.matrix
    found = nearest_eigenpair(matrix.at(0.0), complex(0.0, 2 * np.pi * onset.frequency_hz), onset.vector)
    if found is None:
        return False
    root, right, left = found
    rate, slope = np.vdot(left, right), matrix.slope(0.0)
    level = np.finfo(float).eps * np.linalg.norm(slope) / abs(rate)
    return bool(abs(root.real) <= matrix.rounding(0.0) and (np.vdot(left, slope @ right) / rate).real > level)


def damping_resolution(certified: Certified, limit: float) -> float:
    """The largest 2 e_i / |s_i| (the damping g that rounding can hide) of the oscillatory roots at
    0 m/s within the frequency limit (rad/s), e_i each root's rounding error bound."""
    start = certified.evaluated.get(0.0)
    if start is None:
        return 0.0
    roots = start.of_kind("flutter", limit)
    return float(np.max(2 * start.errors[roots] / np.abs(start.values[roots]), initial=0.0))
