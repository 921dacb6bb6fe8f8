"""The figures of the bundled example: what each axis shows and in which unit, checked on the
figure objects (the images themselves were looked at; copies are in docs/figures/)."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

import dpflutter
from dpflutter.plot.locus import locus_figure
from dpflutter.plot.modes import shape_figure
from dpflutter.structure.assembly import WingStructure

EXAMPLE = "examples/p2006t.yaml"


@pytest.fixture(scope="module")
def result():
    return dpflutter.analyze(dpflutter.load_model(EXAMPLE), "coupled")


def test_root_locus_draws_the_real_root_that_crosses_zero_at_divergence(result):
    fig = locus_figure(result)
    ax_l, ax_r = fig.axes[:2]
    points = next(line for line in ax_r.lines if line.get_label() == "real roots of A(U)")
    u, sigma = np.asarray(points.get_xdata()), np.asarray(points.get_ydata())
    v = result.divergence.speed
    step = np.diff(result.speeds).max()
    near = np.abs(u - v) <= 2 * step  # the real root on both sides of zero around the divergence speed
    assert (sigma[near & (u < v)] < 0).any() and (sigma[near & (u > v)] > 0).any()
    square = next(line for line in ax_r.lines if line.get_marker() == "s")
    assert square.get_xdata()[0] == v and square.get_ydata()[0] == 0.0
    # the locus: one curve per tracked mode, its frequency in Hz, the flutter onset on sigma = 0
    assert len([line for line in ax_l.lines if line.get_label()[:1].isdigit()]) == len(result.mode_names)
    onset = next(line for line in ax_l.lines if line.get_marker() == "o" and line.get_xdata()[0] == 0.0
                 and line.get_ydata()[0] == result.flutter.frequency_hz)
    assert onset is not None and "(Hz)" in ax_l.get_ylabel()
    plt.close(fig)


def test_mode_shapes_put_deflections_and_rotations_on_axes_of_their_own_units(result):
    from dpflutter.io.labelled import crossing_shapes

    labels, shapes = crossing_shapes(result)
    node_y = WingStructure(result.problem.model.wing).mesh.node_y
    flutter = result.crossings.index(result.flutter)
    fig = shape_figure(shapes[flutter], labels, node_y, "flutter onset " + "x + " * 40, [1.77])
    ax_d, ax_r = fig.axes[:2]
    assert ax_d.get_ylabel() == "deflection (m)" and ax_r.get_ylabel() == "rotation (rad)"
    # at a flutter onset the bending lags the twist: the shape is complex, drawn as two parts
    assert {line.get_linestyle() for line in ax_d.lines if line.get_label().startswith("flapwise")} == {"-", "--"}
    fig.canvas.draw()
    title = fig._suptitle.get_window_extent()
    assert title.x0 >= 0 and title.x1 <= fig.bbox.width  # wrapped, not run off the image
    plt.close(fig)


def test_sweep_axis_names_the_field_with_its_unit():
    from types import SimpleNamespace

    from dpflutter.plot.studies import sweep_figure

    values = np.linspace(0.1, 0.9, 3)
    study = SimpleNamespace(params=["wing.torsional_stiffness"], values=[values], case="coupled", shape=(3,),
                            grid=lambda key: np.array([150.0, 160.0, 170.0]) if key != "critical_type"
                            else np.array(["flutter"] * 3, dtype=object))
    fig = sweep_figure(study, "test")
    assert fig.axes[0].get_xlabel() == "wing.torsional_stiffness (N m^2)"
    plt.close(fig)


def test_layout_panels_share_the_span_axis():
    from dpflutter.plot.studies import layouts_figures

    model = dpflutter.load_model(EXAMPLE)
    study = dpflutter.layouts(model, [1, 3], progress=False)
    plans, speeds = layouts_figures(study, model.name)
    plans.canvas.draw()
    boxes = [ax.get_position() for ax in plans.axes]
    assert len({ax.get_xlim() for ax in plans.axes}) == 1
    assert max(b.x0 for b in boxes) - min(b.x0 for b in boxes) < 1e-6  # same left edge: y = 0 lines up
    assert max(b.width for b in boxes) - min(b.width for b in boxes) < 1e-6
    plt.close(plans)
    plt.close(speeds)
