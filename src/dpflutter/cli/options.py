"""Options shared by several commands."""

from __future__ import annotations

import json
import math
import shutil
import textwrap

import click

from dpflutter.io.outputs import check_output
from dpflutter.io.tables import wrap_terms
from dpflutter.model.load import load_model
from dpflutter.model.schema import CASES

model_argument = click.argument("model_file", type=str)  # the loader reports missing files and folders itself
case_option = click.option(
    "--case",
    type=click.Choice(CASES),
    default="coupled",
    show_default=True,
    help="coupled: wing and propellers; wing-only: clean wing; propellers-only: rigid wing.",
)
json_option = click.option("--json", "as_json", is_flag=True, help="Print a JSON object instead of a table.")


def output_option(option: str, name: str, help: str, folder: bool = False, metavar: str = "FILE"):
    """An output file (or ``folder``) option, checked while the command line is read, before any work:
    a path that cannot be written is one line and exit code 2 (:func:`dpflutter.io.outputs.check_output`)."""

    def check(ctx, param, value):
        check_output(option, value, folder)
        return value

    return click.option(option, name, type=str, default=None, metavar=metavar, callback=check, help=help)


plot_option = output_option("--plot", "plot_dir", "Write PNG plots into DIR.", folder=True, metavar="DIR")
netcdf_option = output_option(
    "--netcdf", "netcdf_file", "Write the results as a netCDF file (an xarray Dataset; complex values as _real/_imag).")


def write_netcdf(result, path: str) -> None:
    """Write ``result.to_xarray()`` to ``path`` as netCDF and say so."""
    from dpflutter.io.labelled import write_netcdf as write

    wrote(write(result.to_xarray(), path))


def load(path: str):
    """Load and validate a model file (errors are reported by the command group)."""
    return load_model(path)


def echo_json(data) -> None:
    """Print ``data`` as JSON on stdout; stdout that cannot be written (a full disk) is one line."""
    import os
    import sys

    from dpflutter.errors import OutputError

    text = json.dumps(_finite(data), indent=2, allow_nan=False, default=float)
    try:
        click.echo(text)
        sys.stdout.flush()
    except OSError as exc:
        sys.stdout = open(os.devnull, "w")  # atomic-ok: nothing more goes to the broken stdout, not even at exit
        raise OutputError(f"--json: cannot write to stdout ({exc.strerror or exc})") from None


def _finite(data):
    """Replace NaN and infinities by None (JSON has no NaN)."""
    if isinstance(data, dict):
        return {k: _finite(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_finite(v) for v in data]
    if isinstance(data, float) and not math.isfinite(data):
        return None
    return data


def execution_options(command):
    """``--workers``, ``--scheduler``, ``--store``, ``--patience`` and ``--no-progress`` of the design studies."""
    options = (
        click.option("--workers", type=click.IntRange(1, 4096), default=None,
                     help="Run on a local Dask cluster of N worker processes (default: serially)."),
        click.option("--scheduler", default=None, metavar="ADDRESS",
                     help="Run on an existing Dask scheduler, e.g. tcp://127.0.0.1:8786."),
        output_option("--store", "store", "SQLite file keeping each finished point; rerun with it to resume."),
        click.option("--patience", type=click.FloatRange(0.1, 1e5), default=None, metavar="SECONDS",
                     help="On Dask: stop when no worker is connected or no task finishes for this long (default 60)."),
        click.option("--no-progress", "quiet", is_flag=True, help="No progress bar on stderr."),
    )
    for option in reversed(options):
        command = option(command)
    return command


def echo_study_footer(outcome, store: str | None) -> None:
    """One line on stderr: points computed now, reused from the store, wall time (s)."""
    where = f" (store {store})" if store else ""
    click.echo(f"{outcome.computed} points computed, {outcome.reused} from the store{where}, {outcome.seconds:.1f} s", err=True)


def wrote(path) -> None:
    """Tell the user (on stderr, so stdout stays clean for --json) that a file was written."""
    click.echo(f"wrote {path}", err=True)


def width() -> int:
    """Columns of the terminal (80 when not a terminal, as for a pipe or a file)."""
    return shutil.get_terminal_size((80, 24)).columns


def last_column(prefix: str, text: str) -> str:
    """``prefix`` + ``text``, the text wrapped under itself to fit :func:`width` (:func:`wrap_terms`)."""
    return wrap_terms(prefix, text, width())


def paragraph(prefix: str, text: str) -> str:
    """Prose after ``prefix``, wrapped under itself to fit :func:`width`."""
    return textwrap.fill(text, width(), initial_indent=prefix, subsequent_indent=" " * len(prefix))
