"""Causal streaming: audio chunks in, 25 Hz coefficient frames out, with carried state.

Frame ``k`` (time ``t_k = k / 25`` s) is emitted as soon as the audio up to ``t_k + lookahead``
has arrived. Latency budget from a sample entering to its frame leaving, default model:

* look-ahead (``lookahead_s``, default 120 ms): how much future the phone decisions see;
* chunk granularity: up to one input chunk (40 ms for ``chunk_s = 0.04``);
* compute: a few ms per frame on a CPU (incremental pocketsphinx + articulator + filter).

The causal 7 Hz Butterworth adds its own smoothing (group delay ~50 ms at low frequency) but
no waiting; it is the same filter as offline, run forward only with state carried across
chunks (:class:`facekit.runtime.smoothing.CausalSmoother`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import NUM_BLENDSHAPES
from ..errors import SpeechError
from ..runtime.smoothing import CausalSmoother
from .audio import SPEECH_RATE_HZ, Audio
from .coarticulation import CoarticulationParams, articulate
from .frontends.base import FEATURE_RATE_HZ, SAMPLES_PER_FRAME
from .frontends.phonemes import PhonemeFrontend, PhonemeSegment, segments_from_decoder

#: Default look-ahead of the streaming default model [s].
DEFAULT_LOOKAHEAD_S = 0.12

#: A streaming utterance is closed at the first pause after this long [s] (closing costs a
#: backtrace over the utterance, so utterances are kept short) ...
MIN_UTTERANCE_S = 5.0
#: ... and in any case after this long [s], bounding memory and that cost.
MAX_UTTERANCE_S = 15.0

#: Signature of the robot coupling: ``on_frame(time_s, coefficients (51,))``.
FrameCallback = Callable[[float, NDArray[np.float64]], None]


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
    _frontend: PhonemeFrontend = field(default_factory=PhonemeFrontend, repr=False)
    _decoder: Any = field(default=None, repr=False)
    _final: list[PhonemeSegment] = field(default_factory=list, repr=False)
    _utt_start: int = 0
    _samples: int = 0
    _next_frame: int = 0
    _smoother: CausalSmoother = field(
        default_factory=lambda: CausalSmoother(NUM_BLENDSHAPES, FEATURE_RATE_HZ), repr=False
    )

    def __post_init__(self) -> None:
        if not 0 <= self.lookahead_s <= 1.0:
            raise SpeechError(f"look-ahead must lie in [0, 1] s, got {self.lookahead_s}")

    def prepare(self) -> None:
        """Load the decoder now, so the first audio chunk does not pay for it."""
        if self._decoder is None:
            self._start()

    def _start(self) -> None:
        self._decoder = self._frontend._get_decoder()
        self._decoder.start_utt()
        self._utt_start = self._samples

    def _partial(self) -> list[PhonemeSegment]:
        offset = self._utt_start / SPEECH_RATE_HZ
        try:
            current = segments_from_decoder(self._decoder)
        except TypeError:  # no hypothesis yet
            current = []
        return [PhonemeSegment(s.phoneme, s.start + offset, s.end + offset) for s in current]

    def feed(self, samples: NDArray[np.float32]) -> list[tuple[float, NDArray[np.float64]]]:
        """Push 16 kHz mono samples; returns the frames that became ready, smoothed."""
        data = np.asarray(samples, np.float32)
        if data.ndim != 1:
            raise SpeechError(f"stream samples must be (n,) mono at 16 kHz, got {data.shape}")
        if self._decoder is None:
            self._start()
        pcm = (np.clip(data, -1.0, 1.0) * 32767.0).astype(np.int16)
        self._decoder.process_raw(pcm.tobytes(), False, False)
        self._samples += len(data)
        length = (self._samples - self._utt_start) / SPEECH_RATE_HZ
        if length > MIN_UTTERANCE_S and (length > MAX_UTTERANCE_S or self._in_pause(data)):
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self._start()
        return self._emit(final=False)

    def _in_pause(self, chunk: NDArray[np.float32]) -> bool:
        rms = float(np.sqrt(np.mean(chunk.astype(np.float64) ** 2))) if len(chunk) else 0.0
        return 20 * np.log10(rms + 1e-12) < -45.0

    def finish(self) -> list[tuple[float, NDArray[np.float64]]]:
        """End of stream: emit the remaining frames."""
        if self._decoder is not None:
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self._decoder = None
        return self._emit(final=True)

    def _emit(self, final: bool) -> list[tuple[float, NDArray[np.float64]]]:
        audio_s = self._samples / SPEECH_RATE_HZ
        last = (
            round(self._samples / SAMPLES_PER_FRAME)
            if final
            else int(np.floor((audio_s - self.lookahead_s) * FEATURE_RATE_HZ + 1e-9)) + 1
        )
        if last <= self._next_frame:
            return []
        segments = self._final + ([] if final or self._decoder is None else self._partial())
        horizon = self._next_frame / FEATURE_RATE_HZ - self.history_s - self.params.reach_s
        self._final = [s for s in self._final if s.end > horizon]
        history = round(self.history_s * FEATURE_RATE_HZ)
        first = max(0, self._next_frame - history)
        near = [s for s in segments if s.end > horizon]
        raw = articulate(near, last - first, self.params, start_s=first / FEATURE_RATE_HZ)
        fresh = raw[self._next_frame - first :]
        smoothed = np.clip(self._smoother.process(fresh), 0.0, 1.0)
        out = [((self._next_frame + i) / FEATURE_RATE_HZ, smoothed[i]) for i in range(len(fresh))]
        self._next_frame = last
        return out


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
    animator: StreamingDefault,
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
