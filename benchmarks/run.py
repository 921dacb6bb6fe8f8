"""dpflutter performance benchmark: sweeps and searches against the LAPACK floor, growth, study throughput.

    PYTHONPATH=src python benchmarks/run.py            # table on stdout
    PYTHONPATH=src python benchmarks/run.py --json     # machine-readable
    PYTHONPATH=src python benchmarks/run.py --quick    # small growth and study (a smoke run)

Cases, all from ``examples/p2006t.yaml``: ``wing-only``, ``coupled`` and ``dp6``, a distributed-
propulsion layout of 6 propellers along the span (:func:`distributed`). For each case:

- state dimension, time to build the parametric system (once) and to assemble A(U) at one speed;
- full sweep (:func:`dpflutter.analysis.solve`: eigenvalues, tracking, every crossing refined)
  on 146 and 500 speeds, and the floor: ``numpy.linalg.eigvals`` alone on the same, already
  assembled state matrices (the sweep grid: U = 0 and the speeds), timed in this process;
- the fast critical-speed search (:func:`dpflutter.analysis.search`) and its agreement with the
  146-point sweep.

Then cost growth with model size (coupled: elements 5, 10, 20, 40; propellers 1, 4, 16), the
reduced basis (in-vacuo modes) against the full model, and the throughput of a design study
(coupled P2006T, random configurations, critical-speed search each), serial and with 2 worker
processes. Times are the best of ``--repeat`` runs (wall clock, ``time.perf_counter``); the load
average is recorded before and after, since a shared machine inflates every number.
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
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import dpflutter
from dpflutter.analysis import Problem, critical_speeds, search, solve
from dpflutter.coupling.system import build_system

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "p2006t.yaml"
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
    """Smallest wall time of ``repeat`` calls, s."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return float(best)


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


def with_reduction(model: dpflutter.Model, modes: int | None) -> dpflutter.Model:
    return model.model_copy(update={"analysis": model.analysis.model_copy(update={"reduced_modes": modes})})


def sweep_grid(model: dpflutter.Model, points: int) -> tuple[np.ndarray, np.ndarray]:
    """The sweep speeds and the grid actually solved (U = 0 first), m/s."""
    lo, hi = model.flight.speed_range
    speeds = np.linspace(lo, hi, points)
    return speeds, np.concatenate([[0.0], speeds])


def sweep_and_floor(problem: Problem, points: int, repeat: int) -> dict:
    """Full sweep time against eigvals alone on the same pre-assembled matrices."""
    speeds, grid = sweep_grid(problem.model, points)
    matrices = problem.matrix.at(grid)
    sweep = best_time(lambda: solve(problem, speeds), repeat)
    floor = best_time(lambda: np.linalg.eigvals(matrices), repeat)
    return {"speeds": points, "matrices": int(grid.size), "sweep_seconds": sweep, "floor_seconds": floor, "ratio": sweep / floor}


def speeds_of(summary: dict) -> dict:
    return {k: summary[k] for k in ("critical_speed", "critical_type", "flutter_speed", "divergence_speed")}


