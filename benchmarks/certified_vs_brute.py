"""The default critical speed against a brute-force sweep of the full-order matrices, on random variants.

    PYTHONPATH=src python benchmarks/certified_vs_brute.py --seed 1 --count 500 --step 0.25

Families (each variant draws one, from ``numpy.random.default_rng([seed, i])``):
- ``distinct``: the variants of ``benchmarks/fast_vs_full.py`` (P2006T, Goland and HALE wings with
  their stiffness, mass, axes, damping and altitude redrawn, 1-6 propellers, each its own);
- ``identical``: the same with 2-6 identical propellers (one drawn, copied to every position): their
  modes come in near-coincident groups, and mount divergence in pairs of real roots;
- ``stand-in``: a distinct variant with a stiff stand-in for a rigid component (chordwise bending,
  axial or shear stiffness, 1e12-1e15 SI);
- ``hump``: a model of ``tests/data/fast_search/`` (each a graze, hump or exchanged root found by
  earlier runs) with its stiffnesses and masses scaled by 0.97-1.03.
For each, :func:`dpflutter.critical_speeds` (the default path: basis chosen, certified search) is
compared with :func:`brute_force.lowest_onset` (every eigenvalue of the full order on a uniform grid
of ``--step`` m/s from 0 m/s, the first growing speed bisected to 1e-3 m/s). Non-conservative: the
answer above the brute-force onset by more than the speed tolerance, or no answer where it has one.
Below it is allowed (a hump narrower than the step, which the reference misses). Prints one line
per non-conservative variant (its model written to ``--out``) and a table per family.
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import numpy as np
import yaml

import dpflutter

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "reliability"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from brute_force import lowest_onset  # noqa: E402
from fast_vs_full import print_tally, save, variants  # noqa: E402

from dpflutter.analysis import Problem  # noqa: E402

FAMILIES = ("distinct", "identical", "stand-in", "hump")
HUMPS = sorted((ROOT / "tests" / "data" / "fast_search").glob("*.yaml"))
STAND_INS = ("chordwise_bending_stiffness", "axial_stiffness", "shear_stiffness")


def family_variant(family: str, data: dict, rng: np.random.Generator) -> dict:
    """``data`` (a distinct variant) turned into one of ``family``."""
    d = copy.deepcopy(data)
    if family == "identical":
        props = d.get("propellers") or []
        if not props:
            return d
        n = int(rng.choice([2, 2, 3, 4, 6]))
        positions = np.sort(rng.uniform(0.05, 1.0, n))
        d["propellers"] = [{**copy.deepcopy(props[0]), "span_position": float(y)} for y in positions]
    elif family == "stand-in":
        key = STAND_INS[int(rng.integers(len(STAND_INS)))]
        d["wing"][key] = float(10.0 ** rng.uniform(12, 15))
        if key == "shear_stiffness" and d["wing"].get("axial_stiffness") is None:
            d["wing"]["axial_stiffness"] = float(10.0 ** rng.uniform(12, 15))
    elif family == "hump":
        d = yaml.safe_load(HUMPS[int(rng.integers(len(HUMPS)))].read_text())
        w = d["wing"]
        for key in ("bending_stiffness", "torsional_stiffness", "mass_per_length"):
            k = float(rng.uniform(0.97, 1.03))
            w[key] = [x * k for x in w[key]] if isinstance(w[key], list) else w[key] * k
    return d


def compare(model, step: float) -> tuple[float | None, float | None]:
    """(default critical speed, brute-force lowest onset), m/s. The brute force sweeps up to the
    answer plus the tolerance only (up to the top speed without one): above it, no onset could make
    the answer non-conservative, and a truth of None then means none below that."""
    answer = dpflutter.critical_speeds(model)["critical_speed"]
    top = model.flight.speed_range[1]
    if answer is not None:
        top = min(top, answer + model.analysis.speed_tolerance)
    truth = lowest_onset(Problem(model, "coupled", None), top, step)
    return answer, truth


def non_conservative(answer: float | None, truth: float | None, tolerance: float) -> bool:
    """Whether ``answer`` is less safe than ``truth`` by more than ``tolerance`` (m/s)."""
    if truth is None:
        return False
    return answer is None or answer > truth + tolerance


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=100)
    parser.add_argument("--step", type=float, default=0.25, help="m/s, the brute-force grid")
    parser.add_argument("--out", type=Path, default=Path("certified_vs_brute"))
    parser.add_argument("--family", choices=FAMILIES, default=None, help="every variant of this family (default: drawn)")
    args = parser.parse_args()
    tally = {f: {"compared": 0, "refused": 0, "non-conservative": 0, "below": 0, "CPU s": 0.0} for f in FAMILIES}
    for i, _, data, rng in variants(args.seed, args.count):
        family = FAMILIES[int(rng.integers(len(FAMILIES)))]
        family = args.family or family
        try:
            model = dpflutter.Model.model_validate(family_variant(family, data, rng))
        except ValueError:  # pydantic's ValidationError: a variant outside the schema's ranges
            tally[family]["refused"] += 1
            continue
        start = time.process_time()
        answer, truth = compare(model, args.step)
        row = tally[family]
        row["CPU s"] += time.process_time() - start
        row["compared"] += 1
        tolerance = model.analysis.speed_tolerance
        if truth is not None and answer is not None and answer < truth - tolerance:
            row["below"] += 1
        if non_conservative(answer, truth, tolerance):
            row["non-conservative"] += 1
            tag = save(args.out, f"s{args.seed}_{i:05d}_{family}", model)
            print(f"{tag}: answer {answer}, brute force {truth}", flush=True)
    print_tally(tally, "family")


if __name__ == "__main__":
    main()
