"""The servo hardware contract: pulse envelope, boards and channels, calibration, dynamics.

These constants are the hardware the whole of facekit agrees on: the firmware
(``firmware/esp32/protocol_core.h``: ``FK_PULSE_FLOOR_US``, ``FK_PULSE_CEILING_US``,
``FK_MAX_CHANNELS``) is checked against them by the test suite, the serial protocol
(:mod:`facekit.io.protocol`) encodes them, and a spec that needs anything outside them is
refused when it is built or loaded.

A servo's *calibration* maps its angle from neutral to a pulse width, linearly:
``pulse = neutral_pulse_us + direction * angle * microseconds_per_degree``, clamped to
``[min_pulse_us, max_pulse_us]``. :func:`pulse_from_angle` and :func:`angle_from_pulse` are
that map; the scalar :class:`ServoCalibration` methods and the vectorised
:class:`facekit.spec.pulses.PulseMap` both call them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import SpecError
from ..tolerances import SERVO_SECONDS_PER_60_DEG

FloatArray = NDArray[np.float64]

#: Absolute pulse envelope [us] no calibration may leave and the firmware never emits outside.
PULSE_FLOOR_US = 400
PULSE_CEILING_US = 2600

#: Channels per PCA9685 board.
CHANNELS_PER_BOARD = 16
#: Boards the servo protocol and firmware address (PCA9685 at 0x40..0x43).
MAX_BOARDS = 4
#: Channels the servo protocol and firmware address: ``MAX_BOARDS * CHANNELS_PER_BOARD``.
MAX_CHANNELS = MAX_BOARDS * CHANNELS_PER_BOARD


def pulse_from_angle(
    angle_deg: ArrayLike,
    neutral_us: ArrayLike,
    gain_us_per_deg: ArrayLike,
    low_us: ArrayLike,
    high_us: ArrayLike,
) -> FloatArray:
    """Pulse widths [us] for servo angles from neutral [deg], clamped to ``[low_us, high_us]``.

    Args:
        angle_deg: (..., A) or scalar servo angles from neutral [deg].
        neutral_us: pulse at neutral [us], broadcastable to ``angle_deg``.
        gain_us_per_deg: ``direction * microseconds_per_degree`` [us/deg].
        low_us: lowest pulse [us].
        high_us: highest pulse [us].

    Returns:
        Pulses [us], the broadcast shape.
    """
    return np.clip(np.add(neutral_us, np.multiply(gain_us_per_deg, angle_deg)), low_us, high_us)


def angle_from_pulse(
    pulse_us: ArrayLike, neutral_us: ArrayLike, gain_us_per_deg: ArrayLike
) -> FloatArray:
    """Inverse of :func:`pulse_from_angle` (not clamped): servo angles from neutral [deg]."""
    return np.divide(np.subtract(pulse_us, neutral_us), gain_us_per_deg)


def _index_in(value: int, what: str, count: int, why: str) -> int:
    """``value`` if it is an integer in 0..count-1, else a SpecError naming ``what`` and ``why``."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise SpecError(f"{what} must be an integer, got {value!r}")
    if not 0 <= value < count:
        raise SpecError(f"{what} {value} is not in 0..{count - 1} ({why})")
    return int(value)


def check_board(board: int) -> int:
    """``board`` if it is a board index the hardware has, else a SpecError saying the range."""
    return _index_in(
        board,
        "servo board",
        MAX_BOARDS,
        f"the servo protocol and firmware drive at most {MAX_BOARDS} PCA9685 boards of "
        f"{CHANNELS_PER_BOARD} channels",
    )


def check_channel(channel: int) -> int:
    """``channel`` if it is a channel a PCA9685 board has, else a SpecError saying the range."""
    return _index_in(channel, "servo channel", CHANNELS_PER_BOARD, "channels of a PCA9685 board")


