"""Low-pass smoothing of coefficient streams: the paper's 5th-order 7 Hz Butterworth.

Zero-phase (forward-backward, :func:`smooth_offline`) for whole sequences; causal with carried
state (:class:`CausalSmoother`) for streaming. Away from the edges the two agree up to the
causal filter's group delay. Both may overshoot [0, 1] a little (the band
:func:`facekit.coefficients.check_values` clips).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import RuntimeLayerError

#: The paper's inference filter.
DEFAULT_CUTOFF_HZ = 7.0
DEFAULT_ORDER = 5


def butterworth_sos(
    rate_hz: float, cutoff_hz: float = DEFAULT_CUTOFF_HZ, order: int = DEFAULT_ORDER
) -> NDArray[np.float64]:
    """Second-order sections of a digital Butterworth low-pass.

    Args:
        rate_hz: sample rate of the stream [Hz].
        cutoff_hz: -3 dB frequency [Hz], below the Nyquist frequency ``rate_hz / 2``.
        order: filter order, >= 1.
    """
    if not (np.isfinite(rate_hz) and rate_hz > 0):
        raise RuntimeLayerError(f"sample rate must be a positive number of Hz, got {rate_hz}")
    if not (0 < cutoff_hz < rate_hz / 2):
        raise RuntimeLayerError(
            f"cutoff {cutoff_hz} Hz must lie in (0, {rate_hz / 2}) Hz, the Nyquist band at {rate_hz} Hz"
        )
    if int(order) != order or order < 1:
        raise RuntimeLayerError(f"filter order must be a positive integer, got {order}")
    from ..filters import butterworth_lowpass_sos  # numpy: no scipy.signal start-up

    return butterworth_lowpass_sos(int(order), cutoff_hz, rate_hz)


def smooth_offline(
    values: NDArray[np.float64],
    rate_hz: float,
    cutoff_hz: float = DEFAULT_CUTOFF_HZ,
    order: int = DEFAULT_ORDER,
) -> NDArray[np.float64]:
    """Zero-phase low-pass of a whole sequence.

    Args:
        values: (T, C) samples over time.
        rate_hz: sample rate [Hz].

    Returns:
        (T, C) smoothed samples. Sequences too short for edge padding are filtered with as much
        padding as they allow.
    """
    data = np.asarray(values, dtype=np.float64)
    if data.ndim != 2:
        raise RuntimeLayerError(f"values must be (T, C), got shape {data.shape}")
    if len(data) < 2:
        return data.copy()
    sos = butterworth_sos(rate_hz, cutoff_hz, order)
    pad = min(3 * (2 * len(sos) + 1), len(data) - 1)
    from ..filters import sosfiltfilt

    return sosfiltfilt(sos, data, padlen=pad)


@dataclass
class CausalSmoother:
    """Streaming low-pass with carried state, one frame or one chunk at a time.

    The first frame initialises the state to steady state at that frame, so a stream that
    starts away from zero does not ring.

    Attributes:
        channels: C, the number of channels per frame.
        rate_hz: sample rate [Hz].
    """

    channels: int
    rate_hz: float
    cutoff_hz: float = DEFAULT_CUTOFF_HZ
    order: int = DEFAULT_ORDER
    _sos: NDArray[np.float64] = field(init=False, repr=False)
    _state: NDArray[np.float64] | None = field(init=False, default=None, repr=False)

    def __post_init__(self) -> None:
        if self.channels < 1:
            raise RuntimeLayerError(f"channels must be >= 1, got {self.channels}")
        self._sos = butterworth_sos(self.rate_hz, self.cutoff_hz, self.order)

    def reset(self) -> None:
        """Forget the carried state; the next frame re-initialises it."""
        self._state = None

    def process(self, chunk: NDArray[np.float64]) -> NDArray[np.float64]:
        """Filter a chunk (n, C) of consecutive frames; returns (n, C)."""
        data = np.asarray(chunk, dtype=np.float64)
        if data.ndim != 2 or data.shape[1] != self.channels:
            raise RuntimeLayerError(f"chunk must be (n, {self.channels}), got shape {data.shape}")
        if len(data) == 0:
            return data.copy()
        from ..filters import sosfilt, sosfilt_zi

        if self._state is None:
            zi = sosfilt_zi(self._sos)  # (sections, 2)
            self._state = zi[:, :, None] * data[0][None, None, :]
        out, self._state = sosfilt(self._sos, data, self._state)
        return out

    def step(self, frame: NDArray[np.float64]) -> NDArray[np.float64]:
        """Filter one frame (C,); returns (C,)."""
        return self.process(np.asarray(frame, dtype=np.float64)[None, :])[0]
