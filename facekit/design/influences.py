"""Sparse skinning weights as per-vertex influence lists.

The design optimiser works on at most ``K`` influences per vertex, so its forward kinematics
and Jacobians are (U, K)-shaped rather than (U, J): :func:`facekit.kinematics.slot_motions`,
:func:`~facekit.kinematics.sparse_skin_displacements` and
:func:`~facekit.kinematics.sparse_skin_jacobian` of ``influences.index`` and
``influences.weight``. The dense (U, J) form that the spec stores is :meth:`Influences.dense`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import DesignError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Influences:
    """Which control points may move each vertex, and by how much.

    Attributes:
        index: (U, K) control-point index per slot; unused slots point at 0 with weight 0.
        weight: (U, K) non-negative weights, rows summing to at most 1.
        free: (U, K) True where the optimiser may change the weight (False: fixed, e.g. an
            eyeball's rigid 1, or an unused slot).
        upper: (U, K) the most weight each slot may take (e.g. an eyeball joint's on eyelid
            skin: how much that skin follows the gaze), or None: 1 everywhere.
    """

    index: NDArray[np.int64]
    weight: FloatArray
    free: NDArray[np.bool_]
    upper: FloatArray | None = None

    def __post_init__(self) -> None:
        shape = self.index.shape
        if self.weight.shape != shape or self.free.shape != shape:
            raise DesignError(
                f"influence index, weight and free must share one (U, K) shape; got "
                f"{shape}, {self.weight.shape}, {self.free.shape}"
            )
        if self.upper is not None and self.upper.shape != shape:
            raise DesignError(
                f"influence upper bounds must be (U, K) = {shape}, got {self.upper.shape}"
            )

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
        return Influences(self.index, np.asarray(weight, dtype=np.float64), self.free, self.upper)
