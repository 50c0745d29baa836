"""Mouth opening through a rig and best-lag correlation."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.rig.face_rig import FaceRig
from facekit.speech.evaluation import best_lag_correlation, mouth_opening


def _rig() -> FaceRig:
    neutral = np.array([[0, 0.01, 0], [0, -0.01, 0], [1, 0, 0], [0, 0, 1.0]])
    disp = np.zeros((1, 4, 3))
    disp[0, 1, 1] = -0.04  # jawOpen drops the lower lip 40 mm
    return FaceRig(neutral, np.array([[0, 1, 2], [0, 2, 3]]), ("jawOpen",), disp)


def test_mouth_opening_through_rig() -> None:
    coef = np.zeros((3, 51))
    coef[:, BLENDSHAPE_NAMES.index("jawOpen")] = [0, 0.5, 1]
    opening = mouth_opening(coef, _rig(), upper=0, lower=1)
    assert np.allclose(opening, [0.02, 0.04, 0.06])
    with pytest.raises(SpeechError):
        mouth_opening(coef, _rig(), upper=0, lower=9)


def test_best_lag_finds_shift() -> None:
    rng = np.random.default_rng(0)
    ref = np.convolve(rng.standard_normal(300), np.ones(5), "same")
    late = np.roll(ref, 2)
    r = best_lag_correlation(late, ref)
    assert r.lag_frames == 2 and r.correlation > 0.99 and r.lag_s == pytest.approx(0.08)
    assert best_lag_correlation(np.zeros(50), ref[:50]).correlation == 0.0
