"""The Live Link Face app's UDP packet: encode, decode, send and receive.

Epic's Live Link Face iOS app streams one UDP datagram per ARKit frame (default port 11111)
and Unreal's Apple ARKit face Live Link source reads them. A packet (version 6), in network
byte order (big-endian)::

    u8      version                      6
    i32 + n device id, UTF-8             length, then the bytes (no terminator)
    i32 + n subject name, UTF-8          the Live Link subject Unreal shows
    i32     frame number                 } the frame time: (frame + sub-frame) frames
    f32     sub-frame, [0, 1)            } at numerator / denominator frames per second
    i32     rate numerator               }
    i32     rate denominator             }
    u8      value count                  61
    61 f32  the 52 ARKit blendshapes in Apple's order (:data:`facekit.arkit.ARKIT_NAMES`),
            then head yaw, pitch, roll, left eye yaw, pitch, roll, right eye yaw, pitch, roll
            (:data:`facekit.arkit.LIVE_LINK_POSE_NAMES`) [rad]

Blendshape weights are ARKit's (nominally [0, 1]); angles are in radians, as in the app's CSV
export (:mod:`facekit.coefficients`). :func:`encode_packet` and :func:`decode_packet` are
pure functions on bytes; :class:`LiveLinkFaceSender` and :class:`LiveLinkFaceReceiver` move
them over UDP. A malformed packet is a :class:`~facekit.errors.StreamError` naming what was
wrong; the receiver counts and reports such packets and goes on listening.
"""

from __future__ import annotations

import math
import socket
import struct
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import ARKIT_NAMES, BLENDSHAPE_NAMES, LIVE_LINK_POSE_NAMES
from ..errors import StreamError

#: The packet version the app sends and Unreal's ARKit face source reads.
PACKET_VERSION = 6
#: The port the app sends to and Unreal listens on by default.
DEFAULT_PORT = 11111
#: Values per packet: 52 blendshapes, then 9 head and eye angles.
VALUE_COUNT = len(ARKIT_NAMES) + len(LIVE_LINK_POSE_NAMES)
#: The largest packet Unreal's source accepts [bytes] (two strings of 256 characters).
MAX_PACKET_SIZE = 774
#: Bytes of everything but the two strings' contents.
FIXED_SIZE = 1 + 4 + 4 + 16 + 1 + 4 * VALUE_COUNT

_FRAME_TIME = struct.Struct(">ifii")
_DRIVEN = np.array([ARKIT_NAMES.index(n) for n in BLENDSHAPE_NAMES])

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LiveLinkFaceFrame:
    """One Live Link Face packet's content.

    Attributes:
        subject: the Live Link subject name.
        device_id: the sending device's id (the app: a UUID).
        frame: frame number at ``rate`` (the app: its timecode's frame count).
        subframe: fraction of a frame, in [0, 1).
        rate: frame rate as (numerator, denominator) [frames per second], both > 0.
        blendshapes: (52,) ARKit weights in :data:`facekit.arkit.ARKIT_NAMES` order.
        head: (3,) head yaw, pitch, roll [rad].
        left_eye: (3,) left eye yaw, pitch, roll [rad].
        right_eye: (3,) right eye yaw, pitch, roll [rad].

    Raises:
        StreamError: a value is not finite, an array has the wrong shape, the rate is not
            positive or the sub-frame is outside [0, 1).
    """

    subject: str
    device_id: str
    frame: int
    subframe: float
    rate: tuple[int, int]
    blendshapes: FloatArray
    head: FloatArray = field(default_factory=lambda: np.zeros(3))
    left_eye: FloatArray = field(default_factory=lambda: np.zeros(3))
    right_eye: FloatArray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        for name, size in (("blendshapes", len(ARKIT_NAMES)), ("head", 3), ("left_eye", 3),
                           ("right_eye", 3)):  # fmt: skip
            values = np.array(getattr(self, name), dtype=np.float64)
            if values.shape != (size,):
                raise StreamError(f"Live Link Face {name} must be ({size},), got {values.shape}")
            bad = np.flatnonzero(~np.isfinite(values))
            if len(bad):
                names = ARKIT_NAMES if name == "blendshapes" else ("yaw", "pitch", "roll")
                raise StreamError(
                    f"Live Link Face {name} {names[bad[0]]} is {values[bad[0]]}; "
                    "every value must be finite"
                )
            values.setflags(write=False)
            object.__setattr__(self, name, values)
        numerator, denominator = self.rate
        if not (numerator > 0 and denominator > 0):
            raise StreamError(
                f"Live Link Face frame rate {numerator}/{denominator} must have both parts > 0"
            )
        object.__setattr__(self, "rate", (int(numerator), int(denominator)))
        if not 0.0 <= self.subframe < 1.0:
            raise StreamError(f"Live Link Face sub-frame {self.subframe} must lie in [0, 1)")

    @property
    def rate_hz(self) -> float:
        """Frame rate [Hz]."""
        return self.rate[0] / self.rate[1]

    @property
    def time_s(self) -> float:
        """The frame time [s]: (frame + sub-frame) / rate."""
        return (self.frame + self.subframe) / self.rate_hz

    @property
    def coefficients(self) -> FloatArray:
        """(51,) the weights facekit drives, in :data:`facekit.arkit.BLENDSHAPE_NAMES` order."""
        return np.asarray(self.blendshapes[_DRIVEN], dtype=np.float64)

    @property
    def head_pose(self) -> FloatArray:
        """(3,) head yaw, pitch, roll [rad] (as :attr:`head`)."""
        return np.asarray(self.head, dtype=np.float64)


