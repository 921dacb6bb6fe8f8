"""Natural frequencies against the number of elements (paper Fig. 5)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt

from dpflutter.plot import write_figure


def write_convergence(study, directory: str | Path, name: str = "") -> Path:
    fig, (ax, ax_rel) = plt.subplots(1, 2, figsize=(11, 4.2))
    finest = study.frequencies_hz[-1]
    for k, label in enumerate(study.descriptions):
        ax.plot(study.elements, study.frequencies_hz[:, k], marker="o", label=f"{label} ({finest[k]:.2f} Hz)")
        # the finest mesh itself differs by 0 from itself: no point of a log axis
        ax_rel.semilogy(study.elements[:-1], abs(study.frequencies_hz[:-1, k] / finest[k] - 1) * 100, marker="o")
    ax.set_xlabel("number of beam elements")
    ax.set_ylabel("natural frequency (Hz)")
    fig.suptitle(f"{name}\nclean-wing natural frequencies against the mesh (paper Fig. 5)", fontsize=10)
    ax.legend(fontsize=7)
    ax_rel.set_xlabel("number of beam elements")
    ax_rel.set_ylabel(f"difference from {study.elements[-1]} elements (%)")
    for a in (ax, ax_rel):
        a.grid(alpha=0.3)
    fig.tight_layout()
    return write_figure(fig, Path(directory) / "convergence.png")
