"""The embedded default model: phoneme recognition + coarticulated visemes, fully offline.

Speech is decoded into timed phones by pocketsphinx's bundled English model (allphone mode,
:mod:`facekit.speech.frontends.phonemes`), and the phones drive the dominance-function
articulator of :mod:`facekit.speech.coarticulation`. No weights, no download, nothing learnt
from the reference data: the viseme targets are hand-set phonetics and the four timing
parameters were tuned on one clip (``jobs_speech_1``) only.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .coarticulation import CoarticulationParams, articulate
from .frontends.base import FEATURE_RATE_HZ, frame_count
from .frontends.phonemes import PhonemeFrontend, PhonemeSegment, segments_chunked

#: Name of the embedded model on the command line (``--model default``).
DEFAULT_MODEL_NAME = "default"


def default_workers() -> int:
    """Decoder processes: one per available CPU core, at most 4."""
    import os

    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(4, cores))


@dataclass
class DefaultArticulator:
    """Audio -> raw (unsmoothed) 25 Hz coefficients through phones and visemes.

    Attributes:
        params: the coarticulation timing.
        frontend: the phone recogniser; it searches every second 10 ms frame, which decodes
            about 1.3x faster for -0.01 of mouth correlation on the tuning clip.
        workers: decoder processes for long recordings (phone decoding is the bottleneck
            and 30 s chunks are independent); 1 decodes in this process.
    """

    params: CoarticulationParams = field(default_factory=CoarticulationParams)
    frontend: PhonemeFrontend = field(default_factory=lambda: PhonemeFrontend(frame_step=2))
    workers: int = field(default_factory=lambda: default_workers())

    @property
    def lookahead_s(self) -> float:
        """How far ahead of a frame the articulator looks: a phone's dominance reach [s]."""
        return self.params.reach_s + self.params.anticipation_s

    def segments(self, blocks: Iterable[NDArray[np.float32]]) -> Iterator[PhonemeSegment]:
        """Timed phones of 16 kHz blocks, chunked."""
        return segments_chunked(self.frontend, blocks, workers=self.workers)

    def coefficients_from_segments(
        self, segments: list[PhonemeSegment], num_frames: int
    ) -> NDArray[np.float64]:
        """(T, 51) raw coefficients for timed phones."""
        return articulate(segments, num_frames, self.params)

    def coefficients(self, blocks: Iterable[NDArray[np.float32]]) -> NDArray[np.float64]:
        """(T, 51) raw coefficients for a whole recording given as 16 kHz blocks.

        Segments are few (about 10 per second), so only they are kept in memory; the
        coefficients are articulated in 60 s spans.
        """
        total = 0

        def counted() -> Iterator[NDArray[np.float32]]:
            nonlocal total
            for block in blocks:
                total += len(block)
                yield block

        segments = list(self.segments(counted()))
        frames = frame_count(total)
        span = int(60 * FEATURE_RATE_HZ)
        reach = self.lookahead_s + 1.0
        out = np.empty((frames, 51))
        for first in range(0, frames, span):
            stop = min(frames, first + span)
            t0, t1 = first / FEATURE_RATE_HZ - reach, stop / FEATURE_RATE_HZ + reach
            near = [s for s in segments if s.end > t0 and s.start < t1]
            out[first:stop] = articulate(
                near, stop - first, self.params, start_s=first / FEATURE_RATE_HZ
            )
        return out
