"""The disk cache of computed tables: its folder, one computation per key, damaged files."""

import numpy as np

from dpflutter.io import cache


def test_folder_from_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("DPFLUTTER_CACHE_DIR", str(tmp_path / "given"))
    assert cache.cache_dir() == tmp_path / "given"
    monkeypatch.delenv("DPFLUTTER_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == tmp_path / "xdg" / "dpflutter"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache.cache_dir() == tmp_path / "home" / ".cache" / "dpflutter"


def test_computed_once_per_key_and_recomputed_when_damaged(monkeypatch, tmp_path):
    monkeypatch.setenv("DPFLUTTER_CACHE_DIR", str(tmp_path))
    calls = []

    def compute(value):
        calls.append(value)
        return {"q": np.array([value, 1j])}

    first = cache.cached("kind", (1.0, 2), lambda: compute(1.0))
    again = cache.cached("kind", (1.0, 2), lambda: compute(9.0))
    other = cache.cached("kind", (1.0 + 1e-15, 2), lambda: compute(2.0))
    assert calls == [1.0, 2.0]
    np.testing.assert_array_equal(again["q"], first["q"])
    assert other["q"][0] == 2.0
    for file in (tmp_path / "kind").iterdir():
        file.write_bytes(b"not a zip")
    assert cache.cached("kind", (1.0, 2), lambda: compute(3.0))["q"][0] == 3.0


def test_an_unwritable_folder_is_skipped(monkeypatch, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("DPFLUTTER_CACHE_DIR", str(blocker / "below"))  # below a file: cannot be made
    assert cache.cached("kind", (1,), lambda: {"q": np.ones(2)})["q"].sum() == 2.0
