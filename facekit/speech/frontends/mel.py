"""Log-mel front-end for models trained from scratch.

A 25 ms Hann-windowed STFT every 10 ms, a Slaney-style triangular mel filter bank and a
natural log; the four 10 ms sub-frames around each 25 Hz frame time are stacked, so a frame
keeps the sub-frame detail instead of dropping it (D = 4 * n_mels).
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ..audio import SPEECH_RATE_HZ, Audio
from .base import SAMPLES_PER_FRAME, Frontend, frame_count

WINDOW_SAMPLES = 400  # 25 ms
HOP_SAMPLES = 160  # 10 ms
FFT_SIZE = 512
SUBFRAMES = SAMPLES_PER_FRAME // HOP_SAMPLES  # 4
LOG_FLOOR = 1e-6

#: Audio past a frame's time that its features need [samples]: the last sub-frame of frame k
#: is centred 1.5 hops after 640 k and its window reaches half a window further (27.5 ms).
DELAY_SAMPLES = (SUBFRAMES - 1) * HOP_SAMPLES // 2 + WINDOW_SAMPLES // 2

#: :data:`DELAY_SAMPLES` in seconds [s].
DELAY_S = DELAY_SAMPLES / SPEECH_RATE_HZ


def mel_filter_bank(
    n_mels: int,
    n_fft: int = FFT_SIZE,
    rate_hz: float = SPEECH_RATE_HZ,
    fmin_hz: float = 60.0,
    fmax_hz: float = 7600.0,
) -> NDArray[np.float64]:
    """(n_mels, n_fft // 2 + 1) triangular filters, equal area, on the HTK mel scale."""

    def to_mel(f: NDArray[np.float64] | float) -> NDArray[np.float64]:
        return np.asarray(2595.0 * np.log10(1.0 + np.asarray(f) / 700.0))

    def to_hz(m: NDArray[np.float64]) -> NDArray[np.float64]:
        return 700.0 * (10.0 ** (m / 2595.0) - 1.0)

    edges = to_hz(np.linspace(to_mel(fmin_hz), to_mel(fmax_hz), n_mels + 2))
    bins = np.linspace(0, rate_hz / 2, n_fft // 2 + 1)
    lower = (bins[None, :] - edges[:-2, None]) / (edges[1:-1, None] - edges[:-2, None])
    upper = (edges[2:, None] - bins[None, :]) / (edges[2:, None] - edges[1:-1, None])
    bank = np.maximum(0.0, np.minimum(lower, upper))
    return bank * (2.0 / (edges[2:] - edges[:-2]))[:, None]


class MelFrontend(Frontend):
    """Stacked log-mel features, D = 4 * ``n_mels``.

    Args:
        n_mels: mel bands per 10 ms sub-frame.
    """

    name: ClassVar[str] = "mel"
    context_s: ClassVar[float] = 0.1

    def __init__(self, n_mels: int = 40, log_floor: float = LOG_FLOOR) -> None:
        if int(n_mels) != n_mels or not 8 <= n_mels <= 128:
            raise SpeechError(f"n_mels must be an integer in 8..128, got {n_mels}")
        if not (np.isfinite(log_floor) and 0 < log_floor <= 1e-3):
            raise SpeechError(f"log_floor must lie in (0, 1e-3], got {log_floor}")
        self.n_mels = int(n_mels)
        self.log_floor = float(log_floor)
        self._bank = mel_filter_bank(self.n_mels).astype(np.float32)
        self._window = np.hanning(WINDOW_SAMPLES).astype(np.float32)

    @property
    def dim(self) -> int:
        return SUBFRAMES * self.n_mels

    def config(self) -> dict[str, Any]:
        if self.log_floor == LOG_FLOOR:
            return {"name": self.name, "n_mels": self.n_mels}
        return {"name": self.name, "n_mels": self.n_mels, "log_floor": self.log_floor}

    def features(self, audio: Audio) -> NDArray[np.float32]:
        samples = self._check(audio)
        frames = frame_count(len(samples))
        # Sub-frame j of frame k is centred at 640 k + 160 (j - 1.5) samples.
        first_centre = -(SUBFRAMES - 1) * HOP_SAMPLES // 2
        left = WINDOW_SAMPLES // 2 - first_centre
        needed = left + first_centre + (frames * SUBFRAMES - 1) * HOP_SAMPLES + WINDOW_SAMPLES
        padded = np.zeros(max(needed, left + len(samples)), np.float32)
        padded[left : left + len(samples)] = samples
        starts = (
            np.arange(frames * SUBFRAMES) * HOP_SAMPLES + left + first_centre - WINDOW_SAMPLES // 2
        )
        windows = np.lib.stride_tricks.sliding_window_view(padded, WINDOW_SAMPLES)[starts]
        spectrum = np.abs(np.fft.rfft(windows * self._window, n=FFT_SIZE, axis=1)) ** 2
        log_mel = np.log(spectrum.astype(np.float32) @ self._bank.T + self.log_floor)
        return np.asarray(log_mel.reshape(frames, self.dim), dtype=np.float32)
