"""The loss settings derived from the rig: its face scale, shape-size floor and far-skin ramp."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.loss_weights import (
    FAR_SKIN_FRACTIONS,
    SHAPE_FLOOR_FRACTION,
    blendshape_loss_weights,
    derived_far_skin,
    derived_shape_floor,
    face_scale,
    resolved_options,
    vertex_loss_weights,
)
from facekit.design.optimise import DesignOptions, build_design_problem
from facekit.errors import DesignError
from facekit.rig.edit import add_mesh, move_rig, subdivide_rig
from facekit.rig.face_rig import FaceRig
from facekit.tolerances import MOVED_VERTEX_THRESHOLD


def _with_displacements(rig: FaceRig, displacements: np.ndarray) -> FaceRig:
    return FaceRig(
        rig.neutral, rig.faces, rig.blendshape_names, displacements, rig.vertex_regions, rig.name
    )


def test_face_scale_ignores_skin_no_shape_moves_and_follows_the_rig_size(face) -> None:  # type: ignore[no-untyped-def]
    scale = face_scale(face)
    moved = np.any(np.linalg.norm(face.displacements, axis=2) > MOVED_VERTEX_THRESHOLD, axis=0)
    box = float(np.linalg.norm(np.ptp(face.neutral[moved], axis=0)))
    assert 0.8 * box < scale <= box, "the moving skin's box, less its stray extremes"
    # A static mesh half a metre away (a body, a hat) does not count.
    far = face.neutral[:3] + np.array([0.5, 0.5, 0.0])
    assert face_scale(add_mesh(face, far, np.array([[0, 1, 2]]))) == pytest.approx(scale)
    # Twice the size, twice the scale (up to the skin that now moves more than the threshold);
    # a finer mesh of the same face, the same scale.
    assert face_scale(move_rig(face, scale=2.0)) == pytest.approx(2 * scale, rel=0.01)
    assert face_scale(subdivide_rig(face)) == pytest.approx(scale, rel=0.03)


def test_far_skin_ramp_is_a_fraction_of_the_face(face) -> None:  # type: ignore[no-untyped-def]
    start, end = derived_far_skin(face)
    scale_mm = face_scale(face) * 1e3
    assert (start, end) == pytest.approx(tuple(f * scale_mm for f in FAR_SKIN_FRACTIONS))
    half = derived_far_skin(move_rig(face, scale=0.5))
    assert half == pytest.approx((start / 2, end / 2), rel=0.02)


def test_shape_floor_is_a_fraction_of_the_face(face) -> None:  # type: ignore[no-untyped-def]
    floor = derived_shape_floor(face)
    assert floor == pytest.approx(SHAPE_FLOOR_FRACTION * face_scale(face) * 1e3)
    assert derived_shape_floor(move_rig(face, scale=2.0)) == pytest.approx(2 * floor, rel=0.01)
    # A shape at the floor and one below it weigh the same; above it, less.
    weights = blendshape_loss_weights(face)
    np.testing.assert_allclose(weights, blendshape_loss_weights(face, floor))
    assert not np.allclose(weights, blendshape_loss_weights(face, floor / 4))


def test_design_problem_uses_and_notes_the_derived_settings(face) -> None:  # type: ignore[no-untyped-def]
    problem = build_design_problem(face, DesignOptions.draft())
    floor = derived_shape_floor(face)
    assert problem.options.shape_floor_mm == pytest.approx(floor)
    assert problem.options.far_skin_mm == pytest.approx(derived_far_skin(face))
    derived = [n for n in problem.notes if n.startswith("loss derived from the rig")]
    assert len(derived) == 1 and f"{floor:.2f} mm" in derived[0]
    np.testing.assert_allclose(
        problem.vertex_weights, vertex_loss_weights(face, problem.shape_weights, DesignOptions())
    )
    assert resolved_options(face, DesignOptions.draft()) == problem.options
    # Given settings are kept and not noted.
    given = DesignOptions.draft(shape_floor_mm=5.0, far_skin_mm=(10.0, 20.0))
    problem = build_design_problem(face, given)
    assert (problem.options.shape_floor_mm, problem.options.far_skin_mm) == (5.0, (10.0, 20.0))
    np.testing.assert_allclose(problem.shape_weights, blendshape_loss_weights(face, 5.0))
    assert not [n for n in problem.notes if n.startswith("loss derived")]


def test_a_rig_that_moves_nothing_is_refused(face) -> None:  # type: ignore[no-untyped-def]
    still = _with_displacements(face, np.zeros_like(face.displacements))
    with pytest.raises(DesignError, match="moves any vertex"):
        face_scale(still)
    with pytest.raises(DesignError, match="moves any vertex"):
        derived_shape_floor(still)


def test_derived_settings_validate() -> None:
    assert DesignOptions().shape_floor_mm is None and DesignOptions().far_skin_mm is None
    with pytest.raises(DesignError, match="shape_floor_mm"):
        DesignOptions(shape_floor_mm=0.0)
    assert DesignOptions(shape_floor_mm=6).shape_floor_mm == 6
