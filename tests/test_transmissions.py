"""Transmissions: command <-> servo angle, per actuator and vectorised, and per-tick rate bounds."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from facekit.spec import Transmissions
from facekit.spec.transmissions import TRANSMISSIONS, command_from_angle, servo_angle_deg

RNG = np.random.default_rng(3)


def test_the_formulas() -> None:
    u = np.linspace(-1.0, 1.0, 9)
    np.testing.assert_array_equal(servo_angle_deg(u, 30.0, False), 30.0 * u)
    np.testing.assert_allclose(
        servo_angle_deg(u, 40.0, True), np.degrees(np.arcsin(u * np.sin(np.radians(40.0))))
    )
    # the rocker's inverse reads an angle within +-90 deg (beyond it the arm travels back)
    assert float(command_from_angle(120.0, 40.0, True)) == pytest.approx(
        1.0 / np.sin(np.radians(40.0))
    )
    assert float(command_from_angle(120.0, 40.0, False)) == pytest.approx(3.0)


@given(
    u=st.floats(-1.0, 1.0),
    half_range=st.floats(1.0, 90.0),
    rocker=st.booleans(),
)
def test_command_from_angle_inverts_servo_angle(u: float, half_range: float, rocker: bool) -> None:
    angle = servo_angle_deg(u, half_range, rocker)
    assert abs(float(angle)) <= half_range * (1 + 1e-12)
    assert float(command_from_angle(angle, half_range, rocker)) == pytest.approx(u, abs=1e-9)


def test_vectorised_equals_every_actuator_bit_for_bit(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    transmissions = Transmissions.from_spec(tiny_spec)
    assert transmissions.num_actuators == len(tiny_spec.actuators)
    assert {a.transmission for a in tiny_spec.actuators} <= set(TRANSMISSIONS)
    commands = RNG.uniform(-1.5, 1.5, (40, len(tiny_spec.actuators)))
    expected = np.array(
        [[float(a.servo_angle_deg(c)) for a, c in zip(tiny_spec.actuators, row, strict=True)]
         for row in commands]
    )  # fmt: skip
    np.testing.assert_array_equal(transmissions.angle_deg(commands), expected)
    back = np.array(
        [[float(a.command_from_angle(x)) for a, x in zip(tiny_spec.actuators, row, strict=True)]
         for row in expected]
    )  # fmt: skip
    np.testing.assert_array_equal(transmissions.command(expected), back)
    np.testing.assert_allclose(back, transmissions.clamp(commands), atol=1e-12)


def test_rate_bounds_stay_inside_the_limits_and_one_tick(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    transmissions = Transmissions.from_spec(tiny_spec)
    assert transmissions.step_deg == pytest.approx(500.0 / 25.0)  # 0.12 s / 60 deg at 25 Hz
    previous = RNG.uniform(-1.5, 1.5, (30, transmissions.num_actuators))
    low, high = transmissions.rate_bounds(previous)
    assert np.all(low <= high)
    assert np.all(low >= transmissions.lower) and np.all(high <= transmissions.upper)
    inside = transmissions.clamp(previous)
    step = np.abs(transmissions.angle_deg(high) - transmissions.angle_deg(inside))
    assert np.all(step <= transmissions.step_deg + 1e-9)
    low, high = transmissions.rate_bounds(inside, step_deg=0.0)
    np.testing.assert_allclose(low, inside, atol=1e-12)
    np.testing.assert_allclose(high, inside, atol=1e-12)
