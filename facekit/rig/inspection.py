"""What facekit sees in a rig before designing: size, frame, components, shapes, problems.

:func:`inspect_rig` gathers it (``facekit inspect RIG`` prints it); :func:`face_problems`
is the check the design applies before any fitting: a rig that is not a face, or whose shapes
move nothing, is refused with what was found; a swapped or eyeless rig gets a warning that
says what to do.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, mirror_name, region_of
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .components import RigComponents, find_components
from .face_rig import FaceRig
from .orientation import FaceFrame, detect_frame

#: Fewer vertices than this cannot be a face to design for.
MIN_FACE_VERTICES = 100
#: The skin the eye/brow shapes move and the skin the mouth/jaw shapes move lie at least this
#: fraction of the moving skin's size (:attr:`FaceRig.face_scale`) apart on a face [-].
MIN_REGION_SEPARATION = 0.15
#: A left/right pair is "not mirrored" when their sizes differ by more than this fraction [-].
PAIR_ASYMMETRY = 0.1


@dataclass(frozen=True)
class ShapeSummary:
    """One blendshape as the rig has it.

    Attributes:
        name: ARKit name.
        region: its region (from the name).
        peak_mm: its largest vertex displacement [mm].
        rms_mm: RMS displacement over the vertices it moves [mm].
        moved_vertices: vertices it moves by more than the moved-vertex threshold.
        components: indices (into :attr:`RigInspection.components`) of the parts it moves.
        vertex_regions: region -> how many of the moved vertices carry that region label.
    """

    name: str
    region: str
    peak_mm: float
    rms_mm: float
    moved_vertices: int
    components: tuple[int, ...]
    vertex_regions: dict[str, int]


@dataclass(frozen=True)
class RigInspection:
    """What facekit sees in a rig (see :func:`inspect_rig`).

    Attributes:
        name: the rig's name.
        vertices, triangles: counts.
        size_mm: the neutral's bounding-box diagonal [mm].
        notes: what the loader assumed (units, missing or ignored shapes).
        frame: the face's up and forward.
        components: the separate parts and what each is.
        shapes: one summary per blendshape.
        missing: driven ARKit shapes the rig lacks.
        symmetry_mm: median distance of the mirrored neutral to the nearest vertex [mm].
        errors: problems that stop a design.
        warnings: what will go differently than on a complete rig, and what to do.
    """

    name: str
    vertices: int
    triangles: int
    size_mm: float
    notes: tuple[str, ...]
    frame: FaceFrame
    components: RigComponents
    shapes: tuple[ShapeSummary, ...]
    missing: tuple[str, ...]
    symmetry_mm: float
    errors: tuple[str, ...]
    warnings: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary."""
        return {
            "name": self.name,
            "vertices": self.vertices,
            "triangles": self.triangles,
            "size_mm": self.size_mm,
            "notes": list(self.notes),
            "frame": {
                "up": self.frame.up.tolist(),
                "forward": self.frame.forward.tolist(),
                "source": self.frame.source,
                "left_right_swapped": self.frame.swapped,
            },
            "components": [
                {
                    "kind": c.kind,
                    "motion": c.motion,
                    "vertices": len(c.vertices),
                    "extent_mm": c.extent * 1e3,
                    "side": c.side,
                    "moved_by": list(c.moved_by),
                }
                for c in self.components.components
            ],
            "shapes": {
                s.name: {
                    "region": s.region,
                    "peak_mm": s.peak_mm,
                    "rms_mm": s.rms_mm,
                    "moved_vertices": s.moved_vertices,
                    "components": list(s.components),
                    "vertex_regions": s.vertex_regions,
                }
                for s in self.shapes
            },
            "missing": list(self.missing),
            "symmetry_mm": self.symmetry_mm,
            "errors": list(self.errors),
            "warnings": list(self.warnings),
        }

    def text(self) -> str:
        """The report ``facekit inspect`` prints."""
        lines = [
            f"rig {self.name}: {self.vertices} vertices, {self.triangles} triangles, "
            f"{self.size_mm:.0f} mm across",
            *(f"  {note}" for note in self.notes),
            f"  {self.frame.note}",
            f"  left/right mirror: median {self.symmetry_mm:.2f} mm from a vertex",
            f"components ({len(self.components.components)}):",
        ]
        lines += [f"  {i}: {c.describe()}" for i, c in enumerate(self.components.components)]
        lines.append(f"{'shape':<20}{'region':<8}{'peak mm':>9}{'rms mm':>8}{'moved':>7}  moves")
        for s in self.shapes:
            where = ", ".join(
                f"{r} {n}" for r, n in sorted(s.vertex_regions.items(), key=lambda x: -x[1])
            )
            parts = "" if s.components == (0,) else f" [parts {', '.join(map(str, s.components))}]"
            lines.append(
                f"{s.name:<20}{s.region:<8}{s.peak_mm:>9.2f}{s.rms_mm:>8.2f}{s.moved_vertices:>7}  "
                f"{where or '-'}{parts}"
            )  # fmt: skip
        if self.missing:
            lines.append(f"missing shapes ({len(self.missing)}): {', '.join(self.missing)}")
        lines += [f"warning: {w}" for w in self.warnings]
        lines += [f"error: {e}" for e in self.errors]
        if not self.errors:
            lines.append("ready to design")
        return "\n".join(lines)


