"""Front-ends run chunk by chunk: which frames' features are known, and what they are."""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ...tolerances import WHOLE_NUMBER_SLACK
from ..audio import SPEECH_RATE_HZ, Audio
from ..frontends.base import FEATURE_RATE_HZ, SAMPLES_PER_FRAME, Frontend, frame_count
from ..frontends.phonemes import (
    PhonemeFrontend,
    PhonemeSegment,
    gate_silence,
    occupancy,
)
from .incremental import IncrementalPhones

#: Streamed ``phonemes`` features: audio past a frame's 40 ms window before its phones are
#: read from the decoder's partial best path [s] (the newest phone of a partial path is the
#: least settled one).
PHONE_SETTLE_S = 0.02

#: Streamed ``wav2vec2`` features: audio re-analysed for each chunk [s] ...
WAV2VEC2_LEFT_S = 1.0
#: ... and how much of its newest end is left out until more audio arrives [s].
WAV2VEC2_RIGHT_S = 0.04

#: Front-ends that stream.
STREAMING_FRONTENDS: tuple[str, ...] = ("mel", "phonemes", "wav2vec2")


class FeatureStream(Protocol):
    """A front-end run chunk by chunk: which frames' features are known, and what they are."""

    @property
    def delay_s(self) -> float:
        """Audio past a frame's time needed before its features can be read [s]."""
        ...

    def push(self, samples: NDArray[np.float32]) -> None:
        """Append 16 kHz mono samples."""

    def available(self) -> int:
        """Frames ``0 .. n - 1`` whose features can be read now."""
        ...

    def end(self) -> int:
        """End of stream; returns the total frame count (:func:`frame_count` of the audio)."""
        ...

    def read(self, first: int, stop: int) -> NDArray[np.float32]:
        """(stop - first, D) features of frames ``first .. stop - 1`` (all available)."""
        ...

    def forget(self, before: int) -> None:
        """Frames before ``before`` will not be read again."""


class WindowedFeatures:
    """Any front-end on a rolling buffer: each push re-analyses the newest audio.

    Frame ``k`` is final once the audio up to ``k * 640 + right_samples`` has arrived; it is
    computed from the buffer starting ``left_frames`` frames before it (the front-end's
    left context), and never recomputed.

    Args:
        frontend: the front-end.
        left_frames: frames of audio before the first new frame that each analysis includes.
        right_samples: audio past a frame's time its features need [16 kHz samples].
    """

    def __init__(self, frontend: Frontend, left_frames: int, right_samples: int) -> None:
        self.frontend = frontend
        self.left_frames = int(left_frames)
        self.right_samples = int(right_samples)
        self._audio = np.zeros(0, np.float32)
        self._audio_start = 0  # sample index of _audio[0], a multiple of SAMPLES_PER_FRAME
        self._total = 0
        self._features = np.zeros((0, frontend.dim), np.float32)
        self._features_start = 0  # frame index of _features[0]
        self._ended = False

    @property
    def delay_s(self) -> float:
        return self.right_samples / SPEECH_RATE_HZ

    def available(self) -> int:
        return self._features_start + len(self._features)

    def push(self, samples: NDArray[np.float32]) -> None:
        self._audio = np.concatenate([self._audio, samples])
        self._total += len(samples)
        ready = (self._total - self.right_samples) // SAMPLES_PER_FRAME + 1
        self._analyse(min(ready, frame_count(self._total)))

    def end(self) -> int:
        if self._total == 0:
            raise SpeechError("the stream held no audio")
        frames = frame_count(self._total)
        self._analyse(frames)
        self._ended = True
        return frames

    def _analyse(self, stop: int) -> None:
        first = self.available()
        if stop <= first:
            return
        start = max(0, first - self.left_frames)
        offset = start * SAMPLES_PER_FRAME - self._audio_start
        features = self.frontend.features(Audio(self._audio[offset:], SPEECH_RATE_HZ))
        if len(features) < stop - start:  # a recording shorter than one frame
            features = np.concatenate(
                [features, np.repeat(features[-1:], stop - start - len(features), axis=0)]
            )
        self._features = np.concatenate([self._features, features[first - start : stop - start]])
        drop = (stop - self.left_frames) * SAMPLES_PER_FRAME - self._audio_start
        if drop > 0:
            self._audio = self._audio[drop:]
            self._audio_start += drop

    def read(self, first: int, stop: int) -> NDArray[np.float32]:
        return self._features[first - self._features_start : stop - self._features_start]

    def forget(self, before: int) -> None:
        drop = before - self._features_start
        if drop > 0:
            self._features = self._features[drop:]
            self._features_start += drop


