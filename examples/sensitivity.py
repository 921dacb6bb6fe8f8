"""Sensitivity of the P2006T critical speeds to the inputs the paper does not give.

    python examples/sensitivity.py > docs/sensitivity-table.md

Each row changes one assumption of examples/p2006t.yaml and re-runs the three cases of the
paper's Table 3. Prints a Markdown table (critical speed in m/s, F = flutter, D = divergence).
"""

from __future__ import annotations

import sys
from pathlib import Path

import dpflutter
from dpflutter.model.schema import Model

EXAMPLE = Path(__file__).with_name("p2006t.yaml")
CASES = ("wing-only", "propellers-only", "coupled")


def variant(base: dict, wing: dict | None = None, prop: dict | None = None) -> Model:
    data = {**base, "wing": {**base["wing"], **(wing or {})}}
    data["propellers"] = [{**p, **(prop or {})} for p in base["propellers"]]
    return Model.model_validate(data)


def main() -> None:
    model = dpflutter.load_model(EXAMPLE)
    base = model.model_dump()
    chord_at_prop = 1.25 + (0.8 - 1.25) * 0.31
    rows = [
        ("baseline (examples/p2006t.yaml)", {}, {}),
        ("wing mass 10 kg/m", {"mass_per_length": 10.0}, {}),
        ("wing mass 30 kg/m", {"mass_per_length": 30.0}, {}),
        ("rotor polar inertia x 0.5 (0.52 kg m^2)", {}, {"rotor_polar_inertia": 0.516}),
        ("rotor polar inertia x 2 (2.06 kg m^2)", {}, {"rotor_polar_inertia": 2.064}),
        ("nacelle as a point mass (inertia 0)", {}, {"nacelle_inertia": 0.0}),
        ("nacelle inertia x 2 (17.3 kg m^2)", {}, {"nacelle_inertia": 17.26}),
        (f"pivot at the leading edge ({0.5 * chord_at_prop:.2f} m ahead of the EA)", {},
         {"pivot_offset_aft": -0.5 * chord_at_prop}),
        ("edgewise EI 20 x flapwise", {"chordwise_bending_stiffness": 1.4e7}, {}),
        ("edgewise EI 100 x flapwise", {"chordwise_bending_stiffness": 7.0e7}, {}),
        ("counter-clockwise rotation", {}, {"rotation": "ccw"}),
        ("10 beam elements", {"elements": 10}, {}),
    ]
    print("| assumption changed | clean wing | propeller only | propeller and wing |")
    print("| --- | --- | --- | --- |")
    for label, wing, prop in rows:
        m = variant(base, wing, prop)
        cells = []
        for case in CASES:
            r = dpflutter.critical_speeds(m, case)
            kind = {"flutter": "F", "divergence": "D", None: "-"}[r["critical_type"]]
            speed = "none" if r["critical_speed"] is None else f"{r['critical_speed']:.1f}"
            flutter = "" if r["flutter_speed"] is None or r["critical_type"] == "flutter" else f" (F {r['flutter_speed']:.1f})"
            cells.append(f"{speed} {kind}{flutter}")
        print(f"| {label} | " + " | ".join(cells) + " |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
