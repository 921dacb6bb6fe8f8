"""Will a model fit in memory? The estimate behind the loader's refusal of oversized models.

The flutter sweep (``solve.tracking.eigenvalues``) builds the state matrix at a batch of speeds
at once: a (batch, N, N) array, N = 2 n + n_lag with n = 12 E + 2 P structural coordinates
(6 DOFs on each of the 2 E free nodes of E three-node elements, pitch and yaw of P propellers)
and n_lag = 4 E Wagner lag states (two per strip, one strip per free node):

    N = 2 (6 * 2 E + 2 P) + 4 E,     bytes = 16 * batch * N^2 + 2 * 16 * speeds * N,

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

#: Share of the available memory one analysis may plan to use.
MEMORY_FRACTION = 0.5
#: Speeds per batched eigenvalue call, as in ``dpflutter.solve.tracking.CHUNK``.
BATCH = 64
GIB = 1024.0**3


def state_size(elements: int, propellers: int) -> int:
    """Dimension N of the coupled state matrix (see the module docstring)."""
    return 2 * (6 * 2 * elements + 2 * propellers) + 4 * elements


def batch_size(speed_points: int) -> int:
    try:  # follow the solver if its chunk changes
        from dpflutter.solve.tracking import CHUNK
    except Exception:  # pragma: no cover - the solver is always importable in practice
        CHUNK = BATCH
    return max(1, min(int(CHUNK), speed_points + 1))


def memory_estimate(elements: int, propellers: int, speed_points: int) -> float:
    """Bytes the flutter sweep of such a model needs at its peak (module docstring)."""
    n = state_size(elements, propellers)
    return 16.0 * batch_size(speed_points) * n * n + 2 * 16.0 * (speed_points + 1) * n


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
    elements, props, points = model.wing.elements, len(model.propellers), model.flight.speed_points
    need = memory_estimate(elements, props, points)
    if available is None:
        if need <= ALWAYS_AVAILABLE:
            return None  # no need to ask the system (it costs ~1 ms a model in a study)
        available = available_memory()
    if available is None:
        return None
    if need <= MEMORY_FRACTION * available:
        return None
    n = state_size(elements, props)
    return (
        f"too large for this machine: the flutter sweep would need about {need / GIB:.1f} GiB "
        f"(state matrix N = {n} for {elements} elements and {props} propellers, batch of "
        f"{batch_size(points)} speeds), more than {MEMORY_FRACTION:.0%} of the {available / GIB:.1f} GiB "
        "available; use fewer elements (docs/reliability.md)"
    )


# ---------------------------------------------------------------------------------------------
# Study size: a design study holds every point's validated model, its key, labels and result (and,
# at the end, the table and JSON of all of them) in the study process. Measured with tracemalloc
# over grid_models + run_points (store on) + to_dataframe + as_dict JSON, 3000 points of the
# example with 0, 20 and 100 point masses (model JSON 1.3, 3.3 and 11.4 kB): 19, 32 and 117 kB a
# point. The bound below gives 19.8, 40.9 and 125.7 kB (1.03-1.28 x the measured: an upper bound;
# the slope is that of the two larger models, the constant makes the smallest one fit).

#: Bytes a study holds per byte of a point's model (as JSON), and per point besides.
STUDY_BYTES_PER_MODEL_BYTE = 10.5
STUDY_BYTES_PER_POINT = 6000.0


def study_bytes(model, points: int) -> float:
    """Bytes a study of ``points`` points of (variants of) ``model`` holds at its peak (see above)."""
    return points * (STUDY_BYTES_PER_MODEL_BYTE * len(model.model_dump_json()) + STUDY_BYTES_PER_POINT)


def max_study_points(model, available: float | None = None) -> int | None:
    """The largest study of ``model`` that fits in :data:`MEMORY_FRACTION` of the memory available (None: unknown)."""
    available = available_memory() if available is None else available
    if available is None:
        return None
    return int(MEMORY_FRACTION * available // study_bytes(model, 1))


def study_problem(model, points: int, available: float | None = None) -> str | None:
    """The rule text if a study of ``points`` points of ``model`` would not fit in memory, else None."""
    if study_bytes(model, points) <= ALWAYS_AVAILABLE:
        return None
    available = available_memory() if available is None else available
    limit = max_study_points(model, available)
    if limit is None or points <= limit:
        return None
    return (
        f"{points:,} points: too many for this machine: the study would hold about "
        f"{study_bytes(model, points) / GIB:.1f} GiB ({study_bytes(model, 1) / 1e3:.0f} kB a point), more than "
        f"{MEMORY_FRACTION:.0%} of the {available / GIB:.1f} GiB available (at most {limit:,} points here); "
        "split the study into smaller ones on the same --store"
    )
