"""Which way a face rig is up and which way it looks, found from the face itself.

Rigs arrive Y-up facing +Z (glTF), Z-up facing -Y (Blender OBJ exports), with the origin at the
neck or the floor. The frame is read off the blendshapes, which name their side and region:

* **left**: from the centroid of the skin the ``...Right`` shapes move to that of the
  ``...Left`` shapes (the subject's left);
* **up**: from the skin the mouth and jaw shapes move to the skin the eye and brow shapes
  move, made perpendicular to left;
* **forward**: ``left x up`` (right-handed, facekit's convention: +X left, +Y up, +Z forward).
  The face's own relief checks it: the mid-line (nose, lips, chin) stands in front of the
  sides (cheeks, eye corners). Where it does not, the left and right shapes are swapped (or
  the mesh mirrored): :attr:`FaceFrame.swapped` says so.

Poses, bounds and exports stay in the rig's own frame; the frame is what views use to look at
the face from the front.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..arkit import region_of
from ..errors import RigError
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .face_rig import FaceRig

FloatArray = NDArray[np.float64]

#: Axis names accepted for ``--up`` / ``--forward``.
AXES: dict[str, tuple[float, float, float]] = {
    "+x": (1.0, 0.0, 0.0), "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0), "-y": (0.0, -1.0, 0.0),
    "+z": (0.0, 0.0, 1.0), "-z": (0.0, 0.0, -1.0),
}  # fmt: skip

#: A detected direction within this angle of a coordinate axis is taken to be that axis [deg].
SNAP_DEG = 30.0

#: The mid-line is the skin within this fraction of the moving skin's width of the mid-plane [-].
MIDLINE_FRACTION = 0.12


@dataclass(frozen=True)
class FaceFrame:
    """The directions of a face in its rig's coordinates.

    Attributes:
        up: (3,) unit vector, the face's up.
        forward: (3,) unit vector, the direction the face looks (out of it).
        source: ``"detected"``, ``"given"`` or ``"default"`` (too few shapes to tell).
        swapped: the shapes named left move the subject's right (detected frames only).
        note: what was assumed, for the user to read.
    """

    up: FloatArray
    forward: FloatArray
    source: str = "default"
    swapped: bool = False
    note: str = ""

    def __post_init__(self) -> None:
        up = np.asarray(self.up, dtype=np.float64)
        forward = np.asarray(self.forward, dtype=np.float64)
        if up.shape != (3,) or forward.shape != (3,) or not np.all(np.isfinite([*up, *forward])):
            raise RigError(f"a face frame needs two finite 3-vectors, got {up} and {forward}")
        if abs(float(up @ forward)) > 1e-6 * np.linalg.norm(up) * np.linalg.norm(forward):
            raise RigError(f"up {up.tolist()} and forward {forward.tolist()} must be perpendicular")
        object.__setattr__(self, "up", up / np.linalg.norm(up))
        object.__setattr__(self, "forward", forward / np.linalg.norm(forward))

    @property
    def left(self) -> FloatArray:
        """(3,) the subject's left: ``up x forward``."""
        return np.cross(self.up, self.forward)

    def basis(self) -> FloatArray:
        """(3, 3) columns left, up, forward: ``points @ basis`` gives facekit-frame coordinates."""
        return np.column_stack([self.left, self.up, self.forward])

    def is_default(self) -> bool:
        """True for facekit's own frame (+Y up, +Z forward)."""
        return bool(np.allclose(self.up, [0, 1, 0]) and np.allclose(self.forward, [0, 0, 1]))


#: facekit's own frame: +Y up, +Z forward.
DEFAULT_FRAME = FaceFrame(np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]))


def parse_axis(text: str) -> FloatArray:
    """``"+z"``, ``"-y"``, ... -> (3,) unit vector.

    Raises:
        RigError: not one of :data:`AXES`.
    """
    key = text.strip().lower()
    key = key if key[:1] in "+-" else f"+{key}"
    if key not in AXES:
        raise RigError(f"axis {text!r} is not one of {', '.join(AXES)}")
    return np.array(AXES[key])


def _snap(vector: FloatArray) -> FloatArray:
    """The coordinate axis nearest a direction, if within :data:`SNAP_DEG`; else the direction.

    Exports are axis-aligned; the eye-to-mouth direction of a face leans back by up to about
    25 degrees (the mouth stands in front of the eyes).
    """
    vector = vector / np.linalg.norm(vector)
    axis = np.zeros(3)
    k = int(np.argmax(np.abs(vector)))
    axis[k] = np.sign(vector[k])
    return axis if float(axis @ vector) > np.cos(np.radians(SNAP_DEG)) else vector


