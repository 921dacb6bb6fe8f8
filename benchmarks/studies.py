"""Benchmark of a 1,000-point 2-D map: serial against a local Dask cluster (``--workers``).

    PYTHONPATH=src python benchmarks/studies.py                       # the bundled example as it is
    PYTHONPATH=src python benchmarks/studies.py --elements 2 --speed-points 40

Map: engine span position (0..1, 40 values) x wing torsional stiffness (1.5e5..2.5e5 N m^2, 25
values) of ``examples/p2006t.yaml``, case coupled, each run with its own fresh result store (so
the time includes persisting every point). Prints wall times (s), points per second, the speed-up
and whether both runs gave identical numbers. Not a unit test: times depend on the machine and on
what else runs on it (the load average is printed).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

import dpflutter

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "p2006t.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--positions", type=int, default=40, help="values of the span position")
    parser.add_argument("--stiffnesses", type=int, default=25, help="values of the torsional stiffness")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--elements", type=int, default=None, help="override wing.elements")
    parser.add_argument("--speed-points", type=int, default=None, help="override flight.speed_points")
    args = parser.parse_args()

    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    if args.elements:
        data["wing"]["elements"] = args.elements
    if args.speed_points:
        data["flight"]["speed_points"] = args.speed_points
    model = dpflutter.Model.model_validate(data)
    grid = {
        "propellers[0].span_position": np.linspace(0.0, 1.0, args.positions),
        "wing.torsional_stiffness": np.linspace(1.5e5, 2.5e5, args.stiffnesses),
    }
    points = args.positions * args.stiffnesses
    print(f"map of {points} points: {model.wing.elements} elements, {model.flight.speed_points} airspeeds, "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    results = {}
    for label, workers in (("serial", None), (f"--workers {args.workers}", args.workers)):
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            result = dpflutter.sweep(model, grid, workers=workers, store=Path(tmp) / "map.sqlite", progress=True)
            seconds = time.perf_counter() - start
        results[label] = (result, seconds)
        print(f"{label:>12}: {seconds:8.1f} s  {points / seconds:8.2f} points/s  ({seconds / points * 1e3:.1f} ms a point)")
    (serial, t_serial), (parallel, t_parallel) = results.values()
    print(f"speed-up {t_serial / t_parallel:.2f}x; identical numbers: {serial.records == parallel.records}")


if __name__ == "__main__":
    main()
