"""``facekit play``: play a coefficient file on a robot in real time (with audio, if given),
or a live Live Link Face stream from an iPhone (``--input livelink-udp:PORT``)."""

from __future__ import annotations

import argparse
import sys
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from .behaviour_options import add_behaviour_arguments, behaviour_from_args
from .value_rule import add_value_rule_arguments, value_rule_options

if TYPE_CHECKING:
    from ..runtime.playback import Player

HELP = "play a coefficient file on a robot in real time"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "coefficients",
        nargs="?",
        help="coefficient file (facekit CSV, Live Link Face CSV or OpenRoboExp); or --input",
    )
    parser.add_argument(
        "--input",
        metavar="livelink-udp:[HOST:]PORT",
        help="play live: listen for Live Link Face packets (the iPhone app; its default port "
        "is 11111) instead of reading a file",
    )
    parser.add_argument(
        "--subject", help="--input: follow this Live Link subject (default: the first one heard)"
    )
    parser.add_argument(
        "--seconds", type=float, help="--input: stop after this long (default: until Ctrl-C)"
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
    add_value_rule_arguments(parser)
    parser.add_argument(
        "--format",
        default="auto",
        choices=("auto", "facekit", "livelink", "openroboexp"),
        help="coefficient file format (default: from the header)",
    )
    parser.add_argument("--quiet", action="store_true", help="print only errors")
    add_behaviour_arguments(parser, default="none")


#: Live sources ``--input`` accepts.
INPUTS: tuple[str, ...] = ("livelink-udp",)


def parse_input(text: str) -> tuple[str, str, int]:
    """``"livelink-udp:[HOST:]PORT"`` -> (kind, host to bind, port); errors name the forms."""
    from ..errors import InvalidChoiceError, StreamError
    from ..io.livelink_face import parse_address

    kind, _, address = text.partition(":")
    if kind not in INPUTS:
        raise InvalidChoiceError("--input source", kind, [f"{k}:PORT" for k in INPUTS])
    try:
        host, port = parse_address(address, default_host="0.0.0.0")
    except StreamError as error:
        raise StreamError(f"--input {text!r}: {error}") from None
    return kind, host, port


def run(args: argparse.Namespace) -> int:
    import signal
    from pathlib import Path

    from ..atomic import check_output
    from ..errors import ServoIOError, StreamError
    from ..io.backends import create_backend
    from ..runtime.pipeline import PipelineOptions, prepare_coefficients
    from ..runtime.playback import Player
    from ..runtime.safety import SafetyGuard
    from ..runtime.signals import StopSignals
    from ..spec import load_spec

    def say(message: str) -> None:
        if not args.quiet:
            print(message, file=sys.stderr)

    if args.audio and not args.no_audio:
        from ..speech.audio import check_audio_file

        check_audio_file(args.audio)  # a missing or broken file is named before the sound library
    if (args.coefficients is None) == (args.input is None):
        raise StreamError(
            "give a coefficient file or --input livelink-udp:PORT (one of them, not both)"
        )
    live = parse_input(args.input) if args.input else None
    if args.seconds is not None and not (live and 0 < args.seconds < 1e7):
        raise StreamError("--seconds goes with --input and must be > 0")
    if live and (args.behaviour != "none" or args.emotion or args.emotion_timeline):
        raise StreamError(
            "--behaviour and --emotion apply to a file; a live face is the phone's own"
        )
    options: dict[str, object] = {"on_event": say}
    if args.backend == "serial":
        if not args.port:
            raise ServoIOError("--backend serial needs --port (e.g. /dev/ttyUSB0)")
        options.update(port=args.port, baudrate=args.baud)
    elif args.backend == "livelink":
        # default: in the current folder, never beside the input (it may be read-only)
        stem = Path(args.coefficients).stem if args.coefficients else "live"
        inputs = [args.robot, *(p for p in (args.coefficients, args.audio) if p)]
        out = check_output(
            Path(args.out) if args.out else Path(stem).with_suffix(".livelink.csv"),
            inputs,
            what="Live Link recording (--out)",
        )
        options.update(path=out, stream=args.stream)
    spec = load_spec(args.robot)
    if live is None:
        from ..coefficients import read_coefficients
        from ..runtime.playback import SoundDeviceAudio

        sequence = read_coefficients(args.coefficients, format=args.format)
        layer = behaviour_from_args(args, spec)
        if layer is not None:
            from ..behaviour.sequence import behave_sequence
            from ..speech.audio import load_audio

            samples = load_audio(args.audio).samples if args.audio else None
            sequence = behave_sequence(layer, sequence, samples)
        audio = SoundDeviceAudio(args.audio) if args.audio and not args.no_audio else None
    rule = PipelineOptions(**value_rule_options(args))
    if live is None:
        # the one value rule: overshoot clipped with one summary line, beyond it refused
        sequence, check = prepare_coefficients(spec, sequence, rule, source=args.coefficients)
        if (summary := check.summary(args.coefficients)) is not None:
            say(summary)
    backend = create_backend(args.backend, spec, **options)
    # live frames meet the same rule in the player's guard (one summary when the stream ends)
    guard = SafetyGuard(spec, clip=rule.clip, strict=rule.strict)
    player = Player(spec, backend, guard=guard, on_event=say)
    # SIGTERM (kill, systemd) and SIGHUP (a closed terminal) ease to neutral like Ctrl-C
    with StopSignals() as stop:
        if live is None:
            say(
                f"playing {sequence.num_frames} frames ({sequence.duration_s:.1f} s at "
                f"{sequence.rate_hz:g} Hz) on {spec.name} via {args.backend} at "
                f"{spec.control_rate_hz:g} Hz"
            )
            with _EstopKeys(player, say):
                report = player.play(sequence, audio=audio)
            say(
                f"played {report.frames} frames in {report.duration_s:.2f} s; skipped "
                f"{report.skipped}, late {report.late_ticks} (worst "
                f"{1e3 * report.max_lateness_s:.1f} ms); backend: {_backend_summary(report)}"
            )
        else:
            report = _play_live(args, live, spec, player, say)
    if args.backend == "livelink":
        say(f"wrote {options['path']}")
    # "at neutral" only when the ease reached a board still connected: after a lost port only
    # the board's own watchdog (a frame-less timeout) can bring the servos back
    where = (
        "the robot is at neutral"
        if report.at_neutral
        else "the port was lost, so neutral is not confirmed: the board's watchdog eases the "
        "servos to neutral by itself when frames stop; check the robot"
    )
    if report.interrupted:
        how = (
            "interrupted"
            if stop.received is None
            else f"stopped by {signal.Signals(stop.received).name}"
        )
        say(f"{how}: {where}")
        return stop.exit_status or 130
    if not report.at_neutral:
        say(f"done, but {where}")
    return 0


def _backend_summary(report: Any) -> str:
    status = report.backend
    return (
        f"{status.frames_sent} sent, {status.frames_dropped} dropped, {status.clamped} clamped, "
        f"{status.reconnects} reconnects"
    )


def _play_live(
    args: argparse.Namespace,
    live: tuple[str, str, int],
    spec: Any,
    player: Player,
    say: Callable[[str], None],
) -> Any:
    """Play what an iPhone running Live Link Face sends, until Ctrl-C or ``--seconds``."""
    from ..io.livelink_face import LiveLinkFaceReceiver

    _kind, host, port = live
    rate = spec.control_rate_hz
    ticks = None if args.seconds is None else max(1, round(args.seconds * rate))
    with LiveLinkFaceReceiver(port, host=host, subject=args.subject, on_event=say) as receiver:
        say(
            f"listening for Live Link Face on {host}:{receiver.port} (set the app's target to "
            f"this machine, port {receiver.port}); driving {spec.name} via {args.backend} at "
            f"{rate:g} Hz; Ctrl-C to stop"
        )
        with _EstopKeys(player, say):
            # the value rule frame by frame in the player's guard: a value beyond the band
            # ends the session at neutral; clipped overshoot is said once at the end
            report = player.play_stream(receiver.next_frame, max_ticks=ticks, source="live link")
        status = receiver.status()
    say(
        f"played {report.frames} ticks in {report.duration_s:.2f} s ({report.idle_ticks} "
        f"without a new frame), skipped {report.skipped}, late {report.late_ticks}; received "
        f"{status.received} frames, "
        f"rejected {status.rejected}, other subjects {status.ignored}; backend: "
        f"{_backend_summary(report)}"
    )
    return report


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
