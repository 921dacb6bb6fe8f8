"""Load a model file (YAML or JSON) into a validated :class:`~dpflutter.model.schema.Model`.

Every problem becomes one line ``file:line: field.path: value V: rule`` (the line where it is
known, the value where there is one); all problems are reported at once through
:class:`ModelError`. Nothing a file contains makes the loader fail in any other way: this is
fuzzed by ``tests/reliability/test_fuzz_loader.py``. What is checked: ``docs/reliability.md``.
"""

from __future__ import annotations

import difflib
import reprlib
import typing
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from dpflutter.errors import ModelError, warn
from dpflutter.model.schema import PROBLEMS, Model, colocated_propellers

#: A model file is a few kB; anything larger than this is not one (and could exhaust memory).
MAX_FILE_BYTES = 10 * 1024 * 1024
#: At most this many problems are listed; the last line says how many more there are.
MAX_PROBLEMS = 50


class _LineLoader(yaml.SafeLoader):
    """Safe YAML loader: refuses duplicate keys, reads 1e5 as a number (YAML 1.2), keeps merges."""


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen: set = set()
    for key_node, _ in node.value:  # explicit keys only: a '<<' merge may be overridden
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue
        key = loader.construct_object(key_node, deep=True)
        try:
            duplicate = key in seen
        except TypeError:
            raise yaml.constructor.ConstructorError(
                None, None, "a key must be text or a number, not a list or mapping", key_node.start_mark
            ) from None
        if duplicate:
            raise yaml.constructor.ConstructorError(None, None, f"duplicate key {key!r}", key_node.start_mark)
        seen.add(key)
    loader.flatten_mapping(node)
    mapping: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                None, None, "a key must be text or a number, not a list or mapping", key_node.start_mark
            ) from None
        mapping[key] = loader.construct_object(value_node, deep=True)
    return mapping