def frame_time(time_s: float, rate: tuple[int, int] = (60, 1)) -> tuple[int, float]:
    """(frame number, sub-frame) of a time [s] at ``rate`` (numerator, denominator).

    Raises:
        StreamError: the time is not finite or does not fit a 32-bit frame number.
    """
    frames = float(time_s) * rate[0] / rate[1]
    if not math.isfinite(frames) or not -(2**31) <= frames < 2**31 - 1:
        raise StreamError(f"time {time_s} s does not fit a Live Link Face frame number")
    whole = math.floor(frames)
    sub = float(np.float32(frames - whole))
    if sub >= 1.0:  # rounded up to 1 in float32
        whole, sub = whole + 1, 0.0
    return int(whole), sub


def build_frame(
    coefficients: FloatArray,
    time_s: float,
    *,
    subject: str = "facekit",
    device_id: str = "",
    rate: tuple[int, int] = (60, 1),
    head_pose: FloatArray | None = None,
    left_eye: FloatArray | None = None,
    right_eye: FloatArray | None = None,
) -> LiveLinkFaceFrame:
    """The frame for facekit's coefficients at a time.

    Args:
        coefficients: (51,) weights in :data:`BLENDSHAPE_NAMES` order, or (52,) in
            :data:`ARKIT_NAMES` order (with ``tongueOut``); 51 leave ``tongueOut`` at 0.
        time_s: the frame time [s].
        subject: the Live Link subject name.
        device_id: the device id (default: a UUID made for this frame; a sender keeps one).
        rate: the frame rate (numerator, denominator) [frames per second].
        head_pose: (3,) head yaw, pitch, roll [rad], or None (0).
        left_eye: (3,) left eye yaw, pitch, roll [rad], or None (0).
        right_eye: (3,) right eye yaw, pitch, roll [rad], or None (0).

    Raises:
        StreamError: wrong shapes, non-finite values, or a time beyond a 32-bit frame number.
    """
    values = np.asarray(coefficients, dtype=np.float64)
    if values.shape == (len(BLENDSHAPE_NAMES),):
        full = np.zeros(len(ARKIT_NAMES))
        full[_DRIVEN] = values
        values = full
    elif values.shape != (len(ARKIT_NAMES),):
        raise StreamError(
            f"coefficients must be ({len(BLENDSHAPE_NAMES)},) or ({len(ARKIT_NAMES)},), "
            f"got {values.shape}"
        )
    number, sub = frame_time(time_s, rate)
    zeros = np.zeros(3)
    return LiveLinkFaceFrame(
        subject, device_id or str(uuid.uuid4()).upper(), number, sub, rate, values,
        zeros if head_pose is None else head_pose,
        zeros if left_eye is None else left_eye,
        zeros if right_eye is None else right_eye,
    )  # fmt: skip


def _string(text: str) -> bytes:
    data = text.encode("utf-8")
    return struct.pack(">i", len(data)) + data


