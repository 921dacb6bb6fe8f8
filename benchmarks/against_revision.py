"""The default path's cost against an earlier revision of the code, both in one process, paired.

    PYTHONPATH=src python benchmarks/against_revision.py --baseline 1fd38b6 --pairs 10

A shared or virtual machine changes its speed by tens of per cent over seconds, so two timings
taken minutes apart in two processes cannot resolve a 10 % difference. Here the baseline
revision's ``src/dpflutter`` is exported (``git archive``) into a temporary folder as the package
``dpflutter_baseline`` and imported beside the working tree's ``dpflutter``; each case is then
timed as adjacent pairs of calls (baseline and current, alternating which goes first), and the
ratio of each pair is taken. The median of the pair ratios (with its quartiles) is the figure:
a slow spell slows both calls of a pair alike. CPU time, one BLAS thread.

Cases: those of ``benchmarks/run.py`` (``wing-only``, ``coupled``, ``dp6``, ``dp16``, ``goland``:
:func:`dpflutter.analyze` each) and its design study (:func:`dpflutter.critical_speeds` on 40
random configurations, per configuration).
"""

from __future__ import annotations

import argparse
import importlib
import io
import json
import re
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import run as R  # noqa: E402

import dpflutter  # noqa: E402
from dpflutter.solve.threads import one_blas_thread  # noqa: E402

NAME = "dpflutter_baseline"
STUDY_CONFIGURATIONS = 40


def baseline_package(revision: str, folder: Path):
    """The package of ``revision``, exported into ``folder`` and imported as :data:`NAME`."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", revision, "src/dpflutter"],
                             check=True, capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        tar.extractall(folder, **({"filter": "data"} if hasattr(tarfile, "data_filter") else {}))
    package = folder / NAME
    (folder / "src" / "dpflutter").rename(package)
    imports = re.compile(r"\bdpflutter\b(?=\.|\s+import|$)", re.MULTILINE)
    for path in package.rglob("*.py"):
        path.write_text(imports.sub(NAME, path.read_text()))
    sys.path.insert(0, str(folder))
    return importlib.import_module(NAME)


def cases(package) -> dict:
    """Each case as a call of ``package``'s own functions on its own models."""
    model = package.load_model(R.EXAMPLE)
    goland = package.load_model(R.GOLAND)
    dp6, dp16 = R.distributed(model, 6), R.distributed(model, 16)
    study = [R.study_model(model, row) for row in R.study_parameters(STUDY_CONFIGURATIONS)]
    return {
        "wing-only": lambda: package.analyze(model, "wing-only"),
        "coupled": lambda: package.analyze(model, "coupled"),
        "dp6": lambda: package.analyze(dp6, "coupled"),
        "dp16": lambda: package.analyze(dp16, "coupled"),
        "goland": lambda: package.analyze(goland, "coupled"),
        "study": lambda: [package.critical_speeds(m) for m in study],
    }


def cpu_seconds(call) -> float:
    start = time.process_time()
    call()
    return time.process_time() - start


def paired(current, baseline, pairs: int) -> dict:
    """Median and quartiles of the pair ratios current / baseline, and each side's fastest call (s)."""
    current(), baseline()  # warm: imports, caches
    ratios, times = [], {"current": [], "baseline": []}
    for i in range(pairs):
        order = (("current", current), ("baseline", baseline)) if i % 2 else (("baseline", baseline), ("current", current))
        pair = {side: cpu_seconds(call) for side, call in order}
        ratios.append(pair["current"] / pair["baseline"])
        for side, seconds in pair.items():
            times[side].append(seconds)
    quartiles = statistics.quantiles(ratios, n=4)
    return {"ratio": statistics.median(ratios), "quartiles": [quartiles[0], quartiles[2]],
            "current_s": min(times["current"]), "baseline_s": min(times["baseline"])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", required=True, help="a git revision of this repository")
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder, one_blas_thread():
        ours, theirs = cases(dpflutter), cases(baseline_package(args.baseline, Path(folder)))
        report = {name: paired(ours[name], theirs[name], args.pairs) for name in ours}
    if args.json:
        print(json.dumps({"baseline": args.baseline, "pairs": args.pairs, "cases": report}, indent=2))
        return
    print(f"current against {args.baseline}, {args.pairs} pairs (CPU time; study: per configuration)")
    print(f"{'case':10s} {'ratio':>6s} {'quartiles':>13s} {'current ms':>11s} {'baseline ms':>12s}")
    for name, r in report.items():
        per = STUDY_CONFIGURATIONS if name == "study" else 1
        print(f"{name:10s} {r['ratio']:6.3f} {r['quartiles'][0]:6.3f}-{r['quartiles'][1]:.3f} "
              f"{r['current_s'] / per * 1e3:11.1f} {r['baseline_s'] / per * 1e3:12.1f}")


if __name__ == "__main__":
    main()
