"""How every view looks at a face: from its front, its up up, whatever the rig's frame.

A rig may be Y-up looking along +Z (facekit's own frame), Z-up looking along -Y (many DCC
exports), or anything else; the spec records the face's directions in the rig's coordinates
(:attr:`facekit.spec.model.RobotSpec.up`, ``forward``, detected at design time by
:mod:`facekit.rig.orientation`). Views (the video renderer's camera, the meshcat viewer's
camera, the design report's heat maps) turn the rig into the face's frame with
:func:`face_basis`: the camera sits at ``centre + forward * distance`` with ``up`` up, the
subject's left on the image's right. Poses, bounds and exports stay in the rig's frame.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..rig.orientation import FaceFrame
from ..spec.model import RobotSpec

FloatArray = NDArray[np.float64]


def face_basis(spec: RobotSpec) -> FloatArray | None:
    """(3, 3) columns left, up, forward of the spec's face in rig coordinates, or None when
    the rig is in facekit's own frame (+Y up, +Z forward: no turn, views unchanged bit for bit).

    ``points @ basis`` gives (U, 3) view coordinates: x the subject's left (the viewer's
    right), y up, z towards the viewer.
    """
    frame = FaceFrame(spec.up, spec.forward)
    return None if frame.is_default() else frame.basis()


def to_view(points: NDArray[np.floating], basis: FloatArray | None) -> FloatArray:
    """(U, 3) rig metres -> (U, 3) view coordinates (:func:`face_basis`); a copy-free
    pass-through for facekit's own frame."""
    array = np.asarray(points, dtype=np.float64)
    return array if basis is None else array @ basis


__all__ = ["face_basis", "to_view"]
