"""Rig components: the face, eyeballs, teeth and tongue recognised on small zoo members."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.placement import find_eyeballs, place_control_points
from facekit.design.skinning import build_influences
from facekit.rig import FaceRig
from facekit.rig.components import find_components, welded_parts
from facekit.rig.edit import (
    freeze_components,
    keep_vertices,
    remove_components,
    with_teeth_and_tongue,
)
from facekit.rig.regions import label_vertex_regions


@pytest.fixture(scope="module")
def no_eyes(face: FaceRig) -> FaceRig:
    rig = remove_components(face, "eyeball")
    return rig.with_regions(label_vertex_regions(rig))


@pytest.fixture(scope="module")
def teeth(face: FaceRig) -> FaceRig:
    rig = with_teeth_and_tongue(face)
    return rig.with_regions(label_vertex_regions(rig))


def test_default_face_has_a_face_and_two_turning_eyeballs(face: FaceRig) -> None:
    components = find_components(face)
    assert [c.kind for c in components.components] == ["face", "eyeball", "eyeball"]
    assert components.face.motion == "deforming"
    for side, sign in (("left", 1.0), ("right", -1.0)):
        (ball,) = components.eyeballs(side)
        assert ball.motion == "rigid" and ball.side == side
        assert all(n.startswith("eyeLook") and n.endswith(side.title()) for n in ball.turned_by)
        assert np.sign(ball.centre[0]) == sign
    assert "left eyeball" in components.components[1].describe()


def test_static_eyeballs_are_eyeballs_that_nothing_turns(face: FaceRig) -> None:
    components = find_components(freeze_components(face, "eyeball"))
    balls = components.of_kind("eyeball")
    assert len(balls) == 2 and all(b.motion == "static" and not b.turned_by for b in balls)
    assert components.eyeballs("left") == ()


def test_teeth_and_tongue_are_mouth_interior(teeth: FaceRig) -> None:
    interior = find_components(teeth).of_kind("mouth_interior")
    assert len(interior) == 3
    motions = sorted(c.motion for c in interior)
    assert motions == ["rigid", "rigid", "static"]
    for part in interior:
        if part.motion == "rigid":
            assert part.moved_by and all(n.startswith("jaw") for n in part.moved_by)


def test_coincident_vertices_are_welded(face: FaceRig) -> None:
    # split the face's triangles into two halves that share no vertex index but the same
    # positions along the cut, as a glTF export splits along a UV seam
    left = face.neutral[face.faces].mean(axis=1)[:, 0] > 0
    faces = face.faces.copy()
    offset = face.num_vertices
    faces[left] += offset
    neutral = np.concatenate([face.neutral, face.neutral])
    parts = welded_parts(neutral, faces)
    used = np.unique(faces)
    assert len(np.unique(parts[used])) == 3  # the face (welded) and the two eyeballs


def test_eyeball_joints_only_on_eyeball_geometry(no_eyes: FaceRig) -> None:
    assert find_eyeballs(no_eyes) == []
    placement = place_control_points(no_eyes)
    assert not placement.rigid_vertices
    groups = [p.group for p in placement.points]
    assert groups.count("eyelid") == 6 and "eyeball" not in groups
    assert any("eyelid handles instead" in note for note in placement.notes)
    # no eyelid vertex is carried rigidly by anything: every moving lid vertex stays free
    influences = build_influences(
        no_eyes, placement.points, placement.rigid_vertices, 6, placement.attachments
    )
    lids = no_eyes.vertex_regions == "eye"
    assert influences.free[lids].any(axis=1).all()


def test_static_eyeballs_get_no_joint_and_no_weights(face: FaceRig) -> None:
    rig = freeze_components(face, "eyeball")
    rig = rig.with_regions(label_vertex_regions(rig))
    placement = place_control_points(rig)
    assert "eyeball" not in {p.group for p in placement.points}
    assert any("static in every shape" in note for note in placement.notes)
    influences = build_influences(rig, placement.points, placement.rigid_vertices, 6)
    balls = np.concatenate([c.vertices for c in find_components(rig).of_kind("eyeball")])
    assert not influences.free[balls].any() and not influences.weight[balls].any()


def test_teeth_ride_the_jaw_and_never_hold_a_handle(teeth: FaceRig) -> None:
    placement = place_control_points(teeth)
    components = find_components(teeth)
    skin = set(components.face.vertices.tolist())
    assert all(p.vertex in skin for p in placement.points if p.kind == "skin")
    moving = [c for c in components.of_kind("mouth_interior") if c.motion == "rigid"]
    carried = set(placement.rigid_vertices["jaw"].tolist())
    assert all(set(c.vertices.tolist()) <= carried for c in moving)
    static = next(c for c in components.of_kind("mouth_interior") if c.motion == "static")
    influences = build_influences(teeth, placement.points, placement.rigid_vertices, 6)
    assert not influences.weight[static.vertices].any()


def test_keep_vertices_reindexes_and_refuses_an_empty_mesh(face: FaceRig) -> None:
    from facekit.errors import RigError

    keep = face.neutral[:, 0] > 0
    half = keep_vertices(face, keep)
    assert half.num_vertices == int(keep.sum())
    assert half.faces.max() < half.num_vertices
    np.testing.assert_array_equal(half.displacements, face.displacements[:, keep])
    with pytest.raises(RigError, match="no triangle"):
        keep_vertices(
            face, np.zeros(face.num_vertices, dtype=bool) | (np.arange(face.num_vertices) == 0)
        )
    with pytest.raises(RigError, match="keep must be"):
        keep_vertices(face, keep[:-1])
