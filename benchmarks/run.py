"""dpflutter performance benchmark: the default (reduced-order) path against the full-order LAPACK floor.

    PYTHONPATH=src python benchmarks/run.py            # table on stdout
    PYTHONPATH=src python benchmarks/run.py --json     # machine-readable
    PYTHONPATH=src python benchmarks/run.py --quick    # small growth and study (a smoke run)

Cases: ``wing-only`` and ``coupled`` from ``examples/p2006t.yaml``, ``dp6`` and ``dp16``, layouts of
6 and 16 propellers along its span (:func:`distributed`), and ``goland`` (``examples/goland.yaml``).
For each case:

- the default analysis (:func:`dpflutter.analyze`: basis chosen with its guarantee, full sweep,
  every crossing refined) and the full-order sweep (:func:`dpflutter.analysis.solve` on
  ``Problem(model, case, None)``), with the floor: ``numpy.linalg.eigvals`` alone on the
  full-order state matrices of the tracking grid, already assembled, timed in this process;
- ``eigen_solves``: dense eigen solves (matrices passed to ``numpy.linalg.eig``/``eigvals``) of the
  full-order sweep, beside ``matrices``, the tracking grid's size (the issue's <= 1.1 x);
- the critical speeds of the default path against the full-order path (m/s).

Then cost growth with model size (coupled: elements 5, 10, 20, 40; propellers 1, 4, 16), the
Goland ``dpflutter flutter --json`` as a whole process against the floor of 202 dense 280 x 280
solves (its full-order system before the rigid components were eliminated), and a design study
(coupled P2006T, random configurations, :func:`dpflutter.critical_speeds` each, default
settings), serial and with 2 worker processes, and what each of its configurations costs stage
by stage before the search proper (:func:`study_stages_report`). Times are the best of
``--repeat`` runs (wall clock); the load average is recorded before and after, since a shared
machine inflates every number. CPU time per configuration does not count waiting.
"""

from __future__ import annotations

import os

# Small dense matrices: BLAS threads do not help (measured, docs/performance.md) and oversubscribe
# the cores when two study workers run; set before NumPy loads. Override by exporting it.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import json
import platform
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import dpflutter
from dpflutter.analysis import Problem, critical_speeds, solve
from dpflutter.model.resources import MARGIN_MODES
from dpflutter.analysis.grid import sweep_speeds, tracking_grid
from dpflutter.coupling.system import build_system, clear_caches
from dpflutter.solve.search import coarse_grid

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "p2006t.yaml"
GOLAND = Path(__file__).resolve().parents[1] / "examples" / "goland.yaml"
#: Study parameters varied per configuration: (field owner, field, low, high).
STUDY_RANGES = (
    ("propeller", "span_position", 0.2, 0.6),
    ("propeller", "nacelle_mass", 20.0, 50.0),
    ("propeller", "pitch_frequency", 5.0, 9.0),
    ("propeller", "yaw_frequency", 5.0, 9.0),
    ("wing", "torsional_stiffness", 1.5e5, 2.5e5),
    ("wing", "mass_per_length", 15.0, 25.0),
)


def best_time(func, repeat: int) -> float:
    """Smallest wall time of ``repeat`` calls (caches kept), s."""
    return float(min(timed(func, cold=False) for _ in range(repeat)))


def timed(func, cold: bool, clock=time.perf_counter) -> float:
    """Seconds of one call of ``func`` by ``clock`` (wall; ``time.process_time`` for this process's
    CPU alone); cold: the assembly's caches emptied first, as for a new design
    (:func:`dpflutter.coupling.system.clear_caches`)."""
    if cold:
        clear_caches()
    t0 = clock()
    func()
    return clock() - t0


def distributed(model: dpflutter.Model, count: int) -> dpflutter.Model:
    """``count`` copies of the example's propeller, evenly from 15 % to 90 % of the semi-span.

    Scaled to the same total disc area: lengths by 1/sqrt(count), masses by 1/count (a benchmark
    layout, not a design). One propeller stays the example's own.
    """
    if count == 1:
        return model
    p = model.propellers[0]
    s = count**-0.5
    scaled = p.model_copy(
        update={
            "diameter": p.diameter * s, "blade_chord": p.blade_chord * s, "rotor_cg": p.rotor_cg * s,
            "nacelle_cg": p.nacelle_cg * s, "rotor_mass": p.rotor_mass / count, "nacelle_mass": p.nacelle_mass / count,
        }
    )
    positions = np.linspace(0.15, 0.9, count)
    props = tuple(scaled.model_copy(update={"span_position": float(y)}) for y in positions)
    return model.model_copy(update={"propellers": props})


