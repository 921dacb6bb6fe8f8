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


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _leaf(data: dict, path: str) -> tuple[Any, Any]:
    """(container, key) of the leaf ``path`` names in ``data``; StudyError naming the path if absent.

    An entry ``[0]`` or ``[1]`` of a property given as one number (``wing.bending_stiffness[1]`` of a
    uniform wing) addresses the root or tip value of the same property written ``[v, v]``: ``data``
    is changed to that equivalent form (the schema decides whether the property may taper).
    """
    parts = parse_path(path)
    node: Any = data
    parent: Any = None
    for depth, part in enumerate(parts):
        here = format_path(parts[: depth + 1])
        if isinstance(part, int):
            if _is_number(node) and depth == len(parts) - 1 and part in (0, 1):
                node = [node, node]
                parent[parts[depth - 1]] = node
            if not isinstance(node, list):
                raise StudyError(f"{path}: {format_path(parts[:depth]) or 'the model'} is not a list")
            if part >= len(node):
                raise StudyError(f"{path}: no such field: {format_path(parts[:depth])} has {len(node)} entries")
        elif not isinstance(node, dict) or part not in node:
            raise StudyError(f"{path}: no such field ({here} is not in the model; see docs/model-file.md)")
        parent, node = node, node[part]
    if not (node is None or _is_number(node)):
        hint = f"; address one entry, e.g. {path}[0]" if isinstance(node, list) else ""
        raise StudyError(f"{path}: is {node!r}, not a number{hint}")
    return parent, parts[-1]


def check_path(model: Model, path: str, data: dict | None = None) -> None:
    """Raise StudyError unless ``path`` names a numeric (or unset optional) field of ``model``.

    data: ``model.model_dump(mode="json")`` if already at hand (left unchanged).
    """
    data = model.model_dump(mode="json") if data is None else data
    changed = _copied_along(data, [path])
    container, key = _leaf(changed, path)
    if changed != data:  # a number addressed as [root, tip]: may it taper?
        try:
            with_values(changed, {path: container[key]})
        except StudyError:
            owner = format_path(parse_path(path)[:-1])
            raise StudyError(f"{path}: {owner} is one number, not a property that may be given as [root, tip]") from None


def _copied_along(data: dict, paths) -> dict:
    """``data`` with the containers on each path copied (shallow), the rest shared: all that
    :func:`_leaf` may change, at a fraction of a deep copy's cost (a design study changes a few
    leaves of a model thousands of times). Validation only reads what is shared."""
    root = dict(data)
    for path in paths:
        node: Any = root
        for part in parse_path(path)[:-1]:
            try:
                child = node[part]
            except (KeyError, IndexError, TypeError):
                break  # _leaf reports the missing field
            if not isinstance(child, (dict, list)):
                break
            child = dict(child) if isinstance(child, dict) else list(child)
            node[part] = child
            node = child
    return root


def value_of(data: dict, path: str) -> float:
    """The number at ``path`` in ``data`` (a ``Model.model_dump(mode="json")``); StudyError unless it is a set
    real number (a whole-number count or an unset optional field has no value to vary continuously)."""
    container, key = _leaf(_copied_along(data, [path]), path)
    value = container[key]
    if value is None:
        raise StudyError(f"{path}: is not set (its default is computed from other fields); give it a value in the model file")
    if isinstance(value, int):
        raise StudyError(f"{path}: is a whole number ({value}), not a continuous quantity")
    return float(value)


def with_values(data: dict, values: Mapping[str, float]) -> Model:
    """A validated model: ``data`` (a ``Model.model_dump(mode="json")``, left unchanged) with each path set.

    Raises StudyError naming every path and value when the result is not a valid model.
    """
    changed = _copied_along(data, values)
    for path, value in values.items():
        container, key = _leaf(changed, path)
        container[key] = value
    where = ", ".join(f"{path} = {value!r}" for path, value in values.items())
    return validated(changed, where)


