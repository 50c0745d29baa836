"""Actuators: servos that drive control points (or the neck).

An actuator's *command* ``u`` is dimensionless, 0 at neutral, limited to ``[lower, upper]``
within ``[-1, 1]``. It moves its control point's local pose linearly by ``u * pose_per_unit``
(see :mod:`facekit.kinematics`). A servo may also move further control points through
*couplings* (more tendons on the same horn, or handles mounted on the jaw it drives), each by
its own ``u * pose_per_unit``: one servo then shapes a coordinated motion of several points,
which is how a small servo budget reaches more of the face. The transmission turns ``u`` into
a servo angle (:mod:`facekit.spec.transmissions`), the servo's calibration turns that angle
into a PWM pulse width (:mod:`facekit.spec.servo`); :mod:`facekit.spec.pulses` does both for
every actuator at once, so that the design, the runtime and the firmware protocol agree.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..errors import SpecError, require_choice
from .servo import ServoCalibration, ServoChannel
from .transmissions import TRANSMISSIONS, command_from_angle, servo_angle_deg

ACTUATOR_MODULES: tuple[str, ...] = ("face", "jaw", "neck")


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
            unclamped = float(self.calibration.unclamped_pulse_us(self.servo_angle_deg(limit)))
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
        return servo_angle_deg(u, self.half_range_deg, self.rocker)

    def command_from_angle(self, angle_deg: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Inverse of :meth:`servo_angle_deg` (not clipped to the command limits)."""
        return command_from_angle(angle_deg, self.half_range_deg, self.rocker)

    @property
    def rocker(self) -> bool:
        """True if the transmission is a rocker arm (``u = sin(angle) / sin(half_range)``)."""
        return self.transmission == "rocker"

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
