"""facekit's own rig file: an npz in metres (written by :func:`save_rig_npz`).

Keys ``neutral``, ``faces``, ``blendshape_names``, ``displacements``, optional
``vertex_regions``, ``name`` and ``notes``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from ..atomic import atomic_write
from ..errors import OutputError, RigError
from ..npz import ArrayRule, read_npz
from .checks import check_degenerate_faces, resolve_shape_names
from .face_rig import FaceRig
from .units import resolve_units

#: Keys of facekit's rig npz that must be present.
NPZ_REQUIRED_KEYS: tuple[str, ...] = ("neutral", "faces", "blendshape_names", "displacements")

#: What each array of a rig npz must be (checked before anything is converted).
NPZ_RULES: dict[str, ArrayRule] = {
    "neutral": ArrayRule("f", 2),
    "faces": ArrayRule("iu", 2),
    "blendshape_names": ArrayRule("U", 1),
    "displacements": ArrayRule("f", 3),
    "vertex_regions": ArrayRule("U", 1, required=False),
    "name": ArrayRule("U", 0, required=False),
    "notes": ArrayRule("U", 1, required=False),
}


def load_npz(path: Path, units: str | None) -> FaceRig:
    """The rig of a facekit npz (metres unless ``units`` says otherwise).

    Raises:
        RigError: unreadable, missing keys, bad shapes or names, NaN/inf, degenerate faces.
    """
    arrays = read_npz(path, NPZ_RULES, RigError, what="rig npz")
    neutral = np.asarray(arrays["neutral"], dtype=np.float64)
    if neutral.ndim != 2 or neutral.shape[1] != 3:
        raise RigError(f"rig npz {path.name}: neutral must be (U, 3), got {neutral.shape}")
    if not np.all(np.isfinite(neutral)):
        raise RigError(f"rig npz {path.name}: neutral has NaN or infinite coordinates")
    faces = np.asarray(arrays["faces"])
    if not np.issubdtype(faces.dtype, np.integer):
        raise RigError(f"rig npz {path.name}: faces must be integers, got {faces.dtype}")
    names = [str(n) for n in np.atleast_1d(arrays["blendshape_names"])]
    driven, ignored = resolve_shape_names(
        names, [repr(n) for n in names], f"rig npz {path.name}", "blendshape name"
    )
    displacements = np.asarray(arrays["displacements"], dtype=np.float64)
    if displacements.shape[0] != len(names):
        raise RigError(
            f"rig npz {path.name}: displacements must be (B, U, 3) with B = {len(names)} "
            f"blendshape names, got {displacements.shape}"
        )
    keep = list(driven.values())  # the driven shapes, in the file's order
    scale = 1.0
    notes = [str(n) for n in np.atleast_1d(arrays.get("notes", np.asarray([], dtype=str)))]
    notes.extend(ignored)
    if units is not None and units != "m":
        scale, unit_note = resolve_units(neutral, units, path.name)
        notes.append(unit_note)
    regions = arrays.get("vertex_regions")
    name = str(arrays["name"]) if "name" in arrays else path.stem
    try:
        rig = FaceRig(
            neutral * scale,
            faces.astype(np.int64),
            tuple(names[i] for i in keep),
            displacements[keep] * scale,
            np.asarray(regions) if regions is not None else np.empty(0, dtype="<U6"),
            name,
            tuple(notes),
        )
    except RigError as error:
        raise RigError(f"rig npz {path.name}: {error}") from error
    check_degenerate_faces(rig.neutral, rig.faces, path.name)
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
        with atomic_write(target, "wb") as stream:
            np.savez(stream, **arrays)
    except OSError as error:
        raise OutputError(f"cannot write rig to {str(target)!r}: {error}") from error
    return target