def difference(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else abs(a - b)


def case_report(name: str, model: dpflutter.Model, case: str, repeat: int) -> dict:
    build = best_time(lambda: build_system(model, case).state_matrix(), repeat)
    problem = Problem(model, case)
    problem.matrix, problem.vacuum_modes  # built once, outside the timings below
    assemble = best_time(lambda: problem.matrix.at(150.0), 20 * repeat)
    full = sweep_and_floor(problem, 146, repeat)
    wide = sweep_and_floor(problem, 500, repeat)
    search_seconds = best_time(lambda: search(problem), repeat)
    swept, searched = solve(problem).summary(), search(problem).summary()
    return {
        "case": name,
        "state_dimension": problem.matrix.size,
        "build_seconds": build,
        "assemble_seconds": assemble,
        **full,
        "sweep500": wide,
        "search_seconds": search_seconds,
        "search_speedup": full["sweep_seconds"] / search_seconds,
        "search_speedup_vs_floor": full["floor_seconds"] / search_seconds,
        "sweep_result": speeds_of(swept),
        "search_result": speeds_of(searched),
        "search_error": {
            k: difference(swept[k], searched[k]) for k in ("critical_speed", "flutter_speed", "divergence_speed")
        },
    }


def growth_report(base: dpflutter.Model, elements: tuple, propellers: tuple) -> list[dict]:
    rows = []
    for label, count, model in [("elements", e, with_elements(base, e)) for e in elements] + [
        ("propellers", n, distributed(base, n)) for n in propellers
    ]:
        problem = Problem(model, "coupled")
        size = problem.matrix.size
        row = sweep_and_floor(problem, 146, 1 if size > 300 else 2)
        rows.append({"vary": label, "count": count, "state_dimension": size, **row})
    return rows


def reduced_report(base: dpflutter.Model, modes: tuple, repeat: int) -> list[dict]:
    reference = solve(Problem(base, "coupled")).summary()
    rows = []
    for n in modes:
        problem = Problem(with_reduction(base, n), "coupled")
        problem.matrix
        summary = search(problem).summary()
        rows.append({
            "modes": n,
            "state_dimension": problem.matrix.size,
            "search_seconds": best_time(lambda: search(problem), repeat),
            "per_configuration_seconds": best_time(lambda: critical_speeds(problem.model), repeat),
            **{f"{k}_error": difference(reference[k], summary[k]) for k in ("flutter_speed", "divergence_speed")},
        })
    return rows


def study_parameters(count: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo = np.array([r[2] for r in STUDY_RANGES])
    hi = np.array([r[3] for r in STUDY_RANGES])
    return lo + (hi - lo) * rng.random((count, len(STUDY_RANGES)))


def study_chunk(args: tuple) -> tuple[list[float | None], float]:
    """Critical speeds of configurations (rows of parameters) and the CPU seconds they took.

    Runs in a worker process. CPU time (``time.process_time``) is what the configurations cost
    whatever else the machine runs; wall time also counts waiting for a shared core.
    """
    cpu0 = time.process_time()
    path, modes, rows = args
    base = with_reduction(dpflutter.load_model(path), modes)
    out = []
    for row in rows:
        prop, wing = {}, {}
        for (owner, field, _, _), value in zip(STUDY_RANGES, row):
            (prop if owner == "propeller" else wing)[field] = float(value)
        model = base.model_copy(update={
            "propellers": (base.propellers[0].model_copy(update=prop),),
            "wing": base.wing.model_copy(update=wing),
        })
        out.append(critical_speeds(model)["critical_speed"])
    return out, time.process_time() - cpu0


def study_report(serial_count: int, parallel_count: int, modes: int | None, workers: int = 2) -> dict:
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
    print("\ncase        dim  build ms  A(U) us  sweep146 s  floor s  ratio  sweep500 s  floor s  ratio  search s  x sweep  x floor")
    for c in report["cases"]:
        w = c["sweep500"]
        print(f"{c['case']:<10} {c['state_dimension']:>4} {1e3 * c['build_seconds']:>9.2f} {1e6 * c['assemble_seconds']:>8.1f}"
              f" {c['sweep_seconds']:>11.3f} {c['floor_seconds']:>8.3f} {c['ratio']:>6.2f}"
              f" {w['sweep_seconds']:>11.3f} {w['floor_seconds']:>8.3f} {w['ratio']:>6.2f}"
              f" {c['search_seconds']:>9.4f} {c['search_speedup']:>8.1f} {c['search_speedup_vs_floor']:>8.1f}")
    for c in report["cases"]:
        print(f"  {c['case']}: sweep {c['sweep_result']}\n  {'':{len(c['case'])}}  search {c['search_result']}  |diff| {c['search_error']}")
    print("\ngrowth (coupled, 146 speeds)\nvary        n   dim  sweep s  floor s  ratio")
    for g in report["growth"]:
        print(f"{g['vary']:<10} {g['count']:>3} {g['state_dimension']:>5} {g['sweep_seconds']:>8.3f} {g['floor_seconds']:>8.3f} {g['ratio']:>6.2f}")
    print("\nreduced basis (coupled; errors against the full 146-point sweep, m/s)\nmodes  dim  search ms  per config ms  flutter err  divergence err")
    for r in report["reduced"]:
        print(f"{r['modes']:>5} {r['state_dimension']:>4} {1e3 * r['search_seconds']:>10.2f} {1e3 * r['per_configuration_seconds']:>14.2f}"
              f" {r['flutter_speed_error']:>12.4f} {r['divergence_speed_error']:>15.4f}")
    s = report["study"]
    print(f"\ndesign study (coupled, reduced_modes={s['reduced_modes']}; varied: {', '.join(s['varied'])})")
    print(f"  serial:    {s['serial_configurations']} configurations in {s['serial_seconds']:.2f} s = {s['serial_per_second']:.0f}/s")
    print(f"  {s['workers']} workers: {s['parallel_configurations']} configurations in {s['parallel_seconds']:.2f} s = {s['parallel_per_second']:.0f}/s")
    print(f"  CPU per configuration: {1e3 * s['serial_cpu_seconds_per_configuration']:.2f} ms serial, "
          f"{1e3 * s['parallel_cpu_seconds_per_configuration']:.2f} ms in the workers; "
          f"{s['workers']} free cores would give {s['cpu_bound_per_second']:.0f}/s "
          f"({1e4 / s['cpu_bound_per_second']:.0f} s for 10,000)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--quick", action="store_true", help="small growth and study: a smoke run")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per measurement (best kept)")
    parser.add_argument("--study-modes", type=int, default=10, help="reduced_modes of the design study (0: full model)")
    args = parser.parse_args(argv)
    model = dpflutter.load_model(EXAMPLE)
    report = {"machine": machine()}
    cases = [("wing-only", model, "wing-only"), ("coupled", model, "coupled"), ("dp6", distributed(model, 6), "coupled")]
    report["cases"] = [case_report(name, m, case, args.repeat) for name, m, case in cases]
    elements, propellers = ((5, 10), (1, 4)) if args.quick else ((5, 10, 20, 40), (1, 4, 16))
    report["growth"] = growth_report(model, elements, propellers)
    report["reduced"] = reduced_report(model, (8, 10, 12, 16, 20), args.repeat)
    serial, parallel = (200, 1000) if args.quick else (2000, 10000)
    report["study"] = study_report(serial, parallel, args.study_modes or None)
    report["machine"]["load_average_end"] = os.getloadavg()
    if args.json:
        json.dump(report, sys.stdout, indent=2)
        print()
    else:
        print_report(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
