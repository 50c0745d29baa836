"""The firmware's portable C protocol core, compiled with gcc on the host.

Runs the C unit tests (``firmware/host/test_core.c``) and cross-checks the C core against the
Python host side through ctypes: frames built in Python are parsed by C and vice versa.
"""

from __future__ import annotations

import ctypes
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

from facekit.io.fake_device import CORE_SOURCES, FIRMWARE_DIR, compile_c
from facekit.io.protocol import (
    ChannelLimits,
    DeviceError,
    Frame,
    FrameParser,
    MessageType,
    StatusFlag,
    channel_limits,
    config_payload,
    crc16,
    decode_hello,
    decode_status,
    encode_frame,
    estop_payload,
    set_limits_payload,
    set_pulses_payload,
)

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")

SIZE_HELPER = (
    '#include "protocol_core.h"\nsize_t fk_test_core_size(void) { return sizeof(fk_core_t); }\n'
)


class CCore:
    """The C core through ctypes, fed byte by byte like the ESP32's serial loop."""

    def __init__(self, library: ctypes.CDLL, now_ms: int = 0) -> None:
        self.lib = library
        self.state = ctypes.create_string_buffer(library.fk_test_core_size())
        self.reply = ctypes.create_string_buffer(256)
        library.fk_core_init(self.state, ctypes.c_uint32(now_ms), 32)
        self.now = now_ms

    def feed(self, data: bytes) -> bytes:
        out = b""
        for byte in data:
            n = self.lib.fk_core_feed(self.state, byte, ctypes.c_uint32(self.now), self.reply, 256)
            out += self.reply.raw[:n]
        return out

    def advance(self, ms: int) -> None:
        for _ in range(ms):
            self.now += 1
            self.lib.fk_core_tick(self.state, ctypes.c_uint32(self.now))

    def output(self, channel: int) -> int:
        return int(self.lib.fk_core_output_us(self.state, channel))


@pytest.fixture(scope="module")
def core_library(tmp_path_factory: pytest.TempPathFactory) -> ctypes.CDLL:
    folder = tmp_path_factory.mktemp("core")
    helper = folder / "size_helper.c"
    helper.write_text(SIZE_HELPER)
    library = ctypes.CDLL(str(compile_c((*CORE_SOURCES, helper), folder / "libfk.so", shared=True)))
    library.fk_test_core_size.restype = ctypes.c_size_t
    library.fk_crc16.restype = ctypes.c_uint16
    library.fk_crc16.argtypes = [ctypes.c_char_p, ctypes.c_size_t]
    library.fk_encode_frame.restype = ctypes.c_size_t
    library.fk_encode_frame.argtypes = [
        ctypes.c_uint8, ctypes.c_uint16, ctypes.c_char_p, ctypes.c_uint16, ctypes.c_char_p,
        ctypes.c_size_t,
    ]  # fmt: skip
    library.fk_core_feed.restype = ctypes.c_size_t
    library.fk_core_feed.argtypes = [
        ctypes.c_void_p, ctypes.c_uint8, ctypes.c_uint32, ctypes.c_char_p, ctypes.c_size_t,
    ]  # fmt: skip
    library.fk_core_output_us.restype = ctypes.c_uint16
    library.fk_core_output_us.argtypes = [ctypes.c_void_p, ctypes.c_uint]
    library.fk_core_tick.argtypes = [ctypes.c_void_p, ctypes.c_uint32]
    library.fk_core_init.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_uint8]
    return library


