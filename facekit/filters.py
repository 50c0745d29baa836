"""Digital Butterworth low-pass filters in numpy: design, causal and zero-phase filtering.

The same filters as ``scipy.signal.butter(order, cutoff, fs=rate, output="sos")`` with
``sosfilt``, ``sosfilt_zi`` and ``sosfiltfilt`` (odd padding), to rounding (tests compare to
1e-12), without importing ``scipy.signal``: that import costs about 0.7 s on an idle core
(it pulls in ``scipy.stats``), most of the start-up of a short ``facekit animate``.

Design: the analog Butterworth prototype's poles, scaled to the pre-warped cutoff, mapped by
the bilinear transform; the order's zeros all sit at z = -1. Conjugate pole pairs become
second-order sections (poles nearest the unit circle last, as scipy orders them), an odd
order's real pole a first-order one, each with unit gain at DC. Filtering runs the sections in
transposed direct form II along axis 0, vectorised over the other axes and unrolled over blocks
of samples as one state-space system, carrying state between calls.

:class:`RunningStats` is the running mean and variance that speech and behaviour both
standardise their streams by (plain averages at first, then exponential).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .errors import FilterError
from .tolerances import COMPLEX_PART_SLACK


def butterworth_lowpass_sos(order: int, cutoff_hz: float, rate_hz: float) -> NDArray[np.float64]:
    """(ceil(order / 2), 6) second-order sections ``[b0, b1, b2, 1, a1, a2]``.

    Args:
        order: filter order, a positive integer.
        cutoff_hz: -3 dB frequency [Hz], inside (0, rate_hz / 2).
        rate_hz: sample rate [Hz], positive.

    Raises:
        FilterError: any of these out of range.
    """
    if not (np.isfinite(rate_hz) and rate_hz > 0):
        raise FilterError(f"sample rate must be a positive number of Hz, got {rate_hz}")
    if not (np.isfinite(cutoff_hz) and 0 < cutoff_hz < rate_hz / 2):
        raise FilterError(
            f"cutoff {cutoff_hz} Hz must lie in (0, {rate_hz / 2}) Hz, the Nyquist band at "
            f"{rate_hz} Hz"
        )
    if isinstance(order, bool) or int(order) != order or order < 1:
        raise FilterError(f"filter order must be a positive integer, got {order}")
    n = int(order)
    # Pre-warped analog cutoff for the bilinear transform at fs = 2 (scipy's normalisation).
    warped = 4.0 * np.tan(np.pi * cutoff_hz / rate_hz)
    analog = -np.exp(1j * np.pi * np.arange(-n + 1, n, 2) / (2 * n)) * warped
    poles = (4.0 + analog) / (4.0 - analog)
    pairs = sorted((p for p in poles if p.imag > COMPLEX_PART_SLACK), key=lambda p: abs(p))
    real = [p.real for p in poles if abs(p.imag) <= COMPLEX_PART_SLACK]
    sections = []
    for p in real:  # first-order: (1 + z^-1) / (1 - p z^-1), DC gain 1
        gain = (1.0 - p) / 2.0
        sections.append([gain, gain, 0.0, 1.0, -p, 0.0])
    for p in pairs:  # (1 + z^-1)^2 / (1 - 2 Re(p) z^-1 + |p|^2 z^-2), DC gain 1
        a1, a2 = -2.0 * p.real, abs(p) ** 2
        gain = (1.0 + a1 + a2) / 4.0
        sections.append([gain, 2.0 * gain, gain, 1.0, a1, a2])
    return np.asarray(sections, dtype=np.float64)


def _check_sos(sos: NDArray[np.floating]) -> NDArray[np.float64]:
    data = np.asarray(sos, dtype=np.float64)
    if data.ndim != 2 or data.shape[1] != 6 or len(data) == 0:
        raise FilterError(f"sos must be (sections, 6), got shape {data.shape}")
    if not np.allclose(data[:, 3], 1.0):
        raise FilterError("every section's a0 must be 1")
    return data


def sosfilt_zi(sos: NDArray[np.floating]) -> NDArray[np.float64]:
    """(sections, 2) state for which a constant input of 1 gives its steady-state output."""
    data = _check_sos(sos)
    out = np.empty((len(data), 2))
    scale = 1.0
    for s, (b0, b1, b2, _, a1, a2) in enumerate(data):
        gain = (b0 + b1 + b2) / (1.0 + a1 + a2)
        z2 = b2 - a2 * gain
        out[s] = scale * np.array([b1 - a1 * gain + z2, z2])
        scale *= gain
    return out


#: Samples per block of :func:`sosfilt`'s block state-space recursion.
BLOCK = 64


def _step(
    coefficients: NDArray[np.float64], state: NDArray[np.float64], value: float
) -> tuple[NDArray[np.float64], float]:
    """One sample through the cascade (transposed direct form II); state is (2S,)."""
    out = state.copy()
    for s, (b0, b1, b2, _, a1, a2) in enumerate(coefficients):
        y = b0 * value + state[2 * s]
        out[2 * s] = b1 * value - a1 * y + state[2 * s + 1]
        out[2 * s + 1] = b2 * value - a2 * y
        value = y
    return out, value


def _block_matrices(
    sos: NDArray[np.float64], length: int
) -> tuple[
    NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], list[NDArray[np.float64]]
]:
    """The cascade as a state-space system (A, B, C, D), unrolled over ``length`` samples.

    Returns:
        ``observe`` (L, n): output of each sample from the initial state; ``toeplitz`` (L, L):
        output from the inputs (the impulse response); ``control`` (n, L): final state from
        the inputs, ``A^(L-1-j) B``; ``powers``: A^0 .. A^L.
    """
    n = 2 * len(sos)
    a = np.empty((n, n))
    c = np.empty(n)
    for j in range(n):
        a[:, j], c[j] = _step(sos, np.eye(n)[j], 0.0)
    b, d = _step(sos, np.zeros(n), 1.0)
    powers = [np.eye(n)]
    for _ in range(length):
        powers.append(a @ powers[-1])
    observe = np.stack([c @ powers[k] for k in range(length)])
    impulse = np.concatenate([[d], [c @ powers[k] @ b for k in range(length - 1)]])
    rows = np.arange(length)
    lags = rows[:, None] - rows[None, :]
    toeplitz = np.where(lags >= 0, impulse[np.clip(lags, 0, None)], 0.0)
    control = np.stack([powers[length - 1 - j] @ b for j in range(length)], axis=1)
    return observe, toeplitz, control, powers


def sosfilt(
    sos: NDArray[np.floating], x: NDArray[np.floating], zi: NDArray[np.floating] | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Causal filtering along axis 0.

    The cascade runs as one linear state-space system over blocks of :data:`BLOCK` samples
    (a matrix product per block instead of a Python step per sample), which is the same
    recursion to rounding.

    Args:
        sos: (S, 6) sections.
        x: (T, ...) samples.
        zi: (S, 2, ...) initial state (zeros if None).

    Returns:
        (T, ...) output and the (S, 2, ...) final state.
    """
    data = _check_sos(sos)
    signal = np.asarray(x, dtype=np.float64)
    if signal.ndim == 0:
        raise FilterError("x must have a time axis (axis 0)")
    shape = (len(data), 2, *signal.shape[1:])
    state = np.zeros(shape) if zi is None else np.array(zi, dtype=np.float64)
    if state.shape != shape:
        raise FilterError(f"zi must have shape {shape}, got {state.shape}")
    flat = signal.reshape(len(signal), -1)
    current = state.reshape(2 * len(data), -1)
    out = np.empty_like(flat)
    length = min(BLOCK, max(1, len(flat)))
    observe, toeplitz, control, powers = _block_matrices(data, length)
    for first in range(0, len(flat), length):
        u = flat[first : first + length]
        m = len(u)
        out[first : first + m] = observe[:m] @ current + toeplitz[:m, :m] @ u
        current = powers[m] @ current + control[:, length - m :] @ u
    return out.reshape(signal.shape), current.reshape(shape)


