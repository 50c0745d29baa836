"""Causal streaming: audio chunks in, 25 Hz coefficient frames out, with carried state.

Frame ``k`` (time ``t_k = k / 25`` s) is emitted as soon as the audio up to ``t_k + lookahead``
has arrived. Two animators share one interface (:class:`StreamingAnimator`: ``prepare``,
``feed``, ``finish``, ``lookahead_s``) and one driver (:func:`run_stream`).

:class:`StreamingDefault`, the default model; latency budget from a sample entering to its
frame leaving:

* look-ahead (``lookahead_s``, default 120 ms): how much future the phone decisions see;
* chunk granularity: up to one input chunk (40 ms for ``chunk_s = 0.04``);
* compute: a few ms per frame on a CPU (incremental pocketsphinx + articulator + filter).

:class:`StreamingNetwork`, a trained checkpoint: the front-end runs chunk by chunk, the
network sees the same K-frame windows (``t - K/2 .. t + K/2 - 1``) as offline, and its
look-ahead is the front-end's own reach past a frame plus the network's future frames:

* ``mel``: exact; a frame's features are final 27.5 ms after its time (the last 25 ms STFT
  window of its fourth 10 ms sub-frame), so the full window costs 27.5 + 3 x 40 = 147.5 ms;
* ``phonemes``: the incremental allphone decoder (live cepstral normalisation); a frame's phone
  occupancy is read from the current best path once 20 ms + :data:`PHONE_SETTLE_S` past it
  have arrived, and re-read for every later window, so later windows see revised phones.
  Offline decoding normalises over the utterance and sees all of it, so the phones differ
  (a random-weight network's raw outputs correlate at a median r of 0.83 with offline); full
  window 40 + 120 = 160 ms;
* ``wav2vec2``: the model re-analyses the last :data:`WAV2VEC2_LEFT_S` of audio for each
  chunk and keeps the logits up to :data:`WAV2VEC2_RIGHT_S` before the newest sample (offline
  pieces see 20 s with 1 s context), so features differ near the analysis edge; full window
  40 + 120 = 160 ms. Each chunk costs one model pass over about a second of audio; whether
  the paper's 300M-parameter XLSR-53 keeps up depends on the hardware (the latency report
  shows it; untested here, its weights are not available offline).

A smaller look-ahead budget (``max_lookahead_s``) drops network future frames; the missing
future is zero-padded exactly as past the end of a file, so output then differs from offline
by design (every frame still independent of how the audio was chunked).

The causal 7 Hz Butterworth adds its own smoothing (group delay ~50 ms at low frequency) but
no waiting; it is the same filter as offline, run forward only with state carried across
chunks (:class:`facekit.coefficients.smoothing.CausalSmoother`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from ..arkit import NUM_BLENDSHAPES
from ..coefficients.smoothing import CausalSmoother
from ..errors import SpeechError
from .audio import SPEECH_RATE_HZ, Audio
from .coarticulation import CoarticulationParams, articulate
from .frontends.base import FEATURE_RATE_HZ, SAMPLES_PER_FRAME, Frontend, frame_count
from .frontends.phonemes import (
    PhonemeFrontend,
    PhonemeSegment,
    gate_silence,
    occupancy,
    segments_from_decoder,
)

if TYPE_CHECKING:  # torch is imported only when a checkpoint streams
    from .inference import NetworkAnimator

#: Default look-ahead of the streaming default model [s].
DEFAULT_LOOKAHEAD_S = 0.12

#: A streaming utterance is closed at the first pause after this long [s] (closing costs a
#: backtrace over the utterance, so utterances are kept short) ...
MIN_UTTERANCE_S = 5.0
#: ... and in any case after this long [s], bounding memory and that cost.
MAX_UTTERANCE_S = 15.0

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


def _check_chunk(samples: NDArray[np.float32]) -> NDArray[np.float32]:
    data = np.asarray(samples, np.float32)
    if data.ndim != 1:
        raise SpeechError(f"stream samples must be (n,) mono at 16 kHz, got {data.shape}")
    if not np.all(np.isfinite(data)):
        raise SpeechError("stream samples hold NaN or infinite values")
    return data


def _in_pause(chunk: NDArray[np.float32]) -> bool:
    rms = float(np.sqrt(np.mean(chunk.astype(np.float64) ** 2))) if len(chunk) else 0.0
    return bool(20 * np.log10(rms + 1e-12) < -45.0)


@dataclass
class IncrementalPhones:
    """Pocketsphinx allphone decoding, fed chunk by chunk.

    Utterances are closed at a pause after :data:`MIN_UTTERANCE_S` (at the latest after
    :data:`MAX_UTTERANCE_S`); their phones become final, the open utterance's are the
    decoder's current (partial) best path.

    Attributes:
        frontend: the recogniser settings.
    """

    frontend: PhonemeFrontend = field(default_factory=PhonemeFrontend)
    _decoder: Any = field(default=None, repr=False)
    _final: list[PhonemeSegment] = field(default_factory=list, repr=False)
    _utt_start: int = 0
    samples: int = 0

    def start(self) -> None:
        """Open an utterance (loads the decoder the first time)."""
        self._decoder = self.frontend._get_decoder()
        self._decoder.start_utt()
        self._utt_start = self.samples

    def _partial(self) -> list[PhonemeSegment]:
        offset = self._utt_start / SPEECH_RATE_HZ
        try:
            current = segments_from_decoder(self._decoder)
        except TypeError:  # no hypothesis yet
            current = []
        return [PhonemeSegment(s.phoneme, s.start + offset, s.end + offset) for s in current]

    def feed(self, data: NDArray[np.float32]) -> None:
        """Decode 16 kHz mono samples."""
        if self._decoder is None:
            self.start()
        pcm = (np.clip(data, -1.0, 1.0) * 32767.0).astype(np.int16)
        self._decoder.process_raw(pcm.tobytes(), False, False)
        self.samples += len(data)
        length = (self.samples - self._utt_start) / SPEECH_RATE_HZ
        if length > MIN_UTTERANCE_S and (length > MAX_UTTERANCE_S or _in_pause(data)):
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self.start()

    def finish(self) -> None:
        """Close the open utterance; every phone is final."""
        if self._decoder is not None:
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self._decoder = None

    @property
    def open(self) -> bool:
        """An utterance is being decoded."""
        return self._decoder is not None

    def segments(self) -> list[PhonemeSegment]:
        """Final phones, then the open utterance's current best path."""
        return self._final + (self._partial() if self._decoder is not None else [])

    def forget(self, before_s: float) -> None:
        """Drop final phones that end before ``before_s``."""
        self._final = [s for s in self._final if s.end > before_s]


