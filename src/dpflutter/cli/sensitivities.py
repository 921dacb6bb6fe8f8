"""``dpflutter sensitivities``: derivatives of the critical speeds with respect to model fields, ranked."""

from __future__ import annotations

import click

import re

from dpflutter.cli.options import case_option, echo_json, json_option, load, paragraph, model_argument, plot_option, wrote
from dpflutter.errors import StudyError

#: The JSON keys of the command, a subset of :meth:`Sensitivities.summary`.
KEYS = ("critical_speed", "critical_type", "critical_mode", "flutter_speed", "flutter_frequency_hz", "flutter_mode",
        "divergence_speed", "onsets", "values", "derivatives", "elasticities", "scales", "scaled", "ranked", "one_sided", "refused",
        "basis", "warnings")


@click.command("sensitivities")
@model_argument
@click.option("--param", "params", multiple=True, metavar="PATH",
              help="Model field to differentiate with respect to, e.g. wing.torsional_stiffness; repeat for more.")
@click.option("--all", "every", is_flag=True,
              help="Every continuous design field of the model (wing, propellers, flight); a field with no "
                   "derivative here, or left unset (computed, exclusive or rigid), is left out with its reason "
                   "(under 'refused' in the JSON).")
@click.option("--full-order", is_flag=True,
              help="Differentiate the full-order model (analysis.reduced_modes: full): exact derivatives, at a higher cost. "
                   "By default they are those of the reduced model the analysis chooses.")
@case_option
@json_option
@plot_option
def command(model_file: str, params: tuple[str, ...], every: bool, full_order: bool, case: str, as_json: bool,
            plot_dir: str | None) -> None:
    """Derivatives of the critical, flutter and divergence speeds (m/s per unit) and elasticities."""
    from dpflutter.sensitivity import sensitivities
    from dpflutter.sensitivity.unset import unset_fields
    from dpflutter.studies.paths import continuous_fields

    if not params and not every:
        raise StudyError("give at least one --param PATH (e.g. --param wing.torsional_stiffness) or --all")
    model = load(model_file)
    if full_order:
        model = model.model_copy(update={"analysis": model.analysis.model_copy(update={"reduced_modes": "full"})})
    paths = list(params) + (continuous_fields(model) + unset_fields(model) if every else [])
    result = sensitivities(model, paths, case, skip_refused=every)
    for warning in result.warnings:
        click.echo(f"warning: {warning}", err=True)
    if plot_dir:
        from dpflutter.plot.tornado import write_tornado

        wrote(write_tornado(result, plot_dir))
    if as_json:
        summary = result.summary()
        echo_json({"name": summary["name"], "case": summary["case"], **{k: summary[k] for k in KEYS}})
        return
    print_table(result)


def _number(value: float | None, size: int, fmt: str) -> str:
    """A number right-aligned in ``size`` columns; '-' for none; never '-0' (a rounded-off zero is 0)."""
    if value is None:
        return f"{'-':>{size}}"
    text = f"{value:{fmt}}"
    if text.lstrip("-").strip("0.") == "" or re.fullmatch(r"-0(\.0*)?(e[+-]?0+)?", text):
        text = text.lstrip("-")
    return f"{text:>{size}}"


def print_table(result) -> None:
    s = result.summary()
    click.echo(s["name"])
    click.echo(f"case {s['case']}")
    crit = "none up to the top of the range" if s["critical_speed"] is None else f"{s['critical_speed']:.2f} m/s ({s['critical_type']})"
    flutter = "none" if s["flutter_speed"] is None else f"{s['flutter_speed']:.2f} m/s, {s['flutter_frequency_hz']:.3f} Hz"
    divergence = "none" if s["divergence_speed"] is None else f"{s['divergence_speed']:.2f} m/s"
    click.echo(f"critical speed: {crit}")
    click.echo(f"flutter: {flutter}; divergence: {divergence}")
    basis = result.basis
    if basis is not None and basis.modes is not None:
        click.echo(paragraph("", f"derivatives of the reduced model ({basis.describe()}): they differ from the "
                                 "full-order model's by up to a few parts in a thousand; --full-order for exact ones"))
    click.echo("")
    size = max([36] + [len(p) for p in result.values])
    click.echo(f"{'field':<{size}} {'value':>9} {'dVcrit/dp':>10} {'crit':>6} {'flutter':>7} {'diverg.':>7}")
    at_zero = []
    for path in result.ranked():
        d = s["derivatives"][path]
        scale, why = result.scales[path]
        mark = " " if result.values[path] != 0.0 else "*"
        if mark == "*":
            at_zero.append(why)
        click.echo(
            f"{path:<{size}} {_number(result.values[path], 8, '.4g')}{mark} {_number(d['critical_speed'], 10, '.4g')} "
            + " ".join(_number(result.scaled(path, key), w, ".3f") for key, w in
                       (("critical_speed", 6), ("flutter_speed", 7), ("divergence_speed", 7)))
        )
    for line in (
        "dVcrit/dp: m/s per unit of the field (SI). crit, flutter, diverg.: % change of the speed per 1 % "
        "of the field's value (the elasticity), ranked by the critical speed's; for a field at 0 (*) per "
        "1 % of a typical size instead: " + ("; ".join(dict.fromkeys(at_zero)) if at_zero else "none here") + ". "
        "'-': no onset, or one-sided only (a kink: see --json, which also has df/dp of the flutter frequency)",
    ):
        click.echo(paragraph("  ", line))
    if result.refused:
        click.echo("  left out (no derivative here):")
        for path, why in result.refused.items():
            click.echo(paragraph("    ", why))
