"""Load a face rig from an OBJ folder, a glTF/GLB file with morph targets, or facekit's npz.

Formats (one module each):

* **OBJ folder** (:mod:`facekit.rig.obj`): ``neutral.obj`` or ``ABase.obj`` plus one OBJ per
  blendshape, in absolute positions.
* **glTF / GLB** (:mod:`facekit.rig.gltf`): meshes with named morph targets.
* **npz** (:mod:`facekit.rig.npz`): facekit's own format, in metres.

Rigs are stored in metres; the units of an OBJ or glTF rig are given or detected
(:mod:`facekit.rig.units`), and what was assumed is recorded in :attr:`FaceRig.notes`.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

from ..errors import InvalidChoiceError, RigError
from .face_rig import FaceRig
from .gltf import load_gltf
from .npz import load_npz
from .obj import load_obj_folder
from .regions import label_vertex_regions, load_region_overrides
from .units import UNIT_SCALES

#: File extensions :func:`load_rig` reads (besides an OBJ folder).
SUPPORTED_EXTENSIONS: tuple[str, ...] = (".npz", ".glb", ".gltf")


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
        rig = load_obj_folder(source, units)
    elif source.suffix.lower() == ".npz":
        rig = load_npz(source, units)
    elif source.suffix.lower() in (".glb", ".gltf"):
        rig = load_gltf(source, units)
    elif source.suffix.lower() == ".obj":
        raise RigError(
            f"face rig {str(source)!r} is one OBJ file; pass the folder that holds it, the "
            f"neutral (neutral.obj, ABase.obj or Basis.obj) and one OBJ per blendshape"
        )
    else:
        raise RigError(
            f"face rig {str(source)!r}: unsupported file type {source.suffix or '(none)'!r}; "
            f"supported: an OBJ folder (neutral.obj, ABase.obj or Basis.obj + one OBJ per blendshape), "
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
