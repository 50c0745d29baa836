"""Hardware safety that holds whatever backend or model drives the robot.

Two gates:

* :meth:`SafetyGuard.check` applies the one coefficient value rule before IK
  (:func:`facekit.coefficients.check_values`, the same for files and live streams: NaN or
  infinite values refused; filter overshoot within
  :data:`facekit.tolerances.COEFFICIENT_OVERSHOOT_BAND` clipped to [0, 1]; beyond it refused
  unless ``clip``; with ``strict`` anything outside [0, 1] refused).
* :class:`SafetyGuard` sits between IK and the servos. Every command it returns is inside
  every actuator's calibrated command limits (so inside its pulse limits) and within one tick
  of servo travel of the previous one; when frames stop coming it holds, then eases to
  neutral; an e-stop holds neutral until released. Non-finite commands are refused.

One call of :meth:`SafetyGuard.filter` or :meth:`SafetyGuard.idle` is one control tick.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..coefficients.values import ValueCheck, check_values
from ..errors import RuntimeLayerError, SafetyError
from ..spec.model import RobotSpec
from ..spec.transmissions import Transmissions

FloatArray = NDArray[np.float64]


def _check_time(now_s: float) -> float:
    now = float(now_s)
    if not math.isfinite(now):
        raise SafetyError(f"time must be a finite number of seconds, got {now_s!r}")
    return now


class SafetyGuard:
    """Clamp, slew-limit, watchdog and e-stop between IK and the servos.

    Args:
        spec: the robot (its command limits, servo speed and control rate).
        watchdog_s: after this long without :meth:`filter` [s], :meth:`idle` eases to neutral.
        ease_s: duration of that ease [s].
        clip: clip every finite coefficient to [0, 1], also beyond the overshoot band (the
            value rule's ``clip``, ``--clip``).
        strict: refuse any coefficient outside [0, 1] (the value rule's ``strict``).

    Raises:
        SafetyError: a duration is not a finite positive number.
        RuntimeLayerError: both ``clip`` and ``strict``.
    """

    def __init__(
        self,
        spec: RobotSpec,
        *,
        watchdog_s: float = 0.2,
        ease_s: float = 1.0,
        clip: bool = False,
        strict: bool = False,
    ) -> None:
        for name, value in (("watchdog_s", watchdog_s), ("ease_s", ease_s)):
            if not (math.isfinite(value) and value > 0.0):
                raise SafetyError(f"{name} must be a finite number of seconds > 0, got {value!r}")
        if clip and strict:
            raise RuntimeLayerError("choose clip or strict, not both")
        self.spec = spec
        self.watchdog_s = float(watchdog_s)
        self.ease_s = float(ease_s)
        self.clip = bool(clip)
        self.strict = bool(strict)
        self._transmissions = Transmissions.from_spec(spec)
        self._last = self.neutral()
        self._last_frame_s: float | None = None
        self._ease_from: FloatArray | None = None
        self._ease_start_s = 0.0
        self._estopped = False

    @property
    def num_actuators(self) -> int:
        """A."""
        return self._transmissions.num_actuators

    @property
    def estopped(self) -> bool:
        """True between :meth:`estop` and :meth:`release`."""
        return self._estopped

    @property
    def easing(self) -> bool:
        """True while the watchdog has tripped and no frame has come since."""
        return self._ease_from is not None

    @property
    def last_output(self) -> FloatArray:
        """(A,) the commands returned last (neutral before the first call)."""
        return self._last.copy()

    def neutral(self) -> FloatArray:
        """(A,) neutral commands (zeros: every actuator's neutral pulse)."""
        return np.zeros(self.num_actuators)

    def check(
        self, coefficients: FloatArray, *, source: str = "coefficients", first_frame: int = 0
    ) -> ValueCheck:
        """The one value rule (:func:`facekit.coefficients.check_values`) with this guard's
        ``clip`` / ``strict``.

        Args:
            coefficients: (51,) or (T, 51) in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
            source: what they came from, for messages.
            first_frame: index of their first frame in the take or stream, for messages.

        Returns:
            The values clipped to [0, 1] and what was clipped (summarise it once per take or
            stream: :meth:`ValueCheck.summary`, :class:`facekit.coefficients.ClipTally`).

        Raises:
            SafetyError: NaN or infinite; beyond the overshoot band without ``clip``; outside
                [0, 1] with ``strict`` (the message names the frame and channel).
            RuntimeLayerError: not 51 channels.
        """
        return check_values(
            coefficients,
            clip=self.clip,
            strict=self.strict,
            source=source,
            first_frame=first_frame,
        )

    def check_coefficients(self, coefficients: FloatArray) -> FloatArray:
        """:meth:`check`'s values: (51,) or (T, 51) clipped to [0, 1]."""
        return self.check(coefficients).values

    def _emit(self, target: FloatArray) -> FloatArray:
        low, high = self._transmissions.rate_bounds(self._last)
        out = self._transmissions.clamp(np.clip(target, low, high))
        self._last = out
        return out.copy()

    def filter(self, commands: FloatArray, now_s: float) -> FloatArray:
        """The commands to send for a new frame.

        Args:
            commands: (A,) commands from IK (or anyone).
            now_s: the frame's time [s] (any monotonic clock; feeds the watchdog).

        Returns:
            (A,) commands clamped to the limits and within one tick of servo travel of the
            previous output; neutral while e-stopped.

        Raises:
            SafetyError: ``commands`` has the wrong shape or a non-finite value (the guard's
                state is left as it was: the previous output stays the last one).
        """
        now = _check_time(now_s)
        try:
            values = np.asarray(commands, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise SafetyError(f"commands must be numbers: {error}") from None
        if values.shape != (self.num_actuators,):
            raise SafetyError(
                f"commands must have shape ({self.num_actuators},), got {values.shape}"
            )
        if not np.all(np.isfinite(values)):
            bad = [self.spec.actuators[i].name for i in np.nonzero(~np.isfinite(values))[0]]
            raise SafetyError(f"refusing non-finite commands for actuators {bad}")
        if self._estopped:
            return self.neutral()
        self._last_frame_s = now
        self._ease_from = None
        return self._emit(values)

    def idle(self, now_s: float) -> FloatArray:
        """The commands to send on a tick without a new frame (the watchdog).

        Holds the last output until ``watchdog_s`` has passed since the last frame (or since
        the first idle tick, when no frame ever came), then eases linearly to neutral over
        the following ``ease_s``, slew-limited like every output.
        """
        now = _check_time(now_s)
        if self._estopped:
            return self.neutral()
        if self._last_frame_s is None:
            self._last_frame_s = now
        if self._ease_from is None:
            if now - self._last_frame_s < self.watchdog_s:
                return self._emit(self._last)
            self._ease_from = self._last.copy()
            self._ease_start_s = self._last_frame_s + self.watchdog_s
        fraction = min(max((now - self._ease_start_s) / self.ease_s, 0.0), 1.0)
        return self._emit(self._ease_from * (1.0 - fraction))

    def estop(self) -> FloatArray:
        """Stop: from now on every call returns neutral until :meth:`release`. Returns neutral."""
        self._estopped = True
        self._ease_from = None
        self._last = self.neutral()
        return self.neutral()

    def release(self) -> None:
        """Leave the e-stop; motion resumes from neutral, slew-limited."""
        self._estopped = False
        self._last_frame_s = None
        self._ease_from = None
