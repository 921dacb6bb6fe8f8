"""Softest engine mounts of a six-propeller wing that keep it free of flutter and divergence up to a required speed.

    pip install ".[mdo]"
    python examples/optimize.py                       # one line per SLSQP iteration on stderr, then the result
    python examples/optimize.py --json result.json    # also the optimum as JSON
    python examples/optimize.py --figure docs/figures/optimization_history.png   # and the history figure

The wing is the bundled P2006T with its propeller replaced by six scaled copies, evenly along the
span (``dpflutter layouts``' uniform layout: same total disc area, masses and lengths scaled as in
the paper's Figs. 8-9). Its mounts (7 Hz pitch and yaw, Table 2) let it whirl-flutter at 125.6 m/s.
Design variables: one non-rotating mount frequency per propeller, its pitch and yaw frequency
alike (6 variables, 3-12 Hz, start 10 Hz). Objective:
the total mount stiffness sum(K_theta + K_psi), K = I_n (2 pi f)^2 (the softest mounts isolate
the motors' vibration best and weigh least). Constraint: the KS aggregate of the damping of every
root up to the required speed (:class:`dpflutter.mdo.FlutterComponent`) <= 0, i.e. no flutter and
no divergence up to it. Optimiser: OpenMDAO's ScipyOptimizeDriver, SLSQP, with the component's
analytic partials. The optimum is then checked by an independent analysis: ``dpflutter flutter``
on the optimal model file (the full sweep, every crossing).

REQUIRED_SPEED (ASSUMED, a requirement of this example, not of the paper): 135 m/s true airspeed
at the model's 2440 m, about 1.2 times the dive speed of a light twin of this class (flutter
certification asks for freedom from flutter up to 1.2 V_D), and below the wing's own divergence
speed (148 m/s), which no mount can raise.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import openmdao.api as om
import yaml

import dpflutter
from dpflutter.coupling.propeller import pylon_inertia
from dpflutter.mdo import FlutterComponent, input_name
from dpflutter.solve.threads import one_blas_thread
from dpflutter.studies.layouts import layout_model
from dpflutter.studies.paths import apply_changes, validated, with_values

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "p2006t.yaml"
ENGINES = 6
REQUIRED_SPEED = 135.0  # m/s, see the module docstring
BOUNDS = (3.0, 12.0)  # Hz, non-rotating mount frequencies: soft elastomer to stiff metal mounts
START = 10.0  # Hz, a feasible start (whirl flutter above the divergence speed)
KS_POINTS = 51  # speeds of the damping constraint: 2.5 m/s steps from 10 m/s to the required speed (a
#               # constraint on a grid lets a mild flutter hump hide between its speeds: keep it fine)
KS_RHO = 1.0e4  # KS exceeds the largest damping by ln(n_near) / rho ~ 4e-4 (n_near ~ 50 near-equal terms)
#: Band of the damping constraint (Hz): the modes that can go unstable below the required speed,
#: the whirl modes (below the highest mount frequency allowed) and the wing's first bending; left
#: out (with a 25 % taper): the wing's edgewise bending (16.5-19.4 Hz), which strip theory does not damp.
KS_BAND = 12.5
FIGURE = ROOT / "docs" / "figures" / "optimization_history.png"


def design_fields(engines: int) -> list[str]:
    """The model fields the design variables set: each mount's pitch and yaw frequency."""
    return [f"propellers[{i}].{axis}_frequency" for i in range(engines) for axis in ("pitch", "yaw")]


