"""Label each vertex of a face rig with the facial region whose blendshapes move it.

A blendshape belongs to the region its name starts with (:func:`facekit.arkit.region_of`). A
vertex belongs to the region whose shapes it is most *characteristic* of. Each blendshape's
displacement magnitudes are divided by that shape's own peak, so every shape scores 1 where it
acts most; a region's score at a vertex is the root-sum-square of its shapes' scores there, so
a vertex that many shapes of one region use (the lower lip: rolled, shrugged, pressed,
funnelled, pulled down...) belongs to it even where one shape of another region moves it as
much relative to its own peak (``jawOpen`` carries the lower lip 48 mm on a human rig, about
as far as the chin). Vertices that no shape moves by more than
:data:`facekit.tolerances.MOVED_VERTEX_THRESHOLD` are ``"static"``.

The labels can be overridden per vertex by a JSON or YAML file ``{region: [vertex indices]}``
(see :func:`load_region_overrides`).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from scipy import sparse

from ..arkit import REGIONS, VERTEX_REGIONS, region_of
from ..errors import RigError
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .face_rig import FaceRig

#: Rounds of neighbour majority vote that clean speckle from the region borders.
SMOOTHING_ITERATIONS = 2

#: Below this best :func:`region_scores` a vertex is "peripheral": no shape acts mainly
#: there, and it takes the region that moves it furthest in absolute terms [-].
WEAK_SCORE = 0.1

#: Fraction of a shape's largest displacements used as its peak: a high quantile rather than
#: the maximum, so one stray vertex cannot shrink the shape's scores everywhere else [-].
PEAK_QUANTILE = 0.99


def region_scores(
    rig: FaceRig, moved_threshold: float = MOVED_VERTEX_THRESHOLD
) -> NDArray[np.float64]:
    """(U, 6) how characteristic each vertex is of each region in :data:`REGIONS` order.

    The score of a vertex for a region is the root-sum-square, over that region's blendshapes,
    of the vertex's displacement divided by the shape's peak displacement (the
    :data:`PEAK_QUANTILE` quantile of the magnitudes over the vertices it moves by more than
    ``moved_threshold``).

    Args:
        rig: the face rig.
        moved_threshold: displacement below which a vertex counts as unmoved [m].
    """
    scores = np.zeros((rig.num_vertices, len(REGIONS)))
    for b, name in enumerate(rig.blendshape_names):
        magnitude = np.linalg.norm(rig.displacements[b], axis=1)
        moved = magnitude > moved_threshold
        if not moved.any():
            continue
        peak = float(np.quantile(magnitude[moved], PEAK_QUANTILE))
        column = REGIONS.index(region_of(name))
        normalised = np.where(moved, magnitude / peak, 0.0)
        scores[:, column] += normalised**2
    return np.sqrt(scores)


def region_magnitudes(
    rig: FaceRig, moved_threshold: float = MOVED_VERTEX_THRESHOLD
) -> NDArray[np.float64]:
    """(U, 6) metres, the largest displacement of each vertex by each region's blendshapes.

    Displacements of at most ``moved_threshold`` count as zero.
    """
    magnitudes = np.zeros((rig.num_vertices, len(REGIONS)))
    for b, name in enumerate(rig.blendshape_names):
        magnitude = np.linalg.norm(rig.displacements[b], axis=1)
        magnitude[magnitude <= moved_threshold] = 0.0
        column = REGIONS.index(region_of(name))
        np.maximum(magnitudes[:, column], magnitude, out=magnitudes[:, column])
    return magnitudes


def label_vertex_regions(
    rig: FaceRig,
    moved_threshold: float = MOVED_VERTEX_THRESHOLD,
    smoothing_iterations: int = SMOOTHING_ITERATIONS,
) -> NDArray[np.str_]:
    """(U,) region per vertex, one of :data:`facekit.arkit.VERTEX_REGIONS`.

    Each moved vertex takes the region of its best :func:`region_scores` (peripheral vertices,
    scoring below :data:`WEAK_SCORE` everywhere, that of its largest
    :func:`region_magnitudes`); then, to remove
    speckle along region borders, ``smoothing_iterations`` rounds of a majority vote over each
    moved vertex and its mesh neighbours (unmoved vertices stay ``"static"``).

    Args:
        rig: the face rig (its own ``vertex_regions`` are ignored).
        moved_threshold: a vertex no blendshape moves by more than this is ``"static"`` [m].
        smoothing_iterations: rounds of neighbour majority vote (0: none).
    """
    scores = region_scores(rig, moved_threshold)
    index = np.argmax(scores, axis=1)
    # On the periphery no shape is characteristic (scores of a few %), and the peak
    # normalisation would let a tiny mouth shape outvote the jaw that visibly carries the skin;
    # there the region that moves the vertex furthest decides.
    weak = scores.max(axis=1) < WEAK_SCORE
    if weak.any():
        index[weak] = np.argmax(region_magnitudes(rig, moved_threshold)[weak], axis=1)
    static = scores.max(axis=1) <= 0.0
    static_index = VERTEX_REGIONS.index("static")
    index[static] = static_index
    if smoothing_iterations > 0:
        adjacency = vertex_adjacency(rig.faces, rig.num_vertices)
        for _ in range(smoothing_iterations):
            one_hot = np.zeros((rig.num_vertices, len(VERTEX_REGIONS)))
            one_hot[np.arange(rig.num_vertices), index] = 1.0
            votes = adjacency @ one_hot + one_hot
            votes[:, static_index] = -1.0  # moved vertices never become static
            index = np.where(static, static_index, np.argmax(votes, axis=1))
    return np.asarray(VERTEX_REGIONS, dtype="<U6")[index]


def vertex_adjacency(faces: NDArray[np.int64], num_vertices: int) -> sparse.csr_matrix:
    """(U, U) symmetric 0/1 matrix of the mesh's edges."""
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    matrix = sparse.coo_matrix(
        (np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(num_vertices, num_vertices)
    )
    return ((matrix + matrix.T) > 0).astype(np.float64).tocsr()


def load_region_overrides(
    path: str | os.PathLike[str], num_vertices: int
) -> dict[str, NDArray[np.int64]]:
    """Read a region override file ``{region: [vertex indices]}`` (JSON or YAML).

    Args:
        path: the file (``.json``, ``.yaml`` or ``.yml``).
        num_vertices: U, the rig's vertex count, to check the indices against.

    Returns:
        Region name -> (K,) vertex indices.

    Raises:
        RigError: the file is missing or malformed, names an unknown region, lists an index
            outside 0..U-1, or gives one vertex two regions.
    """
    source = Path(path)
    if not source.is_file():
        raise RigError(f"region file {str(source)!r} does not exist")
    text = source.read_text(encoding="utf-8")
    try:
        if source.suffix.lower() == ".json":
            data = json.loads(text)
        elif source.suffix.lower() in (".yaml", ".yml"):
            import yaml

            data = yaml.safe_load(text)
        else:
            raise RigError(
                f"region file {source.name}: unsupported type {source.suffix!r}; use .json, "
                f".yaml or .yml"
            )
    except (json.JSONDecodeError, ValueError) as error:
        raise RigError(f"region file {source.name} is not valid: {error}") from error
    except Exception as error:  # yaml.YAMLError and its subclasses
        if isinstance(error, RigError):
            raise
        raise RigError(f"region file {source.name} is not valid YAML: {error}") from error
    if not isinstance(data, dict):
        raise RigError(
            f"region file {source.name} must map region names to vertex-index lists, "
            f"got {type(data).__name__}"
        )
    overrides: dict[str, NDArray[np.int64]] = {}
    owner = np.full(num_vertices, -1)
    for position, (region, indices) in enumerate(data.items()):
        if region not in VERTEX_REGIONS:
            raise RigError(
                f"region file {source.name}: unknown region {region!r}; valid: "
                f"{', '.join(VERTEX_REGIONS)}"
            )
        if not isinstance(indices, list) or not all(
            isinstance(i, int) and not isinstance(i, bool) for i in indices
        ):
            raise RigError(
                f"region file {source.name}: {region!r} must list integer vertex indices"
            )
        array = np.asarray(indices, dtype=np.int64)
        outside = array[(array < 0) | (array >= num_vertices)]
        if outside.size:
            raise RigError(
                f"region file {source.name}: {region!r} lists vertex indices "
                f"{outside[:5].tolist()} outside 0..{num_vertices - 1}"
            )
        clash = array[(owner[array] >= 0) & (owner[array] != position)]
        if clash.size:
            other = list(data)[int(owner[clash[0]])]
            raise RigError(
                f"region file {source.name}: vertex {int(clash[0])} is listed under both "
                f"{other!r} and {region!r}"
            )
        owner[array] = position
        overrides[str(region)] = array
    return overrides
