"""Reduced basis: project a second-order system's coordinates on a few given shapes.

With q = Phi eta (Phi: n x r, typically the first r in-vacuo modes), every equation of
M q'' + C(U) q' + K(U) q = B(U) z is premultiplied by Phi^T (Galerkin projection) and the lag
equations z' = Zq q + Zv q' + Zz z take q = Phi eta; the lag states z are kept (but see :func:`lag_basis`):

    M_r = Phi^T M Phi,  C_r = Phi^T C Phi,  K_r = Phi^T K Phi,  B_r = Phi^T B,
    Zq_r = Zq Phi,  Zv_r = Zv Phi,  Zz_r = Zz.

No symmetry is assumed: K may be non-symmetric (the finite-volume beam), so Phi^T K Phi is not
diagonal even on in-vacuo modes; with the left modes Psi the projection Psi^T (.) Phi is used
instead (Petrov-Galerkin), which keeps the reduced in-vacuo problem exactly diagonal. The truncation error is not assumed
small: measure it against the full model (tests/solve/test_reduction.py, docs/performance.md).

On a reduced basis the lag states can outnumber what the motion drives: the doublet lattice's
z_l' = S q' - gamma_l (U / b) z_l has one lag vector per pole of the size of u = S q (all free
nodal plunges and twists), driven by S Phi of rank r (the modes). :func:`lag_basis` keeps the
driven part of each group of lag states that decay alike and :func:`on_lag_basis` drops the rest,
exactly (see there).
Nothing here knows about wings.
"""

from __future__ import annotations

import numpy as np

from dpflutter.solve.parametric import Power, SecondOrderSystem

#: Which side(s) of each block the basis multiplies: "l" Phi^T on the left, "r" Phi on the right.
_SIDES = {
    "stiffness": "lr",
    "damping": "lr",
    "lag_coupling": "l",
    "lag_from_q": "r",
    "lag_from_rate": "r",
    "lag_decay": "",
}


def project(system: SecondOrderSystem, left: np.ndarray, right: np.ndarray, labels: list[str]) -> SecondOrderSystem:
    """The system in coordinates r with q = right @ r, its equations premultiplied by left^T.

    left, right: (system.n, m). With left = right this is a Galerkin projection (a reduced basis);
    with the bases of :mod:`dpflutter.solve.constraints` it eliminates constraints exactly.
    """
    def both(matrix):
        return None if matrix is None else left.T @ matrix @ right

    reduced = SecondOrderSystem(
        both(system.mass), system.n_lag, labels,
        vacuum_mass=both(system.vacuum_mass),
        expansion=right if system.expansion is None else system.expansion @ right,
        physical_labels=system.physical_labels, lag_expansion=system.lag_expansion,
    )
    _add_terms(reduced, system, _SIDES, left, right)
    return reduced


def _add_terms(out: SecondOrderSystem, system: SecondOrderSystem, sides: dict[str, str], left: np.ndarray,
               right: np.ndarray) -> None:
    """Add every term of ``system`` to ``out``, block ``name`` premultiplied by left^T where
    sides[name] has "l" and multiplied by right where it has "r" (other blocks as they are)."""
    for term in system.terms:
        blocks = term.blocks()
        for name, side in sides.items():
            if name in blocks:
                if "l" in side:
                    blocks[name] = left.T @ blocks[name]
                if "r" in side:
                    blocks[name] = blocks[name] @ right
        out.add(term.coefficient, **blocks)


def modal_reduction(system: SecondOrderSystem, shapes: np.ndarray, n: int, left: np.ndarray | None = None) -> SecondOrderSystem:
    """The system in the coordinates eta of the first ``n`` columns of ``shapes`` (q = Phi eta).

    shapes: (system.n, m) basis vectors (units of q per unit eta), m >= n. left: the matching left
    vectors Psi (Psi^T M Phi = I), for a Petrov-Galerkin projection Psi^T (.) Phi: on in-vacuo
    modes of a non-symmetric stiffness it keeps the first n in-vacuo modes exact, where the
    Galerkin Phi^T (.) Phi does not (Phi^T K Phi is not diagonal). Returns a
    :class:`SecondOrderSystem` of n coordinates labelled ``mode1..moden`` and the same lag states.
    """
    if not 1 <= n <= shapes.shape[1]:
        raise ValueError(f"reduced basis needs 1 <= n <= {shapes.shape[1]} shapes, got {n}")
    phi = shapes[:, :n]
    psi = phi if left is None else left[:, :n]
    return project(system, psi, phi, [f"mode{i + 1}" for i in range(n)])


