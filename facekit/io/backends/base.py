"""Shared bookkeeping of the servo backends: pulse limits, counters, reported problems.

Whatever a caller passes, a backend never emits a pulse outside the actuator's limits: every
backend sends :meth:`BaseBackend.safe_pulses`, which rounds and clamps through the spec's
:class:`~facekit.spec.pulses.PulseMap` (the one command <-> pulse conversion and its
whole-microsecond wire limits), counts a real excursion and reports it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Self

import numpy as np
from numpy.typing import NDArray

from ...runtime.servo_io import BackendStatus, ServoFrame
from ...spec.model import RobotSpec
from ...spec.pulses import PulseMap

#: How many reported problems a backend keeps for :meth:`BaseBackend.status`.
MAX_KEPT_ERRORS = 20


class BaseBackend:
    """Shared bookkeeping: limits, counters, reported problems, context management.

    Args:
        spec: the robot.
        on_event: called with a one-line message for every problem the backend reports
            (default: none; problems are always kept in :meth:`status`).
    """

    name = "base"

    def __init__(self, spec: RobotSpec, *, on_event: Callable[[str], None] | None = None) -> None:
        self.spec = spec
        self.pulse_map = PulseMap.from_spec(spec)
        self.on_event = on_event
        self.frames_sent = 0
        self.frames_dropped = 0
        self.clamped = 0
        self.reconnects = 0
        self._errors: list[str] = []
        self._estopped = False

    def report(self, message: str) -> None:
        """Keep a problem for :meth:`status` and pass it to ``on_event``."""
        self._errors = [*self._errors, message][-MAX_KEPT_ERRORS:]
        if self.on_event is not None:
            self.on_event(message)

    def safe_pulses(self, frame: ServoFrame) -> NDArray[np.int64]:
        """The frame's pulses, clamped to the limits (a clamp is counted and reported)."""
        pulses, clamped = self.pulse_map.to_wire(frame.pulses_us)
        if clamped:
            self.clamped += clamped
            self.report(f"{self.name}: clamped {clamped} pulse(s) to the calibrated limits")
        return pulses

    @property
    def connected(self) -> bool:
        return True

    def estop(self, engaged: bool) -> None:
        self._estopped = bool(engaged)

    def status(self) -> BackendStatus:
        return BackendStatus(
            self.name, self.connected, self.frames_sent, self.frames_dropped, self.clamped,
            self.reconnects, tuple(self._errors), None,
        )  # fmt: skip

    def open(self) -> None:
        """Nothing to connect by default."""

    def close(self) -> None:
        """Nothing to release by default."""

    def __enter__(self) -> Self:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
