"""Actuators: servos that drive control points (or the neck), and their transmissions.

An actuator's *command* ``u`` is dimensionless, 0 at neutral, limited to ``[lower, upper]``
within ``[-1, 1]``. It moves its control point's local pose linearly by ``u * pose_per_unit``
(see :mod:`facekit.kinematics`). A servo may also move further control points through
*couplings* (more tendons on the same horn, or handles mounted on the jaw it drives), each by
its own ``u * pose_per_unit``: one servo then shapes a coordinated motion of several points,
which is how a small servo budget reaches more of the face. The transmission turns ``u`` into
a servo angle, the servo's calibration turns that angle into a PWM pulse width; both
conversions live here so that the design, the runtime and the firmware protocol agree.

Transmissions:
    * ``pulley``: a tendon wound on a pulley of radius r; displacement = r * angle (linear).
    * ``rocker``: a tendon on a rocker arm of length r; displacement = r * sin(angle).
    * ``linkage``: the jaw's ball-joint linkage and the neck; pose linear in the angle.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import SpecError, require_choice

ACTUATOR_MODULES: tuple[str, ...] = ("face", "jaw", "neck")
TRANSMISSIONS: tuple[str, ...] = ("pulley", "rocker", "linkage")

#: Channels per PCA9685 board.
CHANNELS_PER_BOARD = 16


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
        if not (400.0 <= self.min_pulse_us < self.max_pulse_us <= 2600.0):
            raise SpecError(
                "servo calibration needs 400 <= min_pulse_us < max_pulse_us <= 2600 us, got "
                f"{self.min_pulse_us}..{self.max_pulse_us}"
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

    def pulse_us(self, angle_deg: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Pulse widths [us] for servo angles relative to neutral [deg], clamped to the limits."""
        pulse = (
            self.neutral_pulse_us
            + self.direction * np.asarray(angle_deg) * self.microseconds_per_degree
        )
        return np.clip(pulse, self.min_pulse_us, self.max_pulse_us)

    def angle_deg(self, pulse_us: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Servo angles relative to neutral [deg] for pulse widths [us]."""
        return (
            (np.asarray(pulse_us) - self.neutral_pulse_us)
            * self.direction
            / self.microseconds_per_degree
        )


@dataclass(frozen=True)
class ServoChannel:
    """Where a servo is wired: PCA9685 board index and channel on it."""

    board: int
    channel: int

    def __post_init__(self) -> None:
        if not (0 <= self.board < 62):
            raise SpecError(
                f"servo board index must be in 0..61 (PCA9685 addresses), got {self.board}"
            )
        if not (0 <= self.channel < CHANNELS_PER_BOARD):
            raise SpecError(
                f"servo channel must be in 0..{CHANNELS_PER_BOARD - 1}, got {self.channel}"
            )

    @property
    def index(self) -> int:
        """Global channel number: ``board * 16 + channel``."""
        return self.board * CHANNELS_PER_BOARD + self.channel


def _checked_pose(pose_per_unit: NDArray[np.float64], what: str) -> NDArray[np.float64]:
    pose = np.asarray(pose_per_unit, dtype=np.float64)
    if pose.shape != (6,) or not np.all(np.isfinite(pose)) or not np.any(pose):
        raise SpecError(f"{what}: pose_per_unit must be 6 finite numbers, not all 0")
    return pose


@dataclass(frozen=True)
class Coupling:
    """A further control point that an actuator moves with its own.

    Attributes:
        control_point: name of the coupled control point.
        pose_per_unit: (6,) [rad x3, m x3] its local pose at command +1.
        lever_mm: radius on the servo horn (or arm) of its tendon [mm].
    """

    control_point: str
    pose_per_unit: NDArray[np.float64]
    lever_mm: float

    def __post_init__(self) -> None:
        pose = _checked_pose(self.pose_per_unit, f"coupling to {self.control_point!r}")
        if not self.control_point:
            raise SpecError("a coupling must name the control point it moves")
        if not (np.isfinite(self.lever_mm) and self.lever_mm > 0.0):
            raise SpecError(
                f"coupling to {self.control_point!r}: lever_mm must be > 0, got {self.lever_mm}"
            )
        object.__setattr__(self, "pose_per_unit", pose)
        object.__setattr__(self, "lever_mm", float(self.lever_mm))


@dataclass(frozen=True)
class Actuator:
    """One servo and what it drives.

    Attributes:
        name: unique name, e.g. ``"mouth_corner_left.a0"``.
        module: ``"face"`` (tendon-driven skin), ``"jaw"`` (linkage) or ``"neck"``.
        control_point: name of the driven control point; ``""`` for neck actuators.
        pose_per_unit: (6,) [rad x3, m x3] local pose of that control point at command +1
            (neck: the head's rotation vector in its first three entries).
        lower: lowest command, in [-1, 0].
        upper: highest command, in [0, 1].
        transmission: one of :data:`TRANSMISSIONS`.
        lever_mm: pulley radius or rocker-arm length [mm] (informative for linkages).
        half_range_deg: servo rotation from neutral at ``|u| = 1`` [deg].
        channel: where the servo is wired.
        calibration: its pulse calibration.
        couplings: further control points the servo moves (none for the neck).
    """

    name: str
    module: str
    control_point: str
    pose_per_unit: NDArray[np.float64]
    lower: float
    upper: float
    transmission: str
    lever_mm: float
    half_range_deg: float
    channel: ServoChannel
    calibration: ServoCalibration = field(default_factory=ServoCalibration)
    couplings: tuple[Coupling, ...] = ()

    def __post_init__(self) -> None:
        require_choice(f"module of actuator {self.name!r}", self.module, ACTUATOR_MODULES)
        require_choice(f"transmission of actuator {self.name!r}", self.transmission, TRANSMISSIONS)
        pose = _checked_pose(self.pose_per_unit, f"actuator {self.name!r}")
        couplings = tuple(self.couplings)
        driven = [self.control_point] + [c.control_point for c in couplings]
        if self.module == "neck" and couplings:
            raise SpecError(f"actuator {self.name!r}: neck actuators have no couplings")
        if len(set(driven)) != len(driven):
            raise SpecError(
                f"actuator {self.name!r}: each control point may appear once among its own "
                f"and its couplings, got {driven}"
            )
        if not (-1.0 <= self.lower <= 0.0 <= self.upper <= 1.0) or self.lower == self.upper:
            raise SpecError(
                f"actuator {self.name!r}: command limits need -1 <= lower <= 0 <= upper <= 1 and "
                f"lower < upper, got [{self.lower}, {self.upper}]"
            )
        if (self.module == "neck") != (self.control_point == ""):
            raise SpecError(
                f"actuator {self.name!r}: neck actuators drive no control point, all others one"
            )
        if not (0.0 < self.half_range_deg <= 90.0):
            raise SpecError(
                f"actuator {self.name!r}: half_range_deg must be in (0, 90], got {self.half_range_deg}"
            )
        if not (np.isfinite(self.lever_mm) and self.lever_mm > 0.0):
            raise SpecError(f"actuator {self.name!r}: lever_mm must be > 0, got {self.lever_mm}")
        for limit in (self.lower, self.upper):
            angle = float(self.servo_angle_deg(limit))
            unclamped = self.calibration.neutral_pulse_us + (
                self.calibration.direction * angle * self.calibration.microseconds_per_degree
            )
            if not (
                self.calibration.min_pulse_us - 1e-6
                <= unclamped
                <= self.calibration.max_pulse_us + 1e-6
            ):
                raise SpecError(
                    f"actuator {self.name!r}: command {limit} needs a {unclamped:.1f} us pulse, outside "
                    f"its calibrated [{self.calibration.min_pulse_us}, {self.calibration.max_pulse_us}] us"
                )
        object.__setattr__(self, "pose_per_unit", pose)
        object.__setattr__(self, "couplings", couplings)
        object.__setattr__(self, "lower", float(self.lower))
        object.__setattr__(self, "upper", float(self.upper))

    @property
    def driven(self) -> tuple[tuple[str, NDArray[np.float64]], ...]:
        """(control point, pose per unit command) of its own point, then of its couplings."""
        if self.module == "neck":
            return ()
        own = ((self.control_point, self.pose_per_unit),)
        return own + tuple((c.control_point, c.pose_per_unit) for c in self.couplings)

    def servo_angle_deg(self, command: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Servo angle from neutral [deg] for a command (clipped to the command limits)."""
        u = np.clip(np.asarray(command, dtype=np.float64), self.lower, self.upper)
        if self.transmission == "rocker":
            return np.degrees(np.arcsin(u * np.sin(np.radians(self.half_range_deg))))
        return u * self.half_range_deg

    def command_from_angle(self, angle_deg: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Inverse of :meth:`servo_angle_deg` (not clipped)."""
        angle = np.asarray(angle_deg, dtype=np.float64)
        if self.transmission == "rocker":
            return np.sin(np.radians(angle)) / np.sin(np.radians(self.half_range_deg))
        return angle / self.half_range_deg

    def pulse_us(self, command: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """PWM pulse [us] for a command; always inside the calibrated limits."""
        return self.calibration.pulse_us(self.servo_angle_deg(command))

    @property
    def stroke_mm(self) -> float:
        """Control-point travel between the command limits [mm] (translation part)."""
        return float(np.linalg.norm(self.pose_per_unit[3:]) * (self.upper - self.lower) * 1e3)

    @property
    def rotation_range_deg(self) -> float:
        """Control-point rotation between the command limits [deg] (rotation part)."""
        return float(np.degrees(np.linalg.norm(self.pose_per_unit[:3])) * (self.upper - self.lower))
