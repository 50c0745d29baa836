"""The real serial path, through pyserial, to a pty running the firmware's C core.

Covers a device that vanishes mid-run (reported, reconnected, playback goes on), one that
answers garbage, one that never answers, the e-stop across a reconnection and the device's
watchdog; and checks from the device's own log that nothing beyond the limits was ever sent.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from facekit.errors import InvalidChoiceError, ServoIOError
from facekit.io.backends import SerialBackend, ServoFrame
from facekit.io.fake_device import FakeDevice, read_device_log
from facekit.io.protocol import StatusFlag, channel_limits

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")


def wave(spec, k: int, overshoot: float = 0.0) -> ServoFrame:  # type: ignore[no-untyped-def]
    """A frame moving every actuator; ``overshoot`` pushes pulses beyond the limits."""
    commands = np.array([a.upper * np.sin(k / 4) ** 2 for a in spec.actuators])
    pulses = np.array([float(a.pulse_us(c)) for a, c in zip(spec.actuators, commands, strict=True)])
    return ServoFrame(k / 25, commands, pulses + overshoot)


def channels_of(spec) -> list[int]:  # type: ignore[no-untyped-def]
    return [a.channel.index for a in spec.actuators]


def assert_within_limits(spec, device: FakeDevice) -> None:  # type: ignore[no-untyped-def]
    limits = channel_limits(spec)
    log = device.log()
    assert len(log.received) > 0 and len(log.outputs) > 0
    for channel, record in limits.items():
        received = log.received[:, channel]
        received = received[received > 0]
        assert np.all((received >= record.min_us) & (received <= record.max_us)), channel
        emitted = log.outputs[:, channel]
        emitted = emitted[emitted > 0]
        assert np.all((emitted >= record.min_us) & (emitted <= record.max_us)), channel
    unused = [c for c in range(64) if c not in limits]
    assert np.all(log.outputs[:, unused] == 0)


def test_plays_through_the_pty_and_the_device_clamps_nothing(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    with fake_device(tmp_path) as device:
        backend = SerialBackend(tiny_spec, device.port)
        backend.open()
        assert backend.firmware == (1, 0)
        for k in range(20):
            # beyond the limits on purpose: the host clamps before anything is sent
            backend.send(wave(tiny_spec, k, overshoot=400.0 if k % 3 == 0 else 0.0))
            time.sleep(0.005)
        time.sleep(0.05)
        status = backend.status()
        backend.close()
    assert status.frames_sent == 20 and status.frames_dropped == 0
    assert status.clamped > 0  # the host did clamp ...
    assert status.device is not None
    assert status.device.clamped == 0  # ... so the device never had to
    assert status.device.flags & StatusFlag.LIMITS
    assert_within_limits(tiny_spec, device)


def test_device_vanishes_mid_run_and_comes_back(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    events: list[str] = []
    device = fake_device(tmp_path)
    device.start()
    backend = SerialBackend(
        tiny_spec, device.port, on_event=events.append, reconnect_interval_s=0.05
    )
    backend.open()
    for k in range(60):
        if k == 15:
            device.vanish()  # unplugged
        if k == 30:
            device.start()  # plugged in again, same port name
        backend.send(wave(tiny_spec, k))
        time.sleep(0.01)
    status = backend.status()
    backend.close()
    device.vanish()
    assert any("lost" in e for e in events)
    assert any("reconnected" in e for e in events)
    assert status.connected and status.reconnects == 1
    assert 15 <= status.frames_dropped < 30
    assert status.frames_sent + status.frames_dropped == 60
    assert status.frames_sent > 30  # playback went on after the reconnection
    assert_within_limits(tiny_spec, device)


def test_device_replaced_by_garbage_is_reported_not_fatal(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    events: list[str] = []
    good = fake_device(tmp_path / "good")
    good.start()
    backend = SerialBackend(
        tiny_spec, good.port, on_event=events.append, reconnect_interval_s=0.05, timeout_s=0.1
    )
    backend.open()
    backend.send(wave(tiny_spec, 0))
    good.vanish()
    bad = fake_device(tmp_path / "bad", behaviour="garbage")
    bad.port = good.port  # the garbage device appears where the robot was
    bad.start()
    for k in range(1, 12):
        backend.send(wave(tiny_spec, k))
        time.sleep(0.01)
    time.sleep(0.3)  # the background attempt ends within its 0.1 s handshake timeout
    status = backend.status()
    backend.close()
    bad.vanish()
    assert not status.connected
    assert status.frames_dropped == 11
    failures = [e for e in events if "reconnect failed" in e]
    assert len(failures) == 1  # once per outage, not once per attempt
    assert "not facekit frames" in failures[0]


def test_garbage_and_silent_devices_fail_to_open_with_reasons(
    tiny_spec, tmp_path: Path, fake_device
) -> None:  # type: ignore[no-untyped-def]
    garbage = fake_device(tmp_path / "g", behaviour="garbage")
    with garbage, pytest.raises(ServoIOError, match="not facekit frames"):
        SerialBackend(tiny_spec, garbage.port, timeout_s=0.2).open()
    silent = fake_device(tmp_path / "s", behaviour="silent")
    with silent, pytest.raises(ServoIOError, match="is the facekit firmware flashed"):
        SerialBackend(tiny_spec, silent.port, timeout_s=0.2).open()
    with pytest.raises(InvalidChoiceError, match="firmware, garbage, silent"):
        FakeDevice(tmp_path, behaviour="flaky")


def test_estop_is_latched_across_a_reconnection(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    device = fake_device(tmp_path)
    device.start()
    backend = SerialBackend(tiny_spec, device.port, reconnect_interval_s=0.01)
    backend.open()
    backend.send(wave(tiny_spec, 3))
    backend.estop(True)
    assert backend.poll_status().estopped
    device.vanish()
    device.start()  # the board was reset: it forgot the e-stop
    for k in range(30):
        backend.send(wave(tiny_spec, k))
        time.sleep(0.01)
    status = backend.status()
    assert status.reconnects == 1
    assert backend.poll_status().estopped
    backend.estop(False)
    assert not backend.poll_status().estopped
    backend.close()
    device.vanish()


def test_an_estop_released_while_the_handshake_ran_is_released_on_the_device(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    # A background reconnect handshakes with the e-stop latched; the operator releases it
    # before the main thread takes the connection over: the device must not stay latched.
    device = fake_device(tmp_path)
    device.start()
    backend = SerialBackend(tiny_spec, device.port)
    backend.estop(True)
    link = backend._connect()  # what the reconnect worker runs: it latches the device
    backend.estop(False)  # not connected: only remembered
    backend._adopt(link)
    assert not backend.poll_status().estopped
    backend.close()
    device.vanish()


def test_device_watchdog_eases_to_neutral_when_the_host_goes_quiet(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    device = fake_device(tmp_path)
    device.start()
    backend = SerialBackend(tiny_spec, device.port, watchdog_s=0.05, ease_s=0.1)
    backend.open()
    for k in range(1, 6):
        backend.send(wave(tiny_spec, k))
        time.sleep(0.01)
    time.sleep(0.4)  # the host stops: no frames, no heartbeat
    assert backend.poll_status().watchdog_tripped
    backend.close()
    device.vanish()
    log = read_device_log(device.log_path)
    limits = channel_limits(tiny_spec)
    final = log.outputs[-1]
    for channel, record in limits.items():
        assert final[channel] == record.neutral_us
    assert StatusFlag.WATCHDOG in [StatusFlag(f) & StatusFlag.WATCHDOG for f in log.flags]


def test_more_than_two_boards(tiny_spec, tmp_path: Path, fake_device) -> None:  # type: ignore[no-untyped-def]
    import dataclasses

    from facekit.spec.servo import ServoChannel

    neck = dataclasses.replace(tiny_spec.actuators[3], channel=ServoChannel(3, 2))  # channel 50
    spec = dataclasses.replace(tiny_spec, actuators=(*tiny_spec.actuators[:3], neck))
    two_boards = fake_device(tmp_path / "two")
    with (
        two_boards,
        pytest.raises(ServoIOError, match="drives 32 channels; the spec uses channel 50"),
    ):
        SerialBackend(spec, two_boards.port).open()
    with fake_device(tmp_path / "four", channels=64) as device:
        backend = SerialBackend(spec, device.port)
        backend.open()
        for k in range(5):
            backend.send(wave(spec, k))
        backend.close()
    received = device.log().received
    assert np.all(received[:, 50] >= channel_limits(spec)[50].min_us)


def test_board_that_crashes_behind_an_open_port_is_detected(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    events: list[str] = []
    device = fake_device(tmp_path)
    device.start()
    backend = SerialBackend(
        tiny_spec, device.port, on_event=events.append, timeout_s=0.15, reconnect_interval_s=0.3
    )
    backend.open()
    longest = 0.0
    for k in range(75):
        if k == 5:
            device.become("garbage")  # the port stays open, the firmware is gone
        if k == 45:
            device.become("firmware")  # the board reboots
        start = time.monotonic()
        backend.send(wave(tiny_spec, k))
        longest = max(longest, time.monotonic() - start)
        time.sleep(0.02)
    status = backend.status()
    backend.close()
    device.vanish()
    assert any("no valid answer" in e for e in events)
    assert any("not facekit frames" in e for e in events)  # the reconnection saw the garbage
    # the attempts (0.15 s handshakes) ran in the background: no send waited for one
    assert longest < 0.15
    assert status.connected and status.reconnects == 1
    assert status.frames_dropped > 0
    assert_within_limits(tiny_spec, device)


def test_open_waits_for_a_board_that_is_still_booting(  # type: ignore[no-untyped-def]
    tiny_spec, tmp_path: Path, fake_device
) -> None:
    import threading

    device = fake_device(tmp_path, behaviour="silent")
    device.start()  # the port is there, the firmware is not answering yet
    boot = threading.Timer(0.3, device.become, args=("firmware",))
    boot.start()
    backend = SerialBackend(tiny_spec, device.port, timeout_s=2.0)
    start = time.monotonic()
    backend.open()  # HELLO is repeated until the booted firmware answers
    waited = time.monotonic() - start
    boot.join()
    backend.close()
    device.vanish()
    assert 0.25 < waited < 1.5
    assert backend.firmware == (1, 0)
