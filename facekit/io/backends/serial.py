"""The serial backend: host side of the facekit protocol to an ESP32 + 2x PCA9685 board.

On :meth:`SerialBackend.open` it says HELLO, checks the protocol version and channel count,
configures the device's watchdog and sends every actuator's calibrated limits (so the firmware
clamps too). Each :meth:`SerialBackend.send` writes one SET_PULSES frame, clamped to the same
limits, and reads whatever STATUS frames have come back.

A lost port (unplugged cable, device reset, I/O error) never raises out of ``send``: it is
reported (``on_event`` and :meth:`SerialBackend.status`), frames are counted as dropped and
the backend reconnects every ``reconnect_interval_s``, repeating the whole handshake (limits
and a latched e-stop included) before it sends another pulse. A port that stays open while
nothing valid comes back for ``timeout_s`` (a crashed board, garbage) is treated the same way.
Reconnection attempts run on a background thread, so a board that takes seconds to come back
never stalls the control loop; the new connection is taken over by the next ``send``.
"""

from __future__ import annotations

import contextlib
import math
import threading
import time
from collections.abc import Callable, Mapping
from typing import Protocol

from ...errors import ServoIOError
from ...runtime.servo_io import BackendStatus, ServoFrame
from ...spec.model import RobotSpec
from ..protocol import (
    LIMIT_RECORD_SIZE,
    MAX_PAYLOAD,
    PROTOCOL_VERSION,
    ChannelLimits,
    DeviceError,
    DeviceStatus,
    Frame,
    FrameParser,
    MessageType,
    channel_limits,
    config_payload,
    contiguous_runs,
    decode_hello,
    decode_status,
    encode_frame,
    estop_payload,
    set_limits_payload,
    set_pulses_payload,
)
from .base import BaseBackend

#: Default serial speed [baud] (the sketch's).
BAUD_RATE = 115200

#: Largest number of limit records in one SET_LIMITS frame.
_LIMITS_PER_FRAME = (MAX_PAYLOAD - 2) // LIMIT_RECORD_SIZE


class Port(Protocol):
    """The part of a pyserial port the backend uses (``serial.Serial`` and its URL handlers)."""

    @property
    def in_waiting(self) -> int:
        """Bytes received and not read yet."""
        ...

    def read(self, size: int = 1) -> bytes:
        """Up to ``size`` received bytes (never blocks: the port has timeout 0)."""
        ...

    def write(self, data: bytes, /) -> int | None:
        """Send bytes."""
        ...

    def close(self) -> None:
        """Release the port."""
        ...


class _Connection:
    """One open port: framing, sequence numbers and request/answer, used by one thread."""

    def __init__(
        self, port: Port, name: str, timeout_s: float, clock: Callable[[], float], seq: int
    ) -> None:
        self.port = port
        self.name = name
        self.timeout_s = timeout_s
        self.clock = clock
        self.parser = FrameParser()
        self.seq = seq
        self.last_answer = clock()
        self.device: DeviceStatus | None = None
        self.problems: list[str] = []
        self.estop_sent = False  # the handshake latched the device's e-stop

    def write(self, message: int, payload: bytes) -> int:
        self.seq = (self.seq + 1) & 0xFFFF
        self.port.write(encode_frame(message, self.seq, payload))
        return self.seq

    def read(self) -> list[Frame]:
        waiting = self.port.in_waiting
        data = self.port.read(waiting) if waiting else b""
        frames = self.parser.feed(data) if data else []
        for frame in frames:
            self.last_answer = self.clock()
            if frame.type == MessageType.STATUS:
                try:
                    self.device = decode_status(frame.payload)
                except ServoIOError as error:
                    self.problems.append(f"serial: {error}")
        return frames

    def request(
        self, message: MessageType, payload: bytes, expect: MessageType, *, retry_s: float = 0.0
    ) -> Frame:
        """Send a frame and wait for its answer (same seq); raise if refused or silent.

        With ``retry_s`` > 0 the frame is sent again (new seq) that often until answered: a
        board that is still booting drops what it receives.
        """
        seqs = {self.write(message, payload)}
        start = self.clock()
        deadline = start + self.timeout_s
        next_retry = start + retry_s
        skipped_before = self.parser.skipped_bytes
        while self.clock() < deadline:
            if retry_s > 0 and self.clock() >= next_retry:
                seqs.add(self.write(message, payload))
                next_retry += retry_s
            for frame in self.read():
                if frame.seq not in seqs:
                    continue
                if frame.type == MessageType.STATUS:
                    status = decode_status(frame.payload)
                    if status.last_error is not DeviceError.NONE:
                        raise ServoIOError(
                            f"device on {self.name} refused {message.name}: "
                            f"{status.last_error.name}"
                        )
                if frame.type == expect:
                    return frame
            time.sleep(0.002)
        noise = self.parser.skipped_bytes - skipped_before
        hint = (
            f"; it sent {noise} bytes that are not facekit frames (wrong baud rate, or not the "
            "facekit firmware?)"
            if noise
            else "; is the facekit firmware flashed and the board powered?"
        )
        raise ServoIOError(
            f"no answer to {message.name} from {self.name} within {self.timeout_s:g} s{hint}"
        )

    def close(self) -> None:
        with contextlib.suppress(Exception):  # a dead port may fail to close in any way
            self.port.close()


