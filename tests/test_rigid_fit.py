"""Rigid motions fitted to displacements: Kabsch, shared pivots, rotation axes."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.kinematics import exp_so3
from facekit.rig.rigid_fit import (
    RigidMotion,
    common_pivot,
    fit_rigid_motion,
    follow_fraction,
    rotation_axis,
)


def rotate_about(points: np.ndarray, pivot: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """Displacements of ``points`` rotated by the rotation vector about ``pivot``."""
    return (points - pivot) @ exp_so3(vector).T + pivot - points


def test_kabsch_recovers_a_known_motion_exactly() -> None:
    rng = np.random.default_rng(30)
    points = rng.uniform(-0.05, 0.05, size=(40, 3))
    rotation = exp_so3(np.array([0.3, -0.5, 0.2]))
    translation = np.array([0.01, -0.02, 0.005])
    motion = fit_rigid_motion(points, points @ rotation.T + translation - points)
    assert isinstance(motion, RigidMotion)
    np.testing.assert_allclose(motion.rotation, rotation, atol=1e-12)
    np.testing.assert_allclose(motion.translation, translation, atol=1e-13)
    assert motion.rms_residual < 1e-12
    assert np.linalg.det(motion.rotation) == pytest.approx(1.0)


def test_kabsch_with_noise() -> None:
    rng = np.random.default_rng(31)
    points = rng.uniform(-0.05, 0.05, size=(500, 3))
    rotation = exp_so3(np.array([-0.1, 0.8, 0.4]))
    translation = np.array([0.003, 0.001, -0.004])
    noise = rng.normal(scale=1e-4, size=points.shape)
    motion = fit_rigid_motion(points, points @ rotation.T + translation - points + noise)
    angle_error = np.linalg.norm(np.array([1.0, 1.0, 1.0]) - np.diag(motion.rotation.T @ rotation))
    assert angle_error < 1e-5
    np.testing.assert_allclose(motion.translation, translation, atol=3e-5)
    # the residual is the noise
    assert motion.rms_residual == pytest.approx(1e-4 * np.sqrt(3), rel=0.1)


def test_kabsch_never_returns_a_reflection() -> None:
    # a planar set mirrored through its plane: the best proper rotation, not the mirror
    rng = np.random.default_rng(32)
    points = np.column_stack([rng.uniform(-1, 1, (30, 2)), np.zeros(30)])
    mirrored = points * [1.0, 1.0, -1.0] + [0.0, 0.0, 0.01]
    motion = fit_rigid_motion(points, mirrored - points)
    assert np.linalg.det(motion.rotation) == pytest.approx(1.0)
    np.testing.assert_allclose(motion.rotation.T @ motion.rotation, np.eye(3), atol=1e-12)


def test_weights_ignore_outliers() -> None:
    rng = np.random.default_rng(33)
    points = rng.uniform(-0.05, 0.05, size=(30, 3))
    displacement = rotate_about(points, np.zeros(3), np.array([0.0, 0.0, 0.4]))
    displacement[:5] += 0.02  # five outliers
    weights = np.ones(30)
    weights[:5] = 0.0
    motion = fit_rigid_motion(points, displacement, weights)
    np.testing.assert_allclose(motion.rotation, exp_so3(np.array([0.0, 0.0, 0.4])), atol=1e-12)
    assert motion.rms_residual < 1e-12
    unweighted = fit_rigid_motion(points, displacement)
    assert unweighted.rms_residual > 1e-3


def test_common_pivot_of_rotations_about_one_point() -> None:
    rng = np.random.default_rng(34)
    pivot = np.array([0.03, 0.025, 0.07])
    points = pivot + rng.normal(scale=0.012, size=(60, 3))
    motions = [
        fit_rigid_motion(points, rotate_about(points, pivot, vector))
        for vector in (np.array([0.4, 0.0, 0.0]), np.array([0.0, -0.4, 0.0]),
                       np.array([0.0, 0.3, 0.1]), np.array([-0.4, 0.0, 0.0]))
    ]  # fmt: skip
    found = common_pivot(motions, reference=points.mean(axis=0) + 0.01)
    np.testing.assert_allclose(found, pivot, atol=1e-5)


def test_common_pivot_of_a_hinge_is_its_axis_point_nearest_the_reference() -> None:
    # one rotation about X leaves the pivot free along X: it is taken from the reference
    rng = np.random.default_rng(35)
    pivot = np.array([0.0, -0.03, -0.02])
    points = rng.uniform(-0.05, 0.05, size=(50, 3)) + np.array([0.0, -0.06, 0.08])
    motion = fit_rigid_motion(points, rotate_about(points, pivot, np.array([0.3, 0.0, 0.0])))
    reference = np.array([0.012, 0.0, 0.0])
    found = common_pivot([motion], reference)
    np.testing.assert_allclose(found, [0.012, -0.03, -0.02], atol=1e-5)


def test_common_pivot_of_rotations_with_noise() -> None:
    rng = np.random.default_rng(36)
    pivot = np.array([-0.026, 0.025, 0.069])
    points = pivot + rng.normal(scale=0.013, size=(150, 3))
    motions = []
    for vector in (np.array([0.44, 0, 0]), np.array([-0.44, 0, 0]), np.array([0, 0.44, 0])):
        noisy = rotate_about(points, pivot, vector) + rng.normal(scale=5e-5, size=points.shape)
        motions.append(fit_rigid_motion(points, noisy))
    np.testing.assert_allclose(common_pivot(motions, points.mean(axis=0)), pivot, atol=5e-4)


@pytest.mark.parametrize(
    "vector", [[0.2, 0.0, 0.0], [0.0, -1.0, 0.0], [0.3, 0.4, -1.2], [0.0, 0.0, 3.0]]
)
def test_rotation_axis(vector: list[float]) -> None:
    v = np.array(vector)
    axis = rotation_axis(exp_so3(v))
    assert np.linalg.norm(axis) == pytest.approx(1.0)
    np.testing.assert_allclose(abs(axis @ v) / np.linalg.norm(v), 1.0, atol=1e-12)
    np.testing.assert_allclose(axis, v / np.linalg.norm(v), atol=1e-12)


def test_rotation_axis_of_the_identity_is_plus_x() -> None:
    np.testing.assert_array_equal(rotation_axis(np.eye(3)), [1.0, 0.0, 0.0])


def gaze_and_lids() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A ball of 60 points turned by two gaze shapes, 10 lid points that follow the gaze by a
    third, and 10 that move 8 mm in a blink (shape 2) but not with the gaze."""
    rng = np.random.default_rng(40)
    direction = rng.normal(size=(60, 3))
    ball = 0.012 * direction / np.linalg.norm(direction, axis=1, keepdims=True)
    following = np.column_stack(
        [np.linspace(-0.01, 0.01, 10), np.full(10, 0.008), np.full(10, 0.012)]
    )
    blinking = following + np.array([0.0, 0.004, 0.001])
    neutral = np.vstack([ball, following, blinking])
    displacements = np.zeros((3, len(neutral), 3))
    for b, vector in enumerate(([0.3, 0.0, 0.0], [0.0, 0.35, 0.0])):
        turned = rotate_about(neutral, np.zeros(3), np.array(vector))
        displacements[b, :60] = turned[:60]
        displacements[b, 60:70] = turned[60:70] / 3.0
    displacements[2, 70:, 1] = -0.008  # the blink moves only the second lid row
    return neutral, displacements, np.arange(60)


