"""Acoustic articulation features: live-normalised log-mel band energies at 25 Hz.

The mel front-end's four 10 ms sub-frames of 40 log-mel bands (:mod:`.frontends.mel`) per
25 Hz frame are normalised the way a listener adapts to a voice and a room, causally, so that
a stream and a whole file give the same features:

* a *peak level* follows the loudest recent frame (instant attack, falling
  :data:`PEAK_FALL_DB_PER_S`); a frame within :data:`ACTIVE_RANGE_DB` of it is *active*;
* a running per-band *mean* of the active frames (cumulative at first, then exponential over
  :data:`MEAN_TIME_S`) is subtracted from every frame (live cepstral-mean normalisation in the
  log-mel domain: the speaker's and the channel's spectral colour cancel);
* one more feature per frame says how far below the peak the frame is (in units of
  :data:`ACTIVE_RANGE_DB`, clipped at -2): pauses and closures are quiet *relative to the voice*,
  whatever the recording level.

Nothing here depends on the language, the voice or the recording level.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import SpeechError

#: Mel bands per 10 ms sub-frame.
NUM_BANDS = 40

#: 10 ms sub-frames per 25 Hz frame.
SUBFRAMES = 4

#: Feature size: the normalised sub-frame bands, then the relative level of each sub-frame.
FEATURE_DIM = SUBFRAMES * (NUM_BANDS + 1)

#: How fast the peak level falls after the loudest recent frame [dB/s].
PEAK_FALL_DB_PER_S = 3.0

#: Frames within this range below the peak level count as voice [dB].
ACTIVE_RANGE_DB = 30.0

#: Time constant of the running band mean once it has seen this long of voice [s].
MEAN_TIME_S = 3.0

_FRAME_S = 0.04
_DB = 10.0 / np.log(10.0)  # natural-log power -> dB


@dataclass
class LiveNormaliser:
    """Causal normalisation of (T, 160) stacked log-mel frames; state carries across chunks.

    Attributes:
        peak: the peak level [natural-log power], None before the first frame.
        mean: (40,) running band mean of active frames, None before the first active frame.
        active_frames: active frames seen so far.
    """

    peak: float | None = None
    mean: NDArray[np.float64] | None = None
    active_frames: int = 0
    _fall: float = field(default=PEAK_FALL_DB_PER_S * _FRAME_S / _DB, repr=False)

    def __call__(self, log_mel: NDArray[np.floating]) -> NDArray[np.float32]:
        """(T, 164) features of (T, 160) log-mel frames (4 sub-frames x 40 bands).

        Raises:
            SpeechError: frames of another shape.
        """
        data = np.asarray(log_mel, np.float64)
        if data.ndim != 2 or data.shape[1] != SUBFRAMES * NUM_BANDS:
            raise SpeechError(
                f"log-mel frames must be (T, {SUBFRAMES * NUM_BANDS}), got {data.shape}"
            )
        sub = data.reshape(len(data), SUBFRAMES, NUM_BANDS)
        # Sub-frame level: log of the summed band power.
        top = sub.max(axis=2, keepdims=True)
        level = (top + np.log(np.exp(sub - top).sum(axis=2, keepdims=True)))[..., 0]  # (T, 4)
        frame_level = level.max(axis=1)
        frame_mean = sub.mean(axis=1)  # (T, 40)
        active_range = ACTIVE_RANGE_DB / _DB
        peaks = np.empty(len(data))
        means = np.empty((len(data), NUM_BANDS))
        peak, mean, count = self.peak, self.mean, self.active_frames
        slowest = _FRAME_S / MEAN_TIME_S
        for t in range(len(data)):
            value = frame_level[t]
            peak = value if peak is None else max(value, peak - self._fall)
            if value > peak - active_range:
                count += 1
                if mean is None:
                    mean = frame_mean[t].copy()
                else:
                    mean += max(1.0 / count, slowest) * (frame_mean[t] - mean)
            peaks[t] = peak
            means[t] = frame_mean[t] if mean is None else mean
        self.peak, self.mean, self.active_frames = peak, mean, count
        bands = sub - means[:, None, :]
        relative = np.clip((level - peaks[:, None]) / active_range, -2.0, 0.0)
        out = np.concatenate([bands, relative[..., None]], axis=2)
        return np.asarray(out.reshape(len(data), FEATURE_DIM), np.float32)


def articulation_features(log_mel: NDArray[np.floating]) -> NDArray[np.float32]:
    """(T, :data:`FEATURE_DIM`) features of a whole recording's (T, 160) log-mel frames."""
    return LiveNormaliser()(log_mel)
