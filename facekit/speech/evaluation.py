"""Lip-sync measures: mouth opening through a rig, correlation at the best lag.

Mouth opening is the distance between an upper- and a lower-lip vertex of a face rig driven
by the coefficients (neutral + sum_b c_b * displacement_b); two animations of the same audio
are compared by the Pearson correlation of their mouth openings at the lag that maximises it.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import NUM_BLENDSHAPES
from ..errors import SpeechError
from ..rig.face_rig import FaceRig

#: Upper- and lower-lip centre vertices of the FLAME topology (ABase.obj of flame-arkit).
FLAME_UPPER_LIP = 3546
FLAME_LOWER_LIP = 3504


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
    rig: FaceRig,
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


def best_lag_correlation(
    signal: NDArray[np.floating],
    reference: NDArray[np.floating],
    max_lag: int = 5,
    rate_hz: float = 25.0,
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
