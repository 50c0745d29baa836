"""Acoustic articulation features: causal, chunk-independent, level- and colour-invariant."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.errors import SpeechError
from facekit.speech.acoustic import FEATURE_DIM, LOG_FLOOR, LiveNormaliser, articulation_features
from facekit.speech.audio import Audio
from facekit.speech.frontends.mel import MelFrontend


def _syllables(seconds: float = 4.0, rate: int = 16000, seed: int = 0) -> np.ndarray:
    """Buzz vowels with moving formants, 4 per second, quiet gaps, a little noise."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * rate)) / rate
    buzz = sum(np.sin(2 * np.pi * 120 * k * t) * np.exp(-(((120 * k) - 700) / 400) ** 2)
               for k in range(1, 40))  # fmt: skip
    gate = np.clip(np.sin(2 * np.pi * 4 * t), 0, None)
    return (0.3 * buzz * gate + 1e-2 * rng.standard_normal(len(t))).astype(np.float32)


def _log_mel(samples: np.ndarray) -> np.ndarray:
    return MelFrontend(40, LOG_FLOOR).features(Audio(samples, 16000))


def test_shape_and_finite() -> None:
    feats = articulation_features(_log_mel(_syllables()))
    assert feats.shape == (100, FEATURE_DIM) and feats.dtype == np.float32
    assert np.all(np.isfinite(feats))
    relative = feats.reshape(100, 4, 41)[:, :, 40]
    assert relative.max() == pytest.approx(0.0, abs=1e-6) and relative.min() >= -2.0


def test_chunked_equals_whole() -> None:
    log_mel = _log_mel(_syllables())
    whole = articulation_features(log_mel)
    live = LiveNormaliser()
    pieces = [live(log_mel[a:b]) for a, b in ((0, 7), (7, 8), (8, 60), (60, 100))]
    assert np.allclose(np.concatenate(pieces), whole, atol=1e-5)


@pytest.mark.parametrize(("gain", "tolerance"), [(0.5, 1e-4), (0.1, 1e-3), (0.01, 1e-2)])
def test_recording_level_cancels(gain: float, tolerance: float) -> None:
    samples = _syllables()
    samples[:3000] = 0.0  # digital silence first: it must not set the level
    loud = articulation_features(_log_mel(samples))
    quiet = articulation_features(_log_mel(samples * gain))
    assert np.max(np.abs(loud - quiet)) < tolerance


def test_digital_silence_reads_as_the_quietest() -> None:
    feats = articulation_features(_log_mel(np.zeros(8000, np.float32)))
    assert np.all(feats.reshape(len(feats), 4, 41)[:, :, 40] == -2.0)


def test_causal_a_later_change_leaves_earlier_frames() -> None:
    samples = _syllables()
    changed = samples.copy()
    changed[32000:] *= 3.0
    a, b = (articulation_features(_log_mel(x)) for x in (samples, changed))
    assert np.allclose(a[:49], b[:49], atol=1e-6) and not np.allclose(a[52:], b[52:])


def test_bad_shape_is_refused() -> None:
    with pytest.raises(SpeechError, match=r"must be \(T, 160\)"):
        LiveNormaliser()(np.zeros((5, 40)))
