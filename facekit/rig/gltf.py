"""glTF / GLB rigs: meshes with morph targets.

Target names come from ``mesh.extras.targetNames`` (Blender, three.js) or
``primitive.extras.targetNames``; dense or sparse accessors. Node transforms are applied (not
to skinned meshes, which the glTF spec places by their joints). Several meshes are
concatenated in mesh order.
"""

from __future__ import annotations

import base64
import os
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..atomic import atomic_write
from ..errors import RigError
from .checks import assemble_rig, check_degenerate_faces, resolve_shape_names
from .face_rig import FaceRig
from .units import resolve_units

_GLTF_COMPONENT_DTYPES: dict[int, Any] = {
    5120: np.int8,
    5121: np.uint8,
    5122: np.int16,
    5123: np.uint16,
    5125: np.uint32,
    5126: np.float32,
}
_GLTF_TYPE_WIDTHS: dict[str, int] = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_GLTF_TRIANGLES = 4


def load_gltf(path: Path, units: str | None) -> FaceRig:
    """The rig of a glTF/GLB file (metres, regions not yet labelled).

    Raises:
        RigError: malformed file, no meshes, non-triangle primitives, unnamed or unknown
            targets, topology mismatch, NaN/inf, implausible units, degenerate faces.
    """
    import pygltflib

    try:
        gltf = pygltflib.GLTF2().load(str(path))
    except Exception as error:  # pygltflib raises json, struct and key errors alike
        raise RigError(f"malformed glTF {path.name}: {error}") from error
    if gltf is None or not gltf.meshes:
        raise RigError(f"glTF {path.name} has no meshes")
    try:
        world = _mesh_world_matrices(gltf)
        positions: list[NDArray[np.float64]] = []
        triangles: list[NDArray[np.int64]] = []
        targets: list[dict[str, NDArray[np.float64]]] = []
        offset = 0
        for mesh_index, mesh in enumerate(gltf.meshes):
            mesh_names = _gltf_list(getattr(mesh, "extras", None))
            for matrix in world.get(mesh_index, [np.eye(4)]):
                for primitive in mesh.primitives:
                    mode = _GLTF_TRIANGLES if primitive.mode is None else primitive.mode
                    if mode != _GLTF_TRIANGLES:
                        raise RigError(
                            f"glTF {path.name}: mesh {mesh.name or mesh_index} has a primitive "
                            f"in mode {mode}; only triangle lists (mode 4) are supported"
                        )
                    if primitive.attributes.POSITION is None:
                        raise RigError(f"glTF {path.name}: a primitive has no POSITION")
                    local = _read_accessor(gltf, path, primitive.attributes.POSITION)
                    if local.ndim != 2 or local.shape[1] != 3:
                        raise RigError(f"glTF {path.name}: POSITION is not VEC3")
                    linear, shift = matrix[:3, :3], matrix[:3, 3]
                    positions.append(local @ linear.T + shift)
                    if primitive.indices is not None:
                        index = _read_accessor(gltf, path, primitive.indices).astype(np.int64)
                    else:
                        index = np.arange(len(local), dtype=np.int64)
                    if index.size % 3:
                        raise RigError(
                            f"glTF {path.name}: {index.size} triangle indices, not a multiple of 3"
                        )
                    index = index.reshape(-1, 3)
                    if index.size and (index.min() < 0 or index.max() >= len(local)):
                        raise RigError(
                            f"glTF {path.name}: triangle indices reach {index.max()} but the "
                            f"primitive has {len(local)} vertices"
                        )
                    triangles.append(index + offset)
                    names = _gltf_list(getattr(primitive, "extras", None)) or mesh_names
                    primitive_targets = primitive.targets or []
                    if primitive_targets and len(names) != len(primitive_targets):
                        raise RigError(
                            f"glTF {path.name}: mesh {mesh.name or mesh_index} has "
                            f"{len(primitive_targets)} morph targets but {len(names)} target "
                            f"names (extras.targetNames)"
                        )
                    named: dict[str, NDArray[np.float64]] = {}
                    for target_name, target in zip(names, primitive_targets, strict=False):
                        accessor = (
                            target.get("POSITION")
                            if isinstance(target, dict)
                            else getattr(target, "POSITION", None)
                        )
                        if accessor is None:
                            continue
                        delta = _read_accessor(gltf, path, accessor)
                        if delta.shape != local.shape:
                            raise RigError(
                                f"topology mismatch: glTF {path.name} morph target "
                                f"{target_name!r} has {len(delta)} vertices, its primitive "
                                f"{len(local)}"
                            )
                        named[str(target_name)] = delta @ linear.T
                    targets.append(named)
                    offset += len(local)
    except RigError:
        raise
    except Exception as error:  # a broken accessor or buffer surfaces as many types
        raise RigError(f"malformed glTF {path.name}: {error}") from error
    neutral = np.concatenate(positions)
    faces = np.concatenate(triangles)
    if not np.all(np.isfinite(neutral)):
        raise RigError(f"glTF {path.name}: vertices have NaN or infinite coordinates")
    notes: list[str] = []
    all_names = sorted({n for named in targets for n in named})
    driven, ignored = resolve_shape_names(
        all_names, [repr(n) for n in all_names], f"glTF {path.name}", "morph target"
    )
    notes.extend(ignored)
    by_canonical = {name: all_names[i] for name, i in driven.items()}
    names = [n for n in BLENDSHAPE_NAMES if n in by_canonical]
    displacements = np.zeros((len(names), len(neutral), 3))
    start = 0
    for named, block in zip(targets, positions, strict=True):
        for b, canonical in enumerate(names):
            if by_canonical[canonical] in named:
                displacements[b, start : start + len(block)] = named[by_canonical[canonical]]
        start += len(block)
    scale, unit_note = resolve_units(neutral, units, path.name)
    notes.insert(0, unit_note)
    neutral_m = neutral * scale
    check_degenerate_faces(neutral_m, faces, path.name)
    return assemble_rig(neutral_m, faces, names, displacements * scale, path.stem, notes)


