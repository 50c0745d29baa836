"""Servo backends: the shared interface, clamping, sim recording, Live Link CSV + UDP stream."""

from __future__ import annotations

import dataclasses
import inspect
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import read_coefficients
from facekit.errors import InvalidChoiceError, OutputError, ServoIOError
from facekit.io import backends
from facekit.io.backends import (
    BACKEND_OPTIONS,
    LiveLinkBackend,
    SerialBackend,
    ServoBackend,
    ServoFrame,
    SimBackend,
    create_backend,
    parse_host_port,
)
from facekit.spec import PulseMap, ServoCalibration


def frame_at(spec, k: int, command: float = 0.5) -> ServoFrame:  # type: ignore[no-untyped-def]
    commands = np.array([np.clip(command, a.lower, a.upper) for a in spec.actuators])
    pulses = np.array([float(a.pulse_us(c)) for a, c in zip(spec.actuators, commands, strict=True)])
    coefficients = np.zeros(51)
    coefficients[BLENDSHAPE_NAMES.index("jawOpen")] = k / 10
    return ServoFrame(k / 25, commands, pulses, coefficients, np.array([0.1, 0.0, -0.1]))


def test_every_backend_implements_the_interface(tiny_spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    backends = [
        create_backend("sim", tiny_spec),
        create_backend("livelink", tiny_spec, path=tmp_path / "t.csv"),
        create_backend("serial", tiny_spec, port="/dev/null-not-a-port"),
    ]
    for backend in backends:
        assert isinstance(backend, ServoBackend)
    assert [b.name for b in backends] == ["sim", "livelink", "serial"]
    assert isinstance(backends[2], SerialBackend)


def test_create_backend_errors(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InvalidChoiceError, match="sim, serial, livelink"):
        create_backend("can-bus", tiny_spec)
    with pytest.raises(ServoIOError, match="needs a port"):
        create_backend("serial", tiny_spec)
    with pytest.raises(ServoIOError, match="needs path"):
        create_backend("livelink", tiny_spec)
    with pytest.raises(ServoIOError, match=r"needs a port, e\.g\. port="):
        create_backend("serial", tiny_spec, port="")
    with pytest.raises(
        ServoIOError, match=r"sim backend: unknown option.s. colour; valid: simulate, simulator"
    ):
        create_backend("sim", tiny_spec, colour="red")
    with pytest.raises(ServoIOError, match="option baudrate must be an integer, got 'fast'"):
        create_backend("serial", tiny_spec, port="/dev/x", baudrate="fast")
    with pytest.raises(ServoIOError, match="option baudrate must be an integer, got True"):
        create_backend("serial", tiny_spec, port="/dev/x", baudrate=True)
    with pytest.raises(ServoIOError, match="option timecode_fps must be a number"):
        create_backend("livelink", tiny_spec, path="t.csv", timecode_fps="60")
    with pytest.raises(ServoIOError, match="option path must be a file path, got 3"):
        create_backend("livelink", tiny_spec, path=3)
    with pytest.raises(ServoIOError, match="option on_event must be a function"):
        create_backend("sim", tiny_spec, on_event="print")
    with pytest.raises(
        ServoIOError, match=r"option simulator must be an object with step\(commands\)"
    ):
        create_backend("sim", tiny_spec, simulator=object())
    # None means the backend's default
    assert create_backend("livelink", tiny_spec, path="t.csv", stream=None).address is None  # type: ignore[attr-defined]


def test_backend_options_are_the_constructors_keywords() -> None:
    constructors = {"sim": SimBackend, "serial": SerialBackend, "livelink": LiveLinkBackend}
    extra = {"sim": {"simulate"}, "serial": set(), "livelink": set()}
    for name, backend in constructors.items():
        parameters = inspect.signature(backend.__init__).parameters
        keywords = {n for n, p in parameters.items() if n not in ("self", "spec")}
        assert set(BACKEND_OPTIONS[name]) == keywords | extra[name], name


def test_a_bug_inside_a_backend_is_not_reported_as_a_user_error(
    tiny_spec, monkeypatch: pytest.MonkeyPatch
) -> None:  # type: ignore[no-untyped-def]
    class Broken(SimBackend):
        def __init__(self, *args: object, **kwargs: object) -> None:
            raise TypeError("a bug in the backend")

    monkeypatch.setattr(backends, "SimBackend", Broken)
    with pytest.raises(TypeError, match="a bug in the backend"):
        create_backend("sim", tiny_spec)


def test_simulate_steps_the_runtime_simulator(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    from facekit.runtime.simulator import SimState, Simulator

    backend = create_backend("sim", tiny_spec, simulate=True)
    assert isinstance(backend, SimBackend) and isinstance(backend.simulator, Simulator)
    with backend:
        backend.send(frame_at(tiny_spec, 1))
    assert len(backend.simulated) == 1 and isinstance(backend.simulated[0], SimState)


def test_frames_at_a_command_limit_report_no_clamp(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    # every actuator at a command limit whose pulse the wire limits round inwards by > 0.5 us
    calibration = ServoCalibration(1000.0, 2000.0, 1500.3, 1, 100.0)
    actuators = tuple(dataclasses.replace(a, calibration=calibration) for a in tiny_spec.actuators)
    spec = dataclasses.replace(tiny_spec, actuators=actuators)
    pulse_map = PulseMap.from_spec(spec)
    events: list[str] = []
    with SimBackend(spec, on_event=events.append) as backend:
        for column in (0, 1, 0):
            commands = np.array([(a.lower, a.upper)[column] for a in spec.actuators])
            backend.send(ServoFrame(0.0, commands, pulse_map.pulses(commands)))
        assert events == [] and backend.status().clamped == 0
        np.testing.assert_array_equal(backend.pulses[0], pulse_map.wire_limits.low)
        np.testing.assert_array_equal(backend.pulses[1], pulse_map.wire_limits.high)
        lower = np.array([a.lower for a in spec.actuators])
        backend.send(ServoFrame(0.0, lower, pulse_map.limit_pulses_us[:, 0] - 0.3))
    assert backend.status().clamped == len(spec.actuators)
    assert events == [f"sim: clamped {len(spec.actuators)} pulse(s) to the calibrated limits"]
    np.testing.assert_array_equal(backend.pulses[-1], pulse_map.wire_limits.low)


def test_sim_records_and_clamps(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    events: list[str] = []
    backend = SimBackend(tiny_spec, on_event=events.append)
    with backend:
        for k in range(5):
            backend.send(frame_at(tiny_spec, k))
        wild = frame_at(tiny_spec, 5)
        backend.send(wild._replace(pulses_us=wild.pulses_us + 800.0))
    assert backend.times.shape == (6,)
    assert backend.commands.shape == (6, len(tiny_spec.actuators))
    assert np.all(backend.pulses <= PulseMap.from_spec(tiny_spec).wire_limits.high)
    status = backend.status()
    assert status.frames_sent == 6 and status.clamped == len(tiny_spec.actuators)
    assert events and "clamped" in events[0]
    backend.estop(True)
    backend.estop(False)
    assert backend.estops == ((0.2, True), (0.2, False))


def test_sim_steps_a_simulator(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    class Recorder:
        def step(self, commands):  # type: ignore[no-untyped-def]
            return commands.sum()

    backend = SimBackend(tiny_spec, simulator=Recorder())
    backend.send(frame_at(tiny_spec, 0, command=0.25))
    assert backend.simulated == [pytest.approx(0.25 * len(tiny_spec.actuators))]


def test_livelink_take_replaces_the_previous_one_only_when_complete(
    tiny_spec, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "take.csv"
    path.write_text("the previous good take\n")
    backend = LiveLinkBackend(tiny_spec, path)
    backend.open()
    for k in range(8):
        backend.send(frame_at(tiny_spec, k))
    # while playing (or after a crash): the previous take is intact, and what was played is
    # flushed row by row into the hidden part file beside it
    assert path.read_text() == "the previous good take\n"
    (part,) = tmp_path.glob(".take.csv.part.*")
    assert read_coefficients(part, format="livelink").num_frames == 8
    backend.close()
    assert not list(tmp_path.glob(".take.csv.part.*")), "no debris"
    take = read_coefficients(path)
    np.testing.assert_allclose(take.time, np.arange(8) / 25, atol=1e-5)
    np.testing.assert_allclose(take.channel("jawOpen"), np.arange(8) / 10)
    assert take.head_pose is not None
    np.testing.assert_allclose(take.head_pose[0], [0.1, 0.0, -0.1])
    backend.close()  # twice is fine
    assert read_coefficients(path).num_frames == 8


def test_livelink_streams_live_link_face_packets_over_udp(tiny_spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.io.livelink_face import LiveLinkFaceReceiver

    with LiveLinkFaceReceiver(0, host="127.0.0.1") as receiver:
        stream = f"127.0.0.1:{receiver.port}"
        backend = LiveLinkBackend(tiny_spec, tmp_path / "t.csv", stream=stream, subject="twin")
        with backend:
            for k in range(3):
                backend.send(frame_at(tiny_spec, k))
        frames = list(receiver.frames(timeout_s=1.0))
    assert [f.subject for f in frames] == ["twin"] * 3
    assert len({f.device_id for f in frames}) == 1, "one device id per stream"
    assert [f.frame for f in frames] == [0, 2, 4]  # 0.04 s apart at 60 fps: 2.4 frames
    assert frames[1].subframe == pytest.approx(0.4, abs=1e-6)
    assert frames[2].coefficients[BLENDSHAPE_NAMES.index("jawOpen")] == pytest.approx(0.2)
    np.testing.assert_allclose(frames[0].head, [0.1, 0.0, -0.1], atol=1e-7)
    assert frames[1].time_s == pytest.approx(0.04)
    assert backend.datagrams_failed == 0


def test_livelink_errors(tiny_spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ServoIOError, match="HOST:PORT"):
        LiveLinkBackend(tiny_spec, tmp_path / "t.csv", stream="localhost:port")
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="cannot create the folder"):
        LiveLinkBackend(tiny_spec, tmp_path / "file" / "t.csv").open()
    with pytest.raises(ServoIOError, match="before open"):
        LiveLinkBackend(tiny_spec, tmp_path / "t.csv").send(frame_at(tiny_spec, 0))
    with pytest.raises(ServoIOError, match="subject name must not be empty"):
        LiveLinkBackend(tiny_spec, tmp_path / "t.csv", subject="")
    with pytest.raises(ServoIOError, match=r"timecode_fps must be in \[1, 1000\]"):
        LiveLinkBackend(tiny_spec, tmp_path / "t.csv", timecode_fps=0.0)
    assert parse_host_port("127.0.0.1:11111") == ("127.0.0.1", 11111)
    assert parse_host_port("11111") == ("127.0.0.1", 11111)


def test_serial_open_on_missing_port_is_a_clear_error(tiny_spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    backend = SerialBackend(tiny_spec, str(tmp_path / "ttyNONE"), timeout_s=0.2)
    with pytest.raises(ServoIOError, match="cannot open serial port"):
        backend.open()
    assert not backend.status().connected


def test_serial_settings_and_pulses_that_are_not_finite_are_clear_errors(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    for name in ("watchdog_s", "ease_s", "timeout_s", "reconnect_interval_s"):
        for bad in (float("nan"), float("inf"), -1.0):
            with pytest.raises(ServoIOError, match=rf"^{name} must be a finite number"):
                SerialBackend(tiny_spec, "loop://", **{name: bad})
    backend = SerialBackend(tiny_spec, "loop://", timeout_s=0.2)
    channel = tiny_spec.actuators[0].channel.index
    with pytest.raises(ServoIOError, match=rf"channel {channel}: pulse nan us is not a finite"):
        backend.send_pulses({channel: float("nan")})  # type: ignore[dict-item]


def test_serial_over_a_silent_loopback_times_out(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    # pyserial's loop:// echoes our own frames back: no facekit device answers them
    backend = SerialBackend(tiny_spec, "loop://", timeout_s=0.2)
    with pytest.raises(ServoIOError, match="no answer to HELLO"):
        backend.open()


def test_sim_can_step_the_runtime_simulator(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    backend = create_backend("sim", tiny_spec, simulate=True)
    assert isinstance(backend, SimBackend)
    for k in range(3):
        backend.send(frame_at(tiny_spec, k, command=0.8))
    states = backend.simulated
    assert len(states) == 3
    # servo dynamics: the jaw servo has not yet reached 0.8 after one tick, then gets closer
    jaw = [float(state.servo_commands[2]) for state in states]
    assert 0.0 < jaw[0] <= jaw[1] <= jaw[2] <= 0.8 + 1e-12


def test_livelink_write_failure_is_reported_not_raised(tiny_spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    events: list[str] = []
    backend = LiveLinkBackend(tiny_spec, tmp_path / "t.csv", on_event=events.append)
    backend.open()

    class Full:
        def write(self, text: str) -> None:
            raise OSError(28, "No space left on device")

        def close(self) -> None:
            pass

    real = backend._file
    real.close()
    backend._file = Full()
    backend.send(frame_at(tiny_spec, 0))
    backend.send(frame_at(tiny_spec, 1))
    assert backend.status().frames_dropped == 2
    assert events == [f"livelink: cannot write {tmp_path / 't.csv'}: No space left on device"]
