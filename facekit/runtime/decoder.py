"""The robot blendshape decoder: ARKit coefficients -> the skin the robot should show.

The robot cannot show the rig's blendshapes exactly; the design layer stores, per blendshape,
the displacement the robot *reaches* (``spec.blendshapes``, forward kinematics of
``spec.blendshape_commands``). The decoder blends those reached displacements linearly, so its
output is a target the robot can (nearly) reach: the reference for IK and tracking.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..coefficients.values import as_coefficients
from ..spec.model import RobotSpec

FloatArray = NDArray[np.float64]


def coefficient_columns(spec: RobotSpec) -> NDArray[np.int64]:
    """(B,) column of each of the spec's blendshapes in a (..., 51) coefficient array."""
    return np.array([BLENDSHAPE_NAMES.index(n) for n in spec.blendshape_names], dtype=np.int64)


class RobotDecoder:
    """Linear blend of a robot's reached blendshapes.

    Args:
        spec: the robot. Blendshapes it lacks (a spec may carry a subset of the 51) move
            nothing; they are listed in :attr:`missing_names`.
    """

    def __init__(self, spec: RobotSpec) -> None:
        self.spec = spec
        self.columns = coefficient_columns(spec)
        self._basis = np.ascontiguousarray(spec.blendshapes.reshape(len(self.columns), -1))
        self.missing_names: tuple[str, ...] = tuple(
            n for n in BLENDSHAPE_NAMES if n not in spec.blendshape_names
        )

    @property
    def num_vertices(self) -> int:
        """U."""
        return len(self.spec.neutral)

    def spec_coefficients(self, coefficients: FloatArray) -> FloatArray:
        """The spec's own coefficient columns (..., B) of (..., 51) coefficients."""
        return as_coefficients(coefficients)[..., self.columns]

    def decode(self, coefficients: FloatArray, dtype: type = np.float64) -> NDArray[np.floating]:
        """Skin targets for coefficients.

        Args:
            coefficients: (51,) or (T, 51) in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
            dtype: output dtype (``np.float32`` halves the memory of long batches).

        Returns:
            (U, 3) or (T, U, 3) displacements from the neutral face [m].
        """
        values = self.spec_coefficients(coefficients)
        flat: NDArray[np.floating] = (values @ self._basis).astype(dtype, copy=False)
        return flat.reshape(*values.shape[:-1], self.num_vertices, 3)

    def vertices(self, coefficients: FloatArray) -> FloatArray:
        """Absolute skin positions (U, 3) or (T, U, 3) [m]: neutral plus :meth:`decode`."""
        return self.spec.neutral + self.decode(coefficients)