@dataclass
class StreamingDefault:
    """The default model (phones + coarticulation), incremental.

    Attributes:
        lookahead_s: audio after a frame's time that must arrive before it is emitted [s].
        params: articulator timing.
        history_s: past articulated with each frame, so slow tracks (brows) stay continuous [s].
    """

    lookahead_s: float = DEFAULT_LOOKAHEAD_S
    params: CoarticulationParams = field(default_factory=CoarticulationParams)
    history_s: float = 0.6
    _phones: IncrementalPhones = field(default_factory=IncrementalPhones, repr=False)
    _next_frame: int = 0
    _smoother: CausalSmoother = field(
        default_factory=lambda: CausalSmoother(NUM_BLENDSHAPES, FEATURE_RATE_HZ), repr=False
    )

    def __post_init__(self) -> None:
        if not 0 <= self.lookahead_s <= 1.0:
            raise SpeechError(f"look-ahead must lie in [0, 1] s, got {self.lookahead_s}")

    def prepare(self) -> None:
        """Load the decoder now, so the first audio chunk does not pay for it."""
        if not self._phones.open:
            self._phones.start()

    def feed(self, samples: NDArray[np.float32]) -> Frames:
        """Push 16 kHz mono samples; returns the frames that became ready, smoothed."""
        self._phones.feed(_check_chunk(samples))
        return self._emit(final=False)

    def finish(self) -> Frames:
        """End of stream: emit the remaining frames."""
        self._phones.finish()
        return self._emit(final=True)

    def _emit(self, final: bool) -> Frames:
        samples = self._phones.samples
        audio_s = samples / SPEECH_RATE_HZ
        last = (
            round(samples / SAMPLES_PER_FRAME)
            if final
            else int(np.floor((audio_s - self.lookahead_s) * FEATURE_RATE_HZ + 1e-9)) + 1
        )
        if last <= self._next_frame:
            return []
        horizon = self._next_frame / FEATURE_RATE_HZ - self.history_s - self.params.reach_s
        self._phones.forget(horizon)
        history = round(self.history_s * FEATURE_RATE_HZ)
        first = max(0, self._next_frame - history)
        near = [s for s in self._phones.segments() if s.end > horizon]
        raw = articulate(near, last - first, self.params, start_s=first / FEATURE_RATE_HZ)
        fresh = raw[self._next_frame - first :]
        smoothed = np.clip(self._smoother.process(fresh), 0.0, 1.0)
        out = [((self._next_frame + i) / FEATURE_RATE_HZ, smoothed[i]) for i in range(len(fresh))]
        self._next_frame = last
        return out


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
        ready = int(np.floor((total / SPEECH_RATE_HZ - self.delay_s) * FEATURE_RATE_HZ + 1e-9))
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
    from .frontends.mel import HOP_SAMPLES, SUBFRAMES, WINDOW_SAMPLES, MelFrontend
    from .frontends.wav2vec2 import Wav2Vec2Frontend

    if isinstance(frontend, MelFrontend):
        # The last sub-frame of frame k is centred 1.5 hops after 640 k; its window reaches
        # half a window further. One frame of left context covers the first sub-frame's.
        reach = (SUBFRAMES - 1) * HOP_SAMPLES // 2 + WINDOW_SAMPLES // 2
        return WindowedFeatures(frontend, 1, reach)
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


