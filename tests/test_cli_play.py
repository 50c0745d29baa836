"""``facekit play`` end to end: sim, livelink, serial (fake device) and the error paths."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.cli import main
from facekit.coefficients import CoefficientSequence, read_coefficients, write_coefficients
from facekit.spec import save_spec


@pytest.fixture()
def robot(tiny_spec, tmp_path: Path) -> Path:  # type: ignore[no-untyped-def]
    return save_spec(tiny_spec, tmp_path / "robot")


def clip_file(tmp_path: Path, jaw_peak: float = 0.8, frames: int = 8) -> Path:
    values = np.zeros((frames, 51))
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = np.linspace(0, jaw_peak, frames)
    return write_coefficients(tmp_path / "clip.csv", CoefficientSequence.from_rate(values, 25.0))


def test_play_on_sim(robot: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["play", str(clip_file(tmp_path)), "--robot", str(robot)]) == 0
    err = capsys.readouterr().err
    assert "playing 8 frames" in err and "played 8 frames" in err
    assert "0 dropped, 0 clamped" in err


def test_play_to_livelink_csv(robot: Path, tmp_path: Path) -> None:
    out = tmp_path / "twin.csv"
    args = ["play", str(clip_file(tmp_path)), "--robot", str(robot), "--backend", "livelink"]
    assert main([*args, "--out", str(out), "--quiet"]) == 0
    take = read_coefficients(out)
    jaw = take.channel("jawOpen")
    # neutral frames, the 8 played frames, then the ease back (neutral again)
    np.testing.assert_allclose(jaw[jaw > 0], np.linspace(0, 0.8, 8)[1:])
    assert jaw[0] == 0.0 and jaw[-1] == 0.0


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")
def test_play_over_serial_to_fake_device(
    robot: Path, tmp_path: Path, tiny_spec, fake_device
) -> None:  # type: ignore[no-untyped-def]
    from facekit.io.protocol import channel_limits

    with fake_device(tmp_path / "dev") as device:
        args = ["play", str(clip_file(tmp_path)), "--robot", str(robot), "--backend", "serial"]
        assert main([*args, "--port", device.port, "--quiet"]) == 0
    log = device.log()
    assert len(log.received) >= 8
    limits = channel_limits(tiny_spec)
    jaw = tiny_spec.actuators[2].channel.index
    assert log.received[:, jaw].max() > limits[jaw].neutral_us  # the jaw opened
    for channel, record in limits.items():
        assert log.received[0, channel] == record.neutral_us  # neutral first
        assert log.received[-1, channel] == record.neutral_us  # and last


def test_play_errors(robot: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    clip = str(clip_file(tmp_path))
    assert main(["play", clip, "--robot", str(robot), "--backend", "serial"]) == 1
    assert "needs --port" in capsys.readouterr().err
    missing = str(tmp_path / "ttyNONE")
    assert (
        main(["play", clip, "--robot", str(robot), "--backend", "serial", "--port", missing]) == 1
    )
    assert "cannot open serial port" in capsys.readouterr().err
    broken = tmp_path / "broken.csv"
    broken.write_text("time,jawOpen\n0,0.1\n0.04\n")
    assert main(["play", str(broken), "--robot", str(robot)]) == 1
    assert "broken.csv, line 3" in capsys.readouterr().err
    assert main(["play", clip, "--robot", str(tmp_path / "no-robot")]) == 1
    assert "error" in capsys.readouterr().err


def test_the_value_rule(robot: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    overshoot = str(clip_file(tmp_path, jaw_peak=1.3))  # a filter's overshoot: clipped, said once
    assert main(["play", overshoot, "--robot", str(robot)]) == 0
    err = capsys.readouterr().err
    assert err.count("clipped 2 value(s) outside [0, 1]; the worst, jawOpen = 1.3 at frame 7") == 1
    assert main(["play", overshoot, "--robot", str(robot), "--strict"]) == 1
    assert "jawOpen = 1.114" in capsys.readouterr().err  # the first frame outside [0, 1]
    beyond = str(clip_file(tmp_path, jaw_peak=1.8))  # beyond the band: refused unless --clip
    assert main(["play", beyond, "--robot", str(robot)]) == 1
    assert "jawOpen = 1.54" in capsys.readouterr().err  # the first frame beyond the band
    assert main(["play", beyond, "--robot", str(robot), "--clip", "--quiet"]) == 0
    assert main(["play", beyond, "--robot", str(robot), "--clip", "--strict"]) == 2
    assert "not allowed with argument" in capsys.readouterr().err


def test_negative_timestamps_are_refused_before_anything_moves(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, capsys
) -> None:
    values = np.zeros((50, 51))
    values[:, JAW] = 0.5
    sequence = CoefficientSequence.from_rate(values, 25.0)
    lines = write_coefficients(tmp_path / "c.csv", sequence).read_text().splitlines()
    shifted = [lines[0]] + [
        f"{float(r.split(',')[0]) - 1.0!r}," + r.split(",", 1)[1] for r in lines[1:]
    ]
    (tmp_path / "negative.csv").write_text("\n".join(shifted) + "\n")
    assert main(["play", str(tmp_path / "negative.csv"), "--robot", str(robot)]) == 1
    err = capsys.readouterr().err
    assert "time starts at -1" in err and "times are seconds from the start of the take" in err
    assert "playing" not in err, "nothing moved"


def test_audio_without_sound_library(
    robot: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    try:
        import sounddevice  # noqa: F401
    except (ImportError, OSError):
        pass
    else:
        pytest.skip("sounddevice works here; the missing-library path cannot be shown")
    import soundfile

    clip = str(clip_file(tmp_path))
    speech = str(tmp_path / "speech.wav")
    soundfile.write(speech, np.zeros(1600, np.float32), 16000)
    assert main(["play", clip, "--robot", str(robot), "--audio", speech]) == 1
    assert "--no-audio" in capsys.readouterr().err
    args = ["play", clip, "--robot", str(robot), "--audio", speech, "--no-audio", "--quiet"]
    assert main(args) == 0


def test_a_missing_audio_file_is_named_before_the_sound_library(
    robot: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--audio nonexist.wav`` complained about sounddevice/PortAudio, not the file."""
    clip = str(clip_file(tmp_path))
    missing = str(tmp_path / "nonexist.wav")
    assert main(["play", clip, "--robot", str(robot), "--audio", missing]) == 1
    err = capsys.readouterr().err
    assert f"audio file {missing} does not exist" in err and "sounddevice" not in err


