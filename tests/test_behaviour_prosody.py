"""Prosody: voice activity with self-derived thresholds, YIN F0, pauses, phrases, accents,
questions; causal, chunk-independent; mouth activity without audio."""

from __future__ import annotations

import math

import numpy as np
import pytest
from behaviour_signals import mouth_motion, speechlike

from facekit.behaviour.prosody import (
    MIN_PAUSE_S,
    MouthActivityTracker,
    ProsodyTracker,
    SlidingExtremes,
    track_prosody,
)
from facekit.errors import BehaviourError

PHRASES = [(0.5, 2.5), (3.2, 5.0), (5.8, 8.0)]


def _events(frames, field):  # type: ignore[no-untyped-def]
    return [f.time_s for f in frames if getattr(f, field)]


def test_phrases_and_pauses_follow_the_speech() -> None:
    frames = track_prosody(speechlike(PHRASES))
    starts, ends = _events(frames, "phrase_start"), _events(frames, "phrase_end")
    assert len(starts) == 3 and len(ends) == 3
    for (a, b), start, end in zip(PHRASES, starts, ends, strict=True):
        assert a <= start <= a + 0.15  # onset confirmed within the onset time and a frame
        assert b + MIN_PAUSE_S - 0.05 <= end <= b + MIN_PAUSE_S + 0.1  # causal: known late
    speaking = np.array([f.speaking for f in frames])
    t = np.array([f.time_s for f in frames])
    assert speaking[(t > 1.0) & (t < 2.4)].all() and not speaking[(t > 2.9) & (t < 3.1)].any()


@pytest.mark.parametrize(("gain", "noise"), [(0.02, 1e-5), (0.5, 3e-3), (0.1, 1e-3)])
def test_thresholds_come_from_the_signal_not_constants(gain: float, noise: float) -> None:
    frames = track_prosody(speechlike(PHRASES, gain=gain, noise=noise, seed=3))
    assert len(_events(frames, "phrase_end")) == 3
    assert len(_events(frames, "phrase_start")) == 3


def test_f0_is_measured_by_yin() -> None:
    for f0 in (65.0, 90.0, 140.0, 260.0, 420.0):  # across F0_RANGE_HZ, on the 8 kHz audio
        frames = track_prosody(speechlike([(0.3, 2.0)], f0_hz=f0))
        measured = np.array([f.f0_hz for f in frames if f.voiced and 0.6 < f.time_s < 1.8])
        assert len(measured) > 20
        np.testing.assert_allclose(np.median(measured), f0, rtol=0.01)
    silent = track_prosody(np.zeros(16000, np.float32))
    assert not any(f.voiced or f.voice for f in silent) and all(math.isnan(f.f0_hz) for f in silent)


def test_an_f0_above_the_range_is_never_read_at_its_edge() -> None:
    # 540 Hz: the YIN dip at 1/540 s lies below the shortest lag searched (1/450 s); what is
    # reported is the next period inside the range (270 Hz) or nothing, never the range's edge
    frames = track_prosody(speechlike([(0.3, 2.0)], f0_hz=540.0))
    measured = np.array([f.f0_hz for f in frames if f.voiced and 0.6 < f.time_s < 1.8])
    assert len(measured) > 20
    np.testing.assert_allclose(measured, 270.0, rtol=0.01)


def test_accents_at_f0_peaks_and_a_rising_end_is_a_question() -> None:
    accents = [1.2, 3.9, 6.5]
    frames = track_prosody(speechlike(PHRASES, accents=accents, question_end=True))
    found = [f.time_s for f in frames if f.accent > 0]
    for a in accents:
        assert any(a <= t <= a + 0.15 for t in found), (a, found)
    # the only other peak is the question's final high, where voicing stops at 8.0 s
    assert all(any(a - 0.1 <= t <= a + 0.2 for a in [*accents, 8.0]) for t in found)
    questions = [f.time_s for f in frames if f.question]
    assert questions == [t for t in _events(frames, "phrase_end")][-1:]
    flat = track_prosody(speechlike(PHRASES))
    assert not any(f.question for f in flat)


def test_streaming_is_chunk_independent_and_equals_offline() -> None:
    audio = speechlike(PHRASES, accents=[1.2])
    offline = track_prosody(audio)
    assert len(offline) == math.ceil(len(audio) / 640)
    rng = np.random.default_rng(0)
    tracker = ProsodyTracker()
    streamed = []
    i = 0
    while i < len(audio):
        n = int(rng.integers(1, 2500))
        streamed += tracker.push(audio[i : i + n])
        i += n
    streamed += tracker.finish()
    assert tracker.finish() == []
    assert len(streamed) == len(offline)
    for a, b in zip(streamed, offline, strict=True):
        assert a.time_s == b.time_s and a.voice == b.voice and a.speaking == b.speaking
        assert a.accent == b.accent and a.phrase_end == b.phrase_end
        assert (a.f0_hz == b.f0_hz) or (math.isnan(a.f0_hz) and math.isnan(b.f0_hz))
    # causal: a frame never waits for more than its latency of audio
    assert tracker.latency_s < 0.06


def test_tracker_errors() -> None:
    tracker = ProsodyTracker()
    with pytest.raises(BehaviourError, match="mono"):
        tracker.push(np.zeros((10, 2)))
    with pytest.raises(BehaviourError, match="NaN"):
        tracker.push(np.array([0.0, np.nan]))
    tracker.finish()
    with pytest.raises(BehaviourError, match="finished"):
        tracker.push(np.zeros(10))
    with pytest.raises(BehaviourError, match="divides"):
        ProsodyTracker(rate_hz=30.0)


def test_mouth_activity_infers_speaking_without_audio() -> None:
    values = mouth_motion(PHRASES, 9.0)
    tracker = MouthActivityTracker()
    frames = [tracker.push(v) for v in values]
    assert len(_events(frames, "phrase_start")) == 3 and len(_events(frames, "phrase_end")) == 3
    t = np.array([f.time_s for f in frames])
    speaking = np.array([f.speaking for f in frames])
    assert speaking[(t > 1.0) & (t < 2.4)].all() and not speaking[t > 8.5].any()
    assert not any(f.question for f in frames) and all(math.isnan(f.f0_hz) for f in frames)
    still = MouthActivityTracker()
    assert not any(still.push(np.full(51, 0.2)).speaking for _ in range(100))


def test_sliding_extremes() -> None:
    window = SlidingExtremes(3)
    seen = []
    for v in (5.0, 1.0, 3.0, 4.0, 6.0, 2.0):
        window.push(v)
        seen.append((window.low, window.high))
    assert seen == [(5, 5), (1, 5), (1, 5), (1, 4), (3, 6), (2, 6)]
