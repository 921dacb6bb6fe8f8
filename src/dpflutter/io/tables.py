"""CSV output of tracked curves."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from dpflutter.io.atomic import write_text


def flutter_csv(result, path: str | Path) -> Path:
    """One row per (speed, tracked mode, numbered from 1): speed m/s, frequency Hz, damping, Re, Im (1/s).

    The two damping columns have opposite signs and say so in their names (docs/theory.md, sec. 1):
    ``g_positive_unstable`` = 2 Re(s)/|s| (the V-g convention) and ``damping_ratio_positive_stable``
    = -Re(s)/|s|, so g = -2 damping_ratio. Neither is the model's ``wing.structural_damping``
    (Nastran's g = 2 zeta of a mode in vacuo, positive damped).
    """
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["speed_m_s", "mode", "mode_name", "frequency_hz", "g_positive_unstable", "damping_ratio_positive_stable", "real_1_s", "imag_1_s"])
    freq, g, zeta = result.frequency_hz, result.g, result.damping_ratio
    for k, u in enumerate(result.speeds):
        for m, name in enumerate(result.mode_names):
            root = result.roots[k, m]
            writer.writerow(
                [f"{u:.6g}", m + 1, name, f"{freq[k, m]:.8g}", f"{g[k, m]:.8g}", f"{zeta[k, m]:.8g}",
                 f"{root.real:.10g}", f"{root.imag:.10g}"]
            )
    return write_text(path, buffer.getvalue())


def engineering(value) -> str:
    """A number as engineers write it, to 4 significant digits: 7.0e5 rather than 700000.0, 1.234e5,
    0.25, 1.524; lists as [a, b]."""
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(engineering(v) for v in value) + "]"
    if value is None:
        return "-"
    if value == 0 or 1e-3 <= abs(value) < 1e4:
        return f"{value:.4g}"
    mantissa, exponent = f"{value:.3e}".split("e")  # 4 significant digits, trailing zeros dropped: 7.0e5, 1.234e5
    mantissa = mantissa.rstrip("0")
    return f"{mantissa}{'0' if mantissa.endswith('.') else ''}e{int(exponent)}"


def decimals(tolerance: float) -> int:
    """Decimals that show a value known to ``tolerance`` (0.01 m/s: 2), no more."""
    return max(0, math.ceil(-math.log10(tolerance) - 1e-9))


def study_text(frame, coordinates: list[str], speed_tolerance: float, width: int = 80,
               extra: dict[str, tuple[str, int]] | None = None, notes=None) -> str:
    """Readable table of a study DataFrame, at most ``width`` columns wide.

    coordinates: the swept columns (a field path is headed by its last part under the rest);
    extra: more numeric columns, {column: (unit, decimals)}; speeds (m/s) are printed to the
    decimals of ``speed_tolerance`` (the precision the search refines them to), frequencies to
    1 mHz. The shape of the flutter mode at onset follows on its row when it fits, else on a
    line of its own under the row, as does ``notes(i)`` (lines of text) for row i.
    """
    d = decimals(speed_tolerance)
    extra = extra or {}

    def number(value, places):
        return "-" if value is None or value != value else f"{value:.{places}f}"

    columns = [(*_split(c), [f"{v:g}" for v in frame[c]]) for c in coordinates]
    columns += [(c, unit, [number(v, places) for v in frame[c]]) for c, (unit, places) in extra.items()]
    columns += [
        ("critical", "m/s", [number(v, d) for v in frame["critical_speed"]]),
        ("type", "", [v or "-" for v in frame["critical_type"]]),
        ("f", "Hz", [number(v, 3) if k == "flutter" else "-" for v, k in zip(frame["critical_frequency_hz"], frame["critical_type"])]),
        ("flutter", "m/s", [number(v, d) for v in frame["flutter_speed"]]),
        ("divergence", "m/s", [number(v, d) for v in frame["divergence_speed"]]),
    ]
    sizes = [max(len(top), len(unit), *map(len, values)) for top, unit, values in columns]
    legend = []
    if sum(sizes) + 2 * (len(sizes) - 1) > width:  # the paths as headers are too wide: name them above
        legend = [f"p{k + 1}: {c}" for k, c in enumerate(coordinates)]
        columns[:len(coordinates)] = [(f"p{k + 1}", "", c[2]) for k, c in enumerate(columns[:len(coordinates)])]
        sizes = [max(len(top), len(unit), *map(len, values)) for top, unit, values in columns]
    lines = legend + ["  ".join(f"{c[k]:>{s}}" for c, s in zip(columns, sizes)) for k in (0, 1)]
    modes = [m if isinstance(m, str) else "" for m in frame["flutter_mode"]]
    beside = len(lines[-1]) + 2 + max(map(len, modes + ["flutter mode (shape at onset)"])) <= width
    if beside:
        lines[len(legend)] += "  flutter mode (shape at onset)"
    for i in range(len(frame)):
        row = "  ".join(f"{c[2][i]:>{s}}" for c, s in zip(columns, sizes))
        error = frame["error"].iloc[i]
        below = [f"error: {error}"] if isinstance(error, str) else []
        if beside:
            row += "  " + modes[i]
        elif modes[i]:
            below.insert(0, wrap_terms("flutter mode at onset: ", modes[i], width - 4))
        lines.append(row)
        lines += ["    " + line.replace("\n", "\n    ") for line in below + (notes(i) if notes else [])]
    return "\n".join(line.rstrip() for line in "\n".join(lines).splitlines())


def wrap_terms(prefix: str, text: str, width: int) -> str:
    """``prefix`` + ``text``, wrapped under itself to ``width`` columns, breaking a mode name only
    between its terms (``60 % 1st torsion + 24 % prop 0 pitch``)."""
    room = max(20, width - len(prefix))
    lines: list[str] = []
    for term in text.split(" + "):
        if lines and len(lines[-1]) + 3 + len(term) <= room:
            lines[-1] += " + " + term
        else:
            lines.append(("+ " if lines else "") + term)
    return prefix + ("\n" + " " * len(prefix)).join(lines)


def _split(path: str) -> tuple[str, str]:
    """A field path as two header lines: 'propellers[0].span_position' -> ('propellers[0]', 'span_position')."""
    head, _, tail = path.rpartition(".")
    return (head, tail) if head else (path, "")


def study_csv(frame, path: str | Path) -> Path:
    """Write a study DataFrame (one row per point; speeds m/s, frequencies Hz) as CSV, atomically."""
    return write_text(path, frame.to_csv(index=False))