def encode_packet(frame: LiveLinkFaceFrame) -> bytes:
    """The packet's bytes (see the module docstring for the layout).

    Raises:
        StreamError: the subject or device id make the packet longer than Unreal accepts
            (:data:`MAX_PACKET_SIZE`), the subject is empty, a value overflows float32 or the
            frame number does not fit 32 bits.
    """
    if not frame.subject:
        raise StreamError("a Live Link Face subject name must not be empty")
    strings = _string(frame.device_id) + _string(frame.subject)
    if FIXED_SIZE - 8 + len(strings) > MAX_PACKET_SIZE:
        raise StreamError(
            f"subject and device id take {len(strings) - 8} bytes; Unreal accepts packets of "
            f"at most {MAX_PACKET_SIZE} bytes, so they may take {MAX_PACKET_SIZE - FIXED_SIZE}"
        )
    values = np.concatenate([frame.blendshapes, frame.head, frame.left_eye, frame.right_eye])
    big = np.flatnonzero(np.abs(values) > np.finfo(np.float32).max)
    if len(big):
        raise StreamError(f"value {values[big[0]]} (index {big[0]}) overflows a float32")
    if not -(2**31) <= frame.frame < 2**31:
        raise StreamError(f"frame number {frame.frame} does not fit 32 bits")
    if not all(0 < part < 2**31 for part in frame.rate):
        raise StreamError(f"frame rate {frame.rate} does not fit 32 bits")
    return b"".join((
        struct.pack(">B", PACKET_VERSION),
        strings,
        _FRAME_TIME.pack(frame.frame, frame.subframe, *frame.rate),
        struct.pack(">B", VALUE_COUNT),
        values.astype(">f4").tobytes(),
    ))  # fmt: skip


