"""V-g and V-f diagrams with the critical points marked (the style of the paper's Fig. 6).

The g axis spans every tracked mode's whole range (and 0). Each onset in the range is marked on
both panels and numbered at the top of the g panel; the numbered notes (every onset, those below
the range too, with the mode's shape at the onset; the tracked modes' legend gives their shapes at 0 m/s) are a legend outside the axes: onsets a few
tenths of a m/s apart (the P2006T clean wing diverges at 150.5 and flutters at 150.7 m/s) keep
separate, readable marks and notes.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from dpflutter.io.tables import wrap_terms
from dpflutter.plot import write_figure

CASE_TITLES = {
    "coupled": "wing and propellers",
    "wing-only": "clean wing",
    "propellers-only": "propellers on a rigid wing",
}

#: How each kind of onset is drawn: colour, line style and width, marker and its size and face.
STYLES = {
    "flutter": dict(colour="red", ls="--", lw=1.0, marker="o", ms=7, face="red"),
    "divergence": dict(colour="purple", ls=":", lw=2.2, marker="s", ms=12, face="none"),
}

#: Onset numbers closer than this share of the speed axis are stacked, not overlapped.
CLOSE = 0.04


def g_limits(g: np.ndarray) -> tuple[float, float]:
    """Limits of the g axis: every mode's whole range and 0, with a 5 % margin."""
    finite = g[np.isfinite(g)]
    lo, hi = min(finite.min(initial=0.0), 0.0), max(finite.max(initial=0.0), 0.0)
    pad = 0.05 * (hi - lo) or 0.05
    return lo - pad, hi + pad


def _onset_tags(ax, onsets: list[tuple[int, float]], span: float) -> None:
    """Number the onsets (number, speed) at the top of ``ax``, stacking those closer than CLOSE * span."""
    row, last = 0, -np.inf
    for k, speed in onsets:
        row = row + 1 if speed - last < CLOSE * span else 0
        last = speed
        ax.annotate(str(k), (speed, 1.0), xycoords=("data", "axes fraction"), xytext=(0, -10 - 13 * row),
                    textcoords="offset points", ha="center", va="center", fontsize=8,
                    bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec="0.4", lw=0.6))


def vg_figure(result):
    """Two stacked panels: damping g and frequency (Hz) against airspeed, one curve per tracked mode."""
    fig, (ax_g, ax_f) = plt.subplots(2, 1, figsize=(11, 8), sharex=True)
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    for m, name in enumerate(result.mode_names):
        c = colours[m % 10]
        ax_g.plot(result.speeds, result.g[:, m], color=c, lw=1.4, label=f"{m + 1}: {name}", gid=f"mode{m}-g")
        ax_f.plot(result.speeds, result.frequency_hz[:, m], color=c, lw=1.4, gid=f"mode{m}-f")
    ax_g.axhline(0.0, color="k", lw=0.8)
    onsets = sorted((c for c in result.crossings if c.onset), key=lambda c: c.speed)
    keys = []
    for k, crossing in enumerate(onsets, 1):
        style = STYLES[crossing.kind]
        flutter = crossing.kind == "flutter"
        below = result.below_range(crossing)
        line = dict(color=style["colour"], ls=style["ls"], lw=style["lw"])
        mark = dict(marker=style["marker"], color=style["colour"], mfc=style["face"], mew=2.0, ms=style["ms"])
        if not below:  # a crossing below the range is in the notes only: the axes show the range
            for ax in (ax_g, ax_f):
                ax.axvline(crossing.speed, zorder=1 if flutter else 0.5, **line)
            if flutter:  # where the mode's curves cross g = 0; a divergence is a real root, on no curve here
                for ax, y in ((ax_g, 0.0), (ax_f, crossing.frequency_hz)):
                    ax.plot(crossing.speed, y, ls="none", zorder=5, **mark)
        text = f"{k}  {crossing.kind}: {crossing.speed:.1f} m/s" + (" (below the range)" if below else "")
        if flutter:
            text += f"\n    {crossing.frequency_hz:.2f} Hz, mode {crossing.mode + 1}"
        else:
            text += "\n    a real root crosses 0"
        name = result.crossing_name(crossing)
        if name:
            text += "\n    shape at onset: " + "\n        ".join(wrap_terms("", name, 46).split("\n"))
        keys.append(Line2D([], [], label=text, **(line | mark)))
    span = float(result.speeds[-1] - result.speeds[0]) or 1.0
    _onset_tags(ax_g, [(k, c.speed) for k, c in enumerate(onsets, 1) if not result.below_range(c)], span)
    title = f"critical: {result.critical.speed:.1f} m/s ({result.critical.kind})" if result.critical else "stable over the range"
    ax_f.legend(handles=keys, title=title, fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), handlelength=3)
    ax_g.set_ylim(*g_limits(result.g))
    ax_g.set_ylabel("damping g = 2 Re(s)/|s|  (> 0 unstable)")
    ax_f.set_ylabel("frequency (Hz)")
    ax_f.set_xlabel("true airspeed (m/s)")
    ax_g.set_title(f"{textwrap.fill(result.name, 70)}\n{CASE_TITLES.get(result.case, result.case)}, "
                   f"rho = {result.density:.4f} kg/m$^3$", fontsize=11)
    legend = ax_g.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="tracked modes (shape at 0 m/s)")
    for m, (text, handle) in enumerate(zip(legend.get_texts(), legend.legend_handles)):  # ids for SVG (the HTML report)
        text.set_gid(f"legend{m}-text")
        handle.set_gid(f"legend{m}-line")
    for ax in (ax_g, ax_f):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def write_vg(result, directory: str | Path) -> list[Path]:
    """Write ``vg_<case>.png``, the root locus ``locus_<case>.png`` and the shape of the mode at each
    onset (``onset_<case>_<k>_<kind>.png``) into ``directory``; return their paths."""
    from dpflutter.plot.locus import write_locus
    from dpflutter.plot.modes import write_onset_shapes

    paths = [write_figure(vg_figure(result), Path(directory) / f"vg_{result.case}.png")]
    if result.problem is not None:
        paths += [write_locus(result, directory), *write_onset_shapes(result, directory)]
    return paths
