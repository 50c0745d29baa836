"""Face rigs: loading (OBJ folder, glTF/GLB, npz), per-vertex regions, the default face."""

from .face_rig import FaceRig
from .loading import load_rig, save_rig_npz, save_rig_obj_folder
from .regions import label_vertex_regions

__all__ = [
    "FaceRig",
    "label_vertex_regions",
    "load_rig",
    "save_rig_npz",
    "save_rig_obj_folder",
]
