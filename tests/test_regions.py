"""Per-vertex facial regions from the blendshapes, on a synthetic rig and on the FLAME rig."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import VERTEX_REGIONS
from facekit.rig import FaceRig, label_vertex_regions, load_rig
from facekit.rig.regions import region_scores, vertex_adjacency


def strip_rig(displacements: dict[str, np.ndarray], length: int = 8) -> FaceRig:
    """A strip of ``length`` x 2 vertices, 2 cm apart, with the given x-displacements [m]."""
    x = np.repeat(np.arange(length) * 0.02, 2)
    y = np.tile([0.0, 0.02], length)
    neutral = np.stack([x, y, np.zeros_like(x)], axis=1)
    faces = []
    for i in range(length - 1):
        a = 2 * i
        faces += [[a, a + 2, a + 1], [a + 1, a + 2, a + 3]]
    names = tuple(displacements)
    moves = np.zeros((len(names), len(neutral), 3))
    for b, name in enumerate(names):
        moves[b, :, 0] = np.repeat(displacements[name], 2)
    return FaceRig(neutral, np.asarray(faces), names, moves)


def test_region_goes_to_the_shapes_a_vertex_is_most_characteristic_of() -> None:
    # jawOpen moves every vertex a lot (peak 40 mm at column 0); mouthRollLower moves columns
    # 3-5 only by 8 mm but those are where it peaks, so they are mouth although jawOpen moves
    # them more in absolute terms.
    jaw = np.array([40, 38, 36, 34, 32, 30, 28, 26]) * 1e-3
    mouth = np.array([0, 0, 2, 8, 8, 8, 2, 0]) * 1e-3
    rig = strip_rig({"jawOpen": jaw, "mouthRollLower": mouth})
    labels = label_vertex_regions(rig, smoothing_iterations=0)
    assert labels[::2].tolist() == ["jaw"] * 3 + ["mouth"] * 3 + ["jaw"] * 2
    scores = region_scores(rig)
    assert scores.shape == (16, 6)
    assert scores.max() == pytest.approx(40 / 38, rel=0.05)  # peak = 99th percentile


def test_a_vertex_many_shapes_of_a_region_use_belongs_to_it() -> None:
    # columns 4-7 are at the peak of jawOpen and of two mouth shapes: the mouth (two shapes at
    # their peak) outweighs the jaw (one), as on a lower lip
    jaw = np.array([20, 30, 40, 40, 40, 40, 40, 40]) * 1e-3
    roll = np.array([0, 0, 0, 0, 6, 6, 6, 6]) * 1e-3
    shrug = np.array([0, 0, 0, 0, 5, 5, 5, 5]) * 1e-3
    rig = strip_rig({"jawOpen": jaw, "mouthRollLower": roll, "mouthShrugLower": shrug})
    labels = label_vertex_regions(rig, smoothing_iterations=0)
    assert labels[::2].tolist() == ["jaw"] * 4 + ["mouth"] * 4
    np.testing.assert_allclose(region_scores(rig)[8, 4], np.sqrt(2.0))


def test_unmoved_vertices_are_static_and_stay_static() -> None:
    brow = np.array([5, 5, 4, 1, 0.4, 0.1, 0, 0]) * 1e-3
    rig = strip_rig({"browInnerUp": brow})
    labels = label_vertex_regions(rig)
    assert labels[::2].tolist() == ["brow"] * 4 + ["static"] * 4


def test_smoothing_removes_an_isolated_label() -> None:
    cheek = np.full(8, 5e-3)
    nose = np.array([0, 0, 0, 0, 6, 0, 0, 0]) * 1e-3
    rig = strip_rig({"cheekPuff": cheek, "noseSneerLeft": nose})
    raw = label_vertex_regions(rig, smoothing_iterations=0)
    assert raw[8] == "nose"
    assert set(label_vertex_regions(rig).tolist()) == {"cheek"}


def test_peripheral_vertices_follow_the_largest_mover() -> None:
    # column 7 is moved 1.2 mm by jawOpen (3% of its 40 mm peak) and 1 mm by mouthClose (10%
    # of its 10 mm peak); it is not characteristic of either, and the jaw carries it further
    jaw = np.array([40, 40, 30, 20, 10, 5, 3, 1.2]) * 1e-3
    mouth = np.array([10, 10, 10, 0, 0, 0, 0, 0.99]) * 1e-3
    rig = strip_rig({"jawOpen": jaw, "mouthClose": mouth})
    scores = region_scores(rig)
    assert scores[14].max() < 0.1
    assert label_vertex_regions(rig, smoothing_iterations=0)[14] == "jaw"


def test_vertex_adjacency_is_symmetric_edges() -> None:
    adjacency = vertex_adjacency(np.array([[0, 1, 2], [1, 3, 2]]), 4)
    assert (adjacency != adjacency.T).nnz == 0
    assert adjacency.sum() == 10  # 5 undirected edges
    assert adjacency[0, 3] == 0


def test_rig_without_shapes_is_all_static() -> None:
    rig = strip_rig({})
    assert set(label_vertex_regions(rig).tolist()) == {"static"}


@pytest.fixture(scope="module")
def flame(flame_rig_dir: Path) -> FaceRig:
    return load_rig(flame_rig_dir)


#: Points on the FLAME neutral [m] and the region anatomy says they belong to.
FLAME_PROBES = {
    "upper lip": ([0.0, -0.036, 0.061], "mouth"),
    "lower lip": ([0.0, -0.048, 0.061], "mouth"),
    "left mouth corner": ([0.032, -0.046, 0.045], "mouth"),
    "right mouth corner": ([-0.032, -0.045, 0.044], "mouth"),
    "chin": ([0.0, -0.079, 0.059], "jaw"),
    "left eyeball": ([0.032, 0.021, 0.038], "eye"),
    "left upper lid": ([0.035, 0.027, 0.038], "eye"),
    "right upper lid": ([-0.034, 0.027, 0.037], "eye"),
    "left outer brow": ([0.051, 0.044, 0.029], "brow"),
    "forehead": ([0.0, 0.056, 0.052], "brow"),
    "left nostril": ([0.013, -0.016, 0.059], "nose"),
    "left cheek": ([0.055, -0.027, 0.027], "cheek"),
    "right cheek": ([-0.055, -0.027, 0.026], "cheek"),
    "back of head": ([0.0, 0.057, -0.155], "static"),
    "nape": ([0.0, -0.1, -0.1], "static"),
    "left ear": ([0.092, 0.002, -0.068], "static"),
}


@pytest.mark.parametrize("probe", list(FLAME_PROBES))
def test_flame_regions_follow_anatomy(flame: FaceRig, probe: str) -> None:
    point, region = FLAME_PROBES[probe]
    distance = np.linalg.norm(flame.neutral - np.asarray(point), axis=1)
    vertex = int(np.argmin(distance))
    assert distance[vertex] < 0.02, "probe is not on the FLAME mesh"
    assert flame.vertex_regions[vertex] == region


def test_flame_every_region_present(flame: FaceRig) -> None:
    counts = {r: int(np.count_nonzero(flame.vertex_regions == r)) for r in VERTEX_REGIONS}
    assert all(count >= 50 for count in counts.values()), counts
    # FLAME's two eyeballs alone have 1092 vertices, all of them rotated by eyeLook*
    assert counts["eye"] > 1092
