"""All of a spec's actuator transmissions at once: command <-> servo angle, per-tick rate bounds.

:class:`facekit.design.actuators.Actuator` converts one actuator's command to its servo angle;
the runtime needs the same conversions for every actuator of a robot per frame, vectorised,
and the command interval a servo can reach within one control tick at its rated speed. The IK
(rate limits), the simulator (servo speed) and the safety guard (slew limit) share this module,
so the three agree on what "one tick of servo motion" means.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..spec.model import RobotSpec

FloatArray = NDArray[np.float64]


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
        sine = np.sin(np.radians(self.half_range_deg))
        rocker = np.degrees(np.arcsin(np.clip(u * sine, -1.0, 1.0)))
        return np.where(self.rocker, rocker, u * self.half_range_deg)

    def command(self, angle_deg: FloatArray) -> FloatArray:
        """Commands for servo angles from neutral (..., A) [deg] (not clipped to the limits)."""
        angle = np.asarray(angle_deg, dtype=np.float64)
        sine = np.sin(np.radians(self.half_range_deg))
        rocker = np.sin(np.radians(np.clip(angle, -90.0, 90.0))) / sine
        return np.where(self.rocker, rocker, angle / self.half_range_deg)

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