def default_padlen(sos: NDArray[np.floating]) -> int:
    """scipy's default ``padlen`` of ``sosfiltfilt``: 3 x the taps, less trivial sections."""
    data = _check_sos(sos)
    taps = 2 * len(data) + 1 - min(int((data[:, 2] == 0).sum()), int((data[:, 5] == 0).sum()))
    return 3 * taps


def sosfiltfilt(
    sos: NDArray[np.floating], x: NDArray[np.floating], padlen: int | None = None
) -> NDArray[np.float64]:
    """Zero-phase (forward-backward) filtering along axis 0 with odd-extension padding.

    Args:
        sos: (S, 6) sections.
        x: (T, ...) samples.
        padlen: samples of odd extension at each end (default :func:`default_padlen`);
            must be < T.

    Raises:
        FilterError: ``padlen`` >= T.
    """
    data = _check_sos(sos)
    signal = np.asarray(x, dtype=np.float64)
    pad = default_padlen(data) if padlen is None else int(padlen)
    if signal.ndim == 0 or not 0 <= pad < len(signal):
        raise FilterError(
            f"padlen must lie in [0, {max(len(np.atleast_1d(signal)) - 1, 0)}] for "
            f"{len(np.atleast_1d(signal))} samples, got {pad}"
        )
    if pad > 0:
        head = 2 * signal[0] - signal[pad:0:-1]
        tail = 2 * signal[-1] - signal[-2 : -(pad + 2) : -1]
        extended = np.concatenate([head, signal, tail])
    else:
        extended = signal
    zi = sosfilt_zi(data).reshape(len(data), 2, *([1] * (signal.ndim - 1)))
    forward, _ = sosfilt(data, extended, zi * extended[0])
    backward, _ = sosfilt(data, forward[::-1], zi * forward[-1])
    out = backward[::-1]
    return np.ascontiguousarray(out[pad : len(out) - pad] if pad > 0 else out)