@pytest.fixture()
def twin():  # type: ignore[no-untyped-def]
    """A Live Link Face receiver on a free local port (what a MetaHuman twin listens with)."""
    from facekit.io.livelink_face import LiveLinkFaceReceiver

    with LiveLinkFaceReceiver(0, host="127.0.0.1") as receiver:
        yield receiver


def watch(twin, session, until, timeout: float = 60.0) -> list:  # type: ignore[no-untyped-def]
    """The frames the twin receives until ``until(frames)`` holds (reading the command's
    output meanwhile); fails the test after ``timeout`` s."""
    import time

    frames: list = []
    deadline = time.monotonic() + timeout
    while not until(frames):
        assert time.monotonic() < deadline, (
            f"the twin saw {len(frames)} frames; output:\n{session.text}"
        )
        frame = twin.receive(timeout_s=0.05)
        if frame is not None:
            frames.append(frame)
        session.read(0.0)
    return frames


JAW = BLENDSHAPE_NAMES.index("jawOpen")


def mouth_open_clip(tmp_path: Path, frames: int) -> Path:
    values = np.full((frames, 51), 0.0)
    values[:, JAW] = 0.7
    return write_coefficients(tmp_path / "long.csv", CoefficientSequence.from_rate(values, 25.0))


@pytest.mark.parametrize(("stop", "status", "message"), [
    ("SIGINT", 130, "interrupted: the robot is at neutral"),
    ("SIGTERM", 143, "stopped by SIGTERM: the robot is at neutral"),
    ("SIGHUP", 129, "stopped by SIGHUP: the robot is at neutral"),
])  # fmt: skip
def test_a_stopped_playback_eases_to_neutral_and_writes_a_whole_take(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, facekit_on_pty, twin, stop: str, status: int, message: str
) -> None:
    import signal

    clip = mouth_open_clip(tmp_path, 250)  # ten seconds, mouth open
    out = tmp_path / "twin.csv"
    out.write_text("the previous take\n")
    args = ["play", clip, "--robot", robot, "--backend", "livelink", "--out", out,
            "--stream", f"127.0.0.1:{twin.port}"]  # fmt: skip
    session = facekit_on_pty(args)
    watch(twin, session, lambda f: bool(f) and f[-1].coefficients[JAW] > 0.69)  # mouth open
    assert out.read_text() == "the previous take\n", "replaced only when the take is whole"
    session.process.send_signal(getattr(signal, stop))
    eased = watch(twin, session, lambda f: bool(f) and f[-1].coefficients[JAW] == 0.0)
    assert session.wait() == status, session.text
    assert message in session.text
    take = read_coefficients(out)
    jaw = take.channel("jawOpen")
    assert jaw.max() == pytest.approx(0.7) and len(jaw) < 250
    assert jaw[-1] == 0.0  # the last frames are neutral
    assert eased[-1].coefficients[JAW] == 0.0, "the twin saw the neutral face too"
    assert not list(tmp_path.glob(".twin.csv.part.*")), "no debris"


