"""Servo I/O backends behind one small interface.

Every backend takes :class:`ServoFrame` objects (one per control tick: time, actuator
commands, the pulses they map to and the coefficients they came from) and is chosen by name:

* ``sim`` (default): no hardware; records every frame, and optionally steps a simulator.
* ``serial``: the facekit binary protocol to an ESP32 with two PCA9685 boards
  (:mod:`facekit.io.serial_backend`, ``docs/protocol.md``).
* ``livelink``: a Live Link Face CSV of the played coefficients, appended and flushed frame by
  frame so a crash keeps what was played, optionally streamed as JSON over UDP to a virtual
  twin (format in ``docs/protocol.md``).

Whatever a caller passes, a backend never emits a pulse outside the actuator's limits
(:meth:`facekit.spec.pulses.PulseMap.to_wire`): it clamps, counts the clamp and reports it.
"""

from __future__ import annotations

import json
import os
import socket
from collections.abc import Callable
from pathlib import Path
from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, live_link_csv_name
from ..errors import OutputError, ServoIOError, require_choice
from ..spec.model import RobotSpec
from ..spec.pulses import PulseMap
from .coefficients import LIVELINK_HEADER, livelink_row
from .protocol import DeviceStatus

#: Backend names accepted by :func:`create_backend`.
BACKENDS: tuple[str, ...] = ("sim", "serial", "livelink")

#: How many reported problems a backend keeps for :meth:`ServoBackend.status`.
MAX_KEPT_ERRORS = 20

FloatArray = NDArray[np.float64]


