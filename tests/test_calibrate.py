"""Servo calibration: the scripted state machine, saving into the spec, and ``facekit calibrate``."""

from __future__ import annotations

import io
import shutil
from pathlib import Path

import pytest

from facekit.cli import main
from facekit.errors import ServoIOError
from facekit.io.calibration import MAX_STEP_US, Calibrator, RecordingLink, envelope
from facekit.spec import load_spec, save_spec


@pytest.fixture()
def robot(tiny_spec, tmp_path: Path) -> Path:  # type: ignore[no-untyped-def]
    return save_spec(tiny_spec, tmp_path / "robot")


def run_script(calibrator: Calibrator, script: str) -> list[str]:
    return [calibrator.handle(line) for line in script.strip().splitlines()]


def test_moves_records_and_saves(tiny_spec, robot: Path) -> None:  # type: ignore[no-untyped-def]
    link = RecordingLink()
    calibrator = Calibrator(tiny_spec, link, robot, channel=0)
    assert link.limits[0] == envelope(tiny_spec.actuators[0].calibration, 200)
    answers = run_script(
        calibrator,
        """
        - 100
        - 100
        min
        +++
        +70
        goto 1500
        neutral
        + 100
        + 100
        max
        reverse
        range 60
        show
        save
        """,
    )
    assert answers[0] == "channel 0: 1400 us"
    assert answers[3] == "channel 0: 1330 us"
    assert answers[4] == "channel 0: 1400 us"
    assert answers[6] == "channel 0: neutral = 1500 us"
    assert "max = 1700 us" in answers[9]
    assert "direction -1" in answers[10]
    assert "saved" in answers[-1]
    saved = load_spec(robot).actuators[0].calibration
    assert (saved.min_pulse_us, saved.neutral_pulse_us, saved.max_pulse_us) == (1300, 1500, 1700)
    assert saved.direction == -1 and saved.angle_range_deg == 60
    # every other actuator kept its calibration
    assert load_spec(robot).actuators[1].calibration == tiny_spec.actuators[1].calibration
    calibrator.finish()
    assert link.closed
    assert link.moves[-1][0] == 1500  # back to the recorded neutral


def test_motion_is_bounded(tiny_spec, robot: Path) -> None:  # type: ignore[no-untyped-def]
    link = RecordingLink()
    calibrator = Calibrator(tiny_spec, link, robot)
    assert "refused" in calibrator.handle(f"goto {1500 + MAX_STEP_US + 1}")
    for _ in range(12):
        answer = calibrator.handle("+ 100")
    assert answer == "channel 0: 2200 us (envelope limit)"  # max 2000 + widen 200
    for move in link.moves:  # RecordingLink raises on anything outside the envelope
        assert all(400 <= p <= 2600 for p in move.values())


def test_invalid_calibration_is_not_saved(tiny_spec, robot: Path) -> None:  # type: ignore[no-untyped-def]
    calibrator = Calibrator(tiny_spec, RecordingLink(), robot, channel=0)
    # a max below the pulse the actuator's command limit needs
    answers = run_script(calibrator, "+ 50\nmax\nsave")
    assert answers[-1].startswith("not saved:") and "mouth_corner_left.a0" in answers[-1]
    assert load_spec(robot).actuators[0].calibration == tiny_spec.actuators[0].calibration


def test_channel_selection(tiny_spec, robot: Path) -> None:  # type: ignore[no-untyped-def]
    calibrator = Calibrator(tiny_spec, RecordingLink(), robot)
    assert calibrator.handle("channel jaw.a0").startswith("channel 2 (jaw.a0)")
    assert calibrator.handle("next").startswith("channel 16 (neck.yaw)")
    assert calibrator.handle("next").startswith("channel 0 ")
    assert calibrator.handle("prev").startswith("channel 16 ")
    assert "no channel '9'" in calibrator.handle("channel 9")
    assert "unknown command" in calibrator.handle("dance")
    assert "cannot understand" in calibrator.handle("goto lots")
    assert "range must be" in calibrator.handle("range 0")
    assert "commands" in calibrator.handle("help")
    assert calibrator.handle("list").count("\n") == 3
    with pytest.raises(ServoIOError, match="no channel '7'"):
        Calibrator(tiny_spec, RecordingLink(), robot, channel=7)
    with pytest.raises(ServoIOError, match="step"):
        Calibrator(tiny_spec, RecordingLink(), robot, step_us=500)