def test_follow_fraction_measures_how_much_skin_follows_a_rigid_part() -> None:
    neutral, displacements, ball = gaze_and_lids()
    fraction = follow_fraction(neutral, displacements, ball, 5e-4)
    np.testing.assert_allclose(fraction[ball], 1.0)
    np.testing.assert_allclose(fraction[60:70], 1.0 / 3.0, atol=1e-9)
    # lid skin that moves 8 mm in the blink but not with the gaze follows it not at all
    np.testing.assert_array_equal(fraction[70:], 0.0)


def test_follow_fraction_ignores_motion_below_the_threshold() -> None:
    neutral, displacements, ball = gaze_and_lids()
    small = displacements.copy()
    small[:2, 60:70] *= 0.01  # a hundredth of a third: well under 0.5 mm
    assert np.linalg.norm(small[:2, 60:70], axis=2).max() < 5e-4
    fraction = follow_fraction(neutral, small, ball, 5e-4)
    np.testing.assert_array_equal(fraction[60:], 0.0)


def test_follow_fraction_of_a_part_nothing_moves() -> None:
    neutral, displacements, ball = gaze_and_lids()
    still = displacements.copy()
    still[:2] = 0.0
    fraction = follow_fraction(neutral, still, ball, 5e-4)
    np.testing.assert_array_equal(fraction[ball], 1.0)
    np.testing.assert_array_equal(fraction[60:], 0.0)


def test_follow_fraction_never_exceeds_one_or_goes_negative() -> None:
    neutral, displacements, ball = gaze_and_lids()
    against = displacements.copy()
    against[:2, 60:65] *= -3.0  # against the gaze
    against[:2, 65:70] *= 9.0  # three times the ball's own motion
    fraction = follow_fraction(neutral, against, ball, 5e-4)
    np.testing.assert_array_equal(fraction[60:65], 0.0)
    np.testing.assert_allclose(fraction[65:70], 1.0)
