"""Forward simulator: commands -> servo positions -> control-point poses -> skin.

Ideal servos (``dynamics=False``) are where they are told to be, within their limits. With
``dynamics=True`` each servo follows its commanded angle as the spec's servo model says:

* the command reaches the servo ``delay_s`` late (transport delay; zero-order hold per tick);
* the servo turns toward it at most at the rated speed (``60 deg / seconds_per_60deg``);
* with ``time_constant_s > 0`` it approaches the target as a first-order lag
  (``d angle/dt = (target - angle) / tau``), the speed limit still capping the rate.

Within a tick the target is piecewise constant, so the motion is integrated in closed form
(linear at full speed, then exponential), exactly and without sub-steps. Skin is the exact LBS
forward kinematics (:class:`facekit.runtime.skin_model.SkinModel`).
"""

from __future__ import annotations

from collections import deque
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import RuntimeLayerError
from ..spec.model import RobotSpec, ServoModel
from ..spec.transmissions import Transmissions
from ..tolerances import COMMAND_SLACK, TICK_SLACK_S
from .skin_model import SkinModel

FloatArray = NDArray[np.float64]


class SimState(NamedTuple):
    """Where the simulated robot is, after a tick (or T ticks: leading axis T).

    Attributes:
        servo_commands: (A,) the commands the servos' actual angles correspond to.
        poses: (J, 6) control-point local poses [rad, m].
        skin: (U, 3) skin displacements from neutral [m], or None when not asked for.
    """

    servo_commands: FloatArray
    poses: FloatArray
    skin: FloatArray | None


def advance_servos(
    angle_deg: FloatArray,
    target_deg: FloatArray,
    duration_s: float,
    speed_deg_s: float,
    time_constant_s: float,
) -> FloatArray:
    """Servo angles after ``duration_s`` toward a constant target, speed-limited first-order lag.

    Args:
        angle_deg: (..., A) angles now [deg].
        target_deg: (..., A) commanded angles [deg].
        duration_s: how long [s], >= 0.
        speed_deg_s: the speed limit [deg/s].
        time_constant_s: the lag's time constant [s]; 0 is a pure speed limit.
    """
    error = target_deg - angle_deg
    distance = np.abs(error)
    sign = np.sign(error)
    if time_constant_s <= 0.0:
        return angle_deg + sign * np.minimum(distance, speed_deg_s * duration_s)
    band = speed_deg_s * time_constant_s  # within it the lag is slower than the speed limit
    saturated = np.minimum(np.maximum(distance - band, 0.0) / speed_deg_s, duration_s)
    angle = angle_deg + sign * speed_deg_s * saturated
    return target_deg - (target_deg - angle) * np.exp(-(duration_s - saturated) / time_constant_s)


