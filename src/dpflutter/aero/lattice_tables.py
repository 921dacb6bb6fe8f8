"""The doublet lattice's generalised forces at sampled frequencies and their rational fit, cached.

The tables depend only on the planform, the lattice (its panels on the beam's finite volumes),
the Mach number and the sampled frequencies: they are kept on disk (:mod:`dpflutter.io.cache`)
and in memory, so that a study or an optimisation over structure, masses or propellers solves
the lattice once. Frequencies are reduced, k = omega b / U with b the mean semi-chord S / (2 s)
of the half-wing; the lattice is solved at omega / U = k / b (1/m), PanelAero's frequency.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from dpflutter.aero.doublet_lattice import FORMULATION, WingLattice
from dpflutter.aero.lifting_surface import Planform
from dpflutter.aero.rational import RationalFit, lag_poles, roger_fit
from dpflutter.io.cache import cached

#: Sampled reduced frequencies k = K_MAX (n / 9)^2, n = 0..9: denser at the low k of wing flutter
#: (Goland 0.39, P2006T 0.2, HALE 0.35 with the mean semi-chord), up to 5 times those.
#: docs/validation.md: frequency-sampling convergence.
K_MAX = 2.0
REDUCED_FREQUENCIES = tuple(K_MAX * (n / 9.0) ** 2 for n in range(10))
#: Lag poles of the rational fit (:func:`dpflutter.aero.rational.lag_poles`).
LAGS = 3


def reference_semichord(planform: Planform) -> float:
    """b = S / (2 s): the mean semi-chord of the half-wing, m."""
    return 0.5 * planform.area / planform.semi_span


@lru_cache(maxsize=16)
def lattice_tables(lattice: WingLattice, mach: float, frequencies: tuple[float, ...] = REDUCED_FREQUENCIES) -> np.ndarray:
    """Q(i k) at the reduced ``frequencies``, (len, 2 nodes, 2 nodes) complex
    (:meth:`WingLattice.generalised_forces`); cached on disk and in memory. Not modified by the callers."""
    p = lattice.planform
    key = (FORMULATION, p.stations, p.leading_edge, p.chord, lattice.bounds, tuple(lattice.edges.tolist()),
           lattice.chordwise, float(mach), tuple(float(k) for k in frequencies))
    b = reference_semichord(p)
    table = cached("doublet-lattice", key, lambda: {"q": lattice.generalised_forces(mach, np.asarray(frequencies) / b)})["q"]
    table.setflags(write=False)
    return table


@lru_cache(maxsize=16)
def lattice_fit(lattice: WingLattice, mach: float, frequencies: tuple[float, ...] = REDUCED_FREQUENCIES,
                lags: int = LAGS) -> RationalFit:
    """Roger's fit (:func:`dpflutter.aero.rational.roger_fit`) of :func:`lattice_tables`, poles
    :func:`~dpflutter.aero.rational.lag_poles` of the highest sampled frequency, its damping term
    dissipative (a force of the air)."""
    return roger_fit(np.asarray(frequencies), lattice_tables(lattice, mach, frequencies), lag_poles(max(frequencies), lags),
                     dissipative=True)
