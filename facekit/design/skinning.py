"""Linear-blend-skinning weights: which control points move each vertex, and by how much.

Weights are non-negative, at most ``K`` per vertex, summing to at most 1 (the rest of each
vertex stays on the skull), smooth along the surface, and respect the mesh's topology: a skin
handle may only influence skin within a geodesic radius of it, measured along the surface, so
the upper and lower lip never share a handle across the mouth opening. Eyeballs carry their
own vertices rigidly. Given the control-point poses of every blendshape the weights solve one
convex QP (cvxpy; the solver is a string argument).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ..errors import DesignError, require_choice
from ..rig.face_rig import FaceRig
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .control_points import ControlPoint
from .influences import Influences, slot_motion
from .mesh_graph import edge_length_graph, geodesic_distances, mesh_edges

FloatArray = NDArray[np.float64]

#: Solvers the weight QP accepts (cvxpy names).
WEIGHT_SOLVERS: tuple[str, ...] = ("CLARABEL", "OSQP", "SCS")

#: Influence radius of a skin handle, as a multiple of the geodesic distance to its nearest
#: fellow handle, clamped to a fraction of the face's size [-].
RADIUS_FACTOR = 2.0
RADIUS_RANGE = (0.05, 0.15)
#: Weights below this are dropped after each solve [-].
WEIGHT_EPSILON = 1e-4


def build_influences(
    rig: FaceRig,
    points: Sequence[ControlPoint],
    rigid_vertices: Mapping[str, NDArray[np.int64]],
    max_influences: int = 4,
) -> Influences:
    """Influence candidates of every vertex, with smooth initial weights.

    Args:
        rig: the face rig.
        points: the control points.
        rigid_vertices: joint name -> vertices it carries rigidly (weight 1, fixed).
        max_influences: K, influences per vertex (>= 1).
    """
    if max_influences < 1:
        raise DesignError(f"max_influences must be >= 1, got {max_influences}")
    num_vertices = rig.num_vertices
    size = float(np.linalg.norm(np.ptp(rig.neutral, axis=0)))
    graph = edge_length_graph(rig.neutral, rig.faces)
    handles = [j for j, p in enumerate(points) if p.kind == "skin"]
    # score[j, i]: how close vertex i is to control point j (1 at the point, 0 at its radius).
    score = np.zeros((len(points), num_vertices))
    if handles:
        anchors = np.array([points[j].vertex for j in handles])
        limit = RADIUS_RANGE[1] * size
        distance = geodesic_distances(graph, anchors, limit=limit * 1.01)
        for row, j in enumerate(handles):
            others = np.delete(distance[row, anchors], row)
            nearest = float(np.min(others)) if others.size and np.isfinite(others).any() else limit
            radius = float(np.clip(RADIUS_FACTOR * nearest, RADIUS_RANGE[0] * size, limit))
            score[j] = np.clip(1.0 - distance[row] / radius, 0.0, 1.0) ** 2
    rigid_mask = np.zeros(num_vertices, dtype=bool)
    for j, point in enumerate(points):
        if point.kind != "joint" or point.name in rigid_vertices:
            continue
        names = [n for n in rig.blendshape_names if n.startswith(point.group)]
        moved = np.zeros(num_vertices)
        for name in names:
            moved = np.maximum(moved, np.linalg.norm(rig.displacement(name), axis=1))
        score[j] = np.where(
            moved > MOVED_VERTEX_THRESHOLD, 0.5 + 0.5 * moved / max(moved.max(), 1e-12), 0.0
        )
    for vertices in rigid_vertices.values():
        rigid_mask[vertices] = True
    score[:, rigid_mask] = 0.0
    order = np.argsort(-score, axis=0)[:max_influences].T  # (U, K)
    top = np.take_along_axis(score.T, order, axis=1)
    free = top > 0.0
    index = np.where(free, order, 0)
    weight = np.where(free, top, 0.0)
    weight /= np.maximum(1.0, weight.sum(axis=1, keepdims=True))
    name_to_index = {p.name: j for j, p in enumerate(points)}
    for name, vertices in rigid_vertices.items():
        j = name_to_index[name]
        index[vertices] = 0
        index[vertices, 0] = j
        weight[vertices] = 0.0
        weight[vertices, 0] = 1.0
        free[vertices] = False
    return Influences(index.astype(np.int64), weight, free)


def solve_weights(
    neutral: FloatArray,
    faces: NDArray[np.int64],
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    poses: FloatArray,
    targets: FloatArray,
    vertex_weights: FloatArray,
    shape_weights: FloatArray,
    smoothness: float = 0.05,
    solver: str = "CLARABEL",
) -> Influences:
    """Best weights for fixed per-blendshape poses: one convex QP.

    Minimises ``sum_b s_b^2 sum_i v_i |sum_k w_ik e_ikb - d_ib|^2`` plus ``smoothness`` times
    the squared weight differences across mesh edges (scaled to the data term), subject to
    ``w >= 0`` and ``sum_k w_ik <= 1``; fixed slots keep their weights.

    Args:
        neutral: (U, 3) metres.
        faces: (F, 3).
        influences: candidate lists (their ``free`` mask says what may change).
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        poses: (B, J, 6) local poses per blendshape.
        targets: (B, U, 3) metres, target displacements.
        vertex_weights: (U,) importance per vertex (e.g. mouth vertices double).
        shape_weights: (B,) importance per blendshape.
        smoothness: weight of the smoothness term relative to the data term [-].
        solver: one of :data:`WEIGHT_SOLVERS`.
    """
    import cvxpy as cp

    require_choice("weight solver", solver, WEIGHT_SOLVERS)
    num_vertices, num_slots = influences.index.shape
    motion = np.stack(
        [slot_motion(neutral, influences, pivots, frames, poses[b]) for b in range(len(poses))],
        axis=2,
    )  # (U, K, B, 3)
    scale = np.sqrt(vertex_weights)[:, None, None] * shape_weights[None, :, None]  # (U, B, 1)
    motion *= scale[:, None]
    fixed_weight = np.where(influences.free, 0.0, influences.weight)
    residual_target = targets.transpose(1, 0, 2) * scale - np.einsum(
        "uk,ukbx->ubx", fixed_weight, motion
    )
    free = influences.free
    rows = np.nonzero(free.any(axis=1))[0]
    if rows.size == 0:
        return influences
    slot_matrix = motion[rows].reshape(len(rows), num_slots, -1)  # (n, K, 3B)
    gram = np.einsum("nkd,nld->nkl", slot_matrix, slot_matrix)
    linear = np.einsum("nkd,nd->nk", slot_matrix, residual_target[rows].reshape(len(rows), -1))
    mask = free[rows]
    gram = gram * mask[:, :, None] * mask[:, None, :]
    linear = linear * mask
    data_scale = float(np.median(np.trace(gram, axis1=1, axis2=2)[mask.any(axis=1)])) or 1.0
    ridge = 1e-6 * data_scale
    gram = gram + ridge * np.eye(num_slots)[None]
    cholesky = np.linalg.cholesky(gram)  # gram = L L^T
    rhs = np.linalg.solve(cholesky, linear[:, :, None])[:, :, 0]  # L^{-1} c
    # Variables: one per free slot.
    variable_index = -np.ones((num_vertices, num_slots), dtype=np.int64)
    free_positions = np.nonzero(free)
    variable_index[free_positions] = np.arange(len(free_positions[0]))
    num_variables = len(free_positions[0])
    # Data term rows: for each row vertex n and slot k, sum_l L[n, l, k] * w[n, l] (L^T w).
    data_rows, data_cols, data_vals = [], [], []
    for k in range(num_slots):
        for slot in range(num_slots):
            vars_ = variable_index[rows, slot]
            valid = vars_ >= 0
            data_rows.append(np.nonzero(valid)[0] * num_slots + k)
            data_cols.append(vars_[valid])
            data_vals.append(cholesky[valid, slot, k])
    data_matrix = sp.csr_matrix(
        (np.concatenate(data_vals), (np.concatenate(data_rows), np.concatenate(data_cols))),
        shape=(len(rows) * num_slots, num_variables),
    )
    # Smoothness: per edge and control point, the difference of the two vertices' weights.
    edges = mesh_edges(faces)
    dense_variable = {}
    for vertex, slot in zip(*free_positions, strict=True):
        dense_variable[(int(vertex), int(influences.index[vertex, slot]))] = int(
            variable_index[vertex, slot]
        )
    smooth_rows, smooth_cols, smooth_vals = [], [], []
    row = 0
    fixed_dense = {(int(v), int(influences.index[v, k])): float(influences.weight[v, k])
                   for v, k in zip(*np.nonzero(~free & (influences.weight > 0)), strict=True)}  # fmt: skip
    smooth_offsets = []
    by_vertex: dict[int, set[int]] = {}
    for vertex, point in dense_variable:
        by_vertex.setdefault(vertex, set()).add(point)
    for a, b in edges:
        points_here = by_vertex.get(int(a), set()) | by_vertex.get(int(b), set())
        for point in points_here:
            offset = 0.0
            for vertex, sign in ((int(a), 1.0), (int(b), -1.0)):
                key = (vertex, point)
                if key in dense_variable:
                    smooth_rows.append(row)
                    smooth_cols.append(dense_variable[key])
                    smooth_vals.append(sign)
                else:
                    offset += sign * fixed_dense.get(key, 0.0)
            smooth_offsets.append(-offset)
            row += 1
    smooth_matrix = sp.csr_matrix(
        (smooth_vals, (smooth_rows, smooth_cols)), shape=(row, num_variables)
    )
    sum_matrix = sp.csr_matrix(
        (np.ones(num_variables), (free_positions[0], np.arange(num_variables))),
        shape=(num_vertices, num_variables),
    )
    capacity = 1.0 - fixed_weight.sum(axis=1)
    has_free = free.any(axis=1)
    x = cp.Variable(num_variables)
    objective = cp.sum_squares(
        data_matrix @ x - rhs.ravel()
    ) + smoothness * data_scale * cp.sum_squares(smooth_matrix @ x - np.array(smooth_offsets))
    problem = cp.Problem(
        cp.Minimize(objective), [x >= 0, sum_matrix[has_free] @ x <= capacity[has_free]]
    )
    try:
        problem.solve(solver=solver)
    except cp.error.SolverError as error:
        raise DesignError(f"the weight QP failed in solver {solver}: {error}") from error
    if x.value is None or problem.status not in ("optimal", "optimal_inaccurate"):
        raise DesignError(f"the weight QP ended {problem.status!r} in solver {solver}")
    solution = np.clip(np.asarray(x.value), 0.0, None)
    solution[solution < WEIGHT_EPSILON] = 0.0
    weight = influences.weight.copy()
    weight[free_positions] = solution
    totals = weight.sum(axis=1, keepdims=True)
    weight = np.where(totals > 1.0, weight / np.maximum(totals, 1e-12), weight)
    return influences.with_weight(weight)
