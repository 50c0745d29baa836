"""Placing control points on a face rig: rigid joints from rigid motion, skin handles by clustering.

* **Joints.** The jaw's pivot and hinge axis come from a rigid fit to ``jawOpen`` (its fixed
  point on the hinge, in the face's mid-plane); it carries the teeth and tongue meshes that
  move rigidly with it. Each eyeball is the separate mesh that one side's ``eyeLook*`` shapes
  turn rigidly (:mod:`facekit.rig.components`); its pivot is the centre all those rotations
  share. Without eyeball geometry the eye budget goes to eyelid handles.
* **Skin handles.** The skin of a group's region is clustered (weighted k-means) on where each
  vertex is and how it moves across the region's blendshapes; a handle sits on the vertex
  nearest each cluster's centre, frame aligned to the surface normal. On a left/right
  symmetric face the handles are placed on the subject's left half and mirrored.

Axis convention of rigs: +Y up, +Z forward (out of the face), +X the subject's left.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import region_of
from ..errors import DesignError, LayoutError
from ..rig.components import RigComponents, find_components
from ..rig.face_rig import FaceRig
from ..rig.mesh_graph import vertex_normals
from ..rig.rigid_fit import RigidMotion, common_pivot, fit_rigid_motion, rotation_axis
from ..spec.control_points import (
    CONTROL_POINT_GROUPS,
    GROUP_REGIONS,
    JOINT_GROUPS,
    ControlPoint,
    normal_aligned_frame,
)
from ..tolerances import MOVED_VERTEX_THRESHOLD, NEGLIGIBLE_LENGTH_M, NONZERO_FLOOR

FloatArray = NDArray[np.float64]

#: The paper's 21 control points per group.
PAPER_BUDGET: dict[str, int] = {
    "brow": 4, "eyelid": 4, "eyeball": 2, "nose": 2, "cheek": 2, "mouth": 6, "jaw": 1,
}  # fmt: skip

#: Translation bounds of a freshly placed skin handle: this multiple of the largest motion any
#: blendshape asks of its vertex, clamped to a range [mm]; actuation tightens them later.
HANDLE_REACH_FACTOR = 1.5
HANDLE_TRANSLATION_MM = (5.0, 50.0)
HANDLE_ROTATION_DEG = 30.0
#: Default bounds of the joints.
JAW_ROTATION_DEG = ((-5.0, 35.0), (-12.0, 12.0), (-12.0, 12.0))
JAW_TRANSLATION_MM = 10.0
EYEBALL_ROTATION_DEG = 40.0

#: A part moves rigidly when a rigid fit explains its motion to within this fraction [-].
RIGID_RESIDUAL_FRACTION = 0.15
#: Mirror symmetry holds when mirrored vertices lie this close to real ones, as a fraction of
#: the face's scale (:attr:`~facekit.rig.face_rig.FaceRig.face_scale`, the skin the shapes
#: move: a neck or the back of a head does not change it): 4.5 mm on FLAME [-].
SYMMETRY_TOLERANCE = 0.0185
#: Weight of position (as a fraction of the face's scale) against motion in the clustering
#: features [-].
POSITION_FEATURE_WEIGHT = 0.81


@dataclass(frozen=True)
class JointPart:
    """A rigid joint found on the rig and the vertices it carries rigidly.

    Attributes:
        control_point: the joint.
        rigid_vertices: indices of vertices that move with it rigidly (weight 1), e.g. an
            eyeball; empty for the jaw, whose skin weights are optimised.
    """

    control_point: ControlPoint
    rigid_vertices: NDArray[np.int64]


def validate_budget(budget: Mapping[str, int]) -> dict[str, int]:
    """Check a per-group control-point budget; returns it with every group present."""
    unknown = sorted(set(budget) - set(CONTROL_POINT_GROUPS))
    if unknown:
        raise LayoutError(
            f"unknown control-point groups {unknown}; valid: {', '.join(CONTROL_POINT_GROUPS)}"
        )
    not_whole = sorted(
        g for g, n in budget.items() if isinstance(n, bool) or not isinstance(n, int | np.integer)
    )
    if not_whole:
        raise LayoutError(f"control-point budget must give whole numbers; not for {not_whole}")
    full = {group: int(budget.get(group, 0)) for group in CONTROL_POINT_GROUPS}
    negative = [g for g, n in full.items() if n < 0]
    if negative:
        raise LayoutError(f"control-point budget must be >= 0 per group; negative for {negative}")
    if full["jaw"] > 1 or full["eyeball"] > 2:
        raise LayoutError("a face has at most 1 jaw joint and 2 eyeball joints")
    return full


def scale_budget(total: int) -> dict[str, int]:
    """A budget of ``total`` control points shaped like the paper's 21.

    Joints (1 jaw, 2 eyeballs) come first; the remaining skin handles are shared in the paper's
    proportions, in left/right pairs where possible.
    """
    joints = PAPER_BUDGET["jaw"] + PAPER_BUDGET["eyeball"]
    if total < joints:
        raise LayoutError(
            f"{total} control points cannot cover the {joints} rigid joints (1 jaw, 2 eyeballs); "
            f"ask for at least {joints}"
        )
    skin_groups = [g for g in CONTROL_POINT_GROUPS if g not in JOINT_GROUPS]
    paper_skin = sum(PAPER_BUDGET[g] for g in skin_groups)
    budget = {g: PAPER_BUDGET[g] for g in JOINT_GROUPS}
    exact = {g: PAPER_BUDGET[g] * (total - joints) / paper_skin for g in skin_groups}
    for g in skin_groups:
        budget[g] = int(np.floor(exact[g] / 2) * 2)
    remaining = total - sum(budget.values())
    for g in sorted(skin_groups, key=lambda g: exact[g] - budget[g], reverse=True):
        step = 2 if remaining >= 2 else remaining
        if step <= 0:
            break
        budget[g] += step
        remaining -= step
    return validate_budget(budget)


def mirror_map(rig: FaceRig) -> NDArray[np.int64] | None:
    """Index of each vertex's left/right mirror image, or None if the face is not symmetric."""
    from scipy.spatial import cKDTree

    centre = float(np.median(rig.neutral[:, 0]))
    mirrored = rig.neutral.copy()
    mirrored[:, 0] = 2 * centre - mirrored[:, 0]
    distance, index = cKDTree(rig.neutral).query(mirrored)
    size = rig.face_scale
    if (
        np.median(distance) > 0.5 * SYMMETRY_TOLERANCE * size
        or np.quantile(distance, 0.9) > SYMMETRY_TOLERANCE * size
    ):
        return None
    return np.asarray(index, dtype=np.int64)


