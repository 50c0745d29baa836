"""Speech front-ends behind one interface: 16 kHz mono audio -> (T, D) features at 25 Hz.

``build_frontend("wav2vec2" | "phonemes" | "mel", **options)`` makes one; a checkpoint's
stored ``config()`` rebuilds the same one with :func:`frontend_from_config`.
"""

from __future__ import annotations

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


def build_frontend(name: str, **options: Any) -> Frontend:
    """A front-end by name; ``options`` go to its constructor."""
    require_choice("speech front-end", name, FRONTENDS)
    try:
        if name == "wav2vec2":
            from .wav2vec2 import Wav2Vec2Frontend

            return Wav2Vec2Frontend(**options)
        if name == "phonemes":
            from .phonemes import PhonemeFrontend

            return PhonemeFrontend(**options)
        from .mel import MelFrontend

        return MelFrontend(**options)
    except TypeError as error:
        raise SpeechError(
            f"bad options {sorted(options)} for the {name} front-end: {error}"
        ) from error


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
]
