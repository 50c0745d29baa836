"""Blinks: rates by speaking state, log-normal intervals, placement at phrase ends, shape,
double blinks, left/right jitter, and stretching to a slow eyelid servo."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from facekit.behaviour.blinks import BlinkGenerator, blink_timing
from facekit.behaviour.config import BlinkConfig
from facekit.behaviour.prosody import silent_frame
from facekit.behaviour.robot import free_face

RATE = 25.0


def _run(config: BlinkConfig, seconds: float, prosody, seed: int = 0, robot=None):  # type: ignore[no-untyped-def]
    generator = BlinkGenerator(config, robot or free_face(), np.random.default_rng(seed))
    frames = int(seconds * RATE)
    return generator, np.array([generator.step(k / RATE, prosody(k / RATE)) for k in range(frames)])


def _onsets(closure: np.ndarray) -> np.ndarray:
    above = closure > 0.01
    return np.nonzero(above[1:] & ~above[:-1])[0] + 1


def test_rate_rises_in_speech_and_intervals_are_right_skewed() -> None:
    config = BlinkConfig(double_probability=0.0)
    minutes = 20.0
    _, silent = _run(config, 60 * minutes, silent_frame)
    _, talking = _run(config, 60 * minutes, lambda t: silent_frame(t)._replace(speaking=True))
    silent_rate = len(_onsets(silent[:, 0])) / minutes
    talking_rate = len(_onsets(talking[:, 0])) / minutes
    assert silent_rate == pytest.approx(config.silent_rate_per_min, rel=0.2)
    assert talking_rate == pytest.approx(config.speaking_rate_per_min, rel=0.2)
    intervals = np.diff(_onsets(silent[:, 0])) / RATE
    assert intervals.min() >= config.min_interval_s - 1e-9
    assert np.mean(intervals) > np.median(intervals)  # log-normal: right-skewed
    assert 0.4 < np.std(intervals) / np.mean(intervals) < 1.2


def test_blinks_close_fully_and_close_faster_than_they_open() -> None:
    _, closure = _run(BlinkConfig(double_probability=0.0), 120, silent_frame, seed=2)
    onsets = _onsets(closure[:, 0])
    assert len(onsets) > 10
    for k in onsets:
        window = closure[k : k + 12, 0]
        peak = int(np.argmax(window))
        assert window[peak] >= 0.97
        closing = peak  # frames from onset to fully closed
        opening = int(np.argmax(window[peak:] < 0.01))  # frames from closed to open
        assert closing < opening
    timing = blink_timing(BlinkConfig(), free_face())
    assert timing.close_s < timing.open_s and timing.closed_s >= 1 / RATE


def test_blinks_gather_at_phrase_ends() -> None:
    def prosody(t: float):  # type: ignore[no-untyped-def]
        phase = t % 3.0  # a phrase end every 3 s, speaking in between
        return silent_frame(t)._replace(speaking=phase > 0.2, phrase_end=abs(phase - 0.2) < 0.02)

    _, closure = _run(BlinkConfig(double_probability=0.0), 600, prosody, seed=5)
    onsets = _onsets(closure[:, 0]) / RATE
    near = np.mean([(t % 3.0) <= 0.5 for t in onsets])
    assert near > 0.6  # by chance alone it would be 1/6
    assert 10 < len(onsets) / 10 < 30


def test_double_blinks_and_left_right_jitter() -> None:
    generator, closure = _run(BlinkConfig(double_probability=1.0), 60, silent_frame, seed=1)
    onsets = _onsets(closure[:, 0])
    closed = closure[:, 0] >= 0.97
    closures = np.nonzero(closed[1:] & ~closed[:-1])[0] + 1
    assert len(onsets) > 5 and len(closures) == 2 * len(onsets)  # each blink closes twice
    assert generator.count == len(closures)
    _, closure = _run(BlinkConfig(jitter_s=0.01), 120, silent_frame, seed=3)
    differs = np.abs(closure[:, 0] - closure[:, 1])
    assert differs.max() > 0.01  # the eyes are not locked together ...
    assert np.all(np.abs(_onsets(closure[:, 0]) - _onsets(closure[:, 1])) <= 1)  # ... but close


def test_slow_eyelid_servo_stretches_the_blink(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    robot = replace(free_face(), blink_close_min_s=np.array([0.3, 0.25]))
    timing = blink_timing(BlinkConfig(), robot)
    assert timing.stretched and timing.close_s == pytest.approx(0.3)
    assert timing.open_s >= 1.8 * timing.close_s
    _, closure = _run(BlinkConfig(), 60, silent_frame, robot=robot)
    steps = np.abs(np.diff(closure[:, 0]))
    # the fastest per-tick change stays within what a 0.3 s raised-cosine closing allows
    assert steps.max() <= np.pi / 2 * (1 / RATE) / 0.3 + 1e-9
    assert closure[:, 0].max() >= 0.97  # stretched, not clipped: every blink still closes
