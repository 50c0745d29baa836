"""Mesh connectivity: edges, connected parts, geodesic distances, vertex normals."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.rig.mesh_graph import (
    connected_parts,
    edge_length_graph,
    geodesic_distances,
    mean_edge_lengths,
    mesh_edges,
    vertex_normals,
)


def grid(columns: int, rows: int, spacing: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """A flat grid in the z = 0 plane, counter-clockwise triangles seen from +Z."""
    xs, ys = np.meshgrid(np.arange(columns) * spacing, np.arange(rows) * spacing)
    vertices = np.column_stack([xs.ravel(), ys.ravel(), np.zeros(columns * rows)])
    faces = []
    for r in range(rows - 1):
        for c in range(columns - 1):
            i = r * columns + c
            faces += [[i, i + 1, i + columns], [i + 1, i + columns + 1, i + columns]]
    return vertices, np.array(faces, dtype=np.int64)


def test_edges_are_unique_and_sorted() -> None:
    faces = np.array([[0, 1, 2], [2, 1, 3], [3, 1, 0]])
    edges = mesh_edges(faces)
    assert edges.tolist() == [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]
    _, faces = grid(4, 3)
    edges = mesh_edges(faces)
    assert np.all(edges[:, 0] < edges[:, 1])
    assert len(np.unique(edges, axis=0)) == len(edges)
    # a 4 x 3 grid: 3*3 horizontal + 4*2 vertical + 3*2 diagonal edges
    assert len(edges) == 9 + 8 + 6


def test_connected_parts() -> None:
    faces = np.array([[0, 1, 2], [1, 2, 3], [4, 5, 6], [7, 8, 9], [9, 8, 4]])
    labels = connected_parts(11, faces)
    assert labels.shape == (11,) and labels.dtype == np.int64
    assert len(set(labels[[0, 1, 2, 3]])) == 1
    assert len(set(labels[[4, 5, 6, 7, 8, 9]])) == 1
    assert labels[0] != labels[4]
    assert labels[10] not in (labels[0], labels[4])  # a vertex in no face is its own part
    assert len(set(labels.tolist())) == 3


def test_edge_length_graph_is_symmetric_with_edge_lengths() -> None:
    vertices, faces = grid(3, 3, spacing=0.02)
    graph = edge_length_graph(vertices, faces)
    assert graph.shape == (9, 9)
    assert (graph != graph.T).nnz == 0
    assert graph[0, 1] == pytest.approx(0.02)
    assert graph[1, 3] == pytest.approx(0.02 * np.sqrt(2))
    assert graph[0, 4] == 0.0  # not an edge
    # a zero-length edge still connects
    vertices[1] = vertices[0]
    assert edge_length_graph(vertices, faces)[0, 1] > 0.0


def test_mean_edge_lengths_read_the_edge_length_graph() -> None:
    vertices, faces = grid(3, 3, spacing=0.02)
    # A tenth vertex in no triangle has no edges: 0.
    vertices = np.vstack([vertices, [1.0, 1.0, 1.0]])
    means = mean_edge_lengths(edge_length_graph(vertices, faces))
    assert means.shape == (10,) and means[9] == 0.0
    edges = mesh_edges(faces)
    lengths = np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1)
    for vertex in range(9):
        mine = lengths[(edges == vertex).any(axis=1)]
        assert means[vertex] == pytest.approx(mine.mean())
    assert means[0] == pytest.approx(0.02), "a corner: two grid edges, no diagonal"
    assert means[1] == pytest.approx((3 * 0.02 + 0.02 * np.sqrt(2)) / 4)


def folded_strip(length: int = 41, spacing: float = 0.005):  # type: ignore[no-untyped-def]
    """A 2-wide strip 20 cm long bent into a hairpin: its two ends lie 1 cm apart in space."""
    vertices, faces = grid(length, 2, spacing)
    s = vertices[:, 0]
    total = s.max()
    radius = 0.005
    straight = (total - np.pi * radius) / 2.0
    x = np.where(
        s < straight, s, straight + radius * np.sin(np.clip((s - straight) / radius, 0, np.pi))
    )
    z = np.where(
        s < straight, 0.0, radius * (1.0 - np.cos(np.clip((s - straight) / radius, 0, np.pi)))
    )
    beyond = s > straight + np.pi * radius
    x = np.where(beyond, straight - (s - straight - np.pi * radius), x)
    z = np.where(beyond, 2.0 * radius, z)
    return np.column_stack([x, vertices[:, 1], z]), faces, total


def test_geodesic_distances_follow_the_surface_not_the_air() -> None:
    vertices, faces, total = folded_strip()
    ends = (0, 40)
    straight_line = np.linalg.norm(vertices[ends[0]] - vertices[ends[1]])
    distances = geodesic_distances(edge_length_graph(vertices, faces), np.array([ends[0]]))
    assert distances.shape == (1, len(vertices))
    # along the bottom row the path is the chain of chords of the bend: a bit under the
    # strip's length, far over the gap between its ends
    chain = np.sum(np.linalg.norm(np.diff(vertices[:41], axis=0), axis=1))
    assert distances[0, ends[1]] == pytest.approx(chain)
    assert chain > 0.95 * total
    assert straight_line == pytest.approx(0.01)
    assert distances[0, ends[1]] > 15.0 * straight_line
    assert distances[0, 0] == 0.0
    # the geodesic never beats the straight line
    assert np.all(distances[0] >= np.linalg.norm(vertices - vertices[0], axis=1) - 1e-12)


def test_geodesic_distances_on_a_flat_grid_and_limit() -> None:
    vertices, faces = grid(5, 5, spacing=0.01)
    graph = edge_length_graph(vertices, faces)
    distances = geodesic_distances(graph, np.array([0, 24]))
    assert distances.shape == (2, 25)
    np.testing.assert_allclose(distances[0, :5], np.arange(5) * 0.01)  # along a row: straight
    np.testing.assert_allclose(distances[0], distances[1, ::-1], atol=1e-15)  # symmetric grid
    limited = geodesic_distances(graph, np.array([0]), limit=0.025)
    assert np.isinf(limited[0, 4]) and limited[0, 2] == pytest.approx(0.02)
    finite = np.isfinite(limited[0])
    np.testing.assert_allclose(limited[0, finite], distances[0, finite])
    single = geodesic_distances(graph, np.int64(3))
    assert single.shape == (1, 25)


def test_geodesics_do_not_cross_between_parts() -> None:
    vertices, faces = grid(3, 3)
    shifted = vertices + np.array([0.0, 0.0, 0.001])  # a second sheet 1 mm away
    both = np.concatenate([vertices, shifted])
    distances = geodesic_distances(
        edge_length_graph(both, np.concatenate([faces, faces + 9])), np.array([0])
    )
    assert np.all(np.isinf(distances[0, 9:]))
    assert np.all(np.isfinite(distances[0, :9]))


def test_normals_of_a_flat_grid() -> None:
    vertices, faces = grid(4, 4)
    normals = vertex_normals(vertices, faces)
    assert normals.shape == (16, 3)
    np.testing.assert_allclose(normals, np.tile([0.0, 0.0, 1.0], (16, 1)), atol=1e-15)
    np.testing.assert_allclose(vertex_normals(vertices, faces[:, ::-1]), -normals, atol=1e-15)
    # rotated and scaled, the normals rotate and stay unit
    rotation = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    turned = vertex_normals(3.0 * vertices @ rotation.T, faces)
    np.testing.assert_allclose(turned, np.tile(rotation @ [0.0, 0.0, 1.0], (16, 1)), atol=1e-12)


def test_normals_are_area_weighted_and_isolated_vertices_get_plus_z() -> None:
    # vertex 0 joins a large triangle facing +Z and a small one facing +X
    vertices = np.array(
        [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0.1, 0], [0, 0, 0.1], [5, 5, 5]], dtype=np.float64
    )
    faces = np.array([[0, 1, 2], [0, 3, 4]])
    normals = vertex_normals(vertices, faces)
    expected = np.array([0.01, 0.0, 1.0]) / np.linalg.norm([0.01, 0.0, 1.0])
    np.testing.assert_allclose(normals[0], expected, atol=1e-12)
    np.testing.assert_allclose(normals[5], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0)
