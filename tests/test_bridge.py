"""The live bridge: a stream of frames on its own thread -> the player at the control rate."""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SafetyError, SpeechError
from facekit.io.backends import SimBackend
from facekit.runtime.bridge import FrameSlot, stream_to_robot
from facekit.runtime.playback import Player

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def test_frame_slot_hands_newest_frame_then_stops() -> None:
    slot = FrameSlot()
    assert slot.next_frame() is None
    slot.on_frame(0.0, np.zeros(51))
    slot.put(np.ones(51))
    frame = slot.next_frame()
    assert frame is not None and frame[0] == 1.0 and slot.dropped == 1 and slot.delivered == 1
    assert slot.next_frame() is None
    slot.end()
    with pytest.raises(StopIteration):
        slot.next_frame()


def paced(count: int, *, value: float = 0.6, fail_at: int | None = None) -> Iterator[object]:
    for k in range(count):
        if k == fail_at:
            raise SpeechError("microphone unplugged")
        frame = np.zeros(51)
        frame[JAW] = value
        time.sleep(0.04)
        yield (k * 0.04, frame) if k % 2 else frame  # both shapes producers use


def test_a_stream_drives_the_robot_from_neutral_to_neutral(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    backend = SimBackend(tiny_spec)
    report = stream_to_robot(Player(tiny_spec, backend, settle_s=0.0), paced(12))
    assert report.produced == 12
    assert report.delivered + report.dropped == 12 and report.delivered >= 6
    assert report.playback.frames >= report.delivered
    commands = backend.commands
    assert np.abs(commands).max() > 0.01  # the jaw moved
    np.testing.assert_allclose(commands[-1], 0.0, atol=1e-12)  # and came back to neutral
    limits = tiny_spec.command_limits
    assert np.all(commands >= limits[:, 0] - 1e-12) and np.all(commands <= limits[:, 1] + 1e-12)


def test_a_failing_producer_is_raised_after_neutral(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    backend = SimBackend(tiny_spec)
    with pytest.raises(SpeechError, match="microphone unplugged"):
        stream_to_robot(Player(tiny_spec, backend, settle_s=0.0), paced(20, fail_at=5))
    np.testing.assert_allclose(backend.commands[-1], 0.0, atol=1e-12)


def test_bad_frames_are_refused_by_the_players_guard(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    backend = SimBackend(tiny_spec)
    with pytest.raises(SafetyError, match="jawOpen"):
        stream_to_robot(Player(tiny_spec, backend, settle_s=0.0), paced(5, value=np.nan))
    np.testing.assert_allclose(backend.commands[-1], 0.0, atol=1e-12)


def test_frames_with_a_head_pose_turn_the_neck(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    def with_head(count: int) -> Iterator[object]:
        for k in range(count):
            time.sleep(0.04)
            yield k * 0.04, np.zeros(51), np.array([0.2, 0.0, 0.0])  # yaw 0.2 rad

    slot = FrameSlot()
    slot.put(np.zeros(51), np.array([0.1, 0.0, 0.0]))
    values, head = slot.next_frame()  # type: ignore[misc]
    assert values.shape == (51,) and head[0] == 0.1
    backend = SimBackend(tiny_spec)
    stream_to_robot(Player(tiny_spec, backend, settle_s=0.0), with_head(12))
    neck = [a.module for a in tiny_spec.actuators].index("neck")
    yaw_per_unit = tiny_spec.actuators[neck].pose_per_unit[1]
    assert backend.commands[:, neck].max() == pytest.approx(0.2 / yaw_per_unit, rel=1e-6)
    np.testing.assert_allclose(backend.commands[-1], 0.0, atol=1e-12)
