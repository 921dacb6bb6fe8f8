"""The fast critical-speed search against the full sweep on random model variants.

    PYTHONPATH=src python benchmarks/fast_vs_full.py --seed 11 --count 500 --out fast_vs_full/

Each variant is one of the bundled P2006T, Goland and HALE models with its wing's stiffnesses and
mass scaled by 0.3-3 x (log-uniform), the elastic axis, centre of gravity, inertia, structural
damping and altitude (or density) redrawn, and 1-6 copies of its propeller (a scaled P2006T
propeller on half of the wings that have none) at random span positions, each with its own
masses, frequencies, offsets, advance ratio and sense of rotation. Variants the schema refuses
are skipped. For each, :func:`dpflutter.critical_speeds` (the search behind studies) is compared
with :func:`dpflutter.analyze` (every sweep speed): a disagreement is another critical type, a
speed one finds and the other not, or speeds further apart than the model's speed tolerance.
Every disagreement is written to ``--out`` as a model file (YAML) beside both answers (JSON).
Variant ``i`` of seed ``s`` is drawn from ``numpy.random.default_rng([s, i])``: a run is
reproducible. Not a unit test: docs/performance.md ("Known limits of the fast search") gives the
figures of the runs behind it, and tests/data/fast_search/ holds what they found.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
from pathlib import Path

import numpy as np
import yaml

import dpflutter

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
BASES = ("p2006t", "goland", "hale")
KEYS = ("critical_speed", "critical_type", "flutter_speed", "divergence_speed")


def factor(rng: np.random.Generator, lo: float = 0.3, hi: float = 3.0) -> float:
    """A log-uniform factor in [lo, hi]."""
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def scaled(value, k: float):
    return [x * k for x in value] if isinstance(value, list) else value * k


def variant(base: dict, template: dict, rng: np.random.Generator) -> dict:
    """A random variant (model data) of ``base`` (``model_dump(mode="json")``); template: a propeller's data."""
    d = copy.deepcopy(base)
    w, fl = d["wing"], d["flight"]
    for key in ("torsional_stiffness", "bending_stiffness", "mass_per_length"):
        w[key] = scaled(w[key], factor(rng))
    if w.get("chordwise_bending_stiffness") is not None and rng.random() < 0.5:
        w["chordwise_bending_stiffness"] = scaled(w["chordwise_bending_stiffness"], factor(rng))
    if rng.random() < 0.7:
        w["elastic_axis"] = float(rng.uniform(0.2, 0.6))
    if rng.random() < 0.7:
        w["center_of_gravity"] = float(np.clip(w["elastic_axis"] + rng.uniform(-0.15, 0.25), 0.0, 1.0))
    if w.get("radius_of_gyration") is not None:
        offset = abs(w["center_of_gravity"] - w["elastic_axis"])
        w["radius_of_gyration"] = float(max(offset + 0.01, w["radius_of_gyration"] * factor(rng, 0.5, 2.0)))
    if w.get("torsional_inertia") is not None:
        w["torsional_inertia"] = scaled(w["torsional_inertia"], factor(rng))
    if rng.random() < 0.2:
        w["structural_damping"] = float(rng.uniform(0.0, 0.04))
    if fl.get("altitude") is not None:
        fl["altitude"] = float(rng.uniform(-500, 12000))
    elif fl.get("density") is not None:
        fl["density"] = float(fl["density"] * factor(rng, 0.3, 1.5))
    own = (d.get("propellers") or [None])[0]
    if own is None and rng.random() < 0.5:  # a P2006T propeller, its masses scaled to the wing's
        own = copy.deepcopy(template)
        mass = w["mass_per_length"][0] if isinstance(w["mass_per_length"], list) else w["mass_per_length"]
        ratio = mass * w["semi_span"] / (20.0 * 5.7)
        own["rotor_mass"] *= ratio
        own["nacelle_mass"] *= ratio
        own["pitch_frequency"] = own["yaw_frequency"] = float(rng.uniform(3, 15))
    d["propellers"] = [] if own is None else _propellers(own, rng)
    return d


def _propellers(p0: dict, rng: np.random.Generator) -> list[dict]:
    n = int(rng.choice([1, 1, 2, 3, 4, 6]))
    size = 1.0 if n <= 2 else 1.0 / math.sqrt(n / 2)
    out = []
    for position in np.sort(rng.uniform(0.05, 1.0, n)):
        p = copy.deepcopy(p0)
        p["span_position"] = float(position)
        p["rotor_mass"] = float(p["rotor_mass"] / n * factor(rng))
        p["nacelle_mass"] = float(p["nacelle_mass"] / n * factor(rng))
        p["diameter"], p["blade_chord"] = float(p["diameter"] * size), float(p["blade_chord"] * size)
        p["pitch_frequency"] = float(p["pitch_frequency"] * factor(rng))
        p["yaw_frequency"] = float(p["yaw_frequency"] * factor(rng))
        if rng.random() < 0.5:
            p["pivot_offset_aft"], p["pivot_offset_up"] = float(rng.uniform(-0.5, 0.5)), float(rng.uniform(-0.3, 0.3))
        if rng.random() < 0.3:
            p["rotor_cg"], p["nacelle_cg"] = float(p["rotor_cg"] * factor(rng, 0.5, 2)), float(p["nacelle_cg"] * factor(rng, 0.5, 2))
        if rng.random() < 0.3 and p.get("advance_ratio") is not None:
            p["advance_ratio"] = float(p["advance_ratio"] * factor(rng, 0.5, 2))
        if rng.random() < 0.3:
            p["rotation"] = str(rng.choice(["cw", "ccw"]))
        out.append(p)
    return out


