"""Motion-space validation: per-shape errors, region medians, the report and its JSON."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from facekit.design.validation import (
    MotionSpaceReport,
    ShapeError,
    motion_space_report,
    shape_errors,
)
from facekit.errors import DesignError

NAMES = ("jawOpen", "mouthSmileLeft", "mouthClose", "browInnerUp")
MM = 1e-3


def arrays() -> tuple[np.ndarray, np.ndarray]:
    """Hand-made targets and reached displacements (4 shapes, 4 vertices) [m]."""
    target = np.zeros((4, 4, 3))
    reached = np.zeros((4, 4, 3))
    # jawOpen: vertices 0 and 1 move (3 and 4 mm); vertex 2 by 0.1 mm, under the threshold
    target[0, 0] = [3 * MM, 0, 0]
    target[0, 1] = [0, 4 * MM, 0]
    target[0, 2] = [0, 0, 0.1 * MM]
    reached[0, 0] = [2 * MM, 0, 0]  # 1 mm off
    reached[0, 1] = [0, 4 * MM, 2 * MM]  # 2 mm off
    reached[0, 2] = [0, 0, 10 * MM]  # far off, but not a moved vertex
    # mouthSmileLeft: the target moves nothing, so every vertex counts
    reached[1, 3] = [0, 2 * MM, 0]
    # mouthClose: exact
    target[2, 3] = [0, -5 * MM, 0]
    reached[2, 3] = [0, -5 * MM, 0]
    # browInnerUp: half way
    target[3, 2] = [0, 0, 2 * MM]
    reached[3, 2] = [0, 0, 1 * MM]
    return reached, target


def test_shape_errors_by_hand() -> None:
    reached, target = arrays()
    errors = shape_errors(NAMES, reached, target)
    assert [e.name for e in errors] == list(NAMES)
    assert [e.region for e in errors] == ["jaw", "mouth", "mouth", "brow"]
    jaw, smile, close, brow = errors
    assert isinstance(jaw, ShapeError)
    assert jaw.moved_vertices == 2
    assert jaw.rms_mm == pytest.approx(np.sqrt((1 + 4) / 2))
    assert jaw.target_rms_mm == pytest.approx(np.sqrt((9 + 16) / 2))
    assert jaw.relative == pytest.approx(np.sqrt(5 / 25))
    assert smile.moved_vertices == 4
    assert smile.rms_mm == pytest.approx(np.sqrt(4 / 4))
    assert smile.target_rms_mm == 0.0 and smile.relative == 0.0
    assert close.rms_mm == 0.0 and close.relative == 0.0 and close.moved_vertices == 1
    assert brow.rms_mm == pytest.approx(1.0) and brow.relative == pytest.approx(0.5)


def test_moved_threshold_is_an_argument() -> None:
    reached, target = arrays()
    jaw = shape_errors(NAMES, reached, target, moved_threshold=0.05 * MM)[0]
    assert jaw.moved_vertices == 3
    vertex_2_error = 9.9
    assert jaw.rms_mm == pytest.approx(np.sqrt((1 + 4 + vertex_2_error**2) / 3))


def test_report_regions_and_overall() -> None:
    reached, target = arrays()
    report = motion_space_report(
        NAMES, reached, target, control_points=21, actuators=30, seconds=12.5
    )
    assert isinstance(report, MotionSpaceReport)
    assert list(report.regions) == ["brow", "mouth", "jaw"]  # REGIONS order, only those present
    assert report.regions["jaw"]["median_mm"] == pytest.approx(np.sqrt(2.5))
    assert report.regions["mouth"]["count"] == 2
    assert report.regions["mouth"]["median_mm"] == pytest.approx((1.0 + 0.0) / 2)
    assert report.regions["mouth"]["median_relative"] == pytest.approx(0.0)
    assert report.regions["brow"]["median_relative"] == pytest.approx(0.5)
    expected = np.linalg.norm(reached - target) / np.linalg.norm(target)
    assert report.relative_error == pytest.approx(expected)
    assert (report.control_points, report.actuators, report.seconds) == (21, 30, 12.5)


def test_a_perfect_and_an_empty_design() -> None:
    _, target = arrays()
    perfect = motion_space_report(NAMES, target.copy(), target, 1, 1, 0.0)
    assert perfect.relative_error == 0.0
    assert all(s.rms_mm == 0.0 for s in perfect.shapes)
    still = np.zeros_like(target)
    nothing = motion_space_report(NAMES, still, still, 1, 1, 0.0)
    assert nothing.relative_error == 0.0
    lazy = motion_space_report(NAMES, still, target, 1, 1, 0.0)
    assert lazy.relative_error == pytest.approx(1.0)
    assert lazy.shapes[0].relative == pytest.approx(1.0)


def test_to_dict_and_json_round_trip(tmp_path: Path) -> None:
    reached, target = arrays()
    report = motion_space_report(NAMES, reached, target, 21, 30, 3.25)
    data = report.to_dict()
    assert list(data) == ["blendshapes", "regions", "relative_error", "control_points",
                          "actuators", "seconds"]  # fmt: skip
    assert list(data["blendshapes"]) == list(NAMES)
    assert set(data["blendshapes"]["jawOpen"]) == {
        "region", "rms_mm", "relative", "target_rms_mm", "moved_vertices"
    }  # fmt: skip
    path = tmp_path / "report.json"
    report.write_json(path)
    text = path.read_text(encoding="utf-8")
    assert text.endswith("\n")
    assert json.loads(text) == json.loads(json.dumps(data))
    loaded = json.loads(text)
    assert loaded["blendshapes"]["browInnerUp"]["relative"] == pytest.approx(0.5)
    assert loaded["regions"]["mouth"]["count"] == 2
    assert loaded["seconds"] == 3.25


def test_table_text() -> None:
    reached, target = arrays()
    table = motion_space_report(NAMES, reached, target, 21, 30, 3.25).table()
    lines = table.splitlines()
    assert lines[0].split() == ["region", "shapes", "median", "mm", "median", "rel"]
    assert [line.split()[0] for line in lines[1:4]] == ["brow", "mouth", "jaw"]
    assert lines[3].split() == ["jaw", "1", f"{np.sqrt(2.5):.3f}", f"{np.sqrt(0.2):.3f}"]
    assert lines[-1] == (
        f"overall relative error {np.linalg.norm(reached - target) / np.linalg.norm(target):.3f}; "
        "21 control points, 30 actuators; 3.2 s"
    )


def test_errors_by_region() -> None:
    reached, target = arrays()
    report = motion_space_report(NAMES, reached, target, 21, 30, 0.0)
    by_mm = report.errors_by_region()
    assert set(by_mm) == {"jaw", "mouth", "brow"}
    assert by_mm["mouth"] == pytest.approx([1.0, 0.0])
    assert report.errors_by_region(relative=True)["brow"] == pytest.approx([0.5])


@pytest.mark.parametrize(
    ("reached_shape", "target_shape"),
    [((4, 4, 3), (4, 5, 3)), ((3, 4, 3), (3, 4, 3)), ((4, 4, 3), (4, 4, 2))],
)
def test_shape_mismatch_is_a_design_error(
    reached_shape: tuple[int, ...], target_shape: tuple[int, ...]
) -> None:
    with pytest.raises(DesignError, match=r"must both be \(4, U, 3\)"):
        shape_errors(NAMES, np.zeros(reached_shape), np.zeros(target_shape))
    with pytest.raises(DesignError, match=r"must both be \(4, U, 3\)"):
        motion_space_report(NAMES, np.zeros(reached_shape), np.zeros(target_shape), 1, 1, 0.0)
