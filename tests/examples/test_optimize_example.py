"""examples/optimize.py: its docstring matches its problem, it reports every iteration, and it
writes no file unless asked (its history figure is tracked in docs/figures/)."""

import importlib.util
import re
from pathlib import Path

import pytest

pytest.importorskip("openmdao")

ROOT = Path(__file__).resolve().parents[2]


def example():
    spec = importlib.util.spec_from_file_location("optimize_example", ROOT / "examples" / "optimize.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_docstring_states_the_design_variables_the_code_has():
    module = example()
    count, low, high = re.search(r"\((\d+) variables, ([\d.]+)-([\d.]+) Hz", module.__doc__).groups()
    assert int(count) == module.ENGINES and (float(low), float(high)) == module.BOUNDS


def test_one_progress_line_per_iteration_and_no_figure_by_default(capsys, monkeypatch, tmp_path):
    module = example()
    import dpflutter
    from dpflutter.studies.layouts import layout_model

    model = layout_model(dpflutter.load_model(module.EXAMPLE), 2)  # two engines: a small, fast problem
    prob, _, _ = module.build(model)
    prob.setup()
    prob.run_model()
    prob.compute_totals()  # what SLSQP asks at an iterate
    err = capsys.readouterr().err
    assert re.fullmatch(r"iteration +1: critical +[\d.]+ m/s, damping KS [-+][\d.e+-]+, mounts( [\d.]+){2} Hz "
                        r"\(\d+ evaluations, \d+ s\)\n", err), err
    parser_default = re.search(r'"--figure", type=Path, default=(\w+)', (ROOT / "examples" / "optimize.py").read_text())
    assert parser_default.group(1) == "None"  # the tracked docs figure is written only when asked
