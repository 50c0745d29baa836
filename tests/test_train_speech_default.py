"""scripts/train_speech_default.py: the lip-closure target the default model learns."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

from train_speech_default import closure_target

from facekit.speech.coarticulation import CoarticulationParams
from facekit.speech.frontends.phonemes import PhonemeSegment


def test_closure_target_covers_bilabials_moved_by_the_lip_lead() -> None:
    params = CoarticulationParams(anticipation_s=0.04)
    phones = [
        PhonemeSegment("AA", 0.0, 0.22), PhonemeSegment("M", 0.22, 0.30),
        PhonemeSegment("AA", 0.30, 0.50), PhonemeSegment("T", 0.50, 0.58),
        PhonemeSegment("P", 0.58, 0.60),
    ]  # fmt: skip
    target = closure_target(phones, 20, params)
    assert target.shape == (20,)
    # /m/ closes 0.18-0.26 s: frame 5 (0.18-0.22 s) and frame 6 (0.22-0.26 s) fully, nothing
    # else of it; /t/ never; the 20 ms /p/ (0.54-0.56 s) half of frame 14 (0.54-0.58 s).
    assert np.allclose(target[5:7], 1.0) and target[4] == 0 and target[7] == 0
    assert np.isclose(target[14], 0.5) and target[12:14].sum() == 0 and target[15:].sum() == 0
    assert closure_target([], 3, params).tolist() == [0.0, 0.0, 0.0]