def _moved(rig: FaceRig, names: Sequence[str]) -> NDArray[np.bool_]:
    moved = np.zeros(rig.num_vertices, dtype=bool)
    for name in names:
        moved |= np.linalg.norm(rig.displacement(name), axis=1) > MOVED_VERTEX_THRESHOLD
    return moved


def _rigid_core(
    points: FloatArray, displacement: FloatArray
) -> tuple[RigidMotion, NDArray[np.bool_]]:
    """Rigid fit with iterative outlier rejection; returns the motion and its inlier mask."""
    magnitude = np.linalg.norm(displacement, axis=1)
    inliers = magnitude > 0.5 * magnitude.max()
    motion = fit_rigid_motion(points[inliers], displacement[inliers])
    for _ in range(4):
        residual = np.linalg.norm(
            points @ motion.rotation.T + motion.translation - points - displacement, axis=1
        )
        inliers = residual < max(RIGID_RESIDUAL_FRACTION * magnitude.max(), 1e-5)
        if inliers.sum() < 3:
            break
        motion = fit_rigid_motion(points[inliers], displacement[inliers])
    return motion, inliers


def find_jaw(rig: FaceRig, up: FloatArray | None = None) -> JointPart | None:
    """The jaw joint from a rigid fit to ``jawOpen``; None if the rig has no ``jawOpen``."""
    if "jawOpen" not in rig.blendshape_names:
        return None
    displacement = rig.displacement("jawOpen")
    moved = np.linalg.norm(displacement, axis=1) > MOVED_VERTEX_THRESHOLD
    if moved.sum() < 3:
        return None
    points = rig.neutral[moved]
    motion, _ = _rigid_core(points, displacement[moved])
    axis = rotation_axis(motion.rotation)
    if axis[0] < 0:
        axis = -axis
    centre = float(np.median(rig.neutral[:, 0]))
    reference = points.mean(axis=0)
    reference[0] = centre
    pivot = common_pivot([motion], reference)
    up = np.array([0.0, 1.0, 0.0]) if up is None else np.asarray(up, dtype=np.float64)
    y = up - (up @ axis) * axis
    y /= np.linalg.norm(y)
    frame = np.column_stack([axis, y, np.cross(axis, y)])
    jaw = ControlPoint(
        name="jaw", group="jaw", kind="joint", pivot=pivot, frame=frame,
        translation_bounds_mm=np.full((3, 2), [-JAW_TRANSLATION_MM, JAW_TRANSLATION_MM]),
        rotation_bounds_deg=np.array(JAW_ROTATION_DEG),
    )  # fmt: skip
    return JointPart(jaw, np.zeros(0, dtype=np.int64))


