"""OBJ rigs: a folder of ``neutral.obj`` (or ``ABase.obj``, or ``Basis.obj`` as Blender names
a mesh's rest shape key) plus one OBJ per blendshape.

Each blendshape file is named by its ARKit or Live Link spelling (``eyeBlinkLeft.obj``,
``EyeBlinkLeft.obj``, ``eyeBlink_L.obj``) and holds absolute vertex positions in the same
topology as the neutral. ``tongueOut.obj`` is ignored (the robot has no tongue). Files are
read by :func:`read_obj`, which keeps the file's vertex order exactly (general mesh loaders
split a multi-material OBJ into parts, which reorders its vertices).
"""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..errors import OutputError, RigError
from .checks import assemble_rig, check_degenerate_faces, resolve_shape_names
from .face_rig import FaceRig
from .units import bounding_diagonal, resolve_units

#: File stems (lower case) accepted as the neutral face of an OBJ folder.
NEUTRAL_STEMS: tuple[str, ...] = ("neutral", "abase", "basis")

#: The "/texture/normal" part of an OBJ face corner.
_OBJ_INDEX_SUFFIX = re.compile(r"/\S*")

#: A blendshape OBJ smaller than this fraction of the neutral holds displacements, not the
#: absolute positions the format requires [-].
RELATIVE_DISPLACEMENT_FILE_SIZE = 0.3


def load_obj_folder(folder: Path, units: str | None) -> FaceRig:
    """The rig of an OBJ folder (metres, regions not yet labelled); see the module docstring.

    Raises:
        RigError: no neutral or several, unknown or duplicate names, topology mismatch,
            displacements instead of positions, implausible units, degenerate faces.
    """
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
            f"name it neutral.obj, ABase.obj or Basis.obj"
        )
    if len(neutral_paths) > 1:
        raise RigError(
            f"face rig folder {str(folder)!r} has several neutral faces "
            f"({', '.join(p.name for p in neutral_paths)}); keep one"
        )
    neutral_path = neutral_paths[0]
    notes: list[str] = []
    candidates = [p for p in objs if p != neutral_path]
    driven, ignored = resolve_shape_names(
        [p.stem for p in candidates], [p.name for p in candidates],
        f"face rig folder {str(folder)!r}", "file",
    )  # fmt: skip
    notes.extend(ignored)
    shape_paths = {name: candidates[i] for name, i in driven.items()}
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
        across, neutral_across = bounding_diagonal(vertices), bounding_diagonal(neutral)
        if across < RELATIVE_DISPLACEMENT_FILE_SIZE * neutral_across:
            raise RigError(
                f"{p.name} is {across:.3g} units across, the neutral "
                f"{neutral_across:.3g}: it looks like displacements from the neutral; "
                f"blendshape OBJs must hold absolute vertex positions (neutral + displacement)"
            )
        names.append(name)
        shapes.append(vertices)
    if not names:
        notes.append(f"{folder.name} has a neutral face but no blendshapes")
    scale, unit_note = resolve_units(neutral, units, neutral_path.name)
    notes.insert(0, unit_note)
    neutral_m = neutral * scale
    displacements = (
        (np.stack(shapes) - neutral) * scale if shapes else np.zeros((0, len(neutral), 3))
    )
    check_degenerate_faces(neutral_m, faces, neutral_path.name)
    return assemble_rig(neutral_m, faces, names, displacements, folder.name, notes)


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
