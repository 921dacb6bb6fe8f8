"""Strip theory against the modified strip analysis and the doublet lattice on the Goland, HALE and P2006T wings.

    python examples/modified_strip.py          # the flutter tables of docs/validation.md

Columns (critical speed, m/s; F flutter, D divergence; flutter frequency in brackets, Hz):

- ``strip``: the paper's model;
- ``modified``: ``wing.aerodynamic_model: modified-strip`` (docs/theory.md sec. 3.1);
- ``modified 64x16``: the same with a lattice of twice the panels in each direction (lattice
  convergence of the flutter result);
- ``doublet lattice``: ``wing.aerodynamic_model: doublet-lattice`` (docs/theory.md sec. 3.3),
  the 3-D unsteady reference of the same wing;
- ``modified + PG``: with ``flight.compressibility: prandtl-glauert`` (speed of sound: ISA at
  the altitude whose density the model uses).
"""

from __future__ import annotations

from pathlib import Path
from unittest import mock

from scipy.optimize import brentq

import dpflutter
from dpflutter.aero import lifting_surface
from dpflutter.model.atmosphere import density, speed_of_sound
from dpflutter.model.schema import Model

HERE = Path(__file__).parent
WINGS = [  # (label, file, flight changes, cases)
    ("Goland, rho 1.225 (Goland 1945)", "goland.yaml", {"density": 1.225, "speed_range": [0, 250], "speed_points": 251}, ("wing-only",)),
    ("Goland, rho 1.02 (SHARPy UVLM case)", "goland.yaml", {"density": 1.02, "speed_range": [0, 250], "speed_points": 251}, ("wing-only",)),
    ("HALE, rho 0.0889 (Patil et al. 2001)", "hale.yaml", {}, ("wing-only",)),
    ("P2006T", "p2006t.yaml", {}, ("wing-only", "propellers-only", "coupled")),
]


def variant(path: Path, wing: dict | None = None, flight: dict | None = None) -> Model:
    data = dpflutter.load_model(path).model_dump()
    data["wing"].update(wing or {})
    data["flight"].update(flight or {})
    return Model.model_validate(data)


def isa_speed_of_sound_at_density(rho: float) -> float:
    """Speed of sound (m/s) at the ISA altitude whose density is ``rho``."""
    return speed_of_sound(brentq(lambda h: density(h) - rho, -500.0, 20000.0))


def cell(model: Model, case: str) -> str:
    r = dpflutter.analyze(model, case)
    c = r.critical
    if c is None:
        return "none"
    text = f"{c.speed:.1f} {c.kind[0].upper()}"
    f = r.flutter
    if f is not None:
        text += f" ({f.frequency_hz:.2f} Hz)" if f is c else f", F {f.speed:.1f} ({f.frequency_hz:.2f} Hz)"
    return text


def row(path: Path, flight: dict, case: str) -> list[str]:
    modified = {"aerodynamic_model": "modified-strip"}
    out = [cell(variant(path, None, flight), case), cell(variant(path, modified, flight), case)]
    fine = lifting_surface.steady_loading

    def fine_lattice(planform, mach=0.0):
        return fine(planform, mach, 2 * lifting_surface.SPANWISE, 2 * lifting_surface.CHORDWISE)

    with mock.patch("dpflutter.coupling.system.steady_loading", fine_lattice):
        out.append(cell(variant(path, modified, flight), case))
    out.append(cell(variant(path, {"aerodynamic_model": "doublet-lattice"}, flight), case))
    compressible = {"compressibility": "prandtl-glauert", **flight}
    if "density" in flight:
        compressible["speed_of_sound"] = round(isa_speed_of_sound_at_density(flight["density"]), 1)
    elif "density" in dpflutter.load_model(path).flight.model_fields_set:
        compressible["speed_of_sound"] = round(isa_speed_of_sound_at_density(dpflutter.load_model(path).flight.density), 1)
    out.append(cell(variant(path, modified, compressible), case))
    return out


def main() -> None:
    print("| wing, case | strip | modified | modified 64x16 | doublet lattice | modified + PG |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, name, flight, cases in WINGS:
        for case in cases:
            print(f"| {label}, {case} | " + " | ".join(row(HERE / name, flight, case)) + " |")


if __name__ == "__main__":
    main()
