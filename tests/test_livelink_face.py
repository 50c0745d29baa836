"""The Live Link Face UDP packet: a packet written out byte by byte, the independent
``pylivelinkface`` implementation, malformed packets, and sending/receiving over UDP."""

from __future__ import annotations

import socket
import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.arkit import ARKIT_NAMES, BLENDSHAPE_NAMES
from facekit.errors import FacekitError, StreamError
from facekit.io.livelink_face import (
    MAX_PACKET_SIZE,
    VALUE_COUNT,
    LiveLinkFaceFrame,
    LiveLinkFaceReceiver,
    LiveLinkFaceSender,
    build_frame,
    decode_packet,
    encode_packet,
    frame_time,
    parse_address,
)

DEVICE = "8C5D6A1E-2B3F-4C7D-9E0A-1B2C3D4E5F60"


def _values(pairs: dict[int, str]) -> str:
    return "".join(pairs.get(i, "00000000") for i in range(VALUE_COUNT))


#: A packet as the app sends it, field by field (network byte order).
CAPTURED = bytes.fromhex(
    "06"  # packet version 6
    "00000024" + DEVICE.encode().hex()  # device id: length 36, then the UUID's characters
    + "00000006" + b"iPhone".hex()  # subject: length 6, "iPhone"
    + "004c4b40"  # frame number 5 000 000
    "3f000000"  # sub-frame 0.5 (float32)
    "0000003c"  # rate numerator 60
    "00000001"  # rate denominator 1
    "3d"  # 61 values follow
    + _values({
        0: "3e800000",  # eyeBlinkLeft 0.25
        7: "3e800000",  # eyeBlinkRight 0.25
        15: "3e000000",  # jawLeft 0.125
        17: "3f400000",  # jawOpen 0.75
        23: "3f000000",  # mouthSmileLeft 0.5
        51: "3d800000",  # tongueOut 0.0625
        52: "3dcccccd",  # head yaw 0.1 rad (float32)
        53: "be800000",  # head pitch -0.25 rad
        55: "3ec00000",  # left eye yaw 0.375 rad
    })
)  # fmt: skip


def test_a_captured_packet_decodes_field_by_field() -> None:
    assert len(CAPTURED) == 1 + 4 + 36 + 4 + 6 + 16 + 1 + 4 * 61
    frame = decode_packet(CAPTURED)
    assert frame.device_id == DEVICE and frame.subject == "iPhone"
    assert frame.frame == 5_000_000 and frame.subframe == 0.5 and frame.rate == (60, 1)
    assert frame.time_s == pytest.approx(5_000_000.5 / 60)
    expected = np.zeros(len(ARKIT_NAMES))
    for name, value in (("eyeBlinkLeft", 0.25), ("eyeBlinkRight", 0.25), ("jawLeft", 0.125),
                        ("jawOpen", 0.75), ("mouthSmileLeft", 0.5), ("tongueOut", 0.0625)):  # fmt: skip
        expected[ARKIT_NAMES.index(name)] = value
    np.testing.assert_array_equal(frame.blendshapes, expected)
    np.testing.assert_array_equal(frame.head, [np.float32(0.1), -0.25, 0.0])
    np.testing.assert_array_equal(frame.left_eye, [0.375, 0, 0])
    np.testing.assert_array_equal(frame.right_eye, [0, 0, 0])
    # facekit's 51 driven weights: the same values, tongueOut left out
    coefficients = frame.coefficients
    assert coefficients.shape == (len(BLENDSHAPE_NAMES),)
    assert coefficients[BLENDSHAPE_NAMES.index("jawOpen")] == 0.75
    assert coefficients[BLENDSHAPE_NAMES.index("jawLeft")] == 0.125
    assert coefficients.sum() == pytest.approx(0.25 + 0.25 + 0.125 + 0.75 + 0.5)


def test_encoding_the_captured_frame_gives_the_same_bytes() -> None:
    assert encode_packet(decode_packet(CAPTURED)) == CAPTURED


def test_build_frame_from_facekit_coefficients() -> None:
    values = np.linspace(0.0, 1.0, len(BLENDSHAPE_NAMES))
    frame = build_frame(values, 2.5, subject="robot", head_pose=np.array([0.1, 0.2, -0.3]))
    assert frame.frame == 150 and frame.subframe == 0.0 and frame.rate == (60, 1)
    assert len(frame.device_id) == 36  # a UUID, as the app sends
    decoded = decode_packet(encode_packet(frame))
    np.testing.assert_allclose(decoded.coefficients, values, atol=1e-7)
    assert decoded.blendshapes[ARKIT_NAMES.index("tongueOut")] == 0.0
    np.testing.assert_allclose(decoded.head_pose, [0.1, 0.2, -0.3], atol=1e-7)
    assert decoded.time_s == pytest.approx(2.5)
    with pytest.raises(StreamError, match=r"coefficients must be \(51,\) or \(52,\), got \(50,\)"):
        build_frame(np.zeros(50), 0.0)
    with pytest.raises(StreamError, match="blendshapes jawOpen is nan"):
        build_frame(np.where(np.arange(51) == 17, np.nan, 0.0), 0.0)


