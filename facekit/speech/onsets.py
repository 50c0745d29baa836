"""Pre-phonation opening: the mouth parts before speech starts after a pause.

Speakers part the lips and lower the jaw some 100-300 ms before the acoustic onset of an
utterance, with the breath they take in through the mouth before it (pre-phonatory
inhalation); a face that stays at rest until the first sound looks as if the voice were
dubbed onto it. The paper model, trained on real people (VOCASET), does it: it opens from
about 280 ms before each onset that follows a pause, most at 40-120 ms before it.

The one home of this behaviour: its timing and posture (:class:`PreOnsetParams`), where it
applies (:func:`pre_onset_frames` on frames, :func:`breath_segments` on timed phones) and how
a frame is opened (:func:`open_to_breath`: along the opening direction, to the breath's
openness, never closing a frame or changing the lips' shape). The articulator
(:mod:`.coarticulation`, the ``--phonemes`` and ``--text`` paths) opens its frames over the
lead before each onset of its phones (moved 40 ms earlier, as its phones are), except where a
bilabial holds the lips shut; the default model (:mod:`.default_model`, offline and streaming)
opens its frames over the same lead before each onset of its voice activity
(:func:`.acoustic.voiced`), before its closures are blended in.

Nothing here was fitted to data: the posture is the articulator's own breath (/h/: neutral
lips, :data:`.visemes.OPENNESS` ``["HH"]``, between its rest and its vowels); the lead is three
25 Hz frames (120 ms, inside the 100-300 ms of the literature and where the paper model opens
most) for the articulator; the default model cuts it to what its network sees ahead of a frame
(its future frames, :meth:`PreOnsetParams.within`: 120 ms with the default network, 40 ms with
``--latency low``), which its stream already waits for, so the stream gives the offline frames
exactly.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import SpeechError
from .frontends.base import FEATURE_RATE_HZ
from .frontends.phonemes import SILENT_PHONES, PhonemeSegment
from .opening_cues import opening_direction
from .visemes import OPENNESS

#: The phone whose posture the mouth takes before an onset (a breath: open jaw, neutral lips).
BREATH_PHONE = "HH"

#: How far the mouth opens before an onset: :data:`BREATH_PHONE`'s openness (0..1).
BREATH_OPENNESS = OPENNESS[BREATH_PHONE]


@dataclass(frozen=True)
class PreOnsetParams:
    """When and how far the mouth opens before speech starts.

    Attributes:
        lead_s: the breath posture is held over this long before each onset [s]; a whole
            number of 25 Hz frames (the default model works on frames). 120 ms: three frames.
        pause_s: only onsets after at least this much silence get it (a pause long enough to
            take a breath; shorter gaps are within a phrase) [s]; at least ``lead_s``.
    """

    lead_s: float = 3.0 / FEATURE_RATE_HZ
    pause_s: float = 0.2

    def __post_init__(self) -> None:
        frames = self.lead_s * FEATURE_RATE_HZ
        if not (np.isfinite(frames) and frames >= 1 and abs(frames - round(frames)) < 1e-6):
            raise SpeechError(
                f"lead_s must be a whole number (>= 1) of {1000 / FEATURE_RATE_HZ:g} ms frames, "
                f"got {self.lead_s}"
            )
        if not (np.isfinite(self.pause_s) and self.pause_s >= self.lead_s):
            raise SpeechError(
                f"pause_s must be a finite number >= lead_s ({self.lead_s} s), got {self.pause_s}"
            )

    @property
    def lead_frames(self) -> int:
        """The lead in 25 Hz frames."""
        return round(self.lead_s * FEATURE_RATE_HZ)

    @property
    def pause_frames(self) -> int:
        """The shortest pause in 25 Hz frames (rounded up)."""
        return int(np.ceil(self.pause_s * FEATURE_RATE_HZ - 1e-9))

    def within(self, frames: int) -> PreOnsetParams | None:
        """These parameters with the lead cut to the future a stream sees ahead of a frame.

        Args:
            frames: whole 25 Hz frames of look-ahead (a network's future frames), >= 0.

        Returns:
            These parameters where their lead (:attr:`lead_frames`) is at most ``frames``;
            otherwise a copy with ``lead_s = frames / 25`` [s] and the same ``pause_s``; None
            for 0 frames (no frame can know of an onset after it before it is emitted).

        Raises:
            SpeechError: a negative number of frames.
        """
        if frames < 0:
            raise SpeechError(f"frames of look-ahead must be >= 0, got {frames}")
        if frames == 0:
            return None
        if frames >= self.lead_frames:
            return self
        return dataclasses.replace(self, lead_s=frames / FEATURE_RATE_HZ)


def pre_onset_frames(active: NDArray[np.bool_], params: PreOnsetParams) -> NDArray[np.bool_]:
    """(T,) which frames lie in the lead of an onset that follows a pause.

    An onset is an active frame after at least ``params.pause_frames`` inactive ones (frames
    before the first count as unknown, not as silence); the ``params.lead_frames`` frames before
    it are marked. A frame depends on the activity of the ``lead_frames`` frames after it and
    ``pause_frames`` before it only, so a stream that knows that far ahead marks the same frames.

    Args:
        active: (T,) True where the frame holds speech.
        params: the lead and the shortest pause.

    Raises:
        SpeechError: activity that is not one-dimensional.
    """
    voice = np.asarray(active, bool)
    if voice.ndim != 1:
        raise SpeechError(f"activity must be (T,), got shape {voice.shape}")
    marked = np.zeros(len(voice), bool)
    run = 0  # inactive frames just before the current one
    for t, on in enumerate(voice):
        if on:
            if run >= params.pause_frames:
                marked[max(0, t - params.lead_frames) : t] = True
            run = 0
        else:
            run += 1
    return marked


def open_to_breath(
    values: NDArray[np.floating],
    marked: NDArray[np.bool_],
    direction: NDArray[np.floating] | None = None,
    breath_openness: float = BREATH_OPENNESS,
) -> NDArray[np.float64]:
    """(T, 51) frames, the marked ones opened along ``direction`` to the breath's openness.

    A frame that is already as open stays as it is (the opening never closes a frame, and the
    lips keep their shape); closures blended in afterwards still close.

    Args:
        values: (T, 51) coefficients.
        marked: (T,) frames to open (:func:`pre_onset_frames`).
        direction: (51,) the opening direction; a frame's openness is its projection on it.
            None: the articulator's (:func:`.opening_cues.opening_direction`), as both the
            articulator and the default model open.
        breath_openness: the openness to open to (0..1); by default :data:`BREATH_OPENNESS`.

    Raises:
        SpeechError: shapes that do not match.
    """
    v = np.array(values, np.float64)
    mask = np.asarray(marked, bool)
    d = np.asarray(opening_direction() if direction is None else direction, np.float64)
    if v.ndim != 2 or mask.shape != (len(v),) or d.shape != (v.shape[1],):
        raise SpeechError(
            f"need (T, C) values, (T,) marks and a (C,) direction, got {v.shape}, {mask.shape}, "
            f"{d.shape}"
        )
    openness = v @ d / float(d @ d)
    lift = np.where(mask, np.maximum(breath_openness - openness, 0.0), 0.0)
    return np.asarray(np.clip(v + lift[:, None] * d[None, :], 0.0, 1.0))


def breath_segments(
    segments: Sequence[PhonemeSegment], params: PreOnsetParams
) -> list[PhonemeSegment]:
    """The breath (:data:`BREATH_PHONE`) segments before each onset of timed phones.

    An onset is a speech phone (not :data:`.frontends.phonemes.SILENT_PHONES`) that starts
    at least ``params.pause_s`` after the end of the previous speech phone (or after time 0);
    its breath spans ``[start - lead_s, start)``, clipped at 0.

    Args:
        segments: timed phones (any order; gaps are silence).
        params: the lead and the shortest pause.
    """
    speech = sorted((s for s in segments if s.phoneme not in SILENT_PHONES), key=lambda s: s.start)
    breaths = []
    last_end = 0.0
    for seg in speech:
        if seg.start - last_end >= params.pause_s - 1e-9:
            start = max(0.0, seg.start - params.lead_s)
            if start < seg.start:
                breaths.append(PhonemeSegment(BREATH_PHONE, start, seg.start))
        last_end = max(last_end, seg.end)
    return breaths