def test_c_unit_tests_pass(tmp_path: Path) -> None:
    binary = compile_c((*CORE_SOURCES, FIRMWARE_DIR / "host" / "test_core.c"), tmp_path / "t")
    result = subprocess.run([str(binary)], capture_output=True, text=True, timeout=30, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("all ") and "checks passed" in result.stdout


def test_firmware_sources_compile_strictly(tmp_path: Path) -> None:
    # the fake device and the core build with -Wall -Wextra -Werror -pedantic
    device = compile_c((*CORE_SOURCES, FIRMWARE_DIR / "host" / "fk_device.c"), tmp_path / "d")
    assert device.exists()
    sketch = (FIRMWARE_DIR / "esp32" / "facekit_servo.ino").read_text()
    assert '#include "protocol_core.h"' in sketch
    for call in ("fk_core_feed", "fk_core_tick", "fk_core_output_ticks"):
        assert call in sketch


@pytest.mark.skipif(shutil.which("g++") is None, reason="g++ is not installed")
@pytest.mark.parametrize("estop_pin", [-1, 27])
def test_the_arduino_sketch_runs_on_the_host(tmp_path: Path, estop_pin: int) -> None:
    # facekit_servo.ino against stand-in Arduino, Wire and Adafruit PCA9685 headers, without
    # and with the hardware e-stop button
    core = tmp_path / "protocol_core.o"
    flags = ["-Wall", "-Wextra", "-Werror", f"-I{FIRMWARE_DIR / 'esp32'}"]
    subprocess.run(
        ["gcc", "-std=c99", *flags, "-c", str(CORE_SOURCES[0]), "-o", str(core)], check=True
    )
    binary = tmp_path / "sketch"
    build = subprocess.run(
        ["g++", "-std=c++17", *flags, f"-DFACEKIT_ESTOP_PIN={estop_pin}",
         f"-I{FIRMWARE_DIR / 'host' / 'arduino'}", "-x", "c++",
         str(FIRMWARE_DIR / "host" / "test_sketch.cpp"), "-x", "none", str(core), "-o", str(binary)],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert build.returncode == 0, build.stderr
    result = subprocess.run([str(binary)], capture_output=True, text=True, timeout=30, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "sketch ok"


def test_crc_and_encoding_agree(core_library: ctypes.CDLL) -> None:
    rng = np.random.default_rng(0)
    out = ctypes.create_string_buffer(256)
    for trial in range(200):
        data = bytes(rng.integers(0, 256, int(rng.integers(0, 200))).astype(np.uint8))
        assert core_library.fk_crc16(data, len(data)) == crc16(data)
        message, seq = int(rng.integers(0, 256)), int(rng.integers(0, 65536))
        n = core_library.fk_encode_frame(message, seq, data, len(data), out, 256)
        assert out.raw[:n] == encode_frame(message, seq, data), trial


def replies(data: bytes) -> list[Frame]:
    return FrameParser().feed(data)


def test_python_frames_drive_the_c_core(core_library: ctypes.CDLL, tiny_spec) -> None:  # type: ignore[no-untyped-def]
    core = CCore(core_library)
    (hello,) = replies(core.feed(encode_frame(MessageType.HELLO, 1)))
    assert hello.type == MessageType.HELLO_REPLY and hello.seq == 1
    info = decode_hello(hello.payload)
    assert info.protocol_version == 1 and info.channels == 32 and info.max_payload == 200

    (ack,) = replies(core.feed(encode_frame(MessageType.CONFIG, 2, config_payload(200, 500))))
    assert decode_status(ack.payload).ack_seq == 2

    limits = channel_limits(tiny_spec)
    for seq, run in enumerate(([0, 1, 2], [16]), start=3):
        payload = set_limits_payload({c: limits[c] for c in run})
        (ack,) = replies(core.feed(encode_frame(MessageType.SET_LIMITS, seq, payload)))
        status = decode_status(ack.payload)
        assert status.last_error is DeviceError.NONE and status.flags & StatusFlag.LIMITS

    # beyond every limit on purpose: the C core clamps and counts
    wild = {c: 2600 for c in limits}
    (ack,) = replies(core.feed(encode_frame(MessageType.SET_PULSES, 5, set_pulses_payload(wild))))
    status = decode_status(ack.payload)
    assert status.clamped == sum(1 for r in limits.values() if r.max_us < 2600)
    assert status.flags & StatusFlag.CLAMPED
    core.advance(150)  # inside the 200 ms watchdog
    for channel, record in limits.items():
        assert core.output(channel) == record.max_us
    # a channel between the runs was never configured and stays off
    assert core.output(3) == 0

    inside = {c: (r.min_us + r.neutral_us) // 2 for c, r in limits.items()}
    (ack,) = replies(core.feed(encode_frame(MessageType.SET_PULSES, 6, set_pulses_payload(inside))))
    assert decode_status(ack.payload).clamped == status.clamped  # no new clamps
    core.advance(1)
    # slew: one millisecond moves at most slew_us_per_s / 1000
    for channel, record in limits.items():
        assert record.max_us - core.output(channel) <= record.slew_us_per_s / 1000 + 1

    # the watchdog (200 ms) eases to neutral when the host goes quiet
    core.advance(3000)
    for channel, record in limits.items():
        assert core.output(channel) == record.neutral_us
    (ack,) = replies(core.feed(encode_frame(MessageType.STATUS_REQUEST, 7)))
    assert decode_status(ack.payload).watchdog_tripped

    # e-stop latches: pulses are refused until it is released
    (ack,) = replies(core.feed(encode_frame(MessageType.ESTOP, 8, estop_payload(True))))
    assert decode_status(ack.payload).estopped
    (ack,) = replies(core.feed(encode_frame(MessageType.SET_PULSES, 9, set_pulses_payload(inside))))
    refused = decode_status(ack.payload)
    assert refused.last_error is DeviceError.ESTOP and refused.ack_seq == 8 and ack.seq == 9
    (ack,) = replies(core.feed(encode_frame(MessageType.ESTOP, 10, estop_payload(False))))
    assert not decode_status(ack.payload).estopped


def test_c_core_survives_garbage_and_reports_crc_errors(core_library: ctypes.CDLL) -> None:
    rng = np.random.default_rng(5)
    core = CCore(core_library)
    stream = b""
    corrupt = 0
    for seq in range(40):
        frame = bytearray(encode_frame(MessageType.HEARTBEAT, seq))
        if seq % 5 == 4:
            frame[-1] ^= 0x01
            corrupt += 1
        # noise without sync bytes, so every intact frame must come through
        stream += bytes(rng.integers(0, 0xF0, 7).astype(np.uint8)) + bytes(frame)
    frames = replies(core.feed(stream))
    acks = [decode_status(f.payload).ack_seq for f in frames]
    assert acks == [s for s in range(40) if s % 5 != 4]
    (last,) = replies(core.feed(encode_frame(MessageType.STATUS_REQUEST, 99)))
    assert decode_status(last.payload).crc_errors == corrupt


def test_c_status_frames_parse_in_python(core_library: ctypes.CDLL) -> None:
    core = CCore(core_library, now_ms=123456)
    # a limits record the firmware refuses comes back as a STATUS with the reason
    bad = struct.pack("<BB4H", 0, 1, 1000, 2000, 2500, 0)
    (reply,) = replies(core.feed(encode_frame(MessageType.SET_LIMITS, 1, bad)))
    status = decode_status(reply.payload)
    assert status.last_error is DeviceError.LIMITS and status.rejected == 1
    assert status.uptime_ms == 123456
    good = set_limits_payload({0: ChannelLimits(1000, 2000, 1500, 0)})
    (reply,) = replies(core.feed(encode_frame(MessageType.SET_LIMITS, 2, good)))
    assert decode_status(reply.payload).last_error is DeviceError.NONE