def _symmetry_mm(rig: FaceRig, frame: FaceFrame) -> float:
    from scipy.spatial import cKDTree

    left = frame.left
    offset = rig.neutral @ left
    mirrored = rig.neutral - 2.0 * (offset - np.median(offset))[:, None] * left[None, :]
    distance, _ = cKDTree(rig.neutral).query(mirrored)
    return float(np.median(distance)) * 1e3


def face_problems(
    rig: FaceRig, components: RigComponents, frame: FaceFrame
) -> tuple[list[str], list[str]]:
    """What stops a design (errors) and what a designer should know (warnings).

    Args:
        rig: the rig.
        components: its components.
        frame: its frame.

    Returns:
        (errors, warnings), each a list of sentences saying what was found and what to do.
    """
    errors: list[str] = []
    warnings: list[str] = []
    magnitude = np.linalg.norm(rig.displacements, axis=2)  # (B, U)
    moved = magnitude > MOVED_VERTEX_THRESHOLD
    if not len(rig.blendshape_names):
        errors.append("the rig has no blendshapes")
        return errors, warnings
    if not moved.any():
        errors.append(
            f"no blendshape moves any vertex by more than {MOVED_VERTEX_THRESHOLD * 1e3:g} mm "
            f"(largest {magnitude.max() * 1e3:.3g} mm): nothing to design for; are the shape "
            f"files copies of the neutral, or in other units?"
        )
        return errors, warnings
    if rig.num_vertices < MIN_FACE_VERTICES:
        errors.append(
            f"the rig has {rig.num_vertices} vertices; a face to design for needs at least "
            f"{MIN_FACE_VERTICES} (this does not look like a face)"
        )
    face = components.face_mask()
    size = rig.face_scale

    def centroid(select: list[int]) -> NDArray[np.float64] | None:
        weights = magnitude[select][:, face].sum(axis=0) if select else np.zeros(0)
        if not len(select) or weights.sum() <= 0:
            return None
        return np.asarray(weights @ rig.neutral[face] / weights.sum())

    names = rig.blendshape_names
    upper = centroid([b for b, n in enumerate(names) if region_of(n) in ("eye", "brow")])
    lower = centroid([b for b, n in enumerate(names) if region_of(n) in ("mouth", "jaw")])
    if upper is not None and lower is not None and size > 0:
        separation = float(np.linalg.norm(upper - lower)) / size
        if separation < MIN_REGION_SEPARATION:
            errors.append(
                f"the eye/brow shapes and the mouth/jaw shapes move the same skin (their centres "
                f"{separation:.0%} of the moving skin's size apart; a face: >= "
                f"{MIN_REGION_SEPARATION:.0%}): this does not look like a face rig with ARKit "
                f"shapes; check the shape names"
            )
    only_parts = [n for b, n in enumerate(names) if moved[b].any() and not (moved[b] & face).any()]
    if only_parts:
        warnings.append(
            f"{', '.join(only_parts)} move only separate meshes, not the face skin: the robot's "
            f"skin will not follow them; check those shapes"
        )
    still = [n for b, n in enumerate(names) if not moved[b].any()]
    if still:
        warnings.append(
            f"{', '.join(still)} move nothing (all below {MOVED_VERTEX_THRESHOLD * 1e3:g} mm): "
            f"they cost nothing and the robot will not move for them"
        )
    if frame.swapped:
        warnings.append(
            "the ...Left shapes move the subject's right side (the mid-line stands behind the "
            "sides when looking along the shapes' frame): rename the shapes or mirror the mesh"
        )
    looks = [n for n in names if n.startswith("eyeLook")]
    if looks and not components.of_kind("eyeball"):
        warnings.append(
            "eyeLook* move no eyeball geometry (the rig has no eyeball meshes): no eyeball "
            "joints; the eyeball budget goes to eyelid handles and the gaze shapes are made "
            "with eyelid skin only; add the eyeball meshes or pass a layout"
        )
    elif looks and not any(c.turned_by for c in components.of_kind("eyeball")):
        warnings.append(
            "the eyeball meshes are static in every shape (eyeLook* turn none of them): no "
            "eyeball joints; the eyeball budget goes to eyelid handles; give eyeLook* the "
            "eyeballs' rotation for eyeball joints"
        )
    missing = [n for n in BLENDSHAPE_NAMES if n not in names]
    if missing:
        warnings.append(f"{len(missing)} shapes missing (the robot will not make them)")
    return errors, warnings


