"""Sparse influence lists: dense weights, and FK/Jacobian equal to facekit.kinematics."""

from __future__ import annotations

import numpy as np

from facekit.design.influences import (
    Influences,
    skin_from_influences,
    skin_jacobian_from_influences,
    slot_motion,
)
from facekit.kinematics import exp_so3, skin_displacements, skin_jacobian

NUM_VERTICES, NUM_POINTS, NUM_SLOTS = 40, 5, 3


def random_influences(seed: int = 40):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    neutral = rng.uniform(-0.05, 0.05, size=(NUM_VERTICES, 3))
    index = np.stack(
        [rng.choice(NUM_POINTS, NUM_SLOTS, replace=False) for _ in range(NUM_VERTICES)]
    )
    weight = rng.uniform(0.0, 1.0, size=(NUM_VERTICES, NUM_SLOTS))
    weight /= np.maximum(1.0, 1.3 * weight.sum(axis=1, keepdims=True))
    weight[rng.uniform(size=weight.shape) < 0.25] = 0.0
    weight[0] = 0.0  # a vertex no control point moves
    index[1, 2] = 0  # an unused slot: index 0, weight 0
    weight[1, 2] = 0.0
    free = weight > 0
    influences = Influences(index.astype(np.int64), weight, free)
    pivots = rng.uniform(-0.03, 0.03, size=(NUM_POINTS, 3))
    frames = exp_so3(rng.normal(size=(NUM_POINTS, 3)))
    poses = rng.normal(scale=[0.4] * 3 + [0.004] * 3, size=(NUM_POINTS, 6))
    return neutral, influences, pivots, frames, poses


def test_dense_weights() -> None:
    _, influences, *_ = random_influences()
    dense = influences.dense(NUM_POINTS)
    assert dense.shape == (NUM_VERTICES, NUM_POINTS)
    for u in range(NUM_VERTICES):
        expected = np.zeros(NUM_POINTS)
        for k in range(NUM_SLOTS):
            expected[influences.index[u, k]] += influences.weight[u, k]
        np.testing.assert_allclose(dense[u], expected)
    np.testing.assert_allclose(dense.sum(axis=1), influences.weight.sum(axis=1))
    assert influences.num_slots == NUM_SLOTS
    # more control points than any slot uses: extra zero columns
    assert np.all(influences.dense(NUM_POINTS + 2)[:, NUM_POINTS:] == 0.0)


def test_dense_adds_repeated_slots() -> None:
    influences = Influences(
        np.array([[2, 2], [0, 1]]), np.array([[0.25, 0.5], [0.0, 0.75]]), np.ones((2, 2), bool)
    )
    np.testing.assert_allclose(influences.dense(3), [[0.0, 0.0, 0.75], [0.0, 0.75, 0.0]])


def test_with_weight_keeps_the_lists() -> None:
    _, influences, *_ = random_influences()
    updated = influences.with_weight(influences.weight * 0.5)
    assert updated.index is influences.index and updated.free is influences.free
    np.testing.assert_allclose(updated.weight, influences.weight * 0.5)
    assert updated.weight.dtype == np.float64


def test_skin_from_influences_equals_dense_lbs() -> None:
    neutral, influences, pivots, frames, poses = random_influences()
    dense = influences.dense(NUM_POINTS)
    expected = skin_displacements(neutral, dense, pivots, frames, poses)
    reached = skin_from_influences(neutral, influences, pivots, frames, poses)
    assert reached.shape == (NUM_VERTICES, 3)
    np.testing.assert_allclose(reached, expected, atol=1e-15)
    np.testing.assert_array_equal(reached[0], 0.0)
    zero = skin_from_influences(neutral, influences, pivots, frames, np.zeros_like(poses))
    np.testing.assert_array_equal(zero, 0.0)


def test_slot_motion_is_each_point_alone_at_weight_one() -> None:
    neutral, influences, pivots, frames, poses = random_influences()
    motion = slot_motion(neutral, influences, pivots, frames, poses)
    assert motion.shape == (NUM_VERTICES, NUM_SLOTS, 3)
    for j in range(NUM_POINTS):
        alone = np.zeros((NUM_VERTICES, NUM_POINTS))
        alone[:, j] = 1.0
        full = skin_displacements(neutral, alone, pivots, frames, poses)
        uses = influences.index == j
        np.testing.assert_allclose(
            motion[uses], np.repeat(full[:, None], NUM_SLOTS, 1)[uses], atol=1e-15
        )


def test_jacobian_from_influences_equals_the_scattered_dense_jacobian() -> None:
    neutral, influences, pivots, frames, poses = random_influences()
    dense = skin_jacobian(
        neutral, influences.dense(NUM_POINTS), pivots, frames, poses
    )  # (U, 3, J, 6)
    sparse = skin_jacobian_from_influences(neutral, influences, pivots, frames, poses)
    assert sparse.shape == (NUM_VERTICES, 3, NUM_SLOTS, 6)
    scattered = np.zeros_like(dense)
    for k in range(NUM_SLOTS):
        np.add.at(
            scattered.transpose(0, 2, 1, 3),
            (np.arange(NUM_VERTICES), influences.index[:, k]),
            sparse[:, :, k],
        )
    np.testing.assert_allclose(scattered, dense, atol=1e-15)
    # slots with no weight have no derivative
    unused = influences.weight == 0.0
    assert np.all(sparse.transpose(0, 2, 1, 3)[unused] == 0.0)


def test_jacobian_from_influences_matches_finite_differences() -> None:
    neutral, influences, pivots, frames, poses = random_influences(41)
    jacobian = skin_jacobian_from_influences(neutral, influences, pivots, frames, poses)
    for u, k in ((3, 0), (7, 1), (12, 2)):
        j = influences.index[u, k]
        for c in range(6):
            eps = 1e-6 if c < 3 else 1e-7
            plus, minus = poses.copy(), poses.copy()
            plus[j, c] += eps
            minus[j, c] -= eps
            # the slot's own contribution: weight times that point's motion
            numeric = (
                influences.weight[u, k]
                * (
                    slot_motion(neutral, influences, pivots, frames, plus)[u, k]
                    - slot_motion(neutral, influences, pivots, frames, minus)[u, k]
                )
                / (2 * eps)
            )
            np.testing.assert_allclose(jacobian[u, :, k, c], numeric, atol=1e-9)
