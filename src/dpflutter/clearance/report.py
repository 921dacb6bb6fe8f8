"""The clearance report: one self-contained HTML page (no external asset: it opens offline).

Sections: the document block (number, revision, the input file's name and SHA-256, the program
version), the verdict, the case matrix with colour-coded margins and each case's highest g at
V_D and at the required speed, the V-g envelope of every case, V-g / V-f of the nominal and
governing cases (inline SVG drawn by :func:`dpflutter.plot.vg.vg_figure`; clicking a legend
entry fades the other modes), the in-vacuo modes, the model summary with the whole model file,
the rules and assumptions applied, and a sign-off block. Plain HTML and CSS carry every number; the small script only adds the
legend interaction, so the page reads the same with scripts disabled or printed.
"""

from __future__ import annotations

import datetime
import hashlib
import html
import io
import math
import re
from pathlib import Path

import numpy as np

from dpflutter.clearance.matrix import RULES
from dpflutter.clearance.rules import RHO0
from dpflutter.clearance.run import ClearanceResult
from dpflutter.model.schema import Clearance
from dpflutter.io.atomic import write_text
from dpflutter.io.tables import engineering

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
table.narrow { width: auto; } .shapes { display: grid; grid-template-columns: repeat(auto-fill, minmax(34rem, 1fr)); gap: 0.5rem; }
table.signoff td { height: 2.4rem; min-width: 12rem; }
@media print { section { break-inside: avoid; } }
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


def inline_svg(fig) -> str:
    """``fig`` as inline SVG text (no XML prolog, no fixed size: it scales to the page); closes it."""
    import matplotlib.pyplot as plt

    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", bbox_inches="tight")  # atomic-ok: into memory, not a file
    plt.close(fig)
    svg = buffer.getvalue()
    svg = svg[svg.index("<svg"):]  # drop the XML prolog and doctype: inline SVG in HTML5
    return re.sub(r'<svg([^>]*?) width="[^"]*" height="[^"]*"', r"<svg\1", svg, count=1)


def _speed_lines(ax, lines: dict[str, float]) -> None:
    """Vertical lines at ``lines`` (label -> speed), each labelled inside the top of ``ax`` on a white ground."""
    for label, speed in lines.items():
        ax.axvline(speed, color="0.25", ls="-.", lw=1.0)
        ax.annotate(label, (speed, 1.0), xycoords=("data", "axes fraction"), xytext=(-3, -4), textcoords="offset points",
                    rotation=90, va="top", ha="right", fontsize=8, color="0.15",
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.85))


