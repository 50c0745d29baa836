"""Acoustic articulation features: live-normalised log-mel band energies at 25 Hz.

The mel front-end's four 10 ms sub-frames of 40 log-mel bands (:mod:`.frontends.mel`, with a
log floor of :data:`LOG_FLOOR`, far below any recording's noise) per 25 Hz frame are
normalised the way a listener adapts to a voice and a room, causally, so that a stream and a
whole file give the same features. Per 10 ms sub-frame:

* sub-frames below :data:`SILENCE_LEVEL` (digital silence, the padding before the first and
  after the last sample) adapt nothing and read as the quietest;
* a *peak level* follows the loudest recent sub-frame (instant attack, falling
  :data:`PEAK_FALL_DB_PER_S`); a sub-frame within :data:`ACTIVE_RANGE_DB` of it is *active*;
* a running per-band *mean* of the active sub-frames (cumulative at first, then exponential
  over :data:`MEAN_TIME_S`) is subtracted (live cepstral-mean normalisation in the log-mel
  domain: the speaker's, the microphone's and the room's colour and the recording level
  cancel: a recording 40 dB quieter gives the same features to 1e-3);
* one more feature says how far below the peak the sub-frame is (in units of
  :data:`ACTIVE_RANGE_DB`, clipped at -2): pauses and closures are quiet *relative to the voice*.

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

#: Floor added to the mel band power before the log: far below any recorded noise floor
#: (white noise at -100 dBFS gives about 1e-11 per band), so the recording level cancels.
LOG_FLOOR = 1e-12

#: Sub-frame level [natural-log power] below which audio is digital silence (or padding): 20 dB
#: above a sub-frame whose every band sits at the log floor.
SILENCE_LEVEL = float(np.log(NUM_BANDS * LOG_FLOOR * 100.0))

_FRAME_S = 0.04
_DB = 10.0 / np.log(10.0)  # natural-log power -> dB


def subframe_levels(
    log_mel: NDArray[np.floating], what: str = "T"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Split stacked log-mel frames into sub-frames and give each sub-frame's level.

    Args:
        log_mel: (T, 160) frames: 4 sub-frames x 40 bands of natural-log power.
        what: the name of the frame count in the error message.

    Returns:
        (T, 4, 40) the sub-frames' bands, and (T, 4) each sub-frame's level: the log of its
        summed band power.

    Raises:
        SpeechError: frames of another shape.
    """
    data = np.asarray(log_mel, np.float64)
    if data.ndim != 2 or data.shape[1] != SUBFRAMES * NUM_BANDS:
        raise SpeechError(
            f"log-mel frames must be ({what}, {SUBFRAMES * NUM_BANDS}), got {data.shape}"
        )
    sub = data.reshape(len(data), SUBFRAMES, NUM_BANDS)
    top = sub.max(axis=2, keepdims=True)
    level = (top + np.log(np.exp(sub - top).sum(axis=2, keepdims=True)))[..., 0]
    return sub, level


@dataclass
class LiveNormaliser:
    """Causal normalisation of (T, 160) stacked log-mel frames; state carries across chunks.

    Attributes:
        peak: the peak level [natural-log power], None before the first frame.
        mean: (40,) running band mean of active sub-frames, None before the first one.
        active_frames: active 10 ms sub-frames seen so far.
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
        sub, level = subframe_levels(log_mel)  # (T, 4, 40), (T, 4)
        active_range = ACTIVE_RANGE_DB / _DB
        flat_level = level.reshape(-1)
        flat_sub = sub.reshape(-1, NUM_BANDS)
        peaks = np.empty(len(flat_level))
        means = np.empty((len(flat_level), NUM_BANDS))
        peak, mean, count = self.peak, self.mean, self.active_frames
        fall = self._fall / SUBFRAMES
        slowest = _FRAME_S / SUBFRAMES / MEAN_TIME_S
        for t in range(len(flat_level)):
            value = flat_level[t]
            if value >= SILENCE_LEVEL:  # digital silence and padding adapt nothing
                peak = value if peak is None else max(value, peak - fall)
                if value > peak - active_range:
                    count += 1
                    if mean is None:
                        mean = flat_sub[t].copy()
                    else:
                        mean += max(1.0 / count, slowest) * (flat_sub[t] - mean)
            elif peak is not None:
                peak -= fall
            peaks[t] = value if peak is None else peak
            means[t] = flat_sub[t] if mean is None else mean
        self.peak, self.mean, self.active_frames = peak, mean, count
        bands = sub - means.reshape(len(sub), SUBFRAMES, NUM_BANDS)
        relative = np.clip((level - peaks.reshape(len(sub), SUBFRAMES)) / active_range, -2.0, 0.0)
        relative[level < SILENCE_LEVEL] = -2.0
        out = np.concatenate([bands, relative[..., None]], axis=2)
        return np.asarray(out.reshape(len(sub), FEATURE_DIM), np.float32)


def articulation_features(log_mel: NDArray[np.floating]) -> NDArray[np.float32]:
    """(T, :data:`FEATURE_DIM`) features of a whole recording's (T, 160) log-mel frames."""
    return LiveNormaliser()(log_mel)


def voiced(features: NDArray[np.floating]) -> NDArray[np.bool_]:
    """(T,) frames of :class:`LiveNormaliser` features that hold voice: a sub-frame within
    :data:`ACTIVE_RANGE_DB` of the peak level (the normaliser's own rule for active audio).

    Args:
        features: (T, :data:`FEATURE_DIM`) normalised frames.

    Raises:
        SpeechError: frames of another shape.
    """
    data = np.asarray(features)
    if data.ndim != 2 or data.shape[1] != FEATURE_DIM:
        raise SpeechError(f"features must be (T, {FEATURE_DIM}), got {data.shape}")
    relative = data.reshape(len(data), SUBFRAMES, NUM_BANDS + 1)[..., NUM_BANDS]
    return np.asarray((relative > -1.0).any(axis=1))