class Simulator:
    """A simulated robot, stepped one control tick at a time.

    Args:
        spec: the robot.
        dynamics: simulate servo speed, lag and delay (else ideal servos).
        servo_model: overrides ``spec.servo_model``.
    """

    def __init__(
        self, spec: RobotSpec, dynamics: bool = False, *, servo_model: ServoModel | None = None
    ) -> None:
        self.spec = spec
        self.dynamics = bool(dynamics)
        self.servo_model = servo_model or spec.servo_model
        self.tick_s = 1.0 / spec.control_rate_hz
        self.transmissions = Transmissions.from_spec(spec)
        self.skin_model = SkinModel.from_spec(spec)
        delay_ticks, rest = divmod(self.servo_model.delay_s, self.tick_s)
        if self.tick_s - rest < TICK_SLACK_S:  # a delay of whole ticks up to rounding
            delay_ticks, rest = delay_ticks + 1, 0.0
        self._delay_ticks = int(delay_ticks)
        self._switch_s = float(rest)  # time into a tick at which the delayed target changes
        self.reset()

    @property
    def num_actuators(self) -> int:
        """A."""
        return len(self.spec.actuators)

    @property
    def servo_angles_deg(self) -> FloatArray:
        """(A,) the servos' current angles from neutral [deg]."""
        return self._angle.copy()

    def reset(self) -> None:
        """Back to neutral, with an empty command history."""
        self._angle = np.zeros(self.num_actuators)
        self._history: deque[FloatArray] = deque(
            [np.zeros(self.num_actuators)] * (self._delay_ticks + 2),
            maxlen=self._delay_ticks + 2,
        )

    def _validate(self, commands: FloatArray, batch: bool) -> FloatArray:
        try:
            values = np.asarray(commands, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise RuntimeLayerError(f"commands must be numbers: {error}") from None
        shape = "(T, A)" if batch else "(A,)"
        if values.ndim != (2 if batch else 1) or values.shape[-1] != self.num_actuators:
            raise RuntimeLayerError(
                f"commands must be {shape} with A = {self.num_actuators}, got shape {values.shape}"
            )
        if not np.all(np.isfinite(values)):
            raise RuntimeLayerError("commands have NaN or infinite values")
        return self.transmissions.clamp(values)

    def _tick(self, target_deg: FloatArray) -> None:
        self._history.append(target_deg)
        model = self.servo_model
        speed = model.degrees_per_second
        newest = self._history[-1 - self._delay_ticks]
        if self._switch_s > 0.0:
            older = self._history[-2 - self._delay_ticks]
            self._angle = advance_servos(
                self._angle, older, self._switch_s, speed, model.time_constant_s
            )
            remaining = self.tick_s - self._switch_s
        else:
            remaining = self.tick_s
        self._angle = advance_servos(self._angle, newest, remaining, speed, model.time_constant_s)

    def _servo_commands(self, commands: FloatArray) -> FloatArray:
        """Servo commands (T, A) for validated commands (T, A), advancing the state."""
        if not self.dynamics:
            if len(commands):
                self._angle = self.transmissions.angle_deg(commands[-1])
            return commands
        targets = self.transmissions.angle_deg(commands)
        if self.servo_model.time_constant_s == 0.0 and self._switch_s == 0.0:
            angles = self._follow_speed_limited(targets)
        else:
            angles = np.empty_like(targets)
            for k, target in enumerate(targets):
                self._tick(target)
                angles[k] = self._angle
        return self.transmissions.clamp(self.transmissions.command(angles))

    def _follow_speed_limited(self, targets: FloatArray) -> FloatArray:
        """Pure speed limit, whole-tick delay: servos land on their (delayed) targets whenever
        these move less than one tick of travel, so only the other ticks are stepped one by one.
        Same result as :meth:`_tick` per tick."""
        count, delay = len(targets), self._delay_ticks
        history = np.array(self._history)  # (delay + 2, A), oldest first
        delayed = np.concatenate([history[len(history) - delay :], targets])[:count]
        step = self.servo_model.degrees_per_second * self.tick_s
        angles = np.empty_like(targets)
        angle = self._angle
        start = 0
        while start < count:
            stop = min(start + 512, count)
            chain = np.vstack([angle[None], delayed[start : stop - 1]])
            fast = np.any(np.abs(delayed[start:stop] - chain) > step, axis=1)
            reach = int(np.argmax(fast)) if fast.any() else stop - start
            angles[start : start + reach] = delayed[start : start + reach]
            if reach:
                angle = delayed[start + reach - 1]
            k = start + reach
            while k < stop:  # behind: move at full speed until on target again
                angle = advance_servos(angle, delayed[k], self.tick_s, step / self.tick_s, 0.0)
                # on target (up to rounding): back to the fast path from the next tick
                caught_up = bool(np.all(np.abs(angle - delayed[k]) <= COMMAND_SLACK))
                if caught_up:
                    angle = delayed[k]
                angles[k] = angle
                k += 1
                if caught_up:
                    break
            start = k
        self._angle = angle.copy()
        for target in targets[-len(history) :]:
            self._history.append(target)
        return angles

    def step(self, commands: FloatArray, with_skin: bool = True) -> SimState:
        """Send commands (A,) for one tick; the state at the tick's end."""
        state = self.run(self._validate(commands, batch=False)[None], with_skin=with_skin)
        return SimState(
            state.servo_commands[0],
            state.poses[0],
            None if state.skin is None else state.skin[0],
        )

    def run(self, commands: FloatArray, with_skin: bool = True) -> SimState:
        """Send T ticks of commands (T, A), continuing from the current state.

        Returns:
            The state after each tick: (T, A), (T, J, 6) and (T, U, 3) or None.
        """
        servo = self._servo_commands(self._validate(commands, batch=True))
        poses = self.spec.poses_from_commands(servo)
        skin = self.skin_model.displacements(servo) if with_skin else None
        return SimState(servo, poses, skin)
