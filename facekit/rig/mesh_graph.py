"""Mesh connectivity: edges, connected parts, geodesic (edge-path) distances, normals.

Geodesic distances follow the surface, so skin on either side of an opening (the lips across
the mouth, the lids across the eye) is far apart even where it is close in space.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.csgraph import connected_components, dijkstra

from ..tolerances import NONZERO_FLOOR


def mesh_edges(faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """Unique undirected edges (E, 2) of a triangle mesh, smaller index first."""
    pairs = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    pairs.sort(axis=1)
    return np.unique(pairs, axis=0)


def edge_length_graph(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> sp.csr_matrix:
    """Symmetric sparse (U, U) graph whose entries are edge lengths [m]."""
    edges = mesh_edges(faces)
    lengths = np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1)
    lengths = np.maximum(lengths, NONZERO_FLOOR)  # zero-length edges must still connect
    n = len(vertices)
    graph = sp.coo_matrix((lengths, (edges[:, 0], edges[:, 1])), shape=(n, n))
    return (graph + graph.T).tocsr()


def mean_edge_lengths(graph: sp.csr_matrix) -> NDArray[np.float64]:
    """(U,) the mean length of each vertex's mesh edges [m]; 0 for a vertex in no face.

    Args:
        graph: the mesh's :func:`edge_length_graph`, whose row i holds vertex i's edges.
    """
    graph = sp.csr_matrix(graph)
    total = np.asarray(graph.sum(axis=1)).ravel()
    count = np.diff(graph.indptr)
    return np.asarray(total / np.maximum(count, 1))


def connected_parts(num_vertices: int, faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """Connected-component label (U,) of every vertex."""
    edges = mesh_edges(faces)
    graph = sp.coo_matrix(
        (np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(num_vertices, num_vertices)
    )
    _, labels = connected_components(graph, directed=False)
    return np.asarray(labels, dtype=np.int64)


def geodesic_distances(
    graph: sp.csr_matrix, sources: NDArray[np.int64], limit: float = np.inf
) -> NDArray[np.float64]:
    """Edge-path distances (S, U) [m] from each source vertex; ``inf`` beyond ``limit``."""
    return np.atleast_2d(dijkstra(graph, directed=False, indices=np.asarray(sources), limit=limit))


def vertex_normals(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> NDArray[np.float64]:
    """Area-weighted unit vertex normals (U, 3); a vertex in no face gets +Z."""
    corners = vertices[faces]
    face_normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(normals, faces[:, k], face_normals)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.where(length > 0, normals / np.where(length > 0, length, 1.0), [0.0, 0.0, 1.0])
    return normals
