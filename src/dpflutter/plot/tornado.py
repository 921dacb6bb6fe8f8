"""Tornado chart of design sensitivities: % change of each speed for a +-1 % change of each field.

Each panel ranks the fields by their effect on its own speed (a field that matters to flutter
but not to the critical divergence, such as the wing's centre of gravity, is at the top of the
flutter panel). A field's bar is its scaled derivative (:meth:`Sensitivities.scaled`): the
elasticity, or for a field at 0 the change per 1 % of a typical size, marked '(at 0)'.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.plot import write_figure

PANELS = (("critical_speed", "critical speed"), ("flutter_speed", "flutter speed"), ("divergence_speed", "divergence speed"))


def tornado_figure(result, most: int = 15):
    """One panel per speed that has an onset: the ``most`` fields of largest effect on it, largest on top."""
    panels = [(key, title) for key, title in PANELS if result.quantity(key) is not None]
    rows = min(most, len(result.values))
    fig, axes = plt.subplots(1, max(len(panels), 1), figsize=(5.6 * max(len(panels), 1), 0.32 * rows + 2.4), squeeze=False)
    y = np.arange(rows)
    for ax, (key, title) in zip(axes[0], panels):
        order = result.ranked(key)[:rows][::-1]
        e = np.array([np.nan if result.scaled(p, key) is None else result.scaled(p, key) for p in order])
        ax.barh(y[:len(order)], np.nan_to_num(e), color="tab:blue", label="field +1 %")
        ax.barh(y[:len(order)], -np.nan_to_num(e), color="tab:orange", label="field -1 %")
        for k in np.flatnonzero(np.isnan(e)):
            ax.text(0.0, y[k], "one-sided / none", va="center", ha="center", fontsize=7, color="grey")
        ax.axvline(0.0, color="k", lw=0.8)
        labels = [p + (" (at 0)" if result.values[p] == 0.0 else "") for p in order]
        ax.set_yticks(y[:len(order)], labels, fontsize=7)
        ax.set_title(f"{title}: {result.quantity(key):.1f} m/s", fontsize=9)
        ax.set_xlabel("% change of the speed", fontsize=8)
        ax.tick_params(axis="x", labelsize=7)
        ax.grid(axis="x", alpha=0.3)
    axes[0][0].legend(loc="lower right", fontsize=7)
    fig.suptitle(f"{result.result.name}\ncase {result.result.case}: change of each speed for +-1 % of each field "
                 "(of a typical size for a field at 0)", fontsize=9)
    fig.tight_layout()
    return fig


def write_tornado(result, directory: str | Path) -> Path:
    """Write ``sensitivities_<case>.png`` into ``directory``; returns its path."""
    fig = tornado_figure(result)
    return write_figure(fig, Path(directory) / f"sensitivities_{result.result.case}.png")
