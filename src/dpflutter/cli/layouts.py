"""``dpflutter layouts``: critical speed against the number of engines (paper Figs. 8-9)."""

from __future__ import annotations

import click

from dpflutter.cli.options import (
    wrote,
    case_option, echo_json, width, echo_study_footer, execution_options, json_option, load, model_argument, plot_option,
)
from dpflutter.io.tables import study_text
from dpflutter.studies.layouts import PLACEMENTS, layouts, parse_engines


@click.command("layouts")
@model_argument
@click.option("--engines", "engines_text", default="1-5", show_default=True, metavar="N-M|N1,N2,...",
              help="Numbers of engines per semi-span.")
@click.option("--placement", type=click.Choice(PLACEMENTS), default="uniform", show_default=True,
              help="Spanwise rule: uniform strips, packed from the root or the tip, or centred on the first propeller.")
@click.option("--clearance", type=click.FloatRange(0.0, 10.0), default=0.1, show_default=True,
              help="Gap between neighbouring discs, as a fraction of the disc diameter.")
@click.option("--tip-mach", type=click.FloatRange(0.05, 1.4), default=0.7, show_default=True,
              help="Rotational blade-tip Mach number that sets each layout's rpm.")
@case_option
@json_option
@plot_option
@execution_options
def command(model_file, engines_text, placement, clearance, tip_mach, case, as_json, plot_dir,
            workers, scheduler, store, patience, quiet) -> None:
    """Scale the first propeller to N engines of equal total disc area and find each critical speed."""
    model = load(model_file)
    result = layouts(model, parse_engines(engines_text), placement, case, tip_mach=tip_mach, clearance=clearance,
                     workers=workers, scheduler=scheduler, store=store, progress=not quiet,
                     patience=patience)
    echo_study_footer(result, store)
    if plot_dir:
        from dpflutter.plot.studies import write_layouts

        for path in write_layouts(result, model, plot_dir):
            wrote(path)
    if as_json:
        echo_json(result.as_dict())
        return
    click.echo(model.name)
    click.echo(f"{placement} layouts, tip Mach {tip_mach:g}, case {case}")
    frame = result.to_dataframe()
    semi_span = model.wing.semi_span

    def where(i: int) -> list[str]:
        stations = ", ".join(f"{semi_span * s:.2f}" for s in frame["span_positions"].iloc[i])
        return [f"engines at {stations} m from the root (semi-span {semi_span:g} m)"]

    click.echo(study_text(frame, ["engines"], model.analysis.speed_tolerance, width(),
                          extra={"diameter": ("m", 3), "rpm": ("rev/min", 0)}, notes=where))
