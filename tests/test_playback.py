"""Real-time playback on a fake clock: timing, neutral on start/exit/Ctrl-C, e-stop, watchdog,
safety before IK, audio sync, and the real serial path losing its port mid-playback."""

from __future__ import annotations

import itertools
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, read_coefficients
from facekit.errors import RuntimeLayerError, SafetyError, SpeechError
from facekit.io.backends import ServoFrame, SimBackend
from facekit.runtime.playback import Player, SoundDeviceAudio
from facekit.spec.transmissions import Transmissions

JAW = BLENDSHAPE_NAMES.index("jawOpen")
SMILE = BLENDSHAPE_NAMES.index("mouthSmileLeft")


class FakeClock:
    """Wall clock whose sleep advances time instantly; optional per-call cost."""

    def __init__(self) -> None:
        self.now = 100.0
        self.sleeps: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        assert seconds >= 0
        self.sleeps.append(seconds)
        self.now += seconds


class TimedBackend(SimBackend):
    """Records the wall time of every frame; can run a hook on a given frame."""

    def __init__(self, spec, clock: FakeClock, hooks=None) -> None:  # type: ignore[no-untyped-def]
        super().__init__(spec)
        self.clock = clock
        self.wall: list[float] = []
        self.hooks = hooks or {}
        self.opened = self.closed = 0
        self.engaged: list[bool] = []
        self.sent: list[ServoFrame] = []

    def open(self) -> None:
        self.opened += 1

    def close(self) -> None:
        self.closed += 1

    def estop(self, engaged: bool) -> None:
        self.engaged.append(engaged)

    def send(self, frame: ServoFrame) -> None:
        super().send(frame)
        self.sent.append(frame)
        self.wall.append(self.clock())
        hook = self.hooks.get(len(self.wall))
        if hook is not None:
            hook()


def speech_like(frames: int = 50, rate: float = 25.0) -> CoefficientSequence:
    values = np.zeros((frames, 51))
    t = np.arange(frames) / rate
    values[:, JAW] = 0.5 + 0.4 * np.sin(2 * np.pi * 2 * t)
    values[:, SMILE] = 0.3
    return CoefficientSequence.from_rate(values, rate)


def make_player(spec, clock: FakeClock, backend, **options):  # type: ignore[no-untyped-def]
    return Player(spec, backend, clock=clock, sleep=clock.sleep, **options)


def assert_safe(spec, backend: SimBackend) -> None:  # type: ignore[no-untyped-def]
    commands = backend.commands
    limits = spec.command_limits
    assert np.all(commands >= limits[:, 0] - 1e-12) and np.all(commands <= limits[:, 1] + 1e-12)
    transmissions = Transmissions.from_spec(spec)
    for previous, current in itertools.pairwise(commands):
        low, high = transmissions.rate_bounds(previous)
        assert np.all(current >= low - 1e-9) and np.all(current <= high + 1e-9)