def _gltf_list(extras: Any) -> list[str]:
    if isinstance(extras, dict):
        value = extras.get("targetNames")
        if isinstance(value, list):
            return [str(v) for v in value]
    return []


def _mesh_world_matrices(gltf: Any) -> dict[int, list[NDArray[np.float64]]]:
    """World matrices of every node instance of each mesh (default scene, else all roots)."""
    nodes = gltf.nodes or []
    children = {c for node in nodes for c in (node.children or [])}
    scene_index = gltf.scene if gltf.scene is not None else 0
    if gltf.scenes and 0 <= scene_index < len(gltf.scenes):
        roots = list(gltf.scenes[scene_index].nodes or [])
    else:
        roots = [i for i in range(len(nodes)) if i not in children]
    found: dict[int, list[NDArray[np.float64]]] = {}

    def visit(index: int, parent: NDArray[np.float64], depth: int) -> None:
        if depth > len(nodes):
            raise RigError("glTF node hierarchy has a cycle")
        node = nodes[index]
        matrix = parent @ _node_matrix(node)
        if node.mesh is not None:
            # a skinned mesh ignores its node's transform (glTF 2.0, 3.7.3): its vertices sit
            # in the skeleton's space, which at the bind pose is the scene's
            found.setdefault(node.mesh, []).append(np.eye(4) if node.skin is not None else matrix)
        for child in node.children or []:
            visit(child, matrix, depth + 1)

    for root in roots:
        visit(root, np.eye(4), 0)
    return found


