"""Model-file validation: every rule gives one located line with the field, value, rule and unit.

Truth: issue 7, item 1, and the rules declared in ``dpflutter.model.schema`` (listed in
docs/reliability.md). Each case mutates the bundled example in one way and checks the single
problem line: the field path, the YAML line of that key, and words of the rule.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import pytest
import yaml
from pydantic import BaseModel

from dpflutter.errors import ModelError, ModelWarning
from dpflutter.model import resources
from dpflutter.model.load import field_info, load_model, model_from_data, parse_text, unit_of
from dpflutter.model.schema import Model

EXAMPLE = Path("examples/p2006t.yaml")


def example() -> dict:
    return parse_text(EXAMPLE.read_text())[0]


def problems_of(tmp_path, change) -> list[str]:
    data = example()
    change(data)
    path = tmp_path / "model.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    with pytest.raises(ModelError) as info:
        load_model(path)
    return info.value.problems


def setter(*path_value):
    *path, value = path_value

    def change(d):
        for part in path[:-1]:
            d = d[part]
        d[path[-1]] = value
    return change


def deleter(*path):
    def change(d):
        for part in path[:-1]:
            d = d[part]
        del d[path[-1]]
    return change


TWO_PROPS = lambda d: d["propellers"].append(dict(d["propellers"][0], span_position=0.5))  # noqa: E731

#: name: (change, field path in the line, words the rule must contain)
CASES = {
    "text for a number": (setter("wing", "semi_span", "long"), "wing.semi_span", ["must be a number", "(m)", "got text"]),
    "number with a unit": (setter("wing", "semi_span", "5.7 m"), "wing.semi_span", ["must be a number"]),
    "boolean for a number": (setter("wing", "bending_stiffness", True), "wing.bending_stiffness", ["number or [root, tip]", "boolean"]),
    "boolean for a count": (setter("wing", "elements", True), "wing.elements", ["whole number", "boolean"]),
    "fractional count": (setter("wing", "elements", 2.5), "wing.elements", ["whole number"]),
    "NaN": (setter("propellers", 0, "rotor_mass", float("nan")), "propellers[0].rotor_mass", ["finite", "(kg)"]),
    "infinity": (setter("propellers", 0, "pivot_offset_up", float("inf")), "propellers[0].pivot_offset_up", ["finite"]),
    "huge integer": (setter("wing", "torsional_stiffness", 10**400), "wing.torsional_stiffness", ["finite", "too large"]),
    "negative": (setter("wing", "bending_stiffness", -7e5), "wing.bending_stiffness", ["bending_stiffness must be finite and > 0, and at most 1e+15 (N m^2)"]),
    "tapered, bad tip": (setter("wing", "chord", [1.2, -0.1]), "wing.chord", ["tip value -0.1", "chord must be finite and > 0, and at most 50 m"]),
    "tapered, three values": (setter("wing", "chord", [1, 2, 3]), "wing.chord", ["number or [root, tip]", "list of 3"]),
    "fraction > 1": (setter("wing", "elastic_axis", 1.3), "wing.elastic_axis", ["must be a fraction in [0, 1]", "chord fraction"]),
    "negative structural damping": (setter("wing", "structural_damping", -0.02), "wing.structural_damping", ["must be in [0, 2)"]),
    "critical structural damping": (setter("wing", "structural_damping", 2.0), "wing.structural_damping", ["must be in [0, 2)"]),
    "count too small": (setter("propellers", 0, "blades", 1), "propellers[0].blades", ["[2, 12]"]),
    "unknown key": (setter("wing", "colour", "red"), "wing.colour", ["unknown key"]),
    "misspelt key": (setter("wing", "semi_spam", 5.7), "wing.semi_spam", ["did you mean 'semi_span'"]),
    "missing key": (deleter("wing", "semi_span"), "wing.semi_span", ["required key is missing", "m;"]),
    "literal": (setter("propellers", 0, "rotation", "up"), "propellers[0].rotation", ["'cw' or 'ccw'"]),
    "section not a mapping": (setter("wing", [1, 2]), "wing", ["must be a mapping", "list"]),
    "list not a list": (setter("propellers", {"a": 1}), "propellers", ["must be a list", "mapping"]),
    "altitude and density": (setter("flight", "density", 1.0), "flight.density", ["exactly one", "not both"]),
    "neither altitude nor density": (deleter("flight", "altitude"), "flight", ["exactly one", "neither"]),
    "negative speed": (setter("flight", "speed_range", [-10, 100]), "flight.speed_range", [">= 0 m/s"]),
    "empty speed range": (setter("flight", "speed_range", [100, 100]), "flight.speed_range", ["empty range"]),
    "reversed speed range": (setter("flight", "speed_range", [300, 10]), "flight.speed_range", ["empty range"]),
    "speed range of one": (setter("flight", "speed_range", [10]), "flight.speed_range", ["list of 2 numbers"]),
    "too few speed points": (setter("flight", "speed_points", 1), "flight.speed_points", ["[2, 100000]"]),
    "propeller outside the span": (setter("propellers", 0, "span_position", 1.2), "propellers[0].span_position", ["[0, 1]", "semi-span"]),
    "point mass outside the span": (
        setter("wing", "point_masses", [{"span_position": -0.1, "mass": 10.0}]), "wing.point_masses[0].span_position", ["[0, 1]"]),
    "blade chord above the radius": (setter("propellers", 0, "blade_chord", 0.9), "propellers[0].blade_chord", ["smaller than the radius"]),
    "both rpm and advance ratio": (setter("propellers", 0, "rpm", 2000), "propellers[0].advance_ratio", ["exactly one", "not both"]),
    "radius of gyration below the CG offset": (
        lambda d: d["wing"].update(center_of_gravity=0.9), "wing.radius_of_gyration", ["CG offset"]),
    "torsional inertia below m x_cg^2": (
        lambda d: (d["wing"].pop("radius_of_gyration"), d["wing"].update(center_of_gravity=0.7, torsional_inertia=0.1)),
        "wing.torsional_inertia", ["negative"]),
    "stiffness matrix and scalars": (
        lambda d: [d["wing"].pop(k) for k in ("torsional_stiffness", "chordwise_bending_stiffness")]
        and d["wing"].update(stiffness_matrix=[[1e6 if i == j else 0 for j in range(6)] for i in range(6)]),
        "wing.bending_stiffness", ["either 'stiffness_matrix' or the scalar"]),
    "stiffness matrix not positive definite": (
        lambda d: [d["wing"].pop(k) for k in ("bending_stiffness", "torsional_stiffness", "chordwise_bending_stiffness")]
        and d["wing"].update(stiffness_matrix=[[1e6 if i == j else (2e6 if i + j == 1 else 0) for j in range(6)] for i in range(6)]),
        "wing.stiffness_matrix", ["positive definite"]),
    "overlapping propellers": (TWO_PROPS, "propellers[1]", ["intersects the disc of propellers[0]", "1.083 m apart", "1.524 m"]),
    "too many propellers": (lambda d: d.update(propellers=d["propellers"] * 1001), "propellers", ["at most 1000"]),
    "name not text": (setter("name", 2006), "name", ["must be text"]),
    "reduced modes above the DOFs": (setter("analysis", {"reduced_modes": 100}), "analysis.reduced_modes", ["<= the 32"]),
    "unknown aerodynamic model": (setter("wing", "aerodynamic_model", "panel"), "wing.aerodynamic_model", ["'strip', 'modified-strip' or 'doublet-lattice'"]),
    "unknown compressibility": (setter("flight", "compressibility", "karman-tsien"), "flight.compressibility", ["'prandtl-glauert'"]),
    "speed of sound without compressibility": (
        setter("flight", "speed_of_sound", 340.0), "flight.speed_of_sound", ["only with compressibility: prandtl-glauert"]),
    "compressible speed range reaching Mach 1": (
        lambda d: d["flight"].update(compressibility="prandtl-glauert", speed_range=[10, 340]),
        "flight.speed_range", ["below the speed of sound 330.8 m/s"]),
    "compressible with a density and no speed of sound": (
        lambda d: (d["flight"].pop("altitude"), d["flight"].update(density=0.96, compressibility="prandtl-glauert")),
        "flight.speed_of_sound", ["required with compressibility: prandtl-glauert"]),
}


@pytest.mark.parametrize("name", CASES)
def test_each_problem_is_one_located_line(tmp_path, name):
    change, field, words = CASES[name]
    problems = problems_of(tmp_path, change)
    assert len(problems) == 1, problems
    line = problems[0]
    assert "\n" not in line
    m = re.match(rf"{re.escape(str(tmp_path / 'model.yaml'))}:(\d+): (\S+)", line)
    assert m, line
    assert m.group(2).rstrip(":") == field, line
    for word in words:
        assert word in line, (word, line)


def test_line_numbers_point_at_the_key(tmp_path):
    text = EXAMPLE.read_text().replace("blades: 3 ", "blades: 30")
    path = tmp_path / "model.yaml"
    path.write_text(text)
    with pytest.raises(ModelError) as info:
        load_model(path)
    [line] = info.value.problems
    number = int(line.split(":")[1])
    assert "blades: 30" in text.splitlines()[number - 1]


def test_all_problems_are_reported_at_once_in_file_order(tmp_path):
    def change(d):
        d["flight"]["speed_range"] = [50, 10]
        d["wing"]["semi_span"] = -1
        d["wing"]["colour"] = "red"
        d["propellers"][0]["blades"] = "three"
        d["propellers"][0]["rpm"] = 2000
        d["analysis"] = {"tracked_modes": 0}
    problems = problems_of(tmp_path, change)
    fields = [p.split(": ")[1] for p in problems]
    assert fields == ["flight.speed_range", "wing.semi_span", "wing.colour", "propellers[0].blades", "analysis.tracked_modes"]
    lines = [int(p.split(":")[1]) for p in problems]
    assert lines == sorted(lines)


def test_numbers_written_the_yaml_1_2_way_are_numbers(tmp_path):
    # PyYAML reads 7e5 and 7.0e5 as text (YAML 1.1); users and JSON mean numbers.
    text = EXAMPLE.read_text().replace("7.0e5", "7e5").replace("2.0e5", "2.0E+5")
    model = model_from_data(*parse_text(text)[::1][:1])
    assert model.wing.bending_stiffness == 7e5 and model.wing.torsional_stiffness == 2e5
    # numeric text (from files written by PyYAML) is read as the number; other text is refused
    data = example()
    data["wing"]["semi_span"] = "5.7"
    data["wing"]["elements"] = "5"
    assert model_from_data(data).wing.semi_span == 5.7


def test_duplicate_keys_and_yaml_errors(tmp_path):
    path = tmp_path / "model.yaml"
    text = EXAMPLE.read_text().replace("  elements: 5 ", "  elements: 5\n  elements: 6 ")
    path.write_text(text)
    second = text.splitlines().index(next(x for x in text.splitlines() if x.startswith("  elements: 6"))) + 1
    with pytest.raises(ModelError, match=rf"model.yaml:{second}: not a valid YAML/JSON file: duplicate key 'elements'"):
        load_model(path)
    path.write_text("wing: [1, 2\n")
    with pytest.raises(ModelError, match=r"model.yaml:2: not a valid YAML/JSON file"):
        load_model(path)


def test_merge_keys_are_not_duplicates():
    text = EXAMPLE.read_text().replace("propellers:\n  - span_position: 0.31", "propellers:\n  - &p\n    span_position: 0.31")
    text = text.rstrip() + "\n  - <<: *p\n    span_position: 0.9\n"
    model = model_from_data(parse_text(text)[0])
    assert [p.span_position for p in model.propellers] == [0.31, 0.9]
    assert model.propellers[1].rotor_mass == 8.0


@pytest.mark.parametrize("content, words", [
    (b"", "the file is empty"), (b"# only a comment\n", "the file is empty"),
    (b"- 1\n", "top level must be a mapping"), (b"3\n", "top level must be a mapping"),
    (b"\xff\xfe\x00", "not UTF-8"),
])
def test_empty_unreadable_and_wrong_top_level(tmp_path, content, words):
    path = tmp_path / "model.yaml"
    path.write_bytes(content)
    with pytest.raises(ModelError, match=words):
        load_model(path)
    with pytest.raises(ModelError, match="no such file"):
        load_model(tmp_path / "absent.yaml")
    with pytest.raises(ModelError, match="is a directory"):
        load_model(tmp_path)


def test_colocated_propellers_are_allowed_with_a_warning():
    data = example()
    data["propellers"].append(dict(data["propellers"][0]))  # same station (issue 4)
    with pytest.warns(ModelWarning, match=r"propellers\[1\] has the same hub and rotor plane as propellers\[0\]") as caught:
        model = model_from_data(data)
    assert len(model.propellers) == 2
    assert caught[0].filename == __file__  # attributed to the caller's line, not to dpflutter's


def test_staggered_propellers_do_not_overlap():
    data = example()
    # same span station region, rotor planes 0.5 m apart (more than a blade chord): allowed
    data["propellers"].append(dict(data["propellers"][0], span_position=0.5, pivot_offset_aft=0.5))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert len(model_from_data(data).propellers) == 2


def test_memory_estimate_refuses_oversized_models(monkeypatch):
    data = example()
    data["wing"]["elements"] = 200
    model = model_from_data(data, check_memory=False)
    # auto basis: tracked modes + 4 = 14 structural modes, Wagner lags kept whole (4 per element)
    assert resources.basis_modes(model) == 14
    n = resources.state_size(model, 14)
    assert n == 2 * 14 + 4 * 200
    need = resources.memory_estimate(model)
    speeds = 146 + 101 + 1  # requested speeds, uniform tracking fill, 0 m/s
    assert need == pytest.approx(16 * speeds * n * (n - 14 + 10 + 1) + 40 * 1 * n**2)  # one speed a batch at N = 828
    monkeypatch.setattr(resources, "available_memory", lambda: 4 * resources.GIB)
    with pytest.raises(ModelError) as info:
        model_from_data(data, "m.yaml")
    [line] = info.value.problems
    assert line.startswith("m.yaml: wing.elements: value 200: too large for this machine")
    assert f"{need / resources.GIB:.1f} GiB" in line and "50%" in line and "limit 2.0 GiB" in line
    # the same model fits on a machine with enough memory, and without the check
    monkeypatch.setattr(resources, "available_memory", lambda: 1024 * resources.GIB)
    assert model_from_data(data).wing.elements == 200
    monkeypatch.setattr(resources, "available_memory", lambda: 1.0)
    assert model_from_data(data, check_memory=False).wing.elements == 200
    # the batch of the eigen solve follows the solver's: 64 speeds for small matrices, 1 from N = 600
    assert resources.chunk_size(48) == 64 and resources.chunk_size(828) == 1


def test_available_memory_is_sensible():
    available = resources.available_memory()
    assert available is None or 0 < available < 2**50


def _leaf_fields(cls, prefix=()):
    for name, info in cls.model_fields.items():
        inner = None
        for arg in [info.annotation, *getattr(info.annotation, "__args__", ())]:
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                inner = arg
        yield prefix + (name,), info
        if inner is not None:
            yield from _leaf_fields(inner, prefix + (name,))


# angles in radians (README: one convention): no unit is "deg"
UNITS = {"-", "count", "text", "m", "kg", "kg/m", "kg m", "kg m^2", "N", "N m^2", "N, N m, N m^2", "Hz", "rev/min",
         "m/s", "kg/m^3", "rad", "1/rad", "chord fraction", "fraction of the semi-span"}


def test_every_field_states_its_unit():
    fields = list(_leaf_fields(Model))
    assert len(fields) > 50
    for path, info in fields:
        assert info.description and ";" in info.description, path
        assert unit_of(info) in UNITS, (path, unit_of(info))
        assert field_info(path) is not None, path


def test_material_frame_rotation_is_in_radians_and_the_old_degree_key_is_refused():
    # Every angle of the model file is in radians. The former key `rotation` held degrees: it is
    # refused with the conversion rather than read as radians (5 deg would silently become 286 deg).
    data = example()
    data["wing"]["material_frame"] = {"rotation": [5.0, 0.0, 0.0]}
    with pytest.raises(ModelError, match=r"wing\.material_frame\.rotation: value \[5.0, 0.0, 0.0\]: replaced by "
                                         r"rotation_rad, in radians .* pi/180") as caught:
        model_from_data(data)
    assert len(caught.value.problems) == 1
    data["wing"]["material_frame"] = {"rotation_rad": [7.0, 0.0, 0.0]}  # more than a full turn
    with pytest.raises(ModelError, match=r"rotation_rad: .* must be <= 2 pi"):
        model_from_data(data)
    data["wing"]["material_frame"] = {"rotation_rad": [0.0, 0.0, 6.28]}
    assert model_from_data(data).wing.material_frame.rotation_rad == (0.0, 0.0, 6.28)