def test_frame_time_splits_whole_and_sub_frames() -> None:
    assert frame_time(1.0) == (60, 0.0)
    number, sub = frame_time(1.0 / 120)
    assert number == 0 and sub == pytest.approx(0.5)
    assert frame_time(-0.5, (30, 1)) == (-15, 0.0)
    number, sub = frame_time(10.0, (30000, 1001))  # 29.97 fps
    assert number == 299 and 0 <= sub < 1
    with pytest.raises(StreamError, match="does not fit a Live Link Face frame number"):
        frame_time(1e12)
    with pytest.raises(StreamError, match="does not fit"):
        frame_time(float("nan"))


# --- the independent implementation (pylivelinkface, from the package index) ---------------


def test_pylivelinkface_reads_what_facekit_sends() -> None:
    pylivelinkface = pytest.importorskip("pylivelinkface")
    values = np.linspace(0.0, 1.0, len(BLENDSHAPE_NAMES))
    frame = build_frame(values, 3.0, subject="robot", device_id=DEVICE,
                        head_pose=np.array([0.1, -0.2, 0.3]))  # fmt: skip
    found, face = pylivelinkface.PyLiveLinkFace.decode(encode_packet(frame))
    assert found
    assert face.name == "robot" and face.uuid == "$" + DEVICE and face.fps == 60
    assert face._frames == 180  # its fields have no public getters
    shapes = pylivelinkface.FaceBlendShape
    for name, value in zip(BLENDSHAPE_NAMES, values, strict=True):
        member = shapes[name[0].upper() + name[1:]]
        assert face.get_blendshape(member) == pytest.approx(value, abs=1e-7), name
    assert face.get_blendshape(shapes.TongueOut) == 0.0
    assert face.get_blendshape(shapes.HeadYaw) == pytest.approx(0.1, abs=1e-7)
    assert face.get_blendshape(shapes.HeadRoll) == pytest.approx(0.3, abs=1e-7)


def test_facekit_reads_what_pylivelinkface_sends() -> None:
    pylivelinkface = pytest.importorskip("pylivelinkface")
    face = pylivelinkface.PyLiveLinkFace(name="Python_LiveLinkFace", uuid="$" + DEVICE, fps=60)
    values = [0.0] * VALUE_COUNT
    shapes = pylivelinkface.FaceBlendShape
    values[shapes.JawOpen.value] = 0.75
    values[shapes.MouthRight.value] = 0.25
    values[shapes.JawLeft.value] = 0.125
    values[shapes.HeadPitch.value] = -0.5
    values[shapes.RightEyeRoll.value] = 0.0625
    face._blend_shapes = values  # set_blendshape() smooths towards the value
    frame = decode_packet(face.encode())
    assert frame.subject == "Python_LiveLinkFace" and frame.device_id == DEVICE
    assert frame.rate == (60, 1) and 0 <= frame.subframe < 1
    coefficients = frame.coefficients
    assert coefficients[BLENDSHAPE_NAMES.index("jawOpen")] == 0.75
    assert coefficients[BLENDSHAPE_NAMES.index("mouthRight")] == 0.25
    assert coefficients[BLENDSHAPE_NAMES.index("jawLeft")] == 0.125
    assert np.count_nonzero(coefficients) == 3
    np.testing.assert_array_equal(frame.head, [0.0, -0.5, 0.0])
    np.testing.assert_array_equal(frame.right_eye, [0.0, 0.0, 0.0625])


# --- malformed packets ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("cut", "field"),
    [(1, "device id's length"), (10, "device id"), (41, "subject name's length"),
     (47, "subject name"), (52, "frame time"), (67, "value count"), (68, "values"),
     (len(CAPTURED) - 1, "values")],
)  # fmt: skip
def test_a_cut_packet_names_the_field_it_ends_in(cut: int, field: str) -> None:
    with pytest.raises(StreamError, match=f"packet of {cut} bytes ends inside the {field} "):
        decode_packet(CAPTURED[:cut])


def test_every_cut_of_the_captured_packet_is_a_stream_error() -> None:
    for cut in range(len(CAPTURED)):
        with pytest.raises(StreamError):
            decode_packet(CAPTURED[:cut])


