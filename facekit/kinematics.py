"""Exact forward kinematics of LBS-skinned B6DOF control points, and its Jacobian.

LBS here (and everywhere in facekit) is linear blend skinning; the blend of blendshapes that the
runtime decodes coefficients with is :mod:`facekit.runtime.decoder`'s blendshape basis.

A control point ``j`` has a pivot ``p_j`` (3,) metres and a local frame ``F_j`` (3, 3) whose
columns are its local axes in the face's frame. Its pose is a 6-vector in that local frame:
``(rx, ry, rz)`` a rotation vector in radians, then ``(tx, ty, tz)`` a translation in metres.
A point ``x`` rigidly attached to it moves to ``p + R (x - p) + F t`` with
``R = exp(F [r]x F^T)``. Skin vertices follow linear blend skinning: vertex ``i`` moves by
``sum_j w_ij ((R_j - I)(x_i - p_j) + F_j t_j)``; the weight it lacks to 1 stays on the fixed
skull. Shared by the design optimiser and the runtime IK, so both use the same FK.

Two forms of the skinning weights, one kinematics:

* dense, (U, J) weights (what the spec stores): :func:`skin_displacements`,
  :func:`skin_jacobian`;
* sparse, ``K`` influences per vertex as (U, K) control-point indices and weights (what the
  design optimiser works on; see :class:`facekit.design.influences.Influences`):
  :func:`slot_motions`, :func:`sparse_skin_displacements`, :func:`sparse_skin_jacobian`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

_SMALL_ANGLE = 1e-8


def skew(vectors: FloatArray) -> FloatArray:
    """Cross-product matrices: (..., 3) -> (..., 3, 3) with ``skew(a) @ b == a x b``."""
    v = np.asarray(vectors, dtype=np.float64)
    out = np.zeros((*v.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def exp_so3(rotation_vectors: FloatArray) -> FloatArray:
    """Rotation matrices from rotation vectors (Rodrigues): (..., 3) radians -> (..., 3, 3)."""
    r = np.asarray(rotation_vectors, dtype=np.float64)
    theta = np.linalg.norm(r, axis=-1)[..., None, None]
    k = skew(r)
    k2 = k @ k
    small = theta < _SMALL_ANGLE
    safe = np.where(small, 1.0, theta)
    a = np.where(small, 1.0 - theta**2 / 6.0, np.sin(safe) / safe)
    # 2 sin^2(t/2) rather than 1 - cos(t), which cancels to few digits at small angles
    b = np.where(small, 0.5 - theta**2 / 24.0, 2.0 * np.sin(safe / 2.0) ** 2 / safe**2)
    return np.eye(3) + a * k + b * k2


def log_so3(rotations: FloatArray) -> FloatArray:
    """Rotation vectors from rotation matrices: (..., 3, 3) -> (..., 3) radians, angle <= pi."""
    m = np.asarray(rotations, dtype=np.float64)
    cos = np.clip((np.trace(m, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    vee = np.stack(
        [m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]],
        axis=-1,
    )
    # sin from the antisymmetric part and atan2: arccos(cos) alone loses the angle's accuracy
    # near pi, where theta / sin(theta) then amplifies the error (1e-4 rad at pi - 1e-6).
    sin = np.linalg.norm(vee, axis=-1) / 2.0
    theta = np.arctan2(sin, cos)
    small = sin < 1e-6
    scale = np.where(small, 0.5 + theta**2 / 12.0, theta / (2.0 * np.where(small, 1.0, sin)))
    out = vee * scale[..., None]
    # Near pi the antisymmetric part vanishes; recover the axis from the symmetric part and
    # its sign from what is left of the antisymmetric part.
    near_pi = small & (cos < 0.0)
    if np.any(near_pi):
        part = m[near_pi]
        sym = (part + np.swapaxes(part, -1, -2)) / 4.0 + np.eye(3) / 2.0
        axis_index = np.argmax(np.diagonal(sym, axis1=-2, axis2=-1), axis=-1)
        axes = sym[np.arange(len(sym)), :, axis_index]
        axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
        axes *= np.where(np.sum(axes * vee[near_pi], axis=-1) < 0.0, -1.0, 1.0)[..., None]
        out[near_pi] = axes * theta[near_pi][..., None]
    return out


def left_jacobian_so3(rotation_vectors: FloatArray) -> FloatArray:
    """Left Jacobian of SO(3): (..., 3) -> (..., 3, 3), ``exp(r + d) ~ exp(J d) exp(r)``."""
    r = np.asarray(rotation_vectors, dtype=np.float64)
    theta = np.linalg.norm(r, axis=-1)[..., None, None]
    k = skew(r)
    small = theta < 1e-5
    safe = np.where(small, 1.0, theta)
    a = np.where(small, 0.5 - theta**2 / 24.0, 2.0 * np.sin(safe / 2.0) ** 2 / safe**2)
    b = np.where(small, 1.0 / 6.0 - theta**2 / 120.0, (safe - np.sin(safe)) / safe**3)
    return np.eye(3) + a * k + b * (k @ k)


def world_rotations(frames: FloatArray, poses: FloatArray) -> FloatArray:
    """World rotation matrices of control points: frames (J, 3, 3), poses (..., J, 6) -> (..., J, 3, 3)."""
    world_vectors = np.einsum("jab,...jb->...ja", frames, poses[..., :3])
    return exp_so3(world_vectors)


def pose_motions(frames: FloatArray, poses: FloatArray) -> tuple[FloatArray, FloatArray]:
    """What each control point's pose does to a point ``x``: ``M (x - pivot) + t``.

    Args:
        frames: (J, 3, 3) local axes as columns.
        poses: (..., J, 6) local poses [rad, m].

    Returns:
        ``M = R - I`` (..., J, 3, 3) and the world translation ``t`` (..., J, 3) [m].
    """
    poses = np.asarray(poses, dtype=np.float64)
    translations = np.einsum("jab,...jb->...ja", frames, poses[..., 3:])
    return world_rotations(frames, poses) - np.eye(3), translations


def skin_displacements(
    neutral: FloatArray,
    weights: FloatArray,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """Exact LBS displacement of every vertex.

    Args:
        neutral: (U, 3) metres.
        weights: (U, J) skinning weights, non-negative, rows summing to at most 1.
        pivots: (J, 3) metres.
        frames: (J, 3, 3) local axes as columns.
        poses: (J, 6) or (T, J, 6) local poses [rad, m].

    Returns:
        (U, 3) or (T, U, 3) metres: skinned position minus neutral.
    """
    poses = np.asarray(poses, dtype=np.float64)
    single = poses.ndim == 2
    batch = poses[None] if single else poses
    rotations, translations = pose_motions(frames, batch)  # (T, J, 3, 3), (T, J, 3)
    out = np.zeros((len(batch), len(neutral), 3))
    active = np.nonzero(np.any(batch != 0.0, axis=(0, 2)))[0]
    for j in active:
        rows = np.nonzero(weights[:, j])[0]
        if rows.size == 0:
            continue
        local = neutral[rows] - pivots[j]  # (n, 3)
        moved = np.einsum("tab,nb->tna", rotations[:, j], local) + translations[:, j, None, :]
        out[:, rows] += weights[rows, j][None, :, None] * moved
    return out[0] if single else out


def skin_jacobian(
    neutral: FloatArray,
    weights: FloatArray,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """Jacobian of :func:`skin_displacements` with respect to the local poses.

    Args:
        neutral: (U, 3) metres.
        weights: (U, J).
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m] to linearise at.

    Returns:
        (U, 3, J, 6): d displacement [m] / d pose [rad or m].
    """
    num_vertices, num_points = weights.shape
    rotations, rotation_jacobians = _rotation_jacobians(frames, poses)
    out = np.zeros((num_vertices, 3, num_points, 6))
    for j in range(num_points):
        rows = np.nonzero(weights[:, j])[0]
        if rows.size == 0:
            continue
        rotated = (neutral[rows] - pivots[j]) @ rotations[j].T  # (n, 3)
        w = weights[rows, j][:, None, None]
        out[rows, :, j, :3] = w * (-skew(rotated) @ rotation_jacobians[j])
        out[rows, :, j, 3:] = w * frames[j][None]
    return out


def _rotation_jacobians(frames: FloatArray, poses: FloatArray) -> tuple[FloatArray, FloatArray]:
    """World rotations (J, 3, 3) and d world rotation vector / d local rotation (J, 3, 3)."""
    rotations = world_rotations(frames, np.asarray(poses, dtype=np.float64))
    world_vectors = np.einsum("jab,jb->ja", frames, poses[:, :3])
    return rotations, left_jacobian_so3(world_vectors) @ frames


def pose_affines(pivots: FloatArray, frames: FloatArray, poses: FloatArray) -> FloatArray:
    """Each control point's motion of a point as one affine map: ``M (x - p) + t = A [x; 1]``.

    LBS displacements are linear in these maps: vertex ``i`` moves by
    ``sum_j w_ij A_j [x_i; 1]``, which is what lets a least-squares fit over the vertices be
    reduced exactly to moments of the vertices (see :mod:`facekit.design.pose_fit`).

    Args:
        pivots: (J, 3) metres.
        frames: (J, 3, 3) local axes as columns.
        poses: (J, 6) local poses [rad, m].

    Returns:
        (J, 3, 4): ``[R - I | t - (R - I) p]``, 0 at the rest pose [-, m].
    """
    motions, translations = pose_motions(frames, poses)
    out = np.empty((len(pivots), 3, 4))
    out[:, :, :3] = motions
    out[:, :, 3] = translations - np.einsum("jab,jb->ja", motions, pivots)
    return out


def pose_affine_jacobians(pivots: FloatArray, frames: FloatArray, poses: FloatArray) -> FloatArray:
    """Derivative of :func:`pose_affines` with respect to each control point's own pose.

    Args:
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m] to linearise at.

    Returns:
        (J, 6, 3, 4): d affine map / d pose component [per rad or per m].
    """
    rotations, rotation_jacobians = _rotation_jacobians(frames, np.asarray(poses, dtype=np.float64))
    # d(R y) = [w]x R y with w the world rotation-vector change, the columns of
    # rotation_jacobians per local component; so dA = [w]x [R | -R p] for a rotation.
    rigid = np.empty((len(pivots), 3, 4))
    rigid[:, :, :3] = rotations
    rigid[:, :, 3] = -np.einsum("jab,jb->ja", rotations, pivots)
    axes = skew(np.swapaxes(rotation_jacobians, 1, 2))  # (J, 3 components, 3, 3)
    out = np.zeros((len(pivots), 6, 3, 4))
    out[:, :3] = np.einsum("jcab,jbd->jcad", axes, rigid)
    out[:, 3:, :, 3] = np.swapaxes(frames, 1, 2)
    return out


def slot_motions(
    neutral: FloatArray,
    index: NDArray[np.int64],
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """Where each influence's control point alone (at weight 1) would move each vertex.

    Args:
        neutral: (U, 3) metres.
        index: (U, K) control-point index of each vertex's influences.
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m].

    Returns:
        (U, K, 3) metres.
    """
    rotations, translations = pose_motions(frames, poses)  # (J, 3, 3), (J, 3)
    local = neutral[:, None, :] - pivots[index]  # (U, K, 3)
    return np.einsum("ukab,ukb->uka", rotations[index], local) + translations[index]


def sparse_skin_displacements(
    neutral: FloatArray,
    index: NDArray[np.int64],
    weight: FloatArray,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """Exact LBS displacement from sparse weights (:func:`skin_displacements` of the dense form).

    Args:
        neutral: (U, 3) metres.
        index: (U, K) control-point index of each vertex's influences.
        weight: (U, K) their weights, non-negative, rows summing to at most 1.
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m].

    Returns:
        (U, 3) metres.
    """
    motion = slot_motions(neutral, index, pivots, frames, poses)
    return np.einsum("uk,uka->ua", weight, motion)


def sparse_skin_jacobian(
    neutral: FloatArray,
    index: NDArray[np.int64],
    weight: FloatArray,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
) -> FloatArray:
    """Jacobian of :func:`sparse_skin_displacements` with respect to the influences' poses.

    Args:
        neutral: (U, 3) metres.
        index: (U, K) control-point index of each vertex's influences.
        weight: (U, K) their weights.
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (J, 6) local poses [rad, m] to linearise at.

    Returns:
        (U, 3, K, 6): d displacement [m] / d pose of each influence's control point [rad or m].
    """
    rotations, rotation_jacobians = _rotation_jacobians(frames, poses)
    rotated = np.einsum("ukab,ukb->uka", rotations[index], neutral[:, None, :] - pivots[index])
    w = weight[:, :, None, None]
    out = np.empty((len(index), index.shape[1], 3, 6))
    out[..., :3] = w * np.einsum("ukab,ukbc->ukac", -skew(rotated), rotation_jacobians[index])
    out[..., 3:] = w * frames[index]
    return out.transpose(0, 2, 1, 3)