@dataclass(frozen=True)
class ServoChannel:
    """Where a servo is wired: PCA9685 board index and channel on it.

    Attributes:
        board: board index, ``0 .. MAX_BOARDS - 1``.
        channel: channel on that board, ``0 .. CHANNELS_PER_BOARD - 1``.
    """

    board: int
    channel: int

    def __post_init__(self) -> None:
        object.__setattr__(self, "board", check_board(self.board))
        object.__setattr__(self, "channel", check_channel(self.channel))

    @classmethod
    def from_index(cls, index: int) -> ServoChannel:
        """The channel with global number ``index`` (``board * 16 + channel``)."""
        return cls(index // CHANNELS_PER_BOARD, index % CHANNELS_PER_BOARD)

    @property
    def index(self) -> int:
        """Global channel number: ``board * 16 + channel``."""
        return self.board * CHANNELS_PER_BOARD + self.channel


@dataclass(frozen=True)
class ServoCalibration:
    """Calibration of one hobby servo on a PCA9685 channel.

    Attributes:
        min_pulse_us: shortest pulse ever sent [us]; the servo's calibrated limit.
        max_pulse_us: longest pulse ever sent [us].
        neutral_pulse_us: pulse at the robot's neutral pose [us].
        direction: +1 or -1, the sign between servo angle and pulse width.
        angle_range_deg: servo rotation between ``min_pulse_us`` and ``max_pulse_us`` [deg].
    """

    min_pulse_us: float = 1000.0
    max_pulse_us: float = 2000.0
    neutral_pulse_us: float = 1500.0
    direction: int = 1
    angle_range_deg: float = 90.0

    def __post_init__(self) -> None:
        values = (self.min_pulse_us, self.max_pulse_us, self.neutral_pulse_us, self.angle_range_deg)
        if not all(np.isfinite(v) for v in values):
            raise SpecError(f"servo calibration values must be finite, got {values}")
        if not (PULSE_FLOOR_US <= self.min_pulse_us < self.max_pulse_us <= PULSE_CEILING_US):
            raise SpecError(
                f"servo calibration needs {PULSE_FLOOR_US} <= min_pulse_us < max_pulse_us <= "
                f"{PULSE_CEILING_US} us, got {self.min_pulse_us}..{self.max_pulse_us}"
            )
        if not (self.min_pulse_us <= self.neutral_pulse_us <= self.max_pulse_us):
            raise SpecError(
                f"neutral_pulse_us {self.neutral_pulse_us} must lie in "
                f"[{self.min_pulse_us}, {self.max_pulse_us}]"
            )
        if self.direction not in (1, -1):
            raise SpecError(f"servo direction must be +1 or -1, got {self.direction}")
        if not (0.0 < self.angle_range_deg <= 360.0):
            raise SpecError(f"angle_range_deg must be in (0, 360], got {self.angle_range_deg}")

    @property
    def microseconds_per_degree(self) -> float:
        """Pulse-width change per degree of servo rotation [us/deg]."""
        return (self.max_pulse_us - self.min_pulse_us) / self.angle_range_deg

    @property
    def gain_us_per_deg(self) -> float:
        """Signed pulse change per degree of servo angle: ``direction * us/deg`` [us/deg]."""
        return self.direction * self.microseconds_per_degree

    def unclamped_pulse_us(self, angle_deg: ArrayLike) -> FloatArray:
        """Pulse widths [us] for servo angles from neutral [deg], not clamped to the limits."""
        return pulse_from_angle(
            angle_deg, self.neutral_pulse_us, self.gain_us_per_deg, -np.inf, np.inf
        )

    def pulse_us(self, angle_deg: ArrayLike) -> FloatArray:
        """Pulse widths [us] for servo angles relative to neutral [deg], clamped to the limits."""
        return pulse_from_angle(
            angle_deg,
            self.neutral_pulse_us,
            self.gain_us_per_deg,
            self.min_pulse_us,
            self.max_pulse_us,
        )

    def angle_deg(self, pulse_us: ArrayLike) -> FloatArray:
        """Servo angles relative to neutral [deg] for pulse widths [us]."""
        return angle_from_pulse(pulse_us, self.neutral_pulse_us, self.gain_us_per_deg)


@dataclass(frozen=True)
class ServoModel:
    """Servo dynamics used by the simulator.

    Attributes:
        seconds_per_60deg: no-load speed [s / 60 deg] (paper: 0.12).
        time_constant_s: optional first-order lag [s]; 0 disables it.
        delay_s: optional transport delay [s]; 0 disables it.
    """

    seconds_per_60deg: float = SERVO_SECONDS_PER_60_DEG
    time_constant_s: float = 0.0
    delay_s: float = 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.seconds_per_60deg) and self.seconds_per_60deg > 0):
            raise SpecError(
                f"servo_model.seconds_per_60deg must be > 0, got {self.seconds_per_60deg}"
            )
        for field_name in ("time_constant_s", "delay_s"):
            value = getattr(self, field_name)
            if not (np.isfinite(value) and 0.0 <= value <= 1.0):
                raise SpecError(f"servo_model.{field_name} must be in [0, 1] s, got {value}")

    @property
    def degrees_per_second(self) -> float:
        """Maximum servo speed [deg/s]."""
        return 60.0 / self.seconds_per_60deg
