"""Root locus of a flutter analysis: the tracked roots s = sigma + i omega in the complex plane as
the airspeed rises, and the real roots against airspeed, where a divergence is a real root
crossing zero (docs/theory.md, sec. 6).

The real roots are not tracked modes: they are the eigenvalues of the state matrix A(U) at the
sweep's speeds that cannot be told from real (:func:`dpflutter.solve.critical.is_real`), drawn
as points; those beyond the slowest tracked mode's |s| are left out (aerodynamic lag states).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.plot import write_figure
from dpflutter.plot.vg import CASE_TITLES, STYLES
from dpflutter.solve.critical import is_real


def real_roots(result) -> tuple[np.ndarray, np.ndarray]:
    """(speeds m/s, real roots 1/s) of ``result``'s state matrices at its speeds, within the tracked roots' reach."""
    matrix = result.problem.matrix
    reach = np.abs(result.roots).min() if result.roots.size else np.inf
    speeds, roots = [], []
    for u in result.speeds:
        s = np.linalg.eigvals(matrix.at(float(u)))
        pick = is_real(s, matrix.rounding(float(u))) & (np.abs(s) <= reach)
        speeds += [u] * int(pick.sum())
        roots += list(s[pick].real)
    return np.array(speeds), np.array(roots)


def locus_figure(result):
    """Left: the tracked roots' locus (sigma against omega / 2 pi), coloured by mode, onsets marked.
    Right: the real roots against the airspeed, a divergence marked where one crosses zero."""
    fig, (ax_l, ax_r) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1.4, 1]})
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    for m, name in enumerate(result.mode_names):
        s = result.roots[:, m]
        ax_l.plot(s.real, np.abs(s.imag) / (2 * np.pi), color=colours[m % 10], lw=1.3, label=f"{m + 1}: {name}")
        ax_l.plot(s.real[0], abs(s.imag[0]) / (2 * np.pi), "o", ms=3, color=colours[m % 10])  # the lowest speed
    for c in result.crossings:
        if c.onset and c.kind == "flutter" and not result.below_range(c):
            st = STYLES["flutter"]
            ax_l.plot(0.0, c.frequency_hz, st["marker"], color=st["colour"], ms=st["ms"], zorder=5)
            ax_l.annotate(f" flutter {c.speed:.1f} m/s", (0.0, c.frequency_hz), fontsize=8, color=st["colour"])
    ax_l.axvline(0.0, color="k", lw=0.8)
    ax_l.set_xlabel("real part sigma (1/s)  (> 0 unstable)")
    ax_l.set_ylabel("frequency omega / 2 pi (Hz)")
    ax_l.set_title("tracked roots from the lowest speed (dot) upwards", fontsize=9)
    ax_l.grid(alpha=0.3)
    ax_l.legend(fontsize=6, loc="upper left", title="tracked modes (shape at 0 m/s)", title_fontsize=7)
    speeds, roots = real_roots(result)
    ax_r.plot(speeds, roots, ".", ms=3, color="0.3", label="real roots of A(U)")
    for c in result.crossings:
        if c.kind == "divergence" and not result.below_range(c):
            st = STYLES["divergence"]
            ax_r.plot(c.speed, 0.0, st["marker"], mfc="none", mec=st["colour"], mew=2, ms=st["ms"], zorder=5,
                      label=f"divergence {'onset' if c.onset else 'recovery'} {c.speed:.1f} m/s")
    ax_r.axhline(0.0, color="k", lw=0.8)
    ax_r.set_xlabel("true airspeed (m/s)")
    ax_r.set_ylabel("real root sigma (1/s)  (> 0 unstable)")
    ax_r.set_title("real roots: a divergence is one crossing zero", fontsize=9)
    ax_r.grid(alpha=0.3)
    ax_r.legend(fontsize=8, loc="best")
    fig.suptitle(f"{result.name}\nroot locus, {CASE_TITLES.get(result.case, result.case)}, "
                 f"V = {result.speeds[0]:g}-{result.speeds[-1]:g} m/s", fontsize=10)
    fig.tight_layout()
    return fig


def write_locus(result, directory: str | Path) -> Path:
    """Write ``locus_<case>.png`` into ``directory``; return its path."""
    return write_figure(locus_figure(result), Path(directory) / f"locus_{result.case}.png")