def _construct_int(loader: _LineLoader, node: yaml.ScalarNode):
    """An integer, or its text when Python refuses to convert it (over 4300 digits): the schema then
    reports it, with its field and line, as too long to be a number."""
    try:
        return yaml.constructor.SafeConstructor.construct_yaml_int(loader, node)
    except ValueError:
        return node.value


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LineLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)
# YAML 1.1 (PyYAML) reads 7e5 as text; YAML 1.2 and JSON read it as a number, as users mean it.
_LineLoader.yaml_implicit_resolvers = {k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_LineLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    __import__("re").compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _key_lines(root: yaml.Node) -> dict[tuple, int]:
    """Map every path (tuple of keys and indices) to its 1-based line in the file.

    Iterative, and each node is visited once: aliases (even recursive ones, or a "billion
    laughs" document) cost nothing; an aliased node's keys get the line of its first use.
    """
    lines: dict[tuple, int] = {}
    seen: set[int] = set()
    stack: list[tuple[yaml.Node, tuple]] = [(root, ())]
    while stack:
        node, prefix = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            for key_node, value_node in node.value:
                if not isinstance(key_node, yaml.ScalarNode):
                    continue
                path = prefix + (key_node.value,)
                lines.setdefault(path, key_node.start_mark.line + 1)
                stack.append((value_node, path))
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                lines.setdefault(prefix + (i,), item.start_mark.line + 1)
                stack.append((item, prefix + (i,)))
    return lines


def format_path(path: tuple) -> str:
    """``('propellers', 0, 'rpm')`` -> ``propellers[0].rpm``; odd keys are quoted."""
    out = ""
    for part in path:
        if isinstance(part, int) and not isinstance(part, bool):
            out += f"[{part}]"
        elif isinstance(part, str) and part.isidentifier():
            out += f".{part}" if out else part
        else:
            out += f"[{_short(part)}]"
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
        lines = _key_lines(node) if node is not None else {}
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f"{source}:{mark.line + 1}" if mark else source
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ModelError([f"{where}: not a valid YAML/JSON file: {_one_line(problem)}"]) from None
    except RecursionError:
        raise ModelError([f"{source}: not a valid model file: nested too deeply"]) from None
    return data, lines


def model_from_data(
    data: Any, source: str = "<model>", lines: dict[tuple, int] | None = None, *, check_memory: bool = True
) -> Model:
    """Validate already-parsed data; raise :class:`ModelError` listing every problem.

    check_memory: also refuse a model whose flutter sweep would not fit in this machine's
    memory (:mod:`dpflutter.model.resources`). Co-located propellers give a
    :class:`ModelWarning`.
    """
    lines = lines or {}
    if data is None:
        raise ModelError([f"{source}: the file is empty: expected a mapping with 'flight' and 'wing'"])
    if not isinstance(data, dict):
        raise ModelError([f"{source}: the top level must be a mapping (key: value), got {_kind(data)}"])
    try:
        model = Model.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            loc = tuple(p for p in err["loc"] if not _is_tag(p))
            if err["type"] == PROBLEMS:
                for rel, value, rule in err["ctx"]["problems"]:
                    problems.append(_line(source, lines, loc + tuple(rel), value, rule))
            else:
                value = err.get("input") if err["type"] != "missing" else None
                problems.append(_line(source, lines, loc, value, _rule(err, loc)))
        problems.sort(key=_line_number)  # in file order; stable for equal lines
        raise ModelError(_cap(_dedupe(problems), source)) from None
    except RecursionError:
        raise ModelError([f"{source}: not a valid model file: nested too deeply"]) from None
    if check_memory:
        from dpflutter.model.resources import memory_problem

        rule = memory_problem(model)
        if rule:
            raise ModelError([_line(source, lines, ("wing", "elements"), model.wing.elements, rule)])
    for i, j in colocated_propellers(model):
        where = _where(source, lines, ("propellers", j))
        warn(f"{where}: propellers[{j}] has the same hub and rotor plane as propellers[{i}]; "
             "they are analysed as superposed rotors (docs/reliability.md).")
    return model


def _where(source: str, lines: dict[tuple, int], path: tuple) -> str:
    line = _line_of(path, lines)
    return f"{source}:{line}" if line else source


def _line(source: str, lines: dict[tuple, int], path: tuple, value: Any, rule: str) -> str:
    shown = "" if value is None else f": value {_short(value)}"
    return _one_line(f"{_where(source, lines, path)}: {format_path(path)}{shown}: {rule}")


def _line_number(problem: str) -> int:
    """The line number of a formatted problem (0 if none), for sorting in file order."""
    head = problem.split(": ", 1)[0]
    number = head.rsplit(":", 1)[-1]
    return int(number) if number.isdigit() else 0


def _one_line(text: str) -> str:
    return " ".join(str(text).split("\n")).replace("\r", " ")


def _is_tag(part: Any) -> bool:
    """Pydantic's names of union members and validators in an error location (not user keys)."""
    return isinstance(part, str) and (part in _TAGS or part.startswith(("function-", "tuple[", "nullable[")))


_TAGS = {"float", "int", "str", "tuple[float, float]"}

_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict, _REPR.maxstring, _REPR.maxother = 2, 6, 6, 4, 40, 40
_REPR.maxlong = 40


def _short(value: Any) -> str:
    """A bounded one-line repr (safe on huge, deep or recursive values)."""
    if isinstance(value, tuple):
        value = list(value)
    text = _REPR.repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _kind(value: Any) -> str:
    return {str: "text", bool: "a boolean", type(None): "nothing", dict: "a mapping", list: "a list"}.get(
        type(value), type(value).__name__
    )


def field_info(path: tuple):
    """The pydantic FieldInfo of a model-file path (``('wing', 'chord')``), or None."""
    cls: Any = Model
    info = None
    for part in path:
        if isinstance(part, int):
            continue
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)) or part not in cls.model_fields:
            return None
        info = cls.model_fields[part]
        cls = _section_class(info.annotation)
    return info


def _section_class(annotation: Any) -> Any:
    """The BaseModel inside an annotation (``Wing``, ``tuple[Propeller, ...]``), if any."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        found = _section_class(arg)
        if found is not None:
            return found
    return None


def unit_of(info) -> str:
    """The unit of a field: its description up to the first ';' ('-' for none)."""
    text = (info.description or "") if info is not None else ""
    return text.split(";", 1)[0].strip() if ";" in text else "-"


_SYMBOLS = {"m", "kg", "kg/m", "kg m", "kg m^2", "N", "N m^2", "N, N m, N m^2", "Hz", "rev/min", "m/s", "kg/m^3", "rad", "1/rad"}


def _with_unit(rule: str, info) -> str:
    """Insert the field's unit after the requirement: 'must be in (0, 200] m, got ...'."""
    unit = unit_of(info)
    if unit in ("-", "count", "text", ""):
        return rule
    head, sep, tail = rule.partition(", got ")
    plain = unit in _SYMBOLS and any(head.startswith(w) for w in _RANGES)
    return head + (f" {unit}" if plain else f" ({unit})") + sep + tail


