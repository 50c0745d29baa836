"""``facekit design RIG --out designs/NAME``: design a robot face and export its spec."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from ..design.placement import PAPER_BUDGET

HELP = "design a robot face from a face rig and export its spec"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from ..design.options import DesignOptions
    from ..rig.orientation import AXES

    defaults = DesignOptions()
    parser.add_argument(
        "rig", help="face rig: OBJ folder, .glb/.gltf with morph targets, or facekit .npz"
    )
    parser.add_argument(
        "--out", required=True, help="output folder for robot.yaml, robot.npz and the report"
    )
    parser.add_argument("--layout", help="YAML layout fixing some or all control points")
    parser.add_argument(
        "--control-points",
        type=int,
        default=sum(PAPER_BUDGET.values()),
        help="total control points (default: the paper's %(default)s)",
    )
    parser.add_argument(
        "--max-actuators",
        type=int,
        default=defaults.max_actuators,
        help="servo budget including the neck (default %(default)s)",
    )
    parser.add_argument("--no-neck", action="store_true", help="leave out the 3-servo neck")
    parser.add_argument(
        "--max-couplings", type=int, default=defaults.max_couplings,
        help="further control points one servo may move (extra tendons, jaw-carried handles); "
        "0: one control point per servo, as in the paper (default %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--unmoved-weight", type=float, default=defaults.unmoved_weight,
        help="loss weight in [0, 1] of the skin the largest blendshape leaves still (smaller "
        "shapes: less, down to --unmoved-floor): lower favours each shape's own motion "
        "(the per-region medians), higher keeps the rest of the face still (the overall "
        "error) (default %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--unmoved-floor", type=float, default=defaults.unmoved_floor,
        help="the least such weight any blendshape gets; equal to --unmoved-weight: one weight "
        "for every shape (default %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--far-skin-mm", type=float, nargs=2, default=None, metavar=("START", "END"),
        help="skin farther than START mm from all a blendshape moves weighs more, as much as the "
        "moving skin beyond END: keeps servos and couplings from dragging distant skin along "
        "(default: 6%% and 12%% of the size of the skin the shapes move, 15 and 30 mm on FLAME)",
    )  # fmt: skip
    parser.add_argument(
        "--shape-floor-mm", type=float, default=None,
        help="blendshapes smaller than this count as this size in the loss (default: 3.3%% of "
        "the size of the skin the shapes move, 8 mm on FLAME)",
    )  # fmt: skip
    parser.add_argument(
        "--region-emphasis", action="append", default=[], metavar="REGION=FACTOR",
        help="extra loss weight of a region's blendshapes, instead of the one derived from "
        "the rig (at least brow=2, nose=1.5, cheek=1.2; more for a region whose median shape "
        "counts less in the loss than the mouth's, e.g. the eyes of a rig without eyeballs; "
        "the design's notes say which); the regions not named keep theirs; repeatable",
    )  # fmt: skip
    parser.add_argument(
        "--region-goal", type=float, default=defaults.region_goal,
        help="median relative error per region the command rounds steer toward, raising the "
        "weight of regions behind it; 0: fixed weights (default %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--overall-goal", type=float, default=defaults.overall_goal,
        help="overall relative error the design aims under: if it or a region goal is missed "
        f"after the command rounds, up to {defaults.extra_command_rounds} more run (standard "
        "quality), on toward 0.9 x the goals; 0: none (default %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--units", choices=("m", "cm", "mm"), help="the rig's length unit (default: detect)"
    )
    parser.add_argument(
        "--regions", help="JSON/YAML {region: [vertex indices]} overriding region labels"
    )
    parser.add_argument(
        "--up", choices=tuple(AXES),
        help="the face's up axis in the rig's coordinates (default: detected from the shapes)",
    )  # fmt: skip
    parser.add_argument(
        "--forward", choices=tuple(AXES),
        help="the axis the face looks along (default: detected from the shapes)",
    )  # fmt: skip
    parser.add_argument("--name", help="the design's name (default: the output folder's name)")
    parser.add_argument(
        "--quality", choices=("standard", "draft"), default="standard",
        help="draft: one pose round and three command rounds, for quick layout iterations",
    )  # fmt: skip
    parser.add_argument(
        "--report-html", action="store_true",
        help="also write report.html: notes, worst shapes explained, and per-shape heat maps "
        "of target, reached and error from the front",
    )  # fmt: skip
    parser.add_argument("--quiet", action="store_true", help="no progress output")


def parse_region_emphasis(items: list[str]) -> dict[str, float]:
    """``["brow=3", ...]`` -> ``{"brow": 3.0, ...}`` (the later item wins); a facekit error
    names a bad item. The regions not named keep the emphasis the optimiser derives for the
    rig (:func:`facekit.design.loss_weights.resolved_options`)."""
    from ..arkit import REGIONS
    from ..errors import DesignError

    emphasis: dict[str, float] = {}
    for item in items:
        region, _, factor = item.partition("=")
        try:
            value = float(factor)
        except ValueError:
            value = float("nan")
        if region not in REGIONS or not (math.isfinite(value) and value > 0):
            raise DesignError(
                f"--region-emphasis {item!r}: expected REGION=FACTOR with REGION one of "
                f"{', '.join(REGIONS)} and FACTOR > 0 (finite)"
            )
        emphasis[region] = value
    return emphasis


def run(args: argparse.Namespace) -> int:
    from ..atomic import check_output
    from ..design.layout import load_layout
    from ..design.optimise import DesignOptions, design_robot
    from ..design.placement import scale_budget
    from ..errors import OutputError
    from ..rig.loading import load_rig
    from ..rig.orientation import parse_axis
    from ..viz.design_report import save_design

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise OutputError(f"--out {out} exists and is not a folder")
    # before the design starts: the spec must not overwrite the rig or the layout, and --out
    # must be writable
    inputs = [args.rig] + ([args.layout] if args.layout else [])
    for name in ("robot.yaml", "robot.npz"):
        check_output(out / name, inputs, what="design")
    rig = load_rig(args.rig, units=args.units, regions=args.regions)
    if not args.quiet:
        for note in rig.notes:
            print(f"note: {note}", file=sys.stderr)
    layout = load_layout(args.layout, rig) if args.layout else None
    budget = (
        None
        if args.control_points == sum(PAPER_BUDGET.values())
        else scale_budget(args.control_points)
    )
    settings = {
        "budget": budget, "max_actuators": args.max_actuators, "neck": not args.no_neck,
        "max_couplings": args.max_couplings, "unmoved_weight": args.unmoved_weight,
        "unmoved_floor": args.unmoved_floor,
        "far_skin_mm": None if args.far_skin_mm is None else tuple(args.far_skin_mm),
        "shape_floor_mm": args.shape_floor_mm,
        "region_emphasis": parse_region_emphasis(args.region_emphasis) or None,
        "region_goal": args.region_goal or None,
        "overall_goal": args.overall_goal or None,
        "up": None if args.up is None else tuple(parse_axis(args.up)),
        "forward": None if args.forward is None else tuple(parse_axis(args.forward)),
    }  # fmt: skip
    options = (
        DesignOptions.draft(**settings) if args.quality == "draft" else DesignOptions(**settings)
    )
    progress = (
        None if args.quiet else (lambda message: print(f"  {message}", file=sys.stderr, flush=True))
    )
    result = design_robot(rig, options, layout, name=args.name or out.name, progress=progress)
    if not args.quiet:
        for note in result.notes:
            print(f"note: {note}", file=sys.stderr)
    files = save_design(result, out, html=args.report_html)
    print(result.report.table())
    document = json.loads((out / "report.json").read_text(encoding="utf-8"))
    for worst in document["worst_shapes"][:3]:
        print(f"worst: {worst['text']}")
    print(f"wrote {out}/robot.yaml, robot.npz, {', '.join(files)}")
    return 0
