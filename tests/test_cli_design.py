"""``facekit design`` on the command line: outputs, report, and bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from facekit.cli import main
from facekit.spec import load_spec

FACE = Path(__file__).resolve().parents[1] / "meshes" / "default_face"


@pytest.mark.slow
def test_design_writes_spec_report_and_plots(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], reuse_default_design: list[str]
) -> None:
    out = tmp_path / "designs" / "robot"
    assert main(["design", str(FACE), "--out", str(out), "--quality", "draft", "--quiet"]) == 0
    assert reuse_default_design == ["robot"]  # the session's draft design, not a new one
    printed = capsys.readouterr().out
    assert "median mm" in printed and "overall relative error" in printed
    for name in (
        "robot.yaml",
        "robot.npz",
        "report.json",
        "motion_space_mm.png",
        "motion_space_relative.png",
    ):
        assert (out / name).is_file(), name
    report = json.loads((out / "report.json").read_text())
    assert set(report) >= {
        "blendshapes",
        "regions",
        "relative_error",
        "control_points",
        "actuators",
        "seconds",
    }
    assert set(report["regions"]) == {"eye", "brow", "nose", "cheek", "mouth", "jaw"}
    assert report["control_points"] == 21 and report["actuators"] <= 31
    spec = load_spec(out)
    assert spec.name == "robot" and len(spec.blendshape_names) == 51
    assert sorted(p.name for p in out.parent.iterdir()) == ["robot"], (
        "no staging folder left behind"
    )


def test_out_that_is_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "file"
    target.write_text("x")
    assert main(["design", str(FACE), "--out", str(target), "--quiet"]) == 1
    assert "exists and is not a folder" in capsys.readouterr().err


def test_bad_layout_writes_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    layout = tmp_path / "layout.yaml"
    layout.write_text("control_points:\n  - name: x\n    group: ear\n    vertex: 1\n")
    out = tmp_path / "out"
    assert main(["design", str(FACE), "--out", str(out), "--layout", str(layout), "--quiet"]) == 1
    assert "unknown group 'ear'" in capsys.readouterr().err
    assert not out.exists()


def test_missing_rig(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["design", str(tmp_path / "nothing"), "--out", str(tmp_path / "o"), "--quiet"]) == 1
    assert "facekit design: error:" in capsys.readouterr().err


def test_too_few_control_points(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        main(
            ["design", str(FACE), "--out", str(tmp_path / "o"), "--control-points", "2", "--quiet"]
        )
        == 1
    )
    assert "at least 3" in capsys.readouterr().err


def test_unmoved_weight_outside_its_range(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    assert main(["design", str(FACE), "--out", str(out), "--unmoved-weight", "2", "--quiet"]) == 1
    error = capsys.readouterr().err
    assert "unmoved_weight" in error and "in [0, 1]" in error
    assert not out.exists()


@pytest.fixture
def seen(monkeypatch: pytest.MonkeyPatch) -> list[object]:
    """The options ``facekit design`` hands the optimiser, which stops there."""
    import facekit.design.optimise as optimise

    options_seen: list[object] = []

    def stop(rig, options, *args, **kwargs):  # type: ignore[no-untyped-def]
        options_seen.append(options)
        raise optimise.DesignError("stopped here")

    monkeypatch.setattr(optimise, "design_robot", stop)
    return options_seen


def test_unmoved_weight_reaches_the_optimiser(tmp_path: Path, seen) -> None:  # type: ignore[no-untyped-def]
    import facekit.design.optimise as optimise

    out = tmp_path / "o"
    assert main(["design", str(FACE), "--out", str(out), "--unmoved-weight", "0.1", "--quiet"]) == 1
    assert seen[0].unmoved_weight == 0.1
    assert seen[0].unmoved_floor == optimise.DesignOptions().unmoved_floor
    assert seen[0].shape_floor_mm == optimise.DesignOptions().shape_floor_mm
    arguments = ["--unmoved-weight", "0.3", "--unmoved-floor", "0.3", "--quiet"]
    assert main(["design", str(FACE), "--out", str(out), *arguments]) == 1
    assert (seen[1].unmoved_weight, seen[1].unmoved_floor) == (0.3, 0.3)
    assert main(["design", str(FACE), "--out", str(out), "--shape-floor-mm", "6", "--quiet"]) == 1
    assert seen[2].shape_floor_mm == 6.0


def test_region_options_reach_the_optimiser(tmp_path: Path, seen) -> None:  # type: ignore[no-untyped-def]

    out = tmp_path / "o"
    arguments = ["--region-emphasis", "brow=3", "--region-emphasis", "nose=1", "--quiet"]
    assert main(["design", str(FACE), "--out", str(out), *arguments]) == 1
    # Only the regions named: the optimiser derives the others from the rig (one home).
    assert seen[0].region_emphasis == {"brow": 3.0, "nose": 1.0}
    assert seen[0].region_goal == 0.2 and seen[0].far_skin_mm is None, "derived from the rig"
    arguments = ["--region-goal", "0", "--far-skin-mm", "10", "40", "--quiet"]
    assert main(["design", str(FACE), "--out", str(out), *arguments]) == 1
    assert seen[1].region_goal is None and seen[1].far_skin_mm == (10.0, 40.0)
    assert seen[1].region_emphasis is None, "derived from the rig by the optimiser"


@pytest.mark.parametrize("item", ["forehead=2", "brow=0", "brow", "brow=much", "brow=inf"])
def test_bad_region_emphasis_is_named(
    item: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    assert main(["design", str(FACE), "--out", str(out), "--region-emphasis", item, "--quiet"]) == 1
    error = capsys.readouterr().err
    assert item in error and "eye, brow, nose, cheek, mouth, jaw" in error and "FACTOR > 0" in error
    assert not out.exists()


def test_region_emphasis_items_parse_to_the_regions_named() -> None:
    from facekit.cli.design import parse_region_emphasis
    from facekit.errors import DesignError

    assert parse_region_emphasis([]) == {}
    assert parse_region_emphasis(["brow=3", "eye=0.5", "brow=2"]) == {"brow": 2.0, "eye": 0.5}
    with pytest.raises(DesignError, match=r"--region-emphasis 'eye=nan'.*FACTOR > 0"):
        parse_region_emphasis(["eye=nan"])


def test_far_skin_distances_out_of_order(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    assert (
        main(["design", str(FACE), "--out", str(out), "--far-skin-mm", "30", "15", "--quiet"]) == 1
    )
    assert "far_skin_mm" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("floor", ["0", "-2", "inf"])
def test_shape_floor_must_be_positive(
    floor: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    assert main(["design", str(FACE), "--out", str(out), "--shape-floor-mm", floor, "--quiet"]) == 1
    error = capsys.readouterr().err
    assert f"shape_floor_mm = {float(floor)!r} (must be a finite number > 0, or None)" in error
    assert "RuntimeWarning" not in error and "no blendshape" not in error
    assert not out.exists()


def test_out_that_would_overwrite_the_rig_is_refused_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], seen: list[object]
) -> None:
    import shutil

    rig = tmp_path / "rig"
    shutil.copytree(FACE, rig)
    for out in (rig, rig / "designs" / "mine"):  # the rig folder, or a folder inside it
        assert main(["design", str(rig), "--out", str(out), "--quiet"]) == 1
        assert "is inside the input folder" in capsys.readouterr().err
    assert not (rig / "robot.yaml").exists() and not (rig / "designs").exists()
    # a rig given as robot.npz in the output folder: the spec's robot.npz would replace it
    npz = tmp_path / "npz"
    npz.mkdir()
    (npz / "robot.npz").write_bytes(b"rig")
    assert main(["design", str(npz / "robot.npz"), "--out", str(npz), "--quiet"]) == 1
    assert "is also an input" in capsys.readouterr().err
    assert (npz / "robot.npz").read_bytes() == b"rig"
    assert seen == [], "refused before the design started"


def test_an_unwritable_out_is_refused_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], seen: list[object]
) -> None:
    import os

    if os.geteuid() == 0:
        locked = Path("/proc/facekit-design")  # not writable even for root
    else:
        folder = tmp_path / "locked"
        folder.mkdir(mode=0o500)
        locked = folder / "out"
    assert main(["design", str(FACE), "--out", str(locked), "--quiet"]) == 1
    assert "cannot write the design" in capsys.readouterr().err
    assert seen == []