def validated(data: dict, where: str) -> Model:
    """``Model.model_validate(data)``; StudyError ``"{where}: makes an invalid model: ..."`` if it is not one."""
    try:
        return Model.model_validate(data)
    except ValidationError as exc:
        rules = "; ".join(f"{format_path(tuple(e['loc']))}: {e['msg'].removeprefix('Value error, ')}" for e in exc.errors())
        raise StudyError(f"{where}: makes an invalid model: {rules}") from None


def apply_changes(data: dict, changes: Mapping[str, Any]) -> dict:
    """A copy of ``data`` (model-file data, a dump or the file as read) with each path set to its value.

    Unlike :func:`with_values`, a value may be a list (a ``[root, tip]`` property) or None (unset
    an optional key), and a path's last key may be absent (``propellers[0].rpm`` on a file that
    gives ``advance_ratio``): it is added, so that the changes of a clearance case apply to the
    model file as written. The result is not validated.
    """
    changed = copy.deepcopy(data)
    for path, value in changes.items():
        node, last = _parent(changed, path)
        if isinstance(last, int) != isinstance(node, list) or (isinstance(last, int) and not _has(node, last)):
            raise StudyError(f"{path}: no such field ({format_path(parse_path(path))} is not in the model)")
        node[last] = copy.deepcopy(value)
    return changed


def value_at(data: dict, path: str) -> Any:
    """The value (number, list, None, ...) that ``path`` names in ``data``; StudyError if there is none."""
    node, last = _parent(data, path)
    if not _has(node, last):
        raise StudyError(f"{path}: no such field ({format_path(parse_path(path))} is not in the model; see docs/model-file.md)")
    return node[last]


def _parent(data: dict, path: str) -> tuple[Any, str | int]:
    """(container, last key) of ``path`` in ``data``: every part but the last must exist."""
    parts = parse_path(path)
    node: Any = data
    for depth, part in enumerate(parts[:-1]):
        step = node[part] if _has(node, part) else None
        if not isinstance(step, (dict, list)):
            raise StudyError(f"{path}: no such field ({format_path(parts[: depth + 1])} is not in the model)")
        node = step
    return node, parts[-1]


def _has(node: Any, part: str | int) -> bool:
    if isinstance(part, int):
        return isinstance(node, list) and part < len(node)
    return isinstance(node, dict) and part in node


#: Sections and fields that are no design quantity: solver settings, the sweep grid and the
#: clearance requirement, which say how the answer is computed or judged, not what is analysed
#: (their derivatives are zero by construction).
NOT_DESIGN = ("name", "analysis", "clearance", "flight.speed_range", "flight.speed_points")


def continuous_fields(model: Model) -> list[str]:
    """Paths of every set real-valued field of ``model`` that describes the design, in file order.

    Left out: :data:`NOT_DESIGN`, whole-number counts, unset optional fields, and the off-diagonal
    entries of a 6x6 ``stiffness_matrix`` (one entry alone cannot change: the law must stay symmetric).
    """
    out = []

    def walk(node, parts):
        path = format_path(parts)
        if any(path == skip or path.startswith(skip + ".") for skip in NOT_DESIGN):
            return
        if isinstance(node, dict):
            for key, value in node.items():
                walk(value, parts + (key,))
        elif isinstance(node, list):
            matrix = parts and parts[-1] == "stiffness_matrix"
            for i, value in enumerate(node):
                if matrix:
                    out.append(format_path(parts + (i, i)))
                else:
                    walk(value, parts + (i,))
        elif isinstance(node, float):
            out.append(path)

    walk(model.model_dump(mode="json"), ())
    return out


def field_unit(model: Model, path: str) -> str:
    """The unit of the field ``path`` as the schema states it (the description before its first ';':
    ``N m^2``, ``kg``, ``-``, ``fraction of the semi-span``, ...)."""
    return field_description(model, path).split(";")[0]


def field_description(model: Model, path: str) -> str:
    """The schema's description of the field ``path`` (its unit, then what it is)."""
    node: Any = model
    owner, name = None, None
    for part in parse_path(path):
        if isinstance(part, str):
            owner, name = node, part
            node = getattr(node, part)
        elif isinstance(node, (list, tuple)):
            node = node[part]
    return type(owner).model_fields[name].description or "-"
