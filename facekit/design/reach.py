"""Reach-box geometry: the box of poses a control point's servos reach, kept inside its bounds."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..spec.control_points import (
    MAX_ROTATION_DEG,
    MAX_TRANSLATION_MM,
    ControlPoint,
    stack_control_points,
)
from ..tolerances import NEGLIGIBLE_REACH

FloatArray = NDArray[np.float64]


def servo_bounds(points: tuple[ControlPoint, ...], fixed: frozenset[str]) -> FloatArray:
    """(J, 6, 2) the box each control point's servos must stay in [rad, m].

    A designer-fixed control point keeps its own bounds; an optimiser-placed one may reach up
    to what any control point may have (:data:`MAX_ROTATION_DEG`, :data:`MAX_TRANSLATION_MM`),
    and later takes the box its servos reach as its bounds (:func:`bounds_from_hull`).
    """
    _, _, bounds = stack_control_points(points)
    return np.where(
        np.array([p.name in fixed for p in points])[:, None, None],
        bounds,
        np.array([[-1.0, 1.0]] * 3 + [[-1.0, 1.0]] * 3)
        * np.array([[np.radians(MAX_ROTATION_DEG)]] * 3 + [[MAX_TRANSLATION_MM * 1e-3]] * 3),
    )


def reach_hull(mapping: FloatArray, lower: FloatArray, upper: FloatArray) -> FloatArray:
    """(J, 6, 2) the box of local poses each control point's servos can reach.

    Args:
        mapping: (6J, A) local poses per unit command.
        lower, upper: (A,) command limits.
    """
    ends = np.stack([mapping * lower[None, :], mapping * upper[None, :]])  # (2, 6J, A)
    hull = np.stack([ends.min(axis=0).sum(axis=1), ends.max(axis=0).sum(axis=1)], axis=-1)
    return hull.reshape(-1, 6, 2)


def fit_mapping_into_bounds(
    bounds: FloatArray, mapping: FloatArray, lower: FloatArray, upper: FloatArray
) -> FloatArray:
    """Scale the mapping so every control point's reachable box lies inside its bounds.

    Each pose component whose box overshoots is scaled, for every actuator that moves it, by
    the factor its tighter side needs; the commands and limits stay as they are. (Shrinking
    the actuators' limits instead would clip every blendshape's commands, and so every pose
    component they move, for the one that overshoots.)

    Args:
        bounds: (J, 6, 2) B6DOF bounds [rad, m].
        mapping: (6J, A) local poses per unit command.
        lower, upper: (A,) command limits.

    Returns:
        (6J, A) the scaled mapping.
    """
    hull = reach_hull(mapping, lower, upper)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(np.abs(hull) > NEGLIGIBLE_REACH, bounds / hull, np.inf)
    factor = np.minimum(1.0, ratio.min(axis=2)).ravel()  # (6J,)
    return mapping * factor[:, None]


def rounded_outward(values: FloatArray) -> FloatArray:
    """(N, 2) [low, high] rows rounded outward to two decimals (low down, high up)."""
    return np.column_stack([np.floor(values[:, 0] * 100) / 100, np.ceil(values[:, 1] * 100) / 100])


def bounds_from_hull(
    points: tuple[ControlPoint, ...], hull: FloatArray, fixed: frozenset[str]
) -> tuple[ControlPoint, ...]:
    """Optimiser-placed control points take the box their servos reach as their bounds
    (rounded outward to 0.01 mm / deg); designer-fixed ones keep theirs."""
    return tuple(
        point if point.name in fixed else replace(
            point,
            rotation_bounds_deg=np.clip(rounded_outward(np.degrees(hull[j, :3])), -MAX_ROTATION_DEG, MAX_ROTATION_DEG),
            translation_bounds_mm=np.clip(rounded_outward(hull[j, 3:] * 1e3), -MAX_TRANSLATION_MM, MAX_TRANSLATION_MM),
        )
        for j, point in enumerate(points)
    )  # fmt: skip
