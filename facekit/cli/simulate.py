"""``facekit simulate``: drive a simulated robot with a coefficient file, write an npz.

The pipeline is :func:`facekit.runtime.pipeline.simulate_sequence` (the viewer's, the
renderer's and the tracking report's); the file is
:func:`facekit.runtime.simulation_file.save_simulation` (``time``, ``commands``,
``servo_commands``, ``head_pose`` if any, ``vertices`` unless ``--no-skin``; streamed, written
atomically).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .value_rule import add_value_rule_arguments, value_rule_options

HELP = "drive a simulated robot with a coefficient file"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``simulate`` arguments."""
    parser.add_argument("robot", type=Path, help="design folder (robot.yaml + robot.npz)")
    parser.add_argument(
        "coefficients",
        type=Path,
        help="coefficient file: facekit CSV, Live Link Face CSV or OpenRoboExp (any frame rate)",
    )
    parser.add_argument("-o", "--output", type=Path, required=True, help="output .npz")
    parser.add_argument(
        "--dynamics",
        action="store_true",
        help="simulate servo speed, lag and delay from the spec's servo model (default: ideal)",
    )
    parser.add_argument("--no-skin", action="store_true", help="do not write vertices")
    add_value_rule_arguments(parser)
    parser.add_argument(
        "--smooth",
        action="store_true",
        help="zero-phase 5th-order 7 Hz Butterworth low-pass on the coefficients before IK",
    )


def run(args: argparse.Namespace) -> int:
    """Run ``facekit simulate``."""
    from ..atomic import check_output
    from ..coefficients import read_coefficients
    from ..runtime.pipeline import PipelineOptions, simulate_sequence
    from ..runtime.simulation_file import save_simulation
    from ..spec import load_spec

    check_output(args.output, [args.robot, args.coefficients], what="simulation file")
    spec = load_spec(args.robot)
    sequence = read_coefficients(args.coefficients)
    options = PipelineOptions(
        dynamics=args.dynamics, smooth=args.smooth, **value_rule_options(args)
    )
    result = simulate_sequence(spec, sequence, options, source=str(args.coefficients))
    for note in result.notes(str(args.coefficients)):
        print(f"note: {note}", file=sys.stderr)
    save_simulation(args.output, spec, result, with_skin=not args.no_skin)
    count, rate = result.num_frames, spec.control_rate_hz
    print(
        f"facekit simulate: {count} frames ({count / rate:.1f} s at {rate:g} Hz), "
        f"{len(spec.actuators)} actuators, {'servo dynamics' if args.dynamics else 'ideal servos'}"
        f"{'' if args.no_skin else f', {len(spec.neutral)} vertices'}; "
        f"{result.statistics.rate_limited_frames} frame(s) slowed by the servo speed limit "
        f"-> {args.output}",
        file=sys.stdout,
    )
    return 0