class _Reader:
    """Reads big-endian fields from a packet, naming the field that is cut short."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.offset = 0

    def take(self, size: int, what: str) -> bytes:
        end = self.offset + size
        if size < 0 or end > len(self.data):
            raise StreamError(
                f"Live Link Face packet of {len(self.data)} bytes ends inside the {what} "
                f"(bytes {self.offset}..{end - 1})"
            )
        chunk = self.data[self.offset : end]
        self.offset = end
        return chunk

    def string(self, what: str) -> str:
        (length,) = struct.unpack(">i", self.take(4, f"{what}'s length"))
        if length < 0 or length > MAX_PACKET_SIZE:
            raise StreamError(f"Live Link Face packet: {what} length {length} is not 0..774")
        try:
            return self.take(length, what).decode("utf-8")
        except UnicodeDecodeError as error:
            raise StreamError(f"Live Link Face packet: {what} is not UTF-8 ({error})") from None


def decode_packet(data: bytes) -> LiveLinkFaceFrame:
    """Parse one packet.

    Raises:
        StreamError: the packet is not version 6, is cut short, has a string that is not
            UTF-8, a value count other than 61, bytes left over, or a value that is not
            finite; the message names the field.
    """
    data = bytes(data)
    if not data:
        raise StreamError("empty Live Link Face packet")
    reader = _Reader(data)
    (version,) = reader.take(1, "version")
    if version != PACKET_VERSION:
        raise StreamError(
            f"Live Link Face packet version {version}; facekit reads version {PACKET_VERSION} "
            "(the app's ARKit stream)"
        )
    device_id = reader.string("device id")
    subject = reader.string("subject name")
    number, sub, numerator, denominator = _FRAME_TIME.unpack(reader.take(16, "frame time"))
    (count,) = reader.take(1, "value count")
    if count != VALUE_COUNT:
        raise StreamError(
            f"Live Link Face packet has {count} values; expected {VALUE_COUNT} "
            f"({len(ARKIT_NAMES)} blendshapes and {len(LIVE_LINK_POSE_NAMES)} angles)"
        )
    values = np.frombuffer(reader.take(4 * count, "values"), dtype=">f4").astype(np.float64)
    if reader.offset != len(data):
        raise StreamError(
            f"Live Link Face packet has {len(data) - reader.offset} bytes after its "
            f"{VALUE_COUNT} values"
        )
    blend = len(ARKIT_NAMES)
    return LiveLinkFaceFrame(
        subject, device_id, number, float(sub), (numerator, denominator), values[:blend],
        values[blend : blend + 3], values[blend + 3 : blend + 6], values[blend + 6 :],
    )  # fmt: skip


def parse_address(text: str, default_host: str = "127.0.0.1") -> tuple[str, int]:
    """``"HOST:PORT"``, ``":PORT"`` or ``"PORT"`` -> (host, port).

    Raises:
        StreamError: the port is not 1..65535 or the text is malformed.
    """
    host, _, port_text = str(text).strip().rpartition(":")
    host = host.strip("[]") or default_host
    try:
        port = int(port_text)
    except ValueError:
        port = -1
    if not 0 < port < 65536:
        raise StreamError(
            f"address {text!r} must be HOST:PORT or PORT with PORT in 1..65535, "
            f"e.g. 127.0.0.1:{DEFAULT_PORT}"
        )
    return host, port


class LiveLinkFaceSender:
    """Sends Live Link Face packets to one address (a Unreal editor, a MetaHuman twin).

    A twin that is not listening must not stop the robot: send errors are counted
    (:attr:`failed`) and the first of each run of failures is reported through ``on_event``.

    Args:
        address: ``"HOST:PORT"`` (or (host, port)).
        subject: the Live Link subject name Unreal will show.
        device_id: the device id sent (default: a UUID made once for this sender).
        rate: the frame rate (numerator, denominator) the frame times are counted in.
        on_event: called with a one-line message when sending starts failing.
    """

    def __init__(
        self,
        address: str | tuple[str, int],
        *,
        subject: str = "facekit",
        device_id: str | None = None,
        rate: tuple[int, int] = (60, 1),
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        self.address = parse_address(address) if isinstance(address, str) else address
        if not subject:
            raise StreamError("a Live Link Face subject name must not be empty")
        self.subject = subject
        self.device_id = device_id or str(uuid.uuid4()).upper()
        self.rate = rate
        self.on_event = on_event
        self.sent = 0
        self.failed = 0
        self._failing = False
        self._socket: socket.socket | None = None

    def open(self) -> None:
        if self._socket is None:
            self._socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(
        self,
        coefficients: FloatArray,
        time_s: float,
        head_pose: FloatArray | None = None,
        left_eye: FloatArray | None = None,
        right_eye: FloatArray | None = None,
    ) -> bool:
        """Send one frame (see :func:`build_frame`); returns whether it left this host.

        Raises:
            StreamError: the frame itself is invalid (shape, non-finite values).
        """
        frame = build_frame(
            coefficients, time_s, subject=self.subject, device_id=self.device_id,
            rate=self.rate, head_pose=head_pose, left_eye=left_eye, right_eye=right_eye,
        )  # fmt: skip
        return self.send_frame(frame)

    def send_frame(self, frame: LiveLinkFaceFrame) -> bool:
        """Send a prepared frame; returns whether it left this host."""
        self.open()
        assert self._socket is not None
        try:
            self._socket.sendto(encode_packet(frame), self.address)
        except OSError as error:
            self.failed += 1
            if not self._failing and self.on_event is not None:
                host, port = self.address
                self.on_event(f"live link: cannot send to {host}:{port}: {error.strerror}")
            self._failing = True
            return False
        self._failing = False
        self.sent += 1
        return True

    def close(self) -> None:
        if self._socket is not None:
            self._socket.close()
            self._socket = None

    def __enter__(self) -> LiveLinkFaceSender:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class ReceiverStatus(NamedTuple):
    """What a receiver has seen.

    Attributes:
        received: valid packets of the subject listened to.
        rejected: malformed packets (not Live Link Face, cut short, non-finite values).
        ignored: valid packets of other subjects.
        last_error: the most recent rejection's reason, or "".
    """

    received: int
    rejected: int
    ignored: int
    last_error: str


class LiveLinkFaceReceiver:
    """Listens for Live Link Face packets on a UDP port (what an iPhone running the app sends).

    A malformed packet never ends the listening: it is counted, and the first one (then every
    hundredth) is reported through ``on_event``.

    Args:
        port: UDP port to listen on (the app's default: 11111; 0 picks a free one, see
            :attr:`port` after :meth:`open`).
        host: address to bind ("0.0.0.0": every interface).
        subject: only accept this subject (default: the first subject heard, so a second
            phone on the network cannot take over).
        on_event: called with one-line messages (first subject heard, rejected packets).
    """

    def __init__(
        self,
        port: int = DEFAULT_PORT,
        *,
        host: str = "0.0.0.0",
        subject: str | None = None,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        if not 0 <= int(port) < 65536:
            raise StreamError(f"UDP port {port} must be in 0..65535")
        self.host = host
        self.port = int(port)
        self.subject = subject
        self.on_event = on_event
        self.received = 0
        self.rejected = 0
        self.ignored = 0
        self.last_error = ""
        self._socket: socket.socket | None = None

    def open(self) -> None:
        """Bind the port.

        Raises:
            StreamError: the port cannot be bound (in use, no permission).
        """
        if self._socket is not None:
            return
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.bind((self.host, self.port))
        except OSError as error:
            sock.close()
            raise StreamError(
                f"cannot listen for Live Link Face on {self.host}:{self.port}: "
                f"{error.strerror} (is another program using the port?)"
            ) from None
        self.port = sock.getsockname()[1]
        self._socket = sock

    def status(self) -> ReceiverStatus:
        return ReceiverStatus(self.received, self.rejected, self.ignored, self.last_error)

    def _say(self, message: str) -> None:
        if self.on_event is not None:
            self.on_event(message)

    def _accept(self, data: bytes) -> LiveLinkFaceFrame | None:
        try:
            frame = decode_packet(data)
        except StreamError as error:
            self.rejected += 1
            self.last_error = str(error)
            if self.rejected % 100 == 1:
                self._say(f"live link: rejected packet {self.rejected}: {error}")
            return None
        if self.subject is None:
            self.subject = frame.subject
            self._say(f"live link: following subject {frame.subject!r} ({frame.device_id})")
        if frame.subject != self.subject:
            self.ignored += 1
            return None
        self.received += 1
        return frame

    def receive(self, timeout_s: float | None = None) -> LiveLinkFaceFrame | None:
        """The next valid frame of the subject, waiting at most ``timeout_s`` (None: forever);
        None if none came in time."""
        self.open()
        assert self._socket is not None
        deadline = None if timeout_s is None else time.monotonic() + max(0.0, timeout_s)
        while True:
            remaining = None if deadline is None else max(0.0, deadline - time.monotonic())
            self._socket.settimeout(remaining)
            try:
                data = self._socket.recv(65536)
            except (TimeoutError, BlockingIOError):
                return None
            frame = self._accept(data)
            if frame is not None:
                return frame
            if deadline is not None and time.monotonic() >= deadline:
                return None

    def latest(self) -> LiveLinkFaceFrame | None:
        """The newest valid frame waiting (older ones are dropped), without blocking; None if
        nothing valid arrived since the last call. A live driver calls this once per tick."""
        self.open()
        assert self._socket is not None
        self._socket.setblocking(False)
        newest = None
        while True:
            try:
                data = self._socket.recv(65536)
            except (BlockingIOError, InterruptedError):
                return newest
            frame = self._accept(data)
            if frame is not None:
                newest = frame

    def next_coefficients(self) -> FloatArray | None:
        """The newest frame's (51,) coefficients, or None if none came since the last call:
        the shape :meth:`facekit.runtime.playback.Player.play_stream` polls once per tick."""
        frame = self.latest()
        return None if frame is None else frame.coefficients

    def next_frame(self) -> tuple[FloatArray, FloatArray] | None:
        """The newest frame's (51,) coefficients and (3,) head yaw, pitch, roll [rad], or None
        if none came since the last call: :meth:`facekit.runtime.playback.Player.play_stream`
        polls it once per tick, and the head pose drives the neck."""
        frame = self.latest()
        return None if frame is None else (frame.coefficients, frame.head_pose)

    def frames(self, timeout_s: float) -> Iterator[LiveLinkFaceFrame]:
        """Valid frames as they come, until none has come for ``timeout_s``."""
        while (frame := self.receive(timeout_s)) is not None:
            yield frame

    def close(self) -> None:
        if self._socket is not None:
            self._socket.close()
            self._socket = None

    def __enter__(self) -> LiveLinkFaceReceiver:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