def with_elements(model: dpflutter.Model, elements: int) -> dpflutter.Model:
    return model.model_copy(update={"wing": model.wing.model_copy(update={"elements": elements})})


class SolveCounter:
    """Counts the matrices passed to numpy.linalg.eig and eigvals while active (a context manager)."""

    def __init__(self):
        self.count = 0
        self._saved = None

    def __enter__(self):
        self._saved = (np.linalg.eig, np.linalg.eigvals)
        eig, eigvals = self._saved

        def counted(function):
            def wrapper(a, *args, **kwargs):
                self.count += int(np.prod(np.shape(a)[:-2], dtype=int))
                return function(a, *args, **kwargs)
            return wrapper

        np.linalg.eig, np.linalg.eigvals = counted(eig), counted(eigvals)
        return self

    def __exit__(self, *exc):
        np.linalg.eig, np.linalg.eigvals = self._saved


def speeds_of(summary: dict) -> dict:
    return {k: summary[k] for k in ("critical_speed", "critical_type", "flutter_speed", "divergence_speed")}


def difference(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else abs(a - b)


def sweep_report(model: dpflutter.Model, case: str, repeat: int) -> dict:
    """Default analysis and full-order sweep against the full-order floor, eigen solves, agreement."""
    full = Problem(model, case, None)
    full.matrix, full.vacuum_modes  # built once, outside the timings below
    grid = tracking_grid(sweep_speeds(model))[0]
    matrices = full.matrix.at(grid)
    floor = best_time(lambda: np.linalg.eigvals(matrices), repeat)
    full_seconds = best_time(lambda: solve(full), repeat)
    default_seconds = best_time(lambda: dpflutter.analyze(model, case), repeat)
    with SolveCounter() as counter:
        swept = solve(full).summary()
    default = dpflutter.analyze(model, case)
    return {
        "state_dimension": full.matrix.size,
        "default_state_dimension": default.problem.matrix.size,
        "basis": default.basis.as_dict(),
        "matrices": int(grid.size),
        "eigen_solves": counter.count,
        "solves_per_matrix": counter.count / grid.size,
        "floor_seconds": floor,
        "full_sweep_seconds": full_seconds,
        "full_ratio": full_seconds / floor,
        "default_seconds": default_seconds,
        "default_ratio": default_seconds / floor,
        "full_result": speeds_of(swept),
        "default_result": speeds_of(default.summary()),
        "difference": {k: difference(swept[k], default.summary()[k]) for k in ("critical_speed", "flutter_speed", "divergence_speed")},
    }


def case_report(name: str, model: dpflutter.Model, case: str, repeat: int) -> dict:
    build = best_time(lambda: build_system(model, case).state_matrix(), repeat)
    problem = Problem(model, case, None)
    problem.matrix
    assemble = best_time(lambda: problem.matrix.at(150.0), 20 * repeat)
    return {"case": name, "build_seconds": build, "assemble_seconds": assemble, **sweep_report(model, case, repeat)}


def growth_report(base: dpflutter.Model, elements: tuple, propellers: tuple) -> list[dict]:
    rows = []
    for label, count, model in [("elements", e, with_elements(base, e)) for e in elements] + [
        ("propellers", n, distributed(base, n)) for n in propellers
    ]:
        size = Problem(model, "coupled", None).matrix.size
        rows.append({"vary": label, "count": count, **sweep_report(model, "coupled", 1 if size > 300 else 2)})
    return rows


def whole_process_report(repeat: int) -> dict:
    """The Goland ``dpflutter flutter --json`` as a process, against 202 dense 280 x 280 eigvals."""
    goland = dpflutter.load_model(GOLAND)
    old = goland.model_copy(update={"wing": goland.wing.model_copy(update={"axial_stiffness": "estimate", "shear_stiffness": "estimate"})})
    old_problem = Problem(old, "coupled", None)
    matrices = old_problem.matrix.at(np.linspace(0.0, 200.0, 202))
    floor = best_time(lambda: np.linalg.eigvals(matrices), max(1, repeat - 1))
    command = [sys.executable, "-m", "dpflutter", "flutter", str(GOLAND), "--json"]
    # Python's default: bytecode cached after the first run (a shell that sets
    # PYTHONDONTWRITEBYTECODE, as some sandboxes do, compiles the package again in every process)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(Path(__file__).resolve().parents[1] / "src")

    def run():
        subprocess.run(command, check=True, capture_output=True, env=env)

    run()  # the first run writes the bytecode
    process = best_time(run, repeat)
    return {"command": "dpflutter flutter examples/goland.yaml --json", "floor_dimension": old_problem.matrix.size,
            "floor_matrices": 202, "floor_seconds": floor, "process_seconds": process, "ratio": process / floor,
            "bytecode_cached": True}


def study_parameters(count: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo = np.array([r[2] for r in STUDY_RANGES])
    hi = np.array([r[3] for r in STUDY_RANGES])
    return lo + (hi - lo) * rng.random((count, len(STUDY_RANGES)))


def with_reduction(model: dpflutter.Model, modes: int | str) -> dpflutter.Model:
    return model.model_copy(update={"analysis": model.analysis.model_copy(update={"reduced_modes": modes})})


def study_chunk(args: tuple) -> tuple[list[float | None], float]:
    """Critical speeds of configurations (rows of parameters) and the CPU seconds they took.

    Runs in a worker process. CPU time (``time.process_time``) is what the configurations cost
    whatever else the machine runs; wall time also counts waiting for a shared core.
    """
    cpu0 = time.process_time()
    path, modes, rows = args
    base = with_reduction(dpflutter.load_model(path), modes)
    out = [critical_speeds(study_model(base, row))["critical_speed"] for row in rows]
    return out, time.process_time() - cpu0


def study_model(base: dpflutter.Model, row: np.ndarray) -> dpflutter.Model:
    """``base`` with the STUDY_RANGES fields set to ``row``'s values (its first propeller's and its wing's)."""
    prop, wing = {}, {}
    for (owner, field, _, _), value in zip(STUDY_RANGES, row):
        (prop if owner == "propeller" else wing)[field] = float(value)
    return base.model_copy(update={
        "propellers": (base.propellers[0].model_copy(update=prop),),
        "wing": base.wing.model_copy(update=wing),
    })


def study_stages_report(count: int, repeat: int) -> dict:
    """CPU ms per study configuration of the work every analysis of a new design does, stage by
    stage (each stage includes the ones before), against the whole :func:`critical_speeds`.

    The stages: assembling the system; its in-vacuo modes and the wing's (the reduced basis and
    the names of modes); the state matrix on the first basis of the default choice and the
    tracked roots at 0 m/s; one dense eigenvalue solve (``eigvals``, no vectors) of that matrix
    at each coarse speed of the search, the least any scan of the speed range does. Best of
    ``repeat`` interleaved rounds over the same ``count`` configurations of the study.
    """
    base = dpflutter.load_model(EXAMPLE)
    models = [study_model(base, row) for row in study_parameters(count, seed=1)]
    first_basis = base.analysis.tracked_modes + MARGIN_MODES

    def assemble(m):  # each stage calls the one before it: its time includes theirs
        problem = Problem(m, "coupled", None)
        problem.system
        return problem

    def modes(m):
        problem = assemble(m)
        problem.vacuum_modes, problem.basis
        return problem

    def start(m):
        reduced = modes(m).reduced(first_basis)
        reduced.start
        return reduced

    def coarse(m):  # the speeds at which the fast search solves its coarse spectra
        return np.linalg.eigvals(start(m).matrix.at(coarse_grid(tracking_grid(sweep_speeds(m))[0])[1:]))

    stages = {"assemble": assemble, "in_vacuo_modes": modes, "reduced_matrix_and_start": start,
              "one_eigvals_per_coarse_speed": coarse, "critical_speeds": critical_speeds}
    for func in stages.values():
        func(models[0])  # warm: imports and caches of the mesh
    best = dict.fromkeys(stages, float("inf"))
    for _ in range(repeat):
        for name, func in stages.items():
            t0 = time.process_time()
            for m in models:
                func(m)
            best[name] = min(best[name], (time.process_time() - t0) / count)
    return {"configurations": count, "cpu_ms_per_configuration": {k: 1e3 * v for k, v in best.items()}}


def study_report(serial_count: int, parallel_count: int, modes: int | str, workers: int = 2) -> dict:
    path = str(EXAMPLE)
    serial_rows = study_parameters(serial_count, seed=1)
    t0 = time.perf_counter()
    _, serial_cpu = study_chunk((path, modes, serial_rows))
    serial = time.perf_counter() - t0
    rows = study_parameters(parallel_count, seed=2)
    chunks = [(path, modes, part) for part in np.array_split(rows, 8 * workers)]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(workers) as pool:
        done = list(pool.map(study_chunk, chunks))
    parallel = time.perf_counter() - t0
    results = [v for part, _ in done for v in part]
    cpu_per_configuration = sum(cpu for _, cpu in done) / parallel_count
    return {
        "reduced_modes": modes,
        "varied": [f"{o}.{f} in [{lo:g}, {hi:g}]" for o, f, lo, hi in STUDY_RANGES],
        "serial_configurations": serial_count,
        "serial_seconds": serial,
        "serial_per_second": serial_count / serial,
        "workers": workers,
        "parallel_configurations": parallel_count,
        "parallel_seconds": parallel,
        "parallel_per_second": parallel_count / parallel,
        "parallel_found": int(sum(v is not None for v in results)),
        "serial_cpu_seconds_per_configuration": serial_cpu / serial_count,
        "parallel_cpu_seconds_per_configuration": cpu_per_configuration,
        "cpu_bound_per_second": workers / cpu_per_configuration,
    }


def machine() -> dict:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").exists() else platform.processor()
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
        "load_average_start": os.getloadavg(),
    }


def print_report(report: dict) -> None:
    m = report["machine"]
    print(f"machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, NumPy {m['numpy']}, "
          f"BLAS threads {m['blas_threads']}, load {m['load_average_start'][0]:.2f} -> {m['load_average_end'][0]:.2f}")
    header = "dim  default dim  basis  grid  solves  floor s  full s  ratio  default s  ratio  |diff| m/s"

    def row(r):
        diff = max((v for v in r["difference"].values() if v is not None), default=0.0)
        return (f"{r['state_dimension']:>4} {r['default_state_dimension']:>12} {r['basis']['modes']:>6} {r['matrices']:>5}"
                f" {r['eigen_solves']:>7} {r['floor_seconds']:>8.3f} {r['full_sweep_seconds']:>7.3f} {r['full_ratio']:>6.2f}"
                f" {r['default_seconds']:>10.3f} {r['default_ratio']:>6.2f} {diff:>11.5f}")

    print(f"\ncase        {header}")
    for c in report["cases"]:
        print(f"{c['case']:<10} {row(c)}")
    print(f"\ngrowth (coupled)\nvary        n  {header}")
    for g in report["growth"]:
        print(f"{g['vary']:<10} {g['count']:>2} {row(g)}")
    w = report["whole_process"]
    print(f"\nwhole process: {w['command']}: {w['process_seconds']:.2f} s against {w['floor_matrices']} dense "
          f"{w['floor_dimension']} x {w['floor_dimension']} eigvals {w['floor_seconds']:.2f} s: ratio {w['ratio']:.2f}")
    s = report["study"]
    print(f"\ndesign study (coupled, reduced_modes={s['reduced_modes']}; varied: {', '.join(s['varied'])})")
    print(f"  serial:    {s['serial_configurations']} configurations in {s['serial_seconds']:.2f} s = {s['serial_per_second']:.0f}/s")
    print(f"  {s['workers']} workers: {s['parallel_configurations']} configurations in {s['parallel_seconds']:.2f} s = {s['parallel_per_second']:.0f}/s")
    print(f"  CPU per configuration: {1e3 * s['serial_cpu_seconds_per_configuration']:.2f} ms serial, "
          f"{1e3 * s['parallel_cpu_seconds_per_configuration']:.2f} ms in the workers; "
          f"{s['workers']} free cores would give {s['cpu_bound_per_second']:.0f}/s "
          f"({1e4 / s['cpu_bound_per_second']:.0f} s for 10,000)")
    stages = report["study_stages"]
    print(f"\nwhat every configuration costs, CPU ms (each stage includes the ones before; {stages['configurations']} configurations)")
    for name, ms in stages["cpu_ms_per_configuration"].items():
        print(f"  {name.replace('_', ' '):<30} {ms:6.2f}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--quick", action="store_true", help="small growth and study: a smoke run")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per measurement (best kept)")
    parser.add_argument("--study-modes", default="auto", help="reduced_modes of the design study: auto, full or a number")
    args = parser.parse_args(argv)
    model = dpflutter.load_model(EXAMPLE)
    report = {"machine": machine()}
    cases = [("wing-only", model, "wing-only"), ("coupled", model, "coupled"), ("dp6", distributed(model, 6), "coupled"),
             ("dp16", distributed(model, 16), "coupled"), ("goland", dpflutter.load_model(GOLAND), "coupled")]
    report["cases"] = [case_report(name, m, case, args.repeat) for name, m, case in cases]
    elements, propellers = ((5, 10), (1, 4)) if args.quick else ((5, 10, 20, 40), (1, 4, 16))
    report["growth"] = growth_report(model, elements, propellers)
    report["whole_process"] = whole_process_report(args.repeat)
    serial, parallel = (200, 1000) if args.quick else (2000, 10000)
    modes = int(args.study_modes) if args.study_modes.isdigit() else args.study_modes
    report["study"] = study_report(serial, parallel, modes)
    report["study_stages"] = study_stages_report(20 if args.quick else 100, args.repeat)
    report["machine"]["load_average_end"] = os.getloadavg()
    if args.json:
        json.dump(report, sys.stdout, indent=2)
        print()
    else:
        print_report(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
