"""Sparse skinning weights as per-vertex influence lists, with their exact FK and Jacobian.

The design optimiser works on at most ``K`` influences per vertex, so its forward kinematics
and Jacobians are (U, K)-shaped rather than (U, J); the dense (U, J) form that the spec stores
is :meth:`Influences.dense`. Same kinematics as :mod:`facekit.kinematics`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kinematics import left_jacobian_so3, pose_motions, skew, world_rotations

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Influences:
    """Which control points may move each vertex, and by how much.

    Attributes:
        index: (U, K) control-point index per slot; unused slots point at 0 with weight 0.
        weight: (U, K) non-negative weights, rows summing to at most 1.
        free: (U, K) True where the optimiser may change the weight (False: fixed, e.g. an
            eyeball's rigid 1, or an unused slot).
    """

    index: NDArray[np.int64]
    weight: FloatArray
    free: NDArray[np.bool_]

    @property
    def num_slots(self) -> int:
        """K, influences per vertex."""
        return int(self.index.shape[1])

    def dense(self, num_points: int) -> FloatArray:
        """(U, J) dense weights."""
        out = np.zeros((len(self.index), num_points))
        np.add.at(
            out,
            (np.repeat(np.arange(len(self.index)), self.num_slots), self.index.ravel()),
            self.weight.ravel(),
        )
        return out

    def with_weight(self, weight: FloatArray) -> Influences:
        """The same influence lists with new weights."""
        return Influences(self.index, np.asarray(weight, dtype=np.float64), self.free)


def slot_motion(
    neutral: FloatArray,
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """(U, K, 3) metres: where each slot's control point alone would move each vertex (weight 1).

    Args:
        neutral: (U, 3) metres.
        influences: the influence lists (weights unused).
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m].
    """
    rotations, translations = pose_motions(frames, poses)  # (J, 3, 3), (J, 3)
    index = influences.index
    local = neutral[:, None, :] - pivots[index]  # (U, K, 3)
    return np.einsum("ukab,ukb->uka", rotations[index], local) + translations[index]


def skin_from_influences(
    neutral: FloatArray,
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """(U, 3) metres: exact LBS displacement (same as :func:`facekit.kinematics.skin_displacements`)."""
    motion = slot_motion(neutral, influences, pivots, frames, poses)
    return np.einsum("uk,uka->ua", influences.weight, motion)


def skin_jacobian_from_influences(
    neutral: FloatArray,
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """(U, 3, K, 6): d displacement / d pose of each slot's control point."""
    rotations = world_rotations(frames, poses)  # (J, 3, 3)
    world_vectors = np.einsum("jab,jb->ja", frames, poses[:, :3])
    rotation_jacobians = left_jacobian_so3(world_vectors) @ frames  # (J, 3, 3)
    index = influences.index
    rotated = np.einsum("ukab,ukb->uka", rotations[index], neutral[:, None, :] - pivots[index])
    w = influences.weight[:, :, None, None]
    out = np.empty((len(index), influences.num_slots, 3, 6))
    out[..., :3] = w * np.einsum("ukab,ukbc->ukac", -skew(rotated), rotation_jacobians[index])
    out[..., 3:] = w * frames[index]
    return out.transpose(0, 2, 1, 3)
