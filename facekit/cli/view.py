"""``facekit view DESIGN``: the 3-D viewer in a browser, or a self-contained static HTML page.

Without ``--coeffs`` the page shows the face coloured by region with the control points (frames
and B6DOF bounds); ``--blendshape NAME`` shows one blendshape's target beside what the robot
reaches (error as colour); ``--weights POINT`` one control point's skinning weights. With
``--coeffs`` the sequence plays on the simulated robot beside the target face; ``--audio`` embeds
the speech in the static page, where it drives the playback.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .behaviour_options import add_behaviour_arguments, behaviour_from_args
from .value_rule import add_value_rule_arguments, value_rule_options

HELP = "open the 3-D viewer or export a static HTML page"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``view`` arguments."""
    parser.add_argument("robot", type=Path, help="design folder (robot.yaml + robot.npz)")
    parser.add_argument("--coeffs", type=Path, help="coefficient file to play on the robot")
    parser.add_argument("--audio", type=Path, help="speech audio embedded in the --html page")
    parser.add_argument(
        "--html", type=Path, help="write a self-contained static page here instead of serving"
    )
    parser.add_argument("--blendshape", help="show this blendshape: target versus reached")
    parser.add_argument("--weights", metavar="POINT", help="show this control point's weights")
    parser.add_argument(
        "--no-control-points", action="store_true", help="do not draw the control points"
    )
    parser.add_argument("--no-target", action="store_true", help="playback without the target")
    parser.add_argument("--ideal", action="store_true", help="ideal servos (no servo dynamics)")
    add_behaviour_arguments(parser, default="none")
    add_value_rule_arguments(parser)


def run(args: argparse.Namespace) -> int:
    """Build the scene, then write it or serve it."""
    from ..atomic import check_output
    from ..errors import ViewerError
    from ..spec import load_spec
    from ..viz.viewer import FaceViewer

    chosen = [a for a in ("coeffs", "blendshape", "weights") if getattr(args, a)]
    if len(chosen) > 1:
        raise ViewerError(f"choose one of --coeffs, --blendshape, --weights (got {chosen})")
    if args.audio and not args.coeffs:
        raise ViewerError("--audio goes with --coeffs (the speech the coefficients animate)")
    if args.html:
        inputs = [p for p in (args.robot, args.coeffs, args.audio) if p is not None]
        check_output(args.html, inputs, what="page")
    spec = load_spec(args.robot)
    viewer = FaceViewer(spec)
    what = "regions"
    if args.coeffs:
        from ..coefficients import read_coefficients
        from ..viz.playback import simulate_playback

        sequence = read_coefficients(args.coeffs)
        layer = behaviour_from_args(args, spec)
        if layer is not None:
            from ..behaviour.sequence import behave_sequence
            from ..speech.audio import load_audio

            samples = load_audio(args.audio).samples if args.audio else None
            sequence = behave_sequence(layer, sequence, samples)
        if args.audio:
            viewer.attach_audio(args.audio)
        playback = simulate_playback(
            spec, sequence, dynamics=not args.ideal, source=str(args.coeffs),
            **value_rule_options(args),
        )  # fmt: skip
        for note in playback.result.notes(str(args.coeffs)):
            print(f"note: {note}", file=sys.stderr)
        frames = viewer.animate(sequence, side_by_side=not args.no_target, playback=playback)
        what = f"playback of {args.coeffs} ({frames} frames)"
    elif args.blendshape:
        error = viewer.show_blendshape(args.blendshape)
        what = (
            f"{args.blendshape}: target (left) vs reached (right), max error {error.max():.2f} mm"
        )
    elif args.weights:
        viewer.show_weights(args.weights)
        what = f"skinning weights of {args.weights}"
    if not args.no_control_points and not args.coeffs:
        viewer.show_control_points()
    if args.html:
        written = viewer.save_html(args.html)
        print(f"wrote {written} ({what}); open it in a browser, no server needed")
        return 0
    if args.audio:
        print("note: --audio is embedded only in --html pages", file=sys.stderr)
    live = viewer.open()
    print(f"viewer at {live.url()} ({what}); press Ctrl-C to stop")
    try:
        import time

        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        return 0