class PhoneFeatures:
    """The ``phonemes`` front-end, incremental: phone occupancy from the live best path.

    Frame ``k`` can be read once the audio up to ``t_k + 20 ms + settle_s`` has arrived;
    every read uses the decoder's current best path, so a frame read again later sees the
    revised phones. Phones over audio below the front-end's silence floor count as silence,
    as offline.

    Args:
        frontend: the checkpoint's phoneme front-end (its beam, weight and frame step).
        settle_s: audio past a frame's window before its phones are read [s].
    """

    def __init__(self, frontend: PhonemeFrontend, settle_s: float = PHONE_SETTLE_S) -> None:
        self.phones = IncrementalPhones(frontend)
        self.settle_s = float(settle_s)
        self._audio = np.zeros(0, np.float32)
        self._audio_start = 0
        self._ended = False
        self._segments: list[PhonemeSegment] | None = None  # best path since the last push

    @property
    def delay_s(self) -> float:
        return 0.5 / FEATURE_RATE_HZ + self.settle_s

    def push(self, samples: NDArray[np.float32]) -> None:
        self.phones.feed(samples)
        self._audio = np.concatenate([self._audio, samples])
        self._segments = None

    def _current(self) -> list[PhonemeSegment]:
        # Each best path is a backtrace over the open utterance: one per push is enough.
        if self._segments is None:
            self._segments = self.phones.segments()
        return list(self._segments)

    def available(self) -> int:
        total = self.phones.samples
        if self._ended:
            return frame_count(total)
        ready = int(
            np.floor((total / SPEECH_RATE_HZ - self.delay_s) * FEATURE_RATE_HZ + WHOLE_NUMBER_SLACK)
        )
        return max(0, min(ready + 1, frame_count(total) if total else 0))

    def end(self) -> int:
        if self.phones.samples == 0:
            raise SpeechError("the stream held no audio")
        self.phones.finish()
        self._ended = True
        self._segments = None
        return frame_count(self.phones.samples)

    def read(self, first: int, stop: int) -> NDArray[np.float32]:
        t0 = first / FEATURE_RATE_HZ
        lo, hi = t0 - 0.5 / FEATURE_RATE_HZ, (stop - 0.5) / FEATURE_RATE_HZ
        segments = self._current()
        now = self.phones.samples / SPEECH_RATE_HZ
        if not self._ended and segments and segments[-1].end < now:
            # The partial best path lags the audio by tens of ms; until the decoder commits
            # to what follows, the phone being spoken is taken to continue (not silence).
            last = segments[-1]
            segments[-1] = PhonemeSegment(last.phoneme, last.start, now)
        near = [s for s in segments if s.end > lo and s.start < hi]
        # Gate against the buffered audio only: shift it and the phones to the buffer's start.
        origin = self._audio_start / SPEECH_RATE_HZ
        shifted = [
            PhonemeSegment(s.phoneme, max(0.0, s.start - origin), s.end - origin)
            for s in near
            if s.end > origin
        ]
        gated = gate_silence(shifted, self._audio)
        frames = [PhonemeSegment(s.phoneme, s.start + origin - t0, s.end + origin - t0)
                  for s in gated]  # fmt: skip
        return occupancy(frames, stop - first)

    def forget(self, before: int) -> None:
        before_s = before / FEATURE_RATE_HZ - 0.5 / FEATURE_RATE_HZ
        self.phones.forget(before_s)
        # Keep the audio of every phone still readable (a long pause is one segment).
        segments = self._current()
        keep_s = min([before_s, *(s.start for s in segments if s.end > before_s)])
        drop = int(max(0.0, keep_s) * SPEECH_RATE_HZ) - self._audio_start
        if drop > 0:
            self._audio = self._audio[drop:]
            self._audio_start += drop


def feature_stream(frontend: Frontend) -> FeatureStream:
    """The streaming form of a front-end.

    Raises:
        SpeechError: a front-end that does not stream (see :data:`STREAMING_FRONTENDS`).
    """
    from ..frontends.mel import DELAY_SAMPLES, MelFrontend
    from ..frontends.wav2vec2 import Wav2Vec2Frontend

    if isinstance(frontend, MelFrontend):
        # One frame of left context covers the first sub-frame's window.
        return WindowedFeatures(frontend, 1, DELAY_SAMPLES)
    if isinstance(frontend, PhonemeFrontend):
        return PhoneFeatures(frontend)
    if isinstance(frontend, Wav2Vec2Frontend):
        return WindowedFeatures(
            frontend,
            round(WAV2VEC2_LEFT_S * FEATURE_RATE_HZ),
            round(WAV2VEC2_RIGHT_S * SPEECH_RATE_HZ),
        )
    raise SpeechError(
        f"the {frontend.name} front-end does not stream; streaming front-ends: "
        + ", ".join(STREAMING_FRONTENDS)
    )
