"""``dpflutter convergence``: natural frequencies against the number of elements (paper Fig. 5)."""

from __future__ import annotations

import textwrap

import click
import numpy as np

from dpflutter.cli.options import wrote, echo_json, json_option, load, model_argument, plot_option, width
from dpflutter.studies.convergence import convergence


@click.command("convergence")
@model_argument
@click.option("--max-elements", default=10, show_default=True, type=click.IntRange(1, 200),
              help="Compute with 1, 2, ... up to this many beam elements.")
@click.option("--modes", "n_modes", default=6, show_default=True, type=click.IntRange(1, 50),
              help="Number of lowest clean-wing modes to follow.")
@json_option
@plot_option
def command(model_file: str, max_elements: int, n_modes: int, as_json: bool, plot_dir: str | None) -> None:
    """Clean-wing natural frequencies (Hz) against the number of beam elements, 1 to --max-elements."""
    model = load(model_file)
    study = convergence(model, max_elements, n_modes)
    if plot_dir:
        from dpflutter.plot.convergence import write_convergence

        wrote(write_convergence(study, plot_dir, model.name))
    if as_json:
        echo_json(study.as_dict())
        return
    click.echo(model.name)
    click.echo("clean-wing natural frequencies (Hz), modes named from the finest mesh")
    room = max(9, (width() - 8) // max(1, len(study.descriptions)) - 2)  # the columns fit the terminal
    heads = [textwrap.wrap(d, room) for d in study.descriptions]  # a name over several header lines
    size = max([9] + [len(part) for head in heads for part in head]) + 2
    rows = max(map(len, heads), default=1)
    for k in range(rows):
        label = "elements" if k == rows - 1 else ""
        click.echo((f"{label:>8}" + "".join(f"{(head[k - rows + len(head)] if k >= rows - len(head) else ''):>{size}}"
                                             for head in heads)).rstrip())
    for n, row in zip(study.elements, study.frequencies_hz):
        click.echo(f"{n:>8}" + "".join(f"{f:>{size}.3f}" if np.isfinite(f) else f"{'-':>{size}}" for f in row))