#: Rules that end in a number, after which a unit symbol reads naturally ("<= 200 m").
_RANGES = ("must be in ", "must be a fraction in ", "must be >", "must be <", "root value", "tip value",
           "the lowest speed must be >=", "chord must", "value must")


def _bounds(info) -> str | None:
    """'in (0, 200]', '> 0', '>= 2 and <= 12', ... from the field's constraints."""
    lower = upper = None
    for item in getattr(info, "metadata", []):
        for name, sign in (("gt", "("), ("ge", "[")):
            if getattr(item, name, None) is not None:
                lower = (sign, getattr(item, name))
        for name, sign in (("lt", ")"), ("le", "]")):
            if getattr(item, name, None) is not None:
                upper = (sign, getattr(item, name))
    if lower and upper:
        return f"must be in {lower[0]}{lower[1]:g}, {upper[1]:g}{upper[0]}"
    if lower:
        return f"must be {'>' if lower[0] == '(' else '>='} {lower[1]:g}"
    if upper:
        return f"must be {'<' if upper[0] == ')' else '<='} {upper[1]:g}"
    return None


def _rule(err: dict, loc: tuple) -> str:
    kind, ctx = err["type"], err.get("ctx") or {}
    info = field_info(loc)
    if kind == "missing":
        description = info.description if info is not None else None
        return "required key is missing" + (f" ({description})" if description else "")
    if kind == "extra_forbidden":
        parent = field_info(loc[:-1]) if len(loc) > 1 else None
        cls = _section_class(parent.annotation) if parent is not None else (Model if len(loc) == 1 else None)
        known = list(cls.model_fields) if cls is not None else []
        close = difflib.get_close_matches(str(loc[-1]), known, n=1) if known else []
        hint = f": did you mean '{close[0]}'?" if close else ""
        return f"unknown key{hint} (see docs/model-file.md for the vocabulary)"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        rule = _bounds(info) or err["msg"]
        if rule == "must be in [0, 1]" and "fraction" in unit_of(info):
            rule = "must be a fraction in [0, 1]"
        return _with_unit(rule, info)
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return f"must be a mapping (key: value), got {_kind(err.get('input'))}"
    if kind in ("tuple_type", "list_type"):
        return f"must be a list, got {_kind(err.get('input'))}"
    if kind in ("too_long", "too_short"):
        return f"must have at most {ctx.get('max_length')} items" if kind == "too_long" else err["msg"]
    if kind == "string_type":
        return f"must be text, got {_kind(err.get('input'))}"
    if kind == "string_too_long":
        return f"must be at most {ctx.get('max_length')} characters"
    if kind == "literal_error":
        return f"must be {ctx.get('expected')}"
    if kind == "invalid_key":
        return "keys must be text"
    message = err["msg"].removeprefix("Value error, ").replace("Input should be", "must be")
    return _with_unit(message, info) if kind.startswith("dpflutter_") else message


def _dedupe(items: list[str]) -> list[str]:
    return list(dict.fromkeys(items))


def _cap(items: list[str], source: str) -> list[str]:
    if len(items) <= MAX_PROBLEMS:
        return items
    return items[:MAX_PROBLEMS] + [f"{source}: ... and {len(items) - MAX_PROBLEMS} more problems (fix these first)"]


def load_model(path: str | Path) -> Model:
    """Read and validate a model file (YAML or JSON). Raise :class:`ModelError` on any problem."""
    path = Path(path)
    source = _one_line(str(path))
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise ModelError([f"{source}: no such file"]) from None
    except IsADirectoryError:
        raise ModelError([f"{source}: is a directory, expected a model file"]) from None
    except PermissionError:
        raise ModelError([f"{source}: cannot be read: permission denied"]) from None
    except OSError as exc:
        raise ModelError([f"{source}: cannot be read: {_one_line(exc.strerror or exc)}"]) from None
    if len(raw) > MAX_FILE_BYTES:
        raise ModelError([f"{source}: too large for a model file (more than {MAX_FILE_BYTES // 2**20} MiB)"])
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ModelError([f"{source}: cannot be read: not UTF-8 text (byte {exc.start})"]) from None
    if not text.strip():
        raise ModelError([f"{source}: the file is empty: expected a mapping with 'flight' and 'wing'"])
    data, lines = parse_text(text, source)
    return model_from_data(data, source, lines)
