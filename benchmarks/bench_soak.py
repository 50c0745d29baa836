"""Soak: minutes of speech streamed to the fake board while faults are injected.

The real serial path (pyserial to a pty running the firmware's C core, ``io/fake_device.py``)
is driven by :meth:`Player.play_stream` at the spec's control rate with speech coefficients
(the reference clips' paper-model output when ``../shared/data`` is there, else the embedded
default model on the packaged example sentence), looped. Every ``--fault-every`` seconds on
average (seeded) one fault is injected:

* ``unplug``: the board vanishes for 0.5-2 s and comes back under the same port name;
* ``garbage``: 64-512 random bytes are written into the board's input between host frames;
* ``crash``: the board answers garbage for 0.5-1.5 s behind the open port, then reboots
  (forgetting its limits);
* ``stall-host``: the control loop blocks for 0.1-0.4 s (a busy host);
* ``stall-board``: the board process is stopped (SIGSTOP) for 0.3-1 s, then continued;
* ``nan``: a burst of 3-10 NaN frames from the source (refused by the guard; the stream is
  restarted, as a supervisor would);
* ``sigterm``: SIGTERM to this process (handled like Ctrl-C by
  :class:`facekit.runtime.signals.StopSignals`: the player eases to neutral; restarted).

Printed at the end: pulses out of limits (host frames, board input, board outputs: must be 0),
rate violations (host frames tick to tick, board outputs on the board's clock: must be 0),
reconnects, frames late, the faults injected, and memory (RSS after warm-up, at the end, peak
and the growth per 10 minutes: flat means the growth is small and not proportional to time).

    python benchmarks/bench_soak.py --minutes 30
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import random
import signal
import sys
import tempfile
import threading
import time
from collections import Counter, deque
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reference import SHARED_DATA, add_data_argument

from facekit.coefficients import read_coefficients, to_rate
from facekit.errors import SafetyError
from facekit.io.fake_device import FakeDevice, build_fake_device
from facekit.io.protocol import MAX_CHANNELS, channel_limits
from facekit.runtime.playback import Player
from facekit.runtime.signals import StopSignals
from facekit.spec import RobotSpec, load_spec
from facekit.spec.pulses import PulseMap

DEFAULT_SPEC = Path(__file__).resolve().parents[1] / "designs" / "default"
#: Frames over which the host's wall-clock rate is checked.
WINDOW_TICKS = 10
FAULTS = ("unplug", "garbage", "crash", "stall-host", "stall-board", "nan", "sigterm")


def speech_frames(data: Path, rate_hz: float) -> tuple[np.ndarray, str]:
    """(T, 51) looped speech coefficients at the control rate, and where they came from."""
    clips = sorted((data / "speech").glob("*.openroboexp.txt")) if data.is_dir() else []
    if clips:
        parts = []
        for clip in clips:
            sequence = read_coefficients(clip)
            clipped = np.clip(sequence.values, 0.0, 1.0)  # the paper model's filter overshoot
            parts.append(to_rate(dataclasses.replace(sequence, values=clipped), rate_hz).values)
        return np.concatenate(parts), f"{len(clips)} reference clips (paper model)"
    from facekit.cli.demo import EXAMPLE_AUDIO
    from facekit.speech.inference import animate_file

    sequence = animate_file(EXAMPLE_AUDIO)
    return to_rate(sequence, rate_hz).values, f"the default model on {EXAMPLE_AUDIO.name}"


def rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


class Checks:
    """Limits and rates of what the host sent and what the board received and emitted."""

    def __init__(self, spec: RobotSpec) -> None:
        self.pulses = PulseMap.from_spec(spec)
        self.wire = self.pulses.wire_limits
        travel = spec.servo_model.degrees_per_second / spec.control_rate_hz
        # one tick of servo travel in pulses, plus a microsecond of rounding each side
        self.step_us = travel * np.abs(self.pulses.gain_us_per_deg) + 2.0
        self.channels = np.array([a.channel.index for a in spec.actuators])
        self.limits = channel_limits(spec)
        self.low = np.zeros(MAX_CHANNELS, dtype=np.int64)
        self.high = np.zeros(MAX_CHANNELS, dtype=np.int64)
        self.slew = np.zeros(MAX_CHANNELS)
        for channel, record in self.limits.items():
            self.low[channel], self.high[channel] = record.min_us, record.max_us
            self.slew[channel] = record.slew_us_per_s
        self.used = np.array(sorted(self.limits))
        self.host_frames = 0
        self.host_out_of_limits = 0
        self.host_rate = 0
        self.board_received = 0
        self.board_out_of_limits = 0
        self.board_outputs = 0
        self.board_output_out_of_limits = 0
        self.board_rate = 0
        self.worst_host_step = 0.0
        self.host_wall_rate = 0
        self.slew_us = self.step_us * spec.control_rate_hz  # [us/s], with the rounding slack
        self._previous: np.ndarray | None = None
        self._window: deque[tuple[float, np.ndarray]] = deque(maxlen=WINDOW_TICKS)

    def host(self, pulses_us: np.ndarray) -> None:
        """A frame the host sends (called for every tick, connected or not)."""
        wire = self.pulses.to_wire(pulses_us).pulses
        now = time.monotonic()
        if len(self._window) == self._window.maxlen:
            # on the wall clock: over the last WINDOW_TICKS frames, at most the servo's speed
            # for the time they took plus two ticks of travel (scheduling jitter)
            then, old = self._window[0]
            allowed = self.slew_us * (now - then) + 2.0 * self.step_us
            self.host_wall_rate += int(np.count_nonzero(np.abs(wire - old) > allowed))
        self._window.append((now, wire))
        self.host_frames += 1
        self.host_out_of_limits += int(
            np.count_nonzero((wire < self.wire.low) | (wire > self.wire.high))
        )
        if self._previous is not None:
            step = np.abs(wire - self._previous)
            self.worst_host_step = max(self.worst_host_step, float(np.max(step / self.step_us)))
            self.host_rate += int(np.count_nonzero(step > self.step_us))
        self._previous = wire

    def restart(self) -> None:
        """A new playback starts from the board's neutral (settle): no step to check."""
        self._previous = None
        self._window.clear()

    def board_log(self, path: Path) -> None:
        """Check one board process's log: what it received and what it emitted."""
        if not path.exists():
            return
        received_rows: list[list[int]] = []
        output_rows: list[list[int]] = []
        times: list[int] = []
        with path.open() as handle:
            for line in handle:
                parts = line.split()
                if not line.endswith("\n") or not parts:
                    continue
                if parts[0] == "R" and len(parts) >= 3:
                    row = [-1] * MAX_CHANNELS
                    first = int(parts[2])
                    for offset, value in enumerate(parts[3:]):
                        row[first + offset] = int(value)
                    received_rows.append(row)
                elif parts[0] == "O" and len(parts) == 2 + MAX_CHANNELS:
                    times.append(int(parts[1]))
                    output_rows.append([int(v) for v in parts[2:]])
        if received_rows:
            got = np.array(received_rows)[:, self.used]
            sent = got > 0
            low, high = self.low[self.used], self.high[self.used]
            self.board_received += len(got)
            self.board_out_of_limits += int(np.count_nonzero(sent & ((got < low) | (got > high))))
        if output_rows:
            out = np.array(output_rows)
            on = out[:, self.used] > 0
            values = out[:, self.used]
            low, high = self.low[self.used], self.high[self.used]
            self.board_outputs += len(out)
            self.board_output_out_of_limits += int(
                np.count_nonzero(on & ((values < low) | (values > high)))
            )
            # the firmware's slew limit on its own clock [ms]: steps at most slew x elapsed
            # (+1 ms of clock resolution and 1 us of rounding)
            t = np.array(times, dtype=np.float64)
            both = on[1:] & on[:-1]
            allowed = self.slew[self.used] * (np.diff(t)[:, None] + 1.0) / 1000.0 + 1.0
            self.board_rate += int(
                np.count_nonzero(both & (np.abs(np.diff(values, axis=0)) > allowed))
            )


