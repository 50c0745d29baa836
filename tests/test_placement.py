"""Placing control points on the default face: the jaw, the eyeballs, skin handles, budgets."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.placement import (
    PAPER_BUDGET,
    JointPart,
    find_eyeballs,
    find_jaw,
    mirror_map,
    place_control_points,
    place_skin_handles,
    scale_budget,
    validate_budget,
)
from facekit.errors import DesignError, LayoutError
from facekit.kinematics import exp_so3
from facekit.rig import FaceRig, default_face
from facekit.rig.mesh_graph import connected_parts
from facekit.spec.control_points import (
    CONTROL_POINT_GROUPS,
    GROUP_REGIONS,
    ControlPoint,
)


@pytest.fixture(scope="module")
def paper_points(face: FaceRig) -> tuple[tuple[ControlPoint, ...], dict[str, np.ndarray]]:
    return place_control_points(face)[:2]


def mouth_centre(face: FaceRig) -> np.ndarray:
    """Front-most point of the mouth region near the mid-plane [m]."""
    mouth = face.neutral[(face.vertex_regions == "mouth") & (np.abs(face.neutral[:, 0]) < 0.01)]
    return mouth.mean(axis=0)


# --- the jaw --------------------------------------------------------------------------------


def test_find_jaw_pivot_and_hinge(face: FaceRig) -> None:
    jaw = find_jaw(face)
    assert isinstance(jaw, JointPart)
    point = jaw.control_point
    assert (point.name, point.group, point.kind, point.vertex) == ("jaw", "jaw", "joint", -1)
    assert jaw.rigid_vertices.size == 0  # the jaw's skin weights are optimised, not rigid
    # in the mid-plane, well behind the mouth, below the eyes, above the chin
    mouth = mouth_centre(face)
    eyes = face.neutral[face.vertex_regions == "eye"][:, 1].min()
    chin = face.neutral[face.vertex_regions == "jaw"][:, 1].min()
    assert abs(point.pivot[0]) < 1e-6
    assert point.pivot[2] < mouth[2] - 0.05
    assert chin < point.pivot[1] < eyes
    # the hinge axis (local x) is lateral, pointing to the subject's left
    hinge = point.frame[:, 0]
    assert hinge[0] > 0.99
    np.testing.assert_allclose(point.frame.T @ point.frame, np.eye(3), atol=1e-9)
    assert np.linalg.det(point.frame) == pytest.approx(1.0)
    # jawOpen opens by rotating the front down about +X: within the joint's rotation bounds
    assert point.rotation_bounds_deg[0, 1] >= default_face.JAW_OPEN_DEG


def test_find_jaw_pivot_is_the_fixed_point_of_jaw_open(face: FaceRig) -> None:
    # the default face opens its jaw by a rotation about a hinge plus a slide; the rigid
    # motion's fixed point solves (I - R)(c - hinge) = slide in the mid-plane
    rotation = exp_so3(np.array([np.radians(default_face.JAW_OPEN_DEG), 0.0, 0.0]))
    hinge = np.array(default_face.JAW_HINGE)
    slide = np.array(default_face.JAW_OPEN_SLIDE)
    expected = hinge.copy()
    expected[1:] += np.linalg.solve((np.eye(3) - rotation)[1:, 1:], slide[1:])
    pivot = find_jaw(face).control_point.pivot  # type: ignore[union-attr]
    np.testing.assert_allclose(pivot, expected, atol=3e-3)


def test_find_jaw_without_jaw_open(face: FaceRig) -> None:
    keep = [b for b, n in enumerate(face.blendshape_names) if n != "jawOpen"]
    rig = FaceRig(face.neutral, face.faces, tuple(face.blendshape_names[b] for b in keep),
                  face.displacements[keep], face.vertex_regions)  # fmt: skip
    assert find_jaw(rig) is None
    with pytest.raises(DesignError, match="no jawOpen"):
        place_control_points(rig)
    # without a jaw in the budget the rig is still usable
    points, _ = place_control_points(rig, {**PAPER_BUDGET, "jaw": 0})[:2]
    assert "jaw" not in {p.group for p in points}


# --- the eyeballs ---------------------------------------------------------------------------


def test_find_eyeballs(face: FaceRig) -> None:
    eyeballs = find_eyeballs(face)
    assert [e.control_point.name for e in eyeballs] == ["eyeball_left", "eyeball_right"]
    parts = connected_parts(face.num_vertices, face.faces)
    labels, counts = np.unique(parts, return_counts=True)
    skin_label = labels[np.argmax(counts)]
    ball_parts = set()
    for eyeball, sign in zip(eyeballs, (1.0, -1.0), strict=True):
        point, vertices = eyeball.control_point, eyeball.rigid_vertices
        assert (point.group, point.kind) == ("eyeball", "joint")
        # its rigid vertices are exactly one eyeball mesh: a whole connected part, not skin
        assert len(set(parts[vertices].tolist())) == 1
        part = int(parts[vertices[0]])
        assert part != skin_label
        np.testing.assert_array_equal(np.sort(vertices), np.nonzero(parts == part)[0])
        ball_parts.add(part)
        # the pivot is the ball's centre (an icosphere's centroid), on the subject's own side
        ball = face.neutral[vertices]
        centre = ball.mean(axis=0)
        np.testing.assert_allclose(point.pivot, centre, atol=2e-4)
        radius = np.linalg.norm(ball - point.pivot, axis=1)
        np.testing.assert_allclose(radius, default_face.EYEBALL_RADIUS, rtol=0.02)
        assert np.sign(point.pivot[0]) == sign
        np.testing.assert_array_equal(point.translation_bounds_mm, 0.0)
    assert len(ball_parts) == 2
    left, right = (e.control_point.pivot for e in eyeballs)
    np.testing.assert_allclose(left * [-1.0, 1.0, 1.0], right, atol=1e-6)


def test_no_eye_look_shapes_no_eyeballs(face: FaceRig) -> None:
    keep = [b for b, n in enumerate(face.blendshape_names) if not n.startswith("eyeLook")]
    rig = FaceRig(face.neutral, face.faces, tuple(face.blendshape_names[b] for b in keep),
                  face.displacements[keep], face.vertex_regions)  # fmt: skip
    assert find_eyeballs(rig) == []
    # the eye budget goes to the eyelids, and the placement says so
    placement = place_control_points(rig)
    groups = [p.group for p in placement.points]
    assert groups.count("eyeball") == 0 and groups.count("eyelid") == 6
    assert len(placement.points) == 21
    assert any("eyelid handles instead" in note for note in placement.notes)


# --- the paper's 21 -------------------------------------------------------------------------


def test_paper_budget_places_21_points(paper_points, face: FaceRig) -> None:  # type: ignore[no-untyped-def]
    points, rigid = paper_points
    assert len(points) == 21
    counts = {g: sum(p.group == g for p in points) for g in CONTROL_POINT_GROUPS}
    assert counts == PAPER_BUDGET
    assert [p.name for p in points if p.kind == "joint"] == ["jaw", "eyeball_left", "eyeball_right"]
    assert len({p.name for p in points}) == 21
    assert set(rigid) == {"eyeball_left", "eyeball_right"}
    eyeballs = {e.control_point.name: e.rigid_vertices for e in find_eyeballs(face)}
    for name, vertices in rigid.items():
        np.testing.assert_array_equal(vertices, eyeballs[name])


def test_skin_handles_sit_in_their_groups_regions(paper_points, face: FaceRig) -> None:  # type: ignore[no-untyped-def]
    points, rigid = paper_points
    carried = np.concatenate(list(rigid.values()))
    handles = [p for p in points if p.kind == "skin"]
    assert len(handles) == 18
    assert len({p.vertex for p in handles}) == 18
    for p in handles:
        assert face.vertex_regions[p.vertex] == GROUP_REGIONS[p.group], p.name
        assert p.vertex not in carried
        np.testing.assert_array_equal(p.pivot, face.neutral[p.vertex])
        # the frame's z is the outward normal: out of the face, roughly +Z at the front
        assert p.frame[2, 2] > 0.3, p.name
        assert np.all(p.translation_bounds_mm[:, 0] < 0) and np.all(
            p.translation_bounds_mm[:, 1] > 0
        )


def test_handles_come_in_mirror_pairs_on_the_symmetric_face(paper_points, face: FaceRig) -> None:  # type: ignore[no-untyped-def]
    points, _ = paper_points
    mirror = mirror_map(face)
    assert mirror is not None
    np.testing.assert_allclose(face.neutral[mirror], face.neutral * [-1.0, 1.0, 1.0], atol=1e-6)
    by_name = {p.name: p for p in points}
    handles = [p for p in points if p.kind == "skin"]
    lefts = [p for p in handles if "_left_" in p.name]
    assert len(lefts) == 9 and sum("_right_" in p.name for p in handles) == 9
    for left in lefts:
        right = by_name[left.name.replace("_left_", "_right_")]
        assert right.group == left.group
        assert left.pivot[0] > 0 > right.pivot[0]
        assert right.vertex == mirror[left.vertex]
        np.testing.assert_allclose(right.pivot, left.pivot * [-1.0, 1.0, 1.0], atol=1e-6)
        np.testing.assert_allclose(right.translation_bounds_mm, left.translation_bounds_mm)


def test_placement_is_deterministic(paper_points, face: FaceRig) -> None:  # type: ignore[no-untyped-def]
    again, _ = place_control_points(face)[:2]
    assert [(p.name, p.vertex) for p in again] == [(p.name, p.vertex) for p in paper_points[0]]


def test_an_asymmetric_face_gets_no_mirror_map(face: FaceRig) -> None:
    skewed = face.neutral.copy()
    skewed[:, 0] += 0.3 * np.clip(skewed[:, 0], 0.0, None)  # widen the left half
    rig = FaceRig(
        skewed, face.faces, face.blendshape_names, face.displacements, face.vertex_regions
    )
    assert mirror_map(rig) is None
    handles = place_skin_handles(rig, "brow", 3, excluded=np.zeros(0, dtype=np.int64))
    assert len(handles) == 3
    assert all(rig.vertex_regions[h.vertex] == "brow" for h in handles)


def test_fixed_points_count_against_the_budget(paper_points, face: FaceRig) -> None:  # type: ignore[no-untyped-def]
    points, _ = paper_points
    mine = next(p for p in points if p.name == "mouth_left_0")
    fixed = ControlPoint("my_mouth", "mouth", "skin", mine.pivot, mine.frame,
                         mine.translation_bounds_mm, mine.rotation_bounds_deg, mine.vertex)  # fmt: skip
    placed, _ = place_control_points(face, fixed=(fixed,))[:2]
    assert placed[0] is fixed
    assert len(placed) == 21
    assert sum(p.group == "mouth" for p in placed) == 6
    assert [p.vertex for p in placed].count(mine.vertex) == 1
    jaw = find_jaw(face).control_point  # type: ignore[union-attr]
    second = ControlPoint("jaw2", "jaw", "joint", jaw.pivot, jaw.frame,
                          jaw.translation_bounds_mm, jaw.rotation_bounds_deg)  # fmt: skip
    with pytest.raises(LayoutError, match="fixes 2 jaw control points but the budget allows 1"):
        place_control_points(face, fixed=(jaw, second))


def test_a_smaller_budget(face: FaceRig) -> None:
    budget = scale_budget(12)
    points, _ = place_control_points(face, budget)[:2]
    assert len(points) == 12
    for group, count in budget.items():
        assert sum(p.group == group for p in points) == count


def test_an_unlabelled_rig_is_refused(face: FaceRig) -> None:
    rig = FaceRig(face.neutral, face.faces, face.blendshape_names, face.displacements)
    with pytest.raises(DesignError, match="label the rig's vertex regions first"):
        place_control_points(rig)


def test_a_budget_larger_than_the_region(face: FaceRig) -> None:
    nose_vertices = int(np.count_nonzero(face.vertex_regions == "nose"))
    with pytest.raises(DesignError, match=f"region 'nose' has {nose_vertices} skin vertices"):
        place_control_points(face, {**PAPER_BUDGET, "nose": nose_vertices + 2})


# --- budgets --------------------------------------------------------------------------------


def test_validate_budget_fills_missing_groups() -> None:
    assert validate_budget({"mouth": 3}) == {
        g: (3 if g == "mouth" else 0) for g in CONTROL_POINT_GROUPS
    }
    assert validate_budget(PAPER_BUDGET) == PAPER_BUDGET


@pytest.mark.parametrize(
    ("budget", "match"),
    [
        ({"lips": 2, "mouth": 1}, r"unknown control-point groups \['lips'\]; valid: brow, eyelid"),
        ({"mouth": -1}, r"negative for \['mouth'\]"),
        ({"jaw": 2}, "at most 1 jaw joint and 2 eyeball joints"),
        ({"eyeball": 3}, "at most 1 jaw joint and 2 eyeball joints"),
    ],
)
def test_validate_budget_errors(budget: dict[str, int], match: str) -> None:
    with pytest.raises(LayoutError, match=match) as info:
        validate_budget(budget)
    if "unknown" in match:
        assert ", ".join(CONTROL_POINT_GROUPS) in str(info.value)


def test_scale_budget() -> None:
    assert scale_budget(21) == PAPER_BUDGET
    twelve = scale_budget(12)
    assert sum(twelve.values()) == 12
    assert twelve["jaw"] == 1 and twelve["eyeball"] == 2
    for total in range(3, 61):
        budget = scale_budget(total)
        assert sum(budget.values()) == total, total
        assert budget == validate_budget(budget)
        assert budget["jaw"] == 1 and budget["eyeball"] == 2
    # larger budgets never take points away from a group
    for total in range(3, 60):
        smaller, larger = scale_budget(total), scale_budget(total + 2)
        assert all(larger[g] >= smaller[g] for g in CONTROL_POINT_GROUPS), total


@pytest.mark.parametrize("total", [-1, 0, 2])
def test_scale_budget_needs_the_three_joints(total: int) -> None:
    with pytest.raises(LayoutError, match="ask for at least 3"):
        scale_budget(total)


@pytest.mark.parametrize("name", ["eyeball_left", "my_left_eye"])
def test_a_fixed_eyeball_replaces_the_one_on_its_side(face: FaceRig, name: str) -> None:
    found = {e.control_point.name: e for e in find_eyeballs(face)}
    left = found["eyeball_left"].control_point
    mine = ControlPoint(name, "eyeball", "joint", left.pivot + np.array([0.0, 0.0005, 0.0]), np.eye(3),
                        np.zeros((3, 2)), left.rotation_bounds_deg)  # fmt: skip
    points, rigid = place_control_points(face, fixed=(mine,))[:2]
    assert points[0] is mine
    eyeballs = [p.name for p in points if p.group == "eyeball"]
    assert sorted(eyeballs) == sorted([name, "eyeball_right"])
    assert len(points) == 21
    np.testing.assert_array_equal(rigid[name], found["eyeball_left"].rigid_vertices)
    np.testing.assert_array_equal(rigid["eyeball_right"], found["eyeball_right"].rigid_vertices)


def test_budget_must_be_whole_numbers() -> None:
    from facekit.design.placement import validate_budget
    from facekit.errors import LayoutError

    with pytest.raises(LayoutError, match=r"whole numbers; not for \['mouth'\]"):
        validate_budget({"mouth": 2.5})
    with pytest.raises(LayoutError, match="whole numbers"):
        validate_budget({"jaw": True})


# --- what the rig contains beyond its face ------------------------------------------------------


def with_static_body(face: FaceRig) -> FaceRig:
    """The face with a static, mirror-symmetric slab 40 cm below it (a body no shape moves)."""
    from facekit.rig.edit import add_mesh
    from facekit.rig.regions import label_vertex_regions

    centre = float(np.median(face.neutral[:, 0]))
    low = face.neutral.min(axis=0)
    slab = np.array(
        [[centre - 0.2, low[1] - 0.4, low[2]], [centre + 0.2, low[1] - 0.4, low[2]],
         [centre - 0.2, low[1] - 0.4, low[2] + 0.3], [centre + 0.2, low[1] - 0.4, low[2] + 0.3]]
    )  # fmt: skip
    body = add_mesh(face, slab, np.array([[0, 1, 2], [1, 3, 2]]))
    return body.with_regions(label_vertex_regions(body))


def test_a_static_body_far_from_the_face_changes_no_handle(
    paper_points,  # type: ignore[no-untyped-def]
    face: FaceRig,
) -> None:
    # The sizes placement derives (clustering scale, symmetry tolerance) follow the skin the
    # shapes move, not the mesh's box: a neck, a body or the back of a head changes nothing.
    body = with_static_body(face)
    assert np.linalg.norm(np.ptp(body.neutral, axis=0)) > 1.3 * np.linalg.norm(
        np.ptp(face.neutral, axis=0)
    )
    assert mirror_map(body) is not None
    points = place_control_points(body).points
    assert [p.name for p in points] == [p.name for p in paper_points[0]]
    assert [p.vertex for p in points] == [p.vertex for p in paper_points[0]]
