"""Field paths into a model: ``propellers[0].span_position``, ``wing.bending_stiffness``, ``wing.chord[1]``.

A path names one numeric leaf of ``Model.model_dump()``. Setting values returns a new model that
has been validated again through the schema, so a swept value can never produce a model that the
model file itself would refuse.
"""

from __future__ import annotations

import copy
import re
from typing import Any, Mapping

from pydantic import ValidationError

from dpflutter.errors import StudyError
from dpflutter.model.load import format_path
from dpflutter.model.schema import Model

_PATH = re.compile(r"[A-Za-z_]\w*(\[\d+\]|\.[A-Za-z_]\w*)*")
_PART = re.compile(r"([A-Za-z_]\w*)|\[(\d+)\]")


def parse_path(path: str) -> tuple:
    """``"propellers[0].span_position"`` -> ``("propellers", 0, "span_position")``."""
    if not _PATH.fullmatch(path):
        raise StudyError(f"{path!r}: not a field path; write it like propellers[0].span_position or wing.chord[0]")
    return tuple(name if name else int(index) for name, index in _PART.findall(path))


def _leaf(data: dict, path: str) -> tuple[Any, Any]:
    """(container, key) of the leaf ``path`` names in ``data``; StudyError naming the path if absent."""
    parts = parse_path(path)
    node: Any = data
    for depth, part in enumerate(parts):
        container = node
        here = format_path(parts[: depth + 1])
        if isinstance(part, int):
            if not isinstance(node, list):
                raise StudyError(f"{path}: {format_path(parts[:depth]) or 'the model'} is not a list")
            if part >= len(node):
                raise StudyError(f"{path}: no such field: {format_path(parts[:depth])} has {len(node)} entries")
        elif not isinstance(node, dict) or part not in node:
            raise StudyError(f"{path}: no such field ({here} is not in the model; see docs/model-file.md)")
        node = node[part]
    if isinstance(node, bool) or not (node is None or isinstance(node, (int, float))):
        hint = f"; address one entry, e.g. {path}[0]" if isinstance(node, list) else ""
        raise StudyError(f"{path}: is {node!r}, not a number{hint}")
    return container, parts[-1]


def check_path(model: Model, path: str) -> None:
    """Raise StudyError unless ``path`` names a numeric (or unset optional) field of ``model``."""
    _leaf(model.model_dump(mode="json"), path)


def with_values(data: dict, values: Mapping[str, float]) -> Model:
    """A validated model: ``data`` (a ``Model.model_dump(mode="json")``, left unchanged) with each path set.

    Raises StudyError naming every path and value when the result is not a valid model.
    """
    changed = copy.deepcopy(data)
    for path, value in values.items():
        container, key = _leaf(changed, path)
        container[key] = value
    try:
        return Model.model_validate(changed)
    except ValidationError as exc:
        where = ", ".join(f"{path} = {value!r}" for path, value in values.items())
        rules = "; ".join(f"{format_path(tuple(e['loc']))}: {e['msg'].removeprefix('Value error, ')}" for e in exc.errors())
        raise StudyError(f"{where}: makes an invalid model: {rules}") from None