class Recorder:
    """The serial backend, with every frame checked before it is sent."""

    def __init__(self, backend, checks: Checks) -> None:
        self.backend = backend
        self.checks = checks
        self.name = backend.name
        self.neutral_at_close = True

    def open(self) -> None:
        self.backend.open()

    def send(self, frame) -> None:
        self.checks.host(frame.pulses_us)
        self.last = frame
        self.backend.send(frame)

    def estop(self, engaged: bool) -> None:
        self.backend.estop(engaged)

    def status(self):
        return self.backend.status()

    def close(self) -> None:
        self.backend.close()


class Board:
    """The fake board with per-process logs (so a reboot starts a new log) and the faults."""

    def __init__(self, folder: Path, channels: int, checks: Checks) -> None:
        self.folder = folder
        self.checks = checks
        executable = build_fake_device(folder / "build")
        self.device = FakeDevice(folder, executable=executable, channels=channels)
        self.logs = 0
        self.lock = threading.Lock()

    def _new_log(self) -> None:
        previous = self.device.log_path
        self.logs += 1
        self.device.log_path = self.folder / f"board-{self.logs}.log"
        self.checks.board_log(previous)
        previous.unlink(missing_ok=True)

    def start(self) -> None:
        with self.lock:
            self._new_log()
            self.device.start()

    def vanish(self) -> None:
        with self.lock:
            self.device.vanish()

    def crash(self, seconds: float) -> None:
        with self.lock:
            self.device.become("garbage")
        time.sleep(seconds)
        with self.lock:
            if self.device.running:
                self._new_log()
                self.device.become("firmware")

    def garbage(self, rng: random.Random) -> None:
        with self.lock:
            if not self.device.running:
                return
            noise = bytes(rng.randrange(256) for _ in range(rng.randrange(64, 513)))
            # a second writer on the port: the bytes land between the host's frames
            fd = os.open(self.device.port, os.O_WRONLY | os.O_NOCTTY | os.O_NONBLOCK)
            try:
                os.write(fd, noise)
            except BlockingIOError:
                pass
            finally:
                os.close(fd)

    def stall(self, seconds: float) -> None:
        with self.lock:
            process = self.device._process  # the board's process (firmware behaviour)
        if process is None or process.poll() is not None:
            return
        process.send_signal(signal.SIGSTOP)
        time.sleep(seconds)
        process.send_signal(signal.SIGCONT)

    def close(self) -> None:
        with self.lock:
            self.device.vanish()
            self.checks.board_log(self.device.log_path)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0, help="soak length (default 30)")
    parser.add_argument("--fault-every", type=float, default=20.0,
                        help="mean seconds between faults (default 20)")  # fmt: skip
    parser.add_argument("--spec", type=Path, default=DEFAULT_SPEC, help="robot spec folder")
    parser.add_argument("--seed", type=int, default=0)
    add_data_argument(parser)
    args = parser.parse_args()
    if not args.minutes > 0 or not args.fault_every > 0:
        parser.error("--minutes and --fault-every must be > 0")

    spec = load_spec(args.spec)
    frames, source = speech_frames(args.data if args.data else SHARED_DATA, spec.control_rate_hz)
    checks = Checks(spec)
    rng = random.Random(args.seed)
    boards = max(a.channel.index for a in spec.actuators) // 16 + 1
    events: Counter[str] = Counter()
    injected: Counter[str] = Counter()
    duration_s = 60.0 * args.minutes
    tick_s = 1.0 / spec.control_rate_hz
    print(
        f"soak: {args.minutes:g} min of {source} ({len(frames) * tick_s:.0f} s, looped) on "
        f"{spec.name} ({len(spec.actuators)} actuators, {boards} boards) at "
        f"{spec.control_rate_hz:g} Hz; a fault every {args.fault_every:g} s on average"
    )
    from facekit.io.backends import SerialBackend

    with tempfile.TemporaryDirectory(prefix="facekit-soak-") as folder:
        board = Board(Path(folder), 16 * boards, checks)
        board.start()

        def event(message: str) -> None:
            for word in ("lost", "reconnected", "reconnect failed", "clamped", "skipped"):
                if word in message:
                    events[word] += 1

        backend = SerialBackend(spec, board.device.port, on_event=event,
                                reconnect_interval_s=0.2, timeout_s=0.3)  # fmt: skip
        recorder = Recorder(backend, checks)
        state = {"tick": 0, "nan": 0, "stall": 0.0, "next_fault": 0.0, "sigterm": False}
        helpers: list[threading.Thread] = []
        begin = time.monotonic()
        state["next_fault"] = begin + rng.expovariate(1.0 / args.fault_every)
        memory: list[tuple[float, float]] = []
        next_memory = begin

        def inject(kind: str) -> None:
            injected[kind] += 1
            if kind == "unplug":
                seconds = rng.uniform(0.5, 2.0)

                def replug() -> None:
                    board.vanish()
                    time.sleep(seconds)
                    board.start()

                helpers.append(threading.Thread(target=replug, daemon=True))
            elif kind == "crash":
                seconds = rng.uniform(0.5, 1.5)
                helpers.append(threading.Thread(target=board.crash, args=(seconds,), daemon=True))
            elif kind == "stall-board":
                seconds = rng.uniform(0.3, 1.0)
                helpers.append(threading.Thread(target=board.stall, args=(seconds,), daemon=True))
            elif kind == "garbage":
                board.garbage(rng)
                return
            elif kind == "stall-host":
                state["stall"] = rng.uniform(0.1, 0.4)
                return
            elif kind == "nan":
                state["nan"] = rng.randrange(3, 11)
                return
            elif kind == "sigterm":
                state["sigterm"] = True
                return
            helpers[-1].start()

        def next_frame() -> np.ndarray:
            nonlocal next_memory
            now = time.monotonic()
            if now >= next_memory:
                memory.append((now - begin, rss_mb()))
                next_memory = now + 10.0
            if now >= state["next_fault"]:
                inject(rng.choice(FAULTS))
                state["next_fault"] = now + rng.expovariate(1.0 / args.fault_every)
            if state["stall"]:
                time.sleep(state["stall"])
                state["stall"] = 0.0
            if state["sigterm"]:
                state["sigterm"] = False
                os.kill(os.getpid(), signal.SIGTERM)
            values = frames[int(state["tick"]) % len(frames)]
            state["tick"] += 1
            if state["nan"]:
                state["nan"] -= 1
                return np.full(frames.shape[1], np.nan)
            return values

        late = 0
        worst_s = 0.0
        neutral_ends = restarts = 0
        neutral = checks.wire.neutral
        with StopSignals() as stop:
            while time.monotonic() - begin < duration_s:
                player = Player(spec, recorder, settle_s=0.2)
                checks.restart()
                remaining = duration_s - (time.monotonic() - begin)
                try:
                    report = player.play_stream(
                        next_frame, max_ticks=max(1, int(remaining / tick_s))
                    )
                except SafetyError:
                    events["nan refused"] += 1
                    state["nan"] = 0
                else:
                    late += report.late_ticks
                    worst_s = max(worst_s, report.max_lateness_s)
                    if report.interrupted and stop.received is None:
                        print("interrupted by the user")
                        break
                    if report.interrupted:
                        stop.received = None  # handled: a SIGTERM, eased to neutral
                        events["sigterm eased"] += 1
                last = PulseMap.from_spec(spec).to_wire(recorder.last.pulses_us).pulses
                neutral_ends += int(np.array_equal(last, neutral))
                restarts += 1
        for helper in helpers:
            helper.join(timeout=5.0)
        status = backend.status()
        board.close()
        memory.append((time.monotonic() - begin, rss_mb()))

    elapsed = time.monotonic() - begin
    warm = [m for t, m in memory if t >= 60.0] or [m for _, m in memory]
    growth = (
        (warm[-1] - warm[0]) / max((memory[-1][0] - 60.0) / 600.0, 1e-9) if len(warm) > 1 else 0.0
    )
    print(
        f"ran {elapsed / 60:.1f} min, {checks.host_frames} host frames "
        f"({checks.host_frames / elapsed:.1f} per s for {spec.control_rate_hz:g} Hz), "
        f"{restarts} playbacks; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
    )
    print("faults injected: " + ", ".join(f"{k} {injected[k]}" for k in FAULTS))
    print(
        f"pulses out of limits: host {checks.host_out_of_limits}, board input "
        f"{checks.board_out_of_limits} (of {checks.board_received} frames), board outputs "
        f"{checks.board_output_out_of_limits} (of {checks.board_outputs} changes)"
    )
    print(
        f"rate violations: host {checks.host_rate} tick to tick (worst step "
        f"{checks.worst_host_step:.2f} of one tick's servo travel), host "
        f"{checks.host_wall_rate} on the wall clock ({WINDOW_TICKS}-frame windows), board "
        f"outputs {checks.board_rate}"
    )
    print(
        f"reconnects {status.reconnects}; port lost {events['lost']}, reconnect failures "
        f"{events['reconnect failed']}; frames sent {status.frames_sent}, dropped "
        f"{status.frames_dropped}; host clamped {status.clamped}"
    )
    print(
        f"frames late {late} (worst {1e3 * worst_s:.0f} ms); NaN bursts refused "
        f"{events['nan refused']}; SIGTERMs eased to neutral {events['sigterm eased']}; "
        f"playbacks ending at neutral {neutral_ends} of {restarts}"
    )
    print(
        f"memory: RSS {warm[0]:.1f} MB after warm-up, {memory[-1][1]:.1f} MB at the end, peak "
        f"{max(m for _, m in memory):.1f} MB; growth {growth:+.2f} MB per 10 min"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