def test_a_killed_playback_leaves_the_previous_take(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, facekit_on_pty, twin
) -> None:
    import signal

    clip = mouth_open_clip(tmp_path, 250)
    out = tmp_path / "twin.csv"
    out.write_text("the previous take\n")
    args = ["play", clip, "--robot", robot, "--backend", "livelink", "--out", out,
            "--stream", f"127.0.0.1:{twin.port}"]  # fmt: skip
    session = facekit_on_pty(args)
    watch(twin, session, lambda f: bool(f) and f[-1].coefficients[JAW] > 0.69)
    session.process.send_signal(signal.SIGKILL)
    assert session.wait() == -signal.SIGKILL
    assert out.read_text() == "the previous take\n"
    (part,) = tmp_path.glob(".twin.csv.part.*")  # what was played, for the curious
    assert read_coefficients(part, format="livelink").channel("jawOpen").max() > 0.69


def test_livelink_default_output_goes_to_the_current_folder(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, monkeypatch
) -> None:
    clip = clip_file(tmp_path)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    assert main(["play", str(clip), "--robot", str(robot), "--backend", "livelink", "--quiet"]) == 0
    assert (work / "clip.livelink.csv").exists()


def test_estop_keys_on_a_terminal(robot: Path, tmp_path: Path, facekit_on_pty, twin) -> None:  # type: ignore[no-untyped-def]
    import signal

    clip = mouth_open_clip(tmp_path, 500)
    out = tmp_path / "twin.csv"
    args = ["play", clip, "--robot", robot, "--backend", "livelink", "--out", out,
            "--stream", f"127.0.0.1:{twin.port}"]  # fmt: skip
    session = facekit_on_pty(args)
    session.expect(b"keys: space")
    watch(twin, session, lambda f: len(f) >= 15 and f[-1].coefficients[JAW] > 0.5)
    session.send(b"e")
    session.expect(b"e-stop: holding neutral")
    watch(twin, session, lambda f: len(f) >= 10)
    session.send(b"r")
    session.expect(b"e-stop released")
    watch(twin, session, lambda f: len(f) >= 20)
    session.process.send_signal(signal.SIGINT)
    assert session.wait() == 130, session.text
    jaw = read_coefficients(out).channel("jawOpen")
    opened = np.flatnonzero(jaw > 0.5)
    gap = np.flatnonzero(
        (jaw == 0.0) & (np.arange(len(jaw)) > opened[0]) & (np.arange(len(jaw)) < opened[-1])
    )
    assert len(gap) >= 5  # held neutral while e-stopped, between two stretches of motion
    assert jaw[-1] == 0.0