def test_malformed_packets_are_refused_with_the_reason() -> None:
    with pytest.raises(StreamError, match="empty Live Link Face packet"):
        decode_packet(b"")
    with pytest.raises(StreamError, match="packet version 7; facekit reads version 6"):
        decode_packet(b"\x07" + CAPTURED[1:])
    with pytest.raises(StreamError, match="1 bytes after its 61 values"):
        decode_packet(CAPTURED + b"\x00")
    count = 1 + 4 + 36 + 4 + 6 + 16
    with pytest.raises(StreamError, match="has 52 values; expected 61"):
        decode_packet(CAPTURED[:count] + b"\x34" + CAPTURED[count + 1 :])
    with pytest.raises(StreamError, match=r"device id length -1 is not 0\.\.774"):
        decode_packet(b"\x06\xff\xff\xff\xff" + CAPTURED[5:])
    with pytest.raises(StreamError, match="subject name is not UTF-8"):
        decode_packet(CAPTURED[:45] + b"\xff" + CAPTURED[46:])
    nan = CAPTURED[: count + 1 + 4 * 17] + bytes.fromhex("7fc00000") + CAPTURED[count + 5 + 68 :]
    with pytest.raises(StreamError, match="blendshapes jawOpen is nan; every value must be finite"):
        decode_packet(nan)
    with pytest.raises(StreamError, match=r"sub-frame 1.5 must lie in \[0, 1\)"):
        decode_packet(CAPTURED[:55] + struct.pack(">f", 1.5) + CAPTURED[59:])
    with pytest.raises(StreamError, match="frame rate 60/0 must have both parts > 0"):
        decode_packet(CAPTURED[:63] + b"\x00\x00\x00\x00" + CAPTURED[67:])


def test_encode_refuses_what_unreal_would_drop() -> None:
    frame = decode_packet(CAPTURED)
    import dataclasses

    with pytest.raises(StreamError, match="subject name must not be empty"):
        encode_packet(dataclasses.replace(frame, subject=""))
    long = dataclasses.replace(frame, subject="x" * (MAX_PACKET_SIZE - 260 - 36))
    with pytest.raises(StreamError, match="Unreal accepts packets of at most 774 bytes"):
        encode_packet(long)
    biggest = dataclasses.replace(frame, subject="x" * (MAX_PACKET_SIZE - 270 - 36))
    assert len(encode_packet(biggest)) == MAX_PACKET_SIZE
    with pytest.raises(StreamError, match="overflows a float32"):
        encode_packet(dataclasses.replace(frame, head=np.array([1e39, 0.0, 0.0])))
    with pytest.raises(StreamError, match="frame number 2147483648 does not fit 32 bits"):
        encode_packet(dataclasses.replace(frame, frame=2**31))


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=400))
def test_any_bytes_decode_or_raise_a_stream_error(data: bytes) -> None:
    try:
        frame = decode_packet(data)
    except FacekitError as error:
        assert isinstance(error, StreamError)
    else:
        assert isinstance(frame, LiveLinkFaceFrame)


@settings(max_examples=200, deadline=None)
@given(st.integers(0, len(CAPTURED) - 1), st.integers(0, 255))
def test_any_changed_byte_decodes_or_raises_a_stream_error(position: int, value: int) -> None:
    data = bytearray(CAPTURED)
    data[position] = value
    try:
        frame = decode_packet(bytes(data))
    except StreamError:
        return
    assert encode_packet(frame) == bytes(data)  # a valid packet round-trips bit for bit


finite32 = st.floats(allow_nan=False, allow_infinity=False, width=32)


@settings(max_examples=100, deadline=None)
@given(
    st.text(min_size=1, max_size=60),
    st.text(max_size=60),
    st.integers(-(2**31), 2**31 - 1),
    st.lists(finite32, min_size=VALUE_COUNT, max_size=VALUE_COUNT),
)
def test_frames_round_trip_bit_for_bit(
    subject: str, device: str, number: int, values: list[float]
) -> None:
    frame = LiveLinkFaceFrame(subject, device, number, 0.25, (30000, 1001), np.array(values[:52]),
                              np.array(values[52:55]), np.array(values[55:58]),
                              np.array(values[58:]))  # fmt: skip
    packet = encode_packet(frame)
    again = decode_packet(packet)
    assert (again.subject, again.device_id, again.frame, again.rate) == (
        subject, device, number, (30000, 1001),
    )  # fmt: skip
    np.testing.assert_array_equal(again.blendshapes, frame.blendshapes)
    assert encode_packet(again) == packet


# --- over UDP -------------------------------------------------------------------------------


