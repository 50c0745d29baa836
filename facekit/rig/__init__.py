"""Face rigs: loading (OBJ folder, glTF/GLB, npz), per-vertex regions, the default face."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .face_rig import FaceRig
from .loading import load_rig
from .npz import save_rig_npz
from .obj import save_rig_obj_folder
from .regions import label_vertex_regions

if TYPE_CHECKING:
    from .default_face import build_default_face, load_default_face

__all__ = [
    "FaceRig",
    "build_default_face",
    "label_vertex_regions",
    "load_default_face",
    "load_rig",
    "save_rig_npz",
    "save_rig_obj_folder",
]


def __getattr__(name: str) -> Any:
    # imported on first use so that ``python -m facekit.rig.default_face`` runs the module once
    if name in ("build_default_face", "load_default_face"):
        from . import default_face

        return getattr(default_face, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
