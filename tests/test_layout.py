"""Designer layouts (YAML) parsed against the default face."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from facekit.design.layout import POINT_KEYS, TOP_KEYS, Layout, load_layout, parse_layout
from facekit.design.placement import (
    EYEBALL_ROTATION_DEG,
    HANDLE_ROTATION_DEG,
    HANDLE_TRANSLATION_MM,
    JAW_ROTATION_DEG,
    JAW_TRANSLATION_MM,
    PAPER_BUDGET,
)
from facekit.errors import LayoutError
from facekit.rig import FaceRig
from facekit.rig.mesh_graph import vertex_normals
from facekit.spec.control_points import CONTROL_POINT_GROUPS, normal_aligned_frame


def mouth_vertex(face: FaceRig) -> int:
    """A vertex of the mouth region on the subject's left."""
    candidates = np.nonzero((face.vertex_regions == "mouth") & (face.neutral[:, 0] > 0.01))[0]
    return int(candidates[0])


def one_point(face: FaceRig, **entry: Any) -> Layout:
    return parse_layout({"control_points": [entry]}, face)


def test_a_skin_handle_by_vertex(face: FaceRig) -> None:
    vertex = mouth_vertex(face)
    layout = one_point(face, name="corner", group="mouth", vertex=vertex)
    assert isinstance(layout, Layout) and layout.budget is None
    (point,) = layout.control_points
    assert (point.name, point.group, point.kind, point.vertex) == (
        "corner",
        "mouth",
        "skin",
        vertex,
    )
    np.testing.assert_array_equal(point.pivot, face.neutral[vertex])
    normal = vertex_normals(face.neutral, face.faces)[vertex]
    np.testing.assert_allclose(point.frame, normal_aligned_frame(normal), atol=1e-12)
    half = HANDLE_TRANSLATION_MM[1] / 2
    np.testing.assert_array_equal(point.translation_bounds_mm, [[-half, half]] * 3)
    np.testing.assert_array_equal(
        point.rotation_bounds_deg, [[-HANDLE_ROTATION_DEG, HANDLE_ROTATION_DEG]] * 3
    )


def test_a_skin_handle_by_position_snaps_to_the_nearest_vertex(face: FaceRig) -> None:
    vertex = mouth_vertex(face)
    position = (face.neutral[vertex] + [0.0003, -0.0002, 0.0001]).tolist()
    (point,) = one_point(face, name="corner", group="mouth", position=position).control_points
    assert point.vertex == vertex
    np.testing.assert_array_equal(point.pivot, face.neutral[vertex])
    # integers are numbers too
    (origin,) = one_point(face, name="o", group="brow", position=[0, 0, 1]).control_points
    assert origin.vertex == int(np.argmin(np.linalg.norm(face.neutral - [0, 0, 1], axis=1)))


def test_a_jaw_by_pivot(face: FaceRig) -> None:
    (jaw,) = one_point(face, name="jaw", group="jaw", pivot=[0.0, -0.025, -0.038]).control_points
    assert (jaw.kind, jaw.vertex) == ("joint", -1)
    np.testing.assert_array_equal(jaw.pivot, [0.0, -0.025, -0.038])
    np.testing.assert_array_equal(jaw.frame, np.eye(3))
    np.testing.assert_array_equal(jaw.rotation_bounds_deg, JAW_ROTATION_DEG)
    np.testing.assert_array_equal(
        jaw.translation_bounds_mm, [[-JAW_TRANSLATION_MM, JAW_TRANSLATION_MM]] * 3
    )