def build(model: dpflutter.Model) -> tuple[om.Problem, list[str], dict]:
    """The OpenMDAO problem: one isotropic mount frequency per propeller (its pitch and yaw
    frequencies, two inputs of the flutter component fed by one design variable) -> the flutter
    component's damping constraint and the total mount stiffness."""
    engines = len(model.propellers)
    fields = design_fields(engines)
    prob = om.Problem(reports=False)
    design = prob.model.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
    for i in range(engines):
        design.add_output(f"f{i}", val=model.propellers[i].pitch_frequency, units="Hz")
    variable = {f: f"f{int(f.split('[')[1].split(']')[0])}" for f in fields}
    prob.model.add_subsystem(
        "flutter",
        LoggedFlutter(model=model, inputs=fields, required_speed=REQUIRED_SPEED, ks_points=KS_POINTS, ks_rho=KS_RHO,
                      ks_band=KS_BAND),
        promotes_inputs=[(input_name(f), variable[f]) for f in fields], promotes_outputs=["*"],
    )
    # K_theta + K_psi = 2 I_n (2 pi f)^2 per mount, kN m/rad
    terms = " + ".join(f"{2 * pylon_inertia(p) * (2 * np.pi) ** 2 * 1e-3:.10g} * f{i}**2" for i, p in enumerate(model.propellers))
    prob.model.add_subsystem("stiffness", om.ExecComp(f"mount_stiffness = {terms}", mount_stiffness={"units": "kN*m/rad"},
                                                      **{f"f{i}": {"units": "Hz"} for i in range(engines)}), promotes=["*"])
    for i in range(engines):
        prob.model.add_design_var(f"f{i}", lower=BOUNDS[0], upper=BOUNDS[1], units="Hz")
    prob.model.add_objective("mount_stiffness", ref=10.0)
    prob.model.add_constraint("damping_ks", upper=0.0, ref=1e-3)
    prob.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-6, maxiter=100, disp=False)
    return prob, fields, variable


class LoggedFlutter(FlutterComponent):
    """The flutter component, keeping its outputs at every design the driver evaluates and
    printing one line per SLSQP iteration on stderr (the run takes about a minute)."""

    def initialize(self):
        super().initialize()
        self.history: list[dict] = []
        self.started = time.perf_counter()

    def compute(self, inputs, outputs):
        super().compute(inputs, outputs)
        self.history.append({k: float(outputs[k][0]) for k in ("damping_ks", "critical_speed", "flutter_speed")}
                            | {"frequencies": [float(v[0]) for v in inputs.values()], "iterate": False})

    def compute_partials(self, inputs, partials):
        super().compute_partials(inputs, partials)
        self.history[-1]["iterate"] = True  # SLSQP asks for gradients at its iterates, not at line-search trials
        last, count = self.history[-1], sum(h["iterate"] for h in self.history)
        print(f"iteration {count:3d}: critical {last['critical_speed']:7.2f} m/s, damping KS {last['damping_ks']:+.2e}, "
              f"mounts {' '.join(f'{f:.2f}' for f in last['frequencies'][::2])} Hz "
              f"({len(self.history)} evaluations, {time.perf_counter() - self.started:.0f} s)", file=sys.stderr, flush=True)


