"""``facekit calibrate``: move one servo channel at a time and save min/max/neutral pulses."""

from __future__ import annotations

import argparse
import sys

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
    from ..io.calibration import Calibrator, RecordingLink, SerialLink
    from ..io.serial_backend import SerialBackend
    from ..spec import load_spec

    spec = load_spec(args.robot)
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
    interactive = args.script is None and sys.stdin.isatty()
    if args.script and args.script != "-":
        with open(args.script, encoding="utf-8") as handle:
            lines = handle.read().splitlines()
    else:
        lines = None
    print(calibrator.handle("show"))
    if interactive:
        print("type 'help' for commands")
    try:
        index = 0
        while not calibrator.finished:
            if lines is not None:
                if index == len(lines):
                    break
                line = lines[index]
                index += 1
            else:
                try:
                    line = input("calibrate> " if interactive else "")
                except EOFError:
                    break
            answer = calibrator.handle(line)
            if answer:
                print(answer)
    finally:
        if calibrator.unsaved and not calibrator.finished:
            print("unsaved changes dropped", file=sys.stderr)
        calibrator.finish()
    return 0
