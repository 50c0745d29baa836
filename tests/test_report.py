"""The design report: worst shapes explained, report.json, and the HTML heat maps."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from facekit.design.optimise import DesignResult, design_robot
from facekit.design.options import DesignOptions
from facekit.design.report import CAUSES, explain_design
from facekit.rig import load_default_face
from facekit.viz.design_report import front_view, save_design


@pytest.fixture(scope="module")
def result() -> DesignResult:
    fewest = DesignOptions(pose_rounds=1, command_rounds=1, gauss_newton_steps=1)
    return design_robot(load_default_face(), fewest, name="quick")


def test_worst_shapes_are_explained(result: DesignResult) -> None:
    spec, report = result.spec, result.report
    assert result.free_pose_relative.shape == (len(spec.blendshape_names),)
    explained = explain_design(spec, report, result.free_pose_relative, count=4)
    assert len(explained) == 4
    relative = [e.relative for e in explained]
    assert relative == sorted(relative, reverse=True)
    assert relative[0] == max(s.relative for s in report.shapes)
    for e in explained:
        assert e.cause in CAUSES and e.name in e.text
        miss = np.linalg.norm(spec.blendshapes - spec.target_blendshapes, axis=2)
        b = spec.blendshape_names.index(e.name)
        assert e.miss_mm[0] == pytest.approx(miss[b].max() * 1e3)
        assert e.control_point in {p.name for p in spec.control_points}


def test_unskinned_vertices_are_named(result: DesignResult) -> None:
    import dataclasses

    spec = dataclasses.replace(result.spec, weights=np.zeros_like(result.spec.weights))
    (worst,) = explain_design(spec, result.report, result.free_pose_relative, count=1)
    assert worst.cause == "unskinned" and worst.control_point == ""


def test_save_design_writes_the_report_and_the_page(result: DesignResult, tmp_path: Path) -> None:
    files = save_design(result, tmp_path / "quick", html=True)
    assert "report.html" in files
    document = json.loads((tmp_path / "quick" / "report.json").read_text())
    assert document["worst_shapes"] and document["notes"][0].startswith("frame detected")
    assert "free_pose_relative" in document["blendshapes"]["jawOpen"]
    page = (tmp_path / "quick" / "report.html").read_text()
    assert page.count("data:image/png;base64,") == len(result.spec.blendshape_names)
    assert "Worst shapes" in page
    # the front view looks along forward: +Z toward the viewer for the default face
    np.testing.assert_allclose(front_view(result.spec), result.spec.neutral, atol=1e-12)
