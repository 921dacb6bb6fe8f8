"""Design sensitivities against central differences of the whole analysis, on random model variants.

    PYTHONPATH=src python benchmarks/sensitivities_vs_differences.py --seed 1 --count 60 --out sens_vs_fd/

Issue 11's acceptance checks the bundled P2006T's derivatives (tests/sensitivity/test_design.py);
this draws the random variants of ``benchmarks/fast_vs_full.py`` (P2006T, Goland and HALE wings,
stiffnesses and masses 0.3-3 x, 0-6 propellers, ...) and, for ``--fields`` fields drawn among
each variant's continuous fields, compares :func:`dpflutter.sensitivities` with central
differences of :func:`dpflutter.critical_speeds`, both with a speed tolerance of TIGHT m/s. The
differences take the search of design studies, 3-10 x faster than the full sweep here and equal
to it within the tolerance on thousands of such variants (``benchmarks/fast_vs_full.py``); each
perturbed model chooses its own basis, as a user's runs would.

A derivative agrees when |analytic - numeric| <= 1 % |numeric| + 2 TIGHT / (2 h) (issue 11's 1 %,
plus twice the differences' own resolution, the tolerance over the step: the speeds' rounding
noise, up to rounding / |d Re s/dU|, comes near the tolerance on stiff full-order models), or
when the two differ by less than ELASTICITY_FLOOR as elasticities (a field with no effect). Where the forward and
backward differences disagree by more than KINK_SHARE, and about as much with the steps 2 h (a
curvature's one-sided gap h V'' halves with the step, a kink's stays), a kink or a switch of the
critical root lies within the step: the sensitivities must then report no derivative (a kink at
the design) and one-sided ones that agree with the one-sided differences ("kink: one-sided
agree"). Where the central differences with h and 2 h disagree by more than 1 %, the speed is
too curved for the step (a root near where its pair meets the real axis) and a step h / 10 decides
("agree (small step)"). A switch within the step but not at the design (beyond the tolerance) shows as
"kink: DISAGREE" too: such rows are read one by one, not counted as faults unread. A field at
a bound of its range (a zero damping ratio) is compared from its valid side (:func:`at_a_bound`).
Every disagreement is written to ``--out`` (the model and both answers). Variant ``i`` of seed
``s`` is drawn from ``numpy.random.default_rng([s, i])``. Not a unit test: docs/optimization.md
gives the figures of the runs behind it.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import yaml

import dpflutter
from dpflutter.errors import StudyError
from dpflutter.studies.paths import continuous_fields, with_values
from fast_vs_full import add_option_flags, variants

#: Speed tolerance of both sides (m/s): with a relative step of STEP the differences resolve
#: TIGHT / (2 STEP p) per unit of the field, below 1e-4 of the derivative for speeds above 1 m/s.
TIGHT = 1e-6
#: Relative step of the central differences (of max(|p|, 1), as dpflutter.sensitivity.fields):
#: 0.1 %, small enough that curvature moves a central difference by far less than 1 %, large
#: enough to stay above the tolerance's resolution.
STEP = 1e-3
#: Forward and backward differences that differ by more than this share of the larger one, and by
#: about as much with half the step (a smooth speed's gap h V'' halves), show a kink (or a switch of
#: the critical root) within the step.
KINK_SHARE = 0.05
#: Derivatives that differ by less than this as elasticities (% of the speed per % of the field,
#: the field taken at least one SI unit) agree whatever their ratio: they move the speed by less
#: than 1e-3 % per % of the field. A field with no effect (the HALE's vertical frame offset at 0 on
#: its divergence) is differenced across one build, whose rounding, eps ||A|| / h, reads 2e-4 there.
ELASTICITY_FLOOR = 1e-3
QUANTITIES = ("flutter_speed", "divergence_speed")


def compare(model: dpflutter.Model, path: str) -> list[dict]:
    """One row per quantity of ``path``: analytic and numeric derivatives and the verdict."""
    data = model.model_dump(mode="json")
    try:
        analytic = dpflutter.sensitivities(model, [path])
    except StudyError as error:  # a documented refusal, e.g. a change of the eliminated coordinates
        return [{"path": path, "quantity": q, "verdict": "refused", "why": str(error)} for q in QUANTITIES]
    value = analytic.values[path]
    h = STEP * max(abs(value), 1.0)
    try:  # at +-h and +-2h: a kink's one-sided gap stays as the step halves, a curvature's halves
        runs = {k: dpflutter.critical_speeds(with_values(data, {path: value + k * h})) for k in (-2, -1, 1, 2)}
    except StudyError:
        return at_a_bound(model, path, analytic, h)
    runs[0] = dpflutter.critical_speeds(model)  # the same definition of an onset as the others
    rows = []
    for q in QUANTITIES:
        speeds = {k: r[q] for k, r in runs.items()}
        slope = analytic.slope(path, q)
        row = {"path": path, "quantity": q, "value": value, "speed": speeds[0], "located": analytic.quantity(q),
               "analytic": slope.value, "increase": slope.increase, "decrease": slope.decrease}
        known = [v is not None for v in speeds.values()] + [analytic.quantity(q) is not None]
        if not any(known):
            rows.append(row | {"verdict": "no such onset"})
            continue
        if not all(known):
            rows.append(row | {"verdict": "onset on one side only"})
            continue
        forward, backward = (speeds[1] - speeds[0]) / h, (speeds[0] - speeds[-1]) / h
        central, gap_2h = (speeds[1] - speeds[-1]) / (2 * h), (speeds[2] - speeds[0] - speeds[0] + speeds[-2]) / (2 * h)
        central_2h = (speeds[2] - speeds[-2]) / (4 * h)
        row |= {"numeric": central, "forward": forward, "backward": backward, "numeric_2h": central_2h}
        resolution = TIGHT / (2 * h)
        scale = max(abs(value), 1.0) / speeds[0]  # derivative -> elasticity

        def close(x, y, r=resolution):
            return x is not None and (abs(x - y) <= 0.01 * abs(y) + 2 * r or abs(x - y) * scale <= ELASTICITY_FLOOR)

        gap = forward - backward
        if abs(gap) > KINK_SHARE * max(abs(forward), abs(backward)) + 4 * resolution and abs(gap) > 0.75 * abs(gap_2h):
            ok = slope.value is None and close(slope.increase, forward) and close(slope.decrease, backward)
            row["verdict"] = "kink: one-sided agree" if ok else "kink: DISAGREE"
        elif not close(central_2h, central):
            # the differences have not converged with the step (a speed strongly curved here, e.g. a
            # root near where its pair meets the real axis): a step ten times smaller decides
            small = [dpflutter.critical_speeds(with_values(data, {path: value + k * h / 10}))[q] for k in (1, -1)]
            if None in small:
                row["verdict"] = "onset on one side only"
            else:
                row["numeric_small_step"] = (small[0] - small[1]) / (h / 5)
                fine = close(slope.value, row["numeric_small_step"], 10 * resolution)
                row["verdict"] = "agree (small step)" if fine else "DISAGREE (small step)"
        else:
            row["verdict"] = "agree" if close(slope.value, central) else "DISAGREE"
        rows.append(row)
    return rows


def at_a_bound(model: dpflutter.Model, path: str, analytic, h: float) -> list[dict]:
    """Rows for a field at a bound of its valid range (one side refused by the schema): the
    one-sided second-order difference (-3 V(p) + 4 V(p + h) - V(p + 2 h)) / (2 h) from the valid
    side against the sensitivities' derivative from the inside."""
    data, value = model.model_dump(mode="json"), analytic.values[path]
    for sign in (1.0, -1.0):
        try:
            runs = [dpflutter.critical_speeds(with_values(data, {path: value + sign * k * h})) for k in (1, 2)]
            break
        except StudyError:
            continue
    else:
        return [{"path": path, "quantity": q, "verdict": "at a bound: no valid side"} for q in QUANTITIES]
    here = dpflutter.critical_speeds(model)
    rows = []
    for q in QUANTITIES:
        speeds, slope = [here[q]] + [r[q] for r in runs], analytic.slope(path, q)
        inside = slope.increase if sign > 0 else slope.decrease
        row = {"path": path, "quantity": q, "value": value, "analytic": inside, "side": sign}
        if None in speeds or inside is None:
            rows.append(row | {"verdict": "at a bound: no onset" if all(v is None for v in speeds) else "onset on one side only"})
            continue
        row["numeric"] = sign * (-3 * speeds[0] + 4 * speeds[1] - speeds[2]) / (2 * h)
        agree = abs(inside - row["numeric"]) <= 0.01 * abs(row["numeric"]) + 2 * TIGHT / h
        rows.append(row | {"verdict": "at a bound: agree" if agree else "at a bound: DISAGREE"})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--count", type=int, default=40, help="variants drawn (refused ones included)")
    parser.add_argument("--fields", type=int, default=3, help="fields drawn per variant")
    parser.add_argument("--out", type=Path, default=Path("sens_vs_fd"))
    add_option_flags(parser)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    tally: dict[str, int] = {}
    for i, name, data, rng in variants(args.seed, args.count, args.modified_strip, args.prandtl_glauert):
        data["analysis"]["speed_tolerance"] = TIGHT
        try:
            model = dpflutter.Model.model_validate(data)
        except ValueError:  # pydantic's ValidationError: a variant outside the schema's ranges
            tally["variant outside the schema"] = tally.get("variant outside the schema", 0) + 1
            continue
        fields = continuous_fields(model)
        for path in rng.choice(fields, size=min(args.fields, len(fields)), replace=False):
            for row in compare(model, str(path)):
                tally[row["verdict"]] = tally.get(row["verdict"], 0) + 1
                if "DISAGREE" in row["verdict"] or row["verdict"] == "refused":
                    tag = f"s{args.seed}_{i:05d}_{name}_{row['path']}_{row['quantity']}"
                    (args.out / f"{tag}.yaml").write_text(yaml.safe_dump(model.model_dump(mode="json"), sort_keys=False))  # atomic-ok: a study's scratch output
                    (args.out / f"{tag}.json").write_text(json.dumps(row, indent=1, default=float))  # atomic-ok: a study's scratch output
                    print(f"{tag}: {row}", flush=True)
    for verdict, count in sorted(tally.items()):
        print(f"{verdict:<24} {count:>6}")


if __name__ == "__main__":
    main()
