"""B6DOF control points: validation, pose bounds, normal-aligned frames, stacking."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from facekit.design.placement import PAPER_BUDGET
from facekit.errors import FacekitError, InvalidChoiceError, LayoutError
from facekit.kinematics import exp_so3
from facekit.spec.control_points import (
    CONTROL_POINT_GROUPS,
    CONTROL_POINT_KINDS,
    GROUP_REGIONS,
    JOINT_GROUPS,
    ControlPoint,
    normal_aligned_frame,
    stack_control_points,
)


def handle(**overrides: Any) -> ControlPoint:
    arguments: dict[str, Any] = {
        "name": "mouth_corner_left", "group": "mouth", "kind": "skin",
        "pivot": [0.02, -0.04, 0.1], "frame": np.eye(3),
        "translation_bounds_mm": [[-5, 5], [-4, 6], [-3, 0]],
        "rotation_bounds_deg": [[-10, 10], [0, 20], [-30, 0]], "vertex": 7,
    }  # fmt: skip
    arguments.update(overrides)
    return ControlPoint(**arguments)


def test_a_valid_handle_converts_its_arrays() -> None:
    point = handle()
    assert point.pivot.dtype == np.float64 and point.pivot.shape == (3,)
    assert point.frame.shape == (3, 3)
    assert point.translation_bounds_mm.shape == (3, 2)
    assert point.rotation_bounds_deg.shape == (3, 2)
    assert point.vertex == 7 and isinstance(point.vertex, int)
    assert point.region == "mouth"


def test_groups_regions_and_budget_agree() -> None:
    assert tuple(GROUP_REGIONS) == CONTROL_POINT_GROUPS
    assert set(JOINT_GROUPS) <= set(CONTROL_POINT_GROUPS)
    assert set(PAPER_BUDGET) == set(CONTROL_POINT_GROUPS)
    assert sum(PAPER_BUDGET.values()) == 21
    assert GROUP_REGIONS["eyelid"] == GROUP_REGIONS["eyeball"] == "eye"
    assert CONTROL_POINT_KINDS == ("skin", "joint")


def test_pose_bounds_in_radians_and_metres() -> None:
    bounds = handle().pose_bounds
    assert bounds.shape == (6, 2)
    np.testing.assert_allclose(bounds[:3], np.radians([[-10, 10], [0, 20], [-30, 0]]))
    np.testing.assert_allclose(bounds[3:], [[-0.005, 0.005], [-0.004, 0.006], [-0.003, 0.0]])
    np.testing.assert_allclose(bounds[1], [0.0, np.pi / 9])


def test_a_joint_needs_no_vertex() -> None:
    jaw = handle(name="jaw", group="jaw", kind="joint", vertex=-1, pivot=[0, -0.03, -0.02])
    assert jaw.vertex == -1 and jaw.region == "jaw"


@pytest.mark.parametrize(
    ("field", "value", "valid"),
    [("group", "lips", CONTROL_POINT_GROUPS), ("kind", "tendon", CONTROL_POINT_KINDS)],
)
def test_bad_group_or_kind_lists_the_valid_choices(
    field: str, value: str, valid: tuple[str, ...]
) -> None:
    with pytest.raises(InvalidChoiceError, match=f"unknown {field} of control point") as info:
        handle(**{field: value})
    assert info.value.valid == valid
    message = str(info.value)
    assert "mouth_corner_left" in message and repr(value) in message
    assert ", ".join(valid) in message


@pytest.mark.parametrize(
    ("overrides", "match"),
    [
        ({"name": ""}, "non-empty string"),
        ({"pivot": [0.0, 0.0]}, "pivot must be 3 finite"),
        ({"pivot": [0.0, np.nan, 0.0]}, "pivot must be 3 finite"),
        ({"frame": np.eye(3) * 1.1}, "orthonormal"),
        ({"frame": np.eye(2)}, "orthonormal"),
        ({"frame": [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}, "orthonormal"),
        ({"frame": np.diag([1.0, 1.0, -1.0])}, "right-handed"),
        ({"frame": np.eye(3)[:, [1, 0, 2]]}, "right-handed"),
        ({"translation_bounds_mm": [[1, 5], [-1, 1], [-1, 1]]}, "must contain 0"),
        ({"translation_bounds_mm": [[-5, -1], [-1, 1], [-1, 1]]}, "must contain 0"),
        ({"rotation_bounds_deg": [[-1, 1], [0.5, 1], [-1, 1]]}, "must contain 0"),
        ({"rotation_bounds_deg": [[-91, 10], [-1, 1], [-1, 1]]}, "within \\+-90 deg"),
        ({"rotation_bounds_deg": [[-1, 1], [-1, 1], [0, 120]]}, "within \\+-90 deg"),
        ({"translation_bounds_mm": [[-101, 1], [-1, 1], [-1, 1]]}, "within \\+-100 mm"),
        ({"translation_bounds_mm": [[-5, 5], [-5, 5]]}, "3 \\[lower, upper\\] pairs"),
        ({"translation_bounds_mm": [[-5, 5], [-5, np.inf], [-1, 1]]}, "finite"),
        ({"rotation_bounds_deg": "wide"}, "must be numbers"),
        ({"vertex": -1}, "needs the vertex it sits on"),
    ],
)
def test_invalid_control_points_raise_layout_errors(overrides: dict[str, Any], match: str) -> None:
    with pytest.raises(LayoutError, match=match) as info:
        handle(**overrides)
    assert isinstance(info.value, FacekitError)


def test_bounds_at_their_limits_are_accepted() -> None:
    point = handle(
        translation_bounds_mm=[[-100, 100], [0, 0], [0, 100]],
        rotation_bounds_deg=[[-90, 90], [0, 0], [-90, 0]],
        frame=exp_so3(np.array([0.3, -1.2, 2.0])),
    )
    np.testing.assert_allclose(point.pose_bounds[4], [0.0, 0.0])
    np.testing.assert_allclose(point.pose_bounds[0], [-np.pi / 2, np.pi / 2])


def test_control_points_are_frozen() -> None:
    point = handle()
    with pytest.raises(AttributeError, match="cannot assign to field 'name'"):
        point.name = "other"  # type: ignore[misc]


def check_frame(frame: np.ndarray) -> None:
    assert frame.shape == (3, 3)
    np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=1e-12)
    assert np.linalg.det(frame) == pytest.approx(1.0)
    np.testing.assert_allclose(np.cross(frame[:, 0], frame[:, 1]), frame[:, 2], atol=1e-12)


@pytest.mark.parametrize(
    "normal",
    [[0, 0, 1], [0, 0, -3], [1, 0, 0], [0.3, -0.2, 0.9], [-0.7, 0.5, 0.2], [0, 0.9, 0.9]],
)
def test_normal_aligned_frame_is_right_handed_with_z_along_the_normal(normal: list[float]) -> None:
    frame = normal_aligned_frame(np.array(normal, dtype=np.float64))
    check_frame(frame)
    unit = np.array(normal) / np.linalg.norm(normal)
    np.testing.assert_allclose(frame[:, 2], unit, atol=1e-12)
    # y leans toward +Y: the projection of +Y onto the tangent plane
    tangent_up = np.array([0.0, 1.0, 0.0]) - unit[1] * unit
    np.testing.assert_allclose(frame[:, 1], tangent_up / np.linalg.norm(tangent_up), atol=1e-12)


def test_normal_aligned_frame_on_a_forward_normal_is_the_identity() -> None:
    np.testing.assert_allclose(
        normal_aligned_frame(np.array([0.0, 0.0, 2.0])), np.eye(3), atol=1e-15
    )


def test_normal_aligned_frame_prefers_a_given_up() -> None:
    frame = normal_aligned_frame(np.array([0.0, 0.0, 1.0]), up=np.array([1.0, 0.0, 0.0]))
    check_frame(frame)
    np.testing.assert_allclose(frame[:, 1], [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(frame[:, 0], [0.0, -1.0, 0.0], atol=1e-12)
    # a longer up vector must not change the result
    longer = normal_aligned_frame(np.array([0.0, 0.0, 1.0]), up=np.array([5.0, 0.0, 0.0]))
    np.testing.assert_allclose(longer, frame, atol=1e-12)


@pytest.mark.parametrize("normal", [[0, 1, 0], [0, -1, 0], [0.01, 1, 0.02]])
def test_a_normal_along_up_still_gives_a_valid_frame(normal: list[float]) -> None:
    frame = normal_aligned_frame(np.array(normal, dtype=np.float64))
    check_frame(frame)
    unit = np.array(normal) / np.linalg.norm(normal)
    np.testing.assert_allclose(frame[:, 2], unit, atol=1e-12)
    assert np.all(np.isfinite(frame))


def test_a_normal_along_a_given_up_still_gives_a_valid_frame() -> None:
    for up in ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, -2.0]):
        normal = np.array(up) / np.linalg.norm(up)
        frame = normal_aligned_frame(normal, up=np.array(up))
        check_frame(frame)
        np.testing.assert_allclose(frame[:, 2], normal, atol=1e-12)


def test_stack_control_points() -> None:
    a = handle()
    b = handle(name="jaw", group="jaw", kind="joint", vertex=-1, pivot=[0.0, -0.03, -0.02],
               frame=exp_so3(np.array([0.0, 0.2, 0.0])))  # fmt: skip
    pivots, frames, bounds = stack_control_points((a, b))
    assert pivots.shape == (2, 3) and frames.shape == (2, 3, 3) and bounds.shape == (2, 6, 2)
    np.testing.assert_array_equal(pivots[1], b.pivot)
    np.testing.assert_array_equal(frames[1], b.frame)
    np.testing.assert_array_equal(bounds[0], a.pose_bounds)


def test_stack_control_points_errors() -> None:
    with pytest.raises(LayoutError, match="at least one control point"):
        stack_control_points(())
    a = handle()
    with pytest.raises(LayoutError, match=r"repeated: \['mouth_corner_left'\]"):
        stack_control_points((a, handle(name="jaw", group="jaw", kind="joint", vertex=-1), a))


def test_vertex_must_be_an_integer_index() -> None:
    import numpy as np

    from facekit.errors import LayoutError
    from facekit.spec.control_points import ControlPoint

    with pytest.raises(LayoutError, match=r"vertex must be an integer index, got 3\.5"):
        ControlPoint(
            "p", "mouth", "skin", np.zeros(3), np.eye(3), np.zeros((3, 2)), np.zeros((3, 2)), 3.5
        )  # type: ignore[arg-type]
