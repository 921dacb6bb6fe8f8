"""Documentation that is generated must be current; the README's commands must name real things."""

from pathlib import Path

from dpflutter.model.reference import reference


def test_model_file_reference_is_generated_from_the_schema():
    # docs/model-file.md is written by `python -m dpflutter.model.reference`; regenerate it
    # after changing src/dpflutter/model/schema.py.
    assert Path("docs/model-file.md").read_text() == reference()


def test_readme_starts_with_the_install_run_and_test_commands():
    text = Path("README.md").read_text()
    blocks = [b.split("```")[0].strip() for b in text.split("```bash")[1:3]]
    assert blocks[0] == "pip install . && dpflutter flutter examples/p2006t.yaml"
    assert blocks[1] == 'pip install ".[test]" && python -m pytest'
    assert Path(".ci/run").read_text().strip().endswith(blocks[1])


def test_public_api_names_are_the_functions_not_modules():
    import inspect

    import dpflutter
    import dpflutter.studies.sweep  # noqa: F401  (a submodule import must not shadow the function)

    for name in dpflutter.__all__:
        assert not inspect.ismodule(getattr(dpflutter, name)), name
