"""The default model (phones + coarticulation + causal filter), incremental."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ...arkit import NUM_BLENDSHAPES
from ...coefficients.smoothing import CausalSmoother
from ...errors import SpeechError
from ...tolerances import WHOLE_NUMBER_SLACK
from ..audio import SPEECH_RATE_HZ
from ..coarticulation import CoarticulationParams, articulate
from ..frontends.base import FEATURE_RATE_HZ, SAMPLES_PER_FRAME
from .incremental import IncrementalPhones
from .protocol import Frames, check_chunk

#: Default look-ahead of the streaming default model [s].
DEFAULT_LOOKAHEAD_S = 0.12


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
        self._phones.feed(check_chunk(samples))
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
            else int(np.floor((audio_s - self.lookahead_s) * FEATURE_RATE_HZ + WHOLE_NUMBER_SLACK))
            + 1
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
