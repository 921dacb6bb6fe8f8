"""The wing's unsteady lifting surface: a doublet lattice on the beam's finite volumes (PanelAero).

The aerodynamic influence coefficients are PanelAero's (DLR, BSD-3; Voss, its ``DLM`` and
``VLM`` modules): the vortex lattice for the steady part and Rodden's doublet-lattice kernel
for the oscillatory increment, so that at k = 0 the lattice is exactly PanelAero's VLM. The
kernel's spanwise variation along each doublet line is approximated by a quartic (KERNEL_METHOD;
Rodden, Taylor & McIntosh, J. Aircraft 35(5), 1998, MSC Nastran's QUARTICDLM), not the parabola
of Rodden, Giesing & Kalman (1971), whose error grows with the boxes' span-to-chord ratio: on the
slender HALE wing one panel a volume (ratio 6) gives a flutter speed 10 % low with the parabola,
2 % with the quartic (docs/validation.md, lattice convergence). Time dependence exp(i omega t); PanelAero's
frequency is k = omega / U in 1/m, not the reduced frequency omega b / U.

Lattice: the planform of :func:`dpflutter.coupling.system.wing_planform` (x aft from the elastic
axis, y outboard, z up), both halves (the left the mirror image of the right, its panels also
ordered left to right so that every normal is +z), ``chordwise`` panels of equal chord fraction
and ``spanwise`` panels of equal width on every finite volume of the beam, so that the panels'
spanwise edges lie on the strips' edges. For the symmetric motion of a clamped half-wing the
right half's pressure is cp_R = (Q_RR + Q_RL P) w_R, P the mirror map of the panels.

Splines (the strip loads' shape functions: each panel moves rigidly with the node that owns its
finite volume, plunge uz up and twist ry nose up, x aft of the elastic axis):

    w_j / U = ry - (uz' - x_j ry') / U           normalwash at the 3/4-chord point x_j
    F_z = q A_l cp_l at the 1/4-chord point x_l:  f_uz = F_z,  f_ry = -x_l F_z

i.e. w = (D1 + i k D2) u with D1 = [0, 1], D2 = [-1, x_j] per panel, and the nodal forces
f = T^T (A cp) q with T = [1, -x_l], the displacement at the load point (their work is the
panel's). Generalised aerodynamic forces on the nodal (uz, ry) of every volume, N per Pa of
dynamic pressure:  Q(k) = T^T diag(A) Qjj(k) (D1 + i k D2).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from dpflutter.aero.lifting_surface import Planform

#: PanelAero's approximation of the doublet-lattice kernel along a doublet line (module docstring).
KERNEL_METHOD = "quartic"


def _panelaero():
    """PanelAero's VLM and DLM modules. Importing DLM switches all of NumPy's floating-point
    warnings off (``np.seterr(all='ignore')``); the caller's settings are restored here."""
    old = np.geterr()
    try:
        from panelaero import DLM, VLM
    finally:
        np.seterr(**old)
    return VLM, DLM


