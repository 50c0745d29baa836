"""Timed audio chunks for the driver: a recording paced like a microphone, or a microphone."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ..audio import SPEECH_RATE_HZ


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
