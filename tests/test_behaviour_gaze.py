"""Gaze: target geometry, behind-the-head errors, eyes first then head, fixation intervals,
micro-saccades, and the eyeLook coefficient mapping."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.behaviour.config import GazeConfig
from facekit.behaviour.gaze import (
    MAIN_SEQUENCE_S,
    GazeGenerator,
    eye_look_angles,
    target_angles,
    write_eye_look,
)
from facekit.behaviour.prosody import silent_frame
from facekit.behaviour.robot import free_face
from facekit.errors import BehaviourError

RATE = 25.0
HEAD_RANGE = np.array([[-20.0, 20.0], [-12.0, 12.0]])


def _generator(config: GazeConfig | None = None, seed: int = 0) -> GazeGenerator:
    return GazeGenerator(
        config or GazeConfig(), free_face(), np.random.default_rng(seed), HEAD_RANGE
    )


def test_target_angles_and_vergence() -> None:
    robot = free_face()
    far = target_angles([0.0, 0.03, 100.0], robot)
    np.testing.assert_allclose(far, 0.0, atol=0.05)
    left = target_angles([1.0, 0.03, 1.07], robot)
    assert np.all(left[:, 0] > 40) and np.all(np.abs(left[:, 1]) < 1)
    near = target_angles([0.0, 0.03, 0.3], robot)
    assert near[0, 0] < 0 < near[1, 0]  # both eyes turn in toward the nose
    down = target_angles([0.0, -0.5, 1.0], robot)
    assert np.all(down[:, 1] > 20)  # pitch positive is down


@pytest.mark.parametrize("point", [[0.0, 0.0, -1.0], [0.5, 0.0, 0.0], [0.0, 0.0, 0.09]])
def test_a_target_behind_the_head_is_refused(point) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(BehaviourError, match=r"behind the head.*z >= 0.120 m"):
        target_angles(point, free_face())


@pytest.mark.parametrize("point", [[0.0, 1.0], [np.nan, 0, 1], "ahead", None])
def test_a_malformed_target_is_refused(point) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(BehaviourError, match="3 finite numbers"):
        target_angles(point, free_face())


def test_eyes_move_first_and_the_head_follows() -> None:
    config = GazeConfig(speaking_fixation_s=50.0, silent_fixation_s=50.0, microsaccade_deg=0.0,
                        silent_mutual_probability=1.0)  # fmt: skip
    gaze = _generator(config)
    gaze.set_target(np.array([[30.0, 0.0], [30.0, 0.0]]))
    eyes, heads = [], []
    for k in range(50):
        e, h = gaze.step(k / RATE, silent_frame(k / RATE), np.zeros(2), np.zeros(2))
        eyes.append(e[0, 0])
        heads.append(h[0])
    eyes_arr, heads_arr = np.array(eyes), np.array(heads)
    goal = 30.0 - 15.0 + 0.25 * 15.0  # beyond the eyes' comfort plus a share of the rest
    # the eyes jump to their reach (25 deg less a margin) while the head has barely started
    assert eyes_arr[3] >= 23.7 and heads_arr[3] < 0.25 * goal
    assert heads_arr[-1] == pytest.approx(goal, abs=0.5)
    np.testing.assert_allclose(
        eyes_arr[10:] + heads_arr[10:], 30.0, atol=0.6
    )  # gaze stays on target
    assert np.all(np.diff(heads_arr) >= -1e-9)  # the head turns smoothly, without overshoot


def test_the_eyes_compensate_the_heads_own_motion() -> None:
    config = GazeConfig(speaking_fixation_s=50.0, silent_fixation_s=50.0, microsaccade_deg=0.0)
    gaze = _generator(config)
    nod = np.array([0.0, 3.0])
    _ = [gaze.step(k / RATE, silent_frame(k / RATE), np.zeros(2), np.zeros(2)) for k in range(40)]
    still, _ = gaze.step(40 / RATE, silent_frame(40 / RATE), np.zeros(2), np.zeros(2))
    moved, _ = gaze.step(41 / RATE, silent_frame(41 / RATE), nod, np.zeros(2))
    np.testing.assert_allclose(moved - still, np.tile(-nod, (2, 1)), atol=0.2)


def test_fixations_and_micro_saccades_follow_the_literature() -> None:
    gaze = _generator(seed=4)
    starts, sizes = [], []
    original = gaze._saccade

    def record(t, to):  # type: ignore[no-untyped-def]
        current = gaze._gaze(t)
        starts.append(t)
        sizes.append(float(np.max(np.hypot(*(to - current).T))))
        original(t, to)

    gaze._saccade = record  # type: ignore[method-assign]
    for k in range(int(600 * RATE)):
        gaze.step(k / RATE, silent_frame(k / RATE), np.zeros(2), np.zeros(2))
    sizes_arr, starts_arr = np.array(sizes), np.array(starts)
    big = sizes_arr > 1.0
    intervals = np.diff(starts_arr[big])
    assert 0.5 <= np.median(intervals) <= 3.0
    assert np.mean((intervals >= 0.3) & (intervals <= 4.0)) > 0.75
    micro = sizes_arr[~big]
    assert len(micro) > 100 and micro.max() <= 1.0 + 1e-9 and 0.1 < np.median(micro) < 0.8
    # glances lie within 15 deg of the listener; most saccades are that small (Bahill 1975)
    assert np.mean(sizes_arr[big] <= GazeConfig().max_amplitude_deg + 1.0) > 0.85
    assert MAIN_SEQUENCE_S == (0.021, 0.0022)


def test_eye_look_round_trip() -> None:
    robot = free_face()
    angles = np.array([[12.0, -5.0], [-7.5, 9.0]])
    values = np.zeros(51)
    write_eye_look(values, angles, robot)
    np.testing.assert_allclose(eye_look_angles(values, robot), angles)
    write_eye_look(values, np.array([[90.0, 0.0], [0.0, -90.0]]), robot)
    assert values.max() == 1.0  # saturates at weight 1
