"""Editing a rig's geometry while keeping its blendshapes consistent.

Pure functions from a :class:`~facekit.rig.FaceRig` to a new one: keep a subset of the
vertices, move the whole rig (rotation, translation, scale), add a separate mesh with its own
displacements, mirror-break it, or give it a new topology (Loop subdivision; quadric
decimation, with each new vertex taking the mean displacement of the vertices it merged).
The rig zoo (``benchmarks/zoo.py``) and the tests build their rigs with them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from ..arkit import mirror_name
from ..errors import RigError
from .face_rig import FaceRig

FloatArray = NDArray[np.float64]

#: Rings of neighbours :func:`face_only` keeps around the moving skin.
FACE_MARGIN_RINGS = 3


def keep_vertices(rig: FaceRig, keep: NDArray[np.bool_], name: str | None = None) -> FaceRig:
    """The rig restricted to the vertices ``keep`` marks, and the triangles among them.

    Args:
        rig: the rig.
        keep: (U,) which vertices stay.
        name: the new rig's name (default: the rig's).

    Raises:
        RigError: ``keep`` has the wrong shape or leaves no triangle.
    """
    keep = np.asarray(keep, dtype=bool)
    if keep.shape != (rig.num_vertices,):
        raise RigError(f"keep must be ({rig.num_vertices},), got {keep.shape}")
    new_index = -np.ones(rig.num_vertices, dtype=np.int64)
    new_index[keep] = np.arange(int(keep.sum()))
    faces = rig.faces[np.all(keep[rig.faces], axis=1)]
    if not len(faces):
        raise RigError("keep_vertices: no triangle has all three corners kept")
    regions = rig.vertex_regions[keep] if rig.vertex_regions.size else rig.vertex_regions
    return FaceRig(
        rig.neutral[keep], new_index[faces], rig.blendshape_names, rig.displacements[:, keep],
        regions, name or rig.name, rig.notes,
    )  # fmt: skip


def move_rig(
    rig: FaceRig,
    rotation: FloatArray | None = None,
    translation: FloatArray | None = None,
    scale: float = 1.0,
    name: str | None = None,
) -> FaceRig:
    """The rig moved as a whole: ``x -> scale * rotation @ x + translation``.

    Displacements turn and scale with it (``d -> scale * rotation @ d``). With ``scale`` other
    than 1 the arrays are no longer metres (e.g. 1000 for a rig to write in millimetres).

    Args:
        rig: the rig.
        rotation: (3, 3) orthonormal (default identity).
        translation: (3,) in the new units (default 0).
        scale: units per metre of the new arrays.
        name: the new rig's name.
    """
    turn = np.eye(3) if rotation is None else np.asarray(rotation, dtype=np.float64)
    shift = np.zeros(3) if translation is None else np.asarray(translation, dtype=np.float64)
    return FaceRig(
        scale * rig.neutral @ turn.T + shift, rig.faces, rig.blendshape_names,
        scale * rig.displacements @ turn.T, rig.vertex_regions, name or rig.name, rig.notes,
    )  # fmt: skip


def add_mesh(
    rig: FaceRig,
    vertices: FloatArray,
    faces: NDArray[np.int64],
    displacements: Callable[[str], FloatArray] | None = None,
    name: str | None = None,
) -> FaceRig:
    """The rig with a separate mesh appended (an eyeball, teeth, a tongue).

    Args:
        rig: the rig.
        vertices: (n, 3) the mesh, in the rig's units.
        faces: (m, 3) its triangles, indexing ``vertices``.
        displacements: blendshape name -> (n, 3) the mesh's displacement in that shape
            (default: static in every shape).
        name: the new rig's name.
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    shapes = np.zeros((len(rig.blendshape_names), len(vertices), 3))
    if displacements is not None:
        for b, shape in enumerate(rig.blendshape_names):
            shapes[b] = displacements(shape)
    return FaceRig(
        np.concatenate([rig.neutral, vertices]),
        np.concatenate([rig.faces, np.asarray(faces, dtype=np.int64) + rig.num_vertices]),
        rig.blendshape_names,
        np.concatenate([rig.displacements, shapes], axis=1),
        name=name or rig.name,
        notes=rig.notes,
    )


