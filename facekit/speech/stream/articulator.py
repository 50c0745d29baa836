"""The default model (the listening network, :mod:`facekit.speech.default_model`), incremental."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ...arkit import NUM_BLENDSHAPES
from ...coefficients.smoothing import CausalSmoother
from ...errors import SpeechError
from ..articulation_net import ArticulationNet
from ..default_model import DefaultArticulator, close_lips, mel_frontend, split_outputs
from ..frontends.base import FEATURE_RATE_HZ
from .features import feature_stream


@dataclass
class StreamingArticulator:
    """The default model, incremental: the same frames as offline, then the causal 7 Hz filter
    and the closures (:func:`close_lips`).

    A frame is emitted once the audio up to its time plus :attr:`lookahead_s` has arrived (the
    network's future frames and the mel window); the raw frames equal the offline ones
    exactly, whatever the chunking.

    Attributes:
        model: the default model's configuration (its network, acoustic cues and pre-onset
            opening, validated there); by default :class:`DefaultArticulator`'s: the shipped
            network of the default latency (147.5 ms of look-ahead; the ``"low"`` one of
            :func:`..articulation_net.shipped_net` gives 67.5 ms).

    Raises:
        SpeechError: a ``model`` that is not a :class:`DefaultArticulator`.
    """

    model: DefaultArticulator = field(default_factory=DefaultArticulator)

    def __post_init__(self) -> None:
        if not isinstance(self.model, DefaultArticulator):
            raise SpeechError(
                "StreamingArticulator takes a DefaultArticulator (network, cues, pre-onset), "
                f"got {type(self.model).__name__}"
            )
        self._features = feature_stream(mel_frontend())
        self._frames = self.model.frames()
        self._smoother = CausalSmoother(NUM_BLENDSHAPES, FEATURE_RATE_HZ)
        self._read = 0
        self._next_frame = 0

    @property
    def net(self) -> ArticulationNet:
        """The articulation network (:attr:`DefaultArticulator.net`)."""
        return self.model.net

    @property
    def lookahead_s(self) -> float:
        """Audio after a frame's time needed before it is emitted [s]."""
        return self.model.lookahead_s

    def prepare(self) -> None:
        """Nothing to load: the network is in memory (kept for the streaming interface)."""
        self._smoother.process(np.zeros((0, NUM_BLENDSHAPES)))

    def feed(self, samples: NDArray[np.float32]) -> list[tuple[float, NDArray[np.float64]]]:
        """Push 16 kHz mono samples; returns the frames that became ready, smoothed."""
        data = np.asarray(samples, np.float32)
        if data.ndim != 1 or not np.all(np.isfinite(data)):
            raise SpeechError("stream samples must be (n,) finite mono floats at 16 kHz")
        self._features.push(data)
        return self._emit(self._frames.push(self._new_features()))

    def finish(self) -> list[tuple[float, NDArray[np.float64]]]:
        """End of stream: emit the remaining frames."""
        self._features.end()
        out = self._frames.push(self._new_features())
        return self._emit(np.concatenate([out, self._frames.finish()]))

    def _new_features(self) -> NDArray[np.float32]:
        stop = self._features.available()
        feats = self._features.read(self._read, stop)
        self._features.forget(stop)
        self._read = stop
        return feats

    def _emit(self, out: NDArray[np.float64]) -> list[tuple[float, NDArray[np.float64]]]:
        if len(out) == 0:
            return []
        raw = split_outputs(self.net, out)
        smoothed = np.clip(close_lips(self._smoother.process(raw.values), raw.closure), 0.0, 1.0)
        first = self._next_frame
        self._next_frame += len(out)
        return [((first + i) / FEATURE_RATE_HZ, smoothed[i]) for i in range(len(out))]