def vg_svg(result, prefix: str, lines: dict[str, float]) -> str:
    """The V-g / V-f figure of ``result`` as inline SVG, element ids prefixed, with vertical ``lines`` (label -> m/s TAS)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dpflutter.plot.vg import vg_figure

    with plt.rc_context({"svg.fonttype": "none", "svg.hashsalt": prefix}):
        fig = vg_figure(result)
        ax_g, ax_f = fig.axes[:2]
        for ax in (ax_g, ax_f):
            _speed_lines(ax, lines)
        for artist in fig.findobj():
            gid = artist.get_gid() if hasattr(artist, "get_gid") else None
            if gid:
                artist.set_gid(f"{prefix}-{gid}")
        svg = inline_svg(fig)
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
            + "<th>highest g<br>at V<sub>D</sub></th><th>highest g<br>at required</th>"
            + ("<th>highest g<br>up to V<sub>D</sub></th>" if rules.damping_margin is not None else "")
            + "<th>verdict</th></tr>")
    rows = []
    governing = result.governing_index
    for i, (case, record, verdict) in enumerate(zip(result.cases, result.records, result.verdicts)):
        margin = "stable" if verdict.margin is None else f"{100 * verdict.margin:+.2f} %"
        mode = record.get("critical_mode") or ("-" if record.get("critical_type") != "divergence" else "(static)")
        g_dive, g_required = (g_at(record, rules.to_tas(rules.dive_speed, record.get("density") or RHO0)),
                              g_at(record, verdict.required_speed_tas))
        damping = f'<td class="num">{_g(g_dive)}</td><td class="num">{_g(g_required)}</td>'
        if rules.damping_margin is not None:
            d = verdict.damping or {}
            damping += f'<td class="num {"ok" if d.get("passed") else "bad"}">{_speed(d.get("highest_g"), 4)}</td>'
        rows.append(
            f'<tr class="{"governing" if i == governing else ""}"><td>{_e(case.name)}</td><td>{_e(case.description)}'
            f'{" <em>(failure case)</em>" if case.failure else ""}</td>'
            f'<td class="num">{_speed(verdict.required_speed)}</td><td class="num">{_speed(verdict.critical_speed)}</td>'
            f'<td class="num">{_speed(record.get("critical_speed"))}</td><td>{_e(record.get("critical_type") or "none")}</td>'
            f'<td>{_e(mode)}</td><td class="num {_margin_class(verdict)}">{margin}</td>{damping}'
            f'<td>{"pass" if verdict.passed else "FAIL"}: {_e(verdict.reason)}</td></tr>')
    legend = (f'<p class="legend">Margin = critical / required &minus; 1. <span class="ok">pass, margin &ge; '
              f'{100 * LOW_MARGIN:g} % or stable</span><span class="low">pass, margin below {100 * LOW_MARGIN:g} %</span>'
              '<span class="bad">fail</span> The colours are for reading; the verdict column is the rule. Highest g: '
              'the largest g = 2 Re(s)/|s| of the case\'s tracked modes (&gt; 0 unstable) at V<sub>D</sub> and at the '
              'required speed (their true airspeeds at the case\'s altitude), interpolated on the sweep. Each case\'s '
              'exact changes (field path &rarr; value) are in the JSON output (<code>--json</code>).</p>')
    return f'<section id="cases"><h2>Case matrix</h2><table>{head}{"".join(rows)}</table>{legend}</section>'


def g_at(record: dict, speed_tas: float | None) -> float | None:
    """The highest g of the tracked modes at ``speed_tas`` (m/s), interpolated on the sweep; None outside it."""
    speeds, g = record.get("speeds"), record.get("g_max")
    if not speeds or speed_tas is None or not speeds[0] <= speed_tas <= speeds[-1] or any(v is None for v in g):
        return None
    return float(np.interp(speed_tas, speeds, g))


def _g(value: float | None) -> str:
    return "-" if value is None else f"{value:+.2e}"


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


def envelope_section(result: ClearanceResult) -> str:
    """The V-g envelope of every case: the highest g of its tracked modes against the speed in V_D's measure."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rules = result.requirement
    fig, ax = plt.subplots(figsize=(11, 5.5))
    colours = {kind: f"C{k}" for k, kind in enumerate(dict.fromkeys(c.kind for c in result.cases))}
    styles = ["-", "--", ":", "-."]
    altitudes = list(dict.fromkeys(c.altitude for c in result.cases))
    for case, record in zip(result.cases, result.records):
        speeds, g = record.get("speeds"), record.get("g_max")
        if not speeds or g is None:
            continue
        rho = record.get("density") or RHO0
        measured = [rules.from_tas(u, rho) for u in speeds]
        ax.plot(measured, [np.nan if v is None else v for v in g], lw=1.0, color=colours[case.kind],
                ls=styles[altitudes.index(case.altitude) % len(styles)], label=case.name)
        if record.get("critical_speed") is not None:  # a divergence is a real root, on no g curve: marked on g = 0
            ax.plot(rules.from_tas(record["critical_speed"], rho), 0.0, "s" if record.get("critical_type") == "divergence"
                    else "o", ms=6, mfc="none", mew=1.2, color=colours[case.kind], clip_on=False)
    ax.axhline(0.0, color="k", lw=0.8)
    _speed_lines(ax, {"V_D": rules.dive_speed, "required": rules.required_speed})
    ax.set_xlabel(f"airspeed (m/s {rules.measure})")
    ax.set_ylabel("highest g = 2 Re(s)/|s| of the tracked modes  (> 0 unstable)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1 + len(result.cases) // 24)
    fig.tight_layout()
    svg = inline_svg(fig)
    return ('<section id="envelope"><h2>V-g envelope of every case</h2><figure>' + svg + '<figcaption>The highest '
            f'damping g of the tracked modes of each case against the airspeed in {rules.measure} (colour: kind of case; '
            'line style: altitude). A curve above 0 is a flutter instability. Markers on g = 0: each case\'s critical speed '
            '(square: divergence, a real root, which no g curve shows; circle: flutter).</figcaption>'
            '</figure></section>')


def vacuum_section(result: ClearanceResult) -> str:
    """The nominal model's in-vacuo natural frequencies and the shapes of the first modes."""
    from dpflutter.analysis.problem import Problem
    from dpflutter.plot.modes import shape_figure
    from dpflutter.structure.assembly import WingStructure

    model = result.models[0]
    modes = Problem(model, "coupled").named_vacuum_modes
    labels = Problem(model, "coupled").system.physical_labels
    rows = "".join(f'<tr><td class="num">{m + 1}</td><td class="num">{f:.3f}</td><td>{_e(name)}</td></tr>'
                   for m, (f, name) in enumerate(zip(modes.frequencies_hz[:SHAPES], modes.descriptions)))
    node_y = WingStructure(model.wing).mesh.node_y
    propeller_y = [p.span_position * model.wing.semi_span for p in model.propellers]
    figures = "".join(
        '<figure class="shape">' + inline_svg(shape_figure(modes.shapes[:, m], labels, node_y,
                                                           f"mode {m + 1}: {modes.frequencies_hz[m]:.3f} Hz, "
                                                           f"{modes.descriptions[m]}", propeller_y)) + "</figure>"
        for m in range(min(SHAPES, modes.shapes.shape[1])))
    return ('<section id="vacuum"><h2>In-vacuo modes of the nominal model</h2><table class="narrow"><tr><th>mode</th>'
            f'<th>frequency (Hz)</th><th>shape</th></tr>{rows}</table><div class="shapes">{figures}</div></section>')


#: In-vacuo modes listed and drawn in the report.
SHAPES = 6


def document_section(result: ClearanceResult, source: str | Path | None, document: str | None, revision: str) -> str:
    """What the report is about and from: document number, revision, input file and its SHA-256, program, date."""
    from dpflutter import __version__

    digest = hashlib.sha256(Path(source).read_bytes()).hexdigest() if source is not None else None
    number = document or (f"DPF-{digest[:8].upper()}" if digest else "DPF-UNNUMBERED")
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    rows = [("document", f"{number}, revision {revision}"),
            ("input file", f"{Path(source).name if source is not None else '(a model in memory)'}"),
            ("SHA-256 of the input file", digest or "-"),
            ("program", f"dpflutter {__version__}"), ("computed", f"{when}; {result.computed} cases computed, "
                                                                  f"{result.reused} from the store")]
    table = "".join(f"<tr><th>{_e(k)}</th><td><code>{_e(v)}</code></td></tr>" for k, v in rows)
    return f'<section id="document"><table class="narrow">{table}</table></section>'


def signoff_section() -> str:
    """Prepared, checked and approved: name, signature and date to be filled in by hand."""
    rows = "".join(f"<tr><th>{role}</th><td></td><td></td><td></td></tr>" for role in ("prepared", "checked", "approved"))
    return ('<section id="signoff"><h2>Sign-off</h2><table class="signoff"><tr><th></th><th>name</th><th>signature</th>'
            f'<th>date</th></tr>{rows}</table></section>')


def model_section(result: ClearanceResult) -> str:
    import yaml

    model = result.models[0]
    flight, wing = model.flight, model.wing
    where = f"ISA altitude {flight.altitude:g} m" if flight.altitude is not None else f"density {flight.density:g} kg/m^3"
    rows = [
        ("name", model.name),
        ("flight", f"{where}; sweep {flight.speed_range[0]:g}-{flight.speed_range[1]:g} m/s TAS, {flight.speed_points} speeds"),
        ("wing", f"semi-span {engineering(wing.semi_span)} m, chord {engineering(wing.chord)} m, {wing.elements} elements, "
                 f"mass {engineering(wing.mass_per_length)} kg/m, EI {engineering(wing.bending_stiffness)} N m^2, "
                 f"GJ {engineering(wing.torsional_stiffness)} N m^2, structural damping g {engineering(wing.structural_damping)}, "
                 f"elastic axis {engineering(wing.elastic_axis)}, CG {engineering(wing.center_of_gravity)}, "
                 f"aerodynamic centre {engineering(wing.aerodynamic_center)} chord"),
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
                                     + (", ".join(dict.fromkeys(c.name.split(" at ")[0] for c in result.cases
                                                                if c.kind == "tolerance")) or "none")))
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


def render(result: ClearanceResult, source: str | Path | None = None, document: str | None = None,
           revision: str = "A") -> str:
    """The whole report as HTML text. source: the model file (its name and SHA-256 are shown);
    document: the document number (default DPF- and the first 8 hex digits of the file's SHA-256)."""
    body = "".join([
        f"<h1>Flutter clearance: {_e(result.name)}</h1>",
        document_section(result, source, document, revision),
        verdict_section(result), matrix_section(result), envelope_section(result), plots_section(result),
        vacuum_section(result), model_section(result), rules_section(result), signoff_section(),
    ])
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><meta name="viewport" '
            f'content="width=device-width, initial-scale=1"><title>Flutter clearance: {_e(result.name)}</title>'
            f"<style>{STYLE}</style></head><body>{body}<script>{SCRIPT}</script></body></html>\n")


def write_report(result: ClearanceResult, path: str | Path, source: str | Path | None = None,
                 document: str | None = None, revision: str = "A") -> Path:
    """Write the HTML report atomically (:func:`render`); return its path."""
    return write_text(path, render(result, source, document, revision))
