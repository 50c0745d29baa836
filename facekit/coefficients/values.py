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
        if not self.clipped:
            return None
        return (
            f"{source}: clipped {self.clipped} value(s) outside [0, 1]; the worst, "
            f"{self.worst_channel} = {self.worst:.4g} at frame {self.worst_frame}"
        )


def _refusal(table: FloatArray, bad: NDArray[np.bool_], rule: str, source: str) -> SafetyError:
    frame, channel = (int(i) for i in np.argwhere(bad)[0])
    return SafetyError(
        f"{source}: {BLENDSHAPE_NAMES[channel]} = {float(table[frame, channel])!r} at frame "
        f"{frame} ({int(bad.sum())} value(s) in all) {rule}"
    )


def check_values(
    values: FloatArray,
    *,
    clip: bool = False,
    strict: bool = False,
    source: str = "coefficients",
) -> ValueCheck:
    """Apply the coefficient value rule (see the module docstring).

    Args:
        values: (T, 51) or (51,) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        clip: clip every finite value to [0, 1], also beyond the overshoot band (``--clip``).
        strict: refuse any value outside [0, 1] (``--strict``); excludes ``clip``.
        source: what the values came from (a file name), for messages.

    Returns:
        The clipped values (same shape) and what was clipped.

    Raises:
        SafetyError: a NaN or infinite value; a value beyond the band without ``clip``; with
            ``strict``, any value outside [0, 1]. The message names the frame and channel.
        RuntimeLayerError: a wrong shape, or both ``clip`` and ``strict``.
    """
    if clip and strict:
        raise RuntimeLayerError("choose clip or strict, not both")
    array = np.asarray(values, dtype=np.float64)
    if array.ndim not in (1, 2) or array.shape[-1] != NUM_BLENDSHAPES:
        raise RuntimeLayerError(
            f"{source} must be (51,) or (T, 51) in BLENDSHAPE_NAMES order, got shape {array.shape}"
        )
    table = array.reshape(-1, NUM_BLENDSHAPES)
    finite = np.isfinite(table)
    if not np.all(finite):
        raise _refusal(
            table, ~finite, "is not finite; coefficients must be numbers in [0, 1]", source
        )
    low, high = COEFFICIENT_OVERSHOOT_BAND
    if strict:
        outside = (table < -COEFFICIENT_ROUNDING) | (table > 1.0 + COEFFICIENT_ROUNDING)
        if np.any(outside):
            raise _refusal(table, outside, "is outside [0, 1] (strict)", source)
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
        frame,
        BLENDSHAPE_NAMES[channel],
    )


__all__ = ["ValueCheck", "check_values"]
