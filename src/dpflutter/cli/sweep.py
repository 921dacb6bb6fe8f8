"""``dpflutter sweep``: critical speeds against one model field, or a map over two (paper Fig. 7)."""

from __future__ import annotations

import click

from dpflutter.cli.options import (
    wrote,
    case_option, echo_json, echo_study_footer, execution_options, json_option, load, model_argument, netcdf_option,
    output_option, plot_option, width, write_netcdf,
)
from dpflutter.errors import StudyError
from dpflutter.io.tables import study_csv, study_text
from dpflutter.studies.sweep import parse_values, sweep


@click.command("sweep")
@model_argument
@click.option("--param", "params", multiple=True, required=True, metavar="PATH",
              help="Model field to vary, e.g. propellers[0].span_position; give it twice for a 2-D map.")
@click.option("--values", "values", multiple=True, required=True, metavar="START:STOP:COUNT|V1,V2,...",
              help="Values of the matching --param (inclusive linspace or a comma list), in its SI unit.")
@case_option
@json_option
@output_option("--csv", "csv_file", "Write one row per point to FILE.")
@netcdf_option
@plot_option
@execution_options
def command(model_file, params, values, case, as_json, csv_file, netcdf_file, plot_dir, workers, scheduler, store,
            patience, quiet) -> None:
    """Critical, flutter and divergence speeds over a grid of values of model fields."""
    if len(params) != len(values):
        raise StudyError(f"give one --values per --param (got {len(params)} --param and {len(values)} --values)")
    if len(set(params)) != len(params):
        raise StudyError(f"--param given twice with the same path: {', '.join(params)}")
    model = load(model_file)
    grid = {path: parse_values(text, model) for path, text in zip(params, values)}
    result = sweep(model, grid, case, workers=workers, scheduler=scheduler, store=store, progress=not quiet,
                   patience=patience)
    echo_study_footer(result, store)
    frame = result.to_dataframe()
    if csv_file:
        wrote(study_csv(frame, csv_file))
    if netcdf_file:
        write_netcdf(result, netcdf_file)
    if plot_dir:
        from dpflutter.plot.studies import write_sweep

        wrote(write_sweep(result, plot_dir, model.name))
    if as_json:
        echo_json(result.as_dict())
        return
    click.echo(model.name)
    click.echo(f"case {case}, {len(frame)} points")
    click.echo(study_text(frame, list(result.params), model.analysis.speed_tolerance, width()))
