"""Load a face rig from an OBJ folder, a glTF/GLB file with morph targets, or facekit's npz.

Formats:

* **OBJ folder**: the neutral face as ``neutral.obj`` or ``ABase.obj`` and one OBJ per
  blendshape, named by its ARKit or Live Link spelling (``eyeBlinkLeft.obj``,
  ``EyeBlinkLeft.obj``, ``eyeBlink_L.obj``), holding absolute vertex positions in the same
  topology as the neutral. ``tongueOut.obj`` is ignored (the robot has no tongue). Files are
  read by :func:`read_obj`, which keeps the file's vertex order exactly (general mesh loaders
  split a multi-material OBJ into parts, which reorders its vertices).
* **glTF / GLB**: one or more meshes with morph targets, named in ``mesh.extras.targetNames``
  (Blender, three.js) or ``primitive.extras.targetNames``; dense or sparse accessors. Node
  transforms are applied (not to skinned meshes, which the glTF spec places by their joints).
  Several meshes are concatenated in mesh order.
* **npz**: facekit's own format, written by :func:`save_rig_npz` (keys ``neutral``,
  ``faces``, ``blendshape_names``, ``displacements``, optional ``vertex_regions``), in metres.

Rigs are stored in metres. The units of an OBJ or glTF rig are given explicitly (``"m"``,
``"cm"``, ``"mm"``) or detected from the neutral face's bounding-box diagonal, which for a
face lies in :data:`facekit.tolerances.FACE_DIAGONAL_RANGE_M`; what was assumed is recorded in
:attr:`FaceRig.notes`.
"""

from __future__ import annotations

import base64
import contextlib
import dataclasses
import math
import os
import re
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, canonical_name, is_blendshape_name
from ..errors import InvalidChoiceError, OutputError, RigError
from ..tolerances import DEGENERATE_FACE_AREA, FACE_DIAGONAL_RANGE_M
from .face_rig import FaceRig
from .regions import label_vertex_regions, load_region_overrides

#: Metres per unit for the accepted unit names.
UNIT_SCALES: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001}

#: File stems (lower case) accepted as the neutral face of an OBJ folder.
NEUTRAL_STEMS: tuple[str, ...] = ("neutral", "abase")

#: File extensions :func:`load_rig` reads (besides an OBJ folder).
SUPPORTED_EXTENSIONS: tuple[str, ...] = (".npz", ".glb", ".gltf")

#: The "/texture/normal" part of an OBJ face corner.
_OBJ_INDEX_SUFFIX = re.compile(r"/\S*")

#: Keys of facekit's rig npz that must be present.
NPZ_REQUIRED_KEYS: tuple[str, ...] = ("neutral", "faces", "blendshape_names", "displacements")

#: Degenerate (zero-area) triangles tolerated in a neutral mesh, as a fraction of all
#: triangles; a handful is common in scanned and sculpted meshes and harmless to skinning.
MAX_DEGENERATE_FACE_FRACTION = 0.01

#: A blendshape OBJ smaller than this fraction of the neutral holds displacements, not the
#: absolute positions the format requires [-].
RELATIVE_DISPLACEMENT_FILE_SIZE = 0.3

#: A typical face's bounding-box diagonal [m]; unit detection picks the scale closest to it.
TYPICAL_FACE_DIAGONAL_M = 0.25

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


