"""The streaming form of ``--model``: the default model or a checkpoint."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...errors import SpeechError
from ...tolerances import TIME_SLACK_S
from .network_animator import StreamingNetwork
from .protocol import check_lookahead_budget

if TYPE_CHECKING:
    from .articulator import StreamingArticulator


def load_streaming_animator(
    model: str = "default",
    style: str | int | None = None,
    lookahead_s: float | None = None,
    wav2vec2_model: str | None = None,
    latency: str | None = None,
) -> StreamingArticulator | StreamingNetwork:
    """The streaming form of ``--model``: the default model or a checkpoint.

    Args:
        model: ``"default"`` or a checkpoint path written by ``facekit train``.
        style: style index or name (checkpoints only).
        lookahead_s: look-ahead budget [s]; None: what the default model needs (its
            ``lookahead_s``; a smaller budget is refused), the whole network window for a
            checkpoint.
        wav2vec2_model: override of a wav2vec2 checkpoint's hub id / local folder.
        latency: the default model's shipped network
            (:data:`~facekit.speech.articulation_net.LATENCIES`; None: ``"default"``, 147.5 ms
            of look-ahead; ``"low"``: 67.5 ms); checkpoints take none.

    Raises:
        SpeechError: bad model or style, a front-end that does not stream, a budget that is
            not finite and > 0 (:func:`.protocol.check_lookahead_budget`) or too small for the
            model, a latency given for a checkpoint.
        InvalidChoiceError: an unknown latency (the message lists the valid ones).
    """
    from ..default_model import DEFAULT_MODEL_NAME

    if lookahead_s is not None:  # refused before any model loads
        lookahead_s = check_lookahead_budget(lookahead_s)
    from ..inference import NetworkAnimator, default_articulator, load_animator

    if model == DEFAULT_MODEL_NAME:
        from .articulator import StreamingArticulator

        default = StreamingArticulator(default_articulator(style, latency))
        if lookahead_s is not None and lookahead_s + TIME_SLACK_S < default.lookahead_s:
            raise SpeechError(
                f"the default model needs {default.lookahead_s * 1000:.1f} ms of look-ahead "
                f"(its network's future frames and the mel window); got {lookahead_s * 1000:g} ms"
            )
        return default
    animator = load_animator(model, style, wav2vec2_model=wav2vec2_model, latency=latency)
    assert isinstance(animator, NetworkAnimator)
    return StreamingNetwork(animator, lookahead_s)
