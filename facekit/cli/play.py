"""``facekit play``: play a coefficient file on a robot in real time (with audio, if given)."""

from __future__ import annotations

import argparse
import sys
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from .behaviour_options import add_behaviour_arguments, behaviour_from_args

if TYPE_CHECKING:
    from ..runtime.playback import Player

HELP = "play a coefficient file on a robot in real time"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "coefficients", help="coefficient file (facekit CSV, Live Link Face CSV or OpenRoboExp)"
    )
    parser.add_argument("--robot", required=True, help="robot spec folder (designs/NAME)")
    parser.add_argument(
        "--backend", default="sim", choices=("sim", "serial", "livelink"), help="default: sim"
    )
    parser.add_argument("--port", help="serial: device or pyserial URL, e.g. /dev/ttyUSB0")
    parser.add_argument("--baud", type=int, default=115200, help="serial: baud rate")
    parser.add_argument(
        "--out", help="livelink: Live Link Face CSV to write (default: ./STEM.livelink.csv)"
    )
    parser.add_argument(
        "--stream",
        help="livelink: also send Live Link Face packets to HOST:PORT (Unreal listens on 11111)",
    )
    parser.add_argument("--audio", help="audio file played in sync (needs sounddevice)")
    parser.add_argument("--no-audio", action="store_true", help="ignore --audio")
    parser.add_argument(
        "--clip",
        action="store_true",
        help="clip coefficients outside [0, 1] instead of refusing the file",
    )
    parser.add_argument(
        "--format",
        default="auto",
        choices=("auto", "facekit", "livelink", "openroboexp"),
        help="coefficient file format (default: from the header)",
    )
    parser.add_argument("--quiet", action="store_true", help="print only errors")
    add_behaviour_arguments(parser, default="none")


def run(args: argparse.Namespace) -> int:
    import signal
    from pathlib import Path

    from ..atomic import check_output
    from ..coefficients import read_coefficients
    from ..errors import ServoIOError
    from ..io.backends import create_backend
    from ..runtime.playback import Player, SoundDeviceAudio
    from ..runtime.safety import SafetyGuard
    from ..runtime.signals import StopSignals
    from ..spec import load_spec

    def say(message: str) -> None:
        if not args.quiet:
            print(message, file=sys.stderr)

    options: dict[str, object] = {"on_event": say}
    if args.backend == "serial":
        if not args.port:
            raise ServoIOError("--backend serial needs --port (e.g. /dev/ttyUSB0)")
        options.update(port=args.port, baudrate=args.baud)
    elif args.backend == "livelink":
        # default: in the current folder, never beside the input (it may be read-only)
        default = Path(Path(args.coefficients).stem).with_suffix(".livelink.csv")
        out = check_output(
            Path(args.out) if args.out else default,
            [args.coefficients, args.robot, *([args.audio] if args.audio else [])],
            what="Live Link recording (--out)",
        )
        options.update(path=out, stream=args.stream)
    spec = load_spec(args.robot)
    sequence = read_coefficients(args.coefficients, format=args.format)
    layer = behaviour_from_args(args, spec)
    if layer is not None:
        from ..behaviour.sequence import behave_sequence
        from ..speech.audio import load_audio

        samples = load_audio(args.audio).samples if args.audio else None
        sequence = behave_sequence(layer, sequence, samples)
    backend = create_backend(args.backend, spec, **options)
    audio = SoundDeviceAudio(args.audio) if args.audio and not args.no_audio else None
    guard = SafetyGuard(spec, coefficient_tolerance=float("inf")) if args.clip else None
    player = Player(spec, backend, guard=guard, on_event=say)
    say(
        f"playing {sequence.num_frames} frames ({sequence.duration_s:.1f} s at "
        f"{sequence.rate_hz:g} Hz) on {spec.name} via {args.backend} at {spec.control_rate_hz:g} Hz"
    )
    # SIGTERM (kill, systemd) and SIGHUP (a closed terminal) ease to neutral like Ctrl-C
    with StopSignals() as stop, _EstopKeys(player, say):
        report = player.play(sequence, audio=audio)
    status = report.backend
    say(
        f"played {report.frames} frames in {report.duration_s:.2f} s; skipped {report.skipped}, "
        f"late {report.late_ticks} (worst {1e3 * report.max_lateness_s:.1f} ms); backend: "
        f"{status.frames_sent} sent, {status.frames_dropped} dropped, {status.clamped} clamped, "
        f"{status.reconnects} reconnects"
    )
    if args.backend == "livelink":
        say(f"wrote {options['path']}")
    if report.interrupted:
        how = (
            "interrupted"
            if stop.received is None
            else f"stopped by {signal.Signals(stop.received).name}"
        )
        say(f"{how}: the robot is at neutral")
        return stop.exit_status or 130
    return 0


class _EstopKeys:
    """On a terminal: space or 'e' latches the e-stop, 'r' releases it (a background thread)."""

    def __init__(self, player: Player, say: Callable[[str], None]) -> None:
        self.player = player
        self.say = say
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._saved: list[Any] | None = None

    def __enter__(self) -> _EstopKeys:
        if not sys.stdin.isatty():
            return self
        import termios
        import tty

        fd = sys.stdin.fileno()
        self._saved = termios.tcgetattr(fd)
        tty.setcbreak(fd)
        self.say("keys: space or e = e-stop (holds neutral), r = release, Ctrl-C = stop")
        self._thread = threading.Thread(target=self._listen, args=(fd,), daemon=True)
        self._thread.start()
        return self

    def _listen(self, fd: int) -> None:
        import os
        import select

        while not self._stop.is_set():
            ready, _, _ = select.select([fd], [], [], 0.05)
            if not ready:
                continue
            key = os.read(fd, 1)
            if key in (b" ", b"e", b"E"):
                self.player.estop()
            elif key in (b"r", b"R"):
                self.player.release()

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=1.0)
        if self._saved is not None:
            import termios

            termios.tcsetattr(sys.stdin.fileno(), termios.TCSADRAIN, self._saved)
