"""The speeds an analysis solves at: the model's sweep and the tracking grid from 0 m/s."""

from __future__ import annotations

import numpy as np

from dpflutter.model.schema import Model

#: The tracking grid has at least this many uniform speeds from 0 m/s to the top speed: a
#: coarse requested grid (it only says where to tabulate) must not hide an instability.
MIN_TRACKING = 101


def sweep_speeds(model: Model) -> np.ndarray:
    """The model's sweep grid, m/s: ``flight.speed_points`` uniform speeds over ``speed_range``."""
    lo, hi = model.flight.speed_range
    return np.linspace(lo, hi, model.flight.speed_points)


def tracking_grid(speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The speeds the modes are tracked on, from 0 m/s, and the indices of ``speeds`` in it.

    The requested speeds, plus a uniform grid of MIN_TRACKING speeds from 0 to the top speed
    wherever the requested grid is coarser than that (below the range, and between its points).
    """
    speeds = np.asarray(speeds, dtype=float)
    uniform = np.linspace(0.0, float(speeds[-1]), MIN_TRACKING)
    spacing = uniform[1] - uniform[0]
    gaps = np.diff(np.concatenate([[0.0], speeds]))
    coarse = np.concatenate([[0.0], speeds])[np.flatnonzero(gaps > spacing)]  # starts of the coarse gaps
    fill = uniform[np.any((uniform[:, None] > coarse[None, :]) & (uniform[:, None] < coarse[None, :] + gaps[gaps > spacing][None, :]), axis=1)]
    grid = np.unique(np.concatenate([[0.0], fill, speeds]))
    return grid, np.searchsorted(grid, speeds)