def test_cli_scripted_session_without_hardware(robot: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    script = tmp_path / "session.txt"
    script.write_text("channel 2\n- 100\n- 100\nmin\nsave\nquit\n")
    assert main(["calibrate", "--robot", str(robot), "--sim", "--script", str(script)]) == 0
    out = capsys.readouterr().out
    assert "channel 2: min = 1300 us" in out and "saved" in out and "bye" in out
    assert load_spec(robot).actuators[2].calibration.min_pulse_us == 1300


def test_a_widening_that_is_not_a_number_of_us_is_refused(tiny_spec, robot: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    for bad in (float("nan"), float("-inf"), -1.0, 3000.0):
        with pytest.raises(ServoIOError, match=r"widen must be a number of us in 0\.\.2200"):
            Calibrator(tiny_spec, RecordingLink(), robot, widen_us=bad)
    assert main(["calibrate", "--robot", str(robot), "--sim", "--widen", "nan"]) == 1
    assert "widen must be a number of us" in capsys.readouterr().err


def test_a_script_that_cannot_be_read_is_a_clear_error(robot: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    binary = tmp_path / "binary.txt"
    binary.write_bytes(b"channel 2\n\x80\xff\n")
    for script, message in (
        (tmp_path / "none.txt", "no such file"),
        (tmp_path, "is a folder"),
        (binary, "is not UTF-8 text"),
    ):
        assert main(["calibrate", "--robot", str(robot), "--sim", "--script", str(script)]) == 1
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err


def test_cli_needs_port_or_sim(robot: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["calibrate", "--robot", str(robot)]) == 1
    assert "--port" in capsys.readouterr().err


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")
def test_cli_on_the_fake_board(
    robot: Path, tmp_path: Path, monkeypatch, tiny_spec, fake_device
) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr("sys.stdin", io.StringIO("+ 80\n+ 80\n+ 80\n+ 20\nmax\nsave\n"))
    with fake_device(tmp_path / "dev") as device:
        args = ["calibrate", "--robot", str(robot), "--port", device.port, "--channel", "16"]
        assert main([*args, "--script", "-"]) == 0
    received = device.log().received[:, 16]
    received = received[received > 0]
    assert received.max() == 1760 and received[0] == 1500
    assert received[-1] == 1500  # back to neutral at the end
    assert load_spec(robot).actuators[3].calibration.max_pulse_us == 1760


def test_cli_single_keys_on_a_terminal(robot: Path, facekit_on_pty) -> None:  # type: ignore[no-untyped-def]
    session = facekit_on_pty(["calibrate", "--robot", robot, "--sim"])
    session.expect(b"keys:")  # the terminal is in key mode
    for keys, answer in (
        (b"[", b"1450 us"), (b"[", b"1400 us"), (b"m", b"min = 1400"),
        (b":goto 1480\n", b"1480 us"), (b"x", b"no key 'x'"), (b"s", b"saved"), (b"q", b"bye"),
    ):  # fmt: skip
        session.send(keys)
        session.expect(answer, timeout=20.0)
    assert session.wait() == 0, session.text
    saved = load_spec(robot).actuators[0].calibration
    assert saved.min_pulse_us == 1400


@pytest.mark.parametrize("bad", ["inf", "-inf", "nan", "1e400", "-Infinity"])
def test_goto_a_non_finite_pulse_is_refused_and_the_session_goes_on(  # type: ignore[no-untyped-def]
    tiny_spec, robot: Path, bad: str
) -> None:
    link = RecordingLink()
    calibrator = Calibrator(tiny_spec, link, robot)
    moves = len(link.moves)
    answer = calibrator.handle(f"goto {bad}")
    assert f"goto needs a pulse in microseconds, e.g. 'goto 1500', not {bad!r}" == answer
    assert len(link.moves) == moves, "nothing moved"
    assert calibrator.handle("goto 1480") == "channel 0: 1480 us"
    assert calibrator.handle("goto 1479.6") == "channel 0: 1480 us"  # rounded, not truncated


def test_cli_script_with_goto_inf_reports_and_goes_on(robot: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    script = tmp_path / "session.txt"
    script.write_text("goto inf\n+ 99999999999999999999999\ngoto 1490\nquit\n")
    assert main(["calibrate", "--robot", str(robot), "--sim", "--script", str(script)]) == 0
    out = capsys.readouterr().out
    assert "goto needs a pulse in microseconds" in out
    assert "channel 0: 1490 us" in out and "bye" in out
