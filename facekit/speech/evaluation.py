"""Lip-sync measures: mouth opening through a rig, correlation at the best lag.

Mouth opening is the distance between an upper- and a lower-lip vertex of a face rig driven
by the coefficients (neutral + sum_b c_b * displacement_b); two animations of the same audio
are compared by the Pearson correlation of their mouth openings at the lag that maximises it.

:func:`check_closures` says whether the b, m, p of timed phones close the lips of an
animation of them. :func:`compare_lip_sync` is the one score every speech benchmark prints against a reference
animation of the same audio (the paper model's ``*.openroboexp.txt``): mouth-opening r at
zero lag and at the best lag, jawOpen r, and the median / 95th percentile opening of both.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple, Protocol

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError
from .coarticulation import CLOSURES
from .frontends.base import FEATURE_RATE_HZ
from .frontends.phonemes import PhonemeSegment

#: Upper- and lower-lip centre vertices of the FLAME topology (ABase.obj of flame-arkit).
FLAME_UPPER_LIP = 3546
FLAME_LOWER_LIP = 3504


class BlendshapeRig(Protocol):
    """What the measures read of a face rig (:class:`facekit.rig.FaceRig` is one).

    The speech layer scores animations through any linear blendshape rig without depending
    on the rig package (the robot side never reads rigs; see the layering contracts).
    """

    @property
    def neutral(self) -> NDArray[np.float64]:
        """(U, 3) metres, the neutral vertex positions."""
        ...

    @property
    def num_vertices(self) -> int:
        """U."""
        ...

    def full_displacements(self) -> NDArray[np.float64]:
        """(51, U, 3) metres, every driven blendshape's displacement in ARKit order."""
        ...


class LagCorrelation(NamedTuple):
    """Best-lag Pearson correlation of two signals.

    Attributes:
        correlation: Pearson r at the best lag.
        lag_frames: lag of the first signal behind the second [frames] (positive: late).
        lag_s: the same in seconds.
    """

    correlation: float
    lag_frames: int
    lag_s: float


def mouth_opening(
    values: NDArray[np.floating],
    rig: BlendshapeRig,
    upper: int = FLAME_UPPER_LIP,
    lower: int = FLAME_LOWER_LIP,
) -> NDArray[np.float64]:
    """(T,) metres, lip distance of a rig driven by (T, 51) coefficients."""
    coef = np.asarray(values, dtype=np.float64)
    if coef.ndim != 2 or coef.shape[1] != NUM_BLENDSHAPES:
        raise SpeechError(f"coefficients must be (T, {NUM_BLENDSHAPES}), got {coef.shape}")
    for index in (upper, lower):
        if not 0 <= index < rig.num_vertices:
            raise SpeechError(f"lip vertex {index} outside the rig's 0..{rig.num_vertices - 1}")
    full = rig.full_displacements()[:, [upper, lower]]  # (51, 2, 3)
    points = rig.neutral[[upper, lower]][None] + np.einsum("tb,bvk->tvk", coef, full)
    return np.asarray(np.linalg.norm(points[:, 0] - points[:, 1], axis=1))


def pearson(a: NDArray[np.floating], b: NDArray[np.floating]) -> float:
    """Pearson r of two equally long (T,) signals; 0 where either is constant."""
    x = np.asarray(a, np.float64)
    y = np.asarray(b, np.float64)
    if x.shape != y.shape or x.ndim != 1:
        raise SpeechError(
            f"signals must be two (T,) arrays of one length, got {x.shape}, {y.shape}"
        )
    if len(x) < 2 or np.std(x) == 0 or np.std(y) == 0:
        return 0.0
    return float(np.corrcoef(x, y)[0, 1])


