"""The clearance report: one self-contained HTML page (no external asset: it opens offline).

Sections: the verdict, the case matrix with colour-coded margins, V-g / V-f of the nominal and
governing cases (inline SVG drawn by :func:`dpflutter.plot.vg.vg_figure`; clicking a legend
entry fades the other modes), the model summary with the whole model file, and the rules and
assumptions applied. Plain HTML and CSS carry every number; the small script only adds the
legend interaction, so the page reads the same with scripts disabled or printed.
"""

from __future__ import annotations

import datetime
import html
import io
import math
import re
from pathlib import Path

from dpflutter.clearance.matrix import RULES
from dpflutter.clearance.rules import RHO0
from dpflutter.clearance.run import ClearanceResult
from dpflutter.model.schema import Clearance
from dpflutter.io.atomic import write_text

#: Margin below which a passing case is shown amber: a colour for the reader, not a rule (the
#: verdict is the rule). One tenth is the usual "low margin" flag of a flutter summary.
LOW_MARGIN = 0.10

STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 2rem auto;
       max-width: 78rem; padding: 0 1rem; color: #1d2329; line-height: 1.45; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; } h2 { font-size: 1.25rem; margin-top: 2.2rem;
  border-bottom: 1px solid #ccd; padding-bottom: 0.2rem; }