def load_rig(
    path: str | os.PathLike[str],
    units: str | None = None,
    regions: str | os.PathLike[str] | None = None,
) -> FaceRig:
    """Load a face rig and label its vertices by facial region.

    Args:
        path: an OBJ folder, a ``.glb`` / ``.gltf`` file or a facekit ``.npz``.
        units: ``"m"``, ``"cm"`` or ``"mm"``; None detects them from the face's size (OBJ and
            glTF; an npz is in metres unless ``units`` says otherwise).
        regions: optional JSON/YAML file ``{region: [vertex indices]}`` whose labels replace
            the automatic ones for the vertices it lists.

    Returns:
        The rig in metres, with :attr:`FaceRig.vertex_regions` set and :attr:`FaceRig.notes`
        saying what was assumed (units, missing or ignored shapes).

    Raises:
        RigError: the path is missing or unsupported, or the rig is malformed (topology
            mismatch, unknown names, NaN/inf, degenerate faces, implausible units).
    """
    if units is not None and units not in UNIT_SCALES:
        raise InvalidChoiceError("rig units", units, UNIT_SCALES)
    source = Path(path)
    if not source.exists():
        raise RigError(f"face rig {str(source)!r} does not exist")
    if source.is_dir():
        rig = _load_obj_folder(source, units)
    elif source.suffix.lower() == ".npz":
        rig = _load_npz(source, units)
    elif source.suffix.lower() in (".glb", ".gltf"):
        rig = _load_gltf(source, units)
    elif source.suffix.lower() == ".obj":
        raise RigError(
            f"face rig {str(source)!r} is one OBJ file; pass the folder that holds it, the "
            f"neutral (neutral.obj or ABase.obj) and one OBJ per blendshape"
        )
    else:
        raise RigError(
            f"face rig {str(source)!r}: unsupported file type {source.suffix or '(none)'!r}; "
            f"supported: an OBJ folder (neutral.obj or ABase.obj + one OBJ per blendshape), "
            f"{', '.join(SUPPORTED_EXTENSIONS)}"
        )
    if regions is not None:
        labels = rig.vertex_regions if rig.vertex_regions.size else label_vertex_regions(rig)
        overrides = load_region_overrides(regions, rig.num_vertices)
        labels = labels.copy()
        for region, indices in overrides.items():
            labels[indices] = region
        rig = dataclasses.replace(
            rig,
            vertex_regions=labels,
            notes=(*rig.notes, f"region labels of {sum(map(len, overrides.values()))} "
                   f"vertices taken from {Path(regions).name}"),
        )  # fmt: skip
    elif not rig.vertex_regions.size:
        rig = rig.with_regions(label_vertex_regions(rig))
    return rig


def save_rig_npz(rig: FaceRig, path: str | os.PathLike[str]) -> Path:
    """Write a rig to facekit's npz format (metres); :func:`load_rig` reads it back exactly.

    The file is written to a temporary name beside ``path`` and then moved into place, so a
    failed write leaves no partial file.

    Returns:
        The path written.

    Raises:
        OutputError: the folder does not exist or cannot be written.
    """
    target = Path(path)
    if target.suffix.lower() != ".npz":
        target = target.with_name(target.name + ".npz")
    if not target.parent.is_dir():
        raise OutputError(f"cannot write rig to {str(target)!r}: folder does not exist")
    arrays: dict[str, Any] = {
        "neutral": rig.neutral,
        "faces": rig.faces,
        "blendshape_names": np.asarray(rig.blendshape_names, dtype="<U32"),
        "displacements": rig.displacements,
        "name": np.asarray(rig.name),
        "notes": np.asarray(rig.notes, dtype=str),
    }
    if rig.vertex_regions.size:
        arrays["vertex_regions"] = rig.vertex_regions
    try:
        handle, temporary = tempfile.mkstemp(suffix=".npz.tmp", dir=target.parent)
        with os.fdopen(handle, "wb") as stream:
            np.savez(stream, **arrays)
        os.replace(temporary, target)
    except OSError as error:
        raise OutputError(f"cannot write rig to {str(target)!r}: {error}") from error
    return target


def save_rig_obj_folder(rig: FaceRig, folder: str | os.PathLike[str], decimals: int = 6) -> Path:
    """Write a rig as an OBJ folder: ``neutral.obj`` plus one ``<arkitName>.obj`` per shape.

    Each file holds absolute vertex positions in metres with ``decimals`` decimals, in the
    rig's vertex order, and the same triangles. The folder is written beside its final place
    and then moved there, so a failed write leaves nothing half-written.

    Returns:
        The folder written.

    Raises:
        OutputError: the folder exists and is not empty, or cannot be written.
    """
    target = Path(folder)
    if target.exists() and (not target.is_dir() or any(target.iterdir())):
        raise OutputError(f"cannot write OBJ folder {str(target)!r}: it exists and is not empty")
    if not target.parent.is_dir():
        raise OutputError(f"cannot write OBJ folder {str(target)!r}: parent folder does not exist")
    face_lines = "".join(f"f {a} {b} {c}\n" for a, b, c in (rig.faces + 1).tolist())
    number = f"{{:.{decimals}f}}"
    vertex_format = f"v {number} {number} {number}\n"

    def obj_text(vertices: NDArray[np.float64], title: str) -> str:
        rounded = np.round(vertices, decimals) + 0.0  # +0.0 turns -0.0 into 0.0
        body = "".join(vertex_format.format(*v) for v in rounded.tolist())
        return f"# {title}\n# facekit face rig, metres\n{body}{face_lines}"

    try:
        staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
        (staging / "neutral.obj").write_text(obj_text(rig.neutral, f"{rig.name} neutral"))
        for b, name in enumerate(rig.blendshape_names):
            shape = rig.neutral + rig.displacements[b]
            (staging / f"{name}.obj").write_text(obj_text(shape, f"{rig.name} {name}"))
        if target.exists():
            target.rmdir()
        os.replace(staging, target)
    except OSError as error:
        raise OutputError(f"cannot write OBJ folder {str(target)!r}: {error}") from error
    return target