@dataclass(frozen=True)
class WingLattice:
    """The lattice of the module docstring.

    planform: the right half-wing; bounds: (nodes, 2) finite volume [start, end] (m) of every
    beam node, root to tip, covering [0, semi-span]; spanwise, chordwise: panels per volume and
    per chord.
    """

    planform: Planform
    bounds: tuple[tuple[float, float], ...]
    spanwise: int
    chordwise: int

    @property
    def nodes(self) -> int:
        return len(self.bounds)

    @cached_property
    def edges(self) -> np.ndarray:
        """Spanwise panel edges y (m) of the right half, root to tip."""
        parts = [np.linspace(lo, hi, self.spanwise + 1)[:-1] for lo, hi in self.bounds]
        return np.concatenate(parts + [[self.bounds[-1][1]]])

    @cached_property
    def owner(self) -> np.ndarray:
        """The node that owns each right-half panel (columns root to tip, chordwise inner)."""
        return np.repeat(np.arange(self.nodes), self.spanwise * self.chordwise)

    @property
    def size(self) -> int:
        """Panels on the right half."""
        return self.nodes * self.spanwise * self.chordwise

    def _strips(self, y0: np.ndarray, y1: np.ndarray) -> dict[str, np.ndarray]:
        """Panel corners and points of the spanwise columns [y0, y1] (chordwise inner)."""
        frac = np.arange(self.chordwise + 1) / self.chordwise

        def x(y, f):  # x (m) at chord fraction f of the section at |y|: (columns, f)
            yy = np.abs(y)
            return self.planform.leading_edge_at(yy)[:, None] + self.planform.chord_at(yy)[:, None] * f[None, :]

        def point(y, f):  # (columns * chordwise, 3) of x(y, f), y, 0
            xs = x(y, f)
            ys = np.broadcast_to(y[:, None], xs.shape)
            return np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)

        lo, hi = frac[:-1], frac[1:]
        quarter, three = lo + 0.25 * (hi - lo), lo + 0.75 * (hi - lo)
        mid = 0.5 * (y0 + y1)
        chord = x(mid, hi) - x(mid, lo)  # panel chord at the column's middle
        return {
            "offset_P1": point(y0, quarter), "offset_P3": point(y1, quarter),
            "offset_j": point(mid, three), "offset_l": point(mid, quarter),
            "offset_k": point(mid, 0.5 * (lo + hi)),
            "l": chord.ravel(), "A": (chord * (y1 - y0)[:, None]).ravel(),
        }

    @cached_property
    def aerogrid(self) -> dict:
        """PanelAero's grid of both halves: the left half first (mirror of the right, each panel
        ordered left to right), then the right half."""
        e = self.edges
        left, right = self._strips(-e[1:][::-1], -e[:-1][::-1]), self._strips(e[:-1], e[1:])
        grid = {name: np.concatenate([left[name], right[name]]) for name in right}
        grid["n"] = 2 * self.size
        grid["N"] = np.tile([0.0, 0.0, 1.0], (grid["n"], 1))
        return grid

    @cached_property
    def mirror(self) -> np.ndarray:
        """Index in the grid of the left-half image of every right-half panel."""
        columns, c = self.nodes * self.spanwise, self.chordwise
        column = np.arange(self.size) // c
        return (columns - 1 - column) * c + np.arange(self.size) % c

    def right(self, name: str) -> np.ndarray:
        """The right half's rows of grid entry ``name``."""
        return self.aerogrid[name][self.size:]

    @cached_property
    def splines(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(D1, D2, T), each (panels, 2 nodes), on the nodal (uz, ry) of every volume (module docstring)."""
        m, rows = self.nodes, np.arange(self.size)
        d1, d2, t = (np.zeros((self.size, 2 * m)) for _ in range(3))
        uz, ry = 2 * self.owner, 2 * self.owner + 1
        d1[rows, ry] = 1.0
        d2[rows, uz] = -1.0
        d2[rows, ry] = self.right("offset_j")[:, 0]
        t[rows, uz] = 1.0
        t[rows, ry] = -self.right("offset_l")[:, 0]
        return d1, d2, t

    def symmetric(self, full: np.ndarray) -> np.ndarray:
        """Right-half panel matrix of symmetric motion from a full-grid one: Q_RR + Q_RL P."""
        n = self.size
        return full[n:, n:] + full[n:, self.mirror]

    def generalised_forces(self, mach: float, frequencies: np.ndarray) -> np.ndarray:
        """Q(k) (len(frequencies), 2 nodes, 2 nodes), N (or N m) per Pa per unit (uz m, ry rad), at
        PanelAero frequencies k = omega / U (1/m) and Mach ``mach`` (module docstring).

        The doublet-lattice kernels of the frequencies (element-wise NumPy, which releases the GIL,
        and the cost of an empty cache) are evaluated on one thread per core; the inverses, in
        LAPACK, one after another, so that the tables do not depend on the number of cores."""
        vlm, dlm = _panelaero()
        d1, d2, t = self.splines
        load = t.T * self.right("A")[None, :]
        with np.errstate(all="ignore"):  # PanelAero's kernel divides by zero where it then masks
            steady, _ = vlm.calc_Ajj(_copy(self.aerogrid), mach)
        unsteady = _kernels(dlm, self.aerogrid, mach, [k for k in frequencies if k != 0.0])
        out = np.empty((len(frequencies), 2 * self.nodes, 2 * self.nodes), dtype=complex)
        for i, k in enumerate(frequencies):
            ajj = steady if k == 0.0 else steady + unsteady.pop(0)
            out[i] = load @ self.symmetric(-np.linalg.inv(ajj)) @ (d1 + 1j * k * d2)
        return out


def _kernels(dlm, grid: dict, mach: float, frequencies: list[float]) -> list[np.ndarray]:
    """PanelAero's unsteady increments of the AIC matrix at each of ``frequencies`` (1/m), in order."""
    def one(k: float) -> np.ndarray:
        with np.errstate(all="ignore"):  # per thread: NumPy's error state is thread-local
            return dlm.calc_Ajj(_copy(grid), mach, k, method=KERNEL_METHOD)

    workers = min(len(frequencies), os.cpu_count() or 1)
    if workers <= 1:
        return [one(k) for k in frequencies]
    with ThreadPoolExecutor(max_workers=workers, thread_name_prefix="dpflutter-lattice") as pool:
        return list(pool.map(one, frequencies))


def _copy(grid: dict) -> dict:
    """A copy of a PanelAero grid (its VLM scales the x coordinates in place)."""
    return {name: value.copy() if isinstance(value, np.ndarray) else value for name, value in grid.items()}
