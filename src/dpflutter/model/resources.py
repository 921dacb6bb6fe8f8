"""Will a model fit in memory? The estimate behind the loader's refusal of oversized models.

The flutter sweep (``solve.tracking.eigenvalues``) builds the state matrix at a batch of speeds
at once: a (batch, N, N) array, N = 2 n + n_lag with n = 12 E + 2 P structural coordinates
(6 DOFs on each of the 2 E free nodes of E three-node elements, pitch and yaw of P propellers)
and n_lag = 4 E Wagner lag states (two per strip, one strip per free node):

    N = 2 (6 * 2 E + 2 P) + 4 E,     bytes = 16 * batch * N^2 + 2 * 16 * speeds * N,

(the doublet lattice has 2 LAGS lag states per free node, N = 2 (6 * 2 E + 2 P) + 12 E, and its
kernel needs LATTICE_ARRAYS complex arrays of its panels squared while the tables are computed)

counting each entry as a complex number (16 bytes; the matrices are real, but LAPACK's copies
and workspace take about as much again, so 16 bytes per entry bounds the measured peak: 0.58 GB
resident against an estimate of 0.73 GB for E = 30, batch 64) plus the eigenvalues of the whole
sweep, twice (all roots and tracked roots). batch = min(64, speed_points + 1): the sweep's chunk
of speeds, and the sweep has the speed points plus V = 0.

A model is refused when the estimate exceeds :data:`MEMORY_FRACTION` of the memory available
now (``MemAvailable``, or a lower cgroup limit). Half leaves room for the rest of the process,
for the operating system, and for a second worker of a parallel study on the same machine.
"""

from __future__ import annotations

import os
from pathlib import Path

from dpflutter.aero.lattice_tables import LAGS

#: Share of the available memory one analysis may plan to use.
MEMORY_FRACTION = 0.5
#: Speeds per batched eigenvalue call, as in ``dpflutter.solve.tracking.CHUNK``.
BATCH = 64
GIB = 1024.0**3


#: Complex (N, N) arrays PanelAero's doublet-lattice kernel holds at its peak for N panels
#: (measured with tracemalloc: 29-31 for 64-192 panels).
LATTICE_ARRAYS = 32


def state_size(elements: int, propellers: int, lags: int = 2) -> int:
    """Dimension N of the coupled state matrix (see the module docstring); ``lags``: lag states
    per free node and per plunge/twist pair (Wagner: 2 per strip; doublet lattice: LAGS per DOF, 2 LAGS)."""
    return 2 * (6 * 2 * elements + 2 * propellers) + 2 * lags * elements


def lattice_memory(panels: int) -> float:
    """Bytes of the doublet lattice's kernel for ``panels`` panels on both halves."""
    return LATTICE_ARRAYS * 16.0 * panels**2


def batch_size(speed_points: int) -> int:
    try:  # follow the solver if its chunk changes
        from dpflutter.solve.tracking import CHUNK
    except Exception:  # pragma: no cover - the solver is always importable in practice
        CHUNK = BATCH
    return max(1, min(int(CHUNK), speed_points + 1))


def memory_estimate(elements: int, propellers: int, speed_points: int, lags: int = 2, panels: int = 0) -> float:
    """Bytes the flutter sweep of such a model needs at its peak (module docstring), or its
    doublet lattice of ``panels`` panels (both halves), whichever is larger."""
    n = state_size(elements, propellers, lags)
    return max(16.0 * batch_size(speed_points) * n * n + 2 * 16.0 * (speed_points + 1) * n, lattice_memory(panels))


def available_memory() -> float | None:
    """Bytes of memory available to this process now, or None if unknown."""
    limits = []
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                limits.append(float(line.split()[1]) * 1024.0)
    except (OSError, ValueError, IndexError):
        pass
    for path, used in (("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"),
                       ("/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes")):
        try:
            text = Path(path).read_text().strip()
            if text != "max" and float(text) < 2**60:
                limits.append(float(text) - float(Path(used).read_text().strip()))
        except (OSError, ValueError):
            pass
    if not limits:
        try:
            limits.append(float(os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")))
        except (ValueError, OSError, AttributeError):
            return None
    return max(min(limits), 0.0)


#: Bytes any machine that runs dpflutter has to spare: smaller sweeps are not checked.
ALWAYS_AVAILABLE = 64 * 2**20


def memory_problem(model, available: float | None = None) -> str | None:
    """The rule text if ``model``'s sweep would need more than its share of memory, else None."""
    wing = model.wing
    elements, props, points = wing.elements, len(model.propellers), model.flight.speed_points
    lags, panels = 2, 0
    if wing.aerodynamic_model == "doublet-lattice":
        lags, panels = 2 * LAGS, 2 * (2 * elements + 1) * wing.lattice.spanwise * wing.lattice.chordwise
    need = memory_estimate(elements, props, points, lags, panels)
    if available is None:
        if need <= ALWAYS_AVAILABLE:
            return None  # no need to ask the system (it costs ~1 ms a model in a study)
        available = available_memory()
    if available is None:
        return None
    if need <= MEMORY_FRACTION * available:
        return None
    n = state_size(elements, props, lags)
    lattice = f", doublet lattice of {panels} panels" if panels else ""
    return (
        f"too large for this machine: the flutter sweep would need about {need / GIB:.1f} GiB "
        f"(state matrix N = {n} for {elements} elements and {props} propellers, batch of "
        f"{batch_size(points)} speeds{lattice}), more than {MEMORY_FRACTION:.0%} of the {available / GIB:.1f} GiB "
        f"available; use fewer elements{' or a smaller wing.lattice' if panels else ''} (docs/reliability.md)"
    )
