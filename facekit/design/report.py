"""Why a design falls short: its worst blendshapes, where, bound to what, and which stage lost them.

For each of the worst blendshapes (by relative error) :func:`explain_design` names the
vertices that miss most, the control point those vertices are bound to (their largest skin
weight), and the cause:

* ``"unskinned"``: no control point moves those vertices (their weights sum to almost 0);
* ``"placement"``: even free control-point poses (no servo, limits only) reached the shape
  no better: where the handles sit and how the weights spread limit it;
* ``"actuation"``: the free poses reached it; the servos' directions, couplings and command
  limits lost the rest.

:func:`design_report` is the JSON written as ``report.json``: the motion-space validation,
these explanations, and the design's notes (frame, eye budget, warnings).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..spec.model import RobotSpec
from .validation import MotionSpaceReport

FloatArray = NDArray[np.float64]

#: The causes a shape's miss is put down to.
CAUSES: tuple[str, ...] = ("unskinned", "placement", "actuation")
#: Shapes explained in a report.
WORST_SHAPES = 5
#: Vertices named per explained shape.
WORST_VERTICES = 5
#: Vertices whose skin weights sum below this are not skinned [-].
UNSKINNED_WEIGHT = 0.05
#: The free poses "reached no better" when their error is at least this fraction of the final [-].
PLACEMENT_SHARE = 0.75


@dataclass(frozen=True)
class ShapeExplanation:
    """Why one blendshape misses.

    Attributes:
        name: the blendshape.
        relative: its final relative error [-].
        rms_mm: its final RMS error [mm].
        free_pose_relative: its relative error with free control-point poses [-].
        cause: ``"unskinned"``, ``"placement"`` or ``"actuation"``.
        vertices: the vertices that miss most.
        miss_mm: (len(vertices),) how far each misses [mm].
        control_point: the control point those vertices are bound to most ("" if none).
        weight: their mean skin weight on it [-].
        text: one sentence for the designer.
    """

    name: str
    relative: float
    rms_mm: float
    free_pose_relative: float
    cause: str
    vertices: tuple[int, ...]
    miss_mm: tuple[float, ...]
    control_point: str
    weight: float
    text: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return {
            "name": self.name, "relative": self.relative, "rms_mm": self.rms_mm,
            "free_pose_relative": self.free_pose_relative, "cause": self.cause,
            "vertices": list(self.vertices), "miss_mm": list(self.miss_mm),
            "control_point": self.control_point, "weight": self.weight, "text": self.text,
        }  # fmt: skip


def explain_design(
    spec: RobotSpec, report: MotionSpaceReport, free_pose_relative: FloatArray,
    count: int = WORST_SHAPES,
) -> tuple[ShapeExplanation, ...]:  # fmt: skip
    """The ``count`` worst blendshapes of a design and why they miss.

    Args:
        spec: the designed spec (reached and target blendshapes, weights).
        report: its motion-space validation.
        free_pose_relative: (B,) each shape's relative error with free poses.
        count: how many shapes to explain.
    """
    order = sorted(range(len(report.shapes)), key=lambda b: -report.shapes[b].relative)
    names = [p.name for p in spec.control_points]
    explained = []
    for b in order[:count]:
        shape = report.shapes[b]
        miss = np.linalg.norm(spec.blendshapes[b] - spec.target_blendshapes[b], axis=1)
        worst = np.argsort(-miss)[:WORST_VERTICES]
        weights = spec.weights[worst]  # (k, J)
        total = float(weights.sum(axis=1).mean())
        joint = int(np.argmax(weights.sum(axis=0)))
        bound = names[joint] if total > 0 else ""
        weight = float(weights[:, joint].mean()) if total > 0 else 0.0
        free = float(free_pose_relative[b])
        where = f"vertices {', '.join(map(str, worst[:3].tolist()))} miss up to {miss[worst[0]] * 1e3:.1f} mm"
        if total < UNSKINNED_WEIGHT:
            cause = "unskinned"
            why = "no control point moves them: add a handle there or widen the skinning"
        elif free >= PLACEMENT_SHARE * shape.relative:
            cause = "placement"
            why = (
                f"bound to {bound} (weight {weight:.2f}); free poses reached only {free:.2f}: "
                f"the handles' places and skin weights limit it (try a layout or more control "
                f"points there)"
            )
        else:
            cause = "actuation"
            why = (
                f"bound to {bound} (weight {weight:.2f}); free poses reached {free:.2f}: the "
                f"servos' directions, couplings or limits lose the rest (try more actuators or "
                f"couplings)"
            )
        explained.append(
            ShapeExplanation(
                shape.name,
                shape.relative,
                shape.rms_mm,
                free,
                cause,
                tuple(int(v) for v in worst),
                tuple(float(m) * 1e3 for m in miss[worst]),
                bound,
                weight,
                f"{shape.name} ({shape.relative:.2f} relative): {where}; {why}",
            )
        )
    return tuple(explained)


def design_report(
    report: MotionSpaceReport, explanations: tuple[ShapeExplanation, ...],
    notes: tuple[str, ...], free_pose_relative: FloatArray,
) -> dict[str, Any]:  # fmt: skip
    """``report.json``: the validation, the worst shapes explained, and the design's notes."""
    document = report.to_dict()
    for shape, free in zip(report.shapes, free_pose_relative, strict=True):
        document["blendshapes"][shape.name]["free_pose_relative"] = float(free)
    document["worst_shapes"] = [e.to_dict() for e in explanations]
    document["notes"] = list(notes)
    return document
