"""``dpflutter convergence``: natural frequencies against the number of elements (paper Fig. 5)."""

from __future__ import annotations

import click
import numpy as np

from dpflutter.cli.options import wrote, echo_json, json_option, load, model_argument, plot_option
from dpflutter.studies.convergence import convergence


@click.command("convergence")
@model_argument
@click.option("--max-elements", default=10, show_default=True, type=click.IntRange(1, 200))
@click.option("--modes", "n_modes", default=6, show_default=True, type=click.IntRange(1, 50))
@json_option
@plot_option
def command(model_file: str, max_elements: int, n_modes: int, as_json: bool, plot_dir: str | None) -> None:
    """Clean-wing natural frequencies (Hz) for 1..MAX elements."""
    model = load(model_file)
    study = convergence(model, max_elements, n_modes)
    if plot_dir:
        from dpflutter.plot.convergence import write_convergence

        wrote(write_convergence(study, plot_dir, model.name))
    if as_json:
        echo_json(study.as_dict())
        return
    click.echo(f"{model.name}: clean-wing natural frequencies (Hz)")
    header = "".join(f"{d[:18]:>20}" for d in study.descriptions)
    click.echo(f"{'elements':>8}{header}")
    for n, row in zip(study.elements, study.frequencies_hz):
        click.echo(f"{n:>8}" + "".join(f"{f:>20.3f}" if np.isfinite(f) else f"{'-':>20}" for f in row))