.meta { color: #5b6570; margin-top: 0; }
.verdict { border-radius: 6px; padding: 1rem 1.4rem; margin: 1.2rem 0; border: 2px solid; }
.verdict.pass { background: #e3f4e6; border-color: #2e7d32; } .verdict.fail { background: #fbe4e4; border-color: #c62828; }
.verdict h2 { border: none; margin: 0 0 0.4rem 0; font-size: 1.4rem; }
table { border-collapse: collapse; width: 100%; font-size: 0.88rem; }
th, td { border: 1px solid #d5d9de; padding: 0.3rem 0.5rem; text-align: left; vertical-align: top; }
th { background: #f1f3f5; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.governing td:first-child { font-weight: 600; } tr.governing td:first-child::after { content: " (governing)"; font-weight: 400; }
.ok { background: #d8f0dc; } .low { background: #fff1c6; } .bad { background: #f7cfcf; }
.legend span { display: inline-block; padding: 0.1rem 0.5rem; margin-right: 0.6rem; border: 1px solid #d5d9de; }
figure { margin: 1.2rem 0; } figure svg { width: 100%; height: auto; } figcaption { color: #5b6570; font-size: 0.9rem; }
svg [id*="-legend"] { cursor: pointer; }
code, pre { font-family: ui-monospace, "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.85rem; }
pre { background: #f6f8fa; padding: 0.8rem; overflow-x: auto; } details summary { cursor: pointer; }
ul.rules li { margin-bottom: 0.4rem; }
"""

#: Legend interaction: click a mode's legend entry to fade the other modes; click again to show all.
SCRIPT = """
document.querySelectorAll("figure[data-plot]").forEach(function (figure) {
  var prefix = figure.getAttribute("data-plot");
  var modes = parseInt(figure.getAttribute("data-modes"), 10);
  var chosen = -1;
  function show(selected) {
    for (var m = 0; m < modes; m++) {
      var faded = selected >= 0 && m !== selected;
      ["-mode" + m + "-g", "-mode" + m + "-f", "-legend" + m + "-text", "-legend" + m + "-line"].forEach(function (suffix) {
        var element = document.getElementById(prefix + suffix);
        if (element) { element.style.opacity = faded ? "0.15" : "1"; }
      });
    }
  }
  for (var m = 0; m < modes; m++) {
    ["-legend" + m + "-text", "-legend" + m + "-line"].forEach(function (suffix) {
      var element = document.getElementById(prefix + suffix);
      if (!element) { return; }
      var mode = m;
      element.addEventListener("click", function () { chosen = chosen === mode ? -1 : mode; show(chosen); });
    });
  }
});
"""


def _e(value) -> str:
    return html.escape("" if value is None else str(value))


def _speed(value: float | None, digits: int = 2) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def _margin_class(verdict) -> str:
    if not verdict.passed:
        return "bad"
    return "ok" if verdict.margin is None or verdict.margin >= LOW_MARGIN else "low"


def vg_svg(result, prefix: str, lines: dict[str, float]) -> str:
    """The V-g / V-f figure of ``result`` as inline SVG, element ids prefixed, with vertical ``lines`` (label -> m/s TAS)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dpflutter.plot.vg import vg_figure

    with plt.rc_context({"svg.fonttype": "none", "svg.hashsalt": prefix}):
        fig = vg_figure(result)
        ax_g, ax_f = fig.axes[:2]
        for label, speed in lines.items():
            for ax in (ax_g, ax_f):
                ax.axvline(speed, color="0.25", ls="-.", lw=1.0)
            ax_f.annotate(label, (speed, 1.0), xycoords=("data", "axes fraction"), rotation=90, va="top", ha="right",
                          fontsize=8, color="0.25")
        for artist in fig.findobj():
            gid = artist.get_gid() if hasattr(artist, "get_gid") else None
            if gid:
                artist.set_gid(f"{prefix}-{gid}")
        buffer = io.StringIO()
        fig.savefig(buffer, format="svg", bbox_inches="tight")  # atomic-ok: into memory, not a file
        plt.close(fig)
    svg = buffer.getvalue()
    svg = svg[svg.index("<svg"):]  # drop the XML prolog and doctype: inline SVG in HTML5
    svg = re.sub(r'<svg([^>]*?) width="[^"]*" height="[^"]*"', r"<svg\1", svg, count=1)
    for m, name in enumerate(result.mode_names):
        title = f"<title>{_e(f'{m + 1}: {name} (shape at 0 m/s)')}</title>"
        for part in ("g", "f"):
            svg = svg.replace(f'<g id="{prefix}-mode{m}-{part}">', f'<g id="{prefix}-mode{m}-{part}">{title}', 1)
    return svg


def verdict_section(result: ClearanceResult) -> str:
    rules = result.requirement
    i = result.governing_index
    gov, verdict = result.cases[i], result.verdicts[i]
    unit = f"m/s {rules.measure}"
    state = "pass" if result.passed else "fail"
    words = "CLEARED: free of flutter and divergence in every case" if result.passed else "NOT CLEARED"
    failed = [c.name for c, v in zip(result.cases, result.verdicts) if not v.passed]
    margin = "stable over the whole sweep" if verdict.margin is None else f"margin {100 * verdict.margin:+.2f} %"
    lines = [
        f"<p>Required speed <strong>{rules.required_speed:.2f} {unit}</strong> = {rules.factor:g} &times; V<sub>D</sub> "
        f"({rules.dive_speed:g} {unit}); {len(result.cases)} cases, {len(result.cases) - len(failed)} pass, {len(failed)} fail.</p>",
        f"<p>Governing case: <strong>{_e(gov.name)}</strong>: {_e(verdict.reason)} ({margin}).</p>",
    ]
    if failed:
        lines.append("<p>Failed: " + "; ".join(_e(n) for n in failed) + ".</p>")
    return f'<section class="verdict {state}" id="verdict"><h2>{words}</h2>{"".join(lines)}</section>'


def matrix_section(result: ClearanceResult) -> str:
    rules = result.requirement
    unit = rules.measure
    head = ("<tr><th>case</th><th>what changes</th><th>required<br>m/s " + unit + "</th><th>critical<br>m/s " + unit +
            "</th><th>critical<br>m/s TAS</th><th>type</th><th>critical mode<br>(shape at onset)</th><th>margin</th>"
            + ("<th>highest g<br>up to V<sub>D</sub></th>" if rules.damping_margin is not None else "")
            + "<th>verdict</th></tr>")
    rows = []
    governing = result.governing_index
    for i, (case, record, verdict) in enumerate(zip(result.cases, result.records, result.verdicts)):
        margin = "stable" if verdict.margin is None else f"{100 * verdict.margin:+.2f} %"
        mode = record.get("critical_mode") or ("-" if record.get("critical_type") != "divergence" else "(static)")
        damping = ""
        if rules.damping_margin is not None:
            d = verdict.damping or {}
            damping = f'<td class="num {"ok" if d.get("passed") else "bad"}">{_speed(d.get("highest_g"), 4)}</td>'
        rows.append(
            f'<tr class="{"governing" if i == governing else ""}"><td>{_e(case.name)}</td><td>{_e(case.description)}'
            f'{" <em>(failure case)</em>" if case.failure else ""}</td>'
            f'<td class="num">{_speed(verdict.required_speed)}</td><td class="num">{_speed(verdict.critical_speed)}</td>'
            f'<td class="num">{_speed(record.get("critical_speed"))}</td><td>{_e(record.get("critical_type") or "none")}</td>'
            f'<td>{_e(mode)}</td><td class="num {_margin_class(verdict)}">{margin}</td>{damping}'
            f'<td>{"pass" if verdict.passed else "FAIL"}: {_e(verdict.reason)}</td></tr>')
    legend = (f'<p class="legend">Margin = critical / required &minus; 1. <span class="ok">pass, margin &ge; '
              f'{100 * LOW_MARGIN:g} % or stable</span><span class="low">pass, margin below {100 * LOW_MARGIN:g} %</span>'
              '<span class="bad">fail</span> The colours are for reading; the verdict column is the rule. Each case\'s '
              'exact changes (field path &rarr; value) are in the JSON output (<code>--json</code>).</p>')
    return f'<section id="cases"><h2>Case matrix</h2><table>{head}{"".join(rows)}</table>{legend}</section>'


def plots_section(result: ClearanceResult) -> str:
    rules = result.requirement
    shown = [0] + ([result.governing_index] if result.governing_index != 0 else [])
    figures = []
    for n, i in enumerate(shown):
        case, verdict = result.cases[i], result.verdicts[i]
        analysis = result.flutter_result(i)
        rho = analysis.density
        lines = {"V_D": rules.to_tas(rules.dive_speed, rho), "required": verdict.required_speed_tas}
        role = "nominal" if i == 0 else "governing"
        svg = vg_svg(analysis, f"plot{n}", {k: v for k, v in lines.items() if math.isfinite(v)})
        figures.append(
            f'<figure data-plot="plot{n}" data-modes="{len(analysis.mode_names)}">{svg}<figcaption>'
            f'{role.capitalize()} case <strong>{_e(case.name)}</strong>: damping g and frequency of the tracked modes '
            f'against true airspeed, rho = {rho:.4f} kg/m<sup>3</sup>; V<sub>D</sub> and the required speed drawn at '
            f'{_speed(lines["V_D"])} and {_speed(lines["required"])} m/s TAS. Click a legend entry to pick out a mode.'
            f'</figcaption></figure>')
    return '<section id="plots"><h2>V-g and V-f</h2>' + "".join(figures) + "</section>"


def model_section(result: ClearanceResult) -> str:
    import yaml

    model = result.models[0]
    flight, wing = model.flight, model.wing
    where = f"ISA altitude {flight.altitude:g} m" if flight.altitude is not None else f"density {flight.density:g} kg/m^3"
    rows = [
        ("name", model.name),
        ("flight", f"{where}; sweep {flight.speed_range[0]:g}-{flight.speed_range[1]:g} m/s TAS, {flight.speed_points} speeds"),
        ("wing", f"semi-span {wing.semi_span:g} m, chord {wing.chord} m, {wing.elements} elements, "
                 f"mass {wing.mass_per_length} kg/m, EI {wing.bending_stiffness} N m^2, GJ {wing.torsional_stiffness} N m^2, "
                 f"elastic axis {wing.elastic_axis:g}, CG {wing.center_of_gravity:g}, aerodynamic centre {wing.aerodynamic_center:g} chord"),
        ("analysis", f"{model.analysis.tracked_modes} tracked modes, critical speeds refined to {model.analysis.speed_tolerance:g} m/s"),
    ]
    for i, p in enumerate(model.propellers):
        speed = f"{p.rpm:g} rpm" if p.rpm is not None else f"windmilling at J = {p.advance_ratio:g}"
        rows.append((f"propellers[{i}]", f"at {p.span_position:g} of the semi-span, {p.blades} blades, diameter {p.diameter:g} m, "
                                         f"{speed}, rotor {p.rotor_mass:g} kg, nacelle {p.nacelle_mass:g} kg, mount "
                                         f"{p.pitch_frequency:g} / {p.yaw_frequency:g} Hz (pitch / yaw), damping ratios "
                                         f"{p.pitch_damping:g} / {p.yaw_damping:g}"))
    settings = model.clearance or Clearance()
    altitudes = sorted({c.altitude for c in result.cases if c.altitude is not None})
    rows.append(("clearance matrix", f"mount stiffness factor {settings.mount_stiffness_factor:g}, minimum mount damping "
                                     f"{settings.minimum_mount_damping:g}, {settings.mount_elements} mount elements; "
                                     f"altitudes: the model's{''.join(f', {h:g} m' for h in altitudes)}; tolerances: "
                                     + (", ".join(f"{k} +-{100 * v:g} %" for k, v in settings.tolerances) or "none")))
    table = "".join(f"<tr><th>{_e(k)}</th><td>{_e(v)}</td></tr>" for k, v in rows)
    text = yaml.safe_dump(model.model_dump(mode="json", exclude_none=True), sort_keys=False)
    return (f'<section id="model"><h2>Model</h2><table>{table}</table><details><summary>The whole model '
            f'(validated, defaults filled in)</summary><pre>{_e(text)}</pre></details></section>')


def rules_section(result: ClearanceResult) -> str:
    r = result.requirement
    failure = r.failure_factor if r.failure_factor is not None else r.factor
    tolerance = result.models[0].analysis.speed_tolerance
    items = [
        f"<strong>Required speed</strong> {r.factor:g} &times; V<sub>D</sub> = {r.required_speed:.2f} m/s {r.measure}: "
        "14 CFR 23.629(c) (and CS 23.629(c)): &ldquo;any rational analysis used to predict freedom from flutter, control "
        "reversal and divergence must cover all speeds up to 1.2 V<sub>D</sub>&rdquo;; 14 CFR 25.629(b)(1) and CS 25.629(b)(1) "
        "enlarge the V<sub>D</sub>/M<sub>D</sub> envelope by 15 % in equivalent airspeed (factor 1.15, EAS).",
        f"<strong>Failure cases</strong> (a failed mount element, 25.629(d)(4)-(5)) are cleared to {failure:g} &times; "
        "V<sub>D</sub>; 25.629(b)(2) requires them up to V<sub>D</sub> (failure factor 1).",
        f"<strong>Speed measure</strong>: V<sub>D</sub> is {'an equivalent' if r.measure == 'EAS' else 'a true'} airspeed "
        "(design airspeeds are EAS, 23.335 and 25.335). The analysis is in true airspeed: TAS = EAS &radic;(&rho;<sub>0</sub>/&rho;) "
        f"with &rho;<sub>0</sub> = {RHO0:.4f} kg/m<sup>3</sup> (ISA sea level) and &rho; the ISA density of the case's altitude.",
        f"<strong>Verdict</strong>: a case passes when its lowest flutter or divergence speed, less the {tolerance:g} m/s to "
        "which it is refined, is at or above the required speed; a case stable over the whole sweep passes (the sweep is "
        "checked to reach every required speed). The aircraft is cleared when every case passes. The governing case is a "
        "failed case if there is one, else the one with the least margin.",
    ]
    if r.damping_margin is not None:
        items.append(f"<strong>Damping margin</strong> g &le; &minus;{r.damping_margin:g} for every tracked mode at every speed "
                     "of the sweep up to V<sub>D</sub> (23.629(b)(3): &ldquo;a proper margin of damping exists at "
                     "V<sub>D</sub>&rdquo;; 25.629(b)(1): a proper margin of stability up to V<sub>D</sub>); g = 2 Re(s)/|s|.")
    items += [
        "<strong>Mount stiffness</strong> enters as the non-rotating pitch and yaw frequencies, K = I<sub>n</sub>(2&pi;f)<sup>2</sup>: "
        "a stiffness factor r is a frequency factor &radic;r; the mount damping ratios are kept (elastomeric damping "
        "follows the stiffness).",
        "<strong>A failed mount element</strong>: the mount is N equal elements spaced evenly round the thrust axis; "
        "each axis' stiffness is the sum of k a<sup>2</sup> sin<sup>2</sup>&phi; over the elements, N k a<sup>2</sup>/2. "
        "Losing the element across an axis removes 2/N of that axis' stiffness and nothing of the other, with no "
        "cross-stiffness: one case per axis.",
        "<strong>One change at a time</strong>: each case varies one thing from the nominal model (then, with altitudes, "
        "the same at each altitude); combinations are not run. A case that would change nothing is left out.",
        "<strong>Model</strong>: the minimum-complexity model (finite-volume beam, Wagner strip aerodynamics, Reed's "
        "propeller model), incompressible: compressibility and Mach limits (M<sub>D</sub>) are not checked.",
        "Rules by kind of case: " + "; ".join(f"{_e(k)}: {_e(v)}" for k, v in RULES.items()) + ".",
    ]
    return '<section id="rules"><h2>Rules and assumptions</h2><ul class="rules">' + "".join(
        f"<li>{item}</li>" for item in items) + "</ul></section>"


def render(result: ClearanceResult) -> str:
    """The whole report as HTML text."""
    from dpflutter import __version__

    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    body = "".join([
        f"<h1>Flutter clearance: {_e(result.name)}</h1>",
        f'<p class="meta">dpflutter {__version__}, {when}; {result.computed} cases computed, {result.reused} from the store.</p>',
        verdict_section(result), matrix_section(result), plots_section(result), model_section(result), rules_section(result),
    ])
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><meta name="viewport" '
            f'content="width=device-width, initial-scale=1"><title>Flutter clearance: {_e(result.name)}</title>'
            f"<style>{STYLE}</style></head><body>{body}<script>{SCRIPT}</script></body></html>\n")


def write_report(result: ClearanceResult, path: str | Path) -> Path:
    """Write the HTML report atomically; return its path."""
    return write_text(path, render(result))
