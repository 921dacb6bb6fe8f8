"""Validation and convergence tables of ``wing.aerodynamic_model: doublet-lattice`` (docs/validation.md).

    PYTHONPATH=src python benchmarks/doublet_lattice.py lattice     # flutter speed against the lattice
    PYTHONPATH=src python benchmarks/doublet_lattice.py sampling    # against frequencies and lag poles
    PYTHONPATH=src python benchmarks/doublet_lattice.py table3      # the paper's Table 3, strip beside lattice
    PYTHONPATH=src python benchmarks/doublet_lattice.py cost        # whole `dpflutter flutter` processes

The tables are cached as usual (``DPFLUTTER_CACHE_DIR``, default the XDG cache folder), so a
second run costs the eigenvalue searches only; ``cost`` uses an empty temporary folder for its
empty-cache runs. Critical speeds in m/s: F flutter (frequency in Hz), D divergence.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from functools import partial
from pathlib import Path
from unittest import mock

import numpy as np

import dpflutter
from dpflutter.aero import lattice_tables as tables
from dpflutter.coupling.system import build_system, wing_lattice, wing_structure
from dpflutter.model.schema import Model

ROOT = Path(__file__).resolve().parents[1]
WINGS = [  # (label, file, flight changes, case)
    ("Goland, SHARPy data, rho 1.02", ROOT / "tests/data/goland_sharpy.yaml", {}, "wing-only"),
    ("HALE (Patil et al. 2001)", ROOT / "examples/hale.yaml", {}, "wing-only"),
    ("P2006T, wing-only", ROOT / "examples/p2006t.yaml", {}, "wing-only"),
    ("P2006T, coupled", ROOT / "examples/p2006t.yaml", {}, "coupled"),
]
LATTICES = [(1, 4), (1, 6), (2, 6), (2, 8), (3, 8), (3, 12)]  # (spanwise per volume, chordwise)


def variant(path: Path, wing: dict | None = None, flight: dict | None = None) -> Model:
    data = dpflutter.load_model(path).model_dump()
    data["wing"].update({"aerodynamic_model": "doublet-lattice"} if wing is None else wing)
    data["flight"].update(flight or {})
    return Model.model_validate(data)


def cell(model: Model, case: str) -> tuple[str, float | None]:
    """The critical speed's text and the flutter speed (m/s, None without flutter)."""
    r = dpflutter.analyze(model, case)
    c, f = r.critical, r.flutter
    if c is None:
        return "none", None
    text = f"{c.speed:.2f} {c.kind[0].upper()}"
    if f is not None:
        text += f" ({f.frequency_hz:.2f} Hz)" if f is c else f", F {f.speed:.2f} ({f.frequency_hz:.2f} Hz)"
    return text, None if f is None else f.speed


def lattice_table() -> None:
    print("| wing, case | " + " | ".join(f"{s} x {c}" for s, c in LATTICES) + " |")
    print("| --- " * (len(LATTICES) + 1) + "|")
    for label, path, flight, case in WINGS:
        cells = [cell(variant(path, {"aerodynamic_model": "doublet-lattice", "lattice": {"spanwise": s, "chordwise": c}}, flight), case)
                 for s, c in LATTICES]
        finest = cells[-1][1]
        out = [text + ("" if speed is None or finest is None else f" [{100 * (speed / finest - 1):+.2f} %]") for text, speed in cells]
        print(f"| {label} | " + " | ".join(out) + " |")


SAMPLINGS = [  # (label, reduced frequencies, lags)
    ("k <= 2, 10 samples, 3 lags (default)", tables.REDUCED_FREQUENCIES, 3),
    ("k <= 2, 10 samples, 2 lags", tables.REDUCED_FREQUENCIES, 2),
    ("k <= 2, 10 samples, 4 lags", tables.REDUCED_FREQUENCIES, 4),
    ("k <= 2, 16 samples, 3 lags", tuple(2.0 * (n / 15) ** 2 for n in range(16)), 3),
    ("k <= 1, 10 samples, 3 lags", tuple(1.0 * (n / 9) ** 2 for n in range(10)), 3),
    ("k <= 4, 14 samples, 3 lags", tuple(4.0 * (n / 13) ** 2 for n in range(14)), 3),
]


