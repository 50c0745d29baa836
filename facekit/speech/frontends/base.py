"""The speech front-end interface: 16 kHz mono audio -> features (T, D) at 25 Hz.

Frame ``k`` of every front-end describes the audio around ``t_k = k / 25`` s, the time of row
``k`` of a coefficient file; a recording of ``N`` samples has ``round(N / 640)`` frames. Each
front-end resamples its own native frame rate to 25 Hz by time (interpolation of posteriors or
integration over the frame), never by dropping frames.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterable, Iterator
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ..audio import SPEECH_RATE_HZ, Audio

#: Output frame rate of every front-end [Hz].
FEATURE_RATE_HZ = 25.0

#: 16 kHz samples per 25 Hz frame.
SAMPLES_PER_FRAME = int(SPEECH_RATE_HZ / FEATURE_RATE_HZ)


def frame_count(num_samples: int) -> int:
    """Number of 25 Hz frames for ``num_samples`` 16 kHz samples (at least 1)."""
    return max(1, round(num_samples / SAMPLES_PER_FRAME))


def frame_times(num_frames: int) -> NDArray[np.float64]:
    """(T,) seconds, the time of each frame: ``k / 25``."""
    return np.arange(num_frames) / FEATURE_RATE_HZ


class Frontend(ABC):
    """Audio -> (T, D) float32 features at :data:`FEATURE_RATE_HZ`.

    Attributes:
        name: the front-end's registry name (``wav2vec2``, ``phonemes``, ``mel``).
        context_s: audio either side of a chunk that chunked extraction feeds the front-end so
            that chunk borders do not show [s].
    """

    name: ClassVar[str]
    context_s: ClassVar[float] = 1.0

    @property
    @abstractmethod
    def dim(self) -> int:
        """D, the feature size."""

    @abstractmethod
    def config(self) -> dict[str, Any]:
        """JSON-serialisable settings that rebuild this front-end (stored in checkpoints)."""

    @abstractmethod
    def features(self, audio: Audio) -> NDArray[np.float32]:
        """(T, D) float32 features of a 16 kHz mono recording, T = :func:`frame_count`."""

    def _check(self, audio: Audio) -> NDArray[np.float32]:
        if audio.rate_hz != SPEECH_RATE_HZ:
            raise SpeechError(
                f"{self.name} front-end needs {SPEECH_RATE_HZ} Hz audio, got {audio.rate_hz} Hz; "
                "load it with facekit.speech.audio.load_audio or as_audio"
            )
        if len(audio.samples) == 0:
            raise SpeechError("audio holds no samples")
        return audio.samples


def features_chunked(
    frontend: Frontend, blocks: Iterable[NDArray[np.float32]], chunk_s: float = 30.0
) -> Iterator[NDArray[np.float32]]:
    """Features of a long recording, chunk by chunk, with bounded memory.

    Each chunk of ``chunk_s`` is analysed together with ``frontend.context_s`` of audio either
    side and only its own frames are kept, so the concatenated output matches whole-file
    extraction up to the front-end's own context.

    Args:
        frontend: any front-end.
        blocks: consecutive 16 kHz mono sample blocks (e.g. from ``iter_audio_blocks``).
        chunk_s: chunk length [s].

    Yields:
        (n, D) feature blocks; concatenated they have :func:`frame_count` (total samples) rows.
    """
    chunk = max(1, round(chunk_s * FEATURE_RATE_HZ))
    context = max(0, round(frontend.context_s * FEATURE_RATE_HZ))
    buffer = np.zeros(0, np.float32)
    buffer_start = 0  # sample index of buffer[0], always a multiple of SAMPLES_PER_FRAME
    next_frame = 0
    total = 0
    for block in blocks:
        block = np.asarray(block, np.float32)
        total += len(block)
        buffer = np.concatenate([buffer, block])
        while buffer_start + len(buffer) >= (next_frame + chunk + context) * SAMPLES_PER_FRAME:
            first = max(0, next_frame - context)
            stop = (next_frame + chunk + context) * SAMPLES_PER_FRAME
            segment = buffer[first * SAMPLES_PER_FRAME - buffer_start : stop - buffer_start]
            feats = frontend.features(Audio(segment, SPEECH_RATE_HZ))
            yield feats[next_frame - first : next_frame - first + chunk]
            next_frame += chunk
            drop = (next_frame - context) * SAMPLES_PER_FRAME - buffer_start
            if drop > 0:
                buffer = buffer[drop:]
                buffer_start += drop
    if total == 0:
        raise SpeechError("audio holds no samples")
    frames = frame_count(total)
    if next_frame < frames:
        first = max(0, next_frame - context)
        segment = buffer[first * SAMPLES_PER_FRAME - buffer_start :]
        feats = frontend.features(Audio(segment, SPEECH_RATE_HZ))
        yield feats[next_frame - first : frames - first]


def interpolate_frames(
    values: NDArray[np.floating], times_s: NDArray[np.floating], num_frames: int
) -> NDArray[np.float32]:
    """Linear interpolation of frame values (N, D) known at ``times_s`` (N,) onto 25 Hz frames.

    Values beyond the first/last known time are held.
    """
    data = np.asarray(values, dtype=np.float64)
    target = frame_times(num_frames)
    if len(data) == 0:
        raise SpeechError("front-end produced no frames for this audio")
    if len(data) == 1:
        return np.repeat(data.astype(np.float32), num_frames, axis=0)
    idx = np.clip(np.searchsorted(times_s, target) - 1, 0, len(data) - 2)
    t0, t1 = times_s[idx], times_s[idx + 1]
    w = np.clip((target - t0) / (t1 - t0), 0.0, 1.0)[:, None]
    return np.asarray((1 - w) * data[idx] + w * data[idx + 1], dtype=np.float32)
