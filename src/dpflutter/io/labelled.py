"""Results as labelled N-D data (``xarray.Dataset``) and netCDF files readable without dpflutter.

Every variable carries ``units`` (SI; ``1`` for a number) and ``long_name``. In memory, the roots
and mode shapes are complex; :func:`write_netcdf` splits every complex variable into
``NAME_real`` and ``NAME_imag`` (netCDF has no complex type) and writes netCDF-3 with SciPy's
engine, which any netCDF reader opens (``scipy.io.netcdf_file``, ``netCDF4``, ``xarray``).
Missing numbers are NaN, missing text the empty string, booleans int8 flags (xarray reads them
back as booleans). A dimension of length zero (no crossings) is left out: netCDF-3 keeps
length zero for the record dimension.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from dpflutter.io.atomic import atomic_path

if TYPE_CHECKING:
    import xarray as xr

    from dpflutter.analysis import FlutterResult
    from dpflutter.clearance.run import ClearanceResult
    from dpflutter.studies.sweep import SweepResult

#: Units and long names of the result fields of a study point (dpflutter.studies.execution.RESULT_FIELDS).
STUDY_FIELDS = {
    "critical_speed": ("m/s", "lowest critical speed (true airspeed)"),
    "critical_type": ("", "type of the critical instability: flutter or divergence"),
    "critical_frequency_hz": ("Hz", "frequency at the critical speed (0 for divergence)"),
    "critical_mode": ("", "name of the critical mode: its shape at the onset"),
    "flutter_speed": ("m/s", "lowest flutter speed (true airspeed)"),
    "flutter_frequency_hz": ("Hz", "flutter frequency"),
    "flutter_mode": ("", "name of the flutter mode: its shape at the onset"),
    "divergence_speed": ("m/s", "lowest divergence speed (true airspeed)"),
    "error": ("", "why the analysis of the point failed (empty: it did not)"),
}


def _text(values: Sequence[Any]) -> np.ndarray:
    """Text per item, None as ''."""
    return np.array(["" if v is None else str(v) for v in values], dtype=object)


def _numbers(values: Sequence[Any]) -> np.ndarray:
    """Floats per item, None as NaN."""
    return np.array([np.nan if v is None else float(v) for v in values], dtype=float)


def _variable(dims: tuple, data, units: str, long_name: str) -> tuple:
    attrs = {"long_name": long_name} | ({"units": units} if units else {})
    return dims, data, attrs


def _version() -> str:
    from dpflutter import __version__

    return __version__


def flutter_dataset(result: "FlutterResult") -> "xr.Dataset":
    """A flutter analysis: speed x mode curves, the crossings, and the mode shape at each crossing.

    Shapes: :func:`crossing_shapes`, present when the result knows its problem (results of
    :func:`dpflutter.analyze`).
    """
    import xarray as xr

    modes = np.arange(1, len(result.mode_names) + 1)  # numbered from 1, as every mode number a user sees
    data = {
        "frequency": _variable(("speed", "mode"), result.frequency_hz, "Hz", "frequency |Im s| / (2 pi) of the tracked root"),
        # the two damping measures have opposite signs: their names say which sign is unstable
        "g_positive_unstable": _variable(("speed", "mode"), result.g, "1",
                                         "V-g damping g = 2 Re(s) / |s| = -2 damping ratio (positive: unstable)"),
        "damping_ratio_positive_stable": _variable(("speed", "mode"), result.damping_ratio, "1",
                                                   "damping ratio -Re(s) / |s| = -g / 2 (positive: stable)"),
        "root": _variable(("speed", "mode"), result.roots, "1/s", "eigenvalue s of the tracked mode"),
        "natural_frequency": _variable(("vacuum_mode",), np.asarray(result.natural_frequencies_hz), "Hz",
                                       "in-vacuo natural frequency"),
    }
    coords = {
        "speed": ("speed", result.speeds, {"units": "m/s", "long_name": "true airspeed"}),
        "mode": ("mode", modes, {"long_name": "tracked mode number (from 1)"}),
        "mode_name": ("mode", _text(result.mode_names), {"long_name": "tracked mode: its shape at 0 m/s"}),
    }
    crossings = result.crossings
    if crossings:
        parts = [result.participation_of(c) for c in crossings]
        data |= {
            "crossing_type": _variable(("crossing",), _text([c.kind for c in crossings]), "", "flutter or divergence"),
            "crossing_speed": _variable(("crossing",), _numbers([c.speed for c in crossings]), "m/s", "speed of the crossing (true airspeed)"),
            "crossing_frequency": _variable(("crossing",), _numbers([c.frequency_hz for c in crossings]), "Hz",
                                            "frequency at the crossing (0 for divergence)"),
            "crossing_mode": _variable(("crossing",), np.array([0 if c.mode is None else c.mode + 1 for c in crossings]), "",
                                       "tracked mode number of the crossing, from 1 (0: divergence, a real root)"),
            "crossing_name": _variable(("crossing",), _text([result.crossing_name(c) for c in crossings]), "",
                                       "the crossing mode, named from its shape at the crossing"),
            "crossing_onset": _variable(("crossing",), np.array([c.onset for c in crossings]), "", "onset (true) or recovery"),
            "crossing_whirl": _variable(("crossing",), _text([p.whirl if p is not None else None for p in parts]), "",
                                        "whirl sense of the propeller in the mode, if any"),
        }
        coords["crossing"] = ("crossing", np.arange(len(crossings)), {"long_name": "crossing index, by speed"})
        shapes = crossing_shapes(result)
        if shapes is not None:
            labels, vectors = shapes
            data["shape"] = _variable(("crossing", "dof"), vectors, "1", "mode shape at the crossing (largest component 1)")
            coords["dof"] = ("dof", _text(labels), {"long_name": "structural degree of freedom"})
    critical = result.critical
    attrs = {
        "title": f"dpflutter flutter analysis: {result.name}",
        "model_name": result.name, "case": result.case, "density": result.density, "density_units": "kg/m^3",
        "critical_speed": critical.speed if critical else np.nan, "critical_type": critical.kind if critical else "",
        "source": f"dpflutter {_version()}", "conventions": "g_positive_unstable = 2 Re(s)/|s| = -2 damping_ratio_positive_stable, docs/theory.md sec. 1",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def crossing_shapes(result: "FlutterResult") -> tuple[list[str], np.ndarray] | None:
    """(physical DOF labels, (crossings, n) complex shapes) of ``result``'s crossings, or None without its problem.

    A shape is the physical part (nodal DOFs, propeller angles) of the eigenvector that the
    analysis found at the crossing (:attr:`Crossing.vector`), scaled so that its largest component is 1.
    """
    problem = getattr(result, "problem", None)
    if problem is None or not result.crossings or any(c.vector is None for c in result.crossings):
        return None
    shapes = np.array([problem.physical(c.vector) for c in result.crossings], dtype=complex)
    shapes /= shapes[np.arange(len(shapes)), np.argmax(np.abs(shapes), axis=1)][:, None]
    return list(problem.solver_system.physical_labels), shapes


def _dimension(path: str) -> str:
    """A netCDF-safe dimension name for a field path: ``propellers[0].span_position`` -> ``propellers_0_span_position``."""
    return re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9_]", "_", path)).strip("_")


def sweep_dataset(result: "SweepResult") -> "xr.Dataset":
    """A sweep or map: one dimension per swept field (its path in the ``path`` attribute), the result fields on the grid."""
    import xarray as xr

    from dpflutter.model.load import field_info, unit_of
    from dpflutter.studies.paths import parse_path

    dims = tuple(_dimension(p) for p in result.params)
    coords = {}
    for dim, path, values in zip(dims, result.params, result.values):
        unit = unit_of(field_info(tuple(p for p in parse_path(path) if not isinstance(p, int))))
        coords[dim] = (dim, values, {"path": path, "long_name": path} | ({"units": unit} if unit not in ("-", "count") else {}))
    data = {}
    for name, (units, long_name) in STUDY_FIELDS.items():
        column = [r.get(name) for r in result.records]
        values = _text(column) if not units else _numbers(column)
        data[name] = _variable(dims, values.reshape(result.shape), units, long_name)
    attrs = {"title": "dpflutter sweep", "case": result.case, "points": len(result.records),
             "computed": result.computed, "reused": result.reused, "source": f"dpflutter {_version()}"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def clearance_dataset(result: "ClearanceResult") -> "xr.Dataset":
    """A clearance: one row per case (its verdict and critical speeds), and the highest g of its modes per speed."""
    import xarray as xr

    rows = [result.case_dict(i) for i in range(len(result.cases))]
    measure = result.requirement.measure
    column = lambda key: [r[key] for r in rows]  # noqa: E731
    data = {
        "critical_speed": _variable(("case",), _numbers(column("critical_speed")), "m/s", f"critical speed ({measure})"),
        "critical_speed_tas": _variable(("case",), _numbers(column("critical_speed_tas")), "m/s", "critical speed (true airspeed)"),
        "required_speed": _variable(("case",), _numbers(column("required_speed")), "m/s", f"required speed ({measure})"),
        "required_speed_tas": _variable(("case",), _numbers(column("required_speed_tas")), "m/s", "required speed (true airspeed)"),
        "margin": _variable(("case",), _numbers(column("margin")), "1", "critical / required - 1 (NaN: stable over the sweep)"),
        "passed": _variable(("case",), np.array(column("passed"), dtype=bool), "", "the case meets the requirement"),
        "critical_type": _variable(("case",), _text(column("critical_type")), "", "flutter or divergence"),
        "critical_mode": _variable(("case",), _text(column("critical_mode")), "", "critical mode: its shape at the onset"),
        "kind": _variable(("case",), _text(column("kind")), "", "kind of case"),
        "failure": _variable(("case",), np.array(column("failure"), dtype=bool), "", "a failure condition"),
        "altitude": _variable(("case",), _numbers(column("altitude")), "m", "ISA altitude set by the case (NaN: the model's)"),
        "density": _variable(("case",), _numbers(column("density")), "kg/m^3", "air density"),
        "changes": _variable(("case",), _text([json.dumps(r["changes"]) for r in rows]), "",
                             "JSON: model-file field path -> value that make the case"),
        "verdict": _variable(("case",), _text(column("verdict")), "", "why the case passes or fails"),
    }
    coords = {"case": ("case", np.arange(len(rows)), {"long_name": "case index, matrix order"}),
              "case_name": ("case", _text(column("name")), {"long_name": "case"})}
    speeds = [r.get("speeds") for r in result.records if r.get("speeds")]
    if speeds and all(s == speeds[0] for s in speeds) and len(speeds) == len(rows):
        g = np.array([_numbers(r["g_max"]) for r in result.records])
        data["g_max"] = _variable(("case", "speed"), g, "1", "highest V-g damping g = 2 Re(s)/|s| of the tracked modes (positive: unstable)")
        coords["speed"] = ("speed", np.asarray(speeds[0]), {"units": "m/s", "long_name": "true airspeed"})
    rules = result.requirement.as_dict()
    attrs = {"title": f"dpflutter clearance: {result.name}", "model_name": result.name,
             **{k: (np.nan if v is None else v) for k, v in rules.items()},
             "passed": int(result.passed), "governing_case": result.governing.name, "source": f"dpflutter {_version()}"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def split_complex(dataset: "xr.Dataset") -> "xr.Dataset":
    """Each complex variable NAME as NAME_real and NAME_imag (attributes kept, ``part`` added)."""
    out = dataset.copy()
    for name in [n for n, v in dataset.variables.items() if np.iscomplexobj(v.values)]:
        variable = out[name]
        for part, values in (("real", variable.real), ("imag", variable.imag)):
            out[f"{name}_{part}"] = values.assign_attrs(variable.attrs | {"part": f"{part} part of {name}"})
        out = out.drop_vars(name)
    return out


def _netcdf_attrs(attrs: dict) -> dict:
    """Attributes netCDF-3 can store: None -> '', booleans -> 0/1."""
    return {k: ("" if v is None else int(v) if isinstance(v, (bool, np.bool_)) else v) for k, v in attrs.items()}


def write_netcdf(dataset: "xr.Dataset", path: str | Path) -> Path:
    """Write ``dataset`` as a netCDF-3 file (complex values split, see the module docstring), atomically."""
    ds = split_complex(dataset)
    ds.attrs = _netcdf_attrs(ds.attrs)
    for variable in ds.variables.values():
        variable.attrs = _netcdf_attrs(variable.attrs)
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="scipy", format="NETCDF3_64BIT")  # atomic-ok: the temporary file of atomic_path
    return Path(path)
