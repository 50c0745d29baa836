"""Speech file -> smoothed ARKit coefficients: the embedded default or a trained checkpoint.

Both paths run chunk by chunk (audio blocks -> phones or features -> coefficients), so memory
stays bounded on long files; only the (T, 51) result is held, then smoothed with the paper's
zero-phase 5th-order 7 Hz Butterworth.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..arkit import NUM_BLENDSHAPES
from ..coefficients import CoefficientSequence
from ..errors import SpeechError
from .audio import iter_audio_blocks
from .frontends.base import FEATURE_RATE_HZ, Frontend, features_chunked

if TYPE_CHECKING:  # torch is imported only when a checkpoint is used
    from .checkpoint import SpeechCheckpoint
    from .default_model import DefaultArticulator


@dataclass
class NetworkAnimator:
    """A trained checkpoint with its front-end.

    Attributes:
        checkpoint: the loaded checkpoint (see :mod:`facekit.speech.checkpoint`).
        frontend: the front-end it was trained on.
        style: style index.
        smoothing: how :func:`animate_file` smooths the output by default, one of
            :data:`facekit.speech.openroboexp.SMOOTHING` (the release's causal 6.5 Hz filter
            for the OpenRoboExp release, facekit's zero-phase 7 Hz otherwise).
    """

    checkpoint: SpeechCheckpoint
    frontend: Frontend
    style: int = 0
    smoothing: str = "zero-phase"

    @property
    def lookahead_s(self) -> float:
        """Future audio each frame needs: K / 2 frames [s]."""
        return self.checkpoint.network.config.lookahead_frames / FEATURE_RATE_HZ

    def raw_frames(
        self, feature_chunks: Iterable[NDArray[np.float32]]
    ) -> Iterator[NDArray[np.float64]]:
        """(n, 51) unsmoothed coefficient blocks for consecutive feature blocks."""
        import torch

        ckpt = self.checkpoint
        network = ckpt.network.eval()
        half = network.config.lookahead_frames
        columns = ckpt.output_columns()
        buffer = np.zeros((0, network.config.feature_dim), np.float32)
        buffer_start = emitted = 0

        def run(first: int, stop: int, final: bool) -> NDArray[np.float64]:
            lo = max(0, first - half)
            hi = buffer_start + len(buffer) if final else stop + half
            piece = torch.from_numpy(
                np.ascontiguousarray(buffer[lo - buffer_start : hi - buffer_start])
            )
            with torch.inference_mode():
                out = network.forward_sequence(ckpt.normalise(piece), self.style).numpy()
            full = np.zeros((stop - first, NUM_BLENDSHAPES))
            full[:, columns] = out[first - lo : stop - lo]
            return full

        for chunk in feature_chunks:
            if chunk.ndim != 2 or chunk.shape[1] != network.config.feature_dim:
                raise SpeechError(
                    f"the {self.frontend.name} front-end gives {chunk.shape[1]}-d features but the "
                    f"checkpoint's network takes {network.config.feature_dim}-d: it was trained on "
                    f"another front-end ({ckpt.frontend})"
                )
            buffer = np.concatenate([buffer, chunk])
            ready = buffer_start + len(buffer) - half
            if ready > emitted:
                yield run(emitted, ready, final=False)
                emitted = ready
            drop = emitted - half - buffer_start
            if drop > 0:
                buffer = buffer[drop:]
                buffer_start += drop
        total = buffer_start + len(buffer)
        if total > emitted:
            yield run(emitted, total, final=True)

    def coefficients(self, blocks: Iterable[NDArray[np.float32]]) -> NDArray[np.float64]:
        """(T, 51) raw coefficients of a recording given as 16 kHz blocks."""
        parts = list(self.raw_frames(features_chunked(self.frontend, blocks)))
        return np.concatenate(parts) if parts else np.zeros((0, NUM_BLENDSHAPES))

    def animate(self, blocks: Iterable[NDArray[np.float32]], smoothing: str) -> NDArray[np.float64]:
        """(T, 51) coefficients in [0, 1]: :meth:`coefficients` smoothed (see :func:`animate_file`)."""
        from .openroboexp import smooth

        raw = self.coefficients(blocks)
        return np.clip(smooth(raw, smoothing, FEATURE_RATE_HZ), 0.0, 1.0)


def default_articulator(
    style: str | int | None = None, latency: str | None = None
) -> DefaultArticulator:
    """The embedded default model with the shipped network of ``latency``.

    Args:
        style: None or 0 (the default model has one speaking style).
        latency: one of :data:`.articulation_net.LATENCIES`; None: ``"default"`` (147.5 ms
            of look-ahead; ``"low"``: 67.5 ms).

    Returns:
        The default model with that network, its acoustic cues and its pre-onset opening
        (the lead cut to the network's future frames).

    Raises:
        SpeechError: another style.
        InvalidChoiceError: an unknown latency (the message lists the valid ones).
    """
    from .articulation_net import LATENCIES, check_latency, shipped_net
    from .default_model import DefaultArticulator

    chosen = check_latency(LATENCIES[0] if latency is None else latency)
    if style not in (None, 0, "0"):
        raise SpeechError(
            "the default model has one speaking style (0); --style applies to checkpoints"
        )
    return DefaultArticulator(shipped_net(chosen))


def load_animator(
    model: str = "default",
    style: str | int | None = None,
    device: str = "auto",
    wav2vec2_model: str | None = None,
    latency: str | None = None,
) -> DefaultArticulator | NetworkAnimator:
    """The embedded default (``"default"``) or a checkpoint, ready to animate.

    Args:
        model: ``"default"``, a checkpoint file or run folder written by ``facekit train``, or
            ``openroboexp:PATH/best.pth`` (the paper's released checkpoint).
        style: style index or name (checkpoints only; the release has 12 named styles).
        device: torch device for a wav2vec2 front-end.
        wav2vec2_model: override of a wav2vec2 checkpoint's hub id / local folder.
        latency: the default model's shipped network (:func:`default_articulator`); a
            checkpoint's latency is its own, so it takes none.

    Raises:
        SpeechError: unknown model, bad checkpoint, style out of range, front-end unavailable,
            a latency given for a checkpoint.
        InvalidChoiceError: an unknown latency (the message lists the valid ones).
    """
    from .default_model import DEFAULT_MODEL_NAME

    if model == DEFAULT_MODEL_NAME:
        return default_articulator(style, latency)
    if latency is not None:
        raise SpeechError(
            f"a latency ({latency!r}) chooses the default model's network; a checkpoint's "
            "look-ahead is its own window (--lookahead-ms cuts it for a stream)"
        )
    from .checkpoint import load_checkpoint
    from .frontends import frontend_from_config
    from .openroboexp import is_openroboexp_model, load_openroboexp, release_path, release_style

    if is_openroboexp_model(model):
        checkpoint = load_openroboexp(release_path(model))
        index = release_style(style)  # checked before the front-end loads
        options: dict[str, object] = {"device": device}
        if wav2vec2_model:
            options["model"] = wav2vec2_model
        frontend = frontend_from_config(checkpoint.frontend, **options)
        return NetworkAnimator(checkpoint, frontend, index, smoothing="release")
    if not Path(model).exists():
        raise SpeechError(
            f"model {model!r} is neither 'default', an existing checkpoint file or run folder, "
            "nor openroboexp:PATH/best.pth"
        )
    checkpoint = load_checkpoint(model)
    overrides: dict[str, object] = {}
    if checkpoint.frontend.get("name") == "wav2vec2":
        overrides["device"] = device
        if wav2vec2_model:
            overrides["model"] = wav2vec2_model
    frontend = frontend_from_config(checkpoint.frontend, **overrides)
    if frontend.dim != checkpoint.network.config.feature_dim:
        raise SpeechError(
            f"checkpoint {model} expects {checkpoint.network.config.feature_dim}-d features, its "
            f"front-end {checkpoint.frontend} gives {frontend.dim}-d"
        )
    return NetworkAnimator(checkpoint, frontend, checkpoint.style_index(style))


def animate_file(
    path: str | Path,
    model: str = "default",
    style: str | int | None = None,
    animator: DefaultArticulator | NetworkAnimator | None = None,
    smoothing: str | None = None,
) -> CoefficientSequence:
    """Speech file -> 25 Hz coefficients in [0, 1], smoothed.

    Args:
        path: the speech file.
        model: see :func:`load_animator` (when ``animator`` is None).
        style: see :func:`load_animator`.
        animator: an animator already loaded.
        smoothing: ``"zero-phase"`` (5th-order 7 Hz Butterworth forwards and backwards),
            ``"release"`` (the OpenRoboExp release's causal 6.5 Hz ``lfilter``) or ``"none"``;
            None: the animator's own (``release`` for the release, else ``zero-phase``).
            The smoothed values are clipped to [0, 1]. The default model closes the lips
            for bilabials again after the smoothing (:meth:`DefaultArticulator.animate`).
    """
    engine = animator if animator is not None else load_animator(model, style)
    method = str(smoothing or getattr(engine, "smoothing", "zero-phase"))
    values = engine.animate(iter_audio_blocks(path), method)
    return CoefficientSequence.from_rate(values, FEATURE_RATE_HZ)
