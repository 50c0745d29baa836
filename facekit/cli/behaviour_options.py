"""The behaviour options every command shares: ``--behaviour``, ``--emotion``,
``--emotion-timeline``, ``--seed`` (parsing only; the layer is :mod:`facekit.behaviour`)."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..behaviour import Behaviour, EmotionTimeline
    from ..spec import RobotSpec


def add_behaviour_arguments(parser: argparse.ArgumentParser, default: str = "default") -> None:
    """Add the behaviour options to a command's parser.

    Args:
        parser: the command's parser.
        default: the preset when ``--behaviour`` is not given (``default`` or ``none``).
    """
    group = parser.add_argument_group("behaviour (blinks, gaze, head motion, emotion)")
    group.add_argument(
        "--behaviour",
        default=default,
        metavar="PRESET",
        help=f"'default' (blinks, gaze, brows, head motion, breathing) or 'none' (default: {default})",
    )
    group.add_argument(
        "--emotion", default=None, metavar="NAME[=INTENSITY]",
        help="emotion for the whole run, e.g. happy=0.6 (neutral, happy, sad, angry, surprised, "
        "afraid, disgusted)",
    )  # fmt: skip
    group.add_argument(
        "--emotion-timeline", default=None, metavar="FILE",
        help="emotion changes in time: JSON [{time, emotion, intensity, ramp}] or CSV "
        "time,emotion,intensity[,ramp]",
    )  # fmt: skip
    group.add_argument(
        "--seed",
        type=int,
        default=0,
        help="seed of the behaviour's randomness, any integer >= 0 (default 0)",
    )


def behaviour_from_args(
    args: argparse.Namespace,
    spec: RobotSpec | None,
    default_timeline: EmotionTimeline | None = None,
) -> Behaviour | None:
    """The layer the options ask for, or None for ``--behaviour none`` without an emotion.

    Degradation notices (a robot without eyeball or neck servos) are printed once to stderr.

    Args:
        args: the parsed options.
        spec: the robot, or None for a free face.
        default_timeline: emotion changes used when neither ``--emotion`` nor
            ``--emotion-timeline`` is given (the demo's).

    Raises:
        InvalidChoiceError: an unknown preset or emotion.
        BehaviourError: a bad intensity, seed or timeline file.
    """
    from ..behaviour import Behaviour, behaviour_preset, load_emotion_timeline, parse_emotion
    from ..errors import BehaviourError, check_seed

    config = behaviour_preset(
        args.behaviour, seed=check_seed(args.seed, BehaviourError, "--seed", most=None)
    )
    emotion = parse_emotion(args.emotion) if args.emotion else None
    timeline = load_emotion_timeline(args.emotion_timeline) if args.emotion_timeline else None
    if emotion is None and timeline is None and config.active:
        timeline = default_timeline
    if not config.active and emotion is None and timeline is None:
        return None
    if not config.emotion.enabled:  # --behaviour none --emotion X: the emotion alone
        from dataclasses import replace

        from ..behaviour import EmotionConfig

        config = replace(config, emotion=EmotionConfig())

    def notice(line: str) -> None:
        print(f"behaviour: {line}", file=sys.stderr)

    return Behaviour(spec, config, emotion=emotion, timeline=timeline, on_notice=notice)