def best_lag_correlation(
    signal: NDArray[np.floating],
    reference: NDArray[np.floating],
    max_lag: int = 5,
    rate_hz: float = FEATURE_RATE_HZ,
) -> LagCorrelation:
    """Pearson correlation of ``signal`` with ``reference`` at the best lag in +-max_lag."""
    a = np.asarray(signal, np.float64)
    b = np.asarray(reference, np.float64)
    n = min(len(a), len(b))
    if n < 2 * max_lag + 3:
        raise SpeechError(f"signals of {n} frames are too short for lags up to {max_lag}")
    a, b = a[:n], b[:n]
    best = LagCorrelation(-2.0, 0, 0.0)
    for lag in range(-max_lag, max_lag + 1):
        x = a[lag:] if lag >= 0 else a[: n + lag]
        y = b[: n - lag] if lag >= 0 else b[-lag:]
        if np.std(x) == 0 or np.std(y) == 0:
            continue
        r = float(np.corrcoef(x, y)[0, 1])
        if r > best.correlation:
            best = LagCorrelation(r, lag, lag / rate_hz)
    if best.correlation < -1:
        return LagCorrelation(0.0, 0, 0.0)  # a constant signal correlates with nothing
    return best


class LipSyncScore(NamedTuple):
    """One animation's lip sync against a reference animation of the same audio.

    Openings are the lip distance through the rig (:func:`mouth_opening`), in millimetres;
    ``rest_mm`` is the rig's neutral lip distance (all coefficients 0), so ``median_mm -
    rest_mm`` is how far the mouth is open above rest.

    Attributes:
        frames: frames compared (the shorter of the two animations).
        opening_r: Pearson r of the mouth openings at zero lag.
        best: r of the mouth openings at the best lag within +-``max_lag`` frames
            (positive lag: the animation is late).
        jaw_open_r: Pearson r of the ``jawOpen`` coefficients at zero lag.
        median_mm: median mouth opening of the animation [mm].
        p95_mm: 95th percentile mouth opening of the animation [mm].
        reference_median_mm: median mouth opening of the reference [mm].
        reference_p95_mm: 95th percentile mouth opening of the reference [mm].
        rest_mm: the rig's neutral lip distance [mm].
    """

    frames: int
    opening_r: float
    best: LagCorrelation
    jaw_open_r: float
    median_mm: float
    p95_mm: float
    reference_median_mm: float
    reference_p95_mm: float
    rest_mm: float


def compare_lip_sync(
    values: NDArray[np.floating],
    reference: NDArray[np.floating],
    rig: BlendshapeRig,
    rate_hz: float = FEATURE_RATE_HZ,
    max_lag_s: float = 0.2,
    upper: int = FLAME_UPPER_LIP,
    lower: int = FLAME_LOWER_LIP,
) -> LipSyncScore:
    """Score (T, 51) coefficients against (T', 51) reference coefficients of the same audio.

    Both are ARKit-ordered (:data:`facekit.arkit.BLENDSHAPE_NAMES`) at the same frame rate,
    starting at the start of the audio; the shorter length is compared.

    Args:
        values: (T, 51) the animation to score.
        reference: (T', 51) the reference animation (e.g. the paper model's output).
        rig: the face rig that turns coefficients into lip positions.
        rate_hz: frame rate of both [Hz].
        max_lag_s: largest lag searched for the best-lag r [s].
        upper: upper-lip vertex of ``rig`` (default: FLAME's upper-lip centre).
        lower: lower-lip vertex of ``rig`` (default: FLAME's lower-lip centre).

    Returns:
        The :class:`LipSyncScore`.

    Raises:
        SpeechError: wrong shapes, lip vertices outside the rig, or too few frames for the lag.
    """
    if not np.isfinite(rate_hz) or rate_hz <= 0:
        raise SpeechError(f"rate_hz must be a positive number of frames per second, got {rate_hz}")
    if not np.isfinite(max_lag_s) or max_lag_s < 0:
        raise SpeechError(f"max_lag_s must be >= 0 seconds, got {max_lag_s}")
    ours = mouth_opening(values, rig, upper, lower)
    theirs = mouth_opening(reference, rig, upper, lower)
    n = min(len(ours), len(theirs))
    ours, theirs = ours[:n], theirs[:n]
    best = best_lag_correlation(ours, theirs, round(max_lag_s * rate_hz), rate_hz)
    jaw = BLENDSHAPE_NAMES.index("jawOpen")
    jaw_r = pearson(np.asarray(values)[:n, jaw], np.asarray(reference)[:n, jaw])
    rest = float(mouth_opening(np.zeros((1, NUM_BLENDSHAPES)), rig, upper, lower)[0])
    return LipSyncScore(
        frames=n,
        opening_r=pearson(ours, theirs),
        best=best,
        jaw_open_r=jaw_r,
        median_mm=float(np.median(ours)) * 1e3,
        p95_mm=float(np.percentile(ours, 95)) * 1e3,
        reference_median_mm=float(np.median(theirs)) * 1e3,
        reference_p95_mm=float(np.percentile(theirs, 95)) * 1e3,
        rest_mm=rest * 1e3,
    )


