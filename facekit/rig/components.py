"""The separate meshes of a rig (face skin, eyeballs, teeth, tongue, eyelashes) and how they move.

A rig is often several meshes in one: the face skin, and beside it eyeballs, teeth, a tongue,
eyelashes or an inner mouth. Each connected part of the mesh (vertices welded where they
coincide, as a glTF export splits them along UV seams) is one component. What it is follows
from how the blendshapes move it and where it sits:

* the **face** is the component the shapes move most (most moved vertices);
* an **eyeball** sits next to the eye skin and is compact; where the rig's ``eyeLook*``
  shapes of one side turn it rigidly it is that side's eyeball joint's geometry;
* the **mouth interior** (teeth, tongue, gums) sits next to the mouth or jaw skin, static or
  moving rigidly (with the jaw);
* **eyelashes** sit next to the eye skin and deform with the lids;
* anything else is ``"other"`` (hair, a separate neck, a second skin piece).

A component's motion is ``"static"`` (no shape moves it), ``"rigid"`` (every shape that moves
it moves it rigidly, within :data:`RIGID_RESIDUAL_FRACTION`) or ``"deforming"``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import sparse
from scipy.sparse.csgraph import connected_components

from ..arkit import region_of
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .face_rig import FaceRig
from .mesh_graph import mesh_edges
from .rigid_fit import fit_rigid_motion

FloatArray = NDArray[np.float64]

#: What a component can be.
COMPONENT_KINDS: tuple[str, ...] = ("face", "eyeball", "mouth_interior", "eyelashes", "other")
#: How a component moves.
COMPONENT_MOTIONS: tuple[str, ...] = ("static", "rigid", "deforming")

#: A component moves rigidly in a shape when a rigid fit leaves at most this fraction of its
#: RMS displacement [-].
RIGID_RESIDUAL_FRACTION = 0.15
#: An eyeball-sized or tooth-sized part spans at most this fraction of the face's moving skin [-].
COMPACT_FRACTION = 0.35
#: A part "sits next to" a region when its nearest moving face skin is within this fraction
#: of the moving skin's size [-].
NEAR_FRACTION = 0.08
#: Vertices closer than this fraction of the rig's size are one vertex for connectivity [-].
WELD_FRACTION = 1e-6
#: A rigid motion turning by more than this is a rotation (an eyeball's gaze) [deg].
MIN_TURN_DEG = 1.0


@dataclass(frozen=True)
class RigComponent:
    """One connected part of a rig.

    Attributes:
        vertices: (n,) its vertex indices.
        kind: one of :data:`COMPONENT_KINDS`.
        motion: one of :data:`COMPONENT_MOTIONS`.
        moved_by: the blendshapes that move it (by more than ``MOVED_VERTEX_THRESHOLD``).
        turned_by: the blendshapes that turn it rigidly by more than :data:`MIN_TURN_DEG`.
        centre: (3,) the mean of its vertices [m].
        extent: its bounding-box diagonal [m].
        near_region: the region of the moving face skin nearest to it ("" for the face).
    """

    vertices: NDArray[np.int64]
    kind: str
    motion: str
    moved_by: tuple[str, ...]
    turned_by: tuple[str, ...]
    centre: FloatArray
    extent: float
    near_region: str

    @property
    def side(self) -> str:
        """``"left"``, ``"right"`` (from its turning eye shapes) or ``""``."""
        sides = {n[-5:].lower() if n.endswith("Right") else n[-4:].lower() for n in self.turned_by}
        sides &= {"left", "right"}
        return sides.pop() if len(sides) == 1 else ""

    def describe(self) -> str:
        """One line for a person: what it is, how big, how it moves."""
        what = self.kind.replace("_", " ")
        if self.kind == "eyeball" and self.side:
            what = f"{self.side} eyeball"
        moves = {
            "static": "static in every shape",
            "rigid": f"rigid, moved by {len(self.moved_by)} shape(s)",
            "deforming": f"deforming in {len(self.moved_by)} shape(s)",
        }[self.motion]
        return f"{what}: {len(self.vertices)} vertices, {self.extent * 1e3:.0f} mm across, {moves}"


@dataclass(frozen=True)
class RigComponents:
    """The components of a rig.

    Attributes:
        labels: (U,) component index of every vertex.
        components: the components, the face first, then by size.
    """

    labels: NDArray[np.int64]
    components: tuple[RigComponent, ...]

    @property
    def face(self) -> RigComponent:
        """The face skin."""
        return self.components[0]

    def of_kind(self, kind: str) -> tuple[RigComponent, ...]:
        """The components of one kind."""
        return tuple(c for c in self.components if c.kind == kind)

    def face_mask(self) -> NDArray[np.bool_]:
        """(U,) True on the face skin."""
        mask = np.zeros(len(self.labels), dtype=bool)
        mask[self.face.vertices] = True
        return mask

    def eyeballs(self, side: str) -> tuple[RigComponent, ...]:
        """Eyeball components the ``eyeLook*`` shapes of ``side`` (``"left"``/``"right"``) turn."""
        return tuple(c for c in self.of_kind("eyeball") if c.side == side)


def welded_parts(vertices: FloatArray, faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """(U,) connected-part label of every vertex, coincident vertices joined.

    Args:
        vertices: (U, 3) positions.
        faces: (F, 3) triangles.
    """
    from scipy.spatial import cKDTree

    count = len(vertices)
    edges = mesh_edges(faces)
    size = float(np.linalg.norm(np.ptp(vertices, axis=0)))
    pairs = cKDTree(vertices).query_pairs(max(WELD_FRACTION * size, 0.0), output_type="ndarray")
    links = np.concatenate([edges, pairs.reshape(-1, 2)]) if len(pairs) else edges
    graph = sparse.coo_matrix(
        (np.ones(len(links)), (links[:, 0], links[:, 1])), shape=(count, count)
    )
    _, labels = connected_components(graph, directed=False)
    return np.asarray(labels, dtype=np.int64)


def find_components(rig: FaceRig) -> RigComponents:
    """Split a rig into its components and say what each is (see the module docstring).

    Args:
        rig: the rig; its own ``vertex_regions`` are used for where a part sits when
            labelled, else each shape's region.
    """
    from scipy.spatial import cKDTree

    labels = welded_parts(rig.neutral, rig.faces)
    magnitude = np.linalg.norm(rig.displacements, axis=2)  # (B, U)
    moved = magnitude > MOVED_VERTEX_THRESHOLD
    part_ids, counts = np.unique(labels, return_counts=True)
    moved_any = moved.any(axis=0)
    moved_counts = np.bincount(labels[moved_any], minlength=len(part_ids))
    face_id = int(part_ids[np.lexsort((counts, moved_counts[part_ids]))[-1]])
    face_vertices = np.nonzero(labels == face_id)[0]
    moving_face = face_vertices[moved_any[face_vertices]]
    anchor = moving_face if len(moving_face) >= 4 else face_vertices
    skin_size = float(np.linalg.norm(np.ptp(rig.neutral[anchor], axis=0)))
    # The region of each moving face vertex: its own label, or the region of the shape that
    # moves it furthest.
    if rig.vertex_regions.size:
        regions = rig.vertex_regions[anchor]
    else:
        shape_regions = np.array([region_of(n) for n in rig.blendshape_names] or ["static"])
        regions = shape_regions[np.argmax(magnitude[:, anchor], axis=0)] if len(
            rig.blendshape_names
        ) else np.full(len(anchor), "static")  # fmt: skip
    tree = cKDTree(rig.neutral[anchor])
    found: list[RigComponent] = []
    for part in part_ids[np.argsort(-counts)]:
        vertices = np.nonzero(labels == part)[0]
        points = rig.neutral[vertices]
        moved_by = tuple(n for b, n in enumerate(rig.blendshape_names) if moved[b, vertices].any())
        turned_by: list[str] = []
        rigid = True
        for name in moved_by:
            d = rig.displacement(name)[vertices]
            if len(vertices) < 3:
                rigid = False
                break
            motion = fit_rigid_motion(points, d)
            size = float(np.sqrt(np.mean(np.sum(d**2, axis=1))))
            if motion.rms_residual > RIGID_RESIDUAL_FRACTION * size:
                rigid = False
                continue
            angle = np.degrees(np.arccos(np.clip((np.trace(motion.rotation) - 1) / 2, -1, 1)))
            if angle > MIN_TURN_DEG:
                turned_by.append(name)
        motion_kind = "static" if not moved_by else ("rigid" if rigid else "deforming")
        extent = float(np.linalg.norm(np.ptp(points, axis=0)))
        if part == face_id:
            kind, near = "face", ""
        else:
            distance, nearest = tree.query(points)
            near = str(regions[nearest[int(np.argmin(distance))]])
            close = float(distance.min()) <= NEAR_FRACTION * skin_size
            compact = extent <= COMPACT_FRACTION * skin_size
            eye_turn = [n for n in turned_by if n.startswith("eyeLook")]
            if compact and eye_turn and motion_kind == "rigid":
                kind = "eyeball"
            elif compact and close and near == "eye":
                kind = "eyelashes" if motion_kind == "deforming" else "eyeball"
            elif compact and close and near in ("mouth", "jaw") and motion_kind != "deforming":
                kind = "mouth_interior"
            else:
                kind = "other"
            turned_by = eye_turn if kind == "eyeball" else turned_by
        found.append(
            RigComponent(
                vertices.astype(np.int64),
                kind,
                motion_kind,
                moved_by,
                tuple(turned_by),
                points.mean(axis=0),
                extent,
                near,
            )
        )
    found.sort(key=lambda c: (c.kind != "face", -len(c.vertices)))
    index = {id(c): i for i, c in enumerate(found)}
    relabelled = np.zeros(rig.num_vertices, dtype=np.int64)
    for c in found:
        relabelled[c.vertices] = index[id(c)]
    return RigComponents(relabelled, tuple(found))
