"""Speech front-ends behind one interface: 16 kHz mono audio -> (T, D) features at 25 Hz.

``build_frontend("wav2vec2" | "phonemes" | "mel", **options)`` makes one; a checkpoint's
stored ``config()`` rebuilds the same one with :func:`frontend_from_config`.
"""

from __future__ import annotations

import inspect
from typing import Any

from ...errors import SpeechError, require_choice
from .base import (
    FEATURE_RATE_HZ,
    SAMPLES_PER_FRAME,
    Frontend,
    features_chunked,
    frame_count,
    frame_times,
)

#: Registry names of the front-ends.
FRONTENDS: tuple[str, ...] = ("wav2vec2", "phonemes", "mel")


def _frontend_class(name: str) -> type[Frontend]:
    """The front-end class registered as ``name`` (imported only when asked for)."""
    if name == "wav2vec2":
        from .wav2vec2 import Wav2Vec2Frontend

        return Wav2Vec2Frontend
    if name == "phonemes":
        from .phonemes import PhonemeFrontend

        return PhonemeFrontend
    from .mel import MelFrontend

    return MelFrontend


def frontend_options(name: str) -> tuple[str, ...]:
    """The options (constructor keywords) a front-end takes.

    Raises:
        InvalidChoiceError: ``name`` is not one of :data:`FRONTENDS`.
    """
    require_choice("speech front-end", name, FRONTENDS)
    parameters = inspect.signature(_frontend_class(name)).parameters.values()
    keywords = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    return tuple(p.name for p in parameters if p.kind in keywords)


def build_frontend(name: str, **options: Any) -> Frontend:
    """A front-end by name; ``options`` go to its constructor.

    Raises:
        InvalidChoiceError: ``name`` is not one of :data:`FRONTENDS`.
        SpeechError: an option the front-end does not take, or (from the constructor) a value
            it refuses.
    """
    valid = frontend_options(name)
    unknown = sorted(set(options) - set(valid))
    if unknown:
        raise SpeechError(
            f"the {name} front-end has no option {', '.join(map(repr, unknown))}; "
            f"valid: {', '.join(valid) or 'none'}"
        )
    return _frontend_class(name)(**options)


def frontend_from_config(config: dict[str, Any], **overrides: Any) -> Frontend:
    """Rebuild a front-end from its ``config()`` (as stored in a checkpoint)."""
    options = {k: v for k, v in config.items() if k != "name"}
    options.update(overrides)
    return build_frontend(str(config.get("name")), **options)


__all__ = [
    "FEATURE_RATE_HZ",
    "FRONTENDS",
    "SAMPLES_PER_FRAME",
    "Frontend",
    "build_frontend",
    "features_chunked",
    "frame_count",
    "frame_times",
    "frontend_from_config",
    "frontend_options",
]
