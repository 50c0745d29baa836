"""The streaming form of ``--model``: the default model or a checkpoint."""

from __future__ import annotations

from ...errors import SpeechError
from .default_animator import DEFAULT_LOOKAHEAD_S, StreamingDefault
from .network_animator import StreamingNetwork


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
    from ..default_model import DEFAULT_MODEL_NAME
    from ..inference import NetworkAnimator, load_animator

    if model == DEFAULT_MODEL_NAME:
        if style not in (None, 0, "0"):
            raise SpeechError(
                "the default model has one speaking style (0); --style applies to checkpoints"
            )
        return StreamingDefault(DEFAULT_LOOKAHEAD_S if lookahead_s is None else lookahead_s)
    animator = load_animator(model, style, wav2vec2_model=wav2vec2_model)
    assert isinstance(animator, NetworkAnimator)
    return StreamingNetwork(animator, lookahead_s)
