"""Blendshape-coefficient sequences: the one type speech, files, behaviour, runtime and viz share.

* :mod:`.sequence`: :class:`CoefficientSequence` (times, (T, 51) values, head pose, eye
  rotations) and the timestamp rule;
* :mod:`.resampling`: :func:`to_rate`, the one resampling rule (:func:`resample` off the
  grid), :func:`resample`;
* :mod:`.values`: :func:`check_values`, the one rule for values outside [0, 1];
* :mod:`.smoothing`: the paper's 5th-order 7 Hz Butterworth, zero-phase and causal;
* :mod:`.files`: :func:`read_coefficients`, :func:`write_coefficients` over the formats
  :mod:`.facekit_csv`, :mod:`.livelink_csv`, :mod:`.openroboexp_csv` (bounded-memory reader
  :mod:`.csv_table`).

This package imports only the foundation (``arkit``, ``errors``, ``tolerances``, ``atomic``).
"""

from .files import READ_FORMATS, WRITE_FORMATS, read_coefficients, write_coefficients
from .livelink_csv import LIVELINK_HEADER, livelink_row, livelink_timecode
from .openroboexp_csv import OPENROBOEXP_NAMES
from .resampling import on_grid, resample, to_rate
from .sequence import (
    EYE_POSE_NAMES,
    HEAD_POSE_NAMES,
    RATE_RANGE_HZ,
    CoefficientSequence,
    nominal_rate,
)
from .smoothing import CausalSmoother, smooth_offline
from .values import ClipTally, ValueCheck, check_values

__all__ = [
    "EYE_POSE_NAMES",
    "HEAD_POSE_NAMES",
    "LIVELINK_HEADER",
    "OPENROBOEXP_NAMES",
    "RATE_RANGE_HZ",
    "READ_FORMATS",
    "WRITE_FORMATS",
    "CausalSmoother",
    "ClipTally",
    "CoefficientSequence",
    "ValueCheck",
    "check_values",
    "livelink_row",
    "livelink_timecode",
    "nominal_rate",
    "on_grid",
    "read_coefficients",
    "resample",
    "smooth_offline",
    "to_rate",
    "write_coefficients",
]