class StreamingNetwork:
    """A trained checkpoint, causal: chunked front-end, K-frame windows, causal filter.

    Frame ``k`` is computed from features ``k - K/2 .. k + F`` (F future frames, ``K/2 - 1`` by
    default: exactly the offline window) as soon as frame ``k + F``'s features are known;
    windows reaching before the start or past the end of the stream are zero-padded as
    offline, and so are features beyond ``k + F`` when a smaller look-ahead is asked for.

    Args:
        animator: the loaded checkpoint and its front-end (:func:`~facekit.speech.inference.load_animator`).
        max_lookahead_s: look-ahead budget [s]; None: the whole window's. It must cover the
            front-end's own delay (:attr:`FeatureStream.delay_s`).
        smooth: apply the causal 7 Hz Butterworth (off: the network's raw output).
        torch_threads: intra-op threads torch is set to (process-wide) by :meth:`prepare`;
            None leaves torch's setting. A streamed frame is a batch of one window, which one
            thread runs in ~0.4 ms while a thread pool on a loaded 2-core CPU spins for
            ~100 ms (measured), so the default is 1.

    Raises:
        SpeechError: a front-end that does not stream, or a budget below its delay.
    """

    def __init__(
        self,
        animator: NetworkAnimator,
        max_lookahead_s: float | None = None,
        smooth: bool = True,
        torch_threads: int | None = 1,
    ) -> None:
        if torch_threads is not None and torch_threads < 1:
            raise SpeechError(f"torch_threads must be >= 1 or None, got {torch_threads}")
        self.torch_threads = torch_threads
        self.animator = animator
        self.features = feature_stream(animator.frontend)
        config = animator.checkpoint.network.config
        self.window = config.window
        full = config.window // 2 - 1
        if max_lookahead_s is None:
            self.future_frames = full
        else:
            if not 0 <= max_lookahead_s <= 1.0:
                raise SpeechError(f"look-ahead must lie in [0, 1] s, got {max_lookahead_s}")
            spare = max_lookahead_s - self.features.delay_s
            if spare < -1e-9:
                raise SpeechError(
                    f"a look-ahead of {max_lookahead_s * 1000:.0f} ms is below the "
                    f"{animator.frontend.name} front-end's own "
                    f"{self.features.delay_s * 1000:.1f} ms; give at least that"
                )
            self.future_frames = min(full, int(np.floor(spare * FEATURE_RATE_HZ + 1e-9)))
        self.smooth = smooth
        self._columns = animator.checkpoint.output_columns()
        self._smoother = CausalSmoother(NUM_BLENDSHAPES, FEATURE_RATE_HZ)
        self._next_frame = 0
        self._prepared = False

    @property
    def lookahead_s(self) -> float:
        """Audio after a frame's time that must arrive before it is emitted [s]."""
        return self.features.delay_s + self.future_frames / FEATURE_RATE_HZ

    @property
    def exact(self) -> bool:
        """The network sees the offline window (no future frame dropped)."""
        return self.future_frames == self.window // 2 - 1

    def prepare(self) -> None:
        """Load the decoder and run the network once, so the first chunk pays for neither."""
        if self._prepared:
            return
        if self.torch_threads is not None:
            import torch

            torch.set_num_threads(self.torch_threads)
        if isinstance(self.features, PhoneFeatures):
            self.features.phones.start()
        dim = self.animator.checkpoint.network.config.feature_dim
        self._run(np.zeros((self.window, dim), np.float32), 0, 1)
        self._prepared = True

    def feed(self, samples: NDArray[np.float32]) -> Frames:
        """Push 16 kHz mono samples; returns the frames that became ready."""
        self.features.push(_check_chunk(samples))
        available = self.features.available()
        return self._emit(available - self.future_frames, available)

    def finish(self) -> Frames:
        """End of stream: the remaining frames (the window past the end is zero-padded)."""
        total = self.features.end()
        return self._emit(total, total)

    def _emit(self, stop: int, available: int) -> Frames:
        first = self._next_frame
        if stop <= first:
            return []
        half = self.window // 2
        lo = max(0, first - half)
        hi = min(available, stop + half - 1)
        features = self.features.read(lo, hi)
        raw = self._run(features, first - lo, stop - first, hi - lo)
        self._next_frame = stop
        self.features.forget(stop - half)
        values = np.clip(self._smoother.process(raw), 0.0, 1.0) if self.smooth else raw
        return [((first + i) / FEATURE_RATE_HZ, values[i]) for i in range(len(values))]

    def _run(
        self, features: NDArray[np.float32], offset: int, count: int, known: int | None = None
    ) -> NDArray[np.float64]:
        """(count, 51) raw outputs of frames ``offset ..`` of a feature block.

        Frame ``j`` of the block sees block rows ``j - K/2 .. min(j + F, known - 1)``; the
        rest of its window (before the block's first frame ``0`` only where that is the
        stream's start, past ``j + F`` or past ``known``) is zero.
        """
        import torch

        ckpt = self.animator.checkpoint
        network = ckpt.network
        half = self.window // 2
        known = len(features) if known is None else known
        normalised = ckpt.normalise(torch.from_numpy(np.ascontiguousarray(features[:known])))
        padded = torch.zeros((known + 2 * half, normalised.shape[1]), dtype=normalised.dtype)
        padded[half : half + known] = normalised
        # Row offset + j of the block is padded row offset + j + half; its window starts K/2
        # rows earlier. When the block starts after the stream's start, offset == K/2 and the
        # window's past is real features.
        windows = padded.unfold(0, self.window, 1)[offset : offset + count].transpose(1, 2)
        windows = windows.clone()
        if self.future_frames < half - 1:
            windows[:, half + self.future_frames + 1 :] = 0.0
        style = network.style_vector(self.animator.style, count, windows)
        with torch.inference_mode():
            out = network(windows, style).numpy()
        full = np.zeros((count, NUM_BLENDSHAPES))
        full[:, self._columns] = out
        return full


