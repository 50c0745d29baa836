"""Rigid motions fitted to displacements: Kabsch fits, rotation pivots, rigid parts."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..tolerances import NONZERO_FLOOR

FloatArray = NDArray[np.float64]


class RigidMotion(NamedTuple):
    """``x -> rotation @ x + translation`` fitted to moved points, with its residual."""

    rotation: FloatArray  # (3, 3)
    translation: FloatArray  # (3,) metres
    rms_residual: float  # metres


def fit_rigid_motion(
    points: FloatArray, displacements: FloatArray, weights: FloatArray | None = None
) -> RigidMotion:
    """Weighted least-squares rigid motion (Kabsch) taking ``points`` to ``points + displacements``.

    Args:
        points: (n, 3) metres, n >= 3.
        displacements: (n, 3) metres.
        weights: (n,) non-negative; default uniform.
    """
    w = np.ones(len(points)) if weights is None else np.asarray(weights, dtype=np.float64)
    w = w / w.sum()
    moved = points + displacements
    source_centre = w @ points
    target_centre = w @ moved
    covariance = ((points - source_centre) * w[:, None]).T @ (moved - target_centre)
    u, _, vt = np.linalg.svd(covariance)
    sign = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rotation = vt.T @ np.diag([1.0, 1.0, sign]) @ u.T
    translation = target_centre - rotation @ source_centre
    residual = points @ rotation.T + translation - moved
    return RigidMotion(rotation, translation, float(np.sqrt(w @ np.sum(residual**2, axis=1))))


def common_pivot(motions: list[RigidMotion], reference: FloatArray) -> FloatArray:
    """The point that a set of rigid motions moves least (their shared rotation centre) [m].

    Solves ``(R_k - I) c = -t_k`` for all motions in least squares, regularised toward
    ``reference`` along directions the motions leave undetermined (e.g. along a hinge axis).
    """
    rows = [m.rotation - np.eye(3) for m in motions]
    rhs = [-m.translation for m in motions]
    matrix = np.vstack([*rows, 1e-3 * np.eye(3)])
    vector = np.concatenate([*rhs, 1e-3 * np.asarray(reference, dtype=np.float64)])
    solution, *_ = np.linalg.lstsq(matrix, vector, rcond=None)
    return np.asarray(solution)


def rotation_axis(rotation: FloatArray) -> FloatArray:
    """Unit rotation axis of a rotation matrix (any sign); +X for the identity."""
    vee = np.array(
        [
            rotation[2, 1] - rotation[1, 2],
            rotation[0, 2] - rotation[2, 0],
            rotation[1, 0] - rotation[0, 1],
        ]
    )
    norm = np.linalg.norm(vee)
    return vee / norm if norm > NONZERO_FLOOR else np.array([1.0, 0.0, 0.0])


def follow_fraction(
    neutral: FloatArray, displacements: FloatArray, part: NDArray[np.int64], threshold: float
) -> FloatArray:
    """(U,) how much each vertex follows a rigid part's motion, 0 (not at all) to 1 (fully).

    For every shape that moves the part (by more than ``threshold`` somewhere on it), the
    part's rigid motion (a Kabsch fit to its vertices) is evaluated at every vertex: the motion
    ``e_b`` the vertex would have if it were carried rigidly. A vertex's fraction is the least-
    squares factor of its own displacements ``d_b`` on those, ``sum <d_b, e_b> / sum |e_b|^2``,
    clipped to [0, 1]: eyelid skin that follows an eyeball's gaze by a third of the eyeball's
    own surface motion gets 1/3, lid skin the gaze leaves still (however far it moves in a
    blink) 0. Vertices whose projected motion ``fraction * |e_b|`` stays under ``threshold``
    in every such shape get 0; the part's own vertices get 1.

    Args:
        neutral: (U, 3) metres.
        displacements: (B, U, 3) metres.
        part: indices of the part's vertices (at least 3).
        threshold: motion below this is none [m].
    """
    part = np.asarray(part, dtype=np.int64)
    numerator = np.zeros(len(neutral))
    denominator = np.zeros(len(neutral))
    carried = []
    for displacement in displacements:
        if not np.any(np.linalg.norm(displacement[part], axis=1) > threshold):
            continue
        motion = fit_rigid_motion(neutral[part], displacement[part])
        field = neutral @ motion.rotation.T + motion.translation - neutral  # (U, 3)
        numerator += np.sum(displacement * field, axis=1)
        denominator += np.sum(field**2, axis=1)
        carried.append(np.linalg.norm(field, axis=1))
    fraction = np.clip(numerator / np.maximum(denominator, NONZERO_FLOOR), 0.0, 1.0)
    if carried:
        reach = fraction * np.max(carried, axis=0)
        fraction[reach <= threshold] = 0.0
    else:
        fraction[:] = 0.0
    fraction[part] = 1.0
    return fraction