def subdivide_rig(rig: FaceRig, name: str | None = None) -> FaceRig:
    """One step of Loop subdivision of the neutral and of every blendshape (about 4x vertices).

    Loop subdivision is linear in the vertex positions, so each blendshape's subdivided
    positions minus the subdivided neutral are its displacements on the new mesh: a new
    topology (every old vertex moved, new ones on every edge), the same shapes.
    """
    import trimesh

    neutral, faces = trimesh.remesh.subdivide_loop(rig.neutral, rig.faces)
    shapes = [
        trimesh.remesh.subdivide_loop(rig.neutral + d, rig.faces)[0] - neutral
        for d in rig.displacements
    ]
    displacements = np.stack(shapes) if shapes else np.zeros((0, len(neutral), 3))
    return FaceRig(
        neutral, faces, rig.blendshape_names, displacements, name=name or rig.name, notes=rig.notes
    )


def decimate_rig(rig: FaceRig, vertices: int, name: str | None = None) -> FaceRig:
    """Quadric edge-collapse decimation to about ``vertices`` vertices (needs fast-simplification).

    Each vertex of the decimated mesh stands for the original vertices collapsed into it, and
    takes their mean displacement in every blendshape; collapses follow mesh edges, so no
    vertex merges skin across an opening (the lips, the lids).

    Raises:
        RigError: ``vertices`` is not below the rig's count.
    """
    import fast_simplification

    if not 4 <= vertices < rig.num_vertices:
        raise RigError(f"decimate to 4..{rig.num_vertices - 1} vertices, not {vertices}")
    reduction = 1.0 - vertices / rig.num_vertices
    _, _, collapses = fast_simplification.simplify(
        rig.neutral.astype(np.float32), rig.faces.astype(np.int32), reduction,
        return_collapses=True,
    )  # fmt: skip
    points, faces, mapping = fast_simplification.replay_simplification(
        rig.neutral.astype(np.float32), rig.faces.astype(np.int32), collapses
    )
    mapping = np.asarray(mapping, dtype=np.int64)
    count = len(points)
    kept = mapping >= 0
    members = np.bincount(mapping[kept], minlength=count).astype(np.float64)
    neutral = np.zeros((count, 3))
    displacements = np.zeros((len(rig.blendshape_names), count, 3))
    for axis in range(3):
        neutral[:, axis] = np.bincount(mapping[kept], rig.neutral[kept, axis], minlength=count)
        for b in range(len(rig.blendshape_names)):
            displacements[b, :, axis] = np.bincount(
                mapping[kept], rig.displacements[b, kept, axis], minlength=count
            )
    used = members > 0
    neutral = neutral[used] / members[used, None]
    displacements = displacements[:, used] / members[None, used, None]
    renumber = np.cumsum(used) - 1
    faces = renumber[np.asarray(faces, dtype=np.int64)]
    area = np.linalg.norm(
        np.cross(
            neutral[faces[:, 1]] - neutral[faces[:, 0]], neutral[faces[:, 2]] - neutral[faces[:, 0]]
        ),
        axis=1,
    )
    faces = faces[(area > 0) & (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2])]
    return FaceRig(
        neutral, faces, rig.blendshape_names, displacements, name=name or rig.name, notes=rig.notes
    )


