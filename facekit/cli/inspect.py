"""``facekit inspect RIG``: what facekit sees in a rig before designing it."""

from __future__ import annotations

import argparse
import json

HELP = "show what facekit sees in a face rig: units, frame, parts, shapes, problems"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``inspect`` arguments."""
    from ..rig.orientation import AXES
    from ..rig.units import UNIT_SCALES

    parser.add_argument(
        "rig", help="face rig: OBJ folder, .glb/.gltf with morph targets, or facekit .npz"
    )
    parser.add_argument("--units", choices=tuple(UNIT_SCALES), help="the rig's length unit")
    parser.add_argument("--up", choices=tuple(AXES), help="the face's up axis (default: detect)")
    parser.add_argument("--forward", choices=tuple(AXES), help="the axis the face looks along")
    parser.add_argument("--json", action="store_true", help="print JSON instead of text")


def run(args: argparse.Namespace) -> int:
    """Print the inspection; exit status 1 when the rig cannot be designed for."""
    from ..rig.inspection import inspect_rig
    from ..rig.loading import load_rig
    from ..rig.orientation import detect_frame, parse_axis

    rig = load_rig(args.rig, units=args.units)
    up = None if args.up is None else parse_axis(args.up)
    forward = None if args.forward is None else parse_axis(args.forward)
    inspection = inspect_rig(rig, detect_frame(rig, up, forward))
    if args.json:
        print(json.dumps(inspection.to_dict(), indent=2))
    else:
        print(inspection.text())
    return 1 if inspection.errors else 0