def find_eyeballs(rig: FaceRig, components: RigComponents | None = None) -> list[JointPart]:
    """Eyeball joints: for each side, the separate meshes its ``eyeLook*`` shapes turn rigidly.

    Only eyeball geometry carries an eyeball joint: a rig whose ``eyeLook*`` shapes move no
    separate component (eyes not modelled, or static) gets none for that side, and its eye
    shapes are left to the eyelid handles (see :func:`place_control_points`).

    Args:
        rig: the rig.
        components: its components (default: :func:`facekit.rig.components.find_components`).
    """
    components = components or find_components(rig)
    found = []
    for side in ("Left", "Right"):
        names = [n for n in rig.blendshape_names if n.startswith("eyeLook") and n.endswith(side)]
        parts = components.eyeballs(side.lower())
        if not names or not parts:
            continue
        vertices = np.concatenate([part.vertices for part in parts])
        motions = [
            fit_rigid_motion(rig.neutral[vertices], rig.displacement(name)[vertices])
            for name in names
            if any(name in part.turned_by for part in parts)
        ]
        pivot = common_pivot(motions, rig.neutral[vertices].mean(axis=0))
        label = side.lower()
        found.append(
            JointPart(
                ControlPoint(
                    name=f"eyeball_{label}",
                    group="eyeball",
                    kind="joint",
                    pivot=pivot,
                    frame=np.eye(3),
                    translation_bounds_mm=np.zeros((3, 2)),
                    rotation_bounds_deg=np.array(
                        [[-EYEBALL_ROTATION_DEG, EYEBALL_ROTATION_DEG]] * 2 + [[-5.0, 5.0]]
                    ),
                ),
                np.sort(vertices).astype(np.int64),
            )
        )
    return found


def _weighted_kmeans(features: FloatArray, weights: FloatArray, k: int, seed: int) -> FloatArray:
    """Centres (k, D) of a weighted k-means (k-means++ seeding, Lloyd iterations)."""
    rng = np.random.default_rng(seed)
    probability = weights / weights.sum()
    centres = [features[rng.choice(len(features), p=probability)]]
    for _ in range(1, k):
        distance = np.min(((features[:, None, :] - np.array(centres)[None]) ** 2).sum(-1), axis=1)
        score = weights * distance
        centres.append(
            features[int(np.argmax(score))]
            if score.sum() == 0
            else features[rng.choice(len(features), p=score / score.sum())]
        )
    centre_array = np.array(centres)
    for _ in range(50):
        assignment = np.argmin(((features[:, None, :] - centre_array[None]) ** 2).sum(-1), axis=1)
        updated = centre_array.copy()
        for c in range(k):
            members = assignment == c
            if members.any():
                updated[c] = weights[members] @ features[members] / weights[members].sum()
        if np.allclose(updated, centre_array):
            break
        centre_array = updated
    return centre_array


