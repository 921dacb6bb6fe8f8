"""CSV output of tracked curves."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from dpflutter.io.atomic import write_text


def flutter_csv(result, path: str | Path) -> Path:
    """One row per (speed, tracked mode): speed m/s, frequency Hz, g, damping ratio, Re, Im (1/s)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["speed_m_s", "mode", "mode_name", "frequency_hz", "g", "damping_ratio", "real_1_s", "imag_1_s"])
    freq, g, zeta = result.frequency_hz, result.g, result.damping_ratio
    for k, u in enumerate(result.speeds):
        for m, name in enumerate(result.mode_names):
            root = result.roots[k, m]
            writer.writerow(
                [f"{u:.6g}", m, name, f"{freq[k, m]:.8g}", f"{g[k, m]:.8g}", f"{zeta[k, m]:.8g}",
                 f"{root.real:.10g}", f"{root.imag:.10g}"]
            )
    return write_text(path, buffer.getvalue())
