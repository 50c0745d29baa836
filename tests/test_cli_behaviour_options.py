"""The shared behaviour options: presets, emotions, timelines, seeds, errors."""

from __future__ import annotations

import argparse

import pytest

from facekit.cli.behaviour_options import add_behaviour_arguments, behaviour_from_args
from facekit.errors import BehaviourError, InvalidChoiceError


def _parse(*argv: str, default: str = "default") -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_behaviour_arguments(parser, default=default)
    return parser.parse_args(list(argv))


def test_presets_emotions_and_seeds(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    layer = behaviour_from_args(_parse("--seed", "5", "--emotion", "happy=0.6"), None)
    assert layer is not None and layer.config.seed == 5 and layer.config.blinks.enabled
    assert behaviour_from_args(_parse(default="none"), None) is None
    only = behaviour_from_args(_parse("--behaviour", "none", "--emotion", "sad"), None)
    assert only is not None and not only.config.blinks.enabled and only.config.emotion.enabled
    timeline = tmp_path / "t.csv"
    timeline.write_text("time,emotion,intensity\n0,happy,0.5\n2,sad,1\n")
    layer = behaviour_from_args(_parse("--emotion-timeline", str(timeline)), None)
    assert layer is not None and layer.timeline is not None and len(layer.timeline.events) == 2


def test_notices_are_printed_once(tiny_spec, capsys) -> None:  # type: ignore[no-untyped-def]
    behaviour_from_args(_parse(), tiny_spec)
    err = capsys.readouterr().err
    assert err.count("behaviour: ") == 3 and "no eyeball control points" in err


def test_bad_options(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InvalidChoiceError, match=r"behaviour preset 'lively'.*default, none"):
        behaviour_from_args(_parse("--behaviour", "lively"), None)
    with pytest.raises(InvalidChoiceError, match=r"unknown emotion 'glad'"):
        behaviour_from_args(_parse("--emotion", "glad=0.5"), None)
    with pytest.raises(BehaviourError, match=r"\[0, 1\]"):
        behaviour_from_args(_parse("--emotion", "happy=3"), None)
    with pytest.raises(BehaviourError, match="seed"):
        behaviour_from_args(_parse("--seed", "-2"), None)
    bad = tmp_path / "t.csv"
    bad.write_text("time,emotion,intensity\n2,happy,0.5\n1,sad,1\n")
    with pytest.raises(BehaviourError, match="not sorted"):
        behaviour_from_args(_parse("--emotion-timeline", str(bad)), None)