class ServoFrame(NamedTuple):
    """What the runtime sends on one control tick.

    Attributes:
        time_s: playback time of the tick [s].
        commands: (A,) actuator commands (after the safety guard).
        pulses_us: (A,) the pulses those commands map to [us].
        coefficients: (51,) the coefficients played on this tick, or None (neutral, idle).
        head_pose: (3,) head yaw, pitch, roll [rad], or None.
    """

    time_s: float
    commands: FloatArray
    pulses_us: FloatArray
    coefficients: FloatArray | None = None
    head_pose: FloatArray | None = None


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
        device: the serial device's last STATUS, or None.
    """

    backend: str
    connected: bool
    frames_sent: int
    frames_dropped: int
    clamped: int
    reconnects: int
    errors: tuple[str, ...]
    device: DeviceStatus | None = None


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

    def __enter__(self) -> BaseBackend:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SimBackend(BaseBackend):
    """No hardware: records every frame (and steps a simulator, if given).

    Args:
        spec: the robot.
        simulator: optional object with ``step(commands)``; its results are kept in
            :attr:`simulated`.
        on_event: see :class:`BaseBackend`.
    """

    name = "sim"

    def __init__(
        self,
        spec: RobotSpec,
        *,
        simulator: Any | None = None,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        super().__init__(spec, on_event=on_event)
        self.simulator = simulator
        self.simulated: list[Any] = []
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


def parse_host_port(text: str) -> tuple[str, int]:
    """``"host:port"`` -> (host, port); raises ServoIOError if malformed."""
    host, _, port_text = text.rpartition(":")
    try:
        port = int(port_text)
    except ValueError:
        port = -1
    if not host or not 0 < port < 65536:
        raise ServoIOError(f"stream address {text!r} must be HOST:PORT, e.g. 127.0.0.1:11111")
    return host, port


class LiveLinkBackend(BaseBackend):
    """A Live Link Face CSV of the played coefficients, optionally streamed as JSON over UDP.

    Every frame is appended and flushed, so a crash keeps everything played until then.

    Args:
        spec: the robot (for the pulse bookkeeping shared with the other backends).
        path: the CSV to write.
        stream: optional ``"HOST:PORT"`` to send one JSON datagram per frame to.
        subject: subject name put in every datagram.
        timecode_fps: the CSV timecode's frame rate [Hz].
        on_event: see :class:`BaseBackend`.
    """

    name = "livelink"

    def __init__(
        self,
        spec: RobotSpec,
        path: str | os.PathLike[str],
        *,
        stream: str | None = None,
        subject: str = "facekit",
        timecode_fps: float = 60.0,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        super().__init__(spec, on_event=on_event)
        self.path = Path(path)
        self.address = parse_host_port(stream) if stream else None
        self.subject = subject
        self.timecode_fps = float(timecode_fps)
        self._file: Any = None
        self._socket: socket.socket | None = None
        self._start: float | None = None
        self._names = [live_link_csv_name(n) for n in BLENDSHAPE_NAMES]
        self.datagrams_failed = 0

    def open(self) -> None:
        if self._file is not None:
            return
        try:
            self._file = self.path.open("w", encoding="utf-8", newline="")
        except OSError as error:
            raise OutputError(f"{self.path}: cannot be written ({error.strerror})") from None
        self._file.write(",".join(LIVELINK_HEADER) + "\n")
        self._file.flush()
        if self.address is not None:
            self._socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(self, frame: ServoFrame) -> None:
        if self._file is None:
            raise ServoIOError("livelink backend: send() before open()")
        self.safe_pulses(frame)
        values = (
            np.zeros(len(BLENDSHAPE_NAMES))
            if frame.coefficients is None
            else np.asarray(frame.coefficients, dtype=np.float64)
        )
        if self._start is None:
            self._start = float(frame.time_s)
        elapsed = float(frame.time_s) - self._start
        try:
            self._file.write(
                livelink_row(elapsed, values, frame.head_pose, self.timecode_fps) + "\n"
            )
            self._file.flush()
        except OSError as error:  # a full disk must not stop the robot
            self.frames_dropped += 1
            if self.frames_dropped == 1:
                self.report(f"livelink: cannot write {self.path}: {error.strerror}")
            return
        if self._socket is not None and self.address is not None:
            self._datagram(elapsed, values, frame.head_pose)
        self.frames_sent += 1

    def _datagram(self, elapsed: float, values: FloatArray, head: FloatArray | None) -> None:
        assert self._socket is not None and self.address is not None
        message = {
            "format": "facekit-livelink",
            "version": 1,
            "subject": self.subject,
            "frame": self.frames_sent,
            "time": round(elapsed, 6),
            "blendshapes": {n: float(v) for n, v in zip(self._names, values, strict=True)},
            "head": None if head is None else {
                "yaw": float(head[0]), "pitch": float(head[1]), "roll": float(head[2]),
            },
        }  # fmt: skip
        try:
            self._socket.sendto(json.dumps(message).encode(), self.address)
        except OSError as error:
            # a twin that is not listening must not stop the robot
            self.datagrams_failed += 1
            if self.datagrams_failed == 1:
                self.report(f"livelink: cannot stream to {self.address}: {error.strerror}")

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None
        if self._socket is not None:
            self._socket.close()
            self._socket = None


def create_backend(name: str, spec: RobotSpec, **options: Any) -> ServoBackend:
    """Build a backend by name (not opened yet).

    Args:
        name: one of :data:`BACKENDS`.
        spec: the robot.
        **options: the backend's keyword arguments: ``sim``: ``simulate`` (step
            :class:`facekit.runtime.simulator.Simulator`), ``simulator``; ``serial``: ``port``
            (required) and :class:`facekit.io.serial_backend.SerialBackend`'s options;
            ``livelink``: ``path`` (required), ``stream``, ``subject``, ``timecode_fps``; all:
            ``on_event``.

    Raises:
        InvalidChoiceError: unknown backend.
        ServoIOError: a required option is missing or an option is unknown.
    """
    require_choice("servo backend", name, BACKENDS)
    try:
        if name == "sim":
            simulate = bool(options.pop("simulate", False))
            if simulate and options.get("simulator") is None:
                options["simulator"] = _default_simulator(spec)
            return SimBackend(spec, **options)
        if name == "serial":
            from .serial_backend import SerialBackend

            if not options.get("port"):
                raise ServoIOError("the serial backend needs a port, e.g. port='/dev/ttyUSB0'")
            return SerialBackend(spec, options.pop("port"), **options)
        if not options.get("path"):
            raise ServoIOError("the livelink backend needs path='take.csv' for its recording")
        return LiveLinkBackend(spec, options.pop("path"), **options)
    except TypeError as error:
        raise ServoIOError(f"{name} backend: {error}") from None


def _default_simulator(spec: RobotSpec) -> Any:
    try:
        from ..runtime.simulator import Simulator
    except ImportError as error:
        raise ServoIOError(f"simulate=True needs facekit.runtime.simulator: {error}") from None
    return Simulator(spec, dynamics=True)