# --------------------------------------------------------------------------------------------
# OBJ folder


def _load_obj_folder(folder: Path, units: str | None) -> FaceRig:
    objs = sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() == ".obj")
    if not objs:
        raise RigError(
            f"face rig folder {str(folder)!r} has no OBJ files; expected neutral.obj or "
            f"ABase.obj plus one <arkitName>.obj per blendshape"
        )
    neutral_paths = [p for p in objs if p.stem.lower() in NEUTRAL_STEMS]
    if not neutral_paths:
        raise RigError(
            f"face rig folder {str(folder)!r} has {len(objs)} OBJ files but no neutral face; "
            f"name it neutral.obj or ABase.obj"
        )
    if len(neutral_paths) > 1:
        raise RigError(
            f"face rig folder {str(folder)!r} has several neutral faces "
            f"({', '.join(p.name for p in neutral_paths)}); keep one"
        )
    neutral_path = neutral_paths[0]
    notes: list[str] = []
    shape_paths: dict[str, Path] = {}
    unknown: list[str] = []
    for p in objs:
        if p == neutral_path:
            continue
        if not is_blendshape_name(p.stem):
            unknown.append(p.name)
            continue
        name = canonical_name(p.stem)
        if name not in BLENDSHAPE_NAMES:
            notes.append(f"{p.name} ignored: {name} is not driven by facekit")
            continue
        if name in shape_paths:
            raise RigError(
                f"face rig folder {str(folder)!r}: {shape_paths[name].name} and {p.name} are "
                f"both blendshape {name}; keep one"
            )
        shape_paths[name] = p
    if unknown:
        raise RigError(
            f"face rig folder {str(folder)!r}: {', '.join(unknown)} "
            f"{'is not a blendshape name' if len(unknown) == 1 else 'are not blendshape names'}"
            f"; valid names (ARKit camelCase, or Live Link EyeBlinkLeft / eyeBlink_L "
            f"spellings): {', '.join(BLENDSHAPE_NAMES)}"
        )
    neutral, faces = read_obj(neutral_path)
    names: list[str] = []
    shapes: list[NDArray[np.float64]] = []
    for name in BLENDSHAPE_NAMES:
        if name not in shape_paths:
            continue
        p = shape_paths[name]
        vertices, shape_faces = read_obj(p)
        if len(vertices) != len(neutral) or shape_faces.shape != faces.shape:
            raise RigError(
                f"topology mismatch: {p.name} has {len(vertices)} vertices and "
                f"{len(shape_faces)} faces, neutral {neutral_path.name} has {len(neutral)} "
                f"vertices and {len(faces)} faces"
            )
        differing = int(np.count_nonzero(np.any(shape_faces != faces, axis=1)))
        if differing:
            raise RigError(
                f"topology mismatch: {p.name} has the same counts as {neutral_path.name} but "
                f"{differing} of its {len(faces)} faces index different vertices"
            )
        if _diagonal(vertices) < RELATIVE_DISPLACEMENT_FILE_SIZE * _diagonal(neutral):
            raise RigError(
                f"{p.name} is {_diagonal(vertices):.3g} units across, the neutral "
                f"{_diagonal(neutral):.3g}: it looks like displacements from the neutral; "
                f"blendshape OBJs must hold absolute vertex positions (neutral + displacement)"
            )
        names.append(name)
        shapes.append(vertices)
    if not names:
        notes.append(f"{folder.name} has a neutral face but no blendshapes")
    scale, unit_note = _resolve_units(neutral, units, neutral_path.name)
    notes.insert(0, unit_note)
    neutral_m = neutral * scale
    displacements = (
        (np.stack(shapes) - neutral) * scale if shapes else np.zeros((0, len(neutral), 3))
    )
    _check_degenerate_faces(neutral_m, faces, neutral_path.name)
    return _make_rig(neutral_m, faces, names, displacements, folder.name, notes)


