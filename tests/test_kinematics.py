"""SO(3) exp/log, the left Jacobian, and LBS skinning of B6DOF control points (dense and sparse
weights) with its Jacobian."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.influences import Influences
from facekit.kinematics import (
    exp_so3,
    left_jacobian_so3,
    log_so3,
    pose_affine_jacobians,
    pose_affines,
    skew,
    skin_displacements,
    skin_jacobian,
    slot_motions,
    sparse_skin_displacements,
    sparse_skin_jacobian,
    world_rotations,
)

ANGLES = [0.0, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5, 1e-3, 0.3, 1.0, 2.0, 3.0,
          np.pi - 1e-3, np.pi - 1e-5, np.pi - 5e-7, np.pi - 1e-8]  # fmt: skip


def random_unit(rng: np.random.Generator, count: int) -> np.ndarray:
    v = rng.normal(size=(count, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def random_frames(rng: np.random.Generator, count: int) -> np.ndarray:
    frames = exp_so3(rng.normal(size=(count, 3)))
    assert np.all(np.linalg.det(frames) > 0)
    return frames


def test_skew_is_the_cross_product() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(2, 5, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", skew(a), b), np.cross(a, b), atol=1e-15)
    np.testing.assert_array_equal(skew(a[0]), -skew(a[0]).T)


@pytest.mark.parametrize("angle", ANGLES)
def test_exp_is_a_rotation_and_log_inverts_it(angle: float) -> None:
    rng = np.random.default_rng(1)
    axes = random_unit(rng, 20)
    vectors = axes * angle
    rotations = exp_so3(vectors)
    assert rotations.shape == (20, 3, 3)
    identity = np.broadcast_to(np.eye(3), rotations.shape)
    np.testing.assert_allclose(rotations @ rotations.transpose(0, 2, 1), identity, atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(rotations), 1.0, atol=1e-14)
    np.testing.assert_allclose(rotations @ axes[:, :, None], axes[:, :, None], atol=1e-14)
    recovered = log_so3(rotations)
    # near pi too: the angle from atan2, the axis's sign from what antisymmetry is left
    np.testing.assert_allclose(np.linalg.norm(recovered, axis=1), angle, atol=1e-10)
    np.testing.assert_allclose(recovered, vectors, atol=1e-10)
    np.testing.assert_allclose(exp_so3(recovered), rotations, atol=1e-10)


def test_exp_matches_rodrigues_and_the_matrix_exponential() -> None:
    from scipy.linalg import expm

    rng = np.random.default_rng(2)
    for vector in rng.normal(size=(10, 3)) * 1.5:
        np.testing.assert_allclose(exp_so3(vector), expm(skew(vector)), atol=1e-13)
    quarter = exp_so3(np.array([0.0, 0.0, np.pi / 2]))
    np.testing.assert_allclose(quarter @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-15)
    np.testing.assert_array_equal(exp_so3(np.zeros(3)), np.eye(3))


def test_exp_log_batch_shapes() -> None:
    rng = np.random.default_rng(3)
    vectors = rng.normal(size=(4, 5, 3))
    rotations = exp_so3(vectors)
    assert rotations.shape == (4, 5, 3, 3)
    vectors[0, 0] = [0.0, 0.0, np.pi]  # one near-pi entry inside a batch
    recovered = log_so3(exp_so3(vectors))
    assert recovered.shape == (4, 5, 3)
    np.testing.assert_allclose(exp_so3(recovered), exp_so3(vectors), atol=1e-10)


def test_log_of_identity_and_half_turns() -> None:
    np.testing.assert_array_equal(log_so3(np.eye(3)), np.zeros(3))
    for axis in np.eye(3):
        half_turn = 2.0 * np.outer(axis, axis) - np.eye(3)
        recovered = log_so3(half_turn)
        np.testing.assert_allclose(np.abs(recovered), np.pi * axis, atol=1e-12)


@pytest.mark.parametrize("angle", [0.0, 1e-7, 1e-4, 0.5, 2.0, 3.0])
def test_left_jacobian_matches_finite_differences(angle: float) -> None:
    rng = np.random.default_rng(4)
    r = random_unit(rng, 1)[0] * angle
    jacobian = left_jacobian_so3(r)
    eps = 1e-6
    numeric = np.zeros((3, 3))
    base = exp_so3(r)
    for i in range(3):
        d = np.zeros(3)
        d[i] = eps
        plus = log_so3(exp_so3(r + d) @ base.T)
        minus = log_so3(exp_so3(r - d) @ base.T)
        numeric[:, i] = (plus - minus) / (2 * eps)
    np.testing.assert_allclose(jacobian, numeric, atol=1e-8)


def test_left_jacobian_batch_and_identity_at_zero() -> None:
    np.testing.assert_array_equal(left_jacobian_so3(np.zeros(3)), np.eye(3))
    rng = np.random.default_rng(5)
    vectors = rng.normal(size=(6, 3))
    batch = left_jacobian_so3(vectors)
    for vector, single in zip(vectors, batch, strict=True):
        np.testing.assert_allclose(left_jacobian_so3(vector), single, atol=1e-15)


@pytest.mark.parametrize("angle", [1e-8, 0.999e-5, 1.001e-5, 1e-3, 1.0, 3.0])
def test_left_jacobian_equals_its_power_series(angle: float) -> None:
    # J = sum_n K^n / (n + 1)!, on both sides of the small-angle switch
    from math import factorial

    axis = random_unit(np.random.default_rng(8), 1)[0]
    k = skew(axis * angle)
    series = sum(np.linalg.matrix_power(k, n) / factorial(n + 1) for n in range(40))
    np.testing.assert_allclose(left_jacobian_so3(axis * angle), series, rtol=0, atol=1e-13)


def small_rig(seed: int = 6, vertices: int = 30, points: int = 3):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    neutral = rng.uniform(-0.05, 0.05, size=(vertices, 3))
    weights = rng.uniform(0.0, 1.0, size=(vertices, points))
    weights[rng.uniform(size=weights.shape) < 0.3] = 0.0
    weights /= np.maximum(1.0, weights.sum(axis=1, keepdims=True) * 1.2)
    pivots = rng.uniform(-0.03, 0.03, size=(points, 3))
    frames = random_frames(rng, points)
    return rng, neutral, weights, pivots, frames


def test_zero_pose_moves_nothing() -> None:
    _, neutral, weights, pivots, frames = small_rig()
    out = skin_displacements(neutral, weights, pivots, frames, np.zeros((3, 6)))
    assert out.shape == (30, 3)
    np.testing.assert_array_equal(out, 0.0)
    batch = skin_displacements(neutral, weights, pivots, frames, np.zeros((4, 3, 6)))
    assert batch.shape == (4, 30, 3)
    np.testing.assert_array_equal(batch, 0.0)


def test_skin_displacements_batch_equals_per_frame() -> None:
    rng, neutral, weights, pivots, frames = small_rig()
    poses = rng.normal(scale=[0.3] * 3 + [0.005] * 3, size=(5, 3, 6))
    poses[2] = 0.0
    poses[3, 1] = 0.0
    batch = skin_displacements(neutral, weights, pivots, frames, poses)
    for t in range(5):
        single = skin_displacements(neutral, weights, pivots, frames, poses[t])
        np.testing.assert_allclose(batch[t], single, atol=1e-15)


def test_skin_displacements_matches_the_lbs_formula() -> None:
    rng, neutral, weights, pivots, frames = small_rig()
    poses = rng.normal(scale=[0.4] * 3 + [0.004] * 3, size=(3, 6))
    expected = np.zeros_like(neutral)
    for j in range(3):
        rotation = exp_so3(frames[j] @ poses[j, :3])
        moved = pivots[j] + (neutral - pivots[j]) @ rotation.T + frames[j] @ poses[j, 3:]
        expected += weights[:, j : j + 1] * (moved - neutral)
    np.testing.assert_allclose(
        skin_displacements(neutral, weights, pivots, frames, poses), expected, atol=1e-15
    )
    np.testing.assert_allclose(world_rotations(frames, poses)[1], exp_so3(frames[1] @ poses[1, :3]))


def test_missing_weight_stays_on_the_skull() -> None:
    neutral = np.array([[0.01, 0.0, 0.0], [0.02, 0.0, 0.0], [0.03, 0.0, 0.0]])
    weights = np.array([[1.0], [0.25], [0.0]])
    frame = np.array([[np.eye(3)[1], np.eye(3)[2], np.eye(3)[0]]]).transpose(0, 2, 1)
    pose = np.array([[0.0, 0.0, 0.0, 0.001, 0.002, 0.003]])  # local translation only
    out = skin_displacements(neutral, weights, np.zeros((1, 3)), frame, pose)
    world = frame[0] @ pose[0, 3:]
    np.testing.assert_allclose(world, [0.003, 0.001, 0.002])
    np.testing.assert_allclose(out, [world, 0.25 * world, np.zeros(3)], atol=1e-15)
    # a half-weighted vertex under a pure rotation moves half way along the chord
    turn = np.array([[0.0, 0.0, np.pi / 2, 0.0, 0.0, 0.0]])
    rotated = skin_displacements(neutral, np.array([[1.0], [0.5], [0.0]]), np.zeros((1, 3)),
                                 np.eye(3)[None], turn)  # fmt: skip
    np.testing.assert_allclose(rotated[1], 0.5 * np.array([-0.02, 0.02, 0.0]), atol=1e-15)
    np.testing.assert_array_equal(rotated[2], 0.0)


def test_skin_jacobian_matches_finite_differences() -> None:
    rng, neutral, weights, pivots, frames = small_rig()
    poses = rng.normal(scale=[0.5] * 3 + [0.004] * 3, size=(3, 6))
    poses[2, :3] = 0.0  # linearise at a zero rotation too
    jacobian = skin_jacobian(neutral, weights, pivots, frames, poses)
    assert jacobian.shape == (30, 3, 3, 6)
    numeric = np.zeros_like(jacobian)
    for j in range(3):
        for c in range(6):
            eps = 1e-6 if c < 3 else 1e-7
            plus, minus = poses.copy(), poses.copy()
            plus[j, c] += eps
            minus[j, c] -= eps
            numeric[:, :, j, c] = (
                skin_displacements(neutral, weights, pivots, frames, plus)
                - skin_displacements(neutral, weights, pivots, frames, minus)
            ) / (2 * eps)
    np.testing.assert_allclose(jacobian, numeric, atol=1e-9)
    unweighted = weights == 0.0
    assert unweighted.any()
    assert np.all(jacobian.transpose(0, 2, 1, 3)[unweighted] == 0.0)


def test_skin_jacobian_at_zero_pose() -> None:
    _, neutral, weights, pivots, frames = small_rig()
    jacobian = skin_jacobian(neutral, weights, pivots, frames, np.zeros((3, 6)))
    for j in range(3):
        arm = neutral - pivots[j]
        np.testing.assert_allclose(
            jacobian[:, :, j, :3], weights[:, j, None, None] * (-skew(arm) @ frames[j]), atol=1e-15
        )
        np.testing.assert_allclose(
            jacobian[:, :, j, 3:], weights[:, j, None, None] * frames[j], atol=1e-15
        )


# --- sparse weights (K influences per vertex) -----------------------------------------------

SPARSE_VERTICES, SPARSE_POINTS, SPARSE_SLOTS = 40, 5, 3


def random_sparse_rig(seed: int = 40):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    neutral = rng.uniform(-0.05, 0.05, size=(SPARSE_VERTICES, 3))
    index = np.stack(
        [rng.choice(SPARSE_POINTS, SPARSE_SLOTS, replace=False) for _ in range(SPARSE_VERTICES)]
    )
    weight = rng.uniform(0.0, 1.0, size=(SPARSE_VERTICES, SPARSE_SLOTS))
    weight /= np.maximum(1.0, 1.3 * weight.sum(axis=1, keepdims=True))
    weight[rng.uniform(size=weight.shape) < 0.25] = 0.0
    weight[0] = 0.0  # a vertex no control point moves
    index[1, 2] = 0  # an unused slot: index 0, weight 0
    weight[1, 2] = 0.0
    pivots = rng.uniform(-0.03, 0.03, size=(SPARSE_POINTS, 3))
    frames = exp_so3(rng.normal(size=(SPARSE_POINTS, 3)))
    poses = rng.normal(scale=[0.4] * 3 + [0.004] * 3, size=(SPARSE_POINTS, 6))
    return neutral, index.astype(np.int64), weight, pivots, frames, poses


def test_sparse_skin_displacements_equal_dense_lbs() -> None:
    neutral, index, weight, pivots, frames, poses = random_sparse_rig()
    dense = Influences(index, weight, weight > 0).dense(SPARSE_POINTS)
    expected = skin_displacements(neutral, dense, pivots, frames, poses)
    reached = sparse_skin_displacements(neutral, index, weight, pivots, frames, poses)
    assert reached.shape == (SPARSE_VERTICES, 3)
    np.testing.assert_allclose(reached, expected, atol=1e-15)
    np.testing.assert_array_equal(reached[0], 0.0)
    zero = sparse_skin_displacements(neutral, index, weight, pivots, frames, np.zeros_like(poses))
    np.testing.assert_array_equal(zero, 0.0)


def test_slot_motions_are_each_point_alone_at_weight_one() -> None:
    neutral, index, _weight, pivots, frames, poses = random_sparse_rig()
    motion = slot_motions(neutral, index, pivots, frames, poses)
    assert motion.shape == (SPARSE_VERTICES, SPARSE_SLOTS, 3)
    for j in range(SPARSE_POINTS):
        alone = np.zeros((SPARSE_VERTICES, SPARSE_POINTS))
        alone[:, j] = 1.0
        full = skin_displacements(neutral, alone, pivots, frames, poses)
        uses = index == j
        np.testing.assert_allclose(
            motion[uses], np.repeat(full[:, None], SPARSE_SLOTS, 1)[uses], atol=1e-15
        )


def test_sparse_jacobian_equals_the_scattered_dense_jacobian() -> None:
    neutral, index, weight, pivots, frames, poses = random_sparse_rig()
    dense = skin_jacobian(
        neutral, Influences(index, weight, weight > 0).dense(SPARSE_POINTS), pivots, frames, poses
    )  # (U, 3, J, 6)
    sparse = sparse_skin_jacobian(neutral, index, weight, pivots, frames, poses)
    assert sparse.shape == (SPARSE_VERTICES, 3, SPARSE_SLOTS, 6)
    scattered = np.zeros_like(dense)
    for k in range(SPARSE_SLOTS):
        np.add.at(
            scattered.transpose(0, 2, 1, 3),
            (np.arange(SPARSE_VERTICES), index[:, k]),
            sparse[:, :, k],
        )
    np.testing.assert_allclose(scattered, dense, atol=1e-15)
    # slots with no weight have no derivative
    unused = weight == 0.0
    assert np.all(sparse.transpose(0, 2, 1, 3)[unused] == 0.0)


def test_sparse_jacobian_matches_finite_differences() -> None:
    neutral, index, weight, pivots, frames, poses = random_sparse_rig(41)
    jacobian = sparse_skin_jacobian(neutral, index, weight, pivots, frames, poses)
    for u, k in ((3, 0), (7, 1), (12, 2)):
        j = index[u, k]
        for c in range(6):
            eps = 1e-6 if c < 3 else 1e-7
            plus, minus = poses.copy(), poses.copy()
            plus[j, c] += eps
            minus[j, c] -= eps
            # the slot's own contribution: weight times that point's motion
            numeric = (
                weight[u, k]
                * (
                    slot_motions(neutral, index, pivots, frames, plus)[u, k]
                    - slot_motions(neutral, index, pivots, frames, minus)[u, k]
                )
                / (2 * eps)
            )
            np.testing.assert_allclose(jacobian[u, :, k, c], numeric, atol=1e-9)


def test_pose_affines_move_points_as_the_control_points_do() -> None:
    neutral, index, _, pivots, frames, poses = random_sparse_rig(43)
    affine = pose_affines(pivots, frames, poses)  # (J, 3, 4)
    homogeneous = np.concatenate([neutral, np.ones((len(neutral), 1))], axis=1)
    moved = np.einsum("ukab,ub->uka", affine[index], homogeneous)
    np.testing.assert_allclose(
        moved, slot_motions(neutral, index, pivots, frames, poses), atol=1e-15
    )
    assert np.all(pose_affines(pivots, frames, np.zeros_like(poses)) == 0.0)


def test_pose_affine_jacobians_match_finite_differences() -> None:
    _, _, _, pivots, frames, poses = random_sparse_rig(44)
    jacobian = pose_affine_jacobians(pivots, frames, poses)  # (J, 6, 3, 4)
    assert jacobian.shape == (len(pivots), 6, 3, 4)
    for j in range(len(pivots)):
        for c in range(6):
            eps = 1e-6 if c < 3 else 1e-7
            plus, minus = poses.copy(), poses.copy()
            plus[j, c] += eps
            minus[j, c] -= eps
            numeric = (pose_affines(pivots, frames, plus) - pose_affines(pivots, frames, minus)) / (
                2 * eps
            )
            np.testing.assert_allclose(jacobian[j, c], numeric[j], atol=1e-8)
            others = np.delete(numeric, j, axis=0)
            assert np.all(others == 0.0)  # a pose moves only its own control point's map
