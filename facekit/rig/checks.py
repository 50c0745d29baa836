"""Checks every rig loader applies: degenerate triangles, finite shapes, missing shapes."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..arkit import ACCEPTED_SPELLINGS, BLENDSHAPE_NAMES, map_names
from ..errors import RigError
from ..tolerances import DEGENERATE_FACE_AREA
from .face_rig import FaceRig

#: Degenerate (zero-area) triangles tolerated in a neutral mesh, as a fraction of all
#: triangles; a handful is common in scanned and sculpted meshes and harmless to skinning.
MAX_DEGENERATE_FACE_FRACTION = 0.01


def resolve_shape_names(
    names: Sequence[str], labels: Sequence[str], where: str, what: str
) -> tuple[dict[str, int], list[str]]:
    """The driven blendshapes a rig file names, by the one name rule (:func:`~facekit.arkit.map_names`).

    Args:
        names: the shape names as the file spells them (file stems, morph target names).
        labels: what to call each in messages (the file name, the target name), same length.
        where: the file or folder, for messages.
        what: what each name is, for messages (``"file"``, ``"morph target"``).

    Returns:
        ({ARKit name: index into ``names``} of the driven shapes, notes on the names ignored
        because facekit does not drive them).

    Raises:
        RigError: a name that is no blendshape (the valid ones listed), or two that name the
            same blendshape.
    """
    mapping = map_names(names)
    if mapping.unknown:
        unknown = [labels[i] for i in mapping.unknown]
        raise RigError(
            f"{where}: {what} {', '.join(unknown)} "
            f"{'is not a blendshape name' if len(unknown) == 1 else 'are not blendshape names'}"
            f"; valid names ({ACCEPTED_SPELLINGS}): {', '.join(BLENDSHAPE_NAMES)}"
        )
    if mapping.repeated:
        first, later = mapping.repeated[0]
        raise RigError(
            f"{where}: {what} {labels[first]} and {labels[later]} are both blendshape "
            f"{mapping.canonical[first]}; keep one"
        )
    notes = [
        f"{what} {labels[i]} ignored: {mapping.canonical[i]} is not driven by facekit"
        for i in mapping.undriven
    ]
    return mapping.driven(), notes


def check_degenerate_faces(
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


def assemble_rig(
    neutral: NDArray[np.float64],
    faces: NDArray[np.int64],
    names: Sequence[str],
    displacements: NDArray[np.float64],
    name: str,
    notes: list[str],
) -> FaceRig:
    """The rig of loaded arrays (metres), noting the driven shapes it lacks.

    Args:
        neutral: (U, 3) metres.
        faces: (F, 3) vertex indices.
        names: (B,) canonical ARKit names.
        displacements: (B, U, 3) metres.
        name: the rig's name.
        notes: what the loader assumed so far; the missing shapes are appended.

    Raises:
        RigError: a displacement is NaN or infinite.
    """
    missing = [n for n in BLENDSHAPE_NAMES if n not in names]
    if missing:
        notes.append(f"{len(missing)} blendshapes missing (treated as zero): {', '.join(missing)}")
    if not np.all(np.isfinite(displacements)):
        bad = sorted({names[int(b)] for b in np.nonzero(~np.isfinite(displacements))[0]})
        raise RigError(f"{name}: blendshapes {bad} have NaN or infinite coordinates")
    return FaceRig(neutral, faces, tuple(names), displacements, name=name, notes=tuple(notes))
