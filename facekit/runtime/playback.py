"""Real-time playback: coefficients -> safety -> IK -> safety -> pulses -> servo backend.

One control tick every ``1 / spec.control_rate_hz`` seconds of wall-clock time:

1. :meth:`SafetyGuard.check` applies the one coefficient value rule
   (:func:`facekit.coefficients.check_values`; for a file: every frame, before anything
   moves; for a stream: each frame as it comes, with one summary of what was clipped at the
   end, :class:`facekit.coefficients.ClipTally`);
2. :meth:`IKSolver.solve` turns them into actuator commands;
3. :meth:`SafetyGuard.filter` clamps and slew-limits them (:meth:`SafetyGuard.idle` when a
   stream has no new frame: the watchdog holds, then eases to neutral);
4. the spec's :class:`~facekit.spec.pulses.PulseMap` turns commands into pulses, and the
   backend sends them.

The robot is brought to neutral before the first frame and eased back to neutral after the
last one, also when playback is interrupted (Ctrl-C) or fails. An e-stop (:meth:`Player.estop`)
holds neutral until :meth:`Player.release`. A late tick is never "caught up" by rushing: frames
whose time has passed are skipped, so the face stays in sync with the audio.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple, Protocol

import numpy as np
from numpy.typing import NDArray

from ..coefficients import ClipTally, CoefficientSequence, to_rate
from ..errors import RuntimeLayerError, SpeechError
from ..spec.model import RobotSpec
from ..spec.pulses import PulseMap
from ..tolerances import BOUND_SLACK, WHOLE_NUMBER_SLACK
from .ik import IKSolver, build_ik
from .safety import SafetyGuard
from .servo_io import BackendStatus, ServoBackend, ServoFrame

FloatArray = NDArray[np.float64]

#: Time at neutral before the first frame, so servos reach it at their own speed [s].
SETTLE_S = 0.4


class PlaybackReport(NamedTuple):
    """What a playback did.

    Attributes:
        frames: coefficient frames sent (file) or ticks run (stream).
        skipped: frames (file) or ticks (stream) skipped because their time had passed (the
            loop was late).
        late_ticks: ticks that started more than half a tick late.
        max_lateness_s: worst start delay of a tick [s].
        idle_ticks: stream ticks without a new frame (watchdog ticks).
        duration_s: wall-clock time from the first frame to the last [s].
        interrupted: True if Ctrl-C (KeyboardInterrupt) ended the playback.
        backend: the backend's status at the end.
        at_neutral: every frame of the final ease to neutral reached a backend that is still
            connected (False when the port was lost then: only the board's own watchdog can
            bring the servos to neutral).
        clipped: coefficient values outside [0, 1] the value rule clipped (filter overshoot;
            told once through ``on_event``).
    """

    frames: int
    skipped: int
    late_ticks: int
    max_lateness_s: float
    idle_ticks: int
    duration_s: float
    interrupted: bool
    backend: BackendStatus
    at_neutral: bool = True
    clipped: int = 0


class AudioOutput(Protocol):
    """Something that plays a clip: started at the first frame, stopped at the end.

    After :meth:`start`, an attribute ``latency_s`` (if present) says how long its sound
    takes to come out; the robot's frames are delayed by as much, so lips and voice agree.
    """

    def start(self) -> None: ...

    def stop(self) -> None: ...


class SoundDeviceAudio:
    """Plays an audio file through :mod:`sounddevice` (optional dependency, PortAudio).

    Raises:
        SpeechError: sounddevice or PortAudio is missing, or the file cannot be read.
    """

    def __init__(self, path: str | Path) -> None:
        try:
            import sounddevice
        except (ImportError, OSError) as error:
            raise SpeechError(
                f"audio playback needs the sounddevice package and the PortAudio library "
                f"(pip install 'facekit[audio]'; {error}); use --no-audio to play without sound"
            ) from None
        import soundfile

        try:
            samples, rate = soundfile.read(str(path), dtype="float32", always_2d=True)
        except (RuntimeError, OSError) as error:  # soundfile raises LibsndfileError(RuntimeError)
            raise SpeechError(f"{path}: cannot read audio ({error})") from None
        self._sounddevice = sounddevice
        self.samples = samples
        self.rate_hz = int(rate)
        self.latency_s = 0.0

    def start(self) -> None:
        self._sounddevice.play(self.samples, self.rate_hz)
        # the output stream's own estimate of the time from a buffer to the speaker
        self.latency_s = float(self._sounddevice.get_stream().latency)

    def stop(self) -> None:
        self._sounddevice.stop()


class Player:
    """Plays coefficients on a robot through a backend, in real time.

    Args:
        spec: the robot.
        backend: where the pulses go (opened and closed by each playback).
        ik: the IK (default :func:`build_ik` of the spec).
        guard: the safety guard (default ``SafetyGuard(spec)``).
        settle_s: time at neutral before the first frame [s].
        clock: monotonic wall clock [s].
        sleep: sleeps for a number of seconds (tests pass a fake clock's).
        on_event: called with one-line messages (late ticks, backend problems).
    """

    def __init__(
        self,
        spec: RobotSpec,
        backend: ServoBackend,
        *,
        ik: IKSolver | None = None,
        guard: SafetyGuard | None = None,
        settle_s: float = SETTLE_S,
        clock: Callable[[], float] = time.perf_counter,
        sleep: Callable[[float], None] = time.sleep,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        if not (math.isfinite(settle_s) and 0.0 <= settle_s <= 10.0):
            raise RuntimeLayerError(f"settle_s must be in [0, 10] s, got {settle_s!r}")
        self.spec = spec
        self.backend = backend
        self.ik = ik if ik is not None else build_ik(spec)
        self.guard = guard if guard is not None else SafetyGuard(spec)
        self.tick_s = 1.0 / spec.control_rate_hz
        self.settle_s = float(settle_s)
        self.clock = clock
        self.sleep = sleep
        self.on_event = on_event
        self.pulse_map = PulseMap.from_spec(spec)
        self._estop_request: bool | None = None
        self._lock = threading.Lock()
        self._at_neutral = True

    # ------------------------------------------------------------------ e-stop

    def estop(self) -> None:
        """Request an e-stop (thread-safe): neutral from the next tick until :meth:`release`."""
        with self._lock:
            self._estop_request = True

    def release(self) -> None:
        """Request leaving the e-stop (thread-safe)."""
        with self._lock:
            self._estop_request = False

    def _apply_estop_request(self) -> None:
        with self._lock:
            request, self._estop_request = self._estop_request, None
        if request is True and not self.guard.estopped:
            self.guard.estop()
            self.backend.estop(True)
            self._event("e-stop: holding neutral until released")
        elif request is False and self.guard.estopped:
            self.guard.release()
            self.backend.estop(False)
            self._event("e-stop released")

    # ------------------------------------------------------------------ ticks

    def _event(self, message: str) -> None:
        if self.on_event is not None:
            self.on_event(message)

    def _send(
        self,
        play_s: float,
        commands: FloatArray,
        coefficients: FloatArray | None = None,
        head_pose: FloatArray | None = None,
    ) -> None:
        frame = ServoFrame(
            play_s, commands, self.pulse_map.pulses(commands), coefficients, head_pose
        )
        self.backend.send(frame)

    def _wait_until(self, target: float) -> float:
        now = self.clock()
        if now < target:
            self.sleep(target - now)
            now = self.clock()
        return now

    def _to_neutral(self, start: float, play_s: float) -> None:
        """Ease to neutral through the guard (slew-limited), then send exact neutral."""
        neutral = self.guard.neutral()
        ticks = math.ceil((self.guard.ease_s + 1.0) / self.tick_s)
        target = self.clock()
        for k in range(ticks):
            now = self._wait_until(target + k * self.tick_s)
            commands = self.guard.filter(neutral, now)
            self._send(play_s + (now - start), commands)
            if np.allclose(commands, neutral, atol=BOUND_SLACK):
                return
        self._send(play_s, neutral)

    def _settle(self) -> float:
        """Neutral for ``settle_s``; returns the clock at the end."""
        neutral = self.guard.neutral()
        start = self.clock()
        ticks = max(1, round(self.settle_s / self.tick_s))
        for k in range(ticks):
            now = self._wait_until(start + k * self.tick_s)
            self._send(-self.settle_s + k * self.tick_s, self.guard.filter(neutral, now))
        return self._wait_until(start + ticks * self.tick_s)

    # ------------------------------------------------------------------ playback

    def play(
        self, sequence: CoefficientSequence, *, audio: AudioOutput | None = None
    ) -> PlaybackReport:
        """Play a whole sequence (any frame rate; brought to the control rate by
        :func:`facekit.coefficients.to_rate`, the rule every consumer follows).

        The audio, if given, starts with playback time 0 of the sequence (its first frame is
        shown at ``sequence.time[0]`` seconds after the audio starts).

        Raises:
            SafetyError: a coefficient is refused by the value rule (:meth:`SafetyGuard.check`;
                checked before anything moves).
        """
        frames = to_rate(sequence, self.spec.control_rate_hz)  # the one resampling rule
        check = self.guard.check(frames.values, source="playback")  # the one value rule
        values = check.values
        summary = check.summary("playback")
        if summary is not None:
            self._event(summary)
        head = frames.head_pose
        times = frames.time
        self.ik.reset()
        counters = {"frames": 0, "skipped": 0, "late": 0}
        worst = 0.0
        interrupted = False
        self.backend.open()
        start = end = self.clock()
        try:
            start = self._settle()
            if audio is not None:
                audio.start()
                latency = float(getattr(audio, "latency_s", 0.0))
                if math.isfinite(latency) and 0.0 < latency < 1.0:
                    start += latency
            k = 0
            while k < len(values):
                self._apply_estop_request()
                target = start + float(times[k])
                now = self._wait_until(target)
                lateness = now - target
                worst = max(worst, lateness)
                if lateness > 0.5 * self.tick_s:
                    counters["late"] += 1
                due = math.floor((now - start - float(times[0])) / self.tick_s + WHOLE_NUMBER_SLACK)
                if due > k:  # frames whose time has passed are skipped, not rushed
                    counters["skipped"] += min(due, len(values) - 1) - k
                    k = min(due, len(values) - 1)
                pose = None if head is None else head[k]
                commands = self.guard.filter(self.ik.solve(values[k], pose), now)
                if self.guard.estopped:  # what is shown (a twin, a log) is what the robot does
                    self._send(float(times[k]), commands)
                else:
                    self._send(float(times[k]), commands, values[k], pose)
                counters["frames"] += 1
                k += 1
            end = self.clock()
        except KeyboardInterrupt:
            interrupted = True
            end = self.clock()
            self._event("interrupted: easing to neutral")
        finally:
            if audio is not None:
                audio.stop()
            self._finish(start, float(times[-1]))
        if counters["skipped"]:
            self._event(f"{counters['skipped']} frame(s) skipped to stay in time")
        return PlaybackReport(
            counters["frames"], counters["skipped"], counters["late"], worst, 0,
            end - start, interrupted, self.backend.status(), self._at_neutral, check.clipped,
        )  # fmt: skip

    def play_stream(
        self,
        next_frame: Callable[[], FloatArray | tuple[FloatArray, FloatArray] | None],
        *,
        stop: Callable[[], bool] | None = None,
        max_ticks: int | None = None,
        source: str = "stream",
    ) -> PlaybackReport:
        """Play frames as they come (speech in real time, a network source).

        Args:
            next_frame: called once per tick without blocking; returns the newest (51,)
                coefficients (or a tuple of them and a (3,) head yaw, pitch, roll [rad] for
                the neck)
                coefficients, or None if no new frame has come (the watchdog then holds the
                last pose and, after ``guard.watchdog_s``, eases to neutral). Raising
                StopIteration ends the stream.
            stop: called once per tick; True ends the stream.
            max_ticks: end after this many ticks.
            source: what the frames come from, for the value rule's messages.

        Ticks keep to the wall clock as in :meth:`play`: after a stall (a slow source, a
        busy machine) the ticks whose time has passed are skipped, not rushed out back to
        back (:attr:`PlaybackReport.skipped`; ``next_frame`` gives the newest frame, so no
        frame is lost by it), and ``max_ticks`` counts ticks of stream time.

        Frames follow the same value rule as files (:meth:`SafetyGuard.check`): overshoot
        within the band is clipped and summarised once when the stream ends (``on_event``,
        :attr:`PlaybackReport.clipped`); a NaN, or a value beyond the band without the guard's
        ``clip``, ends the stream.

        Raises:
            SafetyError: a frame refused by the value rule (after easing back to neutral).
        """
        self.ik.reset()
        tally = ClipTally()
        ticks = sent = skipped = idle = late = 0
        worst = 0.0
        interrupted = False
        self.backend.open()
        start = end = self.clock()
        try:
            start = self._settle()
            while (max_ticks is None or ticks < max_ticks) and not (stop is not None and stop()):
                self._apply_estop_request()
                target = start + ticks * self.tick_s
                now = self._wait_until(target)
                worst = max(worst, now - target)
                late += int(now - target > 0.5 * self.tick_s)
                due = math.floor((now - start) / self.tick_s + WHOLE_NUMBER_SLACK)
                if max_ticks is not None:
                    due = min(due, max_ticks - 1)
                if due > ticks:  # ticks whose time has passed are skipped, not rushed
                    skipped += due - ticks
                    ticks = due
                try:
                    incoming = next_frame()
                except StopIteration:
                    break
                if incoming is None:
                    commands = self.guard.idle(now)
                    self._send(ticks * self.tick_s, commands)
                    idle += 1
                else:
                    head = None
                    if isinstance(incoming, tuple):
                        incoming, head = incoming
                    check = self.guard.check(incoming, source=source, first_frame=ticks)
                    tally.add(check)
                    values = check.values
                    commands = self.guard.filter(self.ik.solve(values, head), now)
                    if self.guard.estopped:  # what is shown is what the robot does
                        self._send(ticks * self.tick_s, commands)
                    else:
                        self._send(ticks * self.tick_s, commands, values, head)
                ticks += 1
                sent += 1
            end = self.clock()
        except KeyboardInterrupt:
            interrupted = True
            end = self.clock()
            self._event("interrupted: easing to neutral")
        finally:
            self._finish(start, ticks * self.tick_s)
            summary = tally.summary(source)
            if summary is not None:
                self._event(summary)
        if skipped:
            self._event(f"{skipped} tick(s) skipped to stay in time")
        return PlaybackReport(
            sent, skipped, late, worst, idle, end - start, interrupted, self.backend.status(),
            self._at_neutral, tally.clipped,
        )  # fmt: skip

    def _finish(self, start: float, play_s: float) -> None:
        """Neutral on every exit; a second Ctrl-C skips the ease but still sends neutral.

        Records in ``_at_neutral`` whether the ease to neutral reached a connected backend.
        """
        self._at_neutral = False
        try:
            before = self.backend.status().frames_dropped
            try:
                self._to_neutral(start, play_s)
            except KeyboardInterrupt:
                self._send(play_s, self.guard.neutral())
            after = self.backend.status()
            # conservative: every frame of the ease arrived, and the port is still there
            self._at_neutral = after.connected and after.frames_dropped == before
        finally:
            self.backend.close()
