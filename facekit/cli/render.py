"""``facekit render DESIGN COEFFS --audio WAV -o OUT.mp4``: offscreen MP4 of the robot face.

The coefficients drive the simulated robot (IK and servo dynamics) and each frame is drawn by a
software rasteriser (no display, no GPU); ffmpeg (bundled with imageio-ffmpeg) encodes H.264 at
25 fps and muxes the audio. The MP4 appears under its name only once it is complete.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .value_rule import add_value_rule_arguments, value_rule_options

HELP = "render a coefficient file on the robot face to MP4"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``render`` arguments."""
    parser.add_argument("robot", type=Path, help="design folder (robot.yaml + robot.npz)")
    parser.add_argument("coefficients", type=Path, help="coefficient file (any facekit format)")
    parser.add_argument("-o", "--output", type=Path, required=True, help="output .mp4")
    parser.add_argument("--audio", type=Path, help="speech audio to mux into the video")
    parser.add_argument(
        "--size", type=int, default=512,
        help="image height in px, a multiple of 16 in [64, 2160] (default 512)",
    )  # fmt: skip
    parser.add_argument(
        "--fps", type=float, default=25.0, help="video frame rate, in [1, 240] (default 25)"
    )
    parser.add_argument(
        "--side-by-side", action="store_true", help="the rig's target face beside the robot's"
    )
    parser.add_argument("--ideal", action="store_true", help="ideal servos (no servo dynamics)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    add_value_rule_arguments(parser)


def run(args: argparse.Namespace) -> int:
    """Render and print what was written."""
    from ..atomic import check_output
    from ..coefficients import read_coefficients
    from ..spec import load_spec
    from ..viz.render import check_video_format, render_video

    check_video_format(args.size, args.fps)
    inputs = [p for p in (args.robot, args.coefficients, args.audio) if p is not None]
    check_output(args.output, inputs, what="video")
    spec = load_spec(args.robot)
    sequence = read_coefficients(args.coefficients)
    report = render_video(
        spec, sequence, args.output, audio=args.audio, fps=args.fps, size=args.size,
        side_by_side=args.side_by_side, dynamics=not args.ideal, progress=not args.quiet,
        source=str(args.coefficients), **value_rule_options(args),
    )  # fmt: skip
    for note in report.notes:
        print(f"note: {note}", file=sys.stderr)
    sound = f" with audio {report.audio}" if report.audio else ""
    print(
        f"wrote {report.path}: {report.frames} frames at {report.fps:g} fps, "
        f"{report.width}x{report.height}{sound} (simulate {report.seconds_simulate:.1f} s, "
        f"render {report.seconds_render:.1f} s)"
    )
    return 0
