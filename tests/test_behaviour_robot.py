"""What the behaviour layer reads from a spec: eye reach, servo speeds, neck range, notices."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from facekit.behaviour.robot import free_face, robot_capabilities

DESIGN = Path(__file__).resolve().parents[1] / "designs" / "default"


@pytest.fixture(scope="module")
def default_spec():  # type: ignore[no-untyped-def]
    if not (DESIGN / "robot.yaml").exists():
        pytest.skip("designs/default not present")
    from facekit.spec import load_spec

    return load_spec(DESIGN)


def test_default_robot(default_spec) -> None:  # type: ignore[no-untyped-def]
    robot = robot_capabilities(default_spec)
    assert robot.notices == () and robot.has_eyes and robot.has_neck
    np.testing.assert_allclose(robot.eye_deg, 25.0, atol=0.5)
    np.testing.assert_allclose(np.degrees(robot.head_range_rad), [[-45, 45], [-25, 25], [-20, 20]])
    assert np.all(robot.blink_close_min_s > 0) and np.all(robot.blink_close_min_s < 0.2)
    # a 10 deg saccade (43 ms on the main sequence) is within the eyeball servos' reach
    assert 0 < 10 * 1.875 * robot.eye_seconds_per_deg < 0.043
    assert robot.eye_pivots[0, 0] > 0 > robot.eye_pivots[1, 0]  # left eye at +x


def test_slower_servos_lengthen_the_minimum_blink(default_spec) -> None:  # type: ignore[no-untyped-def]
    slow = replace(
        default_spec, servo_model=replace(default_spec.servo_model, seconds_per_60deg=1.2)
    )
    fast = robot_capabilities(default_spec).blink_close_min_s
    np.testing.assert_allclose(robot_capabilities(slow).blink_close_min_s, 10 * fast)


def test_a_robot_without_eyes_or_full_neck_says_what_it_leaves_out(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    robot = robot_capabilities(tiny_spec)
    text = "\n".join(robot.notices)
    assert not robot.has_eyes and "no eyeball control points" in text and "head only" in text
    assert robot.has_neck and list(robot.neck_axes) == [True, False, False]
    assert "no neck servo for head pitch, roll" in text
    assert "lacks 16 of the shapes the behaviour layer writes (eyeBlinkLeft" in text
    assert robot.channels.sum() == 3
    no_neck = replace(
        tiny_spec, actuators=tiny_spec.actuators[:3],
        blendshape_commands=tiny_spec.blendshape_commands[:, :3],
    )  # fmt: skip
    assert "no neck servos" in "\n".join(robot_capabilities(no_neck).notices)
    assert not robot_capabilities(no_neck).has_neck


def test_free_face() -> None:
    robot = robot_capabilities(None)
    np.testing.assert_array_equal(robot.eye_deg, free_face().eye_deg)
    assert robot.notices == ()
    assert robot.has_eyes and robot.has_neck and np.all(robot.blink_close_min_s == 0)
