"""In-vacuo modal analysis: K phi = omega^2 M phi, with exact condensation of massless DOFs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

#: Motion class of each DOF-label suffix, for describing modes.
MOTION_OF = {
    "uz": "bending",
    "rx": "bending",
    "ry": "torsion",
    "ux": "chordwise bending",
    "rz": "chordwise bending",
    "uy": "axial",
    "pitch": "propeller pitch",
    "yaw": "propeller yaw",
}

#: Relative size of a mass-matrix eigenvalue below which a direction counts as massless.
MASSLESS_TOLERANCE = 1e-12


@dataclass(frozen=True)
class Modes:
    """Natural modes: frequencies (Hz, ascending), shapes (n, m) mass-normalised, descriptions."""

    frequencies_hz: np.ndarray
    shapes: np.ndarray
    descriptions: list[str]


def massless_basis(mass: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal bases (range, null) of the mass matrix; null spans the massless directions."""
    sym = 0.5 * (mass + mass.T)
    values, vectors = np.linalg.eigh(sym)
    massless = values <= MASSLESS_TOLERANCE * max(values.max(), 0.0)
    return vectors[:, ~massless], vectors[:, massless]


def condensation(stiffness: np.ndarray, mass: np.ndarray) -> np.ndarray:
    """Map G (n, r) from inertial coordinates to all DOFs, with massless ones condensed statically.

    Massless directions carry no inertia, so their equations are static: K_bb b + K_ba a = 0
    (Guyan reduction, exact for them). Returns the identity when the mass matrix is regular.
    """
    keep, null = massless_basis(mass)
    if null.shape[1] == 0:
        return np.eye(mass.shape[0])
    k_ba = null.T @ stiffness @ keep
    k_bb = null.T @ stiffness @ null
    return keep - null @ np.linalg.solve(k_bb, k_ba)


def natural_modes(stiffness: np.ndarray, mass: np.ndarray, labels: list[str] | None = None) -> Modes:
    """Natural frequencies and mass-normalised shapes of M q'' + K q = 0, ascending.

    Massless DOFs are condensed exactly (:func:`condensation`); rigid-body modes come out at 0 Hz.
    """
    g = condensation(stiffness, mass)
    k_r, m_r = g.T @ stiffness @ g, g.T @ mass @ g
    values, vectors = scipy.linalg.eig(k_r, m_r)
    values = values.real
    order = np.argsort(values)
    values, vectors = values[order], vectors[:, order].real
    shapes = g @ vectors
    norms = np.sqrt(np.abs(np.einsum("im,ij,jm->m", shapes, mass, shapes)))
    shapes = shapes / np.where(norms > 0, norms, 1.0)
    freqs = np.sqrt(np.clip(values, 0.0, None)) / (2 * np.pi)
    return Modes(freqs, shapes, describe(shapes, mass, labels) if labels else [""] * len(freqs))


def motion_fractions(shapes: np.ndarray, mass: np.ndarray, labels: list[str]) -> dict[str, np.ndarray]:
    """Share of each mode's kinetic energy in each motion class (bending, torsion, ...)."""
    classes = np.array([MOTION_OF.get(label.rsplit(".", 1)[-1], "other") for label in labels])
    energy = {}
    for name in dict.fromkeys(classes):
        sel = classes == name
        sub = shapes[sel]
        energy[name] = np.abs(np.einsum("im,ij,jm->m", sub, mass[np.ix_(sel, sel)], sub))
    total = sum(energy.values())
    total = np.where(total > 0, total, 1.0)
    return {name: e / total for name, e in energy.items()}


def _ordinal(n: int) -> str:
    return f"{n}{'th' if 10 <= n % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th')}"


def describe(shapes: np.ndarray, mass: np.ndarray, labels: list[str]) -> list[str]:
    """Human description of each mode: dominant motion numbered in order, e.g. '2nd bending'."""
    fractions = motion_fractions(shapes, mass, labels)
    names = list(fractions)
    table = np.stack([fractions[n] for n in names])
    counts: dict[str, int] = {}
    out = []
    for m in range(shapes.shape[1]):
        ranked = np.argsort(table[:, m])[::-1]
        main = names[ranked[0]]
        counts[main] = counts.get(main, 0) + 1
        text = f"{_ordinal(counts[main])} {main}"
        if len(ranked) > 1 and table[ranked[1], m] > 0.2:
            text += f" + {names[ranked[1]]} ({100 * table[ranked[1], m]:.0f} %)"
        out.append(text)
    return out
