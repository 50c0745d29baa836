"""A robot's exact skin as a linear map of its commands plus a small rotation remainder.

The LBS displacement of vertex ``i`` (see :mod:`facekit.kinematics`) is
``sum_j w_ij ((R_j - I)(x_i - p_j) + F_j t_j)``. Translations are linear in the commands and
``R_j - I = [w_j]x + h(w_j)`` with ``w_j`` the joint's world rotation vector (linear in the
commands) and ``h(w) = exp([w]x) - I - [w]x`` of second order in ``|w|``. Hence, exactly::

    d(u) = L u + Phi h(u)

with ``L`` (3U, A) the Jacobian at neutral and ``Phi`` (3U, 9R) mapping the remainders of the R
rotating control points to displacements. Everything the runtime does with skin (IK objective
and gradient, simulated skin) uses this split: the large matrices are fixed at build time and
per frame only R small rotations are evaluated. The split is exact, not an approximation; the
tests check it against :func:`facekit.kinematics.skin_displacements`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kinematics import skew, skin_jacobian
from ..spec.model import RobotSpec

FloatArray = NDArray[np.float64]

_IDENTITY = np.eye(3)
# m(M) = (M21 - M12, M02 - M20, M10 - M01) on row-major flattened matrices
_VEE_PLUS = np.array([7, 2, 3])
_VEE_MINUS = np.array([5, 6, 1])


def rotation_terms(vectors: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Rodrigues terms of rotation vectors (..., 3) [rad].

    Returns:
        ``R = exp([w]x)``, the remainder ``R - I - [w]x`` and the left Jacobian ``J_l(w)``,
        each (..., 3, 3).
    """
    w = np.asarray(vectors, dtype=np.float64)
    squared = np.einsum("...i,...i->...", w, w)[..., None, None]
    # series below 1e-4 rad keep the coefficients exact to rounding
    safe = np.maximum(np.sqrt(squared), 1e-4)
    sine, cosine = np.sin(safe), np.cos(safe)
    small = squared < 1e-8
    a = np.where(small, 1.0 - squared / 6.0, sine / safe)
    b = np.where(small, 0.5 - squared / 24.0, (1.0 - cosine) / (safe * safe))
    c = np.where(small, 1.0 / 6.0 - squared / 120.0, (safe - sine) / (safe * safe * safe))
    outer = w[..., :, None] * w[..., None, :] - squared * _IDENTITY  # [w]x^2
    k = skew(w)
    remainder = (a - 1.0) * k + b * outer
    return _IDENTITY + k + remainder, remainder, _IDENTITY + b * k + c * outer


def vee_of_antisymmetric(matrices: FloatArray) -> FloatArray:
    """``m(M)`` (..., 3) with ``<[v]x, M> = v . m(M)`` for matrices (..., 3, 3)."""
    flat = matrices.reshape(*matrices.shape[:-2], 9)
    return flat[..., _VEE_PLUS] - flat[..., _VEE_MINUS]


def rotation_remainder(vectors: FloatArray) -> FloatArray:
    """``exp([w]x) - I - [w]x`` for rotation vectors (..., 3) [rad]: (..., 3, 3)."""
    return rotation_terms(vectors)[1]


def remainder_gradient(
    rotation: FloatArray, left_jacobian: FloatArray, weights: FloatArray
) -> FloatArray:
    """Gradient of ``<h(w), Z>`` with respect to the rotation vector ``w``: (..., 3).

    Args:
        rotation: (..., 3, 3) ``R = exp([w]x)`` (from :func:`rotation_terms`).
        left_jacobian: (..., 3, 3) ``J_l(w)``.
        weights: (..., 3, 3) the matrices ``Z``.

    Uses ``dR/dw_k = [J_l e_k]x R``, so the gradient is ``J_l' m(Z R') - m(Z)``
    (:func:`vee_of_antisymmetric`).
    """
    z, r = weights, rotation
    if z[..., 0, 0].size <= 64:  # few matrices: one small batched product has less overhead
        through = vee_of_antisymmetric(z @ np.swapaxes(r, -1, -2))
        return np.einsum("...ik,...i->...k", left_jacobian, through) - vee_of_antisymmetric(z)
    # many: m(Z R') entry by entry, (Z R')_ab = sum_j Z_aj R_bj
    through = np.stack(
        [
            np.einsum("...j,...j->...", z[..., 2, :], r[..., 1, :])
            - np.einsum("...j,...j->...", z[..., 1, :], r[..., 2, :]),
            np.einsum("...j,...j->...", z[..., 0, :], r[..., 2, :])
            - np.einsum("...j,...j->...", z[..., 2, :], r[..., 0, :]),
            np.einsum("...j,...j->...", z[..., 1, :], r[..., 0, :])
            - np.einsum("...j,...j->...", z[..., 0, :], r[..., 1, :]),
        ],
        axis=-1,
    )
    return np.einsum("...ik,...i->...k", left_jacobian, through) - vee_of_antisymmetric(weights)


