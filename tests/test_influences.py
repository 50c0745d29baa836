"""Sparse influence lists: their dense weights (their FK is tested in test_kinematics.py)."""

from __future__ import annotations

import numpy as np

from facekit.design.influences import Influences
from facekit.kinematics import exp_so3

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
