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
    with pytest.raises(BehaviourError, match=r"--seed must be an integer >= 0, got -2"):
        behaviour_from_args(_parse("--seed", "-2"), None)
    big = behaviour_from_args(_parse("--seed", str(2**32)), None)  # was refused: > 2**32 - 1
    assert big is not None and big.config.seed == 2**32
    bad = tmp_path / "t.csv"
    bad.write_text("time,emotion,intensity\n2,happy,0.5\n1,sad,1\n")
    with pytest.raises(BehaviourError, match="not sorted"):
        behaviour_from_args(_parse("--emotion-timeline", str(bad)), None)


def _speech_wav(path, seconds: float = 3.0):  # type: ignore[no-untyped-def]
    import numpy as np
    import soundfile

    t = np.arange(int(seconds * 16000)) / 16000
    buzz = 0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.5) < 0.3)
    soundfile.write(path, buzz, 16000)
    return path


def test_animate_with_behaviour_and_emotion(tmp_path) -> None:  # type: ignore[no-untyped-def]
    import numpy as np

    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.cli import main
    from facekit.coefficients import read_coefficients

    wav = _speech_wav(tmp_path / "s.wav")
    runs = {}
    for name, extra in {
        "a": ["--emotion", "happy=0.6", "--seed", "4"],
        "b": ["--emotion", "happy=0.6", "--seed", "4"],
        "c": ["--seed", "5"],
        "none": ["--behaviour", "none"],
    }.items():
        assert main(["animate", str(wav), "-o", str(tmp_path / f"{name}.csv"), *extra]) == 0
        runs[name] = read_coefficients(tmp_path / f"{name}.csv")
    smile = BLENDSHAPE_NAMES.index("mouthSmileLeft")
    jaw = BLENDSHAPE_NAMES.index("jawOpen")
    np.testing.assert_array_equal(runs["a"].values, runs["b"].values)  # a seed repeats
    assert not np.array_equal(runs["a"].values, runs["c"].values)
    assert runs["a"].values[-1, smile] > runs["none"].values[-1, smile] + 0.3  # happy=0.6
    assert runs["a"].head_pose is not None and np.std(runs["a"].head_pose[:, 0]) > 0
    assert runs["none"].head_pose is None or not runs["none"].head_pose.any()
    np.testing.assert_array_equal(
        runs["a"].values[:, jaw], runs["none"].values[:, jaw]
    )  # speech keeps the jaw


def test_animate_behaviour_errors(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from facekit.cli import main

    wav = _speech_wav(tmp_path / "s.wav", 1.0)
    assert main(["animate", str(wav), "-o", str(tmp_path / "o.csv"), "--emotion", "glad"]) == 1
    assert "unknown emotion 'glad'; valid choices: neutral, happy" in capsys.readouterr().err
    timeline = tmp_path / "t.json"
    timeline.write_text('[{"time": 1, "emotion": "sad"}, {"time": 0.5, "emotion": "happy"}]')
    out = tmp_path / "o.csv"
    assert main(["animate", str(wav), "-o", str(out), "--emotion-timeline", str(timeline)]) == 1
    assert "not sorted" in capsys.readouterr().err and not out.exists()


def test_play_and_view_with_behaviour(tiny_spec, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    import numpy as np

    from facekit.cli import main
    from facekit.coefficients import CoefficientSequence, read_coefficients, write_coefficients
    from facekit.spec import save_spec

    robot = save_spec(tiny_spec, tmp_path / "robot")
    clip = write_coefficients(
        tmp_path / "clip.csv", CoefficientSequence.from_rate(np.zeros((50, 51)), 25.0)
    )
    twin = tmp_path / "twin.csv"
    args = ["play", str(clip), "--robot", str(robot), "--backend", "livelink", "--out", str(twin)]
    assert main([*args, "--behaviour", "default", "--seed", "1", "--quiet"]) == 0
    assert "no eyeball control points" in capsys.readouterr().err  # said once, on stderr
    played = read_coefficients(twin)
    assert played.head_pose is not None and np.abs(played.head_pose[:, 0]).max() > 0
    page = tmp_path / "view.html"
    assert (
        main(
            [
                "view",
                str(robot),
                "--coeffs",
                str(clip),
                "--html",
                str(page),
                "--behaviour",
                "default",
            ]
        )
        == 0
    )
    assert page.stat().st_size > 0
