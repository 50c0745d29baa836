"""Sparse influence lists: their dense weights (their FK is tested in test_kinematics.py)."""

from __future__ import annotations

import numpy as np
from test_kinematics import SPARSE_POINTS as NUM_POINTS
from test_kinematics import SPARSE_SLOTS as NUM_SLOTS
from test_kinematics import SPARSE_VERTICES as NUM_VERTICES
from test_kinematics import random_sparse_rig

from facekit.design.influences import Influences


def random_influences(seed: int = 40):  # type: ignore[no-untyped-def]
    """test_kinematics' random sparse rig, its influence lists as :class:`Influences`."""
    neutral, index, weight, pivots, frames, poses = random_sparse_rig(seed)
    return neutral, Influences(index, weight, weight > 0), pivots, frames, poses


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