def halfband_taps(half: int, beta: float) -> NDArray[np.float64]:
    """The taps of a half-band low-pass (cut-off at a quarter of the sample rate) at odd offsets.

    A half-band filter's taps at even offsets are 0 except the centre one (1/2), so
    decimating by 2 needs only the ``half + 1`` taps at offsets ``-half, -half + 2, ..., half``
    (a Kaiser-windowed sinc, scaled to sum to 1/2: unit gain at 0 Hz).

    Args:
        half: M, odd: the filter spans ``2 M + 1`` samples.
        beta: Kaiser window parameter (stop-band attenuation).

    Returns:
        (M + 1,) taps, symmetric.

    Raises:
        FilterError: ``half`` not an odd number >= 1.
    """
    if half < 1 or half % 2 == 0:
        raise FilterError(f"a half-band filter needs an odd half-length >= 1, got {half}")
    offsets = np.arange(-half, half + 1, 2, dtype=np.float64)
    window = np.kaiser(2 * half + 1, beta)[::2]
    taps = np.sinc(offsets / 2.0) * window
    return np.asarray(0.5 * taps / taps.sum(), dtype=np.float64)


class RunningStats:
    """Running mean and variance of a stream of values, one value at a time.

    Plain (cumulative) averages until ``frames`` values have been seen, then exponentially
    weighted with a time constant of ``frames`` values, so that the statistics are usable
    from the first values on and follow a drifting stream later. A value costs O(1).

    Attributes:
        alpha: weight of a new value once the window is full, ``1 / max(frames, 1)``.
        count: values pushed so far.
        mean: running mean (0 before any value).
        var: running variance (0 before two values).
    """

    def __init__(self, frames: float) -> None:
        """
        Args:
            frames: time constant, in values (e.g. frames of a 25 Hz stream); below 1
                counts as 1 (each value replaces the last).

        Raises:
            FilterError: ``frames`` not a positive finite number.
        """
        if not (math.isfinite(frames) and frames > 0):
            raise FilterError(
                f"running statistics need a positive finite time constant in values, got {frames}"
            )
        self.alpha = 1.0 / max(frames, 1.0)
        self.count = 0
        self.mean = 0.0
        self.var = 0.0

    def push(self, value: float) -> None:
        """Take one more value."""
        self.count += 1
        if self.count == 1:
            self.mean, self.var = value, 0.0
            return
        alpha = max(self.alpha, 1.0 / self.count)  # plain averages until the window fills
        delta = value - self.mean
        self.mean += alpha * delta
        self.var = (1.0 - alpha) * (self.var + alpha * delta * delta)

    @property
    def std(self) -> float:
        """The running standard deviation."""
        return math.sqrt(max(self.var, 0.0))

    def spread(self, floor: float) -> float:
        """The standard deviation, at least ``floor``."""
        return max(self.std, floor)

    def z(self, value: float) -> float:
        """``value`` standardised by the running mean and deviation; 0 while the deviation is 0
        (no value or one value yet, or a constant stream)."""
        std = self.std
        if std <= 0.0:
            return 0.0
        return (value - self.mean) / std