@dataclass
class FrameTiming:
    """When one streamed frame came out.

    Attributes:
        time_s: the frame's time in the audio [s].
        latency_s: wall time from its audio sample arriving to the frame leaving [s].
    """

    time_s: float
    latency_s: float


def paced_blocks(
    samples: NDArray[np.float32], chunk_s: float = 0.04, realtime: bool = True
) -> Iterator[tuple[float, NDArray[np.float32]]]:
    """A recording cut into chunks, released at the pace a microphone would deliver them.

    Yields:
        (wall-clock time the chunk's last sample "arrived" [s, perf_counter], chunk).
    """
    step = max(1, round(chunk_s * SPEECH_RATE_HZ))
    start = time.perf_counter()
    for first in range(0, len(samples), step):
        chunk = samples[first : first + step]
        arrival = start + (first + len(chunk)) / SPEECH_RATE_HZ
        if realtime:
            delay = arrival - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
        yield arrival, chunk


def microphone_blocks(
    chunk_s: float = 0.04, device: str | int | None = None
) -> Iterator[tuple[float, NDArray[np.float32]]]:
    """Live 16 kHz mono microphone chunks via sounddevice (``pip install sounddevice``)."""
    try:
        import sounddevice
    except (ImportError, OSError) as error:
        raise SpeechError(
            "microphone input needs the sounddevice package and PortAudio "
            "(pip install 'facekit[audio]'); or stream a file with --input FILE"
        ) from error
    import queue

    chunks: queue.Queue[tuple[float, NDArray[np.float32]]] = queue.Queue()

    def callback(data: Any, frames: int, when: Any, status: Any) -> None:
        chunks.put((time.perf_counter(), np.asarray(data[:, 0], np.float32).copy()))

    try:
        stream = sounddevice.InputStream(
            samplerate=SPEECH_RATE_HZ, channels=1, dtype="float32", device=device,
            blocksize=round(chunk_s * SPEECH_RATE_HZ), callback=callback,
        )  # fmt: skip
    except Exception as error:  # PortAudio reports missing devices with its own types
        raise SpeechError(f"cannot open the microphone ({error})") from error
    with stream:
        while True:
            yield chunks.get()


