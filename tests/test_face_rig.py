"""The face rig's own measures: its face scale, the one size every derived length follows."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.errors import RigError
from facekit.rig.edit import add_mesh, face_only, move_rig, subdivide_rig
from facekit.rig.face_rig import FACE_SCALE_QUANTILES, FaceRig
from facekit.tolerances import MOVED_VERTEX_THRESHOLD


def test_face_scale_ignores_skin_no_shape_moves_and_follows_the_rig_size(face) -> None:  # type: ignore[no-untyped-def]
    scale = face.face_scale
    moved = np.any(np.linalg.norm(face.displacements, axis=2) > MOVED_VERTEX_THRESHOLD, axis=0)
    box = float(np.linalg.norm(np.ptp(face.neutral[moved], axis=0)))
    assert 0.8 * box < scale <= box, "the moving skin's box, less its stray extremes"
    low, high = np.quantile(face.neutral[moved], FACE_SCALE_QUANTILES, axis=0)
    assert scale == pytest.approx(float(np.linalg.norm(high - low)))
    whole = float(np.linalg.norm(np.ptp(face.neutral, axis=0)))
    assert scale < 0.8 * whole, "the default face's scalp and neck are not its face"
    # A static mesh half a metre away (a body, a hat) does not count, nor does cutting the
    # face out of its head.
    far = face.neutral[:3] + np.array([0.5, 0.5, 0.0])
    assert add_mesh(face, far, np.array([[0, 1, 2]])).face_scale == pytest.approx(scale)
    assert face_only(face).face_scale == pytest.approx(scale, rel=0.05)
    # Twice the size, twice the scale (up to the skin that now moves more than the threshold);
    # a finer mesh of the same face, the same scale.
    assert move_rig(face, scale=2.0).face_scale == pytest.approx(2 * scale, rel=0.01)
    assert subdivide_rig(face).face_scale == pytest.approx(scale, rel=0.03)


def test_face_scale_is_computed_once_per_rig(face) -> None:  # type: ignore[no-untyped-def]
    first = face.face_scale
    assert "face_scale" in vars(face), "cached on the rig"
    assert face.face_scale is first


def test_a_rig_that_moves_nothing_has_no_face_scale(face) -> None:  # type: ignore[no-untyped-def]
    still = FaceRig(
        face.neutral, face.faces, face.blendshape_names, np.zeros_like(face.displacements),
        face.vertex_regions, "still",
    )  # fmt: skip
    with pytest.raises(RigError, match=r"no blendshape of rig 'still' moves any vertex"):
        _ = still.face_scale


def test_a_shape_that_moves_a_vertex_beyond_the_mesh_is_refused(face) -> None:  # type: ignore[no-untyped-def]
    # a stray vertex in one exported shape (or another file's units) is a broken rig, not motion
    size = float(np.linalg.norm(np.ptp(face.neutral, axis=0)))
    jaw = face.blendshape_names.index("jawOpen")
    for far in (1e30, 3 * size):
        broken = face.displacements.copy()
        broken[jaw, 7] = (far, 0.0, 0.0)
        with pytest.raises(
            RigError, match=r"^blendshape jawOpen moves vertex 7 by .* x the neutral"
        ):
            FaceRig(
                face.neutral, face.faces, face.blendshape_names, broken, face.vertex_regions, "x"
            )
    # the largest real shapes move a vertex a fraction of the mesh's size
    assert np.linalg.norm(face.displacements, axis=2).max() < 0.5 * size
    wide = face.displacements.copy()
    wide[jaw, 7] = (1.5 * size, 0.0, 0.0)  # extreme, but within the limit: kept
    FaceRig(face.neutral, face.faces, face.blendshape_names, wide, face.vertex_regions, "x")
