"""Mode-shape plots of the wing: flapwise and chordwise deflection and twist along the span."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.io.atomic import save_figure


def mode_components(shape: np.ndarray, labels: list[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per motion (uz, ux, ry): node index and amplitude, from a shape on labelled DOFs."""
    out: dict[str, tuple[list, list]] = {"uz": ([], []), "ux": ([], []), "ry": ([], [])}
    for value, label in zip(shape, labels):
        if not label.startswith("node"):
            continue
        node, dof = label[4:].split(".")
        if dof in out:
            out[dof][0].append(int(node))
            out[dof][1].append(value)
    return {k: (np.array(v[0]), np.array(v[1])) for k, v in out.items()}


def write_mode_shapes(modes, labels: list[str], node_y: np.ndarray, directory: str | Path, count: int = 6) -> list[Path]:
    """One PNG per mode (``mode_01.png`` ...), deflections in m and twist in rad, normalised."""
    paths = []
    for m in range(min(count, modes.shapes.shape[1])):
        parts = mode_components(modes.shapes[:, m], labels)
        scale = max(np.abs(v).max() for _, v in parts.values() if v.size) or 1.0
        fig, ax = plt.subplots(figsize=(7, 3.6))
        names = {"uz": "flapwise deflection uz", "ux": "chordwise deflection ux", "ry": "twist ry (nose up)"}
        for dof, (nodes, values) in parts.items():
            y = np.concatenate([[0.0], node_y[nodes]])
            ax.plot(y, np.concatenate([[0.0], values / scale]), marker=".", label=names[dof])
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xlabel("span position y (m)")
        ax.set_ylabel("normalised amplitude")
        ax.set_title(f"mode {m + 1}: {modes.frequencies_hz[m]:.3f} Hz, {modes.descriptions[m]}")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        paths.append(save_figure(fig, Path(directory) / f"mode_{m + 1:02d}.png"))
        plt.close(fig)
    return paths
