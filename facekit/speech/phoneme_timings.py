"""TTS phoneme timings -> coefficients, with no audio analysis and zero look-ahead.

A timings file is a JSON list of ``{"phoneme": str, "start": s, "end": s}`` (ARPAbet with or
without stress digits, or IPA; see :func:`facekit.speech.visemes.arpabet`), or an object with
such a list under ``"phonemes"``. Times may be given in milliseconds with ``"start_ms"`` /
``"end_ms"``. No phone may end later than
:data:`~facekit.coefficients.sequence.MAX_DURATION_S` (a day, the longest coefficient
sequence). The phones drive the same articulator as the default model.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..coefficients.sequence import MAX_DURATION_S
from ..errors import SpeechError
from .coarticulation import CoarticulationParams, articulate
from .frontends.base import FEATURE_RATE_HZ
from .frontends.phonemes import PhonemeSegment
from .visemes import arpabet


def parse_timings(items: Any, source: str = "timings") -> list[PhonemeSegment]:
    """Validate decoded JSON into time-ordered :class:`PhonemeSegment` s.

    Raises:
        SpeechError: not a list of phones, a phone without numeric times, times not
            ``0 <= start < end``, a phone ending after :data:`MAX_DURATION_S`, an unknown
            phoneme, or no phones.
    """
    if isinstance(items, dict):
        items = items.get("phonemes")
    if not isinstance(items, list):
        raise SpeechError(f"{source}: expected a JSON list of {{phoneme, start, end}} objects")
    segments = []
    for i, item in enumerate(items):
        if not isinstance(item, dict) or "phoneme" not in item:
            raise SpeechError(f"{source}: entry {i} needs a 'phoneme' field, got {item!r}")
        try:
            if "start_ms" in item:
                start, end = float(item["start_ms"]) / 1000, float(item["end_ms"]) / 1000
            else:
                start, end = float(item["start"]), float(item["end"])
        except (KeyError, TypeError, ValueError) as error:
            raise SpeechError(
                f"{source}: entry {i} needs numeric start and end ({error})"
            ) from error
        if not (np.isfinite(start) and np.isfinite(end) and 0 <= start < end):
            raise SpeechError(
                f"{source}: entry {i} ({item['phoneme']}) needs 0 <= start < end, got {start}..{end}"
            )
        if end > MAX_DURATION_S:
            raise SpeechError(
                f"{source}: entry {i} ({item['phoneme']}) ends at {end:g} s, later than "
                f"{MAX_DURATION_S:g} s (a day, the longest coefficient sequence); times are in "
                "seconds ('start_ms'/'end_ms' for milliseconds)"
            )
        segments.append(PhonemeSegment(arpabet(str(item["phoneme"])), start, end))
    if not segments:
        raise SpeechError(f"{source}: no phonemes")
    return sorted(segments, key=lambda s: s.start)


def load_timings(path: str | Path) -> list[PhonemeSegment]:
    """Read a timings JSON file."""
    file = Path(path)
    try:
        data = json.loads(file.read_text(encoding="utf-8"))
    except FileNotFoundError as error:
        raise SpeechError(f"phoneme timings file {file} does not exist") from error
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise SpeechError(f"{file} is not a JSON phoneme-timings file ({error})") from error
    return parse_timings(data, str(file))


def timings_coefficients(
    segments: list[PhonemeSegment],
    params: CoarticulationParams | None = None,
    tail_s: float = 0.3,
) -> NDArray[np.float64]:
    """(T, 51) raw coefficients at 25 Hz covering the timings plus ``tail_s`` of rest (the
    rest cut short where it would pass :data:`MAX_DURATION_S`)."""
    end = min(max(s.end for s in segments) + tail_s, MAX_DURATION_S)
    return articulate(segments, int(np.ceil(end * FEATURE_RATE_HZ)) + 1, params)


def finished_values(raw: NDArray[np.floating]) -> NDArray[np.float64]:
    """(T, 51) raw articulator frames -> output values: the 7 Hz zero-phase filter of every
    facekit model, clipped to [0, 1] (b, m, p still close: their closures last two frames,
    :attr:`~facekit.speech.coarticulation.CoarticulationParams.min_closure_s`)."""
    from ..coefficients.smoothing import smooth_offline

    return np.clip(smooth_offline(np.asarray(raw, np.float64), FEATURE_RATE_HZ), 0.0, 1.0)
