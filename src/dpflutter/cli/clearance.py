"""``dpflutter clearance``: flutter clearance to certification rules (docs/clearance.md).

Exit code 0 when every case passes, 1 when the aircraft is not cleared (after printing and
writing everything asked for), 2 for bad input.
"""

from __future__ import annotations

import click

from dpflutter.cli.options import (
    echo_json, echo_study_footer, execution_options, load, model_argument, netcdf_option, output_option, width,
    write_netcdf, wrote,
)
from dpflutter.studies.sweep import parse_values

#: Exit code of a clearance that does not pass.
NOT_CLEARED = 1


@click.command("clearance")
@model_argument
@click.option("--dive-speed", type=click.FloatRange(min=0.0, min_open=True), default=None, metavar="V_D",
              help="Design dive speed V_D, m/s in the speed measure (default: clearance.dive_speed of the model file).")
@click.option("--speed-measure", type=click.Choice(["EAS", "TAS"], case_sensitive=False), default=None,
              help="Measure of V_D: EAS (default; design airspeeds are EAS) or TAS.")
@click.option("--factor", type=click.FloatRange(1.0, 2.0), default=None,
              help="Required speed = FACTOR x V_D (default 1.2, 14 CFR 23.629(c); 1.15 for 25.629(b)(1)).")
@click.option("--failure-factor", type=click.FloatRange(1.0, 2.0), default=None,
              help="Factor on V_D for failure cases (default: --factor; 1.0 per 25.629(b)(2)).")
@click.option("--damping-margin", type=click.FloatRange(0.0, 1.0, min_open=True, max_open=True), default=None, metavar="G",
              help="Also require every tracked mode's g <= -G up to V_D.")
@click.option("--altitudes", "altitudes_text", default=None, metavar="START:STOP:COUNT|H1,H2,...",
              help="ISA altitudes (m) of the envelope, e.g. 0:3000:4; each is a set of cases besides the model's own.")
@output_option("--report", "report_file", "Write the self-contained HTML report to FILE.")
@click.option("--document", default=None, metavar="NUMBER",
              help="Document number of the report (default: DPF- and the first 8 hex digits of the model file's SHA-256).")
@click.option("--revision", default="A", show_default=True, help="Revision of the report.")
@netcdf_option
@click.option("--json", "as_json", is_flag=True, help="Print a JSON object instead of a table.")
@execution_options
def command(model_file, dive_speed, speed_measure, factor, failure_factor, damping_margin, altitudes_text, report_file,
            document, revision, netcdf_file, as_json, workers, scheduler, store, patience, quiet) -> None:
    """Clear the model for flutter, whirl flutter and divergence up to FACTOR x V_D, case by case."""
    from dpflutter.clearance.run import flutter_clearance

    model = load(model_file)
    altitudes = None if altitudes_text is None else [float(h) for h in parse_values(altitudes_text)]
    result = flutter_clearance(model, dive_speed, measure=speed_measure, factor=factor, failure_factor=failure_factor,
                       damping_margin=damping_margin, altitudes=altitudes, workers=workers, scheduler=scheduler,
                       store=store, progress=not quiet, patience=patience)
    echo_study_footer(result, store)
    if netcdf_file:
        write_netcdf(result, netcdf_file)
    if report_file:
        from dpflutter.clearance.report import write_report

        wrote(write_report(result, report_file, model_file, document, revision))
    if as_json:
        echo_json(result.as_dict())
    else:
        print_table(result)
    if not result.passed:
        raise SystemExit(NOT_CLEARED)


def print_table(result) -> None:
    """The cases, one row each; a case name too long for the terminal stands on its own line above its row."""
    rules = result.requirement
    unit = f"m/s {rules.measure}"
    click.echo(result.name)
    click.echo(f"flutter clearance, required speed {rules.required_speed:.2f} {unit} = {rules.factor:g} x V_D "
               f"({rules.dive_speed:g} {unit})")
    click.echo("")
    numbers = f"  {'required':>9}  {'critical':>9}  {'type':<10}  {'margin':>8}  verdict"
    size = max(len(c.name) for c in result.cases)
    alone = size + len(numbers) > width()
    size = 4 if alone else size
    click.echo(f"{'case':<{size}}{numbers}")
    for case, record, verdict in zip(result.cases, result.records, result.verdicts):
        critical = "-" if verdict.critical_speed is None else f"{verdict.critical_speed:.2f}"
        margin = "stable" if verdict.margin is None else f"{100 * verdict.margin:+.2f} %"
        row = (f"  {verdict.required_speed:>9.2f}  {critical:>9}  {record.get('critical_type') or 'none':<10}  {margin:>8}  "
               f"{'pass' if verdict.passed else 'FAIL'}")
        if alone:
            click.echo(case.name)
            click.echo(f"{'':<{size}}{row}")
        else:
            click.echo(f"{case.name:<{size}}{row}")
    click.echo("")
    click.echo(f"governing case: {result.governing.name}")
    click.echo(f"verdict: {'CLEARED' if result.passed else 'NOT CLEARED'} ({sum(v.passed for v in result.verdicts)} of "
               f"{len(result.cases)} cases pass)")
