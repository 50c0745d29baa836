"""Causal streaming of the default model: frames, timing, agreement with offline."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.speech.audio import load_audio
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.evaluation import best_lag_correlation
from facekit.speech.streaming import StreamingDefault, paced_blocks, run_stream

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def test_stream_emits_every_frame_once_in_order(speech_dir: Path) -> None:
    audio = load_audio(speech_dir / "song_1.wav")
    seen: list[float] = []
    frames, timings = run_stream(
        StreamingDefault(lookahead_s=0.12), paced_blocks(audio.samples, realtime=False),
        lambda t, c: seen.append(t),
    )  # fmt: skip
    times = [t for t, _ in frames]
    assert np.allclose(times, np.arange(158) / 25)
    assert seen == times
    assert all(c.shape == (51,) and np.all((c >= 0) & (c <= 1)) for _, c in frames)
    assert len(timings) >= 150


def test_stream_follows_offline(speech_dir: Path) -> None:
    samples = load_audio(speech_dir / "jobs_speech_1.wav").samples[: 16000 * 8]
    frames, _ = run_stream(StreamingDefault(), paced_blocks(samples, realtime=False))
    streamed = np.stack([c for _, c in frames])[:, JAW]
    offline = DefaultArticulator().coefficients([samples])[:, JAW]
    # Partial phone hypotheses are revised later offline and the causal filter delays, so
    # the agreement is loose, but the stream must track the same syllables, a little late.
    r = best_lag_correlation(streamed, offline, max_lag=4)
    assert r.correlation > 0.2 and 0 <= r.lag_frames <= 3


def test_lookahead_is_validated() -> None:
    with pytest.raises(SpeechError):
        StreamingDefault(lookahead_s=2.0)
    with pytest.raises(SpeechError):
        StreamingDefault().feed(np.zeros((10, 2), np.float32))


def test_frame_slot_hands_newest_frame_then_stops() -> None:
    from facekit.speech.streaming import FrameSlot

    slot = FrameSlot()
    assert slot.next_frame() is None
    slot.on_frame(0.0, np.zeros(51))
    slot.on_frame(0.04, np.ones(51))
    frame = slot.next_frame()
    assert frame is not None and frame[0] == 1.0 and slot.dropped == 1
    assert slot.next_frame() is None
    slot.end()
    with pytest.raises(StopIteration):
        slot.next_frame()
