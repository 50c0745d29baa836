"""The face rig: a neutral mesh and its ARKit blendshapes as displacements."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from ..arkit import ACCEPTED_SPELLINGS, BLENDSHAPE_NAMES, VERTEX_REGIONS, canonical_name, map_names
from ..errors import RigError
from ..tolerances import MOVED_VERTEX_THRESHOLD, SHAPE_REACH_LIMIT

#: :attr:`FaceRig.face_scale` measures the moving skin between these quantiles per axis, so a
#: few stray vertices that a shape barely moves do not set it [-].
FACE_SCALE_QUANTILES = (0.01, 0.99)


@dataclass(frozen=True)
class FaceRig:
    """A neutral face and its ARKit blendshapes, in metres.

    Attributes:
        neutral: (U, 3) metres, vertex positions of the neutral face.
        faces: (F, 3) int, triangle vertex indices.
        blendshape_names: (B,) ARKit camelCase names, in :data:`BLENDSHAPE_NAMES` order, of the
            shapes the rig has (a rig may lack some; see :attr:`missing_names`).
        displacements: (B, U, 3) metres, each blendshape at weight 1 minus the neutral.
        vertex_regions: (U,) region name per vertex, one of :data:`VERTEX_REGIONS`; empty
            until labelled (see :func:`facekit.rig.regions.label_vertex_regions`).
        name: a human-readable name of the rig (file or folder stem).
        notes: what the loader assumed (units, missing shapes), for the user to read.
    """

    neutral: NDArray[np.float64]
    faces: NDArray[np.int64]
    blendshape_names: tuple[str, ...]
    displacements: NDArray[np.float64]
    vertex_regions: NDArray[np.str_] = field(default_factory=lambda: np.empty(0, dtype="<U6"))
    name: str = "face"
    notes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        neutral = np.asarray(self.neutral, dtype=np.float64)
        faces = np.asarray(self.faces, dtype=np.int64)
        displacements = np.asarray(self.displacements, dtype=np.float64)
        given = tuple(self.blendshape_names)
        mapping = map_names(given)
        if mapping.unknown:
            raise RigError(
                f"{[given[i] for i in mapping.unknown]} are no blendshape names; valid "
                f"({ACCEPTED_SPELLINGS}): {', '.join(BLENDSHAPE_NAMES)}"
            )
        names = tuple(str(n) for n in mapping.canonical)
        if neutral.ndim != 2 or neutral.shape[1] != 3 or len(neutral) < 4:
            raise RigError(f"neutral must be (U, 3) with U >= 4, got shape {neutral.shape}")
        if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) == 0:
            raise RigError(f"faces must be (F, 3) with F >= 1, got shape {faces.shape}")
        if faces.min() < 0 or faces.max() >= len(neutral):
            raise RigError(
                f"faces index vertices outside 0..{len(neutral) - 1} "
                f"(found {faces.min()}..{faces.max()})"
            )
        if displacements.shape != (len(names), len(neutral), 3):
            raise RigError(
                f"displacements must be (B, U, 3) = ({len(names)}, {len(neutral)}, 3), "
                f"got {displacements.shape}"
            )
        if mapping.undriven:
            raise RigError(
                f"blendshapes {[names[i] for i in mapping.undriven]} are not driven by facekit; "
                f"valid: {', '.join(BLENDSHAPE_NAMES)}"
            )
        if mapping.repeated:
            first, later = mapping.repeated[0]
            raise RigError(
                f"duplicate blendshape names in {names}: {given[first]!r} and {given[later]!r} "
                f"are both {names[first]}"
            )
        if not np.all(np.isfinite(neutral)):
            raise RigError("neutral has NaN or infinite coordinates")
        if not np.all(np.isfinite(displacements)):
            bad = sorted({names[b] for b in np.nonzero(~np.isfinite(displacements))[0]})
            raise RigError(f"blendshapes {bad} have NaN or infinite coordinates")
        diagonal = float(np.linalg.norm(np.ptp(neutral, axis=0))) if len(neutral) else 0.0
        if displacements.size and diagonal > 0:
            reach = np.linalg.norm(displacements, axis=2)  # (B, U)
            b, u = np.unravel_index(int(np.argmax(reach)), reach.shape)
            if reach[b, u] > SHAPE_REACH_LIMIT * diagonal:
                raise RigError(
                    f"blendshape {names[b]} moves vertex {u} by {reach[b, u]:.4g} (rig units), "
                    f"{reach[b, u] / diagonal:.3g} x the neutral mesh's size ({diagonal:.4g}); "
                    f"a shape moves a vertex at most {SHAPE_REACH_LIMIT:g} x it: is the file "
                    "broken (a stray vertex) or in other units than the neutral?"
                )
        order = sorted(range(len(names)), key=lambda b: BLENDSHAPE_NAMES.index(names[b]))
        regions = np.asarray(self.vertex_regions)
        if regions.size and regions.shape != (len(neutral),):
            raise RigError(f"vertex_regions must be ({len(neutral)},), got {regions.shape}")
        if regions.size:
            unknown_regions = sorted(set(regions.tolist()) - set(VERTEX_REGIONS))
            if unknown_regions:
                raise RigError(
                    f"unknown vertex regions {unknown_regions}; valid: {', '.join(VERTEX_REGIONS)}"
                )
        object.__setattr__(self, "neutral", neutral)
        object.__setattr__(self, "faces", faces)
        object.__setattr__(self, "blendshape_names", tuple(names[b] for b in order))
        object.__setattr__(self, "displacements", displacements[order])
        object.__setattr__(self, "vertex_regions", regions.astype("<U6"))

    @property
    def num_vertices(self) -> int:
        """U, the number of vertices."""
        return len(self.neutral)

    @property
    def missing_names(self) -> tuple[str, ...]:
        """Driven ARKit blendshapes this rig does not have."""
        return tuple(n for n in BLENDSHAPE_NAMES if n not in self.blendshape_names)

    @cached_property
    def face_scale(self) -> float:
        """The size of the skin the rig's blendshapes move: its bounding box's diagonal [m].

        Measured between :data:`FACE_SCALE_QUANTILES` per axis, over the vertices any shape
        moves by more than :data:`~facekit.tolerances.MOVED_VERTEX_THRESHOLD`: the back of a
        head, a neck, a scalp or a body that no shape moves do not count, so a face cut out of
        a full head has about the same scale, and the quantiles make it independent of the
        mesh's resolution (243 mm on FLAME and on the default face, whose whole meshes span
        451 mm and 352 mm). Every length the design derives from the face's size is a
        fraction of this one (computed once per rig).

        Raises:
            RigError: no blendshape moves any vertex.
        """
        moved = np.any(np.linalg.norm(self.displacements, axis=2) > MOVED_VERTEX_THRESHOLD, axis=0)
        if not moved.any():
            raise RigError(
                f"no blendshape of rig {self.name!r} moves any vertex by more than "
                f"{MOVED_VERTEX_THRESHOLD * 1e3:g} mm: nothing to design for"
            )
        low, high = np.quantile(self.neutral[moved], FACE_SCALE_QUANTILES, axis=0)
        return float(np.linalg.norm(high - low))

    def displacement(self, name: str) -> NDArray[np.float64]:
        """(U, 3) metres, the displacement of one blendshape (any accepted spelling)."""
        canonical = canonical_name(name)
        if canonical not in self.blendshape_names:
            raise RigError(
                f"rig {self.name!r} has no blendshape {canonical!r}; it has: "
                f"{', '.join(self.blendshape_names)}"
            )
        return self.displacements[self.blendshape_names.index(canonical)]

    def full_displacements(self) -> NDArray[np.float64]:
        """(51, U, 3) metres, displacements in :data:`BLENDSHAPE_NAMES` order, zeros if missing."""
        full = np.zeros((len(BLENDSHAPE_NAMES), self.num_vertices, 3))
        for b, name in enumerate(self.blendshape_names):
            full[BLENDSHAPE_NAMES.index(name)] = self.displacements[b]
        return full

    def with_regions(self, vertex_regions: NDArray[np.str_]) -> FaceRig:
        """A copy with the given per-vertex region labels."""
        return FaceRig(
            self.neutral, self.faces, self.blendshape_names, self.displacements,
            np.asarray(vertex_regions), self.name, self.notes,
        )  # fmt: skip
