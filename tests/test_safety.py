"""Safety: coefficient gate, clamp + slew on every output, watchdog ease, e-stop that holds."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import RuntimeLayerError, SafetyError
from facekit.runtime import SafetyGuard
from facekit.spec.transmissions import Transmissions


def _assert_safe(spec, outputs, previous) -> None:  # type: ignore[no-untyped-def]
    limits = spec.command_limits
    transmissions = Transmissions.from_spec(spec)
    for out in outputs:
        assert out.shape == (len(spec.actuators),) and np.all(np.isfinite(out))
        assert np.all(out >= limits[:, 0]) and np.all(out <= limits[:, 1])
        low, high = transmissions.rate_bounds(previous)
        assert np.all(out >= low - 1e-12) and np.all(out <= high + 1e-12)
        for actuator, value in zip(spec.actuators, out, strict=True):
            pulse = (
                actuator.calibration.neutral_pulse_us
                + actuator.calibration.direction
                * float(actuator.servo_angle_deg(value))
                * actuator.calibration.microseconds_per_degree
            )
            assert actuator.calibration.min_pulse_us - 1e-9 <= pulse
            assert pulse <= actuator.calibration.max_pulse_us + 1e-9
        previous = out


def test_guard_applies_the_one_value_rule(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec)
    values = np.full(len(BLENDSHAPE_NAMES), 0.5)
    values[3], values[4], values[5] = -0.005, 1.004, 1.3  # rounding and filter overshoot
    check = guard.check(values)
    assert check.values[3] == 0.0 and check.values[4] == 1.0 and check.values[5] == 1.0
    assert check.clipped == 3 and check.worst == 1.3
    np.testing.assert_array_equal(guard.check_coefficients(values), check.values)
    for bad, message in ((np.nan, "nan"), (np.inf, "inf"), (1.5, "1.5"), (-0.3, "-0.3")):
        frames = np.full((3, len(BLENDSHAPE_NAMES)), 0.5)
        frames[2, 17] = bad
        with pytest.raises(SafetyError, match=rf"{BLENDSHAPE_NAMES[17]} = {message} at frame 7"):
            guard.check(frames, first_frame=5)
    overshoot = np.full(len(BLENDSHAPE_NAMES), 3.0)
    assert np.all(SafetyGuard(tiny_spec, clip=True).check_coefficients(overshoot) == 1.0)
    with pytest.raises(SafetyError, match="not finite"):
        SafetyGuard(tiny_spec, clip=True).check(np.full(len(BLENDSHAPE_NAMES), np.nan))
    with pytest.raises(SafetyError, match="strict"):
        SafetyGuard(tiny_spec, strict=True).check(values)
    with pytest.raises(RuntimeLayerError, match="51"):
        guard.check(np.zeros(52))
    with pytest.raises(RuntimeLayerError, match="must be numbers"):
        guard.check(["a"] * 51)  # type: ignore[arg-type]


def test_random_and_adversarial_commands_never_leave_the_limits(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec)
    rng = np.random.default_rng(0)
    previous = guard.neutral()
    now = 0.0
    for k in range(2000):
        kind = k % 4
        if kind == 0:
            commands = rng.uniform(-1e6, 1e6, 4)
        elif kind == 1:
            commands = rng.choice([-1e300, 1e300, -1.0, 1.0, 0.0], 4)
        elif kind == 2:
            commands = rng.normal(0, 2, 4)
        else:
            commands = np.where(rng.random(4) < 0.5, 1e9, -1e9)
        now += rng.uniform(0.0, 0.1)
        out = guard.filter(commands, now) if rng.random() < 0.8 else guard.idle(now)
        _assert_safe(tiny_spec, [out], previous)
        previous = out


def test_non_finite_commands_are_refused_and_state_kept(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec)
    first = guard.filter(np.array([0.1, 0.1, 0.1, 0.1]), 0.0)
    for bad in (np.array([np.nan, 0, 0, 0]), np.array([0, np.inf, 0, 0])):
        with pytest.raises(SafetyError, match="non-finite"):
            guard.filter(bad, 0.04)
    np.testing.assert_array_equal(guard.last_output, first)
    with pytest.raises(SafetyError, match="shape"):
        guard.filter(np.zeros(3), 0.08)
    with pytest.raises(SafetyError, match="finite number of seconds"):
        guard.filter(np.zeros(4), float("nan"))


def test_slew_limit_spreads_a_jump_over_ticks(tiny_spec) -> None:
    import dataclasses

    slow = dataclasses.replace(
        tiny_spec, servo_model=dataclasses.replace(tiny_spec.servo_model, seconds_per_60deg=1.2)
    )  # 2 deg per tick; the jaw (10 deg per unit) needs 5 ticks from 0 to 1
    guard = SafetyGuard(slow)
    jaw = [guard.filter(np.array([0, 0, 1.0, 0]), 0.04 * k)[2] for k in range(7)]
    np.testing.assert_allclose(jaw, [0.2, 0.4, 0.6, 0.8, 1.0, 1.0, 1.0], atol=1e-12)


def test_watchdog_holds_then_eases_to_neutral(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec, watchdog_s=0.2, ease_s=1.0)
    pose = np.array([0.5, 0.5, 0.5, 0.5])
    for k in range(3):
        held = guard.filter(pose, 0.04 * k)
    np.testing.assert_allclose(held, pose)
    np.testing.assert_allclose(guard.idle(0.2), pose)  # 0.12 s after the last frame: hold
    assert not guard.easing
    halfway = guard.idle(0.08 + 0.2 + 0.5)
    assert guard.easing
    np.testing.assert_allclose(halfway, pose * 0.5, atol=1e-12)
    np.testing.assert_allclose(guard.idle(0.08 + 0.2 + 1.0), np.zeros(4), atol=1e-12)
    assert np.all(guard.idle(5.0) == 0.0)
    resumed = guard.filter(pose, 5.04)  # a frame ends the ease
    assert not guard.easing and np.allclose(resumed, pose)


def test_idle_without_any_frame_stays_at_neutral(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec)
    assert all(np.all(guard.idle(t) == 0.0) for t in (0.0, 0.3, 2.0))


def test_estop_holds_neutral_until_release(tiny_spec) -> None:
    guard = SafetyGuard(tiny_spec)
    guard.filter(np.array([0.5, 0.5, 0.5, 0.5]), 0.0)
    assert np.all(guard.estop() == 0.0) and guard.estopped
    for t in (0.04, 0.08, 3.0):
        assert np.all(guard.filter(np.array([1.0, 1.0, 1.0, 1.0]), t) == 0.0)
        assert np.all(guard.idle(t) == 0.0)
    guard.release()
    assert not guard.estopped
    resumed = guard.filter(np.array([1.0, 1.0, 1.0, 1.0]), 3.04)
    _assert_safe(tiny_spec, [resumed], np.zeros(4))


def test_constructor_errors(tiny_spec) -> None:
    for kwargs in ({"watchdog_s": 0.0}, {"ease_s": -1.0}, {"watchdog_s": float("nan")}):
        with pytest.raises(SafetyError, match="seconds"):
            SafetyGuard(tiny_spec, **kwargs)
    with pytest.raises(RuntimeLayerError, match="clip or strict"):
        SafetyGuard(tiny_spec, clip=True, strict=True)
