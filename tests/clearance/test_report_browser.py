"""The HTML report in a real headless browser (Debian's chromium, see headless_browser.py).

It must open offline (no request leaves the machine: the browser has no network), render with
no console error, warning or uncaught exception, name every case, show its verdict, and its
screenshot must not be blank. Without a browser the test is skipped on a workstation and fails
in CI (``CI`` set), where ``.ci/run`` installs one.
"""

from __future__ import annotations

import hashlib
import io
import os
import re
import time
from pathlib import Path

import numpy as np
import pytest

from example_case import EXAMPLE
from headless_browser import Browser, find_chromium


@pytest.fixture(scope="module")
def browser():
    executable = find_chromium()
    if executable is None:
        message = "no chromium on PATH (apt-get install chromium); set DPFLUTTER_CHROMIUM to use another"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    with Browser(executable) as b:
        yield b


def test_report_is_self_contained(example_run):
    text = example_run.report.read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>") and "</html>" in text
    # nothing is fetched: no external script, style sheet, image, font or frame
    assert not re.search(r"<(link|iframe|img|object|embed)\b", text)
    assert not re.search(r"""(src|href)\s*=\s*["'](?!#)""", text)
    assert not re.search(r"url\((?!#)", text) and "@import" not in text


def test_report_renders_in_a_browser(example_run, browser):
    from PIL import Image

    browser.open(example_run.report)
    time.sleep(0.3)  # let the page's script and layout settle before reading it
    text = browser.evaluate("document.body.innerText")
    for case in example_run.data["cases"]:
        assert case["name"] in text
    verdict = "CLEARED: free of flutter" if example_run.data["passed"] else "NOT CLEARED"
    assert verdict in text
    assert browser.evaluate("document.querySelectorAll('figure[data-plot] svg').length") == 2  # nominal and governing
    assert browser.evaluate("document.querySelectorAll('#envelope svg').length") == 1  # every case's g
    assert browser.evaluate("document.querySelectorAll('#vacuum svg').length") == 6  # the first in-vacuo modes
    # for an authority: the input file's SHA-256, the program, a document number and a sign-off block
    digest = hashlib.sha256(Path(EXAMPLE).read_bytes()).hexdigest()
    assert digest in text and f"DPF-{digest[:8].upper()}, revision A" in text and "dpflutter " in text
    assert all(role in text for role in ("prepared", "checked", "approved"))
    assert "7.0e5 N m^2" in text and "700000" not in text  # EI as engineers write it
    # the speed labels sit wholly inside their figure (not clipped)
    inside = browser.evaluate("""Array.from(document.querySelectorAll('figure svg text')).filter(
        t => t.textContent === 'V_D' || t.textContent === 'required').map(t => {
          const r = t.getBoundingClientRect(), s = t.ownerSVGElement.getBoundingClientRect();
          return r.width > 0 && r.left >= s.left && r.right <= s.right && r.top >= s.top && r.bottom <= s.bottom; })""")
    assert len(inside) >= 6 and all(inside), inside
    shot = np.asarray(Image.open(io.BytesIO(browser.screenshot())).convert("RGB"), dtype=float)
    # not blank: a blank page is one colour; this one has text, a table and plots on white
    background = shot[5, 5]
    ink = np.any(np.abs(shot - background) > 40, axis=-1).mean()
    assert shot.shape[0] > 1000 and 0.02 < ink < 0.9, ink
    assert len(np.unique(shot.reshape(-1, 3)[::97], axis=0)) > 50  # colours of the plots and the margin cells
    # the legend: clicking a mode fades the others, clicking it again shows all
    plot = "plot0"
    browser.evaluate(f"document.getElementById('{plot}-legend1-text').dispatchEvent(new MouseEvent('click', {{bubbles: true}}))")
    assert browser.evaluate(f"document.getElementById('{plot}-mode0-g').style.opacity") == "0.15"
    assert browser.evaluate(f"document.getElementById('{plot}-mode1-g').style.opacity") == "1"
    browser.evaluate(f"document.getElementById('{plot}-legend1-text').dispatchEvent(new MouseEvent('click', {{bubbles: true}}))")
    assert browser.evaluate(f"document.getElementById('{plot}-mode0-g').style.opacity") == "1"
    assert browser.problems() == []


def test_the_browser_check_sees_errors(tmp_path, browser):
    # the check above can fail: a page with a script error, a console error and an external asset
    page = tmp_path / "bad.html"
    page.write_text('<!DOCTYPE html><html><body><p>x</p><img src="https://example.org/a.png">'
                    '<script>console.error("boom"); undefinedFunction();</script></body></html>')
    browser.open(page)
    time.sleep(0.3)
    problems = " | ".join(browser.problems())
    assert "boom" in problems and "undefinedFunction" in problems and "example.org" in problems
