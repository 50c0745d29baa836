"""Simulator: ideal servos, speed limit, first-order lag, transport delay, exact skin."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from facekit.errors import RuntimeLayerError
from facekit.kinematics import skin_displacements
from facekit.runtime import Simulator
from facekit.runtime.simulator import advance_servos
from facekit.spec import ServoModel


def _with_servo(spec, **changes):  # type: ignore[no-untyped-def]
    return dataclasses.replace(spec, servo_model=ServoModel(**changes))


def test_ideal_servos_follow_commands_and_skin_is_exact_fk(tiny_spec) -> None:
    simulator = Simulator(tiny_spec)
    rng = np.random.default_rng(0)
    commands = rng.uniform(-1.5, 1.5, (6, len(tiny_spec.actuators)))
    state = simulator.run(commands)
    limits = tiny_spec.command_limits
    np.testing.assert_array_equal(
        state.servo_commands, np.clip(commands, limits[:, 0], limits[:, 1])
    )
    pivots, frames, _ = tiny_spec.control_point_arrays()
    np.testing.assert_allclose(
        state.skin,
        skin_displacements(tiny_spec.neutral, tiny_spec.weights, pivots, frames, state.poses),
        atol=1e-15,
    )
    assert simulator.run(commands, with_skin=False).skin is None


def test_speed_limit_moves_at_rated_speed(tiny_spec) -> None:
    spec = _with_servo(tiny_spec, seconds_per_60deg=1.2)  # 50 deg/s: 2 deg per 40 ms tick
    simulator = Simulator(spec, dynamics=True)
    jaw = 2  # linkage, 10 deg at command 1
    target = np.zeros(len(spec.actuators))
    target[jaw] = 1.0
    angles = []
    for _ in range(7):
        simulator.step(target, with_skin=False)
        angles.append(simulator.servo_angles_deg[jaw])
    np.testing.assert_allclose(angles, [2, 4, 6, 8, 10, 10, 10], atol=1e-12)


def test_first_order_lag_matches_fine_integration() -> None:
    angle, target = np.array([0.0, 5.0, 30.0]), np.array([40.0, -20.0, 31.0])
    speed, tau, duration = 300.0, 0.05, 0.04
    closed = advance_servos(angle, target, duration, speed, tau)
    steps = 40000
    x = angle.copy()
    dt = duration / steps
    for _ in range(steps):
        x += dt * np.clip((target - x) / tau, -speed, speed)
    np.testing.assert_allclose(closed, x, atol=1e-3)
    assert np.all(np.abs(closed - angle) <= speed * duration + 1e-12)


def test_transport_delay_in_whole_and_fractional_ticks(tiny_spec) -> None:
    jaw = 2
    target = np.zeros(len(tiny_spec.actuators))
    target[jaw] = 1.0
    for delay, first_moving in ((0.08, 2), (0.06, 1)):
        spec = _with_servo(tiny_spec, seconds_per_60deg=1.2, delay_s=delay)
        simulator = Simulator(spec, dynamics=True)
        angles = []
        for _ in range(5):
            simulator.step(target, with_skin=False)
            angles.append(simulator.servo_angles_deg[jaw])
        assert all(a == 0.0 for a in angles[:first_moving])
        assert angles[first_moving] > 0.0
    # 60 ms = 1.5 ticks: in tick 1 the servo moves for the last 20 ms only (1 deg at 50 deg/s)
    assert angles[1] == pytest.approx(1.0)


def test_run_equals_repeated_steps_and_reset(tiny_spec) -> None:
    spec = _with_servo(tiny_spec, time_constant_s=0.03, delay_s=0.05)
    rng = np.random.default_rng(1)
    commands = rng.uniform(-1, 1, (30, len(spec.actuators)))
    batch = Simulator(spec, dynamics=True)
    run = batch.run(commands)
    stepper = Simulator(spec, dynamics=True)
    steps = [stepper.step(c) for c in commands]
    np.testing.assert_allclose(run.servo_commands, [s.servo_commands for s in steps], atol=1e-15)
    np.testing.assert_allclose(run.skin, [s.skin for s in steps], atol=1e-15)
    batch.reset()
    np.testing.assert_allclose(batch.run(commands).servo_commands, run.servo_commands)
    limits = spec.command_limits
    assert np.all(run.servo_commands >= limits[:, 0]) and np.all(run.servo_commands <= limits[:, 1])


@pytest.mark.parametrize("delay", [0.0, 0.08])
def test_speed_limited_fast_path_equals_tick_by_tick(tiny_spec, delay) -> None:
    spec = _with_servo(tiny_spec, seconds_per_60deg=0.6, delay_s=delay)  # 4 deg per tick
    rng = np.random.default_rng(2)
    smooth = np.cumsum(rng.normal(0, 0.05, (400, 4)), axis=0)
    commands = np.clip(np.vstack([smooth, rng.uniform(-1, 1, (40, 4)), smooth[:100]]), -1, 1)
    fast = Simulator(spec, dynamics=True)
    first = fast.run(commands[:250]).servo_commands
    second = fast.run(commands[250:]).servo_commands
    slow = Simulator(spec, dynamics=True)
    ticks = []
    for c in commands:
        slow._tick(slow.transmissions.angle_deg(c))
        ticks.append(slow.servo_angles_deg)
    expected = slow.transmissions.clamp(slow.transmissions.command(np.array(ticks)))
    np.testing.assert_allclose(np.vstack([first, second]), expected, atol=1e-12)
    np.testing.assert_allclose(fast.servo_angles_deg, slow.servo_angles_deg, atol=1e-12)


def test_bad_commands_are_refused(tiny_spec) -> None:
    simulator = Simulator(tiny_spec, dynamics=True)
    with pytest.raises(RuntimeLayerError, match="A = 4"):
        simulator.step(np.zeros(3))
    with pytest.raises(RuntimeLayerError, match="NaN"):
        simulator.run(np.full((2, 4), np.nan))
    with pytest.raises(RuntimeLayerError, match=r"\(T, A\)"):
        simulator.run(np.zeros(4))
