"""Acoustic opening cues: formant and loudness above the noise floor, reliability, causality."""

from __future__ import annotations

from importlib import resources

import numpy as np
import pytest

from facekit.errors import SpeechError
from facekit.speech.acoustic import LOG_FLOOR, NUM_BANDS
from facekit.speech.audio import Audio, load_audio
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.frontends.mel import MelFrontend
from facekit.speech.opening_cues import (
    OpeningCueParams,
    OpeningCues,
    band_centres_hz,
    opening_direction,
)
from facekit.speech.visemes import OPENING

RATE = 16000


def _log_mel(samples: np.ndarray) -> np.ndarray:
    return MelFrontend(NUM_BANDS, LOG_FLOOR).features(Audio(samples.astype(np.float32), RATE))


def _vowel(f1_hz: float, seconds: float, rng: np.random.Generator) -> np.ndarray:
    """A 120 Hz harmonic voice with one resonance at ``f1_hz`` (and a fixed one at 2.2 kHz)."""
    t = np.arange(int(seconds * RATE)) / RATE
    out = np.zeros_like(t)
    for k in range(1, 60):
        f = 120.0 * k
        gain = 1 / (1 + ((f - f1_hz) / 90) ** 2) + 0.3 / (1 + ((f - 2200) / 150) ** 2)
        out += gain * np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
    return out / np.sqrt(np.mean(out**2)) * 0.1


def _hello() -> np.ndarray:
    with resources.as_file(resources.files("facekit") / "data" / "speech_hello.wav") as path:
        return load_audio(path).samples


def test_params_are_checked() -> None:
    with pytest.raises(SpeechError, match="formant_weight must be a finite number >= 0"):
        OpeningCueParams(formant_weight=-1)
    with pytest.raises(SpeechError, match=r"loudness_band_hz must be \(low, high\)"):
        OpeningCueParams(loudness_band_hz=(3000.0, 2000.0))
    with pytest.raises(SpeechError, match="holds no mel band centre"):
        OpeningCueParams(formant_band_hz=(1000.0, 1001.0))
    with pytest.raises(SpeechError, match="time_s must be a finite number > 0"):
        OpeningCueParams(time_s=0)
    with pytest.raises(SpeechError, match=r"min_confidence must lie in \(0, 1\]"):
        OpeningCueParams(min_confidence=0)
    with pytest.raises(SpeechError, match="snr_range_db must be"):
        OpeningCueParams(snr_range_db=(30.0, 30.0))


def test_bad_frames_are_refused() -> None:
    cues = OpeningCues()
    with pytest.raises(SpeechError, match=r"log-mel frames must be \(n, 160\)"):
        cues.push(np.zeros((3, 40)))
    cues.push(np.zeros((2, 160)))
    with pytest.raises(SpeechError, match=r"values must be \(n, 51\)"):
        cues.apply(np.zeros((2, 52)))
    with pytest.raises(SpeechError, match="3 frames to open but only 2 frames of audio pushed"):
        cues.apply(np.zeros((3, 51)))


def test_direction_and_bands() -> None:
    direction = opening_direction()
    assert np.count_nonzero(direction) == len(OPENING) and direction.max() == max(OPENING.values())
    centres = band_centres_hz()
    assert centres.shape == (NUM_BANDS,) and np.all(np.diff(centres) > 0)
    assert 60 < centres[0] < 200 and 6500 < centres[-1] < 7600


