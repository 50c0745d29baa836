"""Editing a rig's geometry with its shapes: move, subdivide, decimate, GLB primitives, asymmetry."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.rig import FaceRig, load_rig
from facekit.rig.components import find_components
from facekit.rig.edit import (
    add_mesh,
    break_symmetry,
    decimate_rig,
    move_rig,
    subdivide_rig,
    uv_sphere,
)
from facekit.rig.gltf import save_rig_glb


def test_move_rig_turns_shapes_with_the_mesh(face: FaceRig) -> None:
    turn = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    moved = move_rig(face, turn, np.array([1.0, 2.0, 3.0]), scale=1000.0)
    np.testing.assert_allclose(moved.neutral, 1000.0 * face.neutral @ turn.T + [1.0, 2.0, 3.0])
    np.testing.assert_allclose(moved.displacements, 1000.0 * face.displacements @ turn.T)


def test_subdivision_is_a_new_topology_with_the_same_shapes(face: FaceRig) -> None:
    fine = subdivide_rig(face)
    assert fine.num_vertices > 3.5 * face.num_vertices and len(fine.faces) == 4 * len(face.faces)
    # shapes keep their size (Loop smoothing shrinks peaks a little)
    before = np.linalg.norm(face.displacement("jawOpen"), axis=1).max()
    after = np.linalg.norm(fine.displacement("jawOpen"), axis=1).max()
    assert 0.8 * before < after <= before * 1.0001
    assert len(find_components(fine).of_kind("eyeball")) == 2


def test_decimation_averages_the_merged_vertices(face: FaceRig) -> None:
    pytest.importorskip("fast_simplification")
    coarse = decimate_rig(face, 1500)
    assert 1300 < coarse.num_vertices < 1700
    assert np.abs(coarse.displacements).max() <= np.abs(face.displacements).max() + 1e-12
    with pytest.raises(Exception, match="decimate to"):
        decimate_rig(face, face.num_vertices)


def test_glb_with_one_primitive_per_part_loads_back(face: FaceRig, tmp_path: Path) -> None:
    parts = find_components(face).labels
    path = save_rig_glb(
        move_rig(face, scale=100.0), tmp_path / "face.glb", parts, {"scale": [0.01] * 3}
    )
    loaded = load_rig(path)
    order = np.concatenate([np.nonzero(parts == p)[0] for p in np.unique(parts)])
    np.testing.assert_allclose(loaded.neutral, face.neutral[order], atol=1e-6)
    np.testing.assert_allclose(loaded.displacements, face.displacements[:, order], atol=1e-6)
    assert len(find_components(loaded).of_kind("eyeball")) == 2


def test_asymmetric_rig_has_unequal_sides(face: FaceRig) -> None:
    uneven = break_symmetry(face)
    left = np.linalg.norm(uneven.displacement("eyeBlinkLeft"))
    right = np.linalg.norm(uneven.displacement("eyeBlinkRight"))
    assert left > 1.15 * right


def test_add_mesh_appends_a_moving_part(face: FaceRig) -> None:
    ball, triangles = uv_sphere(np.array([0.0, 0.0, -0.05]), 0.01)
    rig = add_mesh(
        face, ball, triangles, lambda name: np.full((len(ball), 3), 0.002 * (name == "jawOpen"))
    )
    assert rig.num_vertices == face.num_vertices + len(ball)
    assert np.allclose(rig.displacement("jawOpen")[face.num_vertices :], 0.002)
    assert not rig.displacement("eyeBlinkLeft")[face.num_vertices :].any()