def _moved_centroid(rig: FaceRig, select: list[str]) -> FloatArray | None:
    if not select:
        return None
    weights = np.zeros(rig.num_vertices)
    for name in select:
        weights += np.linalg.norm(rig.displacement(name), axis=1)
    weights[weights <= MOVED_VERTEX_THRESHOLD] = 0.0
    total = float(weights.sum())
    return None if total <= 0 else weights @ rig.neutral / total


def detect_frame(
    rig: FaceRig, up: FloatArray | None = None, forward: FloatArray | None = None
) -> FaceFrame:
    """The face's up and forward: given, or detected from its shapes (see the module docstring).

    Args:
        rig: the rig.
        up: (3,) the up direction if the user gave it.
        forward: (3,) the forward direction if the user gave it.

    Raises:
        RigError: the given directions are not perpendicular.
    """
    names = rig.blendshape_names
    left_c = _moved_centroid(rig, [n for n in names if n.endswith("Left")])
    right_c = _moved_centroid(rig, [n for n in names if n.endswith("Right")])
    upper = _moved_centroid(rig, [n for n in names if region_of(n) in ("eye", "brow")])
    lower = _moved_centroid(rig, [n for n in names if region_of(n) in ("mouth", "jaw")])
    lateral = None if left_c is None or right_c is None else left_c - right_c
    if up is not None and forward is not None:
        frame = FaceFrame(np.asarray(up, float), np.asarray(forward, float), "given")
        return _with_note(frame, _swapped(rig, frame, lateral))
    if lateral is None or upper is None or lower is None or np.linalg.norm(lateral) == 0:
        if up is not None or forward is not None:
            raise RigError(
                "give both up and forward: the rig lacks the paired and regional shapes to "
                "detect the other"
            )
        return FaceFrame(
            DEFAULT_FRAME.up, DEFAULT_FRAME.forward, "default", False,
            "frame not detectable (too few left/right and eye/mouth shapes); assumed +Y up, "
            "+Z forward",
        )  # fmt: skip
    left = lateral / np.linalg.norm(lateral)
    if up is not None:
        up_vector = np.asarray(up, float)
    elif forward is not None:
        up_vector = np.cross(np.asarray(forward, float), left)
    else:
        rise = upper - lower
        up_vector = _snap(rise - (rise @ left) * left)
        left = _snap(left - (left @ up_vector) * up_vector / (up_vector @ up_vector))
    up_vector = up_vector / np.linalg.norm(up_vector)
    left = left - (left @ up_vector) * up_vector
    left /= np.linalg.norm(left)
    forward_vector = (
        np.asarray(forward, float) if forward is not None else np.cross(left, up_vector)
    )
    source = "given" if up is not None or forward is not None else "detected"
    frame = FaceFrame(up_vector, forward_vector, source)
    swapped = _swapped(rig, frame, lateral)
    if swapped and forward is None:
        # the relief is right about where the face looks; the names are wrong about the sides
        frame = FaceFrame(up_vector, -forward_vector, source)
    return _with_note(frame, swapped)


def _swapped(rig: FaceRig, frame: FaceFrame, lateral: FloatArray | None) -> bool:
    """Does the face's relief say the left/right shapes are the other way round?"""
    if lateral is None:
        return False
    moved = np.linalg.norm(rig.displacements, axis=2).max(axis=0) > MOVED_VERTEX_THRESHOLD
    if moved.sum() < 10:
        return False
    coords = rig.neutral[moved] @ frame.basis()
    across = coords[:, 0] - np.median(coords[:, 0])
    width = float(np.ptp(coords[:, 0]))
    mid = np.abs(across) < MIDLINE_FRACTION * width
    side = np.abs(across) > 2 * MIDLINE_FRACTION * width
    if mid.sum() < 3 or side.sum() < 3:
        return False
    # relief along the frame's forward: positive when the mid-line stands in front
    relief = float(np.median(coords[mid, 2]) - np.median(coords[side, 2]))
    return relief < 0


def _with_note(frame: FaceFrame, swapped: bool) -> FaceFrame:
    def name(vector: FloatArray) -> str:
        for key, axis in AXES.items():
            if np.allclose(vector, axis, atol=1e-6):
                return key.upper().replace("+", "+")
        return "(" + ", ".join(f"{v:.2f}" for v in vector) + ")"

    how = {"detected": "detected from the shapes", "given": "as given"}.get(frame.source, "")
    note = f"frame {how}: up {name(frame.up)}, forward {name(frame.forward)}"
    if swapped:
        note += (
            "; the face's relief says its left/right shapes are swapped (the ...Left shapes "
            "move the subject's right, or the mesh is mirrored): rename them or mirror the mesh"
        )
    return FaceFrame(frame.up, frame.forward, frame.source, swapped, note)
