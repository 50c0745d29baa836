"""The ``sim`` backend: no hardware; records every frame, and optionally steps a simulator."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ...runtime.servo_io import ServoFrame
from ...spec.model import RobotSpec
from .base import BaseBackend

FloatArray = NDArray[np.float64]


class Stepper(Protocol):
    """A simulation advanced one control tick per frame (:class:`facekit.runtime.Simulator`)."""

    def step(self, commands: FloatArray) -> object:
        """Advance by one tick towards ``commands`` (A,); returns the new state."""
        ...


def dynamic_simulator(spec: RobotSpec) -> Stepper:
    """The runtime's servo simulator of ``spec`` with dynamics (speed limit, lag, delay)."""
    from ...runtime.simulator import Simulator

    return Simulator(spec, dynamics=True)


class SimBackend(BaseBackend):
    """No hardware: records every frame (and steps a simulator, if given).

    Args:
        spec: the robot.
        simulator: optional simulator stepped with every frame's commands (e.g.
            :func:`dynamic_simulator`); what it returns is kept in :attr:`simulated`.
        on_event: see :class:`BaseBackend`.
    """

    name = "sim"

    def __init__(
        self,
        spec: RobotSpec,
        *,
        simulator: Stepper | None = None,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        super().__init__(spec, on_event=on_event)
        self.simulator = simulator
        self.simulated: list[object] = []
        self._times: list[float] = []
        self._commands: list[FloatArray] = []
        self._pulses: list[NDArray[np.int64]] = []
        self._estops: list[tuple[float, bool]] = []

    def send(self, frame: ServoFrame) -> None:
        pulses = self.safe_pulses(frame)
        self._times.append(float(frame.time_s))
        self._commands.append(np.array(frame.commands, dtype=np.float64))
        self._pulses.append(pulses)
        if self.simulator is not None:
            self.simulated.append(self.simulator.step(np.asarray(frame.commands)))
        self.frames_sent += 1

    def estop(self, engaged: bool) -> None:
        super().estop(engaged)
        self._estops.append((self._times[-1] if self._times else 0.0, bool(engaged)))

    @property
    def estops(self) -> tuple[tuple[float, bool], ...]:
        """(time of the last frame before it [s], engaged) for every e-stop change."""
        return tuple(self._estops)

    @property
    def times(self) -> FloatArray:
        """(T,) times of the frames received [s]."""
        return np.array(self._times)

    @property
    def commands(self) -> FloatArray:
        """(T, A) commands received."""
        return np.array(self._commands).reshape(-1, len(self.spec.actuators))

    @property
    def pulses(self) -> NDArray[np.int64]:
        """(T, A) pulses that would have gone to the servos [us]."""
        return np.array(self._pulses, dtype=np.int64).reshape(-1, len(self.spec.actuators))
