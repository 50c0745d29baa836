"""The servo hardware contract: pulse envelope, boards and channels, calibration, dynamics."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from facekit.errors import SpecError
from facekit.io.protocol import CRC_SIZE, HEADER_SIZE, MAX_PAYLOAD, PROTOCOL_VERSION
from facekit.spec.servo import (
    CHANNELS_PER_BOARD,
    MAX_BOARDS,
    MAX_CHANNELS,
    PULSE_CEILING_US,
    PULSE_FLOOR_US,
    ServoCalibration,
    ServoChannel,
    ServoModel,
    angle_from_pulse,
    pulse_from_angle,
)

RNG = np.random.default_rng(20)


def test_pulse_envelope() -> None:
    assert (PULSE_FLOOR_US, PULSE_CEILING_US) == (400, 2600)
    ServoCalibration(PULSE_FLOOR_US, PULSE_CEILING_US, 1500.0)
    with pytest.raises(SpecError, match=f"{PULSE_FLOOR_US} <= min_pulse_us"):
        ServoCalibration(PULSE_FLOOR_US - 0.5, 2000.0, 1500.0)
    with pytest.raises(SpecError, match=f"max_pulse_us <= {PULSE_CEILING_US}"):
        ServoCalibration(1000.0, PULSE_CEILING_US + 0.5, 1500.0)


def test_pulse_from_angle_is_the_calibration_map_and_its_inverse() -> None:
    calibration = ServoCalibration(900.0, 2100.0, 1450.0, -1, 160.0)
    angles = RNG.uniform(-60.0, 60.0, 40)
    pulses = pulse_from_angle(angles, 1450.0, calibration.gain_us_per_deg, 900.0, 2100.0)
    np.testing.assert_array_equal(pulses, calibration.pulse_us(angles))
    np.testing.assert_array_equal(
        calibration.unclamped_pulse_us(angles), 1450.0 - angles * 1200.0 / 160.0
    )
    np.testing.assert_allclose(
        angle_from_pulse(pulses, 1450.0, calibration.gain_us_per_deg), angles, atol=1e-12
    )


@pytest.mark.parametrize(
    ("arguments", "match"),
    [
        ({"seconds_per_60deg": 0.0}, "seconds_per_60deg must be > 0"),
        ({"seconds_per_60deg": float("nan")}, "seconds_per_60deg must be > 0"),
        ({"time_constant_s": -0.1}, r"time_constant_s must be in \[0, 1\] s"),
        ({"delay_s": 2.0}, r"delay_s must be in \[0, 1\] s"),
    ],
)
def test_servo_model(arguments: dict[str, float], match: str) -> None:
    assert ServoModel(seconds_per_60deg=0.12).degrees_per_second == pytest.approx(500.0)
    with pytest.raises(SpecError, match=match):
        ServoModel(**arguments)


def test_default_calibration() -> None:
    calibration = ServoCalibration()
    assert calibration.microseconds_per_degree == pytest.approx(1000.0 / 90.0)
    assert float(calibration.pulse_us(0.0)) == 1500.0
    assert float(calibration.pulse_us(45.0)) == pytest.approx(2000.0)
    assert float(calibration.pulse_us(-45.0)) == pytest.approx(1000.0)


@pytest.mark.parametrize(
    ("arguments", "match"),
    [
        ({"min_pulse_us": float("nan")}, "finite"),
        ({"angle_range_deg": float("inf")}, "finite"),
        ({"min_pulse_us": 300.0}, "400 <= min_pulse_us"),
        ({"max_pulse_us": 2700.0}, "max_pulse_us <= 2600"),
        ({"min_pulse_us": 1600.0, "max_pulse_us": 1600.0, "neutral_pulse_us": 1600.0},
         "min_pulse_us < max_pulse_us"),
        ({"min_pulse_us": 2000.0, "max_pulse_us": 1000.0}, "min_pulse_us < max_pulse_us"),
        ({"neutral_pulse_us": 2100.0}, "must lie in"),
        ({"neutral_pulse_us": 900.0}, "must lie in"),
        ({"direction": 0}, "direction must be"),
        ({"direction": 2}, "direction must be"),
        ({"angle_range_deg": 0.0}, r"\(0, 360\]"),
        ({"angle_range_deg": 361.0}, r"\(0, 360\]"),
    ],
)  # fmt: skip
def test_invalid_calibrations(arguments: dict[str, Any], match: str) -> None:
    with pytest.raises(SpecError, match=match):
        ServoCalibration(**arguments)


@pytest.mark.parametrize("direction", [1, -1])
def test_pulse_angle_round_trip(direction: int) -> None:
    calibration = ServoCalibration(800.0, 2200.0, 1400.0, direction, 120.0)
    per_degree = 1400.0 / 120.0
    low = (800.0 - 1400.0) / per_degree
    high = (2200.0 - 1400.0) / per_degree
    angles = np.linspace(min(low, high) if direction > 0 else -high, 0, 7)
    angles = np.concatenate([angles, RNG.uniform(-600 / per_degree, 600 / per_degree, 50)])
    pulses = calibration.pulse_us(angles)
    np.testing.assert_allclose(calibration.angle_deg(pulses), angles, atol=1e-9)
    np.testing.assert_allclose(calibration.pulse_us(calibration.angle_deg(pulses)), pulses)
    # direction: a positive angle lengthens the pulse for +1, shortens it for -1
    assert np.sign(float(calibration.pulse_us(10.0)) - 1400.0) == direction
    assert float(calibration.angle_deg(1400.0)) == 0.0


@pytest.mark.parametrize("direction", [1, -1])
def test_pulses_are_clamped_to_the_calibrated_limits_for_any_angle(direction: int) -> None:
    calibration = ServoCalibration(950.0, 2050.0, 1600.0, direction, 100.0)
    angles = np.concatenate([RNG.normal(scale=1e3, size=200), RNG.uniform(-1e12, 1e12, 200),
                             [1e300, -1e300, 0.0]])  # fmt: skip
    pulses = calibration.pulse_us(angles)
    assert pulses.shape == angles.shape
    assert np.all(np.isfinite(pulses))
    assert pulses.min() >= 950.0 and pulses.max() <= 2050.0
    assert float(calibration.pulse_us(1e9)) == (2050.0 if direction > 0 else 950.0)
    assert float(calibration.pulse_us(-1e9)) == (950.0 if direction > 0 else 2050.0)


# --- channels -------------------------------------------------------------------------------


def test_servo_channel_index() -> None:
    assert CHANNELS_PER_BOARD == 16
    assert ServoChannel(0, 0).index == 0
    assert ServoChannel(0, 15).index == 15
    assert ServoChannel(1, 0).index == 16
    assert ServoChannel(3, 7).index == 55
    assert ServoChannel(3, 15).index == MAX_CHANNELS - 1
    for index in (0, 17, MAX_CHANNELS - 1):
        assert ServoChannel.from_index(index).index == index
    assert MAX_CHANNELS == MAX_BOARDS * CHANNELS_PER_BOARD == 64


@pytest.mark.parametrize(
    ("board", "channel", "match"),
    [
        (-1, 0, r"servo board -1 is not in 0\.\.3"),
        (4, 0, r"servo board 4 is not in 0\.\.3 .*at most 4 PCA9685 boards"),
        (9, 0, r"servo board 9 is not in 0\.\.3"),
        (61, 0, r"servo board 61 is not in 0\.\.3"),
        (0, -1, r"servo channel -1 is not in 0\.\.15"),
        (0, 16, r"servo channel 16 is not in 0\.\.15"),
        (1, 99, r"servo channel 99 is not in 0\.\.15"),
        (1.5, 0, "servo board must be an integer"),
        (0, True, "servo channel must be an integer"),
    ],
)  # fmt: skip
def test_servo_channel_bounds(board: int, channel: int, match: str) -> None:
    with pytest.raises(SpecError, match=match):
        ServoChannel(board, channel)
    with pytest.raises(SpecError, match="servo board 4"):
        ServoChannel.from_index(MAX_CHANNELS)


# --- the firmware -----------------------------------------------------------------------------

FIRMWARE = Path(__file__).resolve().parents[1] / "firmware" / "esp32"


def c_defines(path: Path) -> dict[str, int]:
    """``#define NAME 123u`` lines of a C source: {NAME: 123}."""
    pattern = re.compile(r"^\s*#define\s+(FK_\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?\b", re.MULTILINE)
    return {name: int(value, 0) for name, value in pattern.findall(path.read_text())}


