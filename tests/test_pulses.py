"""The one command <-> pulse conversion: per-actuator agreement, wire limits, clamp counting."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from facekit.errors import SafetyError, SpecError
from facekit.spec import PulseMap, RobotSpec, ServoCalibration
from facekit.tolerances import PULSE_TOLERANCE_US

RNG = np.random.default_rng(7)


def with_calibrations(spec: RobotSpec, calibration: ServoCalibration) -> RobotSpec:
    """``spec`` with every actuator on ``calibration`` (half ranges of 10-30 deg fit it)."""
    actuators = tuple(dataclasses.replace(a, calibration=calibration) for a in spec.actuators)
    return dataclasses.replace(spec, actuators=actuators)


def test_pulses_equal_each_actuator_bit_for_bit(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    pulse_map = PulseMap.from_spec(tiny_spec)
    commands = RNG.uniform(-1.2, 1.2, (50, len(tiny_spec.actuators)))
    expected = np.array(
        [[float(a.pulse_us(c)) for a, c in zip(tiny_spec.actuators, row, strict=True)]
         for row in commands]
    )  # fmt: skip
    np.testing.assert_array_equal(pulse_map.pulses(commands), expected)
    np.testing.assert_array_equal(pulse_map.pulses(commands[0]), expected[0])


def test_commands_invert_pulses_inside_the_limits(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    pulse_map = PulseMap.from_spec(tiny_spec)
    lower, upper = pulse_map.transmissions.lower, pulse_map.transmissions.upper
    commands = lower + RNG.uniform(0.0, 1.0, (30, len(lower))) * (upper - lower)
    np.testing.assert_allclose(pulse_map.commands(pulse_map.pulses(commands)), commands, atol=1e-12)
    np.testing.assert_allclose(pulse_map.commands(pulse_map.neutral_us), 0.0, atol=1e-15)


def test_wire_limits_are_the_limit_pulses_rounded_inwards(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    pulse_map = PulseMap.from_spec(tiny_spec)
    wire = pulse_map.wire_limits
    ends = np.array(
        [sorted(float(a.pulse_us(u)) for u in (a.lower, a.upper)) for a in tiny_spec.actuators]
    )
    np.testing.assert_array_equal(pulse_map.limit_pulses_us, ends)
    assert wire.low.dtype == wire.high.dtype == wire.neutral.dtype == np.int64
    assert np.all(ends[:, 0] - PULSE_TOLERANCE_US <= wire.low)
    assert np.all(wire.low < ends[:, 0] + 1.0)
    assert np.all(wire.high <= ends[:, 1] + PULSE_TOLERANCE_US)
    assert np.all(wire.high > ends[:, 1] - 1.0)
    assert np.all((wire.low <= wire.neutral) & (wire.neutral <= wire.high))


def test_a_pulse_at_a_command_limit_is_no_clamp_and_one_beyond_is(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    # 10 us/deg around 1500.3 us: a 10 deg half range ends at 1400.3 us, which the wire limits
    # round inwards to 1401 us, 0.7 us away: beyond the 0.5 us the old check allowed
    spec = with_calibrations(tiny_spec, ServoCalibration(1000.0, 2000.0, 1500.3, 1, 100.0))
    pulse_map = PulseMap.from_spec(spec)
    ends = pulse_map.limit_pulses_us
    face = 0  # mouth_corner_left.a0: [-1, 1] x 10 deg
    assert ends[face, 0] == pytest.approx(1400.3)
    assert pulse_map.wire_limits.low[face] - ends[face, 0] == pytest.approx(0.7)
    for column in (0, 1):
        commands = np.array([(a.lower, a.upper)[column] for a in spec.actuators])
        wire = pulse_map.to_wire(pulse_map.pulses(commands))
        assert wire.clamped == 0
        np.testing.assert_array_equal(
            wire.pulses, (pulse_map.wire_limits.low, pulse_map.wire_limits.high)[column]
        )
    # genuinely beyond: 0.3 us past the lower end of every actuator is clamped and counted
    wire = pulse_map.to_wire(ends[:, 0] - 0.3)
    assert wire.clamped == len(spec.actuators)
    np.testing.assert_array_equal(wire.pulses, pulse_map.wire_limits.low)
    wire = pulse_map.to_wire(ends[:, 1] + 800.0)
    assert wire.clamped == len(spec.actuators)
    np.testing.assert_array_equal(wire.pulses, pulse_map.wire_limits.high)


def test_to_wire_refuses_what_cannot_be_sent(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    pulse_map = PulseMap.from_spec(tiny_spec)
    count = len(tiny_spec.actuators)
    with pytest.raises(SafetyError, match="non-finite"):
        pulse_map.to_wire(np.full(count, np.nan))
    with pytest.raises(SafetyError, match=rf"shape \({count},\), got \(2,\)"):
        pulse_map.to_wire(np.zeros(2))
    with pytest.raises(SafetyError, match="must be numbers"):
        pulse_map.to_wire(["a"] * count)


# the spec is frozen: sharing one fixture value between examples is safe
@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    minimum=st.floats(400.0, 1400.0),
    span=st.floats(300.0, 1200.0),
    neutral_fraction=st.floats(0.3, 0.7),
    direction=st.sampled_from([1, -1]),
    angle_range=st.floats(60.0, 200.0),
    commands=st.lists(st.floats(-3.0, 3.0), min_size=4, max_size=4),
)
def test_wire_pulses_never_leave_the_limits_and_count_only_real_excursions(
    tiny_spec, minimum: float, span: float, neutral_fraction: float, direction: int,  # type: ignore[no-untyped-def]
    angle_range: float, commands: list[float],
) -> None:  # fmt: skip
    maximum = min(minimum + span, 2600.0)
    calibration = ServoCalibration(
        minimum, maximum, minimum + neutral_fraction * (maximum - minimum), direction, angle_range
    )
    try:
        spec = with_calibrations(tiny_spec, calibration)
    except SpecError:  # a command limit the calibration cannot reach: not this property's case
        return
    pulse_map = PulseMap.from_spec(spec)
    wire = pulse_map.wire_limits
    # what the runtime sends (commands clipped to their limits, then mapped): never a clamp
    sent = pulse_map.to_wire(pulse_map.pulses(np.array(commands)))
    assert sent.clamped == 0
    assert np.all((wire.low <= sent.pulses) & (sent.pulses <= wire.high))
    # arbitrary pulses: clamped exactly where they leave the limit pulses
    raw = np.array(commands) * 1000.0 + 1500.0
    out = pulse_map.to_wire(raw)
    ends = pulse_map.limit_pulses_us
    assert out.clamped == int(np.count_nonzero((raw < ends[:, 0]) | (raw > ends[:, 1])))
    assert np.all((wire.low <= out.pulses) & (out.pulses <= wire.high))
