"""Errors that the command line reports as one clear line each, without a traceback."""

from __future__ import annotations

import logging
import os
import sys
import warnings

#: Notes about how a job runs (not about the results): silent in scripts, printed by the CLI.
log = logging.getLogger("dpflutter")

_PACKAGE = os.path.dirname(os.path.abspath(__file__))


class DpflutterError(Exception):
    """Base class: an error whose message is meant for the user, not a bug.

    ``problems`` holds one line per problem (newlines inside a problem are replaced by spaces,
    so that every problem prints as exactly one line).
    """

    exit_code = 2

    def __init__(self, problems: list[str] | str):
        items = [problems] if isinstance(problems, str) else list(problems)
        self.problems = [" ".join(str(p).splitlines()) for p in items] or ["unknown problem"]
        super().__init__("\n".join(self.problems))


class ModelError(DpflutterError):
    """The model file is missing, unreadable or invalid; one entry per problem."""


class AnalysisError(DpflutterError):
    """A valid model that cannot be analysed (for example too large for memory)."""


class ModelWarning(UserWarning):
    """A valid model with something the user should know (printed as ``warning: ...``)."""


def warn(message: str) -> None:
    """Issue a :class:`ModelWarning` attributed to the caller's line: the first frame outside dpflutter."""
    level, frame = 2, sys._getframe(1)  # stacklevel 2: the caller of warn()
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(_PACKAGE + os.sep):
        level, frame = level + 1, frame.f_back
    warnings.warn(ModelWarning(message), stacklevel=level)


class StudyError(DpflutterError):
    """A design study that cannot be set up: unknown field path, bad value list, layout that does not fit."""


class ClusterError(StudyError):
    """A Dask cluster that stopped serving a study: scheduler lost, workers dead or never started, no progress."""


class StoreError(DpflutterError):
    """A result store that cannot be used: not a dpflutter store, or in use by another study."""


class ClearanceError(DpflutterError):
    """A flutter clearance that cannot be set up: no dive speed, a sweep too short for it, a bad tolerance."""


class OutputError(DpflutterError):
    """An output file or folder that cannot be written: checked before the work, or failing while written."""
