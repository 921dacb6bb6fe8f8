"""Cost of design sensitivities against one critical-speed search (issue 11: at most 1 + 0.1 N searches).

    PYTHONPATH=src python benchmarks/sensitivities.py            # table on stdout
    PYTHONPATH=src python benchmarks/sensitivities.py --json     # machine-readable

For the bundled P2006T (coupled) and the six-propeller layout of ``benchmarks/run.py``
(:func:`distributed`), times :func:`dpflutter.sensitivities` for the first N of the model's
continuous fields (:func:`dpflutter.studies.paths.continuous_fields`: wing, propeller and flight
fields, 1 to all) against :func:`dpflutter.critical_speeds`, the critical-speed search of a
design study. Both run on a new design each time ("cold": the wing-structure and propeller-part
caches are cleared first, as for every new configuration of a study or an optimisation) and,
separately, on a design already seen ("warm"). Times are this process's CPU seconds
(``time.process_time``, one BLAS thread), so that time the shared machine gives to other
processes is not counted; the calls are interleaved in one process and the best of ``--repeat``
rounds is kept, so that what load remains (caches, clock frequency) cancels in the ratios.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import json
import sys
import time
from pathlib import Path

import dpflutter
from dpflutter.studies.paths import continuous_fields

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run import EXAMPLE, distributed, timed  # noqa: E402  (the benchmark layouts live in run.py)

#: This process's CPU seconds (not wall): the ratios compare work, not the machine's other load.
CLOCK = time.process_time


def measure(model: dpflutter.Model, counts: list[int], repeat: int, cold: bool) -> list[dict]:
    """Best-of-``repeat`` seconds of the search and of sensitivities for each N, interleaved."""
    fields = continuous_fields(model)
    counts = sorted({min(n, len(fields)) for n in counts})
    search = [float("inf")]
    sens = {n: float("inf") for n in counts}
    for _ in range(repeat):
        search[0] = min(search[0], timed(lambda: dpflutter.critical_speeds(model), cold, CLOCK))
        for n in counts:
            sens[n] = min(sens[n], timed(lambda: dpflutter.sensitivities(model, fields[:n]), cold, CLOCK))
    return [
        {"fields": n, "search_seconds": search[0], "sensitivities_seconds": sens[n],
         "ratio": sens[n] / search[0], "budget": 1 + 0.1 * n, "within_budget": sens[n] / search[0] <= 1 + 0.1 * n}
        for n in counts
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=11)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    base = dpflutter.load_model(EXAMPLE)
    load = os.getloadavg()
    report = {"clock": "process CPU seconds", "load_average_before": load, "cases": []}
    for name, model in (("coupled", base), ("dp6", distributed(base, 6))):
        for cold in (True, False):
            rows = measure(model, [1, 2, 4, 8, 16, 1000], args.repeat, cold)
            report["cases"].append({"case": name, "cold": cold, "rows": rows})
    report["load_average_after"] = os.getloadavg()
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"CPU seconds of this process, best of {args.repeat}; load average before {load[0]:.2f}, after {report['load_average_after'][0]:.2f}")
    print(f"{'case':<8} {'design':<5} {'N':>4} {'search s':>9} {'sens s':>9} {'ratio':>7} {'budget':>7}")
    for case in report["cases"]:
        for r in case["rows"]:
            print(f"{case['case']:<8} {'cold' if case['cold'] else 'warm':<5} {r['fields']:>4} {r['search_seconds']:>9.4f} "
                  f"{r['sensitivities_seconds']:>9.4f} {r['ratio']:>7.2f} {r['budget']:>7.1f}{'' if r['within_budget'] else '  OVER'}")


if __name__ == "__main__":
    main()
