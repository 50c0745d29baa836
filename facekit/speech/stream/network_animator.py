"""A trained checkpoint, causal: chunked front-end, K-frame windows, causal filter."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ...arkit import NUM_BLENDSHAPES
from ...coefficients.smoothing import CausalSmoother
from ...errors import SpeechError
from ...tolerances import TIME_SLACK_S, WHOLE_NUMBER_SLACK
from ..frontends.base import FEATURE_RATE_HZ
from .features import PhoneFeatures, feature_stream
from .protocol import Frames, check_chunk, check_lookahead_budget

if TYPE_CHECKING:  # torch is imported only when a checkpoint streams
    from ..inference import NetworkAnimator


class StreamingNetwork:
    """A trained checkpoint, causal: chunked front-end, K-frame windows, causal filter.

    Frame ``k`` is computed from features ``k - K/2 .. k + F`` (F future frames, ``K/2 - 1`` by
    default: exactly the offline window) as soon as frame ``k + F``'s features are known;
    windows reaching before the start or past the end of the stream are zero-padded as
    offline, and so are features beyond ``k + F`` when a smaller look-ahead is asked for.

    Args:
        animator: the loaded checkpoint and its front-end (:func:`~facekit.speech.inference.load_animator`).
        max_lookahead_s: look-ahead budget [s] (:func:`.protocol.check_lookahead_budget`: a
            finite number > 0); None: the whole window's, as is any larger budget. It must
            cover the front-end's own delay (:attr:`FeatureStream.delay_s`).
        smooth: apply the causal 7 Hz Butterworth (off: the network's raw output).
        torch_threads: intra-op threads torch is set to (process-wide) by :meth:`prepare`;
            None leaves torch's setting. A streamed frame is a batch of one window, which one
            thread runs in ~0.4 ms while a thread pool on a loaded 2-core CPU spins for
            ~100 ms (measured), so the default is 1.

    Raises:
        SpeechError: a front-end that does not stream, a budget that is not finite and > 0,
            or one below the front-end's delay.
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
            budget = check_lookahead_budget(max_lookahead_s)
            spare = budget - self.features.delay_s
            if spare < -TIME_SLACK_S:
                raise SpeechError(
                    f"a look-ahead of {budget * 1000:g} ms is below the "
                    f"{animator.frontend.name} front-end's own "
                    f"{self.features.delay_s * 1000:.1f} ms; give at least that"
                )
            fits = np.floor(spare * FEATURE_RATE_HZ + WHOLE_NUMBER_SLACK)  # may be huge
            self.future_frames = full if fits >= full else int(fits)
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
        self.features.push(check_chunk(samples))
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
