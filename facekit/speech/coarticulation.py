"""Coarticulation: timed phonemes -> smooth ARKit coefficient tracks (Cohen-Massaro).

Every phone segment exerts a *dominance* over time, highest across its own core and decaying
exponentially outside it; the coefficients at time t are the dominance-weighted mean of the
phone targets (:mod:`facekit.speech.visemes`). Strong phones (bilabial closures, lip-teeth
contact) win against weak neighbours, so /m/ closes the lips even between open vowels while a
/t/ between vowels barely moves them. Brows follow vocal emphasis: a slow envelope of the
openness of long or loud vowels raises ``browInnerUp``/``browOuterUp``. Before each onset that
follows a pause the mouth takes the breath posture (:mod:`.onsets`: pre-phonation opening).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError
from .frontends.base import FEATURE_RATE_HZ
from .frontends.phonemes import PHONE_CLASSES, PhonemeSegment
from .onsets import PreOnsetParams, breath_segments, open_to_breath
from .visemes import OPENNESS, REST_OPENNESS, phone_dominance, target_table

#: Phones whose lips close (bilabials).
CLOSURES = ("B", "M", "P")

#: Internal evaluation rate before integrating onto the 25 Hz frames [Hz].
FINE_RATE_HZ = 100.0


@dataclass(frozen=True)
class CoarticulationParams:
    """Timing of the articulator.

    Attributes:
        decay_s: e-folding time of a phone's dominance outside its core [s].
        core: fraction of a segment's duration held at full dominance.
        anticipation_s: lips lead the sound by this much (speakers shape the mouth before
            the acoustic onset) [s].
        reach_s: dominance is ignored beyond this distance from a segment [s].
        rest_openness: openness of silence (0..1).
        brow_gain: brow raise per unit of emphasis.
        brow_time_s: time constant of the brow envelope [s].
        min_closure_s: a bilabial (b, m, p) holds its closure at least this long, centred on
            its segment, at full dominance throughout (a closure is a held posture): the
            lips must meet however short the acoustic segment of the stop is. Two output
            frames (80 ms), so that at least one whole 40 ms frame lies inside; lip
            closures of fluent English bilabials last about 70-100 ms (0: the segment as
            given) [s].
        pre_onset: the breath posture before each onset that follows a pause
            (:mod:`.onsets`); None leaves the silence at rest up to the first phone.
    """

    decay_s: float = 0.02
    core: float = 0.5
    anticipation_s: float = 0.04
    reach_s: float = 0.4
    rest_openness: float = REST_OPENNESS
    brow_gain: float = 0.35
    brow_time_s: float = 0.25
    min_closure_s: float = 2.0 / FEATURE_RATE_HZ
    pre_onset: PreOnsetParams | None = field(default_factory=PreOnsetParams)

    def __post_init__(self) -> None:
        if not (self.decay_s > 0 and 0 <= self.core <= 1 and self.reach_s > self.decay_s):
            raise SpeechError(
                f"need decay_s > 0, 0 <= core <= 1, reach_s > decay_s; got {self.decay_s}, "
                f"{self.core}, {self.reach_s}"
            )
        if not 0 <= self.min_closure_s <= self.reach_s:
            raise SpeechError(f"min_closure_s must lie in [0, reach_s], got {self.min_closure_s}")
        if not 0 <= self.rest_openness <= 1:
            raise SpeechError(f"rest_openness must lie in [0, 1], got {self.rest_openness}")


def check_segments(segments: Sequence[PhonemeSegment]) -> None:
    """Times finite and non-negative, end > start, labels known."""
    for i, seg in enumerate(segments):
        if seg.phoneme not in PHONE_CLASSES:
            raise SpeechError(f"segment {i}: unknown phone {seg.phoneme!r}")
        if not (np.isfinite(seg.start) and np.isfinite(seg.end) and 0 <= seg.start < seg.end):
            raise SpeechError(
                f"segment {i} ({seg.phoneme}): need 0 <= start < end, got {seg.start}..{seg.end} s"
            )


def articulate(
    segments: Sequence[PhonemeSegment],
    num_frames: int,
    params: CoarticulationParams | None = None,
    start_s: float = 0.0,
) -> NDArray[np.float64]:
    """Coefficient frames at 25 Hz from timed phones.

    Args:
        segments: timed phones (need not be contiguous; gaps are silence).
        num_frames: T, frames to produce; frame k is at ``start_s + k / 25`` s.
        params: timing; defaults to :class:`CoarticulationParams`.
        start_s: time of frame 0 [s].

    Returns:
        (T, 51) coefficients in [0, 1], each frame the mean over its 40 ms (unsmoothed).
    """
    p = params or CoarticulationParams()
    check_segments(segments)
    fine_t = _fine_times(num_frames, start_s)
    table = target_table(p.rest_openness)
    silence = table[PHONE_CLASSES.index("SIL")]
    numerator = np.zeros((len(fine_t), NUM_BLENDSHAPES))
    denominator = np.full(len(fine_t), 1e-6)
    emphasis = np.zeros(len(fine_t))
    # Silence everywhere, weakly, so gaps between segments fall back to rest.
    numerator += 0.05 * silence
    denominator += 0.05
    for seg in segments:
        start, end, core = _span(seg, p)
        lo = np.searchsorted(fine_t, start - p.reach_s)
        hi = np.searchsorted(fine_t, end + p.reach_s)
        if lo >= hi:
            continue
        t = fine_t[lo:hi]
        centre, half = (start + end) / 2, (end - start) / 2
        distance = np.maximum(np.abs(t - centre) - core * half, 0.0)
        dominance = phone_dominance(seg.phoneme) * np.exp(-distance / p.decay_s)
        row = table[PHONE_CLASSES.index(seg.phoneme)]
        numerator[lo:hi] += dominance[:, None] * row
        denominator[lo:hi] += dominance
        if seg.phoneme in OPENNESS and OPENNESS[seg.phoneme] >= 0.5:
            inside = (t >= start) & (t < end)
            # Long open vowels carry stress in English: they feed the brow envelope.
            emphasis[lo:hi][inside] = max(0.0, min(1.0, (end - start - 0.06) / 0.15))
    fine = numerator / denominator[:, None]
    if p.pre_onset is not None:
        fine = _breathe(fine, fine_t, segments, p, p.pre_onset)
    brows = _brow_envelope(emphasis, p)
    for name, gain in (("browInnerUp", 1.0), ("browOuterUpLeft", 0.6), ("browOuterUpRight", 0.6)):
        col = BLENDSHAPE_NAMES.index(name)
        fine[:, col] = np.clip(fine[:, col] + gain * p.brow_gain * brows, 0.0, 1.0)
    return np.asarray(fine.reshape(num_frames, -1, NUM_BLENDSHAPES).mean(axis=1))


def _span(seg: PhonemeSegment, p: CoarticulationParams) -> tuple[float, float, float]:
    """(start [s], end [s], core fraction) of a segment's articulation: moved
    ``anticipation_s`` earlier; a bilabial widened to ``min_closure_s`` and held throughout."""
    start, end = seg.start - p.anticipation_s, seg.end - p.anticipation_s
    if seg.phoneme not in CLOSURES or p.min_closure_s <= 0:
        return start, end, p.core
    if end - start < p.min_closure_s:
        middle = (start + end) / 2
        start, end = middle - p.min_closure_s / 2, middle + p.min_closure_s / 2
    return start, end, 1.0


def _breathe(
    fine: NDArray[np.float64],
    fine_t: NDArray[np.float64],
    segments: Sequence[PhonemeSegment],
    p: CoarticulationParams,
    pre_onset: PreOnsetParams,
) -> NDArray[np.float64]:
    """Fine frames opened to the breath posture over the lead of each onset after a pause
    (:mod:`.onsets`), moved ``anticipation_s`` earlier as every phone; never where a bilabial
    holds the lips closed."""
    marked = np.zeros(len(fine_t), bool)
    for breath in breath_segments(segments, pre_onset):
        start, end = breath.start - p.anticipation_s, breath.end - p.anticipation_s
        marked |= (fine_t >= start) & (fine_t < end)
    for seg in segments:
        if seg.phoneme in CLOSURES:
            start, end, _ = _span(seg, p)
            marked &= ~((fine_t >= start) & (fine_t < end))
    if not marked.any():
        return fine
    return open_to_breath(fine, marked)


def _fine_times(num_frames: int, start_s: float) -> NDArray[np.float64]:
    sub = int(FINE_RATE_HZ / FEATURE_RATE_HZ)
    return np.asarray(
        start_s + (np.arange(num_frames * sub) - (sub - 1) / 2) / FINE_RATE_HZ, np.float64
    )


def closure_fraction(
    segments: Sequence[PhonemeSegment],
    num_frames: int,
    params: CoarticulationParams | None = None,
    start_s: float = 0.0,
) -> NDArray[np.float64]:
    """(T,) fraction of each 25 Hz frame during which the lips are closed for a b, m or p.

    The closures are the spans :func:`articulate` holds them for (moved ``anticipation_s``
    earlier, at least ``min_closure_s`` long), on the same 10 ms grid.

    Args:
        segments: timed phones.
        num_frames: T, frames to produce; frame k is at ``start_s + k / 25`` s.
        params: timing; defaults to :class:`CoarticulationParams`.
        start_s: time of frame 0 [s].
    """
    p = params or CoarticulationParams()
    check_segments(segments)
    fine_t = _fine_times(num_frames, start_s)
    closed = np.zeros(len(fine_t), bool)
    for seg in segments:
        if seg.phoneme in CLOSURES:
            start, end, _ = _span(seg, p)
            closed |= (fine_t >= start) & (fine_t < end)
    return np.asarray(closed.reshape(num_frames, -1).mean(axis=1))


def _brow_envelope(emphasis: NDArray[np.float64], p: CoarticulationParams) -> NDArray[np.float64]:
    """Attack-release envelope (fast rise, slow fall) of the emphasis track."""
    from ..filters import butterworth_lowpass_sos, sosfiltfilt

    if len(emphasis) == 0:
        return emphasis
    release = np.exp(-1.0 / (p.brow_time_s * FINE_RATE_HZ))
    held = np.empty_like(emphasis)
    level = 0.0
    for i, value in enumerate(emphasis):  # peak hold with exponential release
        level = max(value, level * release)
        held[i] = level
    sos = butterworth_lowpass_sos(2, 2.0, FINE_RATE_HZ)
    return np.asarray(np.clip(sosfiltfilt(sos, held) if len(held) > 15 else held, 0, 1))