def test_a_higher_first_formant_opens_the_mouth_at_equal_loudness() -> None:
    rng = np.random.default_rng(0)
    # Alternating closed-ish (F1 300 Hz) and open (F1 750 Hz) vowels, equally loud, 0.3 s each
    # and 0.1 s apart (a quiet room between them: 60 dB below the voice).
    pieces = [
        np.concatenate([_vowel(300.0 if i % 2 else 750.0, 0.3, rng), rng.normal(0, 1e-4, 1600)])
        for i in range(20)
    ]
    log_mel = _log_mel(np.concatenate(pieces))
    # The network's frames: some openness that moves (its spread scales the cue), unrelated to
    # the vowels.
    values = np.zeros((len(log_mel), 51))
    values[:, opening_direction() > 0] = 0.3 + 0.1 * np.sin(np.arange(len(log_mel)) / 3.0)[:, None]
    cues = OpeningCues(OpeningCueParams(loudness_weight=0.0))
    cues.push(log_mel)
    out = cues.apply(values)
    term = (out - values) @ opening_direction()
    frame = np.arange(len(log_mel)) / 25.0
    middle = (frame % 0.4 > 0.08) & (frame % 0.4 < 0.24) & (frame > 2.0)  # after the first 2 s
    is_open = (frame // 0.4) % 2 == 0
    assert term[middle & is_open].mean() > 0 > term[middle & ~is_open].mean()
    assert np.all((out >= 0) & (out <= 1))


def test_steady_noise_is_not_speech() -> None:
    rng = np.random.default_rng(1)
    voice = np.concatenate([_vowel(700.0, 0.3, rng) * (i % 2) for i in range(30)])
    noisy = voice + rng.normal(0, 0.03, len(voice))
    cues = OpeningCues()
    cues.push(_log_mel(noisy))
    loudness, _, snr, active = cues.queued.take(cues.pending)
    frame = np.arange(len(loudness)) / 25.0
    pause = ((frame // 0.3) % 2 == 0) & (frame % 0.3 > 0.1) & (frame > 3.0)
    speech = ((frame // 0.3) % 2 == 1) & (frame % 0.3 > 0.1) & (frame > 3.0)
    # Above the noise floor the pauses are near silent, and their formant counts little.
    assert np.median(loudness[pause]) < 0.2 * np.median(loudness[speech])
    assert np.median(snr[pause]) < 1.0 < np.median(snr[speech])
    assert active.all()


def test_a_noisy_recording_leaves_the_network_alone() -> None:
    rng = np.random.default_rng(3)
    clean = _hello()
    values = DefaultArticulator(cues=None).coefficients([clean])
    moved = []
    for noise in (0.0, 0.3, 2.0):  # white noise at 0.3 and 2 times the voice's RMS
        audio = clean + rng.normal(0, noise * np.std(clean), len(clean)).astype(np.float32)
        cues = OpeningCues()
        cues.push(_log_mel(audio))
        moved.append(np.abs(cues.apply(values) - values).max())
    # The cues' term shrinks with the recording's SNR and is gone when noise buries the voice.
    assert moved[0] > moved[1] > 0 and moved[0] > 0.05 and moved[2] == 0


def test_a_network_that_barely_moves_gets_more_of_the_cues() -> None:
    log_mel = _log_mel(_hello())
    rng = np.random.default_rng(2)
    moving = np.clip(0.1 * rng.standard_normal(len(log_mel)), -0.2, 0.2)
    terms = []
    for amplitude in (1.0, 0.1):  # the same shape, ten times less motion
        values = np.zeros((len(log_mel), 51))
        values[:, opening_direction() > 0] = (0.5 + amplitude * moving)[:, None]
        cues = OpeningCues()
        cues.push(log_mel)
        terms.append(((cues.apply(values) - values) @ opening_direction())[40:] / amplitude)
    # Relative to its own spread, the still network is opened 1 / min_confidence times as much.
    ratio = np.median(np.abs(terms[1])) / np.median(np.abs(terms[0]))
    assert ratio == pytest.approx(1 / OpeningCueParams().min_confidence, rel=0.2)


def test_chunks_give_the_whole_recording() -> None:
    log_mel = _log_mel(_hello())
    values = DefaultArticulator(cues=None).coefficients([_hello()])
    whole = OpeningCues()
    whole.push(log_mel)
    expected = whole.apply(values)
    pieces = OpeningCues()
    out: list[np.ndarray] = []
    for a, b in ((0, 1), (1, 4), (4, 60), (60, len(log_mel))):
        pieces.push(log_mel[a:b])
        done = sum(len(o) for o in out)
        out.append(pieces.apply(values[done : max(done, b - 3)]))  # frames lag the audio
    out.append(pieces.apply(values[sum(len(o) for o in out) :]))
    assert np.allclose(np.concatenate(out), expected, atol=1e-9)
    assert pieces.pending == 0
