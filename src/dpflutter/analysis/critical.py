"""Critical speeds of one configuration, without the curves: the entry point of design studies."""

from __future__ import annotations

from functools import partial

from dpflutter.analysis.basis import prepare
from dpflutter.analysis.fast import search
from dpflutter.model.schema import Model

#: The keys of :func:`critical_speeds`: the summary less the per-mode lists.
CRITICAL_KEYS = (
    "critical_speed", "critical_type", "critical_frequency_hz", "critical_mode",
    "flutter_speed", "flutter_frequency_hz", "flutter_mode", "divergence_speed",
)


def critical_speeds(model: Model, case: str = "coupled") -> dict:
    """Critical, flutter and divergence speeds of one configuration, without the curves.

    The entry point of design studies: returns the JSON summary of :meth:`FlutterResult.summary`
    less the per-mode lists. Same answer as :func:`dpflutter.analysis.analyze` within the
    model's speed tolerance (tests/test_analysis_fast.py), computed by the fast :func:`search`
    on the basis :func:`dpflutter.analysis.basis.prepare` chooses.
    """
    problem, choice, result = prepare(model, case, partial(search, curves=False), searched=True)
    summary = result.summary()
    return {k: summary[k] for k in CRITICAL_KEYS}
