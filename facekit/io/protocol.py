"""Host side of the facekit servo protocol (see ``docs/protocol.md``, byte by byte).

The device side is the portable C core in ``firmware/esp32/protocol_core.c``; the test suite
compiles it and checks that both sides build and parse the same bytes. Frames::

    FA CE | version u8 | type u8 | seq u16 | length u16 | payload (length bytes) | crc u16

little-endian, CRC-16/CCITT-FALSE over everything after the two sync bytes.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Mapping, Sequence
from enum import IntEnum, IntFlag
from typing import NamedTuple

from ..errors import ServoIOError
from ..spec.model import RobotSpec
from ..spec.pulses import PulseMap
from ..spec.servo import MAX_CHANNELS, PULSE_CEILING_US, PULSE_FLOOR_US

SYNC = b"\xfa\xce"
PROTOCOL_VERSION = 1
#: The protocol addresses :data:`~facekit.spec.servo.MAX_CHANNELS` channels (four PCA9685
#: boards of 16); a device says in its HELLO_REPLY how many it drives (the sketch's default: two
#: boards, 32). Pulses stay inside :data:`~facekit.spec.servo.PULSE_FLOOR_US` ..
#: :data:`~facekit.spec.servo.PULSE_CEILING_US`, the firmware's absolute envelope.
MAX_PAYLOAD = 200
HEADER_SIZE = 8
CRC_SIZE = 2
#: Per-message channel-range record sizes.
LIMIT_RECORD_SIZE = 8


class MessageType(IntEnum):
    """Frame types; host -> device below 0x80, device -> host above."""

    HELLO = 0x01
    SET_PULSES = 0x02
    HEARTBEAT = 0x03
    SET_LIMITS = 0x04
    ESTOP = 0x05
    CONFIG = 0x06
    STATUS_REQUEST = 0x07
    HELLO_REPLY = 0x81
    STATUS = 0x82


class StatusFlag(IntFlag):
    """Bits of a STATUS frame's flags byte."""

    WATCHDOG = 0x01
    ESTOP = 0x02
    LIMITS = 0x04
    CLAMPED = 0x08


class DeviceError(IntEnum):
    """Why the device refused the last frame (STATUS ``last_error``)."""

    NONE = 0
    CRC = 1
    VERSION = 2
    LENGTH = 3
    TYPE = 4
    CHANNEL = 5
    NO_LIMITS = 6
    ESTOP = 7
    LIMITS = 8


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor)."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


class Frame(NamedTuple):
    """One decoded frame."""

    type: int
    seq: int
    payload: bytes


def encode_frame(message: int, seq: int, payload: bytes = b"") -> bytes:
    """Bytes of one frame.

    Raises:
        ServoIOError: the payload is longer than :data:`MAX_PAYLOAD` or seq is not a u16.
    """
    if len(payload) > MAX_PAYLOAD:
        raise ServoIOError(f"payload of {len(payload)} bytes exceeds {MAX_PAYLOAD}")
    if not 0 <= seq <= 0xFFFF:
        raise ServoIOError(f"sequence number {seq} is not in 0..65535")
    body = struct.pack("<BBHH", PROTOCOL_VERSION, message, seq, len(payload)) + payload
    return SYNC + body + struct.pack("<H", crc16(body))


class FrameParser:
    """Splits a byte stream into frames, skipping garbage and counting what it refused.

    Attributes:
        crc_errors: frames whose CRC did not match.
        bad_headers: frames with a wrong version or an impossible length.
        skipped_bytes: bytes outside any frame.
    """

    def __init__(self) -> None:
        self._buffer = bytearray()
        self.crc_errors = 0
        self.bad_headers = 0
        self.skipped_bytes = 0

    def feed(self, data: bytes) -> list[Frame]:
        """Add received bytes; return the complete, valid frames they finish."""
        self._buffer.extend(data)
        frames: list[Frame] = []
        buffer = self._buffer
        while True:
            start = buffer.find(SYNC)
            if start < 0:
                keep = 1 if buffer.endswith(SYNC[:1]) else 0
                self.skipped_bytes += len(buffer) - keep
                del buffer[: len(buffer) - keep]
                return frames
            self.skipped_bytes += start
            del buffer[:start]
            if len(buffer) < HEADER_SIZE:
                return frames
            version, message, seq, length = struct.unpack_from("<BBHH", buffer, 2)
            if version != PROTOCOL_VERSION or length > MAX_PAYLOAD:
                self.bad_headers += 1
                self.skipped_bytes += 1
                del buffer[:1]
                continue
            total = HEADER_SIZE + length + CRC_SIZE
            if len(buffer) < total:
                return frames
            (expected,) = struct.unpack_from("<H", buffer, HEADER_SIZE + length)
            if crc16(bytes(buffer[2 : HEADER_SIZE + length])) != expected:
                # resynchronise on the next sync after this one, not after the claimed length
                self.crc_errors += 1
                self.skipped_bytes += 1
                del buffer[:1]
                continue
            frames.append(Frame(message, seq, bytes(buffer[HEADER_SIZE : HEADER_SIZE + length])))
            del buffer[:total]


