"""The coefficient sequence: T frames of the 51 driven ARKit coefficients with their times.

One type for every producer and consumer (speech, files, Live Link, behaviour, the runtime, the
viewer). Frames carry an optional head pose and optional eye rotations (the Live Link Face
app's ``HeadYaw/HeadPitch/HeadRoll`` and ``LeftEyeYaw ... RightEyeRoll``), which every reader,
writer and the resampler keep.

The timestamp rule (:func:`timestamp_problem`) holds for every sequence, from a file or built
in code: finite, starting at 0 s or later (seconds from the start of the take, the audio's
clock), strictly increasing, no gap longer than :data:`MAX_GAP_STEPS` times the sequence's own
median spacing (a timestamp outlier, e.g. one row at 1e5 s after ten at 25 Hz, would otherwise
make resampling generate millions of frames), and no longer than :data:`MAX_DURATION_S`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, LIVE_LINK_POSE_NAMES, NUM_BLENDSHAPES, canonical_name
from ..errors import CoefficientFileError
from ..tolerances import CONTROL_RATE_HZ

FloatArray = NDArray[np.float64]

#: Accepted frame/control rates [Hz].
RATE_RANGE_HZ = (0.1, 1000.0)

#: Head-pose column names (yaw, pitch, roll [rad]), the Live Link Face app's.
HEAD_POSE_NAMES: tuple[str, ...] = LIVE_LINK_POSE_NAMES[:3]

#: Eye-rotation column names (left then right eye, yaw, pitch, roll [rad]), the Live Link
#: Face app's.
EYE_POSE_NAMES: tuple[str, ...] = LIVE_LINK_POSE_NAMES[3:]

#: The longest gap between two frames, in the sequence's own median frame spacing. Real takes
#: drop a few frames (a tracking loss, a stalled phone) but never a thousand in a row; a longer
#: gap is a timestamp outlier (a wrong unit, a corrupt row).
MAX_GAP_STEPS = 1000.0

#: The longest sequence [s]: a day, the span of a Live Link timecode.
MAX_DURATION_S = 86400.0

#: Head and eye angles are radians within +-pi: a larger one is no pose (often degrees read as
#: radians) [rad].
MAX_POSE_ANGLE_RAD = math.pi

_INDEX = {name: i for i, name in enumerate(BLENDSHAPE_NAMES)}


def check_rate(rate_hz: float, what: str) -> float:
    """``rate_hz`` as a float if it is a finite rate in :data:`RATE_RANGE_HZ`.

    Raises:
        CoefficientFileError: it is not.
    """
    try:
        rate = float(rate_hz)
    except (TypeError, ValueError):
        rate = math.nan
    if not (math.isfinite(rate) and RATE_RANGE_HZ[0] <= rate <= RATE_RANGE_HZ[1]):
        raise CoefficientFileError(
            f"{what} must be a finite rate in [{RATE_RANGE_HZ[0]}, {RATE_RANGE_HZ[1]}] Hz, "
            f"got {rate_hz!r}"
        )
    return rate


def timestamp_problem(time: FloatArray) -> tuple[int, str] | None:
    """The first frame breaking the timestamp rule, with what is wrong, or None.

    Args:
        time: (T,) seconds.

    Returns:
        (frame index, message) or None when the times are valid.
    """
    finite = np.isfinite(time)
    if not np.all(finite):
        frame = int(np.argmax(~finite))
        return frame, f"time {float(time[frame])!r} is not a finite number of seconds"
    if time[0] < 0.0:
        return 0, (
            f"time starts at {float(time[0])!r} s; times are seconds from the start of the take "
            "(>= 0): shift the time column so the first frame is at 0 or later"
        )
    steps = np.diff(time)
    if np.any(steps <= 0):
        frame = int(np.argmax(steps <= 0)) + 1
        return frame, (
            f"time {float(time[frame])!r} s does not increase after {float(time[frame - 1])!r} s; "
            "times must strictly increase"
        )
    if len(steps) and float(time[-1] - time[0]) > MAX_DURATION_S:
        frame = int(np.argmax(time - time[0] > MAX_DURATION_S))
        return frame, (
            f"time {float(time[frame])!r} s is more than {MAX_DURATION_S:g} s after the first "
            f"frame ({float(time[0])!r} s); sequences are at most a day long: is it an outlier?"
        )
    if len(steps) >= 2:
        median = float(np.median(steps))
        worst = int(np.argmax(steps))
        if steps[worst] > MAX_GAP_STEPS * median:
            return worst + 1, (
                f"time {float(time[worst + 1])!r} s follows {float(time[worst])!r} s, a gap of "
                f"{steps[worst] / median:.3g} frames at the median spacing of {median:g} s "
                f"(at most {MAX_GAP_STEPS:g}); is this timestamp an outlier?"
            )
    return None


def _frozen(array: object, dtype: type = np.float64) -> FloatArray:
    """A read-only float64 array of ``array``, copied unless it is already read-only float64."""
    result: FloatArray = np.asarray(array, dtype=dtype)
    if result.flags.writeable:
        result = result.copy() if result is array or result.base is not None else result
        result.setflags(write=False)
    return result


def _optional_block(
    block: object, frames: int, names: tuple[str, ...], what: str
) -> FloatArray | None:
    width = len(names)
    if block is None:
        return None
    array = _frozen(block)
    if array.shape != (frames, width):
        raise CoefficientFileError(
            f"{what} must be (T, {width}) = ({frames}, {width}), got {array.shape}"
        )
    if not np.all(np.isfinite(array)):
        frame = int(np.argmax(~np.all(np.isfinite(array), axis=1)))
        raise CoefficientFileError(f"{what} has NaN or infinite entries (frame {frame})")
    wild = np.abs(array) > MAX_POSE_ANGLE_RAD + 1e-9
    if np.any(wild):
        frame, column = (int(i) for i in np.argwhere(wild)[0])
        raise CoefficientFileError(
            f"{what}: {names[column]} is {array[frame, column]:g} rad at frame {frame}; angles "
            f"are radians within +-{MAX_POSE_ANGLE_RAD:.4g} (degrees given as radians?)"
        )
    return array


@dataclass(frozen=True)
class CoefficientSequence:
    """T frames of the 51 driven ARKit coefficients with their times.

    Arrays are stored read-only (a read-only float64 input is kept, anything else is copied).

    Attributes:
        time: (T,) seconds from the start of the take, >= 0, strictly increasing (see
            :func:`timestamp_problem`).
        values: (T, 51) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order. Finite;
            the range rule is :func:`facekit.coefficients.check_values`'s, applied by consumers.
        rate_hz: nominal frame rate [Hz] (the actual spacing may vary).
        head_pose: (T, 3) head yaw, pitch, roll [rad] (:data:`HEAD_POSE_NAMES`), or None.
        eye_pose: (T, 6) left and right eye yaw, pitch, roll [rad] (:data:`EYE_POSE_NAMES`),
            or None.

    Raises:
        CoefficientFileError: shapes, non-finite entries, a head or eye angle beyond
            :data:`MAX_POSE_ANGLE_RAD`, a rate outside :data:`RATE_RANGE_HZ` or times breaking
            the timestamp rule.
    """

    time: FloatArray
    values: FloatArray
    rate_hz: float
    head_pose: FloatArray | None = None
    eye_pose: FloatArray | None = None

    def __post_init__(self) -> None:
        time = _frozen(self.time)
        values = _frozen(self.values)
        if time.ndim != 1 or len(time) == 0:
            raise CoefficientFileError(f"time must be (T,) with T >= 1, got shape {time.shape}")
        if values.shape != (len(time), NUM_BLENDSHAPES):
            raise CoefficientFileError(
                f"values must be (T, {NUM_BLENDSHAPES}) = ({len(time)}, {NUM_BLENDSHAPES}), "
                f"got {values.shape}"
            )
        problem = timestamp_problem(time)
        if problem is not None:
            frame, message = problem
            raise CoefficientFileError(f"frame {frame}: {message}")
        finite = np.isfinite(values).all(axis=1)
        if not np.all(finite):
            frame = int(np.argmax(~finite))
            raise CoefficientFileError(f"values has NaN or infinite entries (frame {frame})")
        frames = len(time)
        object.__setattr__(self, "time", time)
        object.__setattr__(self, "values", values)
        object.__setattr__(
            self, "head_pose", _optional_block(self.head_pose, frames, HEAD_POSE_NAMES, "head_pose")
        )
        object.__setattr__(
            self, "eye_pose", _optional_block(self.eye_pose, frames, EYE_POSE_NAMES, "eye_pose")
        )
        object.__setattr__(self, "rate_hz", check_rate(self.rate_hz, "rate_hz"))

    @classmethod
    def from_rate(
        cls,
        values: FloatArray,
        rate_hz: float,
        *,
        start_s: float = 0.0,
        head_pose: FloatArray | None = None,
        eye_pose: FloatArray | None = None,
    ) -> CoefficientSequence:
        """A sequence sampled evenly: frame ``k`` at ``start_s + k / rate_hz`` seconds.

        Args:
            values: (T, 51) coefficients.
            rate_hz: frame rate [Hz].
            start_s: time of the first frame [s], >= 0.
            head_pose: optional (T, 3) yaw, pitch, roll [rad].
            eye_pose: optional (T, 6) eye yaw, pitch, roll [rad], left eye first.
        """
        rate = check_rate(rate_hz, "rate_hz")
        count = len(np.asarray(values))
        return cls(start_s + np.arange(count) / rate, values, rate, head_pose, eye_pose)

    @property
    def num_frames(self) -> int:
        """Number of frames T."""
        return len(self.time)

    @property
    def duration_s(self) -> float:
        """Time from the first frame to the last [s]."""
        return float(self.time[-1] - self.time[0])

    @property
    def names(self) -> tuple[str, ...]:
        """Column names of :attr:`values` (:data:`facekit.arkit.BLENDSHAPE_NAMES`)."""
        return BLENDSHAPE_NAMES

    def channel(self, name: str) -> FloatArray:
        """(T,) one blendshape's coefficients (any accepted spelling of its name)."""
        canonical = canonical_name(name)
        if canonical not in _INDEX:
            raise CoefficientFileError(
                f"{name!r} is not driven by facekit; valid: {', '.join(BLENDSHAPE_NAMES)}"
            )
        return self.values[:, _INDEX[canonical]]

    def with_values(self, values: FloatArray) -> CoefficientSequence:
        """The same times and poses with other (T, 51) coefficients (e.g. smoothed, clipped)."""
        return CoefficientSequence(self.time, values, self.rate_hz, self.head_pose, self.eye_pose)


def nominal_rate(time: FloatArray) -> float:
    """Nominal frame rate [Hz] of timestamps: 1 / median step, rounded to 1e-6 Hz.

    A single frame gets the default control rate.
    """
    if len(time) < 2:
        return CONTROL_RATE_HZ
    return round(1.0 / float(np.median(np.diff(time))), 6)


__all__ = [
    "EYE_POSE_NAMES",
    "HEAD_POSE_NAMES",
    "MAX_DURATION_S",
    "MAX_GAP_STEPS",
    "RATE_RANGE_HZ",
    "CoefficientSequence",
    "check_rate",
    "nominal_rate",
    "timestamp_problem",
]