def break_symmetry(
    rig: FaceRig,
    warp: float = 0.04,
    left_gain: float = 1.15,
    right_gain: float = 0.9,
    name: str | None = None,
) -> FaceRig:
    """An asymmetric rig: a smooth left/right-unequal warp of the face, unequal paired shapes.

    The neutral is warped by ``x -> x + warp * size * s(x)`` with a smooth field that differs
    between the sides (so no vertex is its neighbour's mirror); every shape of the subject's
    left side (``...Left``) is scaled by ``left_gain``, every right one by ``right_gain``, so
    paired shapes are no longer mirror images.

    Args:
        rig: a roughly symmetric rig (+X the subject's left).
        warp: the warp's size, as a fraction of the face's bounding-box diagonal [-].
        left_gain, right_gain: scale of the left and right shapes [-].
        name: the new rig's name.
    """
    low, high = rig.neutral.min(axis=0), rig.neutral.max(axis=0)
    size = float(np.linalg.norm(high - low))
    centre = 0.5 * (low + high)

    def warped(points: FloatArray) -> FloatArray:
        u = (points - centre) / size
        field = np.stack(
            [0.6 * u[:, 1] * (u[:, 0] + 0.3), 0.8 * u[:, 0] * (1.0 + u[:, 1]), 0.5 * u[:, 0] ** 2],
            axis=1,
        )
        return points + warp * size * field

    neutral = warped(rig.neutral)
    displacements = np.stack(
        [warped(rig.neutral + d) - neutral for d in rig.displacements]
    ) if len(rig.blendshape_names) else rig.displacements  # fmt: skip
    gains = np.array(
        [
            left_gain if n.endswith("Left") else right_gain if n.endswith("Right") else 1.0
            for n in rig.blendshape_names
        ]
    )
    return FaceRig(
        neutral, rig.faces, rig.blendshape_names, displacements * gains[:, None, None],
        name=name or rig.name, notes=rig.notes,
    )  # fmt: skip


def swap_sides(rig: FaceRig, name: str | None = None) -> FaceRig:
    """The rig with every left shape renamed right and vice versa (a mislabelled export)."""
    return FaceRig(
        rig.neutral, rig.faces, tuple(mirror_name(n) for n in rig.blendshape_names),
        rig.displacements, name=name or rig.name, notes=rig.notes,
    )  # fmt: skip


def uv_sphere(
    centre: FloatArray, radius: float, rings: int = 10, segments: int = 16
) -> tuple[FloatArray, NDArray[np.int64]]:
    """A closed UV sphere: (n, 3) vertices and (m, 3) triangles (poles included)."""
    theta = np.linspace(0.0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    ring = np.stack(
        [
            np.outer(np.sin(theta), np.cos(phi)).ravel(),
            np.outer(np.sin(theta), np.sin(phi)).ravel(),
            np.repeat(np.cos(theta), segments),
        ],
        axis=1,
    )
    vertices = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]) * radius + centre
    faces: list[Sequence[int]] = []
    last = len(vertices) - 1
    for s in range(segments):
        faces.append((0, 1 + s, 1 + (s + 1) % segments))
        faces.append((last, 1 + (rings - 2) * segments + (s + 1) % segments,
                      1 + (rings - 2) * segments + s))  # fmt: skip
    for r in range(rings - 2):
        for s in range(segments):
            a, b = 1 + r * segments + s, 1 + r * segments + (s + 1) % segments
            faces.append((a, a + segments, b))
            faces.append((b, a + segments, b + segments))
    return vertices, np.asarray(faces, dtype=np.int64)


def remove_components(rig: FaceRig, kind: str, name: str | None = None) -> FaceRig:
    """The rig without its components of one kind (e.g. ``"eyeball"``: open sockets).

    Args:
        rig: the rig.
        kind: one of :data:`facekit.rig.components.COMPONENT_KINDS` other than ``"face"``.
        name: the new rig's name.
    """
    from .components import find_components

    keep = np.ones(rig.num_vertices, dtype=bool)
    for part in find_components(rig).of_kind(kind):
        keep[part.vertices] = False
    return keep_vertices(rig, keep, name)


def freeze_components(rig: FaceRig, kind: str, name: str | None = None) -> FaceRig:
    """The rig with its components of one kind still in every shape (e.g. static eyeballs)."""
    from .components import find_components

    displacements = rig.displacements.copy()
    for part in find_components(rig).of_kind(kind):
        displacements[:, part.vertices] = 0.0
    return FaceRig(
        rig.neutral, rig.faces, rig.blendshape_names, displacements, name=name or rig.name,
        notes=rig.notes,
    )  # fmt: skip


