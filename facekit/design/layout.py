"""Designer layouts: control points fixed by hand in a YAML file, the optimiser doing the rest.

A layout file::

    budget: {brow: 4, eyelid: 4, eyeball: 2, nose: 2, cheek: 2, mouth: 6, jaw: 1}   # optional
    control_points:
      - name: mouth_corner_left
        group: mouth                 # brow, eyelid, eyeball, nose, cheek, mouth, jaw
        vertex: 1579                 # skin handles: a vertex index, or
        # position: [0.024, -0.044, 0.047]   # metres, snapped to the nearest vertex
        translation_bounds_mm: 12    # one number (+-), or {x: [lo, hi], y: [..], z: [..]}
        rotation_bounds_deg: {x: [-20, 20], y: [-20, 20], z: [-10, 10]}
      - name: jaw
        group: jaw
        pivot: [0.0, -0.025, -0.038] # joints: the pivot in metres
        frame: {x_axis: [1, 0, 0], y_axis: [0, 1, 0], z_axis: [0, 0, 1]}   # optional

Omitted frames are normal-aligned for skin handles and the face's axes for joints; omitted
bounds take the optimiser's defaults.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import LayoutError
from ..rig.face_rig import FaceRig
from ..rig.mesh_graph import vertex_normals
from ..spec.control_points import (
    CONTROL_POINT_GROUPS,
    JOINT_GROUPS,
    ControlPoint,
    normal_aligned_frame,
)
from ..yaml_fields import YamlFields, read_yaml
from .placement import (
    EYEBALL_ROTATION_DEG,
    HANDLE_ROTATION_DEG,
    HANDLE_TRANSLATION_MM,
    JAW_ROTATION_DEG,
    JAW_TRANSLATION_MM,
    validate_budget,
)

POINT_KEYS: tuple[str, ...] = (
    "name", "group", "kind", "vertex", "position", "pivot", "frame",
    "translation_bounds_mm", "rotation_bounds_deg",
)  # fmt: skip
TOP_KEYS: tuple[str, ...] = ("budget", "control_points")


@dataclass(frozen=True)
class Layout:
    """Control points a designer fixed, and optionally the per-group budget."""

    control_points: tuple[ControlPoint, ...]
    budget: dict[str, int] | None = None


def _bounds(fields: YamlFields, value: Any, default: np.ndarray, where: str) -> np.ndarray:
    """(3, 2) bounds from one number (+-) or ``{x: [lo, hi], y: .., z: ..}``."""
    if value is None:
        return default
    if isinstance(value, int | float) and not isinstance(value, bool):
        return np.array([[-abs(value), abs(value)]] * 3, dtype=np.float64)
    if isinstance(value, dict):
        unknown = sorted(set(value) - {"x", "y", "z"}, key=str)
        if unknown:
            raise fields.fail(where, f"unknown axes {unknown}; valid: x, y, z")
        rows = []
        for i, axis in enumerate("xyz"):
            pair = value.get(axis, default[i].tolist())
            if not (
                isinstance(pair, list)
                and len(pair) == 2
                and all(isinstance(v, int | float) and not isinstance(v, bool) for v in pair)
            ):
                raise fields.fail(f"{where}.{axis}", f"must be [lower, upper], got {pair!r}")
            rows.append(pair)
        return np.array(rows, dtype=np.float64)
    raise fields.fail(where, f"must be a number or {{x: [lo, hi], y: .., z: ..}}, got {value!r}")


def parse_layout(document: Any, rig: FaceRig, source: str = "layout") -> Layout:
    """Build a :class:`Layout` from parsed YAML data, against the rig it will be used on."""
    fields = YamlFields(source, LayoutError)
    if not isinstance(document, dict):
        raise LayoutError(f"{source}: a layout must be a mapping with keys {', '.join(TOP_KEYS)}")
    fields.mapping(document, "(top level)", (), TOP_KEYS)
    budget = None
    if "budget" in document:
        raw = document["budget"]
        if not isinstance(raw, dict) or not all(
            isinstance(v, int) and not isinstance(v, bool) for v in raw.values()
        ):
            raise fields.fail("budget", f"must map groups to integers, got {raw!r}")
        budget = fields.build("budget", lambda: validate_budget(raw))
    entries = fields.sequence(document.get("control_points", []), "control_points")
    normals = vertex_normals(rig.neutral, rig.faces)
    points = []
    for i, item in enumerate(entries):
        where = f"control_points[{i}]"
        entry = fields.mapping(item, where, ("name", "group"), POINT_KEYS[2:])
        name = fields.string(entry["name"], f"{where}.name")
        group = fields.choice(entry["group"], f"{where}.group", CONTROL_POINT_GROUPS, "group")
        kind = entry.get("kind", "joint" if group in JOINT_GROUPS else "skin")
        if kind == "skin":
            if "vertex" in entry:
                vertex = entry["vertex"]
                if (
                    not isinstance(vertex, int)
                    or isinstance(vertex, bool)
                    or not (0 <= vertex < rig.num_vertices)
                ):
                    raise fields.fail(
                        f"{where}.vertex",
                        f"must be a vertex index in 0..{rig.num_vertices - 1}, got {vertex!r}",
                    )
            elif "position" in entry:
                position = fields.vector(entry["position"], f"{where}.position", 3)
                vertex = int(np.argmin(np.linalg.norm(rig.neutral - position, axis=1)))
            else:
                raise fields.fail(where, "a skin handle needs 'vertex' or 'position'")
            pivot = rig.neutral[vertex]
            frame = normal_aligned_frame(normals[vertex])
            translation_default = np.array(
                [[-HANDLE_TRANSLATION_MM[1] / 2, HANDLE_TRANSLATION_MM[1] / 2]] * 3
            )
            rotation_default = np.array([[-HANDLE_ROTATION_DEG, HANDLE_ROTATION_DEG]] * 3)
        else:
            if "pivot" not in entry:
                raise fields.fail(where, "a joint needs a 'pivot' [m]")
            vertex = -1
            pivot = fields.vector(entry["pivot"], f"{where}.pivot", 3)
            frame = np.eye(3)
            if group == "jaw":
                translation_default = np.array([[-JAW_TRANSLATION_MM, JAW_TRANSLATION_MM]] * 3)
                rotation_default = np.array(JAW_ROTATION_DEG)
            else:
                translation_default = np.zeros((3, 2))
                rotation_default = np.array(
                    [[-EYEBALL_ROTATION_DEG, EYEBALL_ROTATION_DEG]] * 2 + [[-5.0, 5.0]]
                )
        if "frame" in entry:
            raw = entry["frame"]
            if not isinstance(raw, dict) or sorted(raw, key=str) != ["x_axis", "y_axis", "z_axis"]:
                raise fields.fail(f"{where}.frame", "must have exactly x_axis, y_axis, z_axis")
            frame = np.column_stack(
                [fields.vector(raw[f"{a}_axis"], f"{where}.frame.{a}_axis", 3) for a in "xyz"]
            )
        translation = _bounds(
            fields, entry.get("translation_bounds_mm"), translation_default,
            f"{where}.translation_bounds_mm",
        )  # fmt: skip
        rotation = _bounds(
            fields,
            entry.get("rotation_bounds_deg"),
            rotation_default,
            f"{where}.rotation_bounds_deg",
        )
        point = partial(
            ControlPoint, name=name, group=group, kind=kind, pivot=pivot, frame=frame,
            translation_bounds_mm=translation, rotation_bounds_deg=rotation, vertex=vertex,
        )  # fmt: skip
        points.append(fields.build(where, point))
    names = [p.name for p in points]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise fields.fail(
            "control_points", f"control point names must be unique; repeated: {repeated}"
        )
    return Layout(tuple(points), budget)


def load_layout(path: str | os.PathLike[str], rig: FaceRig) -> Layout:
    """Read a layout YAML file (safe loader) for a rig."""
    file = Path(path)
    return parse_layout(read_yaml(file, LayoutError, "layout"), rig, str(file))