def test_an_eyeball_and_a_frame(face: FaceRig) -> None:
    frame = {"x_axis": [0, 0, -1], "y_axis": [0, 1, 0], "z_axis": [1, 0, 0]}
    (eye,) = one_point(face, name="eyeball_left", group="eyeball", pivot=[0.026, 0.025, 0.069],
                       frame=frame).control_points  # fmt: skip
    assert eye.kind == "joint"
    np.testing.assert_array_equal(eye.frame, [[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    np.testing.assert_array_equal(eye.translation_bounds_mm, 0.0)
    np.testing.assert_array_equal(
        eye.rotation_bounds_deg[0], [-EYEBALL_ROTATION_DEG, EYEBALL_ROTATION_DEG]
    )


@pytest.mark.parametrize("value", [12, -12, 12.0])
def test_symmetric_number_bounds(face: FaceRig, value: float) -> None:
    (point,) = one_point(face, name="c", group="mouth", vertex=mouth_vertex(face),
                         translation_bounds_mm=value, rotation_bounds_deg=value / 2).control_points  # fmt: skip
    np.testing.assert_array_equal(point.translation_bounds_mm, [[-12.0, 12.0]] * 3)
    np.testing.assert_array_equal(point.rotation_bounds_deg, [[-6.0, 6.0]] * 3)


def test_per_axis_bounds_keep_defaults_for_missing_axes(face: FaceRig) -> None:
    (point,) = one_point(
        face, name="c", group="mouth", vertex=mouth_vertex(face),
        translation_bounds_mm={"x": [-5, 5], "z": [-2, 3.5]},
        rotation_bounds_deg={"x": [-20, 20], "y": [0, 10], "z": [-10, 0]},
    ).control_points  # fmt: skip
    half = HANDLE_TRANSLATION_MM[1] / 2
    np.testing.assert_array_equal(point.translation_bounds_mm, [[-5, 5], [-half, half], [-2, 3.5]])
    np.testing.assert_array_equal(point.rotation_bounds_deg, [[-20, 20], [0, 10], [-10, 0]])
    np.testing.assert_allclose(point.pose_bounds[5], [-0.002, 0.0035])


def test_a_full_layout_with_budget(face: FaceRig, tmp_path: Path) -> None:
    text = f"""
budget: {{brow: 4, eyelid: 4, eyeball: 2, nose: 2, cheek: 2, mouth: 6, jaw: 1}}
control_points:
  - name: mouth_corner_left
    group: mouth
    vertex: {mouth_vertex(face)}
    translation_bounds_mm: 12
    rotation_bounds_deg: {{x: [-20, 20], y: [-20, 20], z: [-10, 10]}}
  - name: jaw
    group: jaw
    pivot: [0.0, -0.025, -0.038]
    frame: {{x_axis: [1, 0, 0], y_axis: [0, 1, 0], z_axis: [0, 0, 1]}}
"""
    path = tmp_path / "layout.yaml"
    path.write_text(text, encoding="utf-8")
    layout = load_layout(path, face)
    assert layout.budget == PAPER_BUDGET
    assert [p.name for p in layout.control_points] == ["mouth_corner_left", "jaw"]
    assert parse_layout({}, face) == Layout((), None)
    assert parse_layout({"budget": {"mouth": 2}}, face).budget == {
        g: (2 if g == "mouth" else 0) for g in CONTROL_POINT_GROUPS
    }


# --- errors ---------------------------------------------------------------------------------


def test_unknown_top_level_keys(face: FaceRig) -> None:
    with pytest.raises(LayoutError, match=r"unknown keys \['points'\]") as info:
        parse_layout({"points": []}, face, source="my.yaml")
    assert str(info.value).startswith("my.yaml: ")
    assert ", ".join(TOP_KEYS) in str(info.value)


def test_unknown_point_keys(face: FaceRig) -> None:
    with pytest.raises(
        LayoutError, match=r"control_points\[0\]: unknown keys \['radius'\]"
    ) as info:
        one_point(face, name="c", group="mouth", vertex=1, radius=3)
    assert ", ".join(POINT_KEYS) in str(info.value)


def test_unknown_group(face: FaceRig) -> None:
    with pytest.raises(LayoutError, match="unknown group 'lips'") as info:
        one_point(face, name="c", group="lips", vertex=1)
    assert ", ".join(CONTROL_POINT_GROUPS) in str(info.value)


@pytest.mark.parametrize(
    ("entry", "match"),
    [
        ({"name": "c", "group": "mouth"}, "a skin handle needs 'vertex' or 'position'"),
        ({"name": "jaw", "group": "jaw"}, r"a joint needs a 'pivot' \[m\]"),
        ({"name": "eye", "group": "eyeball", "vertex": 3}, "a joint needs a 'pivot'"),
        ({"name": "c", "group": "mouth", "vertex": 10**6}, r"vertex index in 0\.\.3424"),
        ({"name": "c", "group": "mouth", "vertex": -1}, r"vertex index in 0\.\.3424"),
        ({"name": "c", "group": "mouth", "vertex": 2.5}, "vertex index"),
        ({"name": "c", "group": "mouth", "vertex": "12"}, "vertex index"),
        ({"name": "c", "group": "mouth", "vertex": True}, "vertex index"),
        ({"name": "c", "group": "mouth", "position": [0.0, 0.1]}, "position: must be a list of 3"),
        ({"name": "jaw", "group": "jaw", "pivot": [0, True, 0]}, r"pivot\[1\]: must be a finite number"),
        ({"name": "jaw", "group": "jaw", "pivot": "origin"}, "pivot: must be a list of 3"),
        ({"name": "c", "group": "mouth", "position": [0.0, float("nan"), 0.1]},
         r"position\[1\]: must be a finite number, got nan"),
        ({"name": "jaw", "group": "jaw", "pivot": [0.0, float("inf"), 0.0]},
         r"pivot\[1\]: must be a finite number, got inf"),
        ({"group": "mouth", "vertex": 1}, r"missing keys \['name'\]"),
        ({"name": 7, "group": "mouth", "vertex": 1}, r"control_points\[0\]\.name: must be a string"),
        ({"name": "c", "group": 3, "vertex": 1}, r"control_points\[0\]\.group: unknown group 3"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": {"x": [1, 5]}},
         "must contain 0"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": {"w": [-1, 1]}},
         r"unknown axes \['w'\]; valid: x, y, z"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": {"x": [-1, 1, 2]}},
         r"translation_bounds_mm\.x: must be \[lower, upper\]"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": {"x": [-1, True]}},
         r"translation_bounds_mm\.x: must be \[lower, upper\]"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": [-1, 1]},
         "must be a number or"),
        ({"name": "c", "group": "mouth", "vertex": 1, "translation_bounds_mm": 150},
         r"within \+-100 mm"),
        ({"name": "c", "group": "mouth", "vertex": 1, "rotation_bounds_deg": 95},
         r"within \+-90 deg"),
        ({"name": "c", "group": "mouth", "vertex": 1, "rotation_bounds_deg": {"z": [-100, 0]}},
         r"within \+-90 deg"),
        ({"name": "jaw", "group": "jaw", "pivot": [0, 0, 0], "frame": {"x_axis": [1, 0, 0]}},
         "frame: must have exactly x_axis, y_axis, z_axis"),
        ({"name": "jaw", "group": "jaw", "pivot": [0, 0, 0],
          "frame": {"x_axis": [1, 0, 0], "y_axis": [1, 0, 0], "z_axis": [0, 0, 1]}}, "orthonormal"),
        ({"name": "jaw", "group": "jaw", "pivot": [0, 0, 0],
          "frame": {"x_axis": [0, 1, 0], "y_axis": [1, 0, 0], "z_axis": [0, 0, 1]}}, "right-handed"),
    ],
)  # fmt: skip
def test_invalid_points(face: FaceRig, entry: dict[str, Any], match: str) -> None:
    with pytest.raises(LayoutError, match=match) as info:
        parse_layout({"control_points": [entry]}, face, source="face.yaml")
    assert str(info.value).startswith("face.yaml: field control_points[0]")


def test_an_unknown_kind_lists_the_valid_kinds(face: FaceRig) -> None:
    with pytest.raises(LayoutError, match=r"field control_points\[0\]: .*skin, joint"):
        one_point(face, name="c", group="mouth", kind="tendon", pivot=[0, 0, 0])


def test_duplicate_names(face: FaceRig) -> None:
    entry = {"name": "c", "group": "mouth", "vertex": mouth_vertex(face)}
    with pytest.raises(LayoutError, match=r"names must be unique; repeated: \['c'\]"):
        parse_layout(
            {"control_points": [entry, {"name": "d", "group": "brow", "vertex": 1}, entry]}, face
        )


@pytest.mark.parametrize(
    ("document", "match"),
    [
        ([1, 2], "a layout must be a mapping with keys budget, control_points"),
        ("text", "a layout must be a mapping"),
        (None, "a layout must be a mapping"),
        ({"control_points": {"name": "c"}}, "control_points: must be a list"),
        ({"control_points": ["c"]}, r"control_points\[0\]: must be a mapping"),
        ({"budget": {"mouth": "two"}}, "field budget: must map groups to integers"),
        ({"budget": {"mouth": True}}, "field budget: must map groups to integers"),
        ({"budget": [1, 2]}, "field budget: must map groups to integers"),
        ({"budget": {"lips": 2}}, r"field budget: unknown control-point groups \['lips'\]"),
        ({"budget": {"jaw": 2}}, "field budget: .*at most 1 jaw joint"),
    ],
)
def test_invalid_documents(face: FaceRig, document: Any, match: str) -> None:
    with pytest.raises(LayoutError, match=match):
        parse_layout(document, face)


def test_invalid_yaml_file(face: FaceRig, tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("control_points:\n  - name: [unclosed\n", encoding="utf-8")
    with pytest.raises(LayoutError, match=r"broken\.yaml: not valid YAML"):
        load_layout(path, face)
    empty = tmp_path / "empty.yaml"
    empty.write_text("", encoding="utf-8")
    with pytest.raises(LayoutError, match=r"empty\.yaml: a layout must be a mapping"):
        load_layout(empty, face)


def test_unreadable_files(face: FaceRig, tmp_path: Path) -> None:
    with pytest.raises(LayoutError, match=r"cannot read layout .*missing\.yaml"):
        load_layout(tmp_path / "missing.yaml", face)
    with pytest.raises(LayoutError, match="cannot read layout"):
        load_layout(tmp_path, face)  # a folder
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00bad")
    with pytest.raises(LayoutError, match=r"binary\.yaml: not UTF-8 text"):
        load_layout(binary, face)
