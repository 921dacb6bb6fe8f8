"""Results as xarray Datasets and netCDF files (dpflutter.io.labelled).

Truths: the result arrays themselves (the Dataset is a relabelling, values must be equal);
netCDF read back by SciPy's reader, which knows nothing of dpflutter or xarray; and, for the
mode shape at a crossing, the classical divergence mode of a uniform clamped wing in strip
theory, twist theta(y) = sin(pi y / 2L) (Hodges & Pierce, Introduction to Structural Dynamics
and Aeroelasticity, sec. 4.2: the torsional divergence eigenproblem GJ theta'' + q c e a theta = 0).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner
from scipy.io import netcdf_file

import dpflutter
from dpflutter.cli.app import cli
from dpflutter.io.labelled import split_complex, write_netcdf
from dpflutter.structure.assembly import WingStructure

EXAMPLE = "examples/p2006t.yaml"


@pytest.fixture(scope="module")
def result():
    return dpflutter.analyze(dpflutter.load_model(EXAMPLE))


def test_flutter_dataset_is_the_result_relabelled(result):
    ds = result.to_xarray()
    assert ds.sizes["speed"] == result.speeds.size and ds.sizes["mode"] == len(result.mode_names)
    np.testing.assert_array_equal(ds["speed"], result.speeds)
    np.testing.assert_array_equal(ds["g_positive_unstable"], result.g)
    np.testing.assert_array_equal(ds["frequency"], result.frequency_hz)
    np.testing.assert_array_equal(ds["damping_ratio_positive_stable"], result.damping_ratio)
    np.testing.assert_array_equal(ds["root"], result.roots)
    assert list(ds["mode_name"].values) == result.mode_names
    assert list(ds["crossing_speed"].values) == [c.speed for c in result.crossings]
    assert list(ds["crossing_type"].values) == [c.kind for c in result.crossings]
    assert ds.attrs["critical_speed"] == result.critical_speed and ds["g_positive_unstable"].attrs["units"] == "1"
    shape = ds["shape"].values
    assert shape.shape == (len(result.crossings), len(result.problem.solver_system.physical_labels))
    np.testing.assert_allclose(np.abs(shape).max(axis=1), 1.0, rtol=1e-14)  # largest component 1


def test_netcdf_round_trip_and_plain_reader(result, tmp_path):
    path = write_netcdf(result.to_xarray(), tmp_path / "flutter.nc")
    back = xr.open_dataset(path, engine="scipy")
    np.testing.assert_array_equal(back["root_real"] + 1j * back["root_imag"], result.roots)
    assert "root" not in back and back["root_real"].attrs["part"] == "real part of root"
    assert list(back["mode_name"].values) == result.mode_names
    assert back["crossing_onset"].dtype == bool
    with netcdf_file(path, mmap=False) as f:  # no xarray, no dpflutter: the file alone
        g = f.variables["g_positive_unstable"].data.copy()
        assert f.variables["g_positive_unstable"].dimensions == ("speed", "mode")
        assert f.variables["speed"].units == b"m/s"
    np.testing.assert_array_equal(g, result.g)


def test_split_complex_keeps_real_variables():
    ds = xr.Dataset({"a": ("x", np.array([1 + 2j, 3 - 1j])), "b": ("x", [1.0, 2.0])})
    out = split_complex(ds)
    assert set(out.data_vars) == {"a_real", "a_imag", "b"}
    np.testing.assert_array_equal(out["a_imag"], [2.0, -1.0])


def test_divergence_shape_is_the_classical_twist_mode():
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["propellers"] = []
    data["wing"] |= {"chord": 1.0, "elements": 10}  # uniform: the closed form holds
    model = dpflutter.Model.model_validate(data)
    ds = dpflutter.analyze(model).to_xarray()
    k = list(ds["crossing_type"].values).index("divergence")
    labels = list(ds["dof"].values)
    twist = [i for i, label in enumerate(labels) if label.endswith(".ry")]
    nodes = [int(labels[i].split(".")[0].removeprefix("node")) for i in twist]
    theta = ds["shape"].values[k, twist]
    assert np.abs(theta.imag).max() < 1e-12 * np.abs(theta).max()  # a real root has a real shape
    y = WingStructure(model.wing).mesh.node_y[nodes]
    # 10 elements resolve a sine to better than 1e-5; 1e-4 leaves room for the lumped strips
    np.testing.assert_allclose(theta.real / theta.real[-1], np.sin(np.pi * y / (2 * model.wing.semi_span)), atol=1e-4)


def test_sweep_dataset_and_cli_netcdf(tmp_path):
    model = dpflutter.load_model(EXAMPLE)
    values = [0.2, 0.5]
    study = dpflutter.sweep(model, {"propellers[0].span_position": values})
    ds = study.to_xarray()
    assert ds["critical_speed"].dims == ("propellers_0_span_position",)
    assert ds["propellers_0_span_position"].attrs["path"] == "propellers[0].span_position"
    np.testing.assert_array_equal(ds["critical_speed"], [r["critical_speed"] for r in study.records])
    assert list(ds["critical_type"].values) == [r["critical_type"] for r in study.records]
    runner = CliRunner()
    sweep = tmp_path / "sweep.nc"
    out = runner.invoke(cli, ["sweep", EXAMPLE, "--param", "propellers[0].span_position", "--values", "0.2,0.5",
                              "--netcdf", str(sweep), "--json", "--no-progress"], catch_exceptions=False)
    assert out.exit_code == 0
    with netcdf_file(sweep, mmap=False) as f:
        np.testing.assert_array_equal(f.variables["critical_speed"].data, json.loads(out.stdout)["critical_speed"])
    flutter = tmp_path / "flutter.nc"
    out = runner.invoke(cli, ["flutter", EXAMPLE, "--netcdf", str(flutter), "--json"], catch_exceptions=False)
    assert out.exit_code == 0 and f"wrote {flutter}" in out.stderr
    assert xr.open_dataset(flutter, engine="scipy").attrs["critical_speed"] == json.loads(out.stdout)["critical_speed"]
