"""V-g and V-f diagrams with the critical points marked (the style of the paper's Fig. 6)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.io.atomic import save_figure

CASE_TITLES = {
    "coupled": "wing and propellers",
    "wing-only": "clean wing",
    "propellers-only": "propellers on a rigid wing",
}


def vg_figure(result):
    """Two stacked panels: damping g and frequency (Hz) against airspeed, one curve per tracked mode."""
    fig, (ax_g, ax_f) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    for m, name in enumerate(result.mode_names):
        c = colours[m % 10]
        ax_g.plot(result.speeds, result.g[:, m], color=c, lw=1.4, label=name)
        ax_f.plot(result.speeds, result.frequency_hz[:, m], color=c, lw=1.4)
    ax_g.axhline(0.0, color="k", lw=0.8)
    for crossing in result.crossings:
        if not crossing.onset:
            continue
        style = dict(color="red", ls="--", lw=0.9) if crossing.kind == "flutter" else dict(color="purple", ls=":", lw=1.2)
        for ax in (ax_g, ax_f):
            ax.axvline(crossing.speed, **style)
        label = f"{crossing.kind} {crossing.speed:.1f} m/s"
        if crossing.kind == "flutter":
            label += f", {crossing.frequency_hz:.2f} Hz"
            ax_f.plot(crossing.speed, crossing.frequency_hz, "o", color="red", ms=6)
        ax_g.plot(crossing.speed, 0.0, "o" if crossing.kind == "flutter" else "s", color=style["color"], ms=6)
        ax_g.annotate(label, (crossing.speed, 0.0), textcoords="offset points", xytext=(4, 6), fontsize=8,
                      color=style["color"], rotation=90, va="bottom")
    g_max = np.nanmax(np.abs(result.g))
    ax_g.set_ylim(-min(g_max, 1.0) * 1.05, min(g_max, 1.0) * 1.05)
    ax_g.set_ylabel("damping g = 2 Re(s)/|s|  (> 0 unstable)")
    ax_f.set_ylabel("frequency (Hz)")
    ax_f.set_xlabel("true airspeed (m/s)")
    ax_g.set_title(f"{result.name}: {CASE_TITLES.get(result.case, result.case)}, rho = {result.density:.4f} kg/m$^3$")
    ax_g.legend(fontsize=7, ncol=2, loc="lower left")
    for ax in (ax_g, ax_f):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def write_vg(result, directory: str | Path) -> Path:
    """Write ``vg_<case>.png`` into ``directory``; return its path."""
    fig = vg_figure(result)
    path = save_figure(fig, Path(directory) / f"vg_{result.case}.png")
    plt.close(fig)
    return path
