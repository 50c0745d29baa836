"""Host side of the servo protocol: CRC, framing, parsing through garbage, payloads, limits."""

from __future__ import annotations

import contextlib
import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.errors import FacekitError, ServoIOError
from facekit.io.protocol import (
    MAX_PAYLOAD,
    SYNC,
    ChannelLimits,
    DeviceError,
    FrameParser,
    MessageType,
    StatusFlag,
    channel_limits,
    config_payload,
    contiguous_runs,
    crc16,
    decode_hello,
    decode_status,
    encode_frame,
    estop_payload,
    set_limits_payload,
    set_pulses_payload,
)
from facekit.spec import PulseMap


def test_crc_check_value() -> None:
    # the catalogued check value of CRC-16/CCITT-FALSE
    assert crc16(b"123456789") == 0x29B1
    assert crc16(b"") == 0xFFFF


def test_frame_layout() -> None:
    frame = encode_frame(MessageType.HEARTBEAT, 0x1234, b"\x01\x02")
    assert frame[:2] == SYNC
    assert frame[2:8] == bytes([1, 0x03, 0x34, 0x12, 2, 0])
    assert frame[8:10] == b"\x01\x02"
    assert struct.unpack("<H", frame[10:])[0] == crc16(frame[2:10])


def test_parser_round_trip_through_garbage_and_split_reads() -> None:
    rng = np.random.default_rng(0)
    frames = [
        encode_frame(MessageType.SET_PULSES, k, bytes(rng.integers(0, 256, k % 7)))
        for k in range(50)
    ]
    stream = b""
    for frame in frames:
        stream += bytes(rng.integers(0, 256, 5)).replace(b"\xfa", b"\x00") + frame
    parser = FrameParser()
    got = []
    cut = 0
    while cut < len(stream):
        step = int(rng.integers(1, 9))
        got += parser.feed(stream[cut : cut + step])
        cut += step
    assert [f.seq for f in got] == list(range(50))
    assert all(f.type == MessageType.SET_PULSES for f in got)
    assert parser.crc_errors == 0


def test_parser_resyncs_after_corrupt_frame() -> None:
    good = encode_frame(MessageType.STATUS, 2, bytes(16))
    bad = bytearray(encode_frame(MessageType.STATUS, 1, bytes(16)))
    bad[9] ^= 0xFF
    parser = FrameParser()
    frames = parser.feed(bytes(bad) + good)
    assert [f.seq for f in frames] == [2]
    assert parser.crc_errors == 1
    # a header claiming an impossible length is skipped, not waited for
    frames = parser.feed(SYNC + bytes([1, 0x82, 0, 0, 0xFF, 0xFF]) + good)
    assert [f.seq for f in frames] == [2]
    assert parser.bad_headers == 1


def test_parser_never_mistakes_pure_noise_for_frames() -> None:
    rng = np.random.default_rng(3)
    parser = FrameParser()
    assert parser.feed(bytes(rng.integers(0, 256, 20000))) == []
    assert parser.skipped_bytes > 19000


def test_set_pulses_payload_fills_gaps_with_zero() -> None:
    payload = set_pulses_payload({2: 1500, 4: 1600})
    assert payload == struct.pack("<BB3H", 2, 3, 1500, 0, 1600)
    with pytest.raises(ServoIOError, match=r"outside 400\.\.2600"):
        set_pulses_payload({0: 3000})
    with pytest.raises(ServoIOError, match=r"not in 0\.\.63"):
        set_pulses_payload({64: 1500})
    with pytest.raises(ServoIOError, match="no channels"):
        set_pulses_payload({})
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ServoIOError, match=r"channel 2: pulse .* is not a finite number"):
            set_pulses_payload({2: bad})  # type: ignore[dict-item]


def test_set_limits_payload_validation() -> None:
    record = ChannelLimits(1000, 2000, 1500, 600)
    payload = set_limits_payload({3: record, 4: record})
    assert payload[:2] == bytes([3, 2]) and len(payload) == 2 + 16
    with pytest.raises(ServoIOError, match="contiguous"):
        set_limits_payload({3: record, 5: record})
    with pytest.raises(ServoIOError, match="channel 1: limits"):
        set_limits_payload({1: ChannelLimits(1000, 2000, 2100, 0)})
    assert contiguous_runs([5, 1, 2, 7, 6]) == [[1, 2], [5, 6, 7]]


def test_small_payloads() -> None:
    assert config_payload(250, 1000) == struct.pack("<HH", 250, 1000)
    with pytest.raises(ServoIOError, match="watchdog"):
        config_payload(5, 1000)
    assert estop_payload(True) == b"\x01" and estop_payload(False) == b"\x00"
    with pytest.raises(ServoIOError, match="exceeds"):
        encode_frame(MessageType.SET_PULSES, 0, bytes(MAX_PAYLOAD + 1))
    with pytest.raises(ServoIOError, match="sequence"):
        encode_frame(MessageType.HEARTBEAT, 70000)