def verify(model: dpflutter.Model) -> dict:
    """``dpflutter flutter --json`` on the model written to a file: the independent check."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "optimum.yaml"
        path.write_text(yaml.safe_dump(model.model_dump(mode="json")))
        out = subprocess.run([sys.executable, "-m", "dpflutter", "flutter", str(path), "--json"],
                             capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def plot(history: list[dict], path: Path) -> None:
    """Objective, critical speed and damping constraint at each SLSQP iterate (line-search trials grey)."""
    from dpflutter.plot import write_figure  # chooses the Agg backend before pyplot loads

    import matplotlib.pyplot as plt

    iterates = [h for h in history if h["iterate"]]
    k = np.arange(len(iterates))
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    rows = (("stiffness", "total mount stiffness (kN m/rad)", "tab:blue"),
            ("critical_speed", "critical speed (m/s)", "tab:red"), ("damping_ks", "damping KS (g)", "tab:green"))
    for ax, (key, label, colour) in zip(axes, rows):
        ax.plot(k, [h[key] for h in iterates], "o-", ms=3, color=colour)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[1].axhline(REQUIRED_SPEED, color="k", ls="--", lw=1, label=f"required {REQUIRED_SPEED:g} m/s")
    axes[1].legend(loc="lower right", fontsize=8)
    axes[2].axhline(0.0, color="k", ls="--", lw=1)
    axes[2].set_yscale("symlog", linthresh=1e-4)
    axes[2].set_xlabel(f"SLSQP iteration ({len(history)} model evaluations in all)")
    fig.suptitle(f"Softest mounts of {ENGINES} propellers free of flutter and divergence up to {REQUIRED_SPEED:g} m/s",
                 fontsize=10)
    fig.tight_layout()
    write_figure(fig, path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=None, help="also write the optimum as JSON")
    parser.add_argument("--figure", type=Path, default=None,
                        help=f"write the history figure there (the docs' is {FIGURE.relative_to(ROOT)})")
    args = parser.parse_args()
    base = layout_model(dpflutter.load_model(EXAMPLE), ENGINES)
    fields = design_fields(ENGINES)
    # full order: the design moves far from the start (mount frequencies 10 -> 3-7 Hz), where a
    # reduced basis of the start's in-vacuo modes, kept fixed by the component, would no longer
    # represent it; the full order is exact, and fast enough at this size (98 states)
    start = with_values(apply_changes(base.model_dump(mode="json"), {"analysis.reduced_modes": "full"}), {f: START for f in fields})
    prob, fields, short = build(start)
    # one BLAS thread: the matrices (98 states) gain nothing from more, and the optimiser's path,
    # which follows the last bits of the partials near the active constraint, is then the same
    # on every machine with the same BLAS, however many cores it has
    with one_blas_thread():
        prob.setup()
        t0 = time.perf_counter()
        prob.run_driver()
        seconds = time.perf_counter() - t0
    scipy_result = prob.driver._scipy_optimize_result  # SciPy's OptimizeResult (OpenMDAO keeps it here)
    optimum = {f: float(prob[short[f]][0]) for f in fields}  # short: field -> its design variable
    history = prob.model.flutter.history
    for row in history:
        row["stiffness"] = _stiffness(with_values(start.model_dump(mode="json"), dict(zip(fields, row["frequencies"]))), fields)
    model = with_values(start.model_dump(mode="json"), optimum)
    check = verify(validated(apply_changes(model.model_dump(mode="json"), {"analysis.reduced_modes": "auto"}), "check"))
    initial = verify(base)
    report = {
        "converged": bool(scipy_result.success), "message": str(scipy_result.message), "iterations": int(scipy_result.nit),
        "model_evaluations": len(history), "seconds": seconds,
        "frequencies_hz": optimum, "mount_stiffness_kNm_per_rad": float(prob["mount_stiffness"][0]),
        "start_mount_stiffness_kNm_per_rad": history[0]["stiffness"], "damping_ks": float(prob["damping_ks"][0]),
        "component": {k: float(prob[k][0]) for k in ("critical_speed", "flutter_speed", "divergence_speed")},
        "check_dpflutter_flutter": {k: check[k] for k in ("critical_speed", "critical_type", "flutter_speed",
                                                          "flutter_mode", "divergence_speed")},
        "baseline_7hz": {k: initial[k] for k in ("critical_speed", "critical_type", "flutter_speed")},
        "baseline_7hz_mount_stiffness_kNm_per_rad": _stiffness(base, fields),
        "required_speed": REQUIRED_SPEED,
    }
    if args.figure:
        plot(history, args.figure)
    print(json.dumps(report, indent=2))
    if args.json:
        args.json.write_text(json.dumps(report, indent=2))


def _stiffness(model: dpflutter.Model, fields: list[str]) -> float:
    """Total mount stiffness (kN m/rad) of ``model``'s mounts."""
    return sum(pylon_inertia(p) * (2 * np.pi) ** 2 * (p.pitch_frequency**2 + p.yaw_frequency**2) for p in model.propellers) * 1e-3


if __name__ == "__main__":
    main()