def lag_basis(system: SecondOrderSystem) -> np.ndarray | None:
    """W (n_lag, m), orthonormal columns, m < n_lag: the lag states that the motion drives, or
    None when all are (or the lag equations are not of the form below).

    A group G of lag states that decay alike, z_G' = sum_t U^p_t (Zq_t q + Zv_t q')_G + lambda(U) z_G
    with lambda(U) = sum_t d_t U^p_t (every term's lag_decay diagonal, d_t on G, p_t >= 0,
    d_t <= 0), has z_G = W_G w + v: w' = W_G^T (inputs) + lambda w carries the motion and v' =
    lambda v is driven by nothing. The state matrix is then block triangular: its eigenvalues
    are those of the system on w and lambda(U) <= 0 for U >= 0 (|G| - m_G times), a decaying
    root that never grows; the eigenvectors of the others have v = 0. So dropping v is exact.
    W_G spans the inputs [Zq_t, Zv_t]_G of all terms: their left singular vectors above the
    rank tolerance max(shape) eps s_max of numpy.linalg.matrix_rank (a direction below it is
    driven by less than rounding).
    """
    m = system.n_lag
    decays = [(t.coefficient, t.lag_decay) for t in system.terms if t.lag_decay is not None]
    if m == 0 or not decays:
        return None
    for coefficient, d in decays:
        diagonal = np.diag(d)
        if not isinstance(coefficient, Power) or coefficient.p < 0 or np.any(d != np.diag(diagonal)) or np.any(diagonal > 0):
            return None
    inputs = np.hstack([b for t in system.terms for b in (t.lag_from_q, t.lag_from_rate) if b is not None]
                       or [np.zeros((m, 0))])
    if inputs.shape[1] >= m and np.linalg.matrix_rank(inputs) == m:
        return None  # independent rows: every group's rows are independent too, every lag state driven
    keys = np.stack([np.diag(d) for _, d in decays], axis=1)  # (n_lag, terms)
    _, group, sizes = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    group = group.ravel()
    lone = sizes[group] == 1  # a lag state alone in its group is driven unless its inputs are zero
    singles = np.flatnonzero(lone & np.any(inputs != 0, axis=1))
    columns = [np.eye(m)[:, singles]]
    for g in np.flatnonzero(sizes > 1):
        rows = np.flatnonzero(group == g)
        u, s, _ = np.linalg.svd(inputs[rows], full_matrices=False)
        block = np.zeros((m, _rank(s, inputs[rows].shape)))
        block[rows] = u[:, : block.shape[1]]
        columns.append(block)
    basis = np.hstack(columns)
    return None if basis.shape[1] == m else basis


def _rank(singular: np.ndarray, shape: tuple[int, int]) -> int:
    """The rank numpy.linalg.matrix_rank gives, from singular values already computed (descending)
    of a matrix of ``shape``: those above max(shape) eps s_max."""
    return int(np.sum(singular > max(shape) * np.finfo(float).eps * (singular[0] if singular.size else 0.0)))


def on_lag_basis(system: SecondOrderSystem, basis: np.ndarray | None) -> SecondOrderSystem:
    """The system with its lag states z = basis @ w (:func:`lag_basis`), their equations
    premultiplied by basis^T; unchanged for None."""
    if basis is None:
        return system
    out = SecondOrderSystem(system.mass, basis.shape[1], system.labels, vacuum_mass=system.vacuum_mass,
                            expansion=system.expansion, physical_labels=system.physical_labels,
                            lag_expansion=basis if system.lag_expansion is None else system.lag_expansion @ basis)
    _add_terms(out, system, {"lag_coupling": "r", "lag_from_q": "l", "lag_from_rate": "l", "lag_decay": "lr"}, basis, basis)
    return out