def face_only(rig: FaceRig, rings: int = FACE_MARGIN_RINGS) -> FaceRig:
    """The skin the shapes move, with ``rings`` rings of neighbours, largest part only.

    Crops a full head (back of the head, neck, shoulders) to the face region, as scan-based
    rigs often come.
    """
    from ..tolerances import MOVED_VERTEX_THRESHOLD
    from .mesh_graph import connected_parts
    from .regions import vertex_adjacency

    moved = np.linalg.norm(rig.displacements, axis=2).max(axis=0) > MOVED_VERTEX_THRESHOLD
    adjacency = vertex_adjacency(rig.faces, rig.num_vertices)
    keep = moved.copy()
    for _ in range(rings):
        keep = keep | (adjacency @ keep.astype(float) > 0)
    cropped = keep_vertices(rig, keep)
    parts = connected_parts(cropped.num_vertices, cropped.faces)
    largest = np.argmax(np.bincount(parts))
    return keep_vertices(cropped, parts == largest)


def with_teeth_and_tongue(rig: FaceRig, name: str | None = None) -> FaceRig:
    """Upper teeth (static), lower teeth and a tongue (rigid with the jaw) behind the lips.

    Simple meshes sized from the mouth: two arched strips and an ellipsoid; in each ``jaw*``
    shape the lower teeth and tongue follow the rigid motion of the jaw skin that moves most.
    """
    from .regions import label_vertex_regions
    from .rigid_fit import fit_rigid_motion

    regions = rig.vertex_regions if rig.vertex_regions.size else label_vertex_regions(rig)
    mouth = rig.neutral[regions == "mouth"]
    jaw = np.nonzero(regions == "jaw")[0]
    left, right = mouth[:, 0].max(), mouth[:, 0].min()
    centre = np.array([0.5 * (left + right), np.median(mouth[:, 1]), mouth[:, 2].max()])
    half_width = 0.42 * (left - right)
    depth = 0.8 * half_width

    def arch(height: float, y: float) -> tuple[FloatArray, NDArray[np.int64]]:
        angles = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 24)
        ring = np.stack(
            [half_width * np.sin(angles), np.zeros_like(angles), -depth * (1 - np.cos(angles))],
            axis=1,
        )
        ring += centre + np.array([0.0, y, -0.35 * depth])
        vertices = np.concatenate([ring, ring + np.array([0.0, height, 0.0])])
        n = len(angles)
        faces = [(i, i + 1, n + i) for i in range(n - 1)]
        faces += [(i + 1, n + i + 1, n + i) for i in range(n - 1)]
        return vertices, np.asarray(faces, dtype=np.int64)

    tooth = 0.16 * half_width
    upper, upper_faces = arch(tooth, 0.1 * tooth)
    lower, lower_faces = arch(-tooth, -0.1 * tooth)
    tongue, tongue_faces = uv_sphere(np.zeros(3), 1.0, rings=8, segments=12)
    tongue = tongue * [0.7 * half_width, 0.25 * half_width, 0.8 * depth]
    tongue += centre + np.array([0.0, -1.2 * tooth, -1.1 * depth])

    def with_jaw(points: FloatArray) -> Callable[[str], FloatArray]:
        def displacement(name: str) -> FloatArray:
            if not name.startswith("jaw"):
                return np.zeros_like(points)
            d = rig.displacement(name)[jaw]
            moved = np.linalg.norm(d, axis=1) > 0.5 * np.linalg.norm(d, axis=1).max()
            motion = fit_rigid_motion(rig.neutral[jaw][moved], d[moved])
            return points @ motion.rotation.T + motion.translation - points

        return displacement

    out = add_mesh(rig, upper, upper_faces)
    out = add_mesh(out, lower, lower_faces, with_jaw(lower))
    return add_mesh(out, tongue, tongue_faces, with_jaw(tongue), name=name)