# --------------------------------------------------------------------------- payloads


class ChannelLimits(NamedTuple):
    """What the firmware clamps one channel to.

    Attributes:
        min_us: lowest pulse [us].
        max_us: highest pulse [us].
        neutral_us: pulse at the neutral pose [us].
        slew_us_per_s: fastest pulse change [us/s]; 0 for none.
    """

    min_us: int
    max_us: int
    neutral_us: int
    slew_us_per_s: int

    def check(self, channel: int) -> ChannelLimits:
        """Return self if it is a valid record for the firmware, else raise ServoIOError."""
        if not (
            PULSE_FLOOR_US <= self.min_us <= self.neutral_us <= self.max_us <= PULSE_CEILING_US
            and self.min_us < self.max_us
            and 0 <= self.slew_us_per_s <= 0xFFFF
        ):
            raise ServoIOError(
                f"channel {channel}: limits {tuple(self)} need {PULSE_FLOOR_US} <= min <= neutral "
                f"<= max <= {PULSE_CEILING_US} us with min < max and 0 <= slew <= 65535 us/s"
            )
        return self


def _check_channel(channel: int) -> int:
    if not 0 <= channel < MAX_CHANNELS:
        raise ServoIOError(f"servo channel {channel} is not in 0..{MAX_CHANNELS - 1}")
    return channel


def _channel_block(channels: Sequence[int]) -> tuple[int, int]:
    if not channels:
        raise ServoIOError("no channels to send")
    first, last = min(channels), max(channels)
    _check_channel(first)
    _check_channel(last)
    return first, last - first + 1


def set_pulses_payload(pulses: Mapping[int, int]) -> bytes:
    """SET_PULSES payload for ``{channel: pulse [us]}``; channels between them get 0 (unchanged).

    Raises:
        ServoIOError: a channel is out of range or a pulse is outside the absolute envelope.
    """
    first, count = _channel_block(list(pulses))
    values = [0] * count
    for channel, pulse in pulses.items():
        if not math.isfinite(pulse):
            raise ServoIOError(f"channel {channel}: pulse {pulse} us is not a finite number")
        value = int(pulse)
        if not PULSE_FLOOR_US <= value <= PULSE_CEILING_US:
            raise ServoIOError(
                f"channel {channel}: pulse {pulse} us is outside {PULSE_FLOOR_US}..{PULSE_CEILING_US} us"
            )
        values[channel - first] = value
    return struct.pack(f"<BB{count}H", first, count, *values)


def set_limits_payload(limits: Mapping[int, ChannelLimits]) -> bytes:
    """SET_LIMITS payload; the channels must be contiguous (send several frames otherwise)."""
    first, count = _channel_block(list(limits))
    if count != len(limits):
        raise ServoIOError(f"SET_LIMITS channels must be contiguous, got {sorted(limits)}")
    records = b"".join(
        struct.pack("<4H", *limits[first + i].check(first + i)) for i in range(count)
    )
    return struct.pack("<BB", first, count) + records


def contiguous_runs(channels: Sequence[int]) -> list[list[int]]:
    """Sorted channels grouped into runs of consecutive numbers."""
    runs: list[list[int]] = []
    for channel in sorted(channels):
        if runs and channel == runs[-1][-1] + 1:
            runs[-1].append(channel)
        else:
            runs.append([channel])
    return runs


