"""Resampling by time, and the one rule for when a sequence needs it.

Every consumer that runs at a fixed rate (the simulator, the player, the viewer, rendering,
tracking, training) calls :func:`to_rate`: a sequence whose frames already lie on the rate's
grid (``time[0] + k / rate_hz``, within :data:`GRID_TOLERANCE_FRAMES` of a frame) is used as
it is, anything else (another rate, jittered timestamps, dropped frames) is resampled by
linear interpolation. So the same take gives the same frames everywhere.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .sequence import CoefficientSequence, check_rate

FloatArray = NDArray[np.float64]

#: Timestamps within this fraction of a frame of the grid count as on it (float rounding of
#: ``k / rate`` accumulated over a day of frames stays far below it; real jitter does not).
GRID_TOLERANCE_FRAMES = 1e-6


def on_grid(sequence: CoefficientSequence, rate_hz: float) -> bool:
    """Whether every frame lies on ``sequence.time[0] + k / rate_hz`` (k = 0, 1, ...).

    Args:
        sequence: the frames.
        rate_hz: the grid's rate [Hz].
    """
    rate = check_rate(rate_hz, "resampling rate")
    time = sequence.time
    grid = float(time[0]) + np.arange(len(time)) / rate
    return bool(np.max(np.abs(time - grid)) <= GRID_TOLERANCE_FRAMES / rate)


def to_rate(sequence: CoefficientSequence, rate_hz: float) -> CoefficientSequence:
    """``sequence`` at ``rate_hz``: itself if it is on the rate's grid, else resampled.

    Args:
        sequence: the input, any frame rate or timestamps.
        rate_hz: the consumer's rate [Hz], in :data:`facekit.coefficients.RATE_RANGE_HZ`.

    Returns:
        A sequence whose frames are ``1 / rate_hz`` apart and whose ``rate_hz`` is the rate.
    """
    rate = check_rate(rate_hz, "resampling rate")
    if not on_grid(sequence, rate):
        return resample(sequence, rate)
    if sequence.rate_hz == rate:
        return sequence
    return CoefficientSequence(
        sequence.time, sequence.values, rate, sequence.head_pose, sequence.eye_pose
    )


def resample(sequence: CoefficientSequence, rate_hz: float) -> CoefficientSequence:
    """Resample by time to ``rate_hz``, linearly interpolating between frames.

    New frames lie at ``time[0] + k / rate_hz`` for every k that does not pass the last frame,
    so any input rate (even uneven timestamps) comes out evenly spaced. Head pose and eye
    rotations are interpolated the same way.

    Args:
        sequence: the input, any frame rate.
        rate_hz: output rate [Hz], in :data:`facekit.coefficients.RATE_RANGE_HZ`.
    """
    rate = check_rate(rate_hz, "resampling rate")
    start = float(sequence.time[0])
    # a tolerance of a microsecond keeps a last frame that lands on the grid up to rounding
    count = math.floor(sequence.duration_s * rate + 1e-6) + 1
    time = start + np.arange(count) / rate
    source = sequence.time
    values = interpolate(time, source, sequence.values)
    head = None if sequence.head_pose is None else interpolate(time, source, sequence.head_pose)
    eyes = None if sequence.eye_pose is None else interpolate(time, source, sequence.eye_pose)
    return CoefficientSequence(time, values, rate, head, eyes)


def interpolate(time: FloatArray, source: FloatArray, values: FloatArray) -> FloatArray:
    """Linear interpolation of samples onto other times, held constant beyond the ends.

    Args:
        time: (N,) where to evaluate [s].
        source: (T,) increasing sample times [s].
        values: (T, C) samples.

    Returns:
        (N, C) interpolated values.
    """
    if len(source) == 1:
        return np.repeat(values[:1], len(time), axis=0)
    upper = np.clip(np.searchsorted(source, time, side="right"), 1, len(source) - 1)
    lower = upper - 1
    span = source[upper] - source[lower]
    weight = np.clip((time - source[lower]) / span, 0.0, 1.0)[:, None]
    return values[lower] * (1.0 - weight) + values[upper] * weight


__all__ = ["GRID_TOLERANCE_FRAMES", "interpolate", "on_grid", "resample", "to_rate"]
