"""Peak memory of one flutter analysis against the loader's estimate (dpflutter.model.resources).

    PYTHONPATH=src python benchmarks/memory_peaks.py                    # the default cases
    PYTHONPATH=src python benchmarks/memory_peaks.py --case 5:100000    # elements:speed_points[:reduced_modes]

Each case runs ``dpflutter.analyze`` on the bundled example with the given number of elements and
airspeeds (case coupled, one propeller), in a fresh process; the peak is that process's maximum
resident set (ru_maxrss) less its resident set after the imports and the model load, so that it
compares with the estimate, which counts the analysis' arrays only. Prints elements, speeds, the
state size N, the estimate, the measured peak (GB) and their ratio. Not a unit test: the figures
are recorded in docs/reliability.md and tests/reliability/test_memory_estimate.py checks the
estimate's formula against them.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
import dpflutter
import dpflutter.analysis.problem as problem
from dpflutter.model.load import model_from_data
from dpflutter.model.resources import basis_modes, memory_estimate, state_size
elements, points, reduced = int(sys.argv[1]), int(sys.argv[2]), sys.argv[4]
data = dpflutter.load_model(sys.argv[3]).model_dump(mode="json")
data["wing"]["elements"] = elements
data["flight"]["speed_points"] = points
data["analysis"]["reduced_modes"] = int(reduced) if reduced.isdigit() else reduced
model = model_from_data(data, check_memory=False)
problem.memory_problem = lambda model: None  # measure what the check would refuse, too
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0
start = time.perf_counter()
result = dpflutter.analyze(model, "coupled")
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0
print(json.dumps({"elements": elements, "points": points, "N": state_size(model, basis_modes(model)),
                  "estimate": memory_estimate(model), "peak": peak - base,
                  "seconds": time.perf_counter() - start,
                  "basis": result.basis.modes if result.basis is not None else None}))
"""

#: elements:speed_points[:reduced_modes] (default auto); the example is 5:146, the largest grid the schema allows has 100000 speeds.
CASES = ("5:146", "30:146", "60:146", "5:2000:full", "30:146:full", "30:2000", "5:10000", "1:100000", "5:100000")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", action="append", help="elements:speed_points (repeatable)")
    args = parser.parse_args()
    example = Path(__file__).resolve().parents[1] / "examples" / "p2006t.yaml"
    print(f"{'E':>4} {'speeds':>7} {'N':>5} {'estimate GB':>11} {'peak GB':>8} {'ratio':>6} {'s':>7} basis")
    for case in args.case or CASES:
        elements, points, reduced = (case + ":auto").split(":")[:3]
        run = subprocess.run([sys.executable, "-c", CHILD, elements, points, str(example), reduced],
                             capture_output=True, text=True, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
        if run.returncode:
            print(case, "failed:", run.stderr.strip().splitlines()[-1:])
            continue
        r = json.loads(run.stdout.strip().splitlines()[-1])
        print(f"{r['elements']:>4} {r['points']:>7} {r['N']:>5} {r['estimate'] / 1e9:>11.3f} {r['peak'] / 1e9:>8.3f} "
              f"{r['estimate'] / r['peak']:>6.2f} {r['seconds']:>7.1f} {r['basis'] or 'full'}", flush=True)


if __name__ == "__main__":
    main()