def inspect_rig(rig: FaceRig, frame: FaceFrame | None = None) -> RigInspection:
    """Everything :class:`RigInspection` holds about a loaded rig.

    Args:
        rig: a rig (regions labelled or not).
        frame: its frame if known (default: :func:`detect_frame`).
    """
    components = find_components(rig)
    frame = frame or detect_frame(rig)
    labels = rig.vertex_regions
    shapes = []
    for b, name in enumerate(rig.blendshape_names):
        magnitude = np.linalg.norm(rig.displacements[b], axis=1)
        moved = magnitude > MOVED_VERTEX_THRESHOLD
        parts = tuple(int(p) for p in np.unique(components.labels[moved]))
        counted = (
            dict(zip(*np.unique(labels[moved], return_counts=True), strict=True))
            if labels.size and moved.any()
            else {}
        )
        shapes.append(
            ShapeSummary(
                name,
                region_of(name),
                float(magnitude.max(initial=0.0)) * 1e3,
                float(np.sqrt(np.mean(magnitude[moved] ** 2))) * 1e3 if moved.any() else 0.0,
                int(moved.sum()),
                parts,
                {str(k): int(v) for k, v in counted.items()},
            )
        )
    errors, warnings = face_problems(rig, components, frame)
    by_name = {s.name: s for s in shapes}
    unequal = [
        n for n in rig.blendshape_names
        if n.endswith("Left") and mirror_name(n) in by_name and by_name[n].rms_mm > 0
        and abs(by_name[mirror_name(n)].rms_mm / by_name[n].rms_mm - 1) > PAIR_ASYMMETRY
    ]  # fmt: skip
    if unequal:
        warnings.append(
            f"{len(unequal)} left/right pairs differ by more than {PAIR_ASYMMETRY:.0%} in size "
            f"({', '.join(unequal[:4])}{', ...' if len(unequal) > 4 else ''}): the face is not "
            f"left/right symmetric"
        )
    return RigInspection(
        rig.name, rig.num_vertices, len(rig.faces),
        float(np.linalg.norm(np.ptp(rig.neutral, axis=0))) * 1e3, rig.notes, frame, components,
        tuple(shapes), rig.missing_names, _symmetry_mm(rig, frame), tuple(errors),
        tuple(warnings),
    )  # fmt: skip
