"""Transmissions: an actuator's command <-> its servo angle, one actuator or all at once.

A command ``u`` (dimensionless, 0 at neutral) turns the servo by an angle from neutral:

* ``pulley``: a tendon wound on a pulley of radius r; displacement = r * angle, so the angle
  is linear in ``u``: ``angle = u * half_range_deg``.
* ``rocker``: a tendon on a rocker arm of length r; displacement = r * sin(angle), so
  ``u = sin(angle) / sin(half_range_deg)``.
* ``linkage``: the jaw's ball-joint linkage and the neck; pose linear in the angle (as pulley).

:func:`servo_angle_deg` and :func:`command_from_angle` are those formulas; the scalar
:class:`facekit.spec.actuators.Actuator` methods and the vectorised :class:`Transmissions`
(every actuator of a spec per frame, and the command interval a servo reaches within one
control tick at its rated speed) both call them. The IK (rate limits), the simulator (servo
speed), the safety guard (slew limit) and the pulse map share :class:`Transmissions`, so they
agree on what "one tick of servo motion" means.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from .model import RobotSpec

FloatArray = NDArray[np.float64]

TRANSMISSIONS: tuple[str, ...] = ("pulley", "rocker", "linkage")


def servo_angle_deg(
    commands: ArrayLike, half_range_deg: ArrayLike, rocker: ArrayLike
) -> FloatArray:
    """Servo angles from neutral [deg] for commands (not clipped to any command limits).

    Args:
        commands: (..., A) or scalar commands in [-1, 1].
        half_range_deg: servo rotation at ``|u| = 1`` [deg], broadcastable to ``commands``.
        rocker: True where the transmission is a rocker arm, broadcastable likewise.
    """
    u = np.asarray(commands, dtype=np.float64)
    half = np.asarray(half_range_deg, dtype=np.float64)
    sine = np.sin(np.radians(half))
    arm = np.degrees(np.arcsin(np.clip(u * sine, -1.0, 1.0)))
    return np.where(rocker, arm, u * half)


def command_from_angle(
    angle_deg: ArrayLike, half_range_deg: ArrayLike, rocker: ArrayLike
) -> FloatArray:
    """Inverse of :func:`servo_angle_deg`: commands for servo angles from neutral [deg].

    Not clipped to any command limits; a rocker's angle is taken within +-90 deg, where the
    arm's travel grows with it.
    """
    angle = np.asarray(angle_deg, dtype=np.float64)
    half = np.asarray(half_range_deg, dtype=np.float64)
    arm = np.sin(np.radians(np.clip(angle, -90.0, 90.0))) / np.sin(np.radians(half))
    return np.where(rocker, arm, angle / half)


@dataclass(frozen=True)
class Transmissions:
    """Vectorised command/angle conversions of A actuators.

    Attributes:
        lower: (A,) lowest commands.
        upper: (A,) highest commands.
        half_range_deg: (A,) servo rotation at ``|u| = 1`` [deg].
        rocker: (A,) True where the transmission is a rocker arm (``u = sin(angle) / sin(half_range)``).
        step_deg: servo rotation one control tick allows at the servo model's speed [deg].
    """

    lower: FloatArray
    upper: FloatArray
    half_range_deg: FloatArray
    rocker: NDArray[np.bool_]
    step_deg: float

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> Transmissions:
        """The transmissions of every actuator of ``spec``, with its servo speed and rate."""
        return cls(
            lower=np.array([a.lower for a in spec.actuators]),
            upper=np.array([a.upper for a in spec.actuators]),
            half_range_deg=np.array([a.half_range_deg for a in spec.actuators]),
            rocker=np.array([a.transmission == "rocker" for a in spec.actuators]),
            step_deg=spec.servo_model.degrees_per_second / spec.control_rate_hz,
        )

    @property
    def num_actuators(self) -> int:
        """A."""
        return len(self.lower)

    def clamp(self, commands: FloatArray) -> FloatArray:
        """Commands (..., A) clipped to the command limits."""
        return np.clip(commands, self.lower, self.upper)

    def angle_deg(self, commands: FloatArray) -> FloatArray:
        """Servo angles from neutral [deg] for commands (..., A), clipped to the limits first."""
        u = self.clamp(np.asarray(commands, dtype=np.float64))
        return servo_angle_deg(u, self.half_range_deg, self.rocker)

    def command(self, angle_deg: FloatArray) -> FloatArray:
        """Commands for servo angles from neutral (..., A) [deg] (not clipped to the limits)."""
        return command_from_angle(angle_deg, self.half_range_deg, self.rocker)

    def rate_bounds(
        self, previous: FloatArray, step_deg: float | None = None
    ) -> tuple[FloatArray, FloatArray]:
        """Commands reachable from ``previous`` within one tick, intersected with the limits.

        Args:
            previous: (..., A) commands at the previous tick.
            step_deg: servo rotation allowed [deg]; default :attr:`step_deg` (one tick).

        Returns:
            ``(lower, upper)``, each (..., A), with ``lower <= upper`` and both inside the
            command limits (where ``previous`` lies outside the limits, the limits win).
        """
        step = self.step_deg if step_deg is None else float(step_deg)
        angle = self.angle_deg(previous)
        low = np.maximum(self.command(angle - step), self.lower)
        high = np.minimum(self.command(angle + step), self.upper)
        return np.minimum(low, self.upper), np.maximum(high, self.lower)
