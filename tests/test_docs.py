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


def test_readme_python_snippet_runs_as_a_script(tmp_path):
    """Saved as a file and run with ``python`` from the repository root, as a user would: the
    sweep starts a local Dask cluster, whose workers import the script again (spawn). A first
    script runs clean: nothing at all on stderr (no warning, no note on how the job ran)."""
    import os
    import subprocess
    import sys

    text = Path("README.md").read_text()
    snippet = text.split("```python", 1)[1].split("```", 1)[0]
    script = tmp_path / "readme_snippet.py"
    script.write_text(snippet)
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300, env=os.environ)
    assert run.returncode == 0, run.stderr[-3000:]
    first = run.stdout.splitlines()[0].split()
    assert float(first[0]) > 0 and first[1] in ("flutter", "divergence")
    assert "span_position" in run.stdout and "critical_speed" in run.stdout
    assert run.stderr == ""


def test_docs_describe_the_software_not_its_history():
    # The docs are for users: no references to the project's issues or work sessions.
    import re

    for path in [Path("README.md"), *sorted(Path("docs").glob("*.md"))]:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            assert not re.search(r"\bissues? #?\d+|\bthis session\b|\bthe issue's\b", line, re.I), f"{path}:{number}: {line}"

