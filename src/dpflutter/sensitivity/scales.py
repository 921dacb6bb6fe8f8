"""The scale of a field that ranks its sensitivities: its value, or where that is 0 a typical size.

The elasticity (p / V) dV/dp compares fields of different units by their relative change, but is
0 for a field whose value is 0 whatever its effect (an offset of the material frame at 0 m moves
the divergence speed by -300 m/s per m). The ranking therefore uses the scaled derivative
(s / V) dV/dp: the % change of the speed for a change of the field by 1 % of its scale s, where
s = |p|, so that it is the elasticity, unless p = 0; then s is the typical size in :data:`TYPICAL`
(by the field's unit), stated with the results.
"""

from __future__ import annotations

import numpy as np

from dpflutter.model.schema import Model
from dpflutter.studies.paths import field_unit

#: Typical size of a field at 0, by unit: (size, why). Lengths (offsets of the frame, the pivot,
#: a mass) are fractions of the chord: the mean chord; fractions of the chord or semi-span: 0.1
#: (a tenth of it); angles: 0.1 rad (5.7 deg, a tilt of a laminate's axes); dimensionless
#: damping (g, zeta): 0.02, the middle of the structural damping of metal wings (g 0.01-0.03).
TYPICAL = {
    "rad": (0.1, "0.1 rad"),
    "chord fraction": (0.1, "0.1 of the chord"),
    "fraction of the semi-span": (0.1, "0.1 of the semi-span"),
    "-": (0.02, "0.02, a typical damping"),
}


def field_scale(model: Model, path: str, value: float) -> tuple[float, str]:
    """The scale s of the field ``path`` (SI units of the field) and where it comes from."""
    if value != 0.0:
        return abs(value), "its value"
    unit = field_unit(model, path).strip()
    if unit == "m":
        chord = float(np.mean(model.wing.chord))
        return chord, f"the mean chord, {chord:.3g} m"
    if unit in TYPICAL:
        return TYPICAL[unit]
    return 1.0, f"1 {unit}"