def variants(seed: int, count: int, modified_strip: bool = False, prandtl_glauert: bool = False):
    """(i, base name, variant data, its generator) for the variants 0..count-1 of ``seed``: variant
    i is drawn from ``numpy.random.default_rng([seed, i])``, which the caller may draw on from.
    modified_strip, prandtl_glauert: every variant with that option, set after the draws (the
    same variants as without)."""
    bases = {name: dpflutter.load_model(EXAMPLES / f"{name}.yaml").model_dump(mode="json") for name in BASES}
    template = bases["p2006t"]["propellers"][0]
    for i in range(count):
        rng = np.random.default_rng([seed, i])
        name = BASES[int(rng.integers(len(BASES)))]
        data = variant(bases[name], template, rng)
        if modified_strip:
            data["wing"]["aerodynamic_model"] = "modified-strip"
        if prandtl_glauert:
            data["flight"]["compressibility"] = "prandtl-glauert"
        yield i, name, data, rng


def add_option_flags(parser: argparse.ArgumentParser) -> None:
    """The --modified-strip and --prandtl-glauert flags of :func:`variants`."""
    parser.add_argument("--modified-strip", action="store_true", help="every variant with wing.aerodynamic_model: modified-strip")
    parser.add_argument("--prandtl-glauert", action="store_true", help="every variant with flight.compressibility: prandtl-glauert")


def differences(fast: dict, full: dict, tolerance: float) -> list[str]:
    """What differs between two answers (:data:`KEYS`), speeds in m/s."""
    out = ["critical_type"] if fast["critical_type"] != full["critical_type"] else []
    for key in ("critical_speed", "flutter_speed", "divergence_speed"):
        a, b = fast[key], full[key]
        if (a is None) != (b is None):
            out.append(f"{key}: one is None")
        elif a is not None and abs(a - b) > tolerance:
            out.append(f"{key}: {a - b:+.3f} m/s")
    return out


def save(folder: Path, tag: str, model: dpflutter.Model) -> str:
    """Write ``model`` to ``folder/tag.yaml`` (made if missing); returns ``tag``."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{tag}.yaml").write_text(yaml.safe_dump(model.model_dump(mode="json"), sort_keys=False))  # atomic-ok: a study's scratch output
    return tag


def print_tally(tally: dict[str, dict[str, float]], label: str) -> None:
    """``tally`` (row name -> {column: count or seconds}) as a table, columns in the rows' order."""
    columns = list(next(iter(tally.values())))
    first = max(len(label), *map(len, tally)) + 1
    print(f"{label:<{first}}" + "".join(f" {c:>{len(c) + 1}}" for c in columns))
    for name, row in tally.items():
        print(f"{name:<{first}}" + "".join(f" {row[c]:>{len(c) + 1}.0f}" for c in columns))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--count", type=int, default=200, help="variants drawn (refused ones included)")
    parser.add_argument("--out", type=Path, default=Path("fast_vs_full"))
    add_option_flags(parser)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    tally = {name: {"compared": 0, "refused": 0, "disagree": 0} for name in BASES}
    for i, name, data, _ in variants(args.seed, args.count, args.modified_strip, args.prandtl_glauert):
        try:
            model = dpflutter.Model.model_validate(data)
        except ValueError:  # pydantic's ValidationError: a variant outside the schema's ranges
            tally[name]["refused"] += 1
            continue
        fast, full = dpflutter.critical_speeds(model), dpflutter.analyze(model, "coupled").summary()
        fast, full = ({k: answer[k] for k in KEYS} for answer in (fast, full))
        tally[name]["compared"] += 1
        found = differences(fast, full, model.analysis.speed_tolerance + 1e-6)
        if found:
            tally[name]["disagree"] += 1
            tag = save(args.out, f"s{args.seed}_{i:05d}_{name}", model)
            (args.out / f"{tag}.json").write_text(json.dumps({"fast": fast, "full": full, "differences": found}, indent=1, default=float))  # atomic-ok: a study's scratch output
            print(f"{tag}: {'; '.join(found)}", flush=True)
    print_tally(tally, "model")


if __name__ == "__main__":
    main()