def test_the_firmware_limits_are_the_python_constants() -> None:
    defines = c_defines(FIRMWARE / "protocol_core.h")
    assert defines["FK_PULSE_FLOOR_US"] == PULSE_FLOOR_US
    assert defines["FK_PULSE_CEILING_US"] == PULSE_CEILING_US
    assert defines["FK_MAX_CHANNELS"] == MAX_CHANNELS
    assert defines["FK_DEFAULT_CHANNELS"] % CHANNELS_PER_BOARD == 0
    assert defines["FK_DEFAULT_CHANNELS"] <= MAX_CHANNELS
    assert defines["FK_PROTOCOL_VERSION"] == PROTOCOL_VERSION
    assert defines["FK_MAX_PAYLOAD"] == MAX_PAYLOAD
    assert defines["FK_HEADER_SIZE"] == HEADER_SIZE
    assert defines["FK_CRC_SIZE"] == CRC_SIZE
    # the sketch: one PCA9685 address per board the protocol addresses, 16 channels each
    sketch = (FIRMWARE / "facekit_servo.ino").read_text()
    addresses = re.search(r"BOARD_ADDRESSES\[(\d+)\]\s*=\s*\{([^}]*)\}", sketch)
    assert addresses is not None
    assert int(addresses.group(1)) == MAX_BOARDS
    assert [int(a, 16) for a in addresses.group(2).split(",")] == [0x40 + b for b in range(4)]
    boards = re.search(r"BOARD_COUNT\s*=\s*(\d+);", sketch)
    assert boards is not None and 1 <= int(boards.group(1)) <= MAX_BOARDS
    assert f"{CHANNELS_PER_BOARD} * BOARD_COUNT" in sketch


def test_the_header_parser_reads_what_it_claims(tmp_path: Path) -> None:
    header = tmp_path / "h.h"
    header.write_text(
        "#define FK_A 400u\n  #define FK_B 0x40\n#define OTHER 3\n// #define FK_C 1\n"
    )
    assert c_defines(header) == {"FK_A": 400, "FK_B": 0x40}