def sampling_table() -> None:
    print("| sampling | " + " | ".join(label for label, *_ in WINGS) + " |")
    print("| --- " * (len(WINGS) + 1) + "|")
    for name, frequencies, lags in SAMPLINGS:
        fit = partial(tables.lattice_fit, frequencies=frequencies, lags=lags)
        out = []
        for label, path, flight, case in WINGS:
            model = variant(path, None, flight)
            error = fit(wing_lattice(wing_structure(model.wing)), 0.0).error
            with mock.patch("dpflutter.coupling.system.lattice_fit", fit), mock.patch("dpflutter.coupling.system.LAGS", lags):
                text, _ = cell(model, case)
            out.append(f"{text}; fit {100 * error:.1f} %")
        print(f"| {name} | " + " | ".join(out) + " |")


def both(model: Model, case: str) -> str:
    """Divergence and flutter speeds (m/s) of ``model``, the critical one in bold."""
    r = dpflutter.analyze(model, case)
    parts = [(o, f"{o.speed:.1f} {o.kind[0].upper()}") for o in (r.divergence, r.flutter) if o is not None]
    return " (".join(f"**{t}**" if o is r.critical else t for o, t in parts) + (")" if len(parts) == 2 else "")


def table3() -> None:
    path = ROOT / "examples/p2006t.yaml"
    pg = {"compressibility": "prandtl-glauert"}
    print("| case | paper | strip | doublet lattice | doublet lattice + Prandtl-Glauert |")
    print("| --- | --- | --- | --- | --- |")
    for case, paper in (("wing-only", "149 m/s"), ("propellers-only", "225 m/s"), ("coupled", "160 m/s")):
        cells = [both(variant(path, {}), case), both(variant(path), case), both(variant(path, None, pg), case)]
        print(f"| {case} | {paper} | " + " | ".join(cells) + " |")


def process_seconds(args: list[str], env: dict) -> tuple[float, float]:
    """(wall, CPU) seconds of one child process running ``dpflutter`` with ``args``."""
    start, before = time.perf_counter(), os.times()
    subprocess.run([sys.executable, "-m", "dpflutter", *args], check=True, env=env, stdout=subprocess.DEVNULL)
    after = os.times()
    return time.perf_counter() - start, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def cost(repeat: int = 3) -> None:
    source = (ROOT / "examples/p2006t.yaml").read_text()
    with tempfile.TemporaryDirectory() as folder:
        lattice_file = Path(folder) / "p2006t_dlm.yaml"
        lattice_file.write_text(source.replace("  lift_curve_slope: 6.283185", "  aerodynamic_model: doublet-lattice\n  lift_curve_slope: 6.283185"))
        env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
        runs = {"strip": [], "lattice, cached": [], "lattice, empty cache": []}
        for i in range(repeat):
            cache = Path(folder) / f"cache{i}"
            env["DPFLUTTER_CACHE_DIR"] = str(cache)
            runs["lattice, empty cache"].append(process_seconds(["flutter", str(lattice_file)], env))
            runs["lattice, cached"].append(process_seconds(["flutter", str(lattice_file)], env))
            runs["strip"].append(process_seconds(["flutter", str(ROOT / "examples/p2006t.yaml")], env))
        model = dpflutter.load_model(lattice_file)
    lattice = wing_lattice(wing_structure(model.wing))
    system = build_system(model)
    print(f"P2006T lattice: {lattice.size} panels on the half-wing ({lattice.nodes} volumes x {lattice.spanwise} x "
          f"{lattice.chordwise}), {2 * lattice.size} with the image; load {os.getloadavg()[0]:.2f}; best of {repeat}")
    strip = build_system(dpflutter.load_model(ROOT / "examples/p2006t.yaml"))
    for name, s in (("lattice", system), ("strip", strip)):
        print(f"full state, {name}: {2 * s.n + s.n_lag} ({s.n} coordinates, {s.n_lag} lag states)")
    best = {name: min(times) for name, times in runs.items()}
    for name, (wall, cpu) in best.items():
        print(f"{name:22s} wall {wall:6.2f} s  CPU {cpu:6.2f} s  ratio to strip {wall / best['strip'][0]:.2f}")


def main() -> None:
    {"lattice": lattice_table, "sampling": sampling_table, "table3": table3, "cost": cost}[sys.argv[1]]()


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    main()
