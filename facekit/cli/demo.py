"""``facekit demo [--out DIR]``: the whole story on the embedded defaults, offline.

Parses the options into :class:`facekit.demo.DemoOptions` and runs :func:`facekit.demo.run_demo`
(design, speech, the behaviour layer, simulation, plots, video, viewer pages).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..demo import EXAMPLE_AUDIO
from .behaviour_options import add_behaviour_arguments

HELP = "run the whole story offline on the embedded defaults"

__all__ = ["EXAMPLE_AUDIO", "HELP", "add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``demo`` arguments."""
    parser.add_argument(
        "--out",
        type=Path,
        default=Path("facekit-demo"),
        help="report folder (default: ./facekit-demo)",
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help="fewer optimiser rounds (faster on a busy machine, a little less accurate)",
    )
    parser.add_argument("--audio", type=Path, help="another speech file instead of the example")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    add_behaviour_arguments(parser)


def run(args: argparse.Namespace) -> int:
    """Run the demo and print where the report is."""
    from dataclasses import replace

    from ..behaviour import EmotionConfig, behaviour_preset, load_emotion_timeline, parse_emotion
    from ..demo import DemoOptions, run_demo
    from ..errors import BehaviourError, check_seed

    config = behaviour_preset(
        args.behaviour, seed=check_seed(args.seed, BehaviourError, "--seed", most=None)
    )
    if not config.active and (args.emotion or args.emotion_timeline):  # the emotion alone
        config = replace(config, emotion=EmotionConfig())
    options = DemoOptions(
        out=args.out,
        quick=args.quick,
        audio=args.audio,
        progress=not args.quiet,
        behaviour=config if config.active else None,
        emotion=parse_emotion(args.emotion) if args.emotion else None,
        timeline=load_emotion_timeline(args.emotion_timeline) if args.emotion_timeline else None,
    )

    def say(line: str) -> None:
        print(line, flush=True)

    report = run_demo(options, say)
    out = report.out
    print(f"demo report in {out.resolve()}:")
    for name in report.files:
        print(f"  {name}")
    print(f"open {out / 'viewer.html'} (playback, press play on the audio) or {out / 'speech.mp4'}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    from . import main

    sys.exit(main(["demo", *sys.argv[1:]]))
