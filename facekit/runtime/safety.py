"""Hardware safety that holds whatever backend or model drives the robot.

Two gates:

* :func:`check_coefficients` refuses NaN, infinite or out-of-range coefficients before IK
  (ARKit coefficients live in [0, 1]; excursions within a small tolerance are clipped).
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

from ..arkit import BLENDSHAPE_NAMES
from ..errors import SafetyError
from ..spec.model import RobotSpec
from ..spec.transmissions import Transmissions
from .decoder import as_coefficients

FloatArray = NDArray[np.float64]

#: Coefficients this far outside [0, 1] are clipped silently; further out they are refused.
COEFFICIENT_TOLERANCE = 0.01


def check_coefficients(
    coefficients: FloatArray, *, tolerance: float = COEFFICIENT_TOLERANCE
) -> FloatArray:
    """Validate coefficients before IK and clip tiny excursions.

    Args:
        coefficients: (51,) or (T, 51) in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        tolerance: how far outside [0, 1] a value may lie and still be clipped; ``math.inf``
            clips every finite value (an explicit user choice, e.g. ``--clip``).

    Returns:
        The coefficients clipped to [0, 1], same shape.

    Raises:
        SafetyError: a value is NaN or infinite, or lies more than ``tolerance`` outside
            [0, 1]; the message names the first such frame and channel.
        RuntimeLayerError: the array does not have 51 channels.
    """
    values = as_coefficients(coefficients)
    table = np.atleast_2d(values)
    finite = np.isfinite(table)
    bad = ~finite | (np.where(finite, table, 0.0) < -tolerance) | (table > 1.0 + tolerance)
    if np.any(bad):
        frame, channel = (int(i) for i in np.argwhere(bad)[0])
        where = f"frame {frame}, " if values.ndim == 2 else ""
        raise SafetyError(
            f"coefficient {BLENDSHAPE_NAMES[channel]} = {float(table[frame, channel])!r} ({where}"
            f"{int(bad.sum())} value(s) in all) is not in [0, 1] (tolerance {tolerance}); "
            "coefficients must be finite ARKit weights in [0, 1] (to accept a model's overshoot, "
            "clip them explicitly, e.g. facekit simulate --clip)"
        )
    return np.clip(values, 0.0, 1.0)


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
        coefficient_tolerance: see :func:`check_coefficients`.

    Raises:
        SafetyError: a duration is not a finite positive number.
    """

    def __init__(
        self,
        spec: RobotSpec,
        *,
        watchdog_s: float = 0.2,
        ease_s: float = 1.0,
        coefficient_tolerance: float = COEFFICIENT_TOLERANCE,
    ) -> None:
        for name, value in (("watchdog_s", watchdog_s), ("ease_s", ease_s)):
            if not (math.isfinite(value) and value > 0.0):
                raise SafetyError(f"{name} must be a finite number of seconds > 0, got {value!r}")
        if not (coefficient_tolerance >= 0.0):
            raise SafetyError(f"coefficient_tolerance must be >= 0, got {coefficient_tolerance!r}")
        self.spec = spec
        self.watchdog_s = float(watchdog_s)
        self.ease_s = float(ease_s)
        self.coefficient_tolerance = float(coefficient_tolerance)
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

    def check_coefficients(self, coefficients: FloatArray) -> FloatArray:
        """:func:`check_coefficients` with this guard's tolerance."""
        return check_coefficients(coefficients, tolerance=self.coefficient_tolerance)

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
