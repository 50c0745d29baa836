"""The behaviour layer on a stream: prosody tapped from the audio chunks, the same frames as
offline."""

from __future__ import annotations

import numpy as np
from behaviour_signals import mouth_motion, speechlike

from facekit.behaviour import Behaviour, BehaviourConfig, track_prosody
from facekit.behaviour.stream import BehaviourStream

PHRASES = [(0.5, 2.5), (3.2, 5.0)]


def test_streamed_frames_equal_offline_with_enough_look_ahead() -> None:
    audio = speechlike(PHRASES, accents=[1.2])
    prosody = track_prosody(audio)
    values = mouth_motion(PHRASES, len(prosody) / 25.0)
    offline = Behaviour(None, BehaviourConfig(seed=2)).apply(values, prosody=prosody)
    stream = BehaviourStream(Behaviour(None, BehaviourConfig(seed=2)))
    chunk, lookahead = 640, 0.12  # 40 ms chunks, a speech model's 120 ms look-ahead
    blocks = ((0.0, audio[i : i + chunk]) for i in range(0, len(audio), chunk))
    produced, arrived = [], 0
    for _, piece in stream.tap(blocks):
        arrived += len(piece)
        while len(produced) < len(values) and len(produced) / 25.0 + lookahead <= arrived / 16000:
            k = len(produced)
            produced.append(stream.frame(k / 25.0, values[k]))
    stream.tracker.finish()
    for k in range(len(produced)):
        np.testing.assert_array_equal(produced[k].values, offline.values[k])
        np.testing.assert_array_equal(produced[k].head_pose, offline.head_pose[k])
    assert len(produced) > 0.9 * len(values)


def test_a_frame_before_its_prosody_never_waits() -> None:
    stream = BehaviourStream(Behaviour(None))
    frame = stream.frame(0.0, np.zeros(51))  # no audio yet: silence
    assert frame.values.shape == (51,)
    stream.push_audio(speechlike([(0.0, 1.0)], total_s=0.5))
    later = stream.frame(2.0, np.zeros(51))  # far ahead of the audio: the newest prosody
    assert later.values.shape == (51,)