def test_decode_status_and_hello() -> None:
    payload = struct.pack("<HBBHHHHI", 9, 0x03, 7, 1, 2, 3, 4, 5)
    status = decode_status(payload)
    assert status.ack_seq == 9 and status.watchdog_tripped and status.estopped
    assert status.last_error is DeviceError.ESTOP
    assert status.flags == StatusFlag.WATCHDOG | StatusFlag.ESTOP
    with pytest.raises(ServoIOError, match="16"):
        decode_status(payload[:-1])
    with pytest.raises(ServoIOError, match="unknown error code 99"):
        decode_status(struct.pack("<HBBHHHHI", 9, 0, 99, 0, 0, 0, 0, 0))
    hello = decode_hello(bytes([1, 32, 1, 0, 250, 0, 0xE8, 0x03, 200]))
    assert hello.channels == 32 and hello.watchdog_ms == 250 and hello.ease_ms == 1000
    with pytest.raises(ServoIOError, match="HELLO_REPLY"):
        decode_hello(b"\x01")


def test_channel_limits_from_spec(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    limits = channel_limits(tiny_spec)
    wire = PulseMap.from_spec(tiny_spec).wire_limits
    assert sorted(limits) == [a.channel.index for a in tiny_spec.actuators]
    for a, actuator in enumerate(tiny_spec.actuators):
        record = limits[actuator.channel.index]
        assert (record.min_us, record.max_us, record.neutral_us) == (
            wire.low[a],
            wire.high[a],
            wire.neutral[a],
        )
        low, high = sorted(float(actuator.pulse_us(u)) for u in (actuator.lower, actuator.upper))
        assert low <= record.min_us <= record.neutral_us <= record.max_us <= high
        assert record.max_us - record.min_us >= high - low - 2
        # 0.12 s / 60 deg at ~11 us/deg: thousands of us/s
        assert 1000 < record.slew_us_per_s <= 0xFFFF


def test_a_servo_slower_than_the_record_can_say_still_gets_a_slew_limit(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    # 12 deg/s at 0.056 us/deg is 0.67 us/s: the record's 0 would mean "no slew limit"
    import dataclasses

    from facekit.spec.servo import ServoCalibration, ServoModel

    calibration = ServoCalibration(1490.0, 1510.0, 1500.0, 1, 360.0)
    actuators = tuple(
        dataclasses.replace(a, calibration=calibration, half_range_deg=90.0)
        for a in tiny_spec.actuators
    )
    slow = dataclasses.replace(
        tiny_spec, actuators=actuators, servo_model=ServoModel(seconds_per_60deg=5.0)
    )
    assert slow.servo_model.degrees_per_second * calibration.microseconds_per_degree < 1
    assert {record.slew_us_per_s for record in channel_limits(slow).values()} == {1}


# --- properties of the decoder (hypothesis) -------------------------------------------------

frames_st = st.lists(
    st.tuples(st.integers(0, 255), st.integers(0, 0xFFFF), st.binary(max_size=MAX_PAYLOAD)),
    max_size=6,
)


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=2000), st.lists(st.integers(1, 64), max_size=20))
def test_any_bytes_in_any_chunks_give_frames_or_nothing_never_an_exception(
    data: bytes, chunks: list[int]
) -> None:
    parser = FrameParser()
    frames, position = [], 0
    for size in [*chunks, len(data)]:
        frames += parser.feed(data[position : position + size])
        position += size
    for frame in frames:  # a frame the parser accepts re-encodes to bytes found in the input
        assert encode_frame(frame.type, frame.seq, frame.payload) in data
    assert parser.skipped_bytes <= len(data)


@settings(max_examples=150, deadline=None)
@given(frames_st, st.binary(max_size=300), st.integers(1, 50))
def test_valid_frames_survive_garbage_before_them_and_any_chunking(
    frames: list[tuple[int, int, bytes]], garbage: bytes, chunk: int
) -> None:
    stream = garbage + b"".join(encode_frame(t, s, p) for t, s, p in frames)
    parser = FrameParser()
    got = []
    for start in range(0, len(stream), chunk):
        got += parser.feed(stream[start : start + chunk])
    # garbage may hide a frame only by swallowing its start into a bogus "frame" whose CRC
    # happens to match; the real frames come out, in order, at the end of what was decoded
    assert [tuple(f) for f in got[len(got) - len(frames) :]] == frames


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=40))
def test_payload_decoders_decode_or_raise_a_facekit_error(payload: bytes) -> None:
    for decode in (decode_status, decode_hello):
        with contextlib.suppress(FacekitError):
            decode(payload)
