"""What facekit sees in a rig, and the bad rigs the design refuses or warns about before fitting."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.cli import main
from facekit.design.optimise import build_design_problem
from facekit.design.options import DesignOptions
from facekit.design.placement import scale_budget
from facekit.errors import DesignError
from facekit.rig import FaceRig, save_rig_obj_folder
from facekit.rig.edit import freeze_components, remove_components, swap_sides
from facekit.rig.inspection import inspect_rig
from facekit.rig.regions import label_vertex_regions

FACE = Path(__file__).resolve().parents[1] / "meshes" / "default_face"


def labelled(rig: FaceRig) -> FaceRig:
    return rig.with_regions(label_vertex_regions(rig))


def cube_rig() -> FaceRig:
    """A cube (8 vertices) with all 51 shapes, each a random few-mm push of its corners."""
    corners = np.array([[x, y, z] for x in (-0.1, 0.1) for y in (-0.1, 0.1) for z in (-0.1, 0.1)])
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])  # fmt: skip
    rng = np.random.default_rng(0)
    shapes = 0.005 * rng.standard_normal((len(BLENDSHAPE_NAMES), 8, 3))
    return FaceRig(corners, faces, BLENDSHAPE_NAMES, shapes, name="cube")


def test_the_default_face_is_ready(face: FaceRig) -> None:
    inspection = inspect_rig(face)
    assert not inspection.errors and not inspection.warnings
    assert [c.kind for c in inspection.components.components] == ["face", "eyeball", "eyeball"]
    blink = next(s for s in inspection.shapes if s.name == "eyeBlinkLeft")
    assert blink.region == "eye" and blink.peak_mm > 1.0 and blink.components == (0,)
    look = next(s for s in inspection.shapes if s.name == "eyeLookUpLeft")
    assert set(look.components) == {0, 1}  # lids and the left eyeball
    assert inspection.symmetry_mm < 0.1
    assert "ready to design" in inspection.text()
    assert json.loads(json.dumps(inspection.to_dict()))["frame"]["up"] == [0.0, 1.0, 0.0]


def test_a_cube_is_not_a_face() -> None:
    inspection = inspect_rig(cube_rig())
    assert any("does not look like a face" in e for e in inspection.errors)
    with pytest.raises(DesignError, match=r"cannot be designed for.*does not look like a face"):
        build_design_problem(labelled(cube_rig()))


def test_shapes_that_move_nothing_are_refused(face: FaceRig) -> None:
    still = FaceRig(face.neutral, face.faces, face.blendshape_names, 0 * face.displacements)
    with pytest.raises(DesignError, match="no blendshape moves any vertex"):
        build_design_problem(labelled(still))


def test_shapes_moving_only_a_separate_mesh_are_named(face: FaceRig) -> None:
    displacements = face.displacements.copy()
    blink = face.blendshape_names.index("eyeBlinkLeft")
    ball = inspect_rig(face).components.eyeballs("left")[0].vertices
    displacements[blink] = 0.0
    displacements[blink, ball] = 0.003
    rig = FaceRig(face.neutral, face.faces, face.blendshape_names, displacements)
    warnings = inspect_rig(rig).warnings
    assert any(w.startswith("eyeBlinkLeft move only separate meshes") for w in warnings)


def test_swapped_sides_and_missing_eyeballs_are_warned(face: FaceRig) -> None:
    warnings = inspect_rig(swap_sides(face)).warnings
    assert any("rename the shapes or mirror the mesh" in w for w in warnings)
    assert any(
        "no eyeball meshes" in w for w in inspect_rig(remove_components(face, "eyeball")).warnings
    )
    assert any(
        "static in every shape" in w
        for w in inspect_rig(freeze_components(face, "eyeball")).warnings
    )


def test_infeasible_budgets_are_refused_before_fitting(face: FaceRig) -> None:
    started = time.perf_counter()
    with pytest.raises(
        DesignError, match="31 actuators cannot drive 31 control points and the 3-servo neck"
    ):
        build_design_problem(face, DesignOptions(budget=scale_budget(31), max_actuators=31))
    assert time.perf_counter() - started < 5.0  # no placement, no fitting


def test_cli_inspect_prints_and_fails_on_a_cube(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["inspect", str(FACE)]) == 0
    out = capsys.readouterr().out
    assert "components (3)" in out and "left eyeball" in out and "ready to design" in out
    assert main(["inspect", str(FACE), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["vertices"] == 3425
    save_rig_obj_folder(cube_rig(), tmp_path / "cube")
    assert main(["inspect", str(tmp_path / "cube"), "--units", "m"]) == 1
    assert "does not look like a face" in capsys.readouterr().out


def test_cli_design_refuses_31_points_on_31_actuators(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    assert main(["design", str(FACE), "--out", str(out), "--control-points", "31", "--quiet"]) == 1
    assert "allow at least 34 actuators" in capsys.readouterr().err
    assert not out.exists()
