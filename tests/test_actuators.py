"""Actuators: transmissions, command limits, couplings, pulses."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from facekit.errors import InvalidChoiceError, SpecError
from facekit.spec.actuators import ACTUATOR_MODULES, Actuator
from facekit.spec.servo import ServoCalibration, ServoChannel
from facekit.spec.transmissions import TRANSMISSIONS

RNG = np.random.default_rng(20)


def actuator(**overrides: Any) -> Actuator:
    arguments: dict[str, Any] = {
        "name": "mouth_corner_left.a0", "module": "face", "control_point": "mouth_corner_left",
        "pose_per_unit": [0.0, 0.0, 0.0, 0.004, 0.003, 0.0], "lower": -1.0, "upper": 1.0,
        "transmission": "pulley", "lever_mm": 10.0, "half_range_deg": 30.0,
        "channel": ServoChannel(0, 3),
    }  # fmt: skip
    arguments.update(overrides)
    return Actuator(**arguments)


# --- actuators ------------------------------------------------------------------------------


def test_a_valid_actuator_normalises_its_fields() -> None:
    a = actuator(lower=-1, upper=1)
    assert a.pose_per_unit.dtype == np.float64 and a.pose_per_unit.shape == (6,)
    assert isinstance(a.lower, float) and isinstance(a.upper, float)
    assert a.calibration == ServoCalibration()


@pytest.mark.parametrize(("field", "value", "valid"),
                         [("module", "arm", ACTUATOR_MODULES), ("transmission", "gear", TRANSMISSIONS)])  # fmt: skip
def test_bad_module_or_transmission_lists_valid_choices(
    field: str, value: str, valid: tuple[str, ...]
) -> None:
    with pytest.raises(InvalidChoiceError, match=f"unknown {field}.*{value!r}") as info:
        actuator(**{field: value})
    assert info.value.valid == valid
    assert ", ".join(valid) in str(info.value)


@pytest.mark.parametrize(
    ("overrides", "match"),
    [
        ({"lower": 0.1}, "command limits"),
        ({"upper": -0.1}, "command limits"),
        ({"lower": -1.5}, "command limits"),
        ({"upper": 1.2}, "command limits"),
        ({"lower": 0.0, "upper": 0.0}, "lower < upper"),
        ({"pose_per_unit": np.zeros(6)}, "not all 0"),
        ({"pose_per_unit": [0, 0, 0, 1, 0]}, "6 finite numbers"),
        ({"pose_per_unit": [0, 0, np.nan, 0.001, 0, 0]}, "6 finite numbers"),
        ({"module": "neck"}, "neck actuators drive no control point"),
        ({"control_point": ""}, "neck actuators drive no control point"),
        ({"half_range_deg": 0.0}, r"half_range_deg must be in \(0, 90\]"),
        ({"half_range_deg": 95.0}, r"half_range_deg must be in \(0, 90\]"),
        ({"lever_mm": 0.0}, "lever_mm must be > 0"),
        ({"lever_mm": float("nan")}, "lever_mm must be > 0"),
        # 60 deg at u=1 needs 1500 + 60 * 11.1 = 2167 us, beyond the calibrated 2000
        ({"half_range_deg": 60.0}, "outside its calibrated"),
        (
            {"calibration": ServoCalibration(1200.0, 1800.0, 1500.0, 1, 40.0)},
            "outside its calibrated",
        ),
    ],
)
def test_invalid_actuators(overrides: dict[str, Any], match: str) -> None:
    with pytest.raises(SpecError, match=match):
        actuator(**overrides)


def test_one_sided_limits_only_check_the_used_side() -> None:
    # neutral near the top of the range: only negative commands fit at full range
    calibration = ServoCalibration(1000.0, 2000.0, 1900.0, 1, 90.0)
    a = actuator(lower=-1.0, upper=0.2, half_range_deg=40.0, calibration=calibration)
    assert float(a.pulse_us(a.upper)) == pytest.approx(1900.0 + 8.0 * 1000.0 / 90.0)
    with pytest.raises(SpecError, match=r"command 1\.0 needs"):
        actuator(lower=-1.0, upper=1.0, half_range_deg=40.0, calibration=calibration)


def test_linear_transmissions_convert_angle_linearly() -> None:
    for transmission in ("pulley", "linkage"):
        a = actuator(transmission=transmission, half_range_deg=30.0)
        u = np.linspace(-1.0, 1.0, 21)
        np.testing.assert_allclose(a.servo_angle_deg(u), 30.0 * u)
        np.testing.assert_allclose(a.command_from_angle(a.servo_angle_deg(u)), u, atol=1e-15)


def test_rocker_linearises_tendon_travel() -> None:
    a = actuator(transmission="rocker", half_range_deg=40.0, lever_mm=12.0)
    u = np.linspace(-1.0, 1.0, 41)
    angle = a.servo_angle_deg(u)
    np.testing.assert_allclose(angle, np.degrees(np.arcsin(u * np.sin(np.radians(40.0)))))
    np.testing.assert_allclose([angle[0], angle[20], angle[-1]], [-40.0, 0.0, 40.0], atol=1e-12)
    # the tendon's travel r sin(angle) is linear in the command, the angle is not
    travel = 12.0 * np.sin(np.radians(angle))
    np.testing.assert_allclose(travel, u * 12.0 * np.sin(np.radians(40.0)), atol=1e-12)
    assert not np.allclose(angle, 40.0 * u)
    np.testing.assert_allclose(a.command_from_angle(angle), u, atol=1e-12)


@pytest.mark.parametrize("transmission", TRANSMISSIONS)
def test_commands_beyond_the_limits_are_clipped(transmission: str) -> None:
    a = actuator(transmission=transmission, lower=-0.4, upper=0.7, half_range_deg=45.0)
    np.testing.assert_allclose(
        a.servo_angle_deg(np.array([-5.0, 9.0])), a.servo_angle_deg(np.array([-0.4, 0.7]))
    )
    # command_from_angle does not clip
    assert float(a.command_from_angle(a.servo_angle_deg(0.7) * 0.5)) < 0.7


@pytest.mark.parametrize("transmission", TRANSMISSIONS)
@pytest.mark.parametrize("direction", [1, -1])
def test_pulses_always_lie_inside_the_calibration(transmission: str, direction: int) -> None:
    calibration = ServoCalibration(900.0, 2100.0, 1450.0, direction, 160.0)
    a = actuator(transmission=transmission, lower=-0.8, upper=1.0, half_range_deg=70.0,
                 calibration=calibration)  # fmt: skip
    commands = np.concatenate([RNG.normal(scale=50.0, size=300), RNG.uniform(-1e9, 1e9, 100),
                               np.linspace(-1.0, 1.0, 11)])  # fmt: skip
    pulses = a.pulse_us(commands)
    assert pulses.shape == commands.shape and np.all(np.isfinite(pulses))
    assert pulses.min() >= 900.0 and pulses.max() <= 2100.0
    # and inside what the command limits reach
    reach = a.pulse_us(np.array([a.lower, a.upper]))
    assert pulses.min() >= reach.min() - 1e-9 and pulses.max() <= reach.max() + 1e-9
    assert float(a.pulse_us(0.0)) == 1450.0
    # pulses are monotonic in the command, in the calibration's direction
    sweep = a.pulse_us(np.linspace(a.lower, a.upper, 50))
    assert np.all(np.diff(sweep) * direction > 0)


def test_stroke_and_rotation_range() -> None:
    a = actuator(pose_per_unit=[0.1, 0.0, 0.0, 0.003, 0.004, 0.0], lower=-0.5, upper=1.0)
    assert a.stroke_mm == pytest.approx(5.0 * 1.5)
    assert a.rotation_range_deg == pytest.approx(np.degrees(0.1) * 1.5)
    jaw = actuator(name="jaw.a0", module="jaw", control_point="jaw", transmission="linkage",
                   pose_per_unit=[np.radians(20.0), 0, 0, 0, 0, 0], lower=0.0, upper=1.0)  # fmt: skip
    assert jaw.stroke_mm == 0.0
    assert jaw.rotation_range_deg == pytest.approx(20.0)


def test_neck_actuator_drives_no_control_point() -> None:
    neck = actuator(name="neck.yaw", module="neck", control_point="", transmission="linkage",
                    pose_per_unit=[0.0, np.radians(30.0), 0, 0, 0, 0], channel=ServoChannel(1, 0))  # fmt: skip
    assert neck.channel.index == 16
    assert neck.rotation_range_deg == pytest.approx(60.0)