@dataclass(frozen=True)
class SkinModel:
    """The exact skin of a robot, split into a linear part and a rotation remainder.

    Attributes:
        linear: (3U, A) metres per unit command, the skin Jacobian at the neutral pose (rows
            ``3 i + axis``; neck columns are zero).
        rotation_basis: (3U, 9R) metres, maps the flattened remainders ``h`` of the rotating
            control points to displacements.
        rotation_maps: (R, 3, A) radians per unit command, each rotating control point's world
            rotation vector as a linear map of the commands.
        rotating_points: (R,) indices of the control points with rotation.
    """

    linear: FloatArray
    rotation_basis: FloatArray
    rotation_maps: FloatArray
    rotating_points: NDArray[np.int64]

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> SkinModel:
        """Precompute the split for ``spec`` (cost ~ U J A, once)."""
        pivots, frames, _ = spec.control_point_arrays()
        num_vertices, num_points = spec.weights.shape
        actuation = spec.actuation_matrix  # (6J, A)
        jacobian = skin_jacobian(
            spec.neutral, spec.weights, pivots, frames, np.zeros((num_points, 6))
        )
        linear = jacobian.reshape(3 * num_vertices, 6 * num_points) @ actuation
        local_rotation = actuation.reshape(num_points, 6, -1)[:, :3, :]  # (J, 3, A)
        world_rotation = np.einsum("jab,jbk->jak", frames, local_rotation)
        rotating = np.nonzero(np.any(world_rotation != 0.0, axis=(1, 2)))[0]
        basis = np.zeros((num_vertices, 3, len(rotating), 3, 3))
        for r, j in enumerate(rotating):
            offsets = spec.neutral - pivots[j]  # (U, 3)
            weighted = spec.weights[:, j, None] * offsets  # (U, 3)
            for axis in range(3):
                # ((R - I) x)_axis = sum_b (R - I)[axis, b] x_b
                basis[:, axis, r, axis, :] = weighted
        return cls(
            linear=np.ascontiguousarray(linear),
            rotation_basis=np.ascontiguousarray(basis.reshape(3 * num_vertices, 9 * len(rotating))),
            rotation_maps=np.ascontiguousarray(world_rotation[rotating]),
            rotating_points=rotating.astype(np.int64),
        )

    @property
    def num_rotating(self) -> int:
        """R, the number of control points that rotate."""
        return len(self.rotating_points)

    def rotation_vectors(self, commands: FloatArray) -> FloatArray:
        """World rotation vectors (..., R, 3) [rad] of the rotating points for commands (..., A)."""
        return np.einsum("rka,...a->...rk", self.rotation_maps, commands)

    def remainder(self, commands: FloatArray) -> FloatArray:
        """Flattened rotation remainders ``h`` (..., 9R) for commands (..., A)."""
        rest = rotation_remainder(self.rotation_vectors(np.asarray(commands, dtype=np.float64)))
        return rest.reshape(*rest.shape[:-3], 9 * self.num_rotating)

    def displacements(self, commands: FloatArray) -> FloatArray:
        """Exact skin displacements (T, U, 3) [m] for commands (T, A)."""
        u = np.asarray(commands, dtype=np.float64)
        flat = u @ self.linear.T
        if self.num_rotating:
            flat += self.remainder(u) @ self.rotation_basis.T
        return flat.reshape(len(u), -1, 3)