def test_sender_to_receiver_over_udp_with_garbage_and_another_subject() -> None:
    events: list[str] = []
    with LiveLinkFaceReceiver(0, host="127.0.0.1", on_event=events.append) as receiver:
        address = f"127.0.0.1:{receiver.port}"
        with (
            LiveLinkFaceSender(address, subject="robot") as sender,
            socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as raw,
        ):
            values = np.zeros(len(BLENDSHAPE_NAMES))
            values[BLENDSHAPE_NAMES.index("jawOpen")] = 0.5
            assert sender.send(values, 0.0)
            first = receiver.receive(timeout_s=2.0)
            assert first is not None and first.subject == "robot"
            raw.sendto(b"\x06garbage", ("127.0.0.1", receiver.port))
            other = build_frame(np.ones(51), 0.1, subject="someone else")
            raw.sendto(encode_packet(other), ("127.0.0.1", receiver.port))
            for k in range(1, 4):
                values[BLENDSHAPE_NAMES.index("jawOpen")] = k / 10
                sender.send(values, k / 60)
            frames = list(receiver.frames(timeout_s=0.5))
        assert [round(float(f.coefficients[17]), 3) for f in frames] == [0.1, 0.2, 0.3]
        status = receiver.status()
    assert status.received == 4 and status.rejected == 1 and status.ignored == 1
    assert "device id length 1734439522 is not 0..774" in status.last_error
    assert events[0].startswith("live link: following subject 'robot'")
    assert any("rejected packet 1" in e for e in events)


def test_latest_keeps_only_the_newest_frame() -> None:
    with LiveLinkFaceReceiver(0, host="127.0.0.1", subject="robot") as receiver:
        with LiveLinkFaceSender(("127.0.0.1", receiver.port), subject="robot") as sender:
            assert receiver.latest() is None
            for k in range(5):
                sender.send(np.full(51, k / 10), k / 60)
            import time

            deadline = time.monotonic() + 2.0
            newest = None
            while newest is None and time.monotonic() < deadline:
                newest = receiver.latest()
                time.sleep(0.01)
            while (more := receiver.latest()) is not None:  # the rest, if it came late
                newest = more
        assert newest is not None and newest.frame == 4
        assert receiver.status().received == 5


def test_a_port_in_use_and_bad_addresses_are_clear_errors() -> None:
    with LiveLinkFaceReceiver(0, host="127.0.0.1") as first:
        second = LiveLinkFaceReceiver(first.port, host="127.0.0.1")
        with pytest.raises(
            StreamError, match=f"cannot listen for Live Link Face on 127.0.0.1:{first.port}"
        ):
            second.open()
    with pytest.raises(StreamError, match=r"UDP port 70000 must be in 0\.\.65535"):
        LiveLinkFaceReceiver(70000)
    assert parse_address("11111") == ("127.0.0.1", 11111)
    assert parse_address("10.0.0.5:11112") == ("10.0.0.5", 11112)
    assert parse_address(":9000", default_host="0.0.0.0") == ("0.0.0.0", 9000)
    for bad in ("host:", "host:0", "host:port", "1:99999"):
        with pytest.raises(StreamError, match="must be HOST:PORT or PORT"):
            parse_address(bad)
    with pytest.raises(StreamError, match="subject name must not be empty"):
        LiveLinkFaceSender("127.0.0.1:11111", subject="")


def test_a_sender_that_cannot_send_reports_once_and_goes_on() -> None:
    events: list[str] = []
    sender = LiveLinkFaceSender(("no-such-host.invalid", 11111), on_event=events.append)
    with sender:
        for k in range(3):
            assert not sender.send(np.zeros(51), k / 60)
    assert sender.failed == 3 and sender.sent == 0
    assert len(events) == 1 and "cannot send to no-such-host.invalid:11111" in events[0]


def test_next_frame_gives_the_head_pose_for_the_neck(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    import time

    from facekit.io.backends import SimBackend
    from facekit.runtime.playback import Player

    head = np.array([0.2, -0.05, 0.03])
    with (
        LiveLinkFaceReceiver(0, host="127.0.0.1", subject="robot") as receiver,
        LiveLinkFaceSender(("127.0.0.1", receiver.port), subject="robot") as sender,
    ):
        assert receiver.next_frame() is None
        sender.send(np.full(51, 0.1), 0.0, head_pose=head)
        deadline = time.monotonic() + 2.0
        polled = None
        while polled is None and time.monotonic() < deadline:
            polled = receiver.next_frame()
            time.sleep(0.01)
    assert polled is not None
    coefficients, pose = polled
    np.testing.assert_allclose(coefficients, 0.1, atol=1e-6)
    np.testing.assert_allclose(pose, head, atol=1e-6)  # float32 on the wire
    # the player takes the pair: the neck servo follows the phone's head yaw
    backend = SimBackend(tiny_spec)
    frames = iter([polled] * 5)
    Player(tiny_spec, backend, settle_s=0.0).play_stream(
        lambda: next(frames, None), max_ticks=5
    )  # fmt: skip
    neck = tiny_spec.neck_actuator_indices[0]
    reached = float(np.abs(backend.commands[:, neck]).max())
    assert reached == pytest.approx(0.2 / np.radians(30.0), rel=1e-3)  # 30 deg per unit
