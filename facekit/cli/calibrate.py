"""``facekit calibrate``: move one servo channel at a time and save min/max/neutral pulses."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..io.calibration import Calibrator

HELP = "move one servo channel at a time to calibrate it"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", required=True, help="robot spec folder (designs/NAME)")
    parser.add_argument("--port", help="serial port of the servo board, e.g. /dev/ttyUSB0")
    parser.add_argument(
        "--sim", action="store_true", help="no hardware: rehearse a session without a board"
    )
    parser.add_argument("--baud", type=int, default=115200, help="serial baud rate")
    parser.add_argument("--channel", type=int, help="global channel number to start with")
    parser.add_argument("--step", type=int, default=10, help="size of a +/- step [us]")
    parser.add_argument(
        "--widen", type=float, default=200.0, help="envelope beyond the current min/max [us]"
    )
    parser.add_argument(
        "--script", help="read commands from this file instead of the keyboard ('-' = stdin)"
    )


def run(args: argparse.Namespace) -> int:
    from ..errors import ServoIOError
    from ..io.backends import SerialBackend
    from ..io.calibration import Calibrator, RecordingLink, SerialLink
    from ..spec import load_spec

    spec = load_spec(args.robot)
    # a script is read whole before the board is touched: a bad file ends nothing half-done
    script = _read_script(args.script) if args.script and args.script != "-" else None
    link: RecordingLink | SerialLink
    if args.sim:
        link = RecordingLink()
    elif args.port:
        events = lambda message: print(message, file=sys.stderr)  # noqa: E731
        link = SerialLink(SerialBackend(spec, args.port, baudrate=args.baud, on_event=events))
    else:
        raise ServoIOError("give --port PORT for the servo board, or --sim to rehearse")
    calibrator = Calibrator(
        spec, link, args.robot, channel=args.channel, step_us=args.step, widen_us=args.widen
    )
    print(calibrator.handle("show"))
    try:
        if args.script is None and sys.stdin.isatty():
            _keys(calibrator)
        else:
            _lines(calibrator, script)
    finally:
        if calibrator.unsaved and not calibrator.finished:
            print("unsaved changes dropped", file=sys.stderr)
        calibrator.finish()
    return 0


def _read_script(path: str) -> list[str]:
    """The lines of a calibration script file.

    Raises:
        ServoIOError: the file is missing, a folder, unreadable or not UTF-8 text.
    """
    from ..errors import ServoIOError

    try:
        with open(path, encoding="utf-8") as handle:
            return handle.read().splitlines()
    except FileNotFoundError:
        raise ServoIOError(f"--script {path}: no such file") from None
    except IsADirectoryError:
        raise ServoIOError(f"--script {path} is a folder; give a text file of commands") from None
    except UnicodeDecodeError:
        raise ServoIOError(f"--script {path} is not UTF-8 text (one command per line)") from None
    except OSError as error:
        raise ServoIOError(f"--script {path}: cannot read it ({error.strerror})") from None


def _lines(calibrator: Calibrator, lines: list[str] | None) -> None:
    """Scripted session: one command per line from a script's lines, or from stdin."""
    if lines is None:
        lines = sys.stdin.read().splitlines()
    for line in lines:
        if calibrator.finished:
            break
        answer = calibrator.handle(line)
        if answer:
            print(answer, flush=True)


def _keys(calibrator: Calibrator) -> None:
    """Interactive session: one key per action (terminal in cbreak mode), ':' for a command."""
    import termios
    import tty

    from ..io.calibration import KEY_HELP, KEYS

    fd = sys.stdin.fileno()
    saved = termios.tcgetattr(fd)
    try:
        tty.setcbreak(fd)
        print(KEY_HELP, flush=True)  # only now: a key pressed earlier would wait for Enter
        while not calibrator.finished:
            key = sys.stdin.read(1)
            if key == "":
                break
            if key == ":":
                termios.tcsetattr(fd, termios.TCSADRAIN, saved)
                print(":", end="", flush=True)
                try:
                    # sys.stdin, not input(): input() would bypass what stdin has buffered
                    command = sys.stdin.readline().strip()
                finally:
                    tty.setcbreak(fd)
            elif key in KEYS:
                command = KEYS[key]
            elif key.strip():
                print(f"no key {key!r}; {KEY_HELP}", flush=True)
                continue
            else:
                continue
            answer = calibrator.handle(command)
            if answer:
                print(answer, flush=True)
    finally:
        termios.tcsetattr(fd, termios.TCSADRAIN, saved)