def _node_matrix(node: Any) -> NDArray[np.float64]:
    if node.matrix is not None and len(node.matrix) == 16:
        return np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T  # column-major
    matrix = np.eye(4)
    if node.rotation is not None:
        x, y, z, w = (float(v) for v in node.rotation)
        matrix[:3, :3] = [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    if node.scale is not None:
        matrix[:3, :3] = matrix[:3, :3] * np.asarray(node.scale, dtype=np.float64)
    if node.translation is not None:
        matrix[:3, 3] = np.asarray(node.translation, dtype=np.float64)
    return matrix


def _buffer_bytes(gltf: Any, path: Path, index: int) -> bytes:
    buffer = gltf.buffers[index]
    uri = buffer.uri
    if uri is None:
        blob = gltf.binary_blob()
        if blob is None:
            raise RigError(f"glTF {path.name}: buffer {index} has no data")
        return bytes(blob)
    if uri.startswith("data:"):
        return base64.b64decode(uri.split(",", 1)[1])
    external = path.parent / uri
    if not external.is_file():
        raise RigError(f"glTF {path.name}: buffer file {uri!r} not found beside it")
    return external.read_bytes()


def _read_accessor(gltf: Any, path: Path, index: int) -> NDArray[np.float64]:
    accessor = gltf.accessors[index]
    dtype = np.dtype(_GLTF_COMPONENT_DTYPES[accessor.componentType]).newbyteorder("<")
    width = _GLTF_TYPE_WIDTHS[accessor.type]
    count = accessor.count
    values = np.zeros((count, width), dtype=np.float64)
    if accessor.bufferView is not None:
        view = gltf.bufferViews[accessor.bufferView]
        data = _buffer_bytes(gltf, path, view.buffer)
        start = (view.byteOffset or 0) + (accessor.byteOffset or 0)
        stride = view.byteStride or dtype.itemsize * width
        needed = start + stride * (count - 1) + dtype.itemsize * width if count else start
        if needed > len(data):
            raise RigError(
                f"glTF {path.name}: accessor {index} needs {needed} bytes, buffer has {len(data)}"
            )
        raw = np.lib.stride_tricks.as_strided(
            np.frombuffer(data, dtype=np.uint8, count=needed - start, offset=start),
            shape=(count, dtype.itemsize * width),
            strides=(stride, 1),
        )
        values = np.ascontiguousarray(raw).view(dtype).reshape(count, width).astype(np.float64)
    if accessor.sparse is not None:
        sparse = accessor.sparse
        index_dtype = np.dtype(_GLTF_COMPONENT_DTYPES[sparse.indices.componentType])
        index_view = gltf.bufferViews[sparse.indices.bufferView]
        index_data = _buffer_bytes(gltf, path, index_view.buffer)
        where = np.frombuffer(
            index_data,
            dtype=index_dtype.newbyteorder("<"),
            count=sparse.count,
            offset=(index_view.byteOffset or 0) + (sparse.indices.byteOffset or 0),
        ).astype(np.int64)
        value_view = gltf.bufferViews[sparse.values.bufferView]
        value_data = _buffer_bytes(gltf, path, value_view.buffer)
        replaced = np.frombuffer(
            value_data,
            dtype=dtype,
            count=sparse.count * width,
            offset=(value_view.byteOffset or 0) + (sparse.values.byteOffset or 0),
        ).reshape(sparse.count, width)
        if where.size and (where.min() < 0 or where.max() >= count):
            raise RigError(f"glTF {path.name}: sparse accessor {index} indexes past its count")
        values[where] = replaced
    if accessor.normalized and np.issubdtype(dtype, np.integer):
        values = np.maximum(values / np.iinfo(dtype).max, -1.0)
    return values[:, 0] if width == 1 else values


def save_rig_glb(
    rig: FaceRig,
    path: str | os.PathLike[str],
    parts: NDArray[np.int64] | None = None,
    node: dict[str, list[float]] | None = None,
) -> Path:
    """Write a rig as a GLB: one mesh, one triangle primitive per part, dense morph targets.

    The targets are named in ``mesh.extras.targetNames`` (as Blender writes them); vertices
    are written in metres (float32), grouped by part, each part's vertices in rig order.
    :func:`load_gltf` reads it back (vertex order by part).

    Args:
        rig: the rig.
        path: the ``.glb`` to write.
        parts: (U,) part label per vertex (default: one part); each part becomes a primitive
            holding the triangles whose first corner is in it (a triangle must not span parts).
        node: the mesh node's transform (``translation``, ``rotation``, ``scale``).

    Raises:
        RigError: a triangle spans two parts.
        OutputError: the file cannot be written.
    """
    import pygltflib

    labels = np.zeros(rig.num_vertices, dtype=np.int64) if parts is None else np.asarray(parts)
    if np.any(labels[rig.faces] != labels[rig.faces[:, :1]]):
        raise RigError("save_rig_glb: a triangle spans two parts; parts must be unconnected")
    blob = bytearray()
    views: list[Any] = []
    accessors: list[Any] = []

    def add(array: NDArray[Any], component: int, kind: str, bounds: bool) -> int:
        data = np.ascontiguousarray(array)
        views.append(pygltflib.BufferView(buffer=0, byteOffset=len(blob), byteLength=data.nbytes))
        blob.extend(data.tobytes())
        extra = (
            {"min": data.min(axis=0).tolist(), "max": data.max(axis=0).tolist()} if bounds else {}
        )
        accessors.append(
            pygltflib.Accessor(
                bufferView=len(views) - 1, componentType=component, count=len(data), type=kind,
                **extra,
            )
        )  # fmt: skip
        return len(accessors) - 1

    primitives = []
    for label in np.unique(labels):
        members = np.nonzero(labels == label)[0]
        local = -np.ones(rig.num_vertices, dtype=np.int64)
        local[members] = np.arange(len(members))
        triangles = rig.faces[labels[rig.faces[:, 0]] == label]
        position = add(rig.neutral[members].astype(np.float32), pygltflib.FLOAT, "VEC3", True)
        index = add(
            local[triangles].astype(np.uint32).ravel(), pygltflib.UNSIGNED_INT, "SCALAR", False
        )
        targets = [
            {"POSITION": add(d[members].astype(np.float32), pygltflib.FLOAT, "VEC3", True)}
            for d in rig.displacements
        ]
        primitives.append(
            pygltflib.Primitive(
                attributes=pygltflib.Attributes(POSITION=position), indices=index, targets=targets
            )
        )
    mesh = pygltflib.Mesh(
        name=rig.name,
        primitives=primitives,
        weights=[0.0] * len(rig.blendshape_names),
        extras={"targetNames": list(rig.blendshape_names)},
    )
    gltf = pygltflib.GLTF2(
        scene=0,
        scenes=[pygltflib.Scene(nodes=[0])],
        nodes=[pygltflib.Node(mesh=0, **(node or {}))],
        meshes=[mesh],
        accessors=accessors,
        bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=len(blob))],
    )
    gltf.set_binary_blob(bytes(blob))
    target = Path(path)
    with atomic_write(target, "wb") as stream:
        stream.write(b"".join(gltf.save_to_bytes()))
    return target
