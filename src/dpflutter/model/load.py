"""Load a model file (YAML or JSON) into a validated :class:`~dpflutter.model.schema.Model`.

Every problem becomes one line ``file:line: field.path: value: rule``; all problems are
reported at once through :class:`ModelError`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from dpflutter.errors import ModelError
from dpflutter.model.schema import Model


class _LineLoader(yaml.SafeLoader):
    """Safe YAML loader that refuses duplicate keys and remembers the line of every key."""


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    mapping: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in mapping:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark
            )
        mapping[key] = loader.construct_object(value_node, deep=True)
    return mapping


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _key_lines(node: yaml.Node, prefix: tuple = ()) -> dict[tuple, int]:
    """Map every path (tuple of keys and indices) to its 1-based line in the file."""
    lines: dict[tuple, int] = {}
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            path = prefix + (key_node.value,)
            lines[path] = key_node.start_mark.line + 1
            lines.update(_key_lines(value_node, path))
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            lines[prefix + (i,)] = item.start_mark.line + 1
            lines.update(_key_lines(item, prefix + (i,)))
    return lines


def format_path(path: tuple) -> str:
    """``('propellers', 0, 'rpm')`` -> ``propellers[0].rpm``."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def _line_of(path: tuple, lines: dict[tuple, int]) -> int | None:
    while path:
        if path in lines:
            return lines[path]
        path = path[:-1]
    return None


def parse_text(text: str, source: str = "<model>") -> tuple[Any, dict[tuple, int]]:
    """Parse YAML (a superset of JSON) text; return the data and the line of every key."""
    try:
        node = yaml.compose(text, Loader=_LineLoader)
        data = yaml.load(text, Loader=_LineLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f"{source}:{mark.line + 1}" if mark else source
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ModelError([f"{where}: not a valid YAML/JSON file: {problem}"]) from None
    return data, (_key_lines(node) if node is not None else {})


def _value_of(data: Any, path: tuple) -> Any:
    for part in path:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def model_from_data(data: Any, source: str = "<model>", lines: dict[tuple, int] | None = None) -> Model:
    """Validate already-parsed data; raise :class:`ModelError` listing every problem."""
    lines = lines or {}
    if data is None:
        raise ModelError([f"{source}: the file is empty: expected a mapping with 'flight' and 'wing'"])
    if not isinstance(data, dict):
        raise ModelError([f"{source}: the top level must be a mapping (key: value), got {type(data).__name__}"])
    try:
        return Model.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            path = tuple(p for p in err["loc"] if not (isinstance(p, str) and p in _UNION_TAGS))
            line = _line_of(path, lines)
            where = f"{source}:{line}" if line else source
            value = err.get("input") if err["type"] != "missing" else None
            shown = "" if err["type"] == "missing" else f": value {_short(value)}"
            problems.append(f"{where}: {format_path(path)}{shown}: {_rule(err)}")
        raise ModelError(_dedupe(problems)) from None


_UNION_TAGS = {"float", "tuple[float, float]", "function-after[_check(), Flight]"}


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _rule(err: dict) -> str:
    kind = err["type"]
    if kind == "missing":
        return "required key is missing"
    if kind == "extra_forbidden":
        return "unknown key (see docs/model-file.md for the vocabulary)"
    message = err["msg"]
    return message.removeprefix("Value error, ")


def _dedupe(items: list[str]) -> list[str]:
    seen: dict[str, None] = {}
    for item in items:
        seen.setdefault(item, None)
    return list(seen)


def load_model(path: str | Path) -> Model:
    """Read and validate a model file (YAML or JSON). Raise :class:`ModelError` on any problem."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ModelError([f"{path}: no such file"]) from None
    except IsADirectoryError:
        raise ModelError([f"{path}: is a directory, expected a model file"]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ModelError([f"{path}: cannot be read: {exc}"]) from None
    if not text.strip():
        raise ModelError([f"{path}: the file is empty: expected a mapping with 'flight' and 'wing'"])
    data, lines = parse_text(text, str(path))
    return model_from_data(data, str(path), lines)
