"""``dpflutter sensitivities``: derivatives of the critical speeds with respect to model fields, ranked."""

from __future__ import annotations

import click

from dpflutter.cli.options import case_option, echo_json, json_option, load, model_argument, plot_option, wrote
from dpflutter.errors import StudyError

#: The JSON keys of the command, a subset of :meth:`Sensitivities.summary`.
KEYS = ("critical_speed", "critical_type", "critical_mode", "flutter_speed", "flutter_frequency_hz", "flutter_mode",
        "divergence_speed", "onsets", "values", "derivatives", "elasticities", "one_sided", "refused", "warnings")


@click.command("sensitivities")
@model_argument
@click.option("--param", "params", multiple=True, metavar="PATH",
              help="Model field to differentiate with respect to, e.g. wing.torsional_stiffness; repeat for more.")
@click.option("--all", "every", is_flag=True,
              help="Every continuous design field of the model (wing, propellers, flight); a field with no "
                   "derivative here is left out with a warning (under 'refused' in the JSON).")
@case_option
@json_option
@plot_option
def command(model_file: str, params: tuple[str, ...], every: bool, case: str, as_json: bool, plot_dir: str | None) -> None:
    """Derivatives of the critical, flutter and divergence speeds (m/s per unit) and elasticities."""
    from dpflutter.sensitivity import sensitivities
    from dpflutter.studies.paths import continuous_fields

    if not params and not every:
        raise StudyError("give at least one --param PATH (e.g. --param wing.torsional_stiffness) or --all")
    model = load(model_file)
    paths = list(params) + (continuous_fields(model) if every else [])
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


def _cell(value: float | None, width: int, fmt: str) -> str:
    return f"{'-':>{width}}" if value is None else f"{value:>{width}{fmt}}"


def print_table(result) -> None:
    s = result.summary()
    click.echo(f"{s['name']}  (case {s['case']})")
    crit = "none up to the top of the range" if s["critical_speed"] is None else f"{s['critical_speed']:.3f} m/s ({s['critical_type']})"
    flutter = "none" if s["flutter_speed"] is None else f"{s['flutter_speed']:.3f} m/s, {s['flutter_frequency_hz']:.3f} Hz"
    divergence = "none" if s["divergence_speed"] is None else f"{s['divergence_speed']:.3f} m/s"
    click.echo(f"critical speed: {crit};  flutter: {flutter};  divergence: {divergence}")
    click.echo("")
    click.echo(f"{'field':<36} {'value':>11} {'dVcrit/dp':>11} {'crit %/%':>9} {'flut %/%':>9} {'div %/%':>9} {'df/dp Hz':>11}")
    for path in result.ranked():
        d = s["derivatives"][path]
        e = s["elasticities"][path]
        click.echo(
            f"{path:<36} {result.values[path]:>11.4g} {_cell(d['critical_speed'], 11, '.4g')} "
            f"{_cell(e['critical_speed'], 9, '.4f')} {_cell(e['flutter_speed'], 9, '.4f')} "
            f"{_cell(e['divergence_speed'], 9, '.4f')} {_cell(d['flutter_frequency_hz'], 11, '.4g')}"
        )
    click.echo("  dVcrit/dp: m/s per unit of the field (SI); %/%: % change of the speed per 1 % change of the field;")
    click.echo("  ranked by |elasticity| of the critical speed; '-': no onset, or one-sided only (a kink: see --json)")
    if result.refused:
        click.echo(f"  left out (no derivative here): {', '.join(result.refused)}")
