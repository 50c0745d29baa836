"""Bounded 6-DoF (B6DOF) control points: the robot's "bones".

A control point is either a *skin handle* (a point on the skin pulled by tendons; its frame is
normal-aligned: local z along the outward surface normal) or a rigid *joint* (the jaw, an
eyeball) whose pivot lies inside the head. Its pose is a rotation vector and a translation in
its local frame (see :mod:`facekit.kinematics`), each bounded per local axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import LayoutError, require_choice

CONTROL_POINT_KINDS: tuple[str, ...] = ("skin", "joint")

#: Control-point groups and the vertex region each one serves.
GROUP_REGIONS: dict[str, str] = {
    "brow": "brow",
    "eyelid": "eye",
    "eyeball": "eye",
    "nose": "nose",
    "cheek": "cheek",
    "mouth": "mouth",
    "jaw": "jaw",
}
CONTROL_POINT_GROUPS: tuple[str, ...] = tuple(GROUP_REGIONS)

#: Groups whose control points are rigid joints rather than skin handles.
JOINT_GROUPS: tuple[str, ...] = ("eyeball", "jaw")

#: Largest B6DOF bounds a control point may have, per local axis [deg] and [mm].
MAX_ROTATION_DEG = 90.0
MAX_TRANSLATION_MM = 100.0


def _as_bounds(name: str, what: str, value: object) -> NDArray[np.float64]:
    try:
        bounds = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise LayoutError(
            f"control point {name!r}: {what} must be numbers, got {value!r}"
        ) from error
    if bounds.shape != (3, 2):
        raise LayoutError(
            f"control point {name!r}: {what} must be 3 [lower, upper] pairs (x, y, z), "
            f"got shape {bounds.shape}"
        )
    if not np.all(np.isfinite(bounds)):
        raise LayoutError(f"control point {name!r}: {what} must be finite, got {bounds.tolist()}")
    if np.any(bounds[:, 0] > 0.0) or np.any(bounds[:, 1] < 0.0):
        raise LayoutError(
            f"control point {name!r}: {what} must contain 0 (lower <= 0 <= upper per axis), "
            f"got {bounds.tolist()}"
        )
    return bounds


@dataclass(frozen=True)
class ControlPoint:
    """One B6DOF control point.

    Attributes:
        name: unique name, e.g. ``"mouth_corner_left"``.
        group: one of :data:`CONTROL_POINT_GROUPS`.
        kind: ``"skin"`` (handle on the surface) or ``"joint"`` (rigid, pivot inside the head).
        pivot: (3,) metres, the point the pose rotates about.
        frame: (3, 3) orthonormal, right-handed; columns are the local x, y, z axes.
        translation_bounds_mm: (3, 2) millimetres, [lower, upper] translation per local axis.
        rotation_bounds_deg: (3, 2) degrees, [lower, upper] rotation-vector component per axis.
        vertex: index of the skin vertex a handle sits on; -1 for joints.
    """

    name: str
    group: str
    kind: str
    pivot: NDArray[np.float64]
    frame: NDArray[np.float64]
    translation_bounds_mm: NDArray[np.float64]
    rotation_bounds_deg: NDArray[np.float64]
    vertex: int = -1

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise LayoutError(f"control point name must be a non-empty string, got {self.name!r}")
        require_choice(f"group of control point {self.name!r}", self.group, CONTROL_POINT_GROUPS)
        require_choice(f"kind of control point {self.name!r}", self.kind, CONTROL_POINT_KINDS)
        pivot = np.asarray(self.pivot, dtype=np.float64)
        if pivot.shape != (3,) or not np.all(np.isfinite(pivot)):
            raise LayoutError(f"control point {self.name!r}: pivot must be 3 finite numbers [m]")
        frame = np.asarray(self.frame, dtype=np.float64)
        if frame.shape != (3, 3) or not np.allclose(frame.T @ frame, np.eye(3), atol=1e-6):
            raise LayoutError(
                f"control point {self.name!r}: frame must be a 3x3 orthonormal matrix"
            )
        if np.linalg.det(frame) < 0:
            raise LayoutError(f"control point {self.name!r}: frame must be right-handed (det +1)")
        rotation = _as_bounds(self.name, "rotation bounds", self.rotation_bounds_deg)
        if np.any(np.abs(rotation) > MAX_ROTATION_DEG):
            raise LayoutError(
                f"control point {self.name!r}: rotation bounds must lie within +-90 deg, "
                f"got {rotation.tolist()} deg"
            )
        translation = _as_bounds(self.name, "translation bounds", self.translation_bounds_mm)
        if np.any(np.abs(translation) > MAX_TRANSLATION_MM):
            raise LayoutError(
                f"control point {self.name!r}: translation bounds must lie within +-100 mm, "
                f"got {translation.tolist()} mm"
            )
        if isinstance(self.vertex, bool) or not isinstance(self.vertex, int | np.integer):
            raise LayoutError(
                f"control point {self.name!r}: vertex must be an integer index, got {self.vertex!r}"
            )
        if self.kind == "skin" and self.vertex < 0:
            raise LayoutError(f"skin control point {self.name!r} needs the vertex it sits on")
        object.__setattr__(self, "pivot", pivot)
        object.__setattr__(self, "frame", frame)
        object.__setattr__(self, "rotation_bounds_deg", rotation)
        object.__setattr__(self, "translation_bounds_mm", translation)
        object.__setattr__(self, "vertex", int(self.vertex))

    @property
    def region(self) -> str:
        """The vertex region this control point serves."""
        return GROUP_REGIONS[self.group]

    @property
    def pose_bounds(self) -> NDArray[np.float64]:
        """(6, 2) [rad x3, m x3] lower/upper bounds of the local pose."""
        return np.vstack([np.radians(self.rotation_bounds_deg), self.translation_bounds_mm * 1e-3])


def normal_aligned_frame(
    normal: NDArray[np.float64], up: NDArray[np.float64] | None = None
) -> NDArray[np.float64]:
    """A right-handed frame whose z axis is ``normal`` and whose y axis leans toward ``up``.

    Args:
        normal: (3,) outward surface normal (any length > 0).
        up: (3,) preferred up direction; default +Y.

    Returns:
        (3, 3) frame with columns x, y, z.
    """
    z = np.asarray(normal, dtype=np.float64)
    z = z / np.linalg.norm(z)
    reference = np.array([0.0, 1.0, 0.0]) if up is None else np.asarray(up, dtype=np.float64)
    if abs(float(z @ reference)) > 0.95 * np.linalg.norm(reference):
        reference = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = reference - (reference @ z) * z
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return np.column_stack([x, y, z])


def stack_control_points(
    points: tuple[ControlPoint, ...],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Pivots (J, 3), frames (J, 3, 3) and pose bounds (J, 6, 2) of a tuple of control points."""
    if not points:
        raise LayoutError("a robot needs at least one control point")
    names = [p.name for p in points]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise LayoutError(f"control point names must be unique; repeated: {duplicates}")
    return (
        np.stack([p.pivot for p in points]),
        np.stack([p.frame for p in points]),
        np.stack([p.pose_bounds for p in points]),
    )
