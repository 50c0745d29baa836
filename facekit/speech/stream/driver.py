"""The one streaming driver: timed audio chunks in, frames (and their latency) out."""

from __future__ import annotations

import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..audio import SPEECH_RATE_HZ
from .protocol import FrameCallback, StreamingAnimator


@dataclass
class FrameTiming:
    """When one streamed frame came out.

    Attributes:
        time_s: the frame's time in the audio [s].
        latency_s: wall time from its audio sample arriving to the frame leaving [s].
    """

    time_s: float
    latency_s: float


def iter_stream(
    animator: StreamingAnimator,
    blocks: Iterable[tuple[float, NDArray[np.float32]]],
    timings: list[FrameTiming] | None = None,
) -> Iterator[tuple[float, NDArray[np.float64]]]:
    """Drive a streaming animator from timed chunks, yielding each frame as it is ready.

    Args:
        animator: what turns audio into frames.
        blocks: (arrival time [s, perf_counter], 16 kHz mono chunk) as a source delivers them.
        timings: if given, each frame's :class:`FrameTiming` is appended to it (frames of
            the final flush have none: their audio never "arrives").

    Yields:
        (time [s], coefficients (51,)) per frame, in order.
    """
    audio_start: float | None = None
    animator.prepare()
    for arrival, chunk in blocks:
        if audio_start is None:
            audio_start = arrival - len(chunk) / SPEECH_RATE_HZ
        for t, coef in animator.feed(chunk):
            if timings is not None:
                timings.append(FrameTiming(t, time.perf_counter() - (audio_start + t)))
            yield t, coef
    yield from animator.finish()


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
    for t, coef in iter_stream(animator, blocks, timings):
        frames.append((t, coef))
        if on_frame is not None:
            on_frame(t, coef)
    return frames, timings