#: Bilabial phones: the lips must meet.
CLOSURE_PHONES = CLOSURES

#: A lip gap counts as closed within this fraction of the rig's full jaw opening (the lip
#: distance at ``jawOpen`` = 1 minus the neutral one) above the rig's neutral lip gap.
CLOSURE_TOLERANCE = 0.03


class ClosureCheck(NamedTuple):
    """Whether the bilabials of an animation close the lips (:func:`check_closures`).

    Attributes:
        closures: bilabial segments checked.
        closed: how many reached the closed gap.
        neutral_mm: the rig's neutral lip gap (all coefficients 0) [mm].
        limit_mm: the largest gap that counts as closed [mm].
        excess_mm: (closures,) smallest gap in each segment minus the neutral gap [mm].
    """

    closures: int
    closed: int
    neutral_mm: float
    limit_mm: float
    excess_mm: tuple[float, ...]

    @property
    def recall(self) -> float:
        """Fraction of bilabials that close (1 with none to check)."""
        return self.closed / self.closures if self.closures else 1.0


def check_closures(
    values: NDArray[np.floating],
    segments: Sequence[PhonemeSegment],
    rig: BlendshapeRig,
    rate_hz: float = FEATURE_RATE_HZ,
    lead_s: float = 0.04,
    slack_s: float = 0.02,
    upper: int = FLAME_UPPER_LIP,
    lower: int = FLAME_LOWER_LIP,
) -> ClosureCheck:
    """Do the b, m, p of timed phones close the lips of an animation of them?

    A bilabial closes when the lip gap of the rig driven by ``values`` somewhere in the
    segment (moved ``lead_s`` earlier, as lips lead the sound, and widened by ``slack_s`` on
    each side) is at most the rig's neutral gap plus :data:`CLOSURE_TOLERANCE` of its full
    jaw opening.

    Args:
        values: (T, 51) coefficients; frame k at ``k / rate_hz`` s.
        segments: the timed phones the animation says (ARPAbet classes).
        rig: the face rig.
        rate_hz: frame rate [Hz].
        lead_s: how far the lips lead the sound [s].
        slack_s: timing slack either side of a segment [s].
        upper: upper-lip vertex.
        lower: lower-lip vertex.

    Raises:
        SpeechError: wrong shapes or lip vertices outside the rig.
    """
    gap = mouth_opening(values, rig, upper, lower)
    probe = np.zeros((2, NUM_BLENDSHAPES))
    probe[1, BLENDSHAPE_NAMES.index("jawOpen")] = 1.0
    neutral, wide = mouth_opening(probe, rig, upper, lower)
    limit = neutral + CLOSURE_TOLERANCE * abs(wide - neutral)
    times = np.arange(len(gap)) / rate_hz
    excess = []
    for seg in segments:
        if seg.phoneme not in CLOSURE_PHONES:
            continue
        lo, hi = seg.start - lead_s - slack_s, seg.end - lead_s + slack_s
        inside = (times >= lo) & (times <= hi)
        if not inside.any():  # a segment shorter than a frame: its nearest frame
            inside[np.argmin(np.abs(times - (lo + hi) / 2))] = True
        excess.append(float(gap[inside].min() - neutral) * 1e3)
    closed = sum(e <= (limit - neutral) * 1e3 for e in excess)
    return ClosureCheck(len(excess), closed, neutral * 1e3, limit * 1e3, tuple(excess))
