"""``facekit simulate``: resampling, streamed npz, flags, errors without partial output."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.cli import main
from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.errors import OutputError
from facekit.npz_stream import NpzStreamWriter
from facekit.runtime import SkinModel
from facekit.spec import save_spec


@pytest.fixture()
def robot(tiny_spec, tmp_path: Path) -> Path:
    return save_spec(tiny_spec, tmp_path / "robot") or tmp_path / "robot"


def _coefficients(path: Path, frames: int, rate: float, peak: float = 0.9) -> Path:
    t = np.arange(frames) / rate
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = peak * (0.5 + 0.5 * np.sin(2 * np.pi * t))
    values[:, BLENDSHAPE_NAMES.index("mouthSmileLeft")] = 0.3
    write_coefficients(path, CoefficientSequence.from_rate(values, rate))
    return path


def test_simulate_writes_resampled_streamed_npz(tiny_spec, robot: Path, tmp_path: Path) -> None:
    source = _coefficients(tmp_path / "in.csv", 100, 50.0)  # 50 Hz in, 25 Hz out
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--dynamics"]) == 0
    with np.load(out) as data:
        assert set(data.files) == {"time", "commands", "servo_commands", "vertices"}
        assert data["time"].shape == (50,)
        np.testing.assert_allclose(np.diff(data["time"]), 0.04)
        commands, vertices = data["commands"], data["vertices"]
        assert commands.shape == (50, 4) and vertices.shape == (50, 100, 3)
        assert vertices.dtype == np.float32
        limits = tiny_spec.command_limits
        assert np.all(commands >= limits[:, 0]) and np.all(commands <= limits[:, 1])
        skin = SkinModel.from_spec(tiny_spec).displacements(data["servo_commands"])
        np.testing.assert_allclose(vertices, tiny_spec.neutral + skin, atol=1e-7)
        assert np.abs(vertices - tiny_spec.neutral).max() > 1e-3  # the jaw moved
    assert not list(tmp_path.glob(".out.npz.*"))
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # like any file the user writes


def test_no_skin_and_smooth(robot: Path, tmp_path: Path) -> None:
    source = _coefficients(tmp_path / "in.csv", 30, 25.0)
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--no-skin", "--smooth"]) == 0
    with np.load(out) as data:
        assert "vertices" not in data.files and data["commands"].shape == (30, 4)


def test_out_of_range_coefficients_need_clip(robot: Path, tmp_path: Path, capsys) -> None:
    source = _coefficients(tmp_path / "in.csv", 30, 25.0, peak=3.0)
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(source), "-o", str(out)]) == 1
    error = capsys.readouterr().err
    assert "jawOpen = 1.5 at frame" in error and "--clip" in error and not out.exists()
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--clip"]) == 0
    assert "clipped" in capsys.readouterr().err


def test_filter_overshoot_is_clipped_with_one_line_unless_strict(
    robot: Path, tmp_path: Path, capsys
) -> None:
    source = _coefficients(tmp_path / "in.csv", 30, 25.0, peak=1.3)
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(source), "-o", str(out)]) == 0
    notes = [line for line in capsys.readouterr().err.splitlines() if "clipped" in line]
    assert len(notes) == 1 and "the worst, jawOpen = 1.29" in notes[0]
    with np.load(out) as data:
        assert data["commands"].shape == (30, 4)
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--strict"]) == 1
    assert "strict" in capsys.readouterr().err
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--strict", "--clip"]) == 2
    assert "not allowed with argument" in capsys.readouterr().err


def test_errors_are_reported_without_output(robot: Path, tmp_path: Path, capsys) -> None:
    source = _coefficients(tmp_path / "in.csv", 10, 25.0)
    before = source.read_bytes(), (robot / "robot.npz").read_bytes()
    assert main(["simulate", str(robot), str(source), "-o", str(source)]) == 1
    assert "is also an input" in capsys.readouterr().err
    assert main(["simulate", str(robot), str(source), "-o", str(robot / "robot.npz")]) == 1
    assert "inside the input folder" in capsys.readouterr().err
    assert (source.read_bytes(), (robot / "robot.npz").read_bytes()) == before
    assert main(["simulate", str(tmp_path / "nowhere"), str(source), "-o", "x.npz"]) == 1
    (tmp_path / "bad.csv").write_text("time,notAShape\n0,1\n")
    out = tmp_path / "o.npz"
    assert main(["simulate", str(robot), str(tmp_path / "bad.csv"), "-o", str(out)]) == 1
    assert not out.exists()


def test_stream_writer_round_trips_and_aborts(tmp_path: Path) -> None:
    path = tmp_path / "x.npz"
    data = np.arange(24, dtype=np.float32).reshape(4, 2, 3)
    with NpzStreamWriter(path) as archive:
        archive.write("small", np.arange(3))
        with archive.stream("big", data.shape, data.dtype) as member:
            member.write(data[:1])
            member.write(data[1:])
    with np.load(path) as loaded:
        np.testing.assert_array_equal(loaded["big"], data)
        np.testing.assert_array_equal(loaded["small"], np.arange(3))
    with (
        pytest.raises(OutputError, match="2 of 4 rows"),
        NpzStreamWriter(tmp_path / "y.npz") as archive,
        archive.stream("big", data.shape, data.dtype) as member,
    ):
        member.write(data[:2])
    assert not (tmp_path / "y.npz").exists() and not list(tmp_path.glob(".y.npz.*"))


def test_import_is_light() -> None:
    import subprocess
    import sys

    code = "import sys, facekit.cli.simulate; print(sorted(m for m in ('torch', 'matplotlib', 'scipy') if m in sys.modules))"
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "[]"


def test_head_pose_in_the_file_drives_the_neck(tiny_spec, robot: Path, tmp_path: Path) -> None:
    frames = 20
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    head = np.zeros((frames, 3))
    head[:, 0] = np.radians(6.0)  # yaw; neck.yaw turns 30 deg per unit command
    source = tmp_path / "head.csv"
    write_coefficients(source, CoefficientSequence.from_rate(values, 25.0, head_pose=head))
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(source), "-o", str(out), "--no-skin"]) == 0
    neck = tiny_spec.neck_actuator_indices[0]
    with np.load(out) as data:
        np.testing.assert_allclose(data["commands"][:, neck], 0.2)
        assert not np.any(data["commands"][:, tiny_spec.face_actuator_indices])