def config_payload(watchdog_ms: int, ease_ms: int) -> bytes:
    """CONFIG payload: watchdog timeout [ms] (20..10000) and ease-to-neutral time [ms]."""
    if not (20 <= watchdog_ms <= 10000 and 0 <= ease_ms <= 10000):
        raise ServoIOError(
            f"watchdog {watchdog_ms} ms must be in 20..10000 and ease {ease_ms} ms in 0..10000"
        )
    return struct.pack("<HH", watchdog_ms, ease_ms)


def estop_payload(engaged: bool) -> bytes:
    """ESTOP payload: 1 latches the e-stop, 0 releases it."""
    return bytes([1 if engaged else 0])


class DeviceStatus(NamedTuple):
    """A decoded STATUS frame.

    Attributes:
        ack_seq: sequence number of the last frame the device accepted.
        flags: :class:`StatusFlag` bits.
        last_error: :class:`DeviceError` of the last refused frame (NONE after an accepted one).
        crc_errors: frames the device dropped for a bad CRC.
        rejected: frames the device refused for another reason.
        clamped: pulse values the device had to clamp to its limits (0 if the host is right).
        frames_ok: frames accepted.
        uptime_ms: the device's clock [ms].
    """

    ack_seq: int
    flags: StatusFlag
    last_error: DeviceError
    crc_errors: int
    rejected: int
    clamped: int
    frames_ok: int
    uptime_ms: int

    @property
    def watchdog_tripped(self) -> bool:
        """The device stopped hearing from the host and eased to neutral."""
        return bool(self.flags & StatusFlag.WATCHDOG)

    @property
    def estopped(self) -> bool:
        """The e-stop is latched."""
        return bool(self.flags & StatusFlag.ESTOP)


class DeviceHello(NamedTuple):
    """A decoded HELLO_REPLY frame."""

    protocol_version: int
    channels: int
    firmware: tuple[int, int]
    watchdog_ms: int
    ease_ms: int
    max_payload: int


_STATUS = struct.Struct("<HBBHHHHI")
_HELLO = struct.Struct("<BBBBHHB")


def decode_status(payload: bytes) -> DeviceStatus:
    """Decode a STATUS payload (16 bytes)."""
    if len(payload) != _STATUS.size:
        raise ServoIOError(f"STATUS payload has {len(payload)} bytes, expected {_STATUS.size}")
    ack, flags, error, crc_errors, rejected, clamped, ok, uptime = _STATUS.unpack(payload)
    try:
        reason = DeviceError(error)
    except ValueError:
        raise ServoIOError(f"device reported unknown error code {error}") from None
    return DeviceStatus(ack, StatusFlag(flags), reason, crc_errors, rejected, clamped, ok, uptime)


def decode_hello(payload: bytes) -> DeviceHello:
    """Decode a HELLO_REPLY payload (9 bytes)."""
    if len(payload) != _HELLO.size:
        raise ServoIOError(f"HELLO_REPLY payload has {len(payload)} bytes, expected {_HELLO.size}")
    version, channels, major, minor, watchdog, ease, max_payload = _HELLO.unpack(payload)
    return DeviceHello(version, channels, (major, minor), watchdog, ease, max_payload)


# --------------------------------------------------------------------------- from a spec


def channel_limits(spec: RobotSpec) -> dict[int, ChannelLimits]:
    """Firmware limits for every actuator of a spec, keyed by global channel number.

    Pulses: the spec's wire limits (:attr:`facekit.spec.pulses.PulseMap.wire_limits`, the
    pulses at the command limits rounded inwards). Slew: the servo model's top speed in pulse
    units (deg/s x us/deg), at least 1 and at most 65535 us/s (the record's 0 means "no slew
    limit", so a servo slower than 1 us/s gets the slowest limit the record holds, never none).
    """
    wire = PulseMap.from_spec(spec).wire_limits
    limits = {}
    for a, actuator in enumerate(spec.actuators):
        low, high, neutral = int(wire.low[a]), int(wire.high[a]), int(wire.neutral[a])
        slew = spec.servo_model.degrees_per_second * actuator.calibration.microseconds_per_degree
        limits[_check_channel(actuator.channel.index)] = ChannelLimits(
            low, high, neutral, max(1, min(int(slew), 0xFFFF))
        ).check(actuator.channel.index)
    return limits
