"""Mouth opening through a rig and best-lag correlation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.rig.face_rig import FaceRig
from facekit.speech.evaluation import (
    best_lag_correlation,
    compare_lip_sync,
    mouth_opening,
    pearson,
)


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
    with pytest.raises(SpeechError, match=r"lip vertex 9 outside the rig's 0\.\.3"):
        mouth_opening(coef, _rig(), upper=0, lower=9)


def test_best_lag_finds_shift() -> None:
    rng = np.random.default_rng(0)
    ref = np.convolve(rng.standard_normal(300), np.ones(5), "same")
    late = np.roll(ref, 2)
    r = best_lag_correlation(late, ref)
    assert r.lag_frames == 2 and r.correlation > 0.99 and r.lag_s == pytest.approx(0.08)
    assert best_lag_correlation(np.zeros(50), ref[:50]).correlation == 0.0


def _jaw(track: np.ndarray) -> np.ndarray:
    coef = np.zeros((len(track), 51))
    coef[:, BLENDSHAPE_NAMES.index("jawOpen")] = track
    return coef


def test_compare_lip_sync_scores_a_late_smaller_animation() -> None:
    t = np.arange(200) / 25.0
    reference = 0.5 + 0.5 * np.sin(2 * np.pi * 3.0 * t)
    late_small = 0.5 * np.roll(reference, 2)  # 80 ms late, half as open
    score = compare_lip_sync(_jaw(late_small), _jaw(reference[:190]), _rig(), upper=0, lower=1)
    assert score.frames == 190
    assert score.best.lag_frames == 2 and score.best.lag_s == pytest.approx(0.08)
    assert score.best.correlation > 0.99
    assert score.opening_r < score.best.correlation
    assert score.jaw_open_r == pytest.approx(score.opening_r)  # opening is linear in jawOpen
    assert score.rest_mm == pytest.approx(20.0)  # the rig's lips are 20 mm apart at rest
    assert score.reference_median_mm == pytest.approx(20 + 40 * np.median(reference[:190]))
    assert score.median_mm == pytest.approx(20 + 40 * np.median(late_small[:190]))
    assert score.p95_mm < score.reference_p95_mm


def test_compare_lip_sync_refuses_bad_input() -> None:
    LIPS = {"upper": 0, "lower": 1}
    ok = _jaw(np.linspace(0, 1, 50))
    with pytest.raises(SpeechError, match=r"coefficients must be \(T, 51\)"):
        compare_lip_sync(ok[:, :50], ok, _rig(), **LIPS)
    with pytest.raises(SpeechError, match="too short for lags up to 5"):
        compare_lip_sync(ok[:10], ok, _rig(), **LIPS)
    with pytest.raises(SpeechError, match="rate_hz must be a positive"):
        compare_lip_sync(ok, ok, _rig(), rate_hz=0.0, **LIPS)
    with pytest.raises(SpeechError, match="max_lag_s must be >= 0"):
        compare_lip_sync(ok, ok, _rig(), max_lag_s=-1.0, **LIPS)
    with pytest.raises(SpeechError, match="lip vertex 7 outside"):
        compare_lip_sync(ok, ok, _rig(), upper=7, lower=1)
    with pytest.raises(SpeechError, match="two \\(T,\\) arrays of one length"):
        pearson(np.zeros(3), np.zeros(4))
    assert pearson(np.zeros(5), np.arange(5.0)) == 0.0


def test_compare_lip_sync_on_the_flame_rig(flame_rig_dir: Path, speech_dir: Path) -> None:
    from facekit.coefficients import read_coefficients
    from facekit.rig.loading import load_rig

    rig = load_rig(flame_rig_dir)
    paper = read_coefficients(speech_dir / "song_1.openroboexp.txt").values
    score = compare_lip_sync(paper, paper, rig)
    assert score.opening_r == pytest.approx(1.0) and score.best.lag_frames == 0
    assert 0 < score.rest_mm < score.median_mm < score.p95_mm  # FLAME's lips part when speaking
    assert score.median_mm == score.reference_median_mm
