"""``dpflutter modes``: in-vacuo natural frequencies and mode descriptions."""

from __future__ import annotations

import click

from dpflutter.cli.options import wrote, echo_json, case_option, json_option, load, model_argument, plot_option, last_column


@click.command("modes")
@model_argument
@case_option
@click.option("--count", default=10, show_default=True, type=click.IntRange(1, 10000), help="Modes to print.")
@json_option
@plot_option
def command(model_file: str, case: str, count: int, as_json: bool, plot_dir: str | None) -> None:
    """Natural frequencies (Hz) and dominant motion of each in-vacuo mode."""
    from dpflutter.analysis import Problem

    model = load(model_file)
    problem = Problem(model, case, None)
    system, modes = problem.system, problem.named_vacuum_modes
    if plot_dir:
        from dpflutter.plot.modes import write_mode_shapes
        from dpflutter.structure.assembly import WingStructure

        node_y = WingStructure(model.wing).mesh.node_y
        propeller_y = [p.span_position * model.wing.semi_span for p in model.propellers]
        for path in write_mode_shapes(modes, system.physical_labels, node_y, plot_dir, count, propeller_y):
            wrote(path)
    if as_json:
        echo_json(
            {
                "name": model.name,
                "case": case,
                "natural_frequencies_hz": modes.frequencies_hz.tolist(),
                "modes": modes.descriptions,
            }
        )
        return
    click.echo(model.name)
    click.echo(f"{case}, in vacuo, {model.wing.elements} elements, {system.n} DOFs")
    click.echo(f"{'mode':>4}  {'frequency (Hz)':>14}  shape")
    for i in range(min(count, modes.frequencies_hz.size)):
        click.echo(last_column(f"{i + 1:>4}  {modes.frequencies_hz[i]:>14.3f}  ", modes.descriptions[i]))
