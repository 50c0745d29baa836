"""The one rule for coefficient values, applied to every input before IK.

ARKit coefficients are weights in [0, 1], but real producers overshoot a little: a low-pass
filter rings past a step (the paper model's causal Butterworth reaches about -0.03 and 1.34).
So, for every command (simulate, play, view, render, animate) and every library entry point:

* NaN or infinite values are always refused;
* values outside [0, 1] but inside :data:`facekit.tolerances.COEFFICIENT_OVERSHOOT_BAND` are
  clipped to [0, 1], reported by one summary line (how many, the worst one);
* values beyond the band are refused, naming the frame and the channel, unless ``clip``
  (``--clip``) clips them too;
* ``strict`` (``--strict``) refuses any value outside [0, 1] (beyond float rounding,
  :data:`facekit.tolerances.COEFFICIENT_ROUNDING`).

A live stream follows the same rule frame by frame (:class:`facekit.runtime.safety.SafetyGuard`
checks each frame with :func:`check_values`; :class:`ClipTally` gives its one summary line
when the stream ends).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import RuntimeLayerError, SafetyError
from ..tolerances import COEFFICIENT_OVERSHOOT_BAND, COEFFICIENT_ROUNDING

FloatArray = NDArray[np.float64]


class ValueCheck(NamedTuple):
    """Coefficients that passed :func:`check_values`, and what was clipped.

    Attributes:
        values: (T, 51) or (51,) the coefficients clipped to [0, 1].
        clipped: how many values were outside [0, 1] (beyond rounding) and were clipped.
        worst: the value furthest outside [0, 1] (0.0 when none was clipped).
        worst_frame: its frame (-1 when none was clipped).
        worst_channel: its blendshape name ("" when none was clipped).
    """

    values: FloatArray
    clipped: int
    worst: float
    worst_frame: int
    worst_channel: str

    def summary(self, source: str = "coefficients") -> str | None:
        """The one line to print about what was clipped, or None when nothing was."""
        return _summary_line(source, self.clipped, self.worst, self.worst_frame, self.worst_channel)


def as_coefficients(coefficients: FloatArray, what: str = "coefficients") -> FloatArray:
    """Coefficients as a float64 array whose last axis has the 51 driven ARKit channels.

    Raises:
        RuntimeLayerError: not numbers, the last axis is not 51 wide, or the array is not
            1-D or 2-D.
    """
    try:
        values = np.asarray(coefficients, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise RuntimeLayerError(f"{what} must be numbers: {error}") from None
    if values.ndim not in (1, 2) or values.shape[-1] != NUM_BLENDSHAPES:
        raise RuntimeLayerError(
            f"{what} must be ({NUM_BLENDSHAPES},) or (T, {NUM_BLENDSHAPES}) in "
            f"facekit.arkit.BLENDSHAPE_NAMES order, got shape {values.shape}"
        )
    return values


def _summary_line(source: str, clipped: int, worst: float, frame: int, channel: str) -> str | None:
    if not clipped:
        return None
    return (
        f"{source}: clipped {clipped} value(s) outside [0, 1]; the worst, "
        f"{channel} = {worst:.4g} at frame {frame}"
    )


class ClipTally:
    """What the checks of a stream clipped, frame after frame, for ONE summary at its end.

    A live stream is checked frame by frame (:func:`check_values` with ``first_frame`` = the
    frame's index); :meth:`add` each result and print :meth:`summary` once when the stream
    ends, as an offline input prints its :meth:`ValueCheck.summary` once.
    """

    def __init__(self) -> None:
        self.clipped = 0
        self._worst: tuple[float, float, int, str] = (0.0, 0.0, -1, "")

    def add(self, check: ValueCheck) -> None:
        """Count one check's clipped values; keep the worst so far."""
        if not check.clipped:
            return
        self.clipped += check.clipped
        excess = max(-check.worst, check.worst - 1.0)
        if excess > self._worst[0]:
            self._worst = (excess, check.worst, check.worst_frame, check.worst_channel)

    def summary(self, source: str = "stream") -> str | None:
        """The one line about everything clipped so far, or None when nothing was."""
        _, worst, frame, channel = self._worst
        return _summary_line(source, self.clipped, worst, frame, channel)


def _refusal(
    table: FloatArray, bad: NDArray[np.bool_], rule: str, source: str, first_frame: int
) -> SafetyError:
    frame, channel = (int(i) for i in np.argwhere(bad)[0])
    return SafetyError(
        f"{source}: {BLENDSHAPE_NAMES[channel]} = {float(table[frame, channel])!r} at frame "
        f"{first_frame + frame} ({int(bad.sum())} value(s) in all) {rule}"
    )


def check_values(
    values: FloatArray,
    *,
    clip: bool = False,
    strict: bool = False,
    source: str = "coefficients",
    first_frame: int = 0,
) -> ValueCheck:
    """Apply the coefficient value rule (see the module docstring).

    Args:
        values: (T, 51) or (51,) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        clip: clip every finite value to [0, 1], also beyond the overshoot band (``--clip``).
        strict: refuse any value outside [0, 1] (``--strict``); excludes ``clip``.
        source: what the values came from (a file name), for messages.
        first_frame: the index of the first row in its sequence, for messages and
            ``worst_frame`` (a stream checked frame by frame passes each frame's index).

    Returns:
        The clipped values (same shape) and what was clipped.

    Raises:
        SafetyError: a NaN or infinite value; a value beyond the band without ``clip``; with
            ``strict``, any value outside [0, 1]. The message names the frame and channel.
        RuntimeLayerError: a wrong shape, or both ``clip`` and ``strict``.
    """
    if clip and strict:
        raise RuntimeLayerError("choose clip or strict, not both")
    array = as_coefficients(values, source)
    table = array.reshape(-1, NUM_BLENDSHAPES)
    finite = np.isfinite(table)
    if not np.all(finite):
        raise _refusal(
            table,
            ~finite,
            "is not finite; coefficients must be numbers in [0, 1]",
            source,
            first_frame,
        )
    low, high = COEFFICIENT_OVERSHOOT_BAND
    if strict:
        outside = (table < -COEFFICIENT_ROUNDING) | (table > 1.0 + COEFFICIENT_ROUNDING)
        if np.any(outside):
            raise _refusal(table, outside, "is outside [0, 1] (strict)", source, first_frame)
    elif not clip:
        beyond = (table < low) | (table > high)
        if np.any(beyond):
            raise _refusal(
                table,
                beyond,
                f"is outside [{low:g}, {high:g}], more than filter overshoot beyond the ARKit "
                "range [0, 1]; is the file on another scale? (--clip / clip=True clips it "
                "anyway)",
                source,
                first_frame,
            )
    excess = np.maximum(-table, table - 1.0)
    clipped = excess > COEFFICIENT_ROUNDING
    count = int(np.count_nonzero(clipped))
    if count == 0:
        return ValueCheck(np.clip(array, 0.0, 1.0), 0, 0.0, -1, "")
    flat = int(np.argmax(excess))
    frame, channel = divmod(flat, NUM_BLENDSHAPES)
    return ValueCheck(
        np.clip(array, 0.0, 1.0),
        count,
        float(table[frame, channel]),
        first_frame + frame,
        BLENDSHAPE_NAMES[channel],
    )


__all__ = ["ClipTally", "ValueCheck", "as_coefficients", "check_values"]
