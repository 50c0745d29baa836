"""The ``facekit`` dispatcher and every subcommand's command-line errors (exit status 2).

The option lists are read from each subcommand's own parser, so an option added later is
covered without editing this file.
"""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

from facekit.cli import SUBCOMMANDS, build_parser, main

COMMANDS = sorted(SUBCOMMANDS)


def command_parser(name: str) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=f"facekit {name}")
    importlib.import_module(SUBCOMMANDS[name][0]).add_arguments(parser)
    return parser


def options_of(kind: str) -> list[tuple[str, str, int]]:
    """(command, option, number of values) for every option taking an int or float
    (``kind="number"``) or one of fixed choices (``kind="choice"``)."""
    found = []
    for name in COMMANDS:
        for action in command_parser(name)._actions:
            if not action.option_strings:
                continue
            wanted = action.type in (int, float) if kind == "number" else action.choices is not None
            if wanted:
                count = action.nargs if isinstance(action.nargs, int) else 1
                found.append((name, action.option_strings[-1], count))
    return found


def test_no_command_prints_the_usage_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: facekit")
    assert "no command given; valid: " + ", ".join(SUBCOMMANDS) in err


@pytest.mark.parametrize("command", ["bogus", "Play", "--verbose", "-x"])
def test_unknown_command_names_the_valid_ones(
    command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command, "clip.csv"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert f"unknown command {command!r}; valid: {', '.join(SUBCOMMANDS)}" in captured.err


@pytest.mark.parametrize("flag", ["-h", "--help"])
def test_top_level_help_lists_every_command(flag: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([flag]) == 0
    out = capsys.readouterr().out
    for name, (_module, help_text) in SUBCOMMANDS.items():
        assert name in out and help_text in out
    assert build_parser().prog == "facekit"


@pytest.mark.parametrize("command", COMMANDS)
def test_each_command_help_exits_0(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([command, "--help"]) == 0
    assert capsys.readouterr().out.startswith(f"usage: facekit {command}")


def required_arguments(name: str) -> list[str]:
    """Placeholder values for a command's required arguments (positionals and options)."""
    args: list[str] = []
    for action in command_parser(name)._actions:
        if action.required:
            args += [action.option_strings[-1], "x"] if action.option_strings else ["x"]
    return args


@pytest.mark.parametrize("command", COMMANDS)
def test_unknown_option_is_a_usage_error(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([command, *required_arguments(command), "--no-such-option", "7"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"usage: facekit {command}")
    assert "unrecognized arguments: --no-such-option" in err
    assert "Traceback" not in err


REQUIRED = [
    (name, [a.dest for a in command_parser(name)._actions if a.required])
    for name in COMMANDS
    if any(a.required for a in command_parser(name)._actions)
]


@pytest.mark.parametrize(("command", "required"), REQUIRED, ids=[r[0] for r in REQUIRED])
def test_missing_required_arguments_are_named(
    command: str, required: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command]) == 2
    err = capsys.readouterr().err
    assert f"facekit {command}: error: the following arguments are required" in err
    for dest in required:
        assert dest.replace("_", "-") in err or dest in err, dest


def test_required_arguments_were_found() -> None:
    commands = {name for name, _ in REQUIRED}
    # the commands that cannot run without naming their input (animate may read a microphone)
    assert {"design", "simulate", "play", "calibrate", "train", "render"} <= commands


@pytest.mark.parametrize(("command", "option", "count"), options_of("number"))
def test_a_number_option_refuses_text(
    command: str, option: str, count: int, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command, option, *["many"] * count]) == 2
    err = capsys.readouterr().err
    assert f"argument {option}" in err and "value: 'many'" in err


@pytest.mark.parametrize(("command", "option", "count"), options_of("choice"))
def test_a_choice_option_lists_its_choices(
    command: str, option: str, count: int, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command, option, *["bogus"] * count]) == 2
    err = capsys.readouterr().err
    assert f"argument {option}: invalid choice: 'bogus' (choose from" in err


def test_the_option_lists_are_not_empty() -> None:
    numbers = {(c, o) for c, o, _ in options_of("number")}
    choices = {(c, o) for c, o, _ in options_of("choice")}
    assert ("play", "--baud") in numbers and ("train", "--epochs") in numbers
    assert ("play", "--backend") in choices and ("train", "--frontend") in choices


def test_the_console_script_exits_with_the_status(tmp_path: Path) -> None:
    for args, status in (([], 2), (["bogus"], 2), (["play"], 2), (["--help"], 0)):
        result = subprocess.run(
            [sys.executable, "-m", "facekit.cli", *args],
            capture_output=True, text=True, timeout=120, check=False, cwd=tmp_path,
        )  # fmt: skip
        assert result.returncode == status, (args, result.stderr)
        assert "Traceback" not in result.stderr


# --- facekit train, called badly -------------------------------------------------------------


def test_train_without_an_output_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", str(tmp_path)]) == 2
    assert "the following arguments are required: -o/--output" in capsys.readouterr().err


def test_train_on_a_missing_or_empty_folder_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    assert main(["train", str(tmp_path / "nothing"), "-o", str(run)]) == 1
    err = capsys.readouterr().err
    assert f"training data folder {tmp_path / 'nothing'} does not exist" in err
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["train", str(empty), "-o", str(run)]) == 1
    err = capsys.readouterr().err
    assert "no training pairs in" in err and "<stem>.wav" in err
    assert "Traceback" not in err


def test_train_bad_mouth_vertices_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import numpy as np
    import soundfile

    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.coefficients import CoefficientSequence, write_coefficients

    data = tmp_path / "pairs"
    data.mkdir()
    rate = 16000
    t = np.arange(rate) / rate
    soundfile.write(data / "a.wav", 0.1 * np.sin(2 * np.pi * 220 * t), rate)
    values = np.zeros((25, len(BLENDSHAPE_NAMES)))
    write_coefficients(data / "a.take.csv", CoefficientSequence.from_rate(values, 25.0))
    mouth = tmp_path / "mouth.json"
    mouth.write_text("{not json")
    args = ["train", str(data), "-o", str(tmp_path / "run"), "--frontend", "mel"]
    assert main([*args, "--mouth-vertices", str(mouth), "--epochs", "1"]) == 1
    err = capsys.readouterr().err
    assert f"{mouth} is not a JSON list of vertex indices" in err
