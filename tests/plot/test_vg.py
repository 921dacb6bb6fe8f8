"""V-g plots: the g axis shows every mode's range; coincident onsets stay legible.

Truths are properties of the figure itself: the axis limits contain every plotted g, and two
onsets 0.2 m/s apart (the P2006T clean wing: divergence 150.5, flutter 150.7 m/s) each get
their own marker, their own numbered tag at a different height, and their own legend entry.
"""

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np

from dpflutter.plot.vg import vg_figure
from dpflutter.solve.critical import Crossing


def fake_result():
    speeds = np.linspace(10.0, 300.0, 30)
    g = np.stack([-1.8 * speeds / 300.0, np.sin(speeds / 40.0) * 1.2], axis=1)  # beyond |g| = 1
    divergence = Crossing("divergence", 150.5, 0.0, None, True)
    flutter = Crossing("flutter", 150.7, 8.98, 1, True)
    names = {divergence: "1st bending", flutter: "68 % 1st torsion + 25 % 1st bending"}
    return SimpleNamespace(name="test wing", case="wing-only", density=0.96, speeds=speeds, g=g,
                           frequency_hz=np.stack([np.full(30, 3.0), np.full(30, 9.0)], axis=1),
                           mode_names=["1st bending", "1st torsion"], crossings=[divergence, flutter],
                           critical=divergence, crossing_name=names.get,
                           below_range=lambda c: c.speed < speeds[0])


def test_g_axis_holds_every_mode_and_coincident_onsets_are_separate():
    result = fake_result()
    fig = vg_figure(result)
    ax_g, ax_f = fig.axes
    lo, hi = ax_g.get_ylim()
    assert lo < result.g.min() and hi > result.g.max()  # -1.8 and +1.2: nothing clipped
    tags = [t for t in ax_g.texts if t.get_text() in ("1", "2")]
    assert sorted(t.get_text() for t in tags) == ["1", "2"]
    assert tags[0].xyann[1] != tags[1].xyann[1]  # stacked, not on top of each other
    # the flutter onset is marked where its mode's curve crosses g = 0; a divergence is a real root,
    # on no curve of this plot: its line and tag only here, its root in the root locus plot
    markers = [line for line in ax_g.lines if line.get_marker() in ("o", "s")]
    assert [m.get_marker() for m in markers] == ["o"]
    handles = ax_f.get_legend().legend_handles
    square, circle = handles[0], handles[1]
    assert square.get_marker() == "s" and square.get_markerfacecolor() == "none"
    assert square.get_markersize() > circle.get_markersize()
    entries = [t.get_text() for t in ax_f.get_legend().get_texts()]
    assert entries[0].startswith("1  divergence: 150.5") and entries[1].startswith("2  flutter: 150.7")
    assert ax_f.get_legend().get_title().get_text() == "critical: 150.5 m/s (divergence)"
    plt.close(fig)


def test_an_onset_below_the_range_is_noted_not_drawn():
    result = fake_result()
    early = Crossing("divergence", 4.0, 0.0, None, True)  # below the first plotted speed, 10 m/s
    result.crossings, result.critical = [early] + result.crossings, early
    fig = vg_figure(result)
    ax_g, ax_f = fig.axes
    assert not any(4.0 in np.atleast_1d(line.get_xdata()) for ax in (ax_g, ax_f) for line in ax.lines)
    assert sorted(t.get_text() for t in ax_g.texts) == ["2", "3"]
    entries = [t.get_text() for t in ax_f.get_legend().get_texts()]
    assert entries[0].startswith("1  divergence: 4.0 m/s (below the range)")
    plt.close(fig)