def run_stream(
    animator: StreamingAnimator,
    blocks: Iterable[tuple[float, NDArray[np.float32]]],
    on_frame: FrameCallback | None = None,
) -> tuple[list[tuple[float, NDArray[np.float64]]], list[FrameTiming]]:
    """Drive a streaming animator from timed chunks, handing each frame to ``on_frame``.

    Returns:
        All frames (time, coefficients) and the per-frame timing.
    """
    frames: list[tuple[float, NDArray[np.float64]]] = []
    timings: list[FrameTiming] = []
    audio_start: float | None = None
    animator.prepare()
    for arrival, chunk in blocks:
        if audio_start is None:
            audio_start = arrival - len(chunk) / SPEECH_RATE_HZ
        for t, coef in animator.feed(chunk):
            now = time.perf_counter()
            timings.append(FrameTiming(t, now - (audio_start + t)))
            frames.append((t, coef))
            if on_frame is not None:
                on_frame(t, coef)
    for t, coef in animator.finish():
        frames.append((t, coef))
        if on_frame is not None:
            on_frame(t, coef)
    return frames, timings


def stream_file_frames(
    audio: Audio, lookahead_s: float = DEFAULT_LOOKAHEAD_S, realtime: bool = True
) -> tuple[list[tuple[float, NDArray[np.float64]]], list[FrameTiming]]:
    """Convenience: stream a loaded recording through the default model."""
    return run_stream(
        StreamingDefault(lookahead_s=lookahead_s), paced_blocks(audio.samples, realtime=realtime)
    )


def load_streaming_animator(
    model: str = "default",
    style: str | int | None = None,
    lookahead_s: float | None = None,
    wav2vec2_model: str | None = None,
) -> StreamingDefault | StreamingNetwork:
    """The streaming form of ``--model``: the default model or a checkpoint.

    Args:
        model: ``"default"`` or a checkpoint path written by ``facekit train``.
        style: style index or name (checkpoints only).
        lookahead_s: look-ahead budget [s]; None: :data:`DEFAULT_LOOKAHEAD_S` for the default
            model, the whole network window for a checkpoint.
        wav2vec2_model: override of a wav2vec2 checkpoint's hub id / local folder.

    Raises:
        SpeechError: bad model or style, a front-end that does not stream, a budget too small.
    """
    from .default_model import DEFAULT_MODEL_NAME
    from .inference import NetworkAnimator, load_animator

    if model == DEFAULT_MODEL_NAME:
        if style not in (None, 0, "0"):
            raise SpeechError(
                "the default model has one speaking style (0); --style applies to checkpoints"
            )
        return StreamingDefault(DEFAULT_LOOKAHEAD_S if lookahead_s is None else lookahead_s)
    animator = load_animator(model, style, wav2vec2_model=wav2vec2_model)
    assert isinstance(animator, NetworkAnimator)
    return StreamingNetwork(animator, lookahead_s)


class FrameSlot:
    """Hands streamed frames from the speech thread to a real-time consumer.

    ``on_frame(time_s, coefficients)`` is the producer side (a :data:`FrameCallback`);
    :meth:`next_frame` is the consumer side in the shape
    :meth:`facekit.runtime.playback.Player.play_stream` polls: never blocks, returns the
    newest frame not yet taken or None, and raises StopIteration once the stream has ended
    and its last frame was taken.
    """

    def __init__(self) -> None:
        import threading

        self._lock = threading.Lock()
        self._latest: NDArray[np.float64] | None = None
        self._ended = False
        self.delivered = 0
        self.dropped = 0

    def on_frame(self, time_s: float, coefficients: NDArray[np.float64]) -> None:
        with self._lock:
            if self._latest is not None:
                self.dropped += 1  # the consumer missed it; only the newest pose matters
            self._latest = np.array(coefficients, dtype=np.float64)

    def end(self) -> None:
        """The producer has no more frames."""
        with self._lock:
            self._ended = True

    def next_frame(self) -> NDArray[np.float64] | None:
        with self._lock:
            frame, self._latest = self._latest, None
            if frame is None and self._ended:
                raise StopIteration
            if frame is not None:
                self.delivered += 1
            return frame
