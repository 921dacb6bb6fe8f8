"""Generate the model-file key reference (docs/model-file.md) from the schema.

    python -m dpflutter.model.reference > docs/model-file.md

The schema's field descriptions are the single source of the units and rules.
"""

from __future__ import annotations

import typing

from pydantic import BaseModel
from pydantic_core import PydanticUndefined

from dpflutter.model.schema import Model

INTRO = """# Model file reference

A model file is YAML (or JSON) with the sections below. Units are SI, angles in radians; the
exceptions are stated with their keys: frequencies in Hz and rotor speeds in rev/min. Chord and
span positions are fractions. Unknown keys are errors. A "[root, tip]" value varies linearly along the span.
Frames and sign conventions: `theory.md`. Generated from `src/dpflutter/model/schema.py` by
`python -m dpflutter.model.reference`; do not edit by hand.
"""


def _nested(annotation) -> type[BaseModel] | None:
    """The model class inside an annotation (``Wing``, ``tuple[Propeller, ...]``), if any."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        inner = _nested(arg)
        if inner:
            return inner
    return None


def _default(field) -> str:
    if field.is_required():
        return "required"
    if field.default_factory is not None:
        return "see below"
    value = field.default
    if value is None or value is PydanticUndefined:
        return "-"
    if isinstance(value, float):
        return f"{value:.6g}"
    return f"`{value!r}`" if not isinstance(value, tuple) or value else "`[]`"


def section(model: type[BaseModel], path: str, out: list[str]) -> None:
    out += ["", f"## `{path}`", "", (model.__doc__ or "").strip().splitlines()[0], ""]
    out += ["| key | default | description (unit) |", "| --- | --- | --- |"]
    children = []
    for name, field in model.model_fields.items():
        nested = _nested(field.annotation)
        text = field.description or (f"section `{name}` below" if nested else "")
        out.append(f"| `{name}` | {_default(field)} | {text} |")
        if nested:
            children.append((nested, f"{path}.{name}" if path != "(top level)" else name))
    for nested, child_path in children:
        section(nested, child_path, out)


def reference() -> str:
    out = [INTRO.rstrip()]
    section(Model, "(top level)", out)
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(reference(), end="")