class SerialBackend(BaseBackend):
    """Drive the facekit firmware over a serial port.

    Args:
        spec: the robot; its actuators' channels and calibration.
        port: a device path (``/dev/ttyUSB0``, ``COM3``) or any pyserial URL
            (``socket://host:port``, ``loop://``).
        baudrate: serial speed [baud].
        watchdog_s: the device eases to neutral after this long without a frame [s].
        ease_s: how long that ease takes [s].
        timeout_s: how long to wait for each handshake answer [s] (HELLO is repeated every
            0.1 s meanwhile, for a board that is still booting), and how long the device may
            stay silent while playing before it counts as lost.
        reconnect_interval_s: pause between reconnection attempts [s].
        on_event: called with a one-line message for every problem (lost port, reconnect).
        clock: monotonic clock [s] (tests inject one).
    """

    name = "serial"

    def __init__(
        self,
        spec: RobotSpec,
        port: str,
        *,
        baudrate: int = BAUD_RATE,
        watchdog_s: float = 0.25,
        ease_s: float = 1.0,
        timeout_s: float = 2.0,
        reconnect_interval_s: float = 0.5,
        on_event: Callable[[str], None] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(spec, on_event=on_event)
        for name, value in (
            ("watchdog_s", watchdog_s),
            ("ease_s", ease_s),
            ("timeout_s", timeout_s),
            ("reconnect_interval_s", reconnect_interval_s),
        ):
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
                raise ServoIOError(f"{name} must be a finite number of seconds >= 0, got {value!r}")
        self.port = str(port)
        self.baudrate = int(baudrate)
        self.timeout_s = float(timeout_s)
        self.reconnect_interval_s = float(reconnect_interval_s)
        self.clock = clock
        self._config = config_payload(round(watchdog_s * 1000), round(ease_s * 1000))
        self._device_limits = channel_limits(spec)
        # every channel is inside the protocol's MAX_CHANNELS: the spec refuses any other
        self._channels = [a.channel.index for a in spec.actuators]
        self._link: _Connection | None = None
        self._device: DeviceStatus | None = None
        self._seq = 0
        self._ever_connected = False
        self._failure_reported = False
        self._next_attempt = 0.0
        # reconnection in the background: the worker hands over a connection or a failure
        self._lock = threading.Lock()
        self._worker: threading.Thread | None = None
        self._handover: _Connection | ServoIOError | None = None
        self._closing = threading.Event()
        self.firmware: tuple[int, int] | None = None

    # ------------------------------------------------------------------ connection

    @property
    def connected(self) -> bool:
        return self._link is not None

    def open(self) -> None:
        """Connect and handshake; raises ServoIOError with the reason if that fails."""
        if self._link is None:
            self._closing.clear()
            self._adopt(self._connect())

    def _connect(self) -> _Connection:
        """Open the port and handshake (any thread); the connection is not in use yet."""
        import serial

        try:
            port = serial.serial_for_url(
                self.port,
                baudrate=self.baudrate,
                timeout=0,
                write_timeout=self.timeout_s,
                do_not_open=True,
            )
            # many ESP32 boards reset when DTR/RTS toggle on open; keep them released
            port.dtr = False
            port.rts = False
            port.open()
        except (serial.SerialException, OSError, ValueError) as error:
            raise ServoIOError(f"cannot open serial port {self.port}: {error}") from None
        with self._lock:
            seq = self._seq
        link = _Connection(port, self.port, self.timeout_s, self.clock, seq)
        try:
            port.reset_input_buffer()
            self._handshake(link)
        except (ServoIOError, serial.SerialException, OSError) as error:
            link.close()
            if isinstance(error, ServoIOError):
                raise
            raise ServoIOError(
                f"serial port {self.port} failed during the handshake: {error}"
            ) from None
        return link

    def _handshake(self, link: _Connection) -> None:
        hello = link.request(MessageType.HELLO, b"", MessageType.HELLO_REPLY, retry_s=0.1)
        info = decode_hello(hello.payload)
        if info.protocol_version != PROTOCOL_VERSION:
            raise ServoIOError(
                f"device on {self.port} speaks protocol v{info.protocol_version}, this facekit "
                f"v{PROTOCOL_VERSION}: flash firmware/esp32 from this facekit version"
            )
        if max(self._channels) >= info.channels:
            raise ServoIOError(
                f"device on {self.port} drives {info.channels} channels; the spec uses channel "
                f"{max(self._channels)}"
            )
        self.firmware = info.firmware
        link.request(MessageType.CONFIG, self._config, MessageType.STATUS)
        self._send_limits(link, dict(self._device_limits))
        if self._estopped:
            link.request(MessageType.ESTOP, estop_payload(True), MessageType.STATUS)
            link.estop_sent = True

    @staticmethod
    def _send_limits(link: _Connection, limits: dict[int, ChannelLimits]) -> None:
        for run in contiguous_runs(list(limits)):
            for start in range(0, len(run), _LIMITS_PER_FRAME):
                chunk = run[start : start + _LIMITS_PER_FRAME]
                payload = set_limits_payload({c: limits[c] for c in chunk})
                link.request(MessageType.SET_LIMITS, payload, MessageType.STATUS)

    def _adopt(self, link: _Connection) -> None:
        """Start using a connection (main thread)."""
        self._link = link
        link.last_answer = self.clock()
        if self._ever_connected:
            self.reconnects += 1
            self._failure_reported = False
            self.report(f"serial port {self.port} reconnected")
        self._ever_connected = True
        if self._estopped:  # latched while the handshake ran
            link.write(MessageType.ESTOP, estop_payload(True))
        elif link.estop_sent:  # released while the handshake ran: the device is still latched
            link.write(MessageType.ESTOP, estop_payload(False))

    def _lost(self, error: BaseException) -> None:
        self.report(f"serial port {self.port} lost ({error}); reconnecting")
        link, self._link = self._link, None
        if link is not None:
            self._remember(link)
            link.close()
        self._next_attempt = self.clock() + self.reconnect_interval_s

    def _remember(self, link: _Connection) -> None:
        with self._lock:
            self._seq = link.seq
        for problem in link.problems:
            self.report(problem)
        link.problems.clear()
        if link.device is not None:
            self._device = link.device

    def _take_handover(self) -> None:
        """Adopt a finished background attempt, or report its failure (main thread)."""
        with self._lock:
            handover, self._handover = self._handover, None
        if handover is None:
            return
        self._worker = None
        if isinstance(handover, _Connection):
            if self._link is None:
                self._adopt(handover)
            else:
                handover.close()
        elif not self._failure_reported:  # one message per outage, not one per attempt
            self.report(f"serial: reconnect failed, still trying: {handover}")
            self._failure_reported = True

    def _reconnect_in_background(self) -> None:
        """Take over a finished attempt, or start one when it is time (main thread)."""
        self._take_handover()
        if self._link is not None or self._worker is not None:
            return
        if self.clock() < self._next_attempt:
            return
        self._next_attempt = self.clock() + self.reconnect_interval_s
        self._worker = threading.Thread(
            target=self._attempt, name=f"facekit-serial-reconnect {self.port}", daemon=True
        )
        self._worker.start()

    def _attempt(self) -> None:
        result: _Connection | ServoIOError
        try:
            result = self._connect()
        except ServoIOError as error:
            result = error
        with self._lock:
            if self._closing.is_set():
                if isinstance(result, _Connection):
                    result.close()
                return
            self._handover = result

    # ------------------------------------------------------------------ interface

    def send(self, frame: ServoFrame) -> None:
        pulses = self.safe_pulses(frame)
        self._send_pulses(dict(zip(self._channels, (int(p) for p in pulses), strict=True)))

    def send_pulses(self, pulses: Mapping[int, int]) -> None:
        """Send raw pulses by channel [us] (calibration), clamped to the device limits.

        Raises:
            ServoIOError: a channel has no limits (it is not one of the spec's), or a pulse is
                not a finite number.
        """
        safe = {}
        for channel, pulse in pulses.items():
            if not math.isfinite(pulse):
                raise ServoIOError(f"channel {channel}: pulse {pulse} us is not a finite number")
            if channel not in self._device_limits:
                raise ServoIOError(
                    f"channel {channel} has no limits; the spec's channels: "
                    f"{', '.join(str(c) for c in sorted(self._device_limits))}"
                )
            record = self._device_limits[channel]
            value = min(max(round(pulse), record.min_us), record.max_us)
            if value != round(pulse):
                self.clamped += 1
            safe[channel] = value
        self._send_pulses(safe)

    def set_device_limits(self, limits: Mapping[int, ChannelLimits]) -> None:
        """Replace some channels' firmware limits (calibration widens them) and send them.

        They stay in force across reconnections until replaced again.

        Raises:
            ServoIOError: a record is invalid, or the device refused it.
        """
        for channel, record in limits.items():
            if channel not in self._device_limits:
                raise ServoIOError(f"channel {channel} is not one of the spec's channels")
            record.check(channel)
        self._device_limits.update(limits)
        if self._link is not None:
            self._send_limits(self._link, dict(limits))

    def _send_pulses(self, pulses: dict[int, int]) -> None:
        import serial

        if self._link is None:
            self._reconnect_in_background()
        link = self._link
        if link is None:
            self.frames_dropped += 1
            return
        try:
            link.write(MessageType.SET_PULSES, set_pulses_payload(pulses))
            link.read()
        except (serial.SerialException, OSError) as error:
            self._lost(error)
            self.frames_dropped += 1
            return
        self.frames_sent += 1
        self._remember(link)
        silent = self.clock() - link.last_answer
        if silent > self.timeout_s:
            # the port is open but nothing valid comes back: a crashed or confused board
            self._lost(ServoIOError(f"no valid answer for {silent:.1f} s"))
            return
        device = link.device
        if device is not None and device.last_error is DeviceError.NO_LIMITS:
            # the board reset behind our back: it forgot its limits
            self.report(f"device on {self.port} lost its limits (reset?); handshaking again")
            link.device = self._device = None
            self._lost(ServoIOError("device reset"))
            self._next_attempt = 0.0

    def estop(self, engaged: bool) -> None:
        import serial

        super().estop(engaged)
        if self._link is None:
            return  # applied by the handshake (or the takeover) on reconnection
        try:
            self._link.write(MessageType.ESTOP, estop_payload(engaged))
        except (serial.SerialException, OSError) as error:
            self._lost(error)

    def poll_status(self) -> DeviceStatus:
        """Ask the device for a fresh STATUS (does not feed its watchdog) and wait for it.

        Raises:
            ServoIOError: not connected, or no answer within ``timeout_s``.
        """
        import serial

        link = self._link
        if link is None:
            raise ServoIOError(f"serial port {self.port} is not connected")
        try:
            frame = link.request(MessageType.STATUS_REQUEST, b"", MessageType.STATUS)
        except (serial.SerialException, OSError) as error:
            self._lost(error)
            raise ServoIOError(f"serial port {self.port} lost while polling: {error}") from None
        self._remember(link)
        return decode_status(frame.payload)

    def status(self) -> BackendStatus:
        if self._link is None:
            self._take_handover()
        link = self._link
        if link is not None:
            import serial

            try:
                link.read()
                self._remember(link)
            except (serial.SerialException, OSError) as error:
                self._lost(error)
        return super().status()._replace(device=self._device)

    def close(self) -> None:
        self._closing.set()
        worker = self._worker
        if worker is not None:  # an attempt in flight ends within its handshake timeout
            worker.join(timeout=self.timeout_s + 1.0)
            self._worker = None
        with self._lock:
            handover, self._handover = self._handover, None
        if isinstance(handover, _Connection):
            handover.close()
        link, self._link = self._link, None
        if link is not None:
            self._remember(link)
            link.close()
