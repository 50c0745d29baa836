"""The Behaviour object: step == apply, seeds, pass-through, idle, degradation, live API,
errors, and the safety test (every servo command inside its limits with behaviour on)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from behaviour_signals import mouth_motion, speechlike

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.behaviour import (
    Behaviour,
    BehaviourConfig,
    BehaviourFrame,
    EmotionEvent,
    EmotionTimeline,
    track_prosody,
)
from facekit.behaviour.config import HeadConfig
from facekit.errors import BehaviourError, InvalidChoiceError

C = {n: i for i, n in enumerate(BLENDSHAPE_NAMES)}
DESIGN = Path(__file__).resolve().parents[1] / "designs" / "default"
PHRASES = [(0.5, 2.5), (3.2, 5.0), (5.8, 8.0)]
WRITTEN = {
    "eyeBlinkLeft", "eyeBlinkRight", "eyeSquintLeft", "eyeSquintRight", "browInnerUp",
    "browOuterUpLeft", "browOuterUpRight", "noseSneerLeft", "noseSneerRight",
    *(n for n in BLENDSHAPE_NAMES if n.startswith("eyeLook")),
}  # fmt: skip


@pytest.fixture(scope="module")
def default_spec():  # type: ignore[no-untyped-def]
    if not (DESIGN / "robot.yaml").exists():
        pytest.skip("designs/default not present")
    from facekit.spec import load_spec

    return load_spec(DESIGN)


@pytest.fixture(scope="module")
def speech():  # type: ignore[no-untyped-def]
    prosody = track_prosody(speechlike(PHRASES, accents=[1.2, 4.0]))
    return mouth_motion(PHRASES, len(prosody) / 25.0), prosody


def test_step_and_apply_give_identical_frames(default_spec, speech) -> None:  # type: ignore[no-untyped-def]
    values, prosody = speech
    for frames in (prosody, None):
        layer = Behaviour(default_spec, emotion=("happy", 0.5))
        track = layer.apply(values, prosody=frames)
        layer.reset()
        for k in range(len(values)):
            step = layer.step(values[k], None if frames is None else frames[k])
            np.testing.assert_array_equal(step.values, track.values[k])
            np.testing.assert_array_equal(step.head_pose, track.head_pose[k])
            assert track.eye_pose is not None and step.eye_pose is not None
            np.testing.assert_array_equal(step.eye_pose, track.eye_pose[k])


def test_a_seed_repeats_exactly_and_seeds_differ(default_spec, speech) -> None:  # type: ignore[no-untyped-def]
    values, prosody = speech
    first = Behaviour(default_spec, BehaviourConfig(seed=7)).apply(values, prosody=prosody)
    again = Behaviour(default_spec, BehaviourConfig(seed=7)).apply(values, prosody=prosody)
    other = Behaviour(default_spec, BehaviourConfig(seed=8)).apply(values, prosody=prosody)
    np.testing.assert_array_equal(first.values, again.values)
    np.testing.assert_array_equal(first.head_pose, again.head_pose)
    assert not np.array_equal(first.values, other.values)
    # switching one gesture off leaves the others' random timing as it was
    no_head = Behaviour(default_spec, BehaviourConfig(seed=7, head=HeadConfig(enabled=False)))
    blinks = no_head.apply(values, prosody=prosody).values[:, C["eyeBlinkLeft"]]
    np.testing.assert_array_equal(blinks, first.values[:, C["eyeBlinkLeft"]])


def test_off_is_the_identity_and_unwritten_channels_pass_bit_for_bit(default_spec, speech) -> None:  # type: ignore[no-untyped-def]
    values, prosody = speech
    rng = np.random.default_rng(0)
    noisy = np.clip(values + rng.uniform(0, 0.3, values.shape), 0, 1.2)  # overshoot kept as is
    head = rng.normal(0, 0.05, (len(values), 3))
    off = Behaviour(default_spec, BehaviourConfig.none()).apply(noisy, head, prosody=prosody)
    np.testing.assert_array_equal(off.values, noisy)
    np.testing.assert_array_equal(off.head_pose, head)
    assert off.eye_pose is None
    on = Behaviour(default_spec).apply(noisy, head, prosody=prosody)
    for name in BLENDSHAPE_NAMES:
        if name not in WRITTEN:
            np.testing.assert_array_equal(on.values[:, C[name]], noisy[:, C[name]], err_msg=name)


def test_an_input_blink_is_kept(default_spec) -> None:  # type: ignore[no-untyped-def]
    values = np.zeros((100, 51))
    values[40:45, C["eyeBlinkLeft"]] = values[40:45, C["eyeBlinkRight"]] = 1.0
    out = Behaviour(default_spec).apply(values).values
    assert np.all(out[40:45, C["eyeBlinkLeft"]] == 1.0) and np.all(
        out[40:45, C["eyeBlinkRight"]] == 1.0
    )
    assert np.all(out[:, C["eyeBlinkLeft"]] >= values[:, C["eyeBlinkLeft"]])


def test_idle_never_freezes_and_never_drifts(default_spec) -> None:  # type: ignore[no-untyped-def]
    minutes = 5
    values = np.zeros((int(minutes * 60 * 25), 51))
    layer = Behaviour(default_spec, BehaviourConfig(seed=3))
    track = layer.apply(values)
    changes = np.abs(np.diff(np.hstack([track.values, track.head_pose]), axis=0)).max(axis=1)
    still = 0
    longest = 0
    for moved in changes > 1e-6:
        still = 0 if moved else still + 1
        longest = max(longest, still)
    assert longest < 25  # never a whole second without motion
    head = np.degrees(track.head_pose)
    fraction = BehaviourConfig().head.range_fraction
    reach = np.degrees(layer.robot.head_range_rad[:, 1]) * fraction
    assert np.all(np.abs(head) < reach)
    for minute in range(minutes):
        part = head[minute * 1500 : (minute + 1) * 1500]
        assert np.all(np.abs(part.mean(axis=0)) < 0.35 * reach)  # mean-reverting, no drift
    blinks_per_min = layer.blink_count / minutes
    assert 6 < blinks_per_min < 20 and layer.saccade_count > minutes * 20


def test_head_stays_inside_the_neck_and_its_speed(default_spec, speech) -> None:  # type: ignore[no-untyped-def]
    values, prosody = speech
    slow = replace(
        default_spec, servo_model=replace(default_spec.servo_model, seconds_per_60deg=2.0)
    )
    layer = Behaviour(slow, emotion=("surprised", 1.0))
    layer.set_gaze_target([0.6, 0.0, 0.5])  # far to the left: the head must follow
    track = layer.apply(values, prosody=prosody)
    bounds = layer.robot.head_range_rad
    assert np.all(track.head_pose >= bounds[:, 0]) and np.all(track.head_pose <= bounds[:, 1])
    steps = np.abs(np.diff(np.vstack([np.zeros(3), track.head_pose]), axis=0))
    assert np.all(steps <= layer.robot.head_step_rad + 1e-12)
    assert track.head_pose[-1, 0] > np.radians(10)  # turned toward the target, slowly


def test_a_robot_without_eyes_and_neck_degrades_and_says_so_once(tiny_spec, speech) -> None:  # type: ignore[no-untyped-def]
    values, prosody = speech
    heard: list[str] = []
    layer = Behaviour(tiny_spec, on_notice=heard.append)
    assert len(heard) == len(layer.notices) == 3
    track = layer.apply(values, np.zeros((len(values), 3)), prosody=prosody)
    layer.apply(values, prosody=prosody)
    assert len(heard) == 3  # said once, at construction
    lacking = [C[n] for n in BLENDSHAPE_NAMES if n not in tiny_spec.blendshape_names]
    np.testing.assert_array_equal(track.values[:, lacking], values[:, lacking])  # nothing it lacks
    assert track.eye_pose is None
    assert np.all(track.head_pose[:, 1:] == 0.0) and np.std(track.head_pose[:, 0]) > 0.005
    no_neck = replace(
        tiny_spec, actuators=tiny_spec.actuators[:3],
        blendshape_commands=tiny_spec.blendshape_commands[:, :3],
    )  # fmt: skip
    head = np.full((len(values), 3), 0.01)
    passed = Behaviour(no_neck).apply(values, head, prosody=prosody).head_pose
    np.testing.assert_array_equal(passed, head)


def test_live_emotion_and_timeline(default_spec) -> None:  # type: ignore[no-untyped-def]
    values = np.zeros((150, 51))
    layer = Behaviour(default_spec, BehaviourConfig(seed=1))
    smiles = []
    for k in range(150):
        if k == 25:
            layer.set_emotion("happy", 0.8, ramp_s=0.4)
        smiles.append(layer.step(values[k]).values[C["mouthSmileLeft"]])
    assert smiles[24] == 0.0 and 0.0 < smiles[30] < smiles[40] and smiles[60] == pytest.approx(0.56)
    assert layer.emotion_mix["happy"] == pytest.approx(0.8)
    timeline = EmotionTimeline(
        (EmotionEvent(1.0, "sad", 1.0, 0.0), EmotionEvent(3.0, "neutral", 0.0, 0.5))
    )
    track = Behaviour(default_spec, timeline=timeline).apply(values).values
    frown = track[:, C["mouthFrownLeft"]]
    assert frown[24] == 0.0 and frown[26] == pytest.approx(0.55) and frown[100] == 0.0
    va = Behaviour(default_spec)
    va.set_valence_arousal(0.8, 0.3, ramp_s=0.0)
    assert va.step(values[0]).values[C["mouthSmileLeft"]] > 0.3


def test_bad_input_gets_clear_errors(default_spec) -> None:  # type: ignore[no-untyped-def]
    layer = Behaviour(default_spec)
    with pytest.raises(InvalidChoiceError, match=r"unknown emotion 'elated'.*neutral, happy"):
        layer.set_emotion("elated")
    with pytest.raises(BehaviourError, match=r"\[0, 1\]"):
        layer.set_emotion("happy", 1.5)
    with pytest.raises(BehaviourError, match="behind the head"):
        layer.set_gaze_target([0.0, 0.0, -0.5])
    with pytest.raises(BehaviourError, match=r"\(51,\) finite"):
        layer.step(np.zeros(50))
    with pytest.raises(BehaviourError, match="NaN"):
        layer.step(np.full(51, np.nan))
    with pytest.raises(BehaviourError, match="head_pose"):
        layer.step(np.zeros(51), head_pose=[0.0, 0.0])
    with pytest.raises(BehaviourError, match="ProsodyFrame"):
        layer.step(np.zeros(51), prosody=(0.0, 1.0))  # type: ignore[arg-type]
    with pytest.raises(BehaviourError, match=r"\(T, 51\)"):
        layer.apply(np.zeros((10, 3)))
    with pytest.raises(BehaviourError, match="head_pose must be"):
        layer.apply(np.zeros((10, 51)), np.zeros((9, 3)))
    with pytest.raises(BehaviourError, match="rate_hz"):
        Behaviour(default_spec, rate_hz=0.0)
    assert layer.time_s == 0.0  # refused frames do not advance the run
    frame = layer.step(BehaviourFrame(np.zeros(51), np.zeros(3), None))
    assert frame.values.shape == (51,) and layer.time_s == pytest.approx(0.04)


def _assert_safe(spec, commands, previous) -> None:  # type: ignore[no-untyped-def]
    from facekit.spec.transmissions import Transmissions

    limits = spec.command_limits
    transmissions = Transmissions.from_spec(spec)
    for out in commands:
        assert np.all(np.isfinite(out))
        assert np.all(out >= limits[:, 0]) and np.all(out <= limits[:, 1])
        low, high = transmissions.rate_bounds(previous)
        assert np.all(out >= low - 1e-12) and np.all(out <= high + 1e-12)
        for actuator, value in zip(spec.actuators, out, strict=True):
            calibration = actuator.calibration
            pulse = (
                calibration.neutral_pulse_us
                + calibration.direction
                * float(actuator.servo_angle_deg(value))
                * calibration.microseconds_per_degree
            )
            assert calibration.min_pulse_us - 1e-9 <= pulse <= calibration.max_pulse_us + 1e-9
        previous = out


@pytest.mark.parametrize("which", ["default", "tiny"])
def test_safety_with_behaviour_on(which, default_spec, tiny_spec, speech) -> None:  # type: ignore[no-untyped-def]
    """Behaviour on (emotion, gaze target, adversarial speech): every command that leaves the
    IK and the safety guard is inside its calibrated and rate limits."""
    from facekit.runtime import SafetyGuard, build_ik

    spec = default_spec if which == "default" else tiny_spec
    values, prosody = speech
    rng = np.random.default_rng(2)
    wild = np.where(rng.random(values.shape) < 0.2, rng.uniform(0, 1, values.shape), values)
    layer = Behaviour(spec, emotion=("surprised", 1.0))
    layer.set_gaze_target([0.4, 0.3, 0.6])
    ik, guard = build_ik(spec), SafetyGuard(spec)
    previous = guard.neutral()
    for k in range(len(wild)):
        if k == 100:
            layer.set_emotion("angry", 1.0, ramp_s=0.0)
        frame = layer.step(wild[k], prosody[k] if k < len(prosody) else None)
        values_k = guard.check_coefficients(frame.values)
        commands = guard.filter(ik.solve(values_k, frame.head_pose), k / 25.0)
        _assert_safe(spec, [commands], previous)
        previous = commands
