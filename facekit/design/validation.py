"""Motion-space validation (the paper's Fig. 6, in simulation).

Per blendshape: the RMS distance between the displacement the robot reaches and the target,
over the vertices the target moves by more than :data:`facekit.tolerances.MOVED_VERTEX_THRESHOLD`,
in mm and relative to the target's RMS there. Per region (a blendshape's region is its name's
prefix): the medians of both. Overall: ``||reached - target|| / ||target||`` over all shapes
and vertices.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import REGIONS, region_of
from ..errors import DesignError
from ..tolerances import MOVED_VERTEX_THRESHOLD


@dataclass(frozen=True)
class ShapeError:
    """Error of one blendshape."""

    name: str
    region: str
    rms_mm: float
    relative: float
    target_rms_mm: float
    moved_vertices: int


@dataclass(frozen=True)
class MotionSpaceReport:
    """Motion-space validation of a design.

    Attributes:
        shapes: per-blendshape errors, in the spec's order.
        regions: ``{region: {"median_mm", "median_relative", "count"}}``.
        relative_error: ``||reached - target|| / ||target||`` over everything.
        control_points: number of control points.
        actuators: number of actuators.
        seconds: design wall-clock time [s].
    """

    shapes: tuple[ShapeError, ...]
    regions: dict[str, dict[str, float]]
    relative_error: float
    control_points: int
    actuators: int
    seconds: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary with the report's top-level keys."""
        return {
            "blendshapes": {
                s.name: {
                    "region": s.region,
                    "rms_mm": s.rms_mm,
                    "relative": s.relative,
                    "target_rms_mm": s.target_rms_mm,
                    "moved_vertices": s.moved_vertices,
                }
                for s in self.shapes
            },
            "regions": self.regions,
            "relative_error": self.relative_error,
            "control_points": self.control_points,
            "actuators": self.actuators,
            "seconds": self.seconds,
        }

    def write_json(self, path: str | os.PathLike[str]) -> None:
        """Write :meth:`to_dict` as indented JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n", encoding="utf-8")

    def errors_by_region(self, relative: bool = False) -> dict[str, list[float]]:
        """Per-region lists of blendshape errors (mm, or relative)."""
        out: dict[str, list[float]] = {r: [] for r in REGIONS}
        for s in self.shapes:
            out[s.region].append(s.relative if relative else s.rms_mm)
        return {r: v for r, v in out.items() if v}

    def table(self) -> str:
        """The per-region table printed on the terminal."""
        lines = [f"{'region':<8}{'shapes':>7}{'median mm':>11}{'median rel':>12}"]
        for region, row in self.regions.items():
            lines.append(
                f"{region:<8}{int(row['count']):>7}{row['median_mm']:>11.3f}{row['median_relative']:>12.3f}"
            )
        lines.append(
            f"overall relative error {self.relative_error:.3f}; {self.control_points} control points, "
            f"{self.actuators} actuators; {self.seconds:.1f} s"
        )
        return "\n".join(lines)


def shape_errors(
    names: tuple[str, ...], reached: NDArray[np.float64], target: NDArray[np.float64],
    moved_threshold: float = MOVED_VERTEX_THRESHOLD,
) -> tuple[ShapeError, ...]:  # fmt: skip
    """Per-blendshape errors between reached (B, U, 3) and target (B, U, 3) displacements [m]."""
    if reached.shape != target.shape or reached.shape[0] != len(names):
        raise DesignError(
            f"reached {reached.shape} and target {target.shape} must both be ({len(names)}, U, 3)"
        )
    out = []
    for b, name in enumerate(names):
        moved = np.linalg.norm(target[b], axis=1) > moved_threshold
        if not moved.any():
            moved = np.ones(len(moved), dtype=bool)
        error = np.sqrt(np.mean(np.sum((reached[b, moved] - target[b, moved]) ** 2, axis=1)))
        size = np.sqrt(np.mean(np.sum(target[b, moved] ** 2, axis=1)))
        out.append(
            ShapeError(name, region_of(name), float(error * 1e3), float(error / size) if size > 0 else 0.0,
                       float(size * 1e3), int(moved.sum()))
        )  # fmt: skip
    return tuple(out)


def motion_space_report(
    names: tuple[str, ...],
    reached: NDArray[np.float64],
    target: NDArray[np.float64],
    control_points: int,
    actuators: int,
    seconds: float,
) -> MotionSpaceReport:
    """The full motion-space report of reached versus target displacements (B, U, 3) [m]."""
    shapes = shape_errors(names, reached, target)
    regions = {}
    for region in REGIONS:
        members = [s for s in shapes if s.region == region]
        if members:
            regions[region] = {
                "median_mm": float(np.median([s.rms_mm for s in members])),
                "median_relative": float(np.median([s.relative for s in members])),
                "count": len(members),
            }
    total = float(np.linalg.norm(target))
    relative = float(np.linalg.norm(reached - target) / total) if total > 0 else 0.0
    return MotionSpaceReport(shapes, regions, relative, control_points, actuators, seconds)