def _handle(rig: FaceRig, group: str, name: str, vertex: int, normals: FloatArray) -> ControlPoint:
    # Room enough for the largest motion any blendshape asks of this spot, with headroom.
    peak_mm = float(np.max(np.linalg.norm(rig.displacements[:, vertex], axis=1), initial=0.0)) * 1e3
    reach = float(
        np.clip(HANDLE_REACH_FACTOR * peak_mm, HANDLE_TRANSLATION_MM[0], HANDLE_TRANSLATION_MM[1])
    )
    return ControlPoint(
        name=name, group=group, kind="skin", pivot=rig.neutral[vertex],
        frame=normal_aligned_frame(normals[vertex]),
        translation_bounds_mm=np.full((3, 2), [-reach, reach]),
        rotation_bounds_deg=np.full((3, 2), [-HANDLE_ROTATION_DEG, HANDLE_ROTATION_DEG]),
        vertex=int(vertex),
    )  # fmt: skip


def place_skin_handles(
    rig: FaceRig,
    group: str,
    count: int,
    *,
    excluded: NDArray[np.int64],
    taken: Sequence[ControlPoint] = (),
    seed: int = 0,
) -> list[ControlPoint]:
    """Place ``count`` skin handles of one group on its region's skin.

    Args:
        rig: a rig with vertex regions labelled.
        group: a skin group (not a joint group).
        count: how many handles to place.
        excluded: vertices no handle may sit on (rigid parts such as eyeballs).
        taken: handles already placed (a designer's layout); new ones avoid their clusters.
        seed: k-means seed, for determinism.
    """
    if count == 0:
        return []
    region = GROUP_REGIONS[group]
    candidates = np.nonzero(rig.vertex_regions == region)[0]
    candidates = np.setdiff1d(candidates, excluded)
    if len(candidates) < count:
        raise DesignError(
            f"region {region!r} has {len(candidates)} skin vertices, too few for {count} {group} "
            f"handles; lower the {group} budget"
        )
    names = [n for n in rig.blendshape_names if region_of(n) == region]
    if not names:
        raise DesignError(f"the rig has no {region} blendshapes to place {group} handles by")
    motion = np.concatenate(
        [
            rig.displacement(n)[candidates]
            / max(float(np.abs(rig.displacement(n)).max()), NEGLIGIBLE_LENGTH_M)
            for n in names
        ],
        axis=1,
    )
    size = rig.face_scale
    position = rig.neutral[candidates] / size * POSITION_FEATURE_WEIGHT * np.sqrt(len(names))
    features = np.concatenate([position, motion], axis=1)
    energy = np.sum(motion**2, axis=1) + NONZERO_FLOOR
    normals = vertex_normals(rig.neutral, rig.faces)
    mirror = mirror_map(rig)
    centre = float(np.median(rig.neutral[:, 0]))
    taken_vertices = {p.vertex for p in taken}
    placed: list[ControlPoint] = []

    def nearest_free(target: FloatArray, pool: NDArray[np.int64]) -> int:
        order = np.argsort(((features[pool] - target) ** 2).sum(axis=1))
        for index in order:
            vertex = int(candidates[pool[index]])
            if vertex not in taken_vertices:
                return int(pool[index])
        raise DesignError(f"no free vertex left for a {group} handle")

    if mirror is not None and count % 2 == 0:
        left = np.nonzero(rig.neutral[candidates, 0] > centre)[0]
        if len(left) >= count // 2:
            for c, centre_feature in enumerate(
                _weighted_kmeans(features[left], energy[left], count // 2, seed)
            ):
                local = nearest_free(centre_feature, left)
                vertex = int(candidates[local])
                # The twin must be skin of the same region, so snap the mirror image to it.
                mirrored = rig.neutral[int(mirror[vertex])]
                twin = int(
                    candidates[
                        np.argmin(np.linalg.norm(rig.neutral[candidates] - mirrored, axis=1))
                    ]
                )
                taken_vertices.update({vertex, twin})
                placed.append(_handle(rig, group, f"{group}_left_{c}", vertex, normals))
                placed.append(_handle(rig, group, f"{group}_right_{c}", twin, normals))
            return placed
    everything = np.arange(len(candidates))
    for c, centre_feature in enumerate(_weighted_kmeans(features, energy, count, seed)):
        local = nearest_free(centre_feature, everything)
        vertex = int(candidates[local])
        taken_vertices.add(vertex)
        x = rig.neutral[vertex, 0] - centre
        side = "centre" if abs(x) < SYMMETRY_TOLERANCE * size else ("left" if x > 0 else "right")
        placed.append(_handle(rig, group, f"{group}_{side}_{c}", vertex, normals))
    return placed


class Placement(NamedTuple):
    """Placed control points and what the placement found on the rig.

    Attributes:
        points: the control points (fixed ones first, in their order).
        rigid_vertices: joint name -> vertices it carries rigidly (eyeballs; teeth and a tongue
            that move rigidly with the jaw).
        attachments: (U,) for vertices of a separate deforming component (eyelashes), the face
            vertex whose skinning they share; -1 elsewhere.
        notes: what was assumed or changed, for the designer to read.
    """

    points: tuple[ControlPoint, ...]
    rigid_vertices: dict[str, NDArray[np.int64]]
    attachments: NDArray[np.int64]
    notes: tuple[str, ...]


def place_control_points(
    rig: FaceRig,
    budget: Mapping[str, int] | None = None,
    fixed: Sequence[ControlPoint] = (),
    seed: int = 0,
    up: FloatArray | None = None,
) -> Placement:
    """Place a full set of control points under a per-group budget.

    Skin handles sit on the face skin only, never on a separate component (eyeballs, teeth,
    a tongue, eyelashes). An eyeball joint needs eyeball geometry that the side's ``eyeLook*``
    shapes turn (:func:`find_eyeballs`); where the rig has none, that side's eyeball budget is
    spent on eyelid handles, where its eye shapes move, and a note says so.

    Args:
        rig: a rig with vertex regions labelled.
        budget: control points per group (default: the paper's 21).
        fixed: control points the designer fixed (a layout); they count against the budget.
        seed: clustering seed.
        up: (3,) the face's up (default +Y), for the jaw joint's frame.

    Raises:
        DesignError: the jaw budget is 1 but the rig has no ``jawOpen``; a region has too few
            skin vertices for its handles.
        LayoutError: the layout fixes more control points of a group than the budget allows.
    """
    if not rig.vertex_regions.size:
        raise DesignError("label the rig's vertex regions first (facekit.rig.label_vertex_regions)")
    full = validate_budget(PAPER_BUDGET if budget is None else budget)
    fixed_by_group: dict[str, list[ControlPoint]] = {g: [] for g in CONTROL_POINT_GROUPS}
    for point in fixed:
        fixed_by_group[point.group].append(point)
    for group, group_points in fixed_by_group.items():
        if len(group_points) > full[group]:
            raise LayoutError(
                f"the layout fixes {len(group_points)} {group} control points but the budget allows "
                f"{full[group]}; raise the budget or remove some"
            )
    components = find_components(rig)
    notes: list[str] = []
    points: list[ControlPoint] = list(fixed)
    rigid: dict[str, NDArray[np.int64]] = {}
    if full["jaw"] and not fixed_by_group["jaw"]:
        jaw = find_jaw(rig, up)
        if jaw is None:
            raise DesignError(
                "the jaw budget is 1 but the rig has no jawOpen shape to fit the jaw to"
            )
        points.append(jaw.control_point)
    jaw_carried = [
        part.vertices
        for part in components.of_kind("mouth_interior")
        if part.motion == "rigid" and all(n.startswith("jaw") for n in part.moved_by)
    ]
    if jaw_carried and (full["jaw"] or fixed_by_group["jaw"]):
        jaw_name = (fixed_by_group["jaw"][0] if fixed_by_group["jaw"] else points[-1]).name
        rigid[jaw_name] = np.concatenate(jaw_carried)
    eyeballs = find_eyeballs(rig, components)
    for part in eyeballs:
        rigid[part.control_point.name] = part.rigid_vertices
    wanted = full["eyeball"] - len(fixed_by_group["eyeball"])
    # A fixed eyeball takes the side its pivot is on, whatever the designer named it.
    mid_plane = float(np.median(rig.neutral[:, 0]))
    fixed_sides = {"left" if p.pivot[0] > mid_plane else "right" for p in fixed_by_group["eyeball"]}
    for part in eyeballs:
        if wanted <= 0:
            break
        if part.control_point.name.split("_")[-1] in fixed_sides:
            continue
        points.append(part.control_point)
        wanted -= 1
    if wanted > 0:
        sides = sorted(
            {"left", "right"} - fixed_sides - {p.control_point.name[8:] for p in eyeballs}
        )
        static = [c for c in components.of_kind("eyeball") if c.motion == "static"]
        why = (
            f"the rig's eyeball meshes ({len(static)}) are static in every shape"
            if static
            else "the rig has no eyeball meshes"
        )
        full["eyelid"] += wanted
        notes.append(
            f"eyeLook* turn no eyeball geometry on the {' and '.join(sides) or 'needed'} "
            f"side(s) ({why}; the eye shapes move eyelid skin only): the {wanted} eyeball "
            f"control point(s) of the budget are eyelid handles instead "
            f"({full['eyelid']} in all); add eyeball meshes that rotate in eyeLook* for "
            f"eyeball joints"
        )
    for point in fixed_by_group["eyeball"]:
        if point.name not in rigid:
            distance = np.linalg.norm(rig.neutral - point.pivot, axis=1)
            near = [v for v in rigid.values() if distance[v].mean() < 0.03]
            if near:
                rigid[point.name] = near[0]
    face = components.face_mask()
    excluded = np.nonzero(~face)[0]
    for offset, group in enumerate(g for g in CONTROL_POINT_GROUPS if g not in JOINT_GROUPS):
        count = full[group] - len(fixed_by_group[group])
        points.extend(
            place_skin_handles(
                rig,
                group,
                count,
                excluded=excluded,
                taken=[p for p in points if p.kind == "skin"],
                seed=seed + offset,
            )
        )
    rigid = {name: vertices for name, vertices in rigid.items() if name in {p.name for p in points}}
    attachments = _attachments(rig, components, rigid)
    return Placement(tuple(points), rigid, attachments, tuple(notes))


def _attachments(
    rig: FaceRig, components: RigComponents, rigid: Mapping[str, NDArray[np.int64]]
) -> NDArray[np.int64]:
    """(U,) the nearest face vertex of each vertex of a moving separate part no joint carries."""
    from scipy.spatial import cKDTree

    attachments = -np.ones(rig.num_vertices, dtype=np.int64)
    carried = np.zeros(rig.num_vertices, dtype=bool)
    for vertices in rigid.values():
        carried[vertices] = True
    face = components.face.vertices
    tree = cKDTree(rig.neutral[face])
    for part in components.components[1:]:
        loose = part.vertices[~carried[part.vertices]]
        if part.motion == "static" or not len(loose):
            continue
        _, nearest = tree.query(rig.neutral[loose])
        attachments[loose] = face[nearest]
    return attachments
