"""The one conversion between actuator commands and servo pulses, for every actuator of a spec.

``command -> servo angle`` is the actuator's transmission (:mod:`facekit.spec.transmissions`),
``servo angle -> pulse`` its calibration (:mod:`facekit.spec.servo`). :class:`PulseMap` does
both for all A actuators at once and back again, and owns the step to the wire: the servo
protocol carries whole microseconds, so each actuator's *wire limits* are the pulses at its
command limits rounded inwards (the firmware's clamp is never looser than the host's), and
:meth:`PulseMap.to_wire` rounds and clamps pulses to them. A pulse counts as clamped only if
it lies outside the pulses of the command limits themselves (by more than
:data:`facekit.tolerances.PULSE_TOLERANCE_US`): a command exactly at a limit, whose pulse the
inward rounding moves by up to a microsecond, is not an excursion.

The runtime (playback), every servo backend, the serial protocol's limit records and the
calibration tool use this map, so no two of them can disagree about a pulse.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import SafetyError
from ..tolerances import PULSE_TOLERANCE_US
from .servo import angle_from_pulse, pulse_from_angle
from .transmissions import Transmissions

if TYPE_CHECKING:
    from .model import RobotSpec

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


class WireLimits(NamedTuple):
    """Whole-microsecond pulse limits of A actuators, what the firmware is told to clamp to.

    Attributes:
        low: (A,) lowest pulse [us]: the lower end of the command limits' pulses, rounded up.
        high: (A,) highest pulse [us]: the upper end, rounded down.
        neutral: (A,) neutral pulse [us], rounded and inside ``[low, high]``.
    """

    low: IntArray
    high: IntArray
    neutral: IntArray


class WirePulses(NamedTuple):
    """Pulses ready for the wire.

    Attributes:
        pulses: (A,) whole microseconds, inside the wire limits.
        clamped: how many of the given pulses lay outside their command limits' pulses.
    """

    pulses: IntArray
    clamped: int


@dataclass(frozen=True)
class PulseMap:
    """Commands (..., A) <-> pulses (..., A) [us] for the actuators of a spec.

    Attributes:
        transmissions: the actuators' command <-> angle conversions and command limits.
        neutral_us: (A,) pulse at neutral [us].
        gain_us_per_deg: (A,) ``direction * microseconds_per_degree`` [us/deg].
        min_us: (A,) calibrated lowest pulse [us].
        max_us: (A,) calibrated highest pulse [us].
    """

    transmissions: Transmissions
    neutral_us: FloatArray
    gain_us_per_deg: FloatArray
    min_us: FloatArray
    max_us: FloatArray

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> PulseMap:
        """The pulse map of every actuator of ``spec``, in the spec's order."""
        calibrations = [a.calibration for a in spec.actuators]
        return cls(
            transmissions=Transmissions.from_spec(spec),
            neutral_us=np.array([c.neutral_pulse_us for c in calibrations], dtype=np.float64),
            gain_us_per_deg=np.array([c.gain_us_per_deg for c in calibrations], dtype=np.float64),
            min_us=np.array([c.min_pulse_us for c in calibrations], dtype=np.float64),
            max_us=np.array([c.max_pulse_us for c in calibrations], dtype=np.float64),
        )

    @property
    def num_actuators(self) -> int:
        """A."""
        return len(self.neutral_us)

    def pulses(self, commands: ArrayLike) -> FloatArray:
        """Pulses [us] for commands (..., A), clipped to the command limits first.

        Equal, bit for bit, to each actuator's :meth:`~facekit.spec.actuators.Actuator.pulse_us`.
        """
        angles = self.transmissions.angle_deg(np.asarray(commands, dtype=np.float64))
        return pulse_from_angle(
            angles, self.neutral_us, self.gain_us_per_deg, self.min_us, self.max_us
        )

    def commands(self, pulses_us: ArrayLike) -> FloatArray:
        """Commands for pulses (..., A) [us]: the inverse of :meth:`pulses` (not clipped)."""
        angles = angle_from_pulse(pulses_us, self.neutral_us, self.gain_us_per_deg)
        return self.transmissions.command(angles)

    @cached_property
    def limit_pulses_us(self) -> FloatArray:
        """(A, 2) the pulses [us] at each actuator's command limits, lower pulse first."""
        ends = self.pulses(np.stack([self.transmissions.lower, self.transmissions.upper]))
        return np.sort(ends.T, axis=1)

    @cached_property
    def wire_limits(self) -> WireLimits:
        """The whole-microsecond limits: :attr:`limit_pulses_us` rounded inwards."""
        ends = self.limit_pulses_us
        low = np.array([math.ceil(p - PULSE_TOLERANCE_US) for p in ends[:, 0]], dtype=np.int64)
        high = np.array([math.floor(p + PULSE_TOLERANCE_US) for p in ends[:, 1]], dtype=np.int64)
        neutral = np.clip(np.rint(self.pulses(np.zeros(self.num_actuators))), low, high)
        return WireLimits(low, high, neutral.astype(np.int64))

    def to_wire(self, pulses_us: ArrayLike) -> WirePulses:
        """Round pulses (A,) [us] to whole microseconds inside the wire limits.

        Returns:
            The pulses to send, and how many were clamped: outside the pulses of their
            command limits by more than :data:`~facekit.tolerances.PULSE_TOLERANCE_US`
            (rounding at a limit is not a clamp).

        Raises:
            SafetyError: wrong shape or a non-finite pulse (nothing may be sent then).
        """
        try:
            pulses = np.asarray(pulses_us, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise SafetyError(f"servo pulses must be numbers: {error}") from None
        if pulses.shape != (self.num_actuators,):
            raise SafetyError(f"pulses must have shape ({self.num_actuators},), got {pulses.shape}")
        if not np.all(np.isfinite(pulses)):
            raise SafetyError("refusing to send non-finite servo pulses")
        limits = self.wire_limits
        ends = self.limit_pulses_us
        beyond = (pulses < ends[:, 0] - PULSE_TOLERANCE_US) | (
            pulses > ends[:, 1] + PULSE_TOLERANCE_US
        )
        safe = np.clip(np.rint(pulses).astype(np.int64), limits.low, limits.high)
        return WirePulses(safe, int(np.count_nonzero(beyond)))
