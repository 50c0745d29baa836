"""The interface the runtime drives servos through, and what flows through it.

The runtime (:class:`facekit.runtime.playback.Player`) hands a backend one :class:`ServoFrame`
per control tick and reads its health as a :class:`BackendStatus`; :class:`ServoBackend` is
the structural interface. The runtime owns it and :mod:`facekit.io.backends` implements it
(:class:`facekit.io.backends.base.BaseBackend` is the shared implementation), so the runtime
never imports io. This module imports nothing of facekit.
"""

from __future__ import annotations

from typing import NamedTuple, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


class ServoFrame(NamedTuple):
    """What the runtime sends on one control tick.

    Attributes:
        time_s: playback time of the tick [s].
        commands: (A,) actuator commands (after the safety guard).
        pulses_us: (A,) the pulses those commands map to [us]
            (:meth:`facekit.spec.pulses.PulseMap.pulses`).
        coefficients: (51,) the coefficients played on this tick, or None (neutral, idle).
        head_pose: (3,) head yaw, pitch, roll [rad], or None.
    """

    time_s: float
    commands: FloatArray
    pulses_us: FloatArray
    coefficients: FloatArray | None = None
    head_pose: FloatArray | None = None


class DeviceReport(Protocol):
    """What a device's own status record tells the host (the serial backend's is
    :class:`facekit.io.protocol.DeviceStatus`)."""

    @property
    def clamped(self) -> int:
        """Pulse values the device had to clamp to its limits (0 when the host is right)."""

    @property
    def estopped(self) -> bool:
        """The e-stop is latched on the device."""

    @property
    def watchdog_tripped(self) -> bool:
        """The device stopped hearing from the host and eased to neutral."""


class BackendStatus(NamedTuple):
    """A backend's health.

    Attributes:
        backend: its name.
        connected: able to deliver frames now.
        frames_sent: frames delivered.
        frames_dropped: frames that could not be delivered (port lost, reconnecting).
        clamped: pulse values the backend had to clamp to the limits (0 when the guard works).
        reconnects: successful reconnections after a lost connection.
        errors: the most recent problems reported, oldest first.
        device: the device's last own status report (the serial backend's
            :class:`facekit.io.protocol.DeviceStatus`), or None.
    """

    backend: str
    connected: bool
    frames_sent: int
    frames_dropped: int
    clamped: int
    reconnects: int
    errors: tuple[str, ...]
    device: DeviceReport | None = None


@runtime_checkable
class ServoBackend(Protocol):
    """The interface every backend implements."""

    name: str

    def open(self) -> None:
        """Connect (or create the output); raises ServoIOError/OutputError if impossible."""

    def send(self, frame: ServoFrame) -> None:
        """Deliver one tick. Connection trouble is reported in :meth:`status`, not raised."""

    def estop(self, engaged: bool) -> None:
        """Latch (True) or release (False) the e-stop on the hardware, where there is one."""

    def status(self) -> BackendStatus:
        """Current health."""

    def close(self) -> None:
        """Release the hardware or output; safe to call twice."""
