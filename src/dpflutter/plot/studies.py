"""Figures of design studies: critical speed against a parameter (paper Fig. 7), maps, layouts (Figs. 8-9)."""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Polygon

from dpflutter.errors import StudyError
from dpflutter.plot import write_figure

#: Marker style of each critical type (None: no instability in the speed range).
TYPE_STYLE = {
    "flutter": dict(color="tab:red", marker="o"),
    "divergence": dict(color="tab:purple", marker="s"),
    None: dict(color="0.5", marker="x"),
}


def _file_name(*parts: str) -> str:
    return "_".join(re.sub(r"[^A-Za-z0-9]+", "-", p).strip("-") for p in parts) + ".png"


def _speed_curves(ax, x, critical, kinds, flutter, divergence) -> None:
    """Flutter and divergence speeds (m/s) as lines, the critical speed as markers coloured by type."""
    ax.plot(x, flutter, color="tab:red", lw=1.2, alpha=0.6, label="flutter speed")
    ax.plot(x, divergence, color="tab:purple", lw=1.2, ls="--", alpha=0.6, label="divergence speed")
    for kind, style in TYPE_STYLE.items():
        pick = np.array([k == kind for k in kinds])
        if pick.any():
            ax.plot(np.asarray(x)[pick], np.asarray(critical)[pick], ls="none", ms=7, **style,
                    label=f"critical: {kind or 'none in range'}")
    ax.grid(alpha=0.3)
    ax.set_ylabel("speed (m/s)")
    ax.legend(fontsize=8)


def sweep_figure(result, name: str):
    """1-D: speeds against the parameter. 2-D: filled contours of the critical speed, markers by type."""
    kinds = result.grid("critical_type")
    critical = result.grid("critical_speed")
    if len(result.params) == 1:
        fig, ax = plt.subplots(figsize=(8, 5))
        _speed_curves(ax, result.values[0], critical, kinds, result.grid("flutter_speed"), result.grid("divergence_speed"))
        ax.set_xlabel(axis_label(result.params[0]))
    elif len(result.params) == 2:
        fig, ax = plt.subplots(figsize=(8, 6))
        x, y = np.meshgrid(result.values[0], result.values[1], indexing="ij")
        if np.isfinite(critical).sum() >= 4 and min(result.shape) >= 2:
            filled = ax.contourf(x, y, critical, levels=12, cmap="viridis")
            fig.colorbar(filled, ax=ax, label="critical speed (m/s)")
        for kind, style in TYPE_STYLE.items():
            pick = kinds == kind
            if pick.any():
                ax.scatter(x[pick], y[pick], s=10, color=style["color"], marker=style["marker"],
                           label=f"{kind or 'none in range'}", clip_on=False, zorder=3)
        ax.set_xlabel(axis_label(result.params[0]))
        ax.set_ylabel(axis_label(result.params[1]))
        ax.legend(fontsize=8, title="critical type", loc="best")
    else:
        raise StudyError(f"--plot draws 1 or 2 parameters, this sweep has {len(result.params)}")
    ax.set_title(f"{name}\ncritical speed, case {result.case}", fontsize=10)
    fig.tight_layout()
    return fig


def axis_label(path: str) -> str:
    """A swept field's axis label: its path and its unit from the schema (``propellers[0].span_position
    (fraction of the semi-span)``, ``wing.torsional_stiffness (N m^2)``)."""
    from dpflutter.model.load import field_info, unit_of
    from dpflutter.studies.paths import parse_path

    unit = unit_of(field_info(tuple(p for p in parse_path(path) if not isinstance(p, int))))
    return path if unit in ("-", "") else f"{path} ({unit})"


def write_sweep(result, directory: str | Path, name: str) -> Path:
    """Write ``sweep_<param>.png`` (or ``map_<p1>_<p2>.png``) into ``directory``; return its path."""
    fig = sweep_figure(result, name)
    prefix = "sweep" if len(result.params) == 1 else "map"
    return write_figure(fig, Path(directory) / _file_name(prefix, *result.params))


def _planform(ax, model) -> None:
    """The semi-span in plan (y outboard, x aft, m), its elastic axis and propeller discs.

    A disc is drawn as a circle of its radius centred on the propeller plane, folded into the
    plane of the drawing to show its size (seen from above it is a line).
    """
    wing = model.wing
    root, tip = wing.chord if isinstance(wing.chord, tuple) else (wing.chord, wing.chord)
    span = wing.semi_span
    e = wing.elastic_axis
    outline = [(0, -e * root), (span, -e * tip), (span, (1 - e) * tip), (0, (1 - e) * root)]
    ax.add_patch(Polygon(outline, closed=True, facecolor="0.9", edgecolor="k", lw=1.0))
    ax.plot([0, span], [0, 0], color="k", lw=0.6, ls="-.")
    for p in model.propellers:
        y = p.span_position * span
        pivot = p.pivot_offset_aft
        plane = pivot - p.rotor_cg
        ax.plot([y, y], [pivot, plane], color="tab:blue", lw=2.0)
        ax.add_patch(Circle((y, plane - p.diameter / 2), p.diameter / 2, facecolor="tab:blue", alpha=0.25,
                            edgecolor="tab:blue"))
    ax.set_aspect("equal")
    ax.set_xlim(-0.2, span + 0.2)
    ax.set_ylabel("x aft (m)")


def layouts_figures(result, name: str):
    """(planforms of every layout like paper Fig. 8, speeds against the number of engines like Fig. 9)."""
    plans, axes = plt.subplots(len(result.models), 1, figsize=(8, 2.2 * len(result.models)), sharex=True, squeeze=False)
    for ax, model, n in zip(axes[:, 0], result.models, result.engines):
        _planform(ax, model)
        d, rpm = model.propellers[0].diameter, model.propellers[0].rpm
        ax.set_title(f"{n} engine{'s' if n > 1 else ''}: D = {d:.3f} m, {rpm:.0f} rpm", fontsize=9)
    axes[-1, 0].set_xlabel("y outboard (m)")
    # one x aft range for every panel: equal aspect then gives each the same width, so the span axes line up
    low = min(ax.dataLim.y0 for ax in axes[:, 0]) - 0.1
    high = max(ax.dataLim.y1 for ax in axes[:, 0]) + 0.1
    for ax in axes[:, 0]:
        ax.set_ylim(high, low)  # x aft points down: the leading edge and the discs above
    plans.suptitle(f"{name}\n{result.placement} layouts (discs folded into the plan)", fontsize=10)
    plans.tight_layout()

    speeds, ax = plt.subplots(figsize=(7, 5))
    records = result.records
    _speed_curves(
        ax, result.engines, [r["critical_speed"] for r in records], [r["critical_type"] for r in records],
        [r["flutter_speed"] if r["flutter_speed"] is not None else np.nan for r in records],
        [r["divergence_speed"] if r["divergence_speed"] is not None else np.nan for r in records],
    )
    ax.set_xticks(result.engines)
    ax.set_xlabel("number of engines per semi-span")
    ax.set_title(f"{name}\n{result.placement} layouts, case {result.case}", fontsize=10)
    speeds.tight_layout()
    return plans, speeds


def write_layouts(result, model, directory: str | Path) -> list[Path]:
    """Write ``layouts_<placement>.png`` and ``layouts_<placement>_speeds.png``; return their paths."""
    paths = []
    for fig, suffix in zip(layouts_figures(result, model.name), ("", "_speeds")):
        paths.append(write_figure(fig, Path(directory) / f"layouts_{result.placement}{suffix}.png"))
    return paths
