"""The streaming animator interface: what the driver feeds and what comes out."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ...tolerances import LOG_AMPLITUDE_FLOOR

#: Signature of the robot coupling: ``on_frame(time_s, coefficients (51,))``.
FrameCallback = Callable[[float, NDArray[np.float64]], None]

#: Frames as the animators return them: (time [s], coefficients (51,)).
Frames = list[tuple[float, NDArray[np.float64]]]


class StreamingAnimator(Protocol):
    """What :func:`run_stream` drives."""

    @property
    def lookahead_s(self) -> float:
        """Audio after a frame's time that must arrive before it is emitted [s]."""
        ...

    def prepare(self) -> None:
        """Load models now, so the first chunk does not pay for it."""

    def feed(self, samples: NDArray[np.float32]) -> Frames:
        """Push 16 kHz mono samples; returns the frames that became ready."""
        ...

    def finish(self) -> Frames:
        """End of stream: the remaining frames."""
        ...


def check_lookahead_budget(lookahead_s: float) -> float:
    """A streaming look-ahead budget, checked: the one rule for every model.

    A budget is a ceiling on the audio a frame may wait for after its time; each model then
    asks for what it needs within it (the default model refuses a budget below its own
    look-ahead; a checkpoint drops future frames to fit it, and uses its whole window under a
    larger budget).

    Args:
        lookahead_s: the budget [s].

    Returns:
        ``lookahead_s`` as a float.

    Raises:
        SpeechError: a budget that is not a finite number > 0.
    """
    import math

    try:
        budget = float(lookahead_s)
    except (TypeError, ValueError):
        raise SpeechError(
            f"the look-ahead budget must be a finite number of ms > 0, got {lookahead_s!r}"
        ) from None
    if not (math.isfinite(budget) and budget > 0):
        raise SpeechError(
            f"the look-ahead budget must be a finite number of ms > 0, got {budget * 1000:g}"
        )
    return budget


def check_chunk(samples: NDArray[np.float32]) -> NDArray[np.float32]:
    data = np.asarray(samples, np.float32)
    if data.ndim != 1:
        raise SpeechError(f"stream samples must be (n,) mono at 16 kHz, got {data.shape}")
    if not np.all(np.isfinite(data)):
        raise SpeechError("stream samples hold NaN or infinite values")
    return data


def in_pause(chunk: NDArray[np.float32]) -> bool:
    rms = float(np.sqrt(np.mean(chunk.astype(np.float64) ** 2))) if len(chunk) else 0.0
    return bool(20 * np.log10(rms + LOG_AMPLITUDE_FLOOR) < -45.0)
