"""Mode-shape plots: flapwise and chordwise deflection (m) in one panel, the twist and the
propellers' mount pitch and yaw (rad) in another, along the span; in-vacuo modes and the
flutter or divergence mode at its onset (a complex shape: its real and imaginary parts).

A mode's amplitude is arbitrary: each shape is scaled by one factor, so that its largest
component (m or rad) is 1, and the two panels keep the ratio of rotations to deflections.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.io.tables import wrap_terms
from dpflutter.plot import write_figure

#: Curve labels of the wing motions plotted (DOF-label suffix: text), per panel.
DEFLECTIONS = {"uz": "flapwise uz", "ux": "chordwise ux"}
ROTATIONS = {"ry": "twist ry (nose up)"}
WING_MOTIONS = DEFLECTIONS | ROTATIONS
#: Marker labels and styles of the propeller rotations (relative to the wing, docs/theory.md).
PROPELLER_MOTIONS = {"pitch": ("propeller pitch theta", "o"), "yaw": ("propeller yaw psi", "s")}


def mode_components(shape: np.ndarray, labels: list[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per motion (uz, ux, ry, pitch, yaw): node or propeller index and amplitude, from a shape on
    labelled DOFs (``node3.uz``, ``prop0.pitch``)."""
    out: dict[str, tuple[list, list]] = {k: ([], []) for k in (*WING_MOTIONS, *PROPELLER_MOTIONS)}
    for value, label in zip(shape, labels):
        owner, _, dof = label.partition(".")
        for prefix in ("node", "prop"):
            if owner.startswith(prefix) and dof in out:
                out[dof][0].append(int(owner[len(prefix):]))
                out[dof][1].append(value)
    return {k: (np.array(v[0], dtype=int), np.array(v[1])) for k, v in out.items()}


def shape_figure(shape: np.ndarray, labels: list[str], node_y: np.ndarray, title: str,
                 propeller_y: np.ndarray | None = None):
    """Two panels along the span: deflections (m) above, rotations (rad) below, of one shape.

    A complex shape (a mode at a flutter onset) is turned so that its largest component is real,
    and drawn as its real part (solid) and imaginary part (dashed, a quarter period later).
    """
    propeller_y = np.asarray([] if propeller_y is None else propeller_y, dtype=float)
    shape = np.asarray(shape)
    parts = mode_components(shape, labels)
    biggest = max((v[np.argmax(np.abs(v))] for _, v in parts.values() if v.size), key=abs, default=1.0) or 1.0
    parts = {k: (i, v / biggest) for k, (i, v) in parts.items()}
    complex_shape = np.iscomplexobj(shape) and any(np.abs(v.imag).max(initial=0.0) > 1e-9 for _, v in parts.values())
    fig, (ax_d, ax_r) = plt.subplots(2, 1, figsize=(7.5, 5.6), sharex=True)
    sides = [("real", np.real, "-")] + ([("imag.", np.imag, "--")] if complex_shape else [])
    for ax, motions in ((ax_d, DEFLECTIONS), (ax_r, ROTATIONS)):
        for k, (dof, name) in enumerate(motions.items()):
            nodes, values = parts[dof]
            if not nodes.size:
                continue
            y = np.concatenate([[0.0], node_y[nodes]])
            for side, take, ls in sides:
                if side != "real" and np.abs(values.imag).max(initial=0.0) < 1e-3:
                    continue  # no visible imaginary part: one curve
                ax.plot(y, np.concatenate([[0.0], take(values)]), ls=ls, marker=".", color=f"C{k if ax is ax_d else 2}",
                        label=name + (f", {side}" if complex_shape else ""))
    for k, (dof, (name, marker)) in enumerate(PROPELLER_MOTIONS.items()):
        props, values = parts[dof]
        for side, take, _ in sides if props.size else []:
            if side != "real" and np.abs(values.imag).max(initial=0.0) < 1e-3:
                continue
            ax_r.plot(propeller_y[props], take(values), marker, ls="none", ms=8, mfc="none" if side == "real" else f"C{3 + k}",
                      mew=1.6, color=f"C{3 + k}", label=name + (f", {side}" if complex_shape else ""))
    for ax, unit in ((ax_d, "deflection (m)"), (ax_r, "rotation (rad)")):
        ax.axhline(0, color="k", lw=0.6)
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
        if ax.lines[1:]:
            ax.legend(fontsize=7, loc="best")
    ax_r.set_xlim(0.0, max(float(node_y.max()), float(propeller_y.max(initial=0.0))) * 1.02)
    ax_r.set_xlabel("span position y (m)")
    fig.suptitle(wrap_terms("", title, 90) + "\n(scaled: largest component 1)", fontsize=9)
    fig.tight_layout()
    return fig


def write_mode_shapes(modes, labels: list[str], node_y: np.ndarray, directory: str | Path, count: int = 6,
                      propeller_y: np.ndarray | None = None) -> list[Path]:
    """One PNG per in-vacuo mode (``mode_01.png`` ...): :func:`shape_figure`.

    node_y: span position (m) of each beam node; propeller_y: span position (m) of each
    propeller. The wing's curves are drawn where the system has wing DOFs (not in the
    ``propellers-only`` case, whose wing is rigid); each propeller's pitch and yaw are markers at
    its station.
    """
    paths = []
    for m in range(min(count, modes.shapes.shape[1])):
        title = f"mode {m + 1} in vacuo: {modes.frequencies_hz[m]:.3f} Hz, {modes.descriptions[m]}"
        fig = shape_figure(modes.shapes[:, m], labels, node_y, title, propeller_y)
        paths.append(write_figure(fig, Path(directory) / f"mode_{m + 1:02d}.png"))
    return paths


def write_onset_shapes(result, directory: str | Path) -> list[Path]:
    """The mode at each onset of ``result`` (a FlutterResult that knows its problem), one PNG each:
    ``onset_<case>_<k>_<kind>.png``, k counted by speed from 1 as in the V-g plot's notes."""
    from dpflutter.io.labelled import crossing_shapes
    from dpflutter.structure.assembly import WingStructure

    found = crossing_shapes(result)
    if found is None:
        return []
    labels, shapes = found
    model = result.problem.model
    node_y = WingStructure(model.wing).mesh.node_y
    propeller_y = [p.span_position * model.wing.semi_span for p in model.propellers]
    paths = []
    onsets = [(c, s) for c, s in zip(result.crossings, shapes) if c.onset]
    for k, (c, shape) in enumerate(sorted(onsets, key=lambda o: o[0].speed), 1):
        at = f"{c.speed:.1f} m/s" + (f", {c.frequency_hz:.2f} Hz" if c.kind == "flutter" else "")
        mode = f" (mode {c.mode + 1})" if c.mode is not None else ""
        title = f"{c.kind} onset {k}{mode} at {at}: shape at onset {result.crossing_name(c)}"
        fig = shape_figure(shape, labels, node_y, title, propeller_y)
        paths.append(write_figure(fig, Path(directory) / f"onset_{result.case}_{k}_{c.kind}.png"))
    return paths
