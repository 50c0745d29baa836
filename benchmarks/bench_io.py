"""I/O benchmarks: coefficient files, the servo protocol, one playback tick, the serial path.

Usage::

    python benchmarks/bench_io.py [--spec DIR] [--frames 60000]

Prints:

* read/write time of a ``--frames`` coefficient file in each format (60 000 frames = 40 min
  at 25 Hz), and the ratio to ``numpy.savetxt``/``loadtxt`` of the same numbers (baseline
  measured in the same run);
* SET_PULSES encode + parse throughput of the Python host side;
* the cost of one playback tick (check -> IK -> guard -> pulses -> sim backend) against the
  40 ms tick budget, on ``--spec`` or a face-sized synthetic robot (34 actuators);
* the STATUS round trip through pyserial and a pty to the fake device (the C core), when gcc
  is available.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from facekit.coefficients import CoefficientSequence, read_coefficients, write_coefficients
from facekit.io.protocol import FrameParser, MessageType, encode_frame, set_pulses_payload
from facekit.spec import RobotSpec, load_spec


def timed(function, repeat: int = 1) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def bench_files(frames: int, folder: Path) -> None:
    rng = np.random.default_rng(0)
    sequence = CoefficientSequence.from_rate(rng.uniform(0, 1, (frames, 51)), 25.0)
    baseline_path = folder / "baseline.csv"
    table = np.column_stack([sequence.time, sequence.values])
    write_base = timed(lambda: np.savetxt(baseline_path, table, delimiter=",", fmt="%.17g"))
    read_base = timed(lambda: np.loadtxt(baseline_path, delimiter=","))
    print(f"coefficient files, {frames} frames x 51 channels")
    print(f"  baseline numpy savetxt {write_base:6.2f} s, loadtxt {read_base:6.2f} s")
    for format in ("facekit", "livelink", "openroboexp"):
        path = folder / f"c.{format}.csv"
        write = timed(lambda: write_coefficients(path, sequence, format=format))  # noqa: B023
        read = timed(lambda: read_coefficients(path))  # noqa: B023
        print(
            f"  {format:12s} write {write:6.2f} s ({write / write_base:4.2f}x savetxt), "
            f"read {read:6.2f} s ({read / read_base:4.2f}x loadtxt)"
        )


def bench_protocol() -> None:
    pulses = {c: 1500 + c for c in range(31)}
    count = 2000
    parser = FrameParser()

    def run() -> None:
        for seq in range(count):
            parser.feed(encode_frame(MessageType.SET_PULSES, seq, set_pulses_payload(pulses)))

    seconds = timed(run, repeat=3)
    print(
        f"protocol: SET_PULSES (31 channels, {len(encode_frame(2, 0, set_pulses_payload(pulses)))}"
        f" bytes) encode+parse {count / seconds:,.0f} frames/s ({1e6 * seconds / count:.0f} us "
        "each; 25 Hz needs 25/s)"
    )


def bench_tick(spec: RobotSpec, ticks: int = 500) -> None:
    from facekit.io.backends import SimBackend
    from facekit.runtime.playback import Player

    rng = np.random.default_rng(1)
    values = np.clip(np.cumsum(rng.normal(0, 0.05, (ticks, 51)), axis=0) % 1.0, 0, 1)
    sequence = CoefficientSequence.from_rate(values, spec.control_rate_hz)
    costs: list[float] = []
    clock_now = [0.0]

    def clock() -> float:
        return clock_now[0]

    def sleep(seconds: float) -> None:
        clock_now[0] += seconds

    class Timed(SimBackend):
        last = time.perf_counter()

        def send(self, frame):
            super().send(frame)
            now = time.perf_counter()
            costs.append(now - Timed.last)
            Timed.last = now

    player = Player(spec, Timed(spec), clock=clock, sleep=sleep, settle_s=0.0)
    Timed.last = time.perf_counter()
    player.play(sequence)
    body = np.array(costs[1 : ticks + 1])  # the played ticks (not settle or ease)
    tick_ms = 1e3 / spec.control_rate_hz
    print(
        f"playback tick on {spec.name!r} ({len(spec.actuators)} actuators, "
        f"{len(spec.neutral)} vertices): median {1e3 * np.median(body):.2f} ms, "
        f"p99 {1e3 * np.percentile(body, 99):.2f} ms, max {1e3 * body.max():.2f} ms "
        f"of a {tick_ms:.0f} ms tick"
    )


def bench_serial(spec: RobotSpec, folder: Path, count: int = 200) -> None:
    if shutil.which("gcc") is None:
        print("serial round trip: skipped (no gcc)")
        return
    from facekit.io.backends import SerialBackend
    from facekit.io.fake_device import FakeDevice

    boards = max(a.channel.index for a in spec.actuators) // 16 + 1
    with FakeDevice(folder / "device", channels=16 * boards) as device:
        backend = SerialBackend(spec, device.port)
        start = time.perf_counter()
        backend.open()
        handshake = time.perf_counter() - start
        trips = []
        for _ in range(count):
            start = time.perf_counter()
            backend.poll_status()
            trips.append(time.perf_counter() - start)
        backend.close()
    trips_ms = 1e3 * np.array(trips)
    print(
        f"serial via pty to the C core: handshake {1e3 * handshake:.1f} ms; STATUS round trip "
        f"median {np.median(trips_ms):.2f} ms, p99 {np.percentile(trips_ms, 99):.2f} ms"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", help="exported design folder (default: synthetic face)")
    parser.add_argument("--frames", type=int, default=60000)
    args = parser.parse_args()
    if args.spec:
        spec = load_spec(args.spec)
    else:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from bench_runtime import synthetic_face_spec

        spec = synthetic_face_spec()
    with tempfile.TemporaryDirectory() as folder:
        bench_files(args.frames, Path(folder))
        bench_protocol()
        bench_tick(spec)
        bench_serial(spec, Path(folder))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
