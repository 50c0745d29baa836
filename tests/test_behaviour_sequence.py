"""The behaviour layer over a coefficient sequence: resampling, prosody from the take's audio."""

from __future__ import annotations

import numpy as np
from behaviour_signals import mouth_motion, speechlike

from facekit.behaviour import Behaviour, BehaviourConfig, track_prosody
from facekit.behaviour.sequence import behave_sequence
from facekit.coefficients import CoefficientSequence

PHRASES = [(0.5, 2.5), (3.2, 5.0)]


def test_a_sequence_gets_behaviour_and_a_head_pose() -> None:
    audio = speechlike(PHRASES)
    values = mouth_motion(PHRASES, len(audio) / 16000)
    sequence = CoefficientSequence.from_rate(values, 25.0)
    out = behave_sequence(Behaviour(None, BehaviourConfig(seed=1)), sequence, audio)
    assert out.rate_hz == 25.0 and out.num_frames == sequence.num_frames
    assert out.head_pose is not None and np.std(out.head_pose[:, 0]) > 0.005
    expected = Behaviour(None, BehaviourConfig(seed=1)).apply(values, prosody=track_prosody(audio))
    np.testing.assert_array_equal(out.values, expected.values)


def test_other_rates_are_resampled_to_the_control_rate() -> None:
    values = mouth_motion(PHRASES, 6.0, rate=50.0)
    sequence = CoefficientSequence.from_rate(values, 50.0)
    out = behave_sequence(Behaviour(None), sequence)
    assert out.rate_hz == 25.0 and abs(out.num_frames - len(values) / 2) <= 1
    np.testing.assert_allclose(np.diff(out.time), 0.04)