def test_plays_in_wall_clock_time_from_neutral_to_neutral(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    player = make_player(tiny_spec, clock, backend, settle_s=0.2)
    report = player.play(speech_like())
    assert report.frames == 50 and report.skipped == 0 and not report.interrupted
    assert backend.opened == 1 and backend.closed == 1
    commands = backend.commands
    settle = 5  # 0.2 s at 25 Hz
    np.testing.assert_array_equal(commands[:settle], 0.0)
    np.testing.assert_array_equal(commands[-1], 0.0)  # neutral on exit
    played = np.array(backend.wall[settle : settle + 50])
    np.testing.assert_allclose(np.diff(played), 0.04, atol=1e-9)
    assert report.duration_s == pytest.approx(49 * 0.04)
    assert np.abs(commands[settle : settle + 50]).max() > 0.1  # it really moved
    assert_safe(tiny_spec, backend)
    neutral = np.array([a.calibration.neutral_pulse_us for a in tiny_spec.actuators])
    np.testing.assert_allclose(backend.pulses[-1], np.rint(neutral))


def test_any_frame_rate_is_resampled_to_the_control_rate(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    report = make_player(tiny_spec, clock, backend, settle_s=0.0).play(speech_like(121, 60.0))
    assert report.frames == 51  # 2 s at 25 Hz, both ends included
    # one neutral frame (settle_s=0 still starts at neutral), then 25 Hz
    np.testing.assert_allclose(backend.times[1:4], [0.0, 0.04, 0.08])


def test_bad_coefficients_are_refused_before_anything_moves(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    values = speech_like().values.copy()
    values[30, JAW] = 1.5
    with pytest.raises(SafetyError, match="jawOpen"):
        make_player(tiny_spec, clock, backend).play(CoefficientSequence.from_rate(values, 25.0))
    assert backend.opened == 0 and backend.frames_sent == 0


def test_ctrl_c_eases_to_neutral_and_closes(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()

    def interrupt() -> None:
        raise KeyboardInterrupt

    backend = TimedBackend(tiny_spec, clock, hooks={25: interrupt})
    report = make_player(tiny_spec, clock, backend, settle_s=0.2).play(speech_like())
    assert report.interrupted and report.frames < 50
    assert backend.closed == 1
    np.testing.assert_array_equal(backend.commands[-1], 0.0)
    assert_safe(tiny_spec, backend)


def test_failure_mid_playback_still_ends_at_neutral(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()

    def fail() -> None:
        raise RuntimeLayerError("boom")

    backend = TimedBackend(tiny_spec, clock, hooks={12: fail})
    with pytest.raises(RuntimeLayerError, match="boom"):
        make_player(tiny_spec, clock, backend, settle_s=0.2).play(speech_like())
    assert backend.closed == 1
    np.testing.assert_array_equal(backend.commands[-1], 0.0)


def test_late_ticks_skip_frames_to_stay_in_sync(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()

    def stall() -> None:
        clock.now += 0.25  # a hiccup: frames 0.04 .. 0.20 s later are already due

    backend = TimedBackend(tiny_spec, clock, hooks={10: stall})
    player = make_player(tiny_spec, clock, backend, settle_s=0.0)
    report = player.play(speech_like())
    assert report.skipped == 5 and report.frames == 45
    assert report.late_ticks == 1 and report.max_lateness_s == pytest.approx(0.25 - 0.04)
    start = backend.wall[1]  # after the one neutral frame
    for wall, t in zip(backend.wall[1:46], backend.times[1:46], strict=True):
        assert wall >= start + t - 1e-9  # never ahead of its time
        assert wall - (start + t) < 0.04  # and, after the skip, never a tick behind


def test_stream_skips_ticks_after_a_stall_instead_of_bursting(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()

    def stall() -> None:
        clock.now += 0.25  # the source or the machine hangs: ticks 0.04 .. 0.20 s later are due

    backend = TimedBackend(tiny_spec, clock, hooks={10: stall})
    frames = iter(speech_like(60).values)
    events: list[str] = []
    player = make_player(tiny_spec, clock, backend, settle_s=0.0, on_event=events.append)
    report = player.play_stream(lambda: next(frames), max_ticks=40)
    assert report.skipped == 5 and report.frames == 35
    assert report.late_ticks == 1 and report.max_lateness_s == pytest.approx(0.25 - 0.04)
    assert "5 tick(s) skipped to stay in time" in events
    start = backend.wall[1]  # after the one neutral frame
    stream = slice(1, 1 + report.frames)
    for wall, t in zip(backend.wall[stream], backend.times[stream], strict=True):
        assert wall >= start + t - 1e-9  # never ahead of its time
        assert wall - (start + t) < 0.04  # and, after the skip, never a tick behind
    gaps = np.diff(backend.wall[stream])
    assert gaps.min() > 0.5 * 0.04  # no burst of back-to-back ticks after the stall
    assert backend.times[report.frames] == pytest.approx(39 * 0.04)  # max_ticks is stream time
    assert_safe(tiny_spec, backend)


def test_estop_holds_neutral_until_released(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    player_box: list[Player] = []
    backend = TimedBackend(
        tiny_spec,
        clock,
        hooks={10: lambda: player_box[0].estop(), 30: lambda: player_box[0].release()},
    )
    events: list[str] = []
    player = make_player(tiny_spec, clock, backend, settle_s=0.0, on_event=events.append)
    player_box.append(player)
    player.play(speech_like())
    commands = backend.commands
    assert np.abs(commands[5:10]).max() > 0.05
    np.testing.assert_array_equal(commands[10:30], 0.0)  # e-stop: neutral, whatever IK says
    assert np.abs(commands[31:50]).max() > 0.05  # released: motion resumes
    assert backend.engaged == [True, False]
    assert any("e-stop" in e for e in events)


def test_stream_watchdog_holds_then_eases_to_neutral(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    from facekit.runtime.safety import SafetyGuard

    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    guard = SafetyGuard(tiny_spec, watchdog_s=0.2, ease_s=0.4)
    frames = iter(speech_like(10).values)

    def next_frame():  # type: ignore[no-untyped-def]
        return next(frames, None)  # ten frames, then the source goes quiet

    player = make_player(tiny_spec, clock, backend, guard=guard, settle_s=0.0)
    report = player.play_stream(next_frame, max_ticks=40)
    assert report.frames == 40 and report.idle_ticks == 30
    commands = backend.commands
    last_played = commands[10]  # after one neutral frame
    assert np.abs(last_played).max() > 0.05
    np.testing.assert_allclose(commands[11:15], np.tile(last_played, (4, 1)))  # holds 0.2 s
    np.testing.assert_allclose(commands[31:41], 0.0, atol=1e-12)  # eased to neutral
    assert_safe(tiny_spec, backend)


def test_stream_ends_on_stop_iteration_or_stop(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    frames = iter(speech_like(7).values)

    def next_frame():  # type: ignore[no-untyped-def]
        return next(frames)

    report = make_player(tiny_spec, clock, backend, settle_s=0.0).play_stream(next_frame)
    assert report.frames == 7
    count = iter(range(100))
    report = make_player(tiny_spec, clock, backend, settle_s=0.0).play_stream(
        lambda: None, stop=lambda: next(count) >= 3
    )
    assert report.frames == 3 and report.idle_ticks == 3


def test_audio_starts_with_the_first_frame(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)

    class Audio:
        started = stopped = -1.0

        def start(self) -> None:
            Audio.started = clock()

        def stop(self) -> None:
            Audio.stopped = clock()

    make_player(tiny_spec, clock, backend, settle_s=0.2).play(speech_like(), audio=Audio())
    first_frame_wall = backend.wall[5]
    assert Audio.started == pytest.approx(first_frame_wall)
    assert Audio.stopped >= backend.wall[54]


def test_audio_latency_delays_the_frames(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)

    class SlowSpeaker:
        latency_s = 0.0
        started = -1.0

        def start(self) -> None:
            SlowSpeaker.started = clock()
            self.latency_s = 0.12

        def stop(self) -> None:
            pass

    make_player(tiny_spec, clock, backend, settle_s=0.2).play(speech_like(), audio=SlowSpeaker())
    assert backend.wall[5] == pytest.approx(SlowSpeaker.started + 0.12)
    np.testing.assert_allclose(np.diff(backend.wall[5:55]), 0.04, atol=1e-9)


def test_settle_validation(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(RuntimeLayerError, match="settle_s"):
        Player(tiny_spec, SimBackend(tiny_spec), settle_s=-1.0)


def test_missing_sound_library_is_a_clear_error(tmp_path: Path) -> None:
    try:
        import sounddevice  # noqa: F401
    except (ImportError, OSError):
        with pytest.raises(SpeechError, match="--no-audio"):
            SoundDeviceAudio(tmp_path / "x.wav")
    else:
        with pytest.raises(SpeechError, match="cannot read audio"):
            SoundDeviceAudio(tmp_path / "missing.wav")


def test_plays_shared_clip_with_clipping(tiny_spec, speech_dir: Path) -> None:  # type: ignore[no-untyped-def]
    from facekit.runtime.safety import SafetyGuard

    sequence = read_coefficients(speech_dir / "song_1.openroboexp.txt")
    assert sequence.values.max() > 1.0  # the paper model overshoots [0, 1] ...
    clock = FakeClock()
    backend = TimedBackend(tiny_spec, clock)
    events: list[str] = []
    player = make_player(tiny_spec, clock, backend, settle_s=0.0, on_event=events.append)
    report = player.play(sequence)  # ... inside the filter band: clipped, said once
    assert report.frames == sequence.num_frames and report.clipped > 0
    assert sum("clipped" in e for e in events) == 1
    assert_safe(tiny_spec, backend)
    scaled = CoefficientSequence(sequence.time, sequence.values * 100.0, sequence.rate_hz)
    with pytest.raises(SafetyError, match="outside"):  # another scale: refused ...
        make_player(tiny_spec, clock, backend).play(scaled)
    guard = SafetyGuard(tiny_spec, clip=True)  # ... unless clip
    report = make_player(tiny_spec, clock, backend, guard=guard, settle_s=0.0).play(scaled)
    assert report.frames == sequence.num_frames
    assert_safe(tiny_spec, backend)


def test_stream_follows_the_file_value_rule(tiny_spec) -> None:  # type: ignore[no-untyped-def]
    """A streamed overshoot inside the band is clipped (one summary at the end), as a file's
    is; beyond the band or NaN it is refused (after neutral), unless clip (NaN: always)."""
    from facekit.coefficients import check_values
    from facekit.runtime.safety import SafetyGuard

    values = speech_like(20).values.copy()
    values[5, JAW], values[9, SMILE], values[12, JAW] = 1.2, -0.05, 1.34  # filter overshoot
    clock = FakeClock()
    events: list[str] = []
    streamed = TimedBackend(tiny_spec, clock)
    frames = iter(values)
    report = make_player(
        tiny_spec, clock, streamed, settle_s=0.0, on_event=events.append
    ).play_stream(lambda: next(frames))
    assert report.frames == 20 and report.clipped == 3
    assert [e for e in events if "clipped" in e] == [
        "stream: clipped 3 value(s) outside [0, 1]; the worst, jawOpen = 1.34 at frame 12"
    ]
    assert_safe(tiny_spec, streamed)
    played = TimedBackend(tiny_spec, clock)  # the file path plays the same commands
    player = make_player(tiny_spec, clock, played, settle_s=0.0)
    player.play(CoefficientSequence.from_rate(values, 25.0))
    np.testing.assert_array_equal(streamed.commands[:21], played.commands[:21])
    # frame 12 (after one settle tick) went out clipped by the one rule
    np.testing.assert_array_equal(check_values(values).values[12], streamed.sent[13].coefficients)

    for bad, pattern in ((1.5, r"jawOpen = 1.5 at frame 4 .*outside \[-0.1, 1.4\]"),
                         (np.nan, r"jawOpen = nan at frame 4 .*not finite")):  # fmt: skip
        wild = values.copy()
        wild[4, JAW] = bad
        backend = TimedBackend(tiny_spec, clock)
        source = iter(wild)
        with pytest.raises(SafetyError, match=pattern):
            make_player(tiny_spec, clock, backend, settle_s=0.0).play_stream(source.__next__)
        np.testing.assert_array_equal(backend.commands[-1], 0.0)  # back at neutral
        assert_safe(tiny_spec, backend)
    wild[4, JAW] = 1.5
    frames = iter(wild)
    backend = TimedBackend(tiny_spec, clock)
    guard = SafetyGuard(tiny_spec, clip=True)
    report = make_player(tiny_spec, clock, backend, guard=guard, settle_s=0.0).play_stream(
        lambda: next(frames)
    )
    assert report.frames == 20 and report.clipped == 4
    assert_safe(tiny_spec, backend)
    wild[4, JAW] = np.nan
    frames = iter(wild)
    with pytest.raises(SafetyError, match="not finite"):  # NaN: refused even with clip
        make_player(tiny_spec, clock, backend, guard=guard, settle_s=0.0).play_stream(
            lambda: next(frames)
        )


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")
def test_serial_port_lost_mid_playback_playback_continues(
    tiny_spec, tmp_path: Path, fake_device
) -> None:  # type: ignore[no-untyped-def]
    from facekit.io.backends import SerialBackend
    from facekit.io.protocol import channel_limits

    device = fake_device(tmp_path)
    device.start()
    events: list[str] = []
    backend = SerialBackend(
        tiny_spec, device.port, on_event=events.append, reconnect_interval_s=0.05
    )
    # unplug at 0.3 s of playback, plug back in at 0.6 s (real time, on another thread)
    import threading

    def unplug_and_replug() -> None:
        time.sleep(0.3)
        device.vanish()
        time.sleep(0.3)
        device.start()

    sequence = speech_like(30)
    helper = threading.Thread(target=unplug_and_replug)
    player = Player(tiny_spec, backend, settle_s=0.0, on_event=events.append)
    helper.start()
    report = player.play(sequence)
    helper.join()
    device.vanish()
    # real time on a shared machine: a late tick may skip frames, never lose or rush them
    assert report.frames + report.skipped == 30 and not report.interrupted
    assert report.backend.reconnects == 1
    assert report.backend.frames_dropped > 0
    assert any("lost" in e for e in events) and any("reconnected" in e for e in events)
    log = device.log()
    for channel, record in channel_limits(tiny_spec).items():
        sent = log.received[:, channel]
        sent = sent[sent > 0]
        assert np.all((sent >= record.min_us) & (sent <= record.max_us))
    # the playback ended at neutral on the device too
    for channel, record in channel_limits(tiny_spec).items():
        assert log.received[-1, channel] == record.neutral_us
