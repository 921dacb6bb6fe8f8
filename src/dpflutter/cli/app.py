"""The ``dpflutter`` command group and its error handling.

User errors (bad model file, bad option value) print one line per problem on stderr and exit
with code 2, without a traceback; ``--debug`` shows the traceback. Model warnings
(:class:`~dpflutter.errors.ModelWarning`) print as ``warning: ...`` lines on stderr, notes on how a job
runs (the ``dpflutter`` logger, silent in scripts) as ``note: ...`` lines.
"""

from __future__ import annotations

import logging
import sys
import warnings
from importlib import import_module

import click

from dpflutter.errors import DpflutterError, ModelWarning, log

#: Command modules; each defines ``command`` (a click command).
COMMANDS = ("modes", "convergence", "flutter", "sweep", "layouts", "clearance", "sensitivities")


class Group(click.Group):
    """Click group that turns DpflutterError into clean one-line messages.

    Its commands are imported when used (``dpflutter flutter`` loads neither the studies, the
    plots nor the clearance code; ``dpflutter --help`` loads them all for their help lines).
    """

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, name: str) -> click.Command | None:
        if name not in COMMANDS:
            return None
        return import_module(f"dpflutter.cli.{name}").command

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        """``--debug`` may stand anywhere on the line (``dpflutter flutter m.yaml --debug``)."""
        end = args.index("--") if "--" in args else len(args)  # after '--' everything is an argument
        if "--debug" in args[:end]:
            args = ["--debug"] + [a for a in args[:end] if a != "--debug"] + args[end:]
        return super().parse_args(ctx, args)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        """Each command with its whole first sentence, wrapped, never cut with '...'."""
        rows = []
        for name in self.list_commands(ctx):
            command = self.get_command(ctx, name)
            rows.append((name, " ".join((command.help or "").split("\n\n")[0].split())))
        with formatter.section("Commands"):
            formatter.write_dl(rows)

    def invoke(self, ctx: click.Context):
        _print_notes()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("always", ModelWarning)
                warnings.showwarning = _show_warning
                return super().invoke(ctx)
        except DpflutterError as exc:
            if ctx.params.get("debug"):
                raise
            for line in exc.problems:
                click.echo(f"error: {line}", err=True)
            ctx.exit(exc.exit_code)
        except KeyboardInterrupt:
            if ctx.params.get("debug"):
                raise
            click.echo("interrupted: stopped at Ctrl-C; every point already finished is in the store, if one was given",
                       err=True)
            ctx.exit(INTERRUPTED)


#: Exit code after Ctrl-C (128 + SIGINT, the shell's convention).
INTERRUPTED = 130


def _print_notes() -> None:
    """How a job runs (the ``dpflutter`` logger's info lines) prints as ``note: ...`` lines on stderr."""
    if not any(isinstance(h, _NoteHandler) for h in log.handlers):
        log.addHandler(_NoteHandler())
        log.setLevel(logging.INFO)


class _NoteHandler(logging.Handler):
    def emit(self, record: logging.LogRecord) -> None:
        click.echo(f"note: {record.getMessage()}", err=True)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Model warnings print as one ``warning: ...`` line; others as Python prints them."""
    if issubclass(category, ModelWarning):
        click.echo(f"warning: {' '.join(str(message).splitlines())}", err=True)
    else:
        sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--debug", is_flag=True, help="Show tracebacks for errors (anywhere on the command line).")
@click.version_option(package_name="dpflutter")
def cli(debug: bool) -> None:
    """dpflutter: aeroelastic stability of distributed-propulsion wings (SI units; frequencies in Hz, rotor speeds in rev/min)."""


def main() -> None:
    cli(standalone_mode=True)
