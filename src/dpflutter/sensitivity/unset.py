"""Fields left unset in the model file, and why each has no derivative: advice that fits each case.

An optional field left unset is one of three things, read from its schema description: the
unused one of two exclusive fields (``flight.density`` when ``altitude`` is given), a value the
model computes from others (``rotor_polar_inertia`` = 2/9 m R^2), or a rigid component held by
an exact constraint (``axial_stiffness``: no number to change, so no derivative).
"""

from __future__ import annotations

import re

from dpflutter.model.schema import Model
from dpflutter.studies.paths import NOT_DESIGN, field_description, format_path, parse_path

#: Unset sections or whole-law fields that are not one number (a 6x6 law replaces the scalars).
NOT_A_NUMBER = ("stiffness_matrix", "clearance")


def unset_fields(model: Model) -> list[str]:
    """Paths of the unset optional numeric fields of ``model``'s design, in file order."""
    out = []

    def walk(node, parts):
        path = format_path(parts)
        if any(path == skip or path.startswith(skip + ".") for skip in NOT_DESIGN) or (parts and parts[-1] in NOT_A_NUMBER):
            return
        if isinstance(node, dict):
            for key, value in node.items():
                walk(value, parts + (key,))
        elif isinstance(node, list):
            for i, value in enumerate(node):
                walk(value, parts + (i,))
        elif node is None:
            out.append(path)

    walk(model.model_dump(mode="json"), ())
    return out


def unset_advice(model: Model, path: str) -> str:
    """One line: why the unset field ``path`` has no derivative, and what to do to get one."""
    description = field_description(model, path)
    name = parse_path(path)[-1]
    owner = path[: -len(str(name))]
    exclusive = re.search(r"[Ee]xclusive with (\w+)", description)
    if exclusive:
        other = owner + exclusive.group(1)
        return (f"{path}: not used, the model gives {other} instead (the two are exclusive): differentiate {other}, "
                f"or give {name} in place of {exclusive.group(1)} in the model file")
    rigid = re.search(r"Default: ((?:\w+ )?[\w-]*rigid)", description)
    if rigid:
        return (f"{path}: not set, so the beam is {rigid.group(1)} (an exact constraint, no number to change): "
                f"give a finite {name} (or 'estimate') in the model file to differentiate it")
    only = re.search(r"Only with '([^']+)'", description)
    if only and only.group(1) not in _section(model, path).values():
        return f"{path}: not set and not used by this model (only with '{only.group(1)}')"
    default = re.search(r"Default:? ([^.]*(?:\.\d[^.]*)*)", description)
    computed = f" ({default.group(1).strip()})" if default else ""
    return f"{path}: not set, so computed from other fields{computed}: give it a value in the model file to differentiate it"


def _section(model: Model, path: str) -> dict:
    """The section (as data) that holds the field ``path``."""
    node = model.model_dump(mode="json")
    for part in parse_path(path)[:-1]:
        node = node[part]
    return node
