"""CSV output of tracked curves."""

from __future__ import annotations

import csv
import io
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


#: Columns of a study table: result field -> header (units).
STUDY_COLUMNS = {
    "critical_speed": "critical (m/s)",
    "critical_type": "type",
    "critical_frequency_hz": "f (Hz)",
    "flutter_speed": "flutter (m/s)",
    "divergence_speed": "divergence (m/s)",
    "flutter_mode": "flutter mode (shape at onset)",
    "error": "error",
}


def study_text(frame, coordinates: list[str]) -> str:
    """Readable table of a study DataFrame: its ``coordinates`` columns, then the main results."""
    shown = frame[coordinates + list(STUDY_COLUMNS)].rename(columns=STUDY_COLUMNS)
    if shown["error"].isna().all():
        shown = shown.drop(columns="error")
    text = shown.to_string(index=False, na_rep="-", float_format=lambda v: f"{v:.6g}")
    return text.replace(" None", "    -")


def study_csv(frame, path: str | Path) -> Path:
    """Write a study DataFrame (one row per point; speeds m/s, frequencies Hz) as CSV, atomically."""
    return write_text(path, frame.to_csv(index=False))