def read_obj(path: str | os.PathLike[str]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Vertex positions and triangles of an OBJ file, exactly in the file's vertex order.

    Reads ``v`` lines (extra per-vertex colour values are ignored) and ``f`` lines (``i``,
    ``i/j``, ``i//k``, ``i/j/k`` and negative indices; polygons are fan-triangulated); texture
    coordinates, normals, groups and materials are ignored. Unlike a general mesh loader it
    never splits the mesh by material or group, merges or drops vertices, so vertex ``i`` of
    every blendshape file is vertex ``i`` of the neutral.

    Returns:
        (U, 3) vertices as written (file units) and (F, 3) vertex indices (0-based).

    Raises:
        RigError: the file cannot be read, or has a malformed line, fewer than 4 vertices, no
            faces, face indices outside the vertex list, or NaN/inf coordinates.
    """
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8", errors="replace")
    except OSError as error:
        raise RigError(f"cannot read OBJ {source.name}: {error}") from error
    fast = _parse_plain_obj(text)
    if fast is not None:
        return _checked_obj(source, *fast)
    vertex_rows: list[list[float]] = []
    triangles: list[tuple[int, int, int]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if line.startswith(("v ", "v\t")):
            fields = line.split()
            try:
                vertex_rows.append([float(fields[1]), float(fields[2]), float(fields[3])])
            except (IndexError, ValueError):
                raise RigError(
                    f"malformed OBJ {source.name}, line {number}: a vertex needs 3 numbers, got "
                    f"{line.strip()!r}"
                ) from None
        elif line.startswith(("f ", "f\t")):
            fields = line.split()[1:]
            try:
                corners = [int(field.split("/", 1)[0]) for field in fields]
            except ValueError:
                raise RigError(
                    f"malformed OBJ {source.name}, line {number}: bad face {line.strip()!r}"
                ) from None
            if len(corners) < 3 or 0 in corners:
                raise RigError(
                    f"malformed OBJ {source.name}, line {number}: a face needs 3 or more "
                    f"1-based vertex indices, got {line.strip()!r}"
                )
            count = len(vertex_rows)  # negative indices count back from the last vertex so far
            index = [c - 1 if c > 0 else count + c for c in corners]
            triangles.extend((index[0], index[k], index[k + 1]) for k in range(1, len(index) - 1))
    vertices = np.asarray(vertex_rows, dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    return _checked_obj(source, vertices, faces)


def _parse_plain_obj(text: str) -> tuple[NDArray[np.float64], NDArray[np.int64]] | None:
    """Vectorised reading of the common case (3 numbers per vertex, triangles, positive
    indices, space-separated); None where the file needs the line-by-line reader."""
    if "\t" in text:
        return None
    lines = text.splitlines()
    vertex_text = " ".join([line[2:] for line in lines if line.startswith("v ")])
    face_lines = [line[2:] for line in lines if line.startswith("f ")]
    face_text = " ".join(face_lines)
    if "/" in face_text:
        face_text = _OBJ_INDEX_SUFFIX.sub("", face_text)
    try:
        vertex_count = sum(1 for line in lines if line.startswith("v "))
        vertices = np.array(vertex_text.split(), dtype=np.float64)
        faces = np.array(face_text.split(), dtype=np.int64)
    except ValueError:
        return None
    if vertices.size != 3 * vertex_count or faces.size != 3 * len(face_lines):
        return None
    if faces.size and faces.min() < 1:
        return None
    return vertices.reshape(-1, 3), faces.reshape(-1, 3) - 1


def _checked_obj(
    source: Path, vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    if len(vertices) < 4:
        raise RigError(f"malformed OBJ {source.name}: {len(vertices)} vertices, at least 4 needed")
    if len(faces) == 0:
        raise RigError(f"malformed OBJ {source.name}: no faces (f lines)")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise RigError(
            f"malformed OBJ {source.name}: faces index vertices {faces.min() + 1}.."
            f"{faces.max() + 1} but the file has {len(vertices)} vertices"
        )
    if not np.all(np.isfinite(vertices)):
        bad = int(np.count_nonzero(~np.all(np.isfinite(vertices), axis=1)))
        raise RigError(f"{source.name}: {bad} vertices have NaN or infinite coordinates")
    return vertices, faces


# --------------------------------------------------------------------------------------------
# npz


def _load_npz(path: Path, units: str | None) -> FaceRig:
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
    except Exception as error:  # zipfile / numpy raise several types on corrupt files
        raise RigError(f"{path.name} is not a readable npz file: {error}") from error
    missing = [key for key in NPZ_REQUIRED_KEYS if key not in arrays]
    if missing:
        raise RigError(
            f"rig npz {path.name} lacks {', '.join(missing)}; a facekit rig npz has "
            f"{', '.join(NPZ_REQUIRED_KEYS)} and optionally vertex_regions"
        )
    neutral = np.asarray(arrays["neutral"], dtype=np.float64)
    if neutral.ndim != 2 or neutral.shape[1] != 3:
        raise RigError(f"rig npz {path.name}: neutral must be (U, 3), got {neutral.shape}")
    if not np.all(np.isfinite(neutral)):
        raise RigError(f"rig npz {path.name}: neutral has NaN or infinite coordinates")
    faces = np.asarray(arrays["faces"])
    if not np.issubdtype(faces.dtype, np.integer):
        raise RigError(f"rig npz {path.name}: faces must be integers, got {faces.dtype}")
    names = [str(n) for n in np.atleast_1d(arrays["blendshape_names"])]
    bad_names = [n for n in names if not is_blendshape_name(n)]
    if bad_names:
        raise RigError(
            f"rig npz {path.name}: unknown blendshape names {bad_names}; valid: "
            f"{', '.join(BLENDSHAPE_NAMES)}"
        )
    scale = 1.0
    notes = [str(n) for n in np.atleast_1d(arrays.get("notes", np.asarray([], dtype=str)))]
    if units is not None and units != "m":
        scale, unit_note = _resolve_units(neutral, units, path.name)
        notes.append(unit_note)
    regions = arrays.get("vertex_regions")
    name = str(arrays["name"]) if "name" in arrays else path.stem
    displacements = np.asarray(arrays["displacements"], dtype=np.float64)
    try:
        rig = FaceRig(
            neutral * scale,
            faces.astype(np.int64),
            tuple(names),
            displacements * scale,
            np.asarray(regions) if regions is not None else np.empty(0, dtype="<U6"),
            name,
            tuple(notes),
        )
    except RigError as error:
        raise RigError(f"rig npz {path.name}: {error}") from error
    _check_degenerate_faces(rig.neutral, rig.faces, path.name)
    return rig


# --------------------------------------------------------------------------------------------
# glTF / GLB


def _load_gltf(path: Path, units: str | None) -> FaceRig:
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
    unknown = [n for n in all_names if not is_blendshape_name(n)]
    if unknown:
        raise RigError(
            f"glTF {path.name}: morph targets {unknown} are not blendshape names; valid names "
            f"(ARKit camelCase, or Live Link EyeBlinkLeft / eyeBlink_L spellings): "
            f"{', '.join(BLENDSHAPE_NAMES)}"
        )
    by_canonical: dict[str, str] = {}
    for n in all_names:
        canonical = canonical_name(n)
        if canonical not in BLENDSHAPE_NAMES:
            notes.append(f"morph target {n} ignored: {canonical} is not driven by facekit")
            continue
        if canonical in by_canonical:
            raise RigError(
                f"glTF {path.name}: morph targets {by_canonical[canonical]!r} and {n!r} are both "
                f"blendshape {canonical}; keep one"
            )
        by_canonical[canonical] = n
    names = [n for n in BLENDSHAPE_NAMES if n in by_canonical]
    displacements = np.zeros((len(names), len(neutral), 3))
    start = 0
    for named, block in zip(targets, positions, strict=True):
        for b, canonical in enumerate(names):
            if by_canonical[canonical] in named:
                displacements[b, start : start + len(block)] = named[by_canonical[canonical]]
        start += len(block)
    scale, unit_note = _resolve_units(neutral, units, path.name)
    notes.insert(0, unit_note)
    neutral_m = neutral * scale
    _check_degenerate_faces(neutral_m, faces, path.name)
    return _make_rig(neutral_m, faces, names, displacements * scale, path.stem, notes)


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


# --------------------------------------------------------------------------------------------
# shared checks


def detect_units(neutral: NDArray[np.float64]) -> str:
    """The unit (``"m"``, ``"cm"``, ``"mm"``) in which a neutral face has a plausible size.

    Args:
        neutral: (U, 3) vertex positions in unknown units.

    Raises:
        RigError: no unit gives a face-sized bounding-box diagonal.
    """
    diagonal = _diagonal(neutral)
    low, high = FACE_DIAGONAL_RANGE_M
    plausible = [u for u, s in UNIT_SCALES.items() if low <= diagonal * s <= high]
    if not plausible:
        raise RigError(
            f"cannot tell the rig's units: its bounding-box diagonal is {diagonal:.6g} units, "
            f"and a face's is {low}-{high} m whether read as m, cm or mm; pass units explicitly "
            f"or rescale the mesh"
        )
    return min(
        plausible,
        key=lambda u: abs(math.log(diagonal * UNIT_SCALES[u] / TYPICAL_FACE_DIAGONAL_M)),
    )


def _resolve_units(
    neutral: NDArray[np.float64], units: str | None, source: str
) -> tuple[float, str]:
    diagonal = _diagonal(neutral)
    if units is None:
        unit = detect_units(neutral)
        scale = UNIT_SCALES[unit]
        low, high = FACE_DIAGONAL_RANGE_M
        others = [u for u, s in UNIT_SCALES.items() if u != unit and low <= diagonal * s <= high]
        ambiguity = f"; {' or '.join(others)} would also be plausible" if others else ""
        return scale, (
            f"units not given; assumed {unit} from the face's bounding-box diagonal of "
            f"{diagonal:.4g} units ({diagonal * scale:.3f} m){ambiguity}; pass units to override"
        )
    scale = UNIT_SCALES[units]
    low, high = FACE_DIAGONAL_RANGE_M
    if not low <= diagonal * scale <= high:
        hint = ""
        with contextlib.suppress(RigError):
            hint = f"; its size suggests {detect_units(neutral)}"
        raise RigError(
            f"{source}: with units {units!r} the face's bounding-box diagonal is "
            f"{diagonal * scale:.4g} m, outside the plausible {low}-{high} m{hint}"
        )
    return scale, f"units given as {units} (bounding-box diagonal {diagonal * scale:.3f} m)"


def _diagonal(vertices: NDArray[np.float64]) -> float:
    return float(np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0)))


def _check_degenerate_faces(
    neutral: NDArray[np.float64], faces: NDArray[np.int64], source: str
) -> int:
    """Raise if too many triangles of the neutral (metres) have zero area; return the count."""
    corners = neutral[faces]
    areas = 0.5 * np.linalg.norm(
        np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1
    )
    degenerate = int(np.count_nonzero(areas < DEGENERATE_FACE_AREA))
    allowed = int(MAX_DEGENERATE_FACE_FRACTION * len(faces))
    if degenerate > allowed:
        what = "all" if degenerate == len(faces) else f"{degenerate} of {len(faces)}"
        raise RigError(
            f"{source}: {what} triangles are degenerate (area < {DEGENERATE_FACE_AREA:g} m^2); "
            f"at most {allowed} ({MAX_DEGENERATE_FACE_FRACTION:.0%}) are tolerated"
        )
    return degenerate


def _make_rig(
    neutral: NDArray[np.float64],
    faces: NDArray[np.int64],
    names: Sequence[str],
    displacements: NDArray[np.float64],
    name: str,
    notes: list[str],
) -> FaceRig:
    missing = [n for n in BLENDSHAPE_NAMES if n not in names]
    if missing:
        notes.append(f"{len(missing)} blendshapes missing (treated as zero): {', '.join(missing)}")
    if not np.all(np.isfinite(displacements)):
        bad = sorted({names[int(b)] for b in np.nonzero(~np.isfinite(displacements))[0]})
        raise RigError(f"{name}: blendshapes {bad} have NaN or infinite coordinates")
    return FaceRig(neutral, faces, tuple(names), displacements, name=name, notes=tuple(notes))