def test_the_default_livelink_output_never_overwrites_its_input(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, monkeypatch, capsys
) -> None:
    work = tmp_path / "work"
    work.mkdir()
    values = np.zeros((121, 51))
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = np.linspace(0, 0.5, 121)
    recording = write_coefficients(
        work / "take.livelink.csv", CoefficientSequence.from_rate(values, 60.0), format="livelink"
    )
    before = recording.read_bytes()
    monkeypatch.chdir(work)
    args = ["play", "take.livelink.csv", "--robot", str(robot), "--backend", "livelink"]
    assert main([*args, "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "Live Link recording (--out) take.livelink.csv is also an input" in err
    assert recording.read_bytes() == before, "the recording was not touched"
    assert sorted(p.name for p in work.iterdir()) == ["take.livelink.csv"], "no debris"
    # an explicit --out that is an input, or inside the robot's folder, is refused too
    assert main([*args, "--out", str(recording), "--quiet"]) == 1
    assert "is also an input" in capsys.readouterr().err
    assert main([*args, "--out", str(robot / "twin.csv"), "--quiet"]) == 1
    assert f"is inside the input folder {robot}" in capsys.readouterr().err
    assert main([*args, "--out", "other.csv", "--quiet"]) == 0
    assert recording.read_bytes() == before
    jaw = read_coefficients(work / "other.csv").channel("jawOpen")
    assert jaw.max() == pytest.approx(0.5, abs=0.01)


def free_udp_port() -> int:
    import socket

    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def test_live_link_face_from_a_phone_drives_the_robot_live(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, facekit_on_pty
) -> None:
    import socket
    import struct
    import time

    from facekit.io.livelink_face import LiveLinkFaceSender, build_frame, encode_packet

    port = free_udp_port()
    out = tmp_path / "live.csv"
    args = ["play", "--input", f"livelink-udp:127.0.0.1:{port}", "--robot", robot,
            "--backend", "livelink", "--out", out, "--seconds", "4"]  # fmt: skip
    session = facekit_on_pty(args)
    session.expect(b"listening for Live Link Face on 127.0.0.1:")
    values = np.zeros(51)
    with (
        LiveLinkFaceSender(("127.0.0.1", port), subject="iPhone") as phone,
        socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as raw,
    ):
        start = time.monotonic()
        while time.monotonic() - start < 1.5:  # the phone's 60 fps, mouth opening
            values[JAW] = min(0.6, time.monotonic() - start)
            phone.send(values, time.monotonic() - start)
            session.read(1 / 60)
        values[JAW] = 1.2  # a little beyond [0, 1]: the value rule clips it (overshoot band)
        phone.send(values, 1.6)
        session.read(0.2)
        raw.sendto(b"not a live link packet", ("127.0.0.1", port))
        quarter = np.where(np.arange(51) == JAW, 0.25, 0.0)
        nan = encode_packet(build_frame(quarter, 2.0, subject="iPhone")).replace(
            struct.pack(">f", 0.25), struct.pack(">f", float("nan"))
        )
        raw.sendto(nan, ("127.0.0.1", port))
        other = build_frame(np.ones(51), 2.0, subject="someone else's phone")
        raw.sendto(encode_packet(other), ("127.0.0.1", port))
    assert session.wait(timeout=60) == 0, session.text
    text = session.text
    assert "following subject 'iPhone'" in text
    assert "rejected packet 1: Live Link Face packet version 110" in text
    assert "rejected 2, other subjects 1" in text
    jaw = read_coefficients(out).channel("jawOpen")
    assert "live link: clipped 1 value(s) outside [0, 1]" in text
    assert np.any(np.isclose(jaw, 0.6)), "the robot followed the phone"
    assert jaw.max() == 1.0, "1.2 arrived clipped to 1"
    assert jaw[-1] == 0.0, "eased to neutral when the phone went quiet, and at the end"


def test_live_input_errors(robot: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    clip = str(clip_file(tmp_path))
    assert main(["play", "--robot", str(robot)]) == 1
    assert "give a coefficient file or --input livelink-udp:PORT" in capsys.readouterr().err
    assert main(["play", clip, "--input", "livelink-udp:11111", "--robot", str(robot)]) == 1
    assert "(one of them, not both)" in capsys.readouterr().err
    assert main(["play", "--input", "osc:9000", "--robot", str(robot)]) == 1
    assert (
        "unknown --input source 'osc'; valid choices: livelink-udp:PORT" in capsys.readouterr().err
    )
    assert main(["play", "--input", "livelink-udp:port", "--robot", str(robot)]) == 1
    assert "must be HOST:PORT or PORT" in capsys.readouterr().err
    assert main(["play", clip, "--seconds", "3", "--robot", str(robot)]) == 1
    assert "--seconds goes with --input" in capsys.readouterr().err
    import socket

    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        port = taken.getsockname()[1]
        args = ["play", "--input", f"livelink-udp:127.0.0.1:{port}", "--robot", str(robot)]
        assert main([*args, "--seconds", "1"]) == 1
    assert f"cannot listen for Live Link Face on 127.0.0.1:{port}" in capsys.readouterr().err


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")
def test_a_lost_port_is_not_reported_as_neutral(  # type: ignore[no-untyped-def]
    robot: Path, tmp_path: Path, fake_device, capsys
) -> None:
    import threading
    import time

    clip = mouth_open_clip(tmp_path, 25)  # one second, mouth open
    device = fake_device(tmp_path / "dev")
    device.start()
    unplug = threading.Timer(0.9, device.vanish)  # unplugged during the last frames / the ease
    unplug.start()
    args = ["play", str(clip), "--robot", str(robot), "--backend", "serial", "--port", device.port]
    start = time.monotonic()
    assert main(args) == 0
    unplug.join()
    err = capsys.readouterr().err
    assert time.monotonic() - start > 0.9
    assert "the robot is at neutral" not in err
    assert "done, but the port was lost, so neutral is not confirmed" in err
    # with the board there to the end, the ease is confirmed
    device.start()
    assert main([*args, "--quiet"]) == 0
    assert "not confirmed" not in capsys.readouterr().err
