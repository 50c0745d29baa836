"""A rig's length unit: given explicitly or detected from the neutral face's size.

Rigs are stored in metres. The units of an OBJ or glTF rig are given explicitly (``"m"``,
``"cm"``, ``"mm"``) or detected from the neutral face's bounding-box diagonal, which for a
face lies in :data:`facekit.tolerances.FACE_DIAGONAL_RANGE_M`; what was assumed is returned as
a note for :attr:`facekit.rig.FaceRig.notes`.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np
from numpy.typing import NDArray

from ..errors import RigError
from ..tolerances import FACE_DIAGONAL_RANGE_M

#: Metres per unit for the accepted unit names.
UNIT_SCALES: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001}

#: A typical face's bounding-box diagonal [m]; unit detection picks the scale closest to it.
TYPICAL_FACE_DIAGONAL_M = 0.25


def detect_units(neutral: NDArray[np.float64]) -> str:
    """The unit (``"m"``, ``"cm"``, ``"mm"``) in which a neutral face has a plausible size.

    Args:
        neutral: (U, 3) vertex positions in unknown units.

    Raises:
        RigError: no unit gives a face-sized bounding-box diagonal.
    """
    diagonal = bounding_diagonal(neutral)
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


def resolve_units(
    neutral: NDArray[np.float64], units: str | None, source: str
) -> tuple[float, str]:
    """Metres per unit of a neutral face, and a note saying what was given or assumed.

    Args:
        neutral: (U, 3) vertex positions in the file's units.
        units: ``"m"``, ``"cm"``, ``"mm"``, or None to detect them.
        source: the file named in errors.

    Raises:
        RigError: no unit gives a face-sized diagonal, or the given one does not.
    """
    diagonal = bounding_diagonal(neutral)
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


def bounding_diagonal(vertices: NDArray[np.float64]) -> float:
    """The length of the bounding box's diagonal of (U, 3) vertices, in their units."""
    return float(np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0)))
