"""Linear-blend-skinning weights: which control points move each vertex, and by how much.

Weights are non-negative, at most ``K`` per vertex, summing to at most 1 (the rest of each
vertex stays on the skull), smooth along the surface, and respect the mesh's topology: a skin
handle may only influence skin within a geodesic radius of it, measured along the surface, so
the upper and lower lip never share a handle across the mouth opening. Eyeballs carry their
own vertices rigidly, and face skin only as far as it follows the gaze. Given the
control-point poses of every blendshape the weights solve one convex QP (Clarabel, or cvxpy;
the solver is a string argument).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ..errors import DesignError, require_choice
from ..kinematics import slot_motions
from ..rig.face_rig import FaceRig
from ..rig.mesh_graph import (
    edge_length_graph,
    geodesic_distances,
    mean_edge_lengths,
    mesh_edges,
)
from ..rig.rigid_fit import follow_fraction
from ..spec.control_points import ControlPoint
from ..tolerances import MOVED_VERTEX_THRESHOLD, NONZERO_FLOOR
from .influences import Influences

FloatArray = NDArray[np.float64]

#: Solvers the weight QP accepts: Clarabel called directly on the assembled QP (fastest
#: measured), or through cvxpy with its Clarabel or SCS back-end.
WEIGHT_SOLVERS: tuple[str, ...] = ("clarabel", "cvxpy-clarabel", "cvxpy-scs")

#: Influence radius of a skin handle, as a multiple of the geodesic distance to its nearest
#: fellow handle, clamped to a fraction of the face's scale
#: (:attr:`~facekit.rig.face_rig.FaceRig.face_scale`, the skin the shapes move, so a neck or
#: the back of a head does not widen it): 22.5-67.6 mm on FLAME and on the default face [-].
RADIUS_FACTOR = 2.5
RADIUS_RANGE = (0.0926, 0.278)
#: A vertex whose geodesic distance from a handle exceeds this multiple of the straight-line
#: distance (plus a slack, as a fraction of the face's scale: 1.35 mm on FLAME) is across an
#: opening from it [-].
#: Within :data:`DETOUR_NEAR_EDGES` edge lengths of the handle the slack also has one edge
#: length: a path along mesh edges overshoots a short surface distance by up to that much
#: (two edges round a fold where the surface crosses one), while the skin across an opening a
#: few millimetres wide is tens of millimetres away along the surface.
DETOUR_RATIO = 1.8
DETOUR_SLACK = 0.00556
DETOUR_NEAR_EDGES = 2.0
#: Weights below this are dropped after each solve [-].
WEIGHT_EPSILON = 1e-4


def build_influences(
    rig: FaceRig,
    points: Sequence[ControlPoint],
    rigid_vertices: Mapping[str, NDArray[np.int64]],
    max_influences: int = 4,
    attachments: NDArray[np.int64] | None = None,
) -> Influences:
    """Influence candidates of every vertex, with smooth initial weights.

    A separate mesh is never reached from the face skin along the surface: a static one gets
    no influence, one a joint carries rigidly only that joint, and a deforming one (eyelashes)
    the candidates of the face vertex it is attached to. A joint that carries such a part (an
    eyeball, teeth) may move face skin only as far as the skin follows the part in the shapes
    that move it (:func:`facekit.rig.rigid_fit.follow_fraction`, also the slot's upper bound
    in :func:`solve_weights`): eyelid skin by the share of the gaze it follows, and lid skin
    that moves in a blink but not with the gaze not at all.

    Args:
        rig: the face rig.
        points: the control points.
        rigid_vertices: joint name -> vertices it carries rigidly (weight 1, fixed).
        max_influences: K, influences per vertex (>= 1).
        attachments: (U,) face vertex whose candidates each vertex shares, -1 for its own
            (see :class:`facekit.design.placement.Placement`); default: none.
    """
    if max_influences < 1:
        raise DesignError(f"max_influences must be >= 1, got {max_influences}")
    num_vertices = rig.num_vertices
    size = rig.face_scale
    graph = edge_length_graph(rig.neutral, rig.faces)
    handles = [j for j, p in enumerate(points) if p.kind == "skin"]
    # score[j, i]: how close vertex i is to control point j (1 at the point, 0 at its radius).
    score = np.zeros((len(points), num_vertices))
    if handles:
        anchors = np.array([points[j].vertex for j in handles])
        limit = RADIUS_RANGE[1] * size
        distance = geodesic_distances(graph, anchors, limit=limit * 1.01)
        edge_length = mean_edge_lengths(graph)
        for row, j in enumerate(handles):
            others = np.delete(distance[row, anchors], row)
            nearest = float(np.min(others)) if others.size and np.isfinite(others).any() else limit
            radius = float(np.clip(RADIUS_FACTOR * nearest, RADIUS_RANGE[0] * size, limit))
            score[j] = np.clip(1.0 - distance[row] / radius, 0.0, 1.0) ** 2
            # Skin whose path along the surface is a long detour round its straight-line
            # distance lies across an opening (the other lip, the other lid): never shared.
            straight = np.linalg.norm(rig.neutral - rig.neutral[anchors[row]], axis=1)
            edge = edge_length[anchors[row]]
            slack = DETOUR_SLACK * size + np.where(straight < DETOUR_NEAR_EDGES * edge, edge, 0.0)
            score[j, distance[row] > DETOUR_RATIO * straight + slack] = 0.0
    rigid_mask = np.zeros(num_vertices, dtype=bool)
    upper = np.ones((len(points), num_vertices))
    for j, point in enumerate(points):
        if point.kind != "joint":
            continue
        carried = rigid_vertices.get(point.name, np.zeros(0, dtype=np.int64))
        if carried.size >= 3:
            # A joint that carries geometry (an eyeball, teeth) carries skin only as far as
            # that skin follows the geometry in the shapes that move it: lids by the share of
            # the gaze they follow, never lid skin that moves in a blink but not with the gaze.
            follow = follow_fraction(
                rig.neutral, rig.displacements, carried, MOVED_VERTEX_THRESHOLD
            )
            score[j] = follow
            upper[j] = follow
            continue
        # Otherwise a joint may drag the skin its own shapes move: the jaw the chin and cheeks.
        names = [n for n in rig.blendshape_names if n.startswith(point.group)]
        moved = np.zeros(num_vertices)
        for name in names:
            moved = np.maximum(moved, np.linalg.norm(rig.displacement(name), axis=1))
        score[j] = np.where(
            moved > MOVED_VERTEX_THRESHOLD, 0.5 + 0.5 * moved / max(moved.max(), NONZERO_FLOOR), 0.0
        )
    if attachments is not None:
        attached = np.nonzero(attachments >= 0)[0]
        score[:, attached] = score[:, attachments[attached]]
    for vertices in rigid_vertices.values():
        rigid_mask[vertices] = True
    score[:, rigid_mask] = 0.0
    order = np.argsort(-score, axis=0)[:max_influences].T  # (U, K)
    top = np.take_along_axis(score.T, order, axis=1)
    free = top > 0.0
    index = np.where(free, order, 0)
    weight = np.where(free, top, 0.0)
    weight /= np.maximum(1.0, weight.sum(axis=1, keepdims=True))
    slot_upper = np.where(free, np.take_along_axis(upper.T, order, axis=1), 1.0)
    name_to_index = {p.name: j for j, p in enumerate(points)}
    for name, vertices in rigid_vertices.items():
        j = name_to_index[name]
        index[vertices] = 0
        index[vertices, 0] = j
        weight[vertices] = 0.0
        weight[vertices, 0] = 1.0
        free[vertices] = False
        slot_upper[vertices] = 1.0
    return Influences(index.astype(np.int64), weight, free, slot_upper)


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
    solver: str = "clarabel",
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
        vertex_weights: (B, U) importance of each vertex in each blendshape.
        shape_weights: (B,) importance per blendshape.
        smoothness: weight of the smoothness term relative to the data term [-].
        solver: one of :data:`WEIGHT_SOLVERS`.
    """
    require_choice("weight solver", solver, WEIGHT_SOLVERS)
    num_vertices, num_slots = influences.index.shape
    motion = np.stack(
        [
            slot_motions(neutral, influences.index, pivots, frames, poses[b])
            for b in range(len(poses))
        ],
        axis=2,
    )  # (U, K, B, 3)
    scale = np.sqrt(vertex_weights).T[:, :, None] * shape_weights[None, :, None]  # (U, B, 1)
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
    # Variables: one per free slot.
    variable_index = -np.ones((num_vertices, num_slots), dtype=np.int64)
    free_positions = np.nonzero(free)
    variable_index[free_positions] = np.arange(len(free_positions[0]))
    num_variables = len(free_positions[0])
    # Data term x^T G x - 2 c^T x, block diagonal over vertices.
    row_vars = variable_index[rows]  # (n, K)
    pair = (row_vars[:, :, None] >= 0) & (row_vars[:, None, :] >= 0)
    first = np.broadcast_to(row_vars[:, :, None], pair.shape)[pair]
    second = np.broadcast_to(row_vars[:, None, :], pair.shape)[pair]
    data_quadratic = sp.csc_matrix(
        (gram[pair], (first, second)), shape=(num_variables, num_variables)
    )
    data_linear = np.zeros(num_variables)
    data_linear[row_vars[row_vars >= 0]] = linear[row_vars >= 0]
    # Smoothness: per mesh edge and control point, the difference of the two vertices' weights.
    num_points = int(influences.index.max()) + 1
    dense_variable = -np.ones((num_vertices, num_points), dtype=np.int64)
    dense_variable[free_positions[0], influences.index[free_positions]] = np.arange(num_variables)
    dense_fixed = np.zeros((num_vertices, num_points))
    fixed_positions = np.nonzero(~free & (influences.weight > 0))
    dense_fixed[fixed_positions[0], influences.index[fixed_positions]] = influences.weight[
        fixed_positions
    ]
    edges = mesh_edges(faces)
    var_a, var_b = dense_variable[edges[:, 0]], dense_variable[edges[:, 1]]  # (E, J)
    edge_rows = np.nonzero((var_a >= 0) | (var_b >= 0))
    var_a, var_b = var_a[edge_rows], var_b[edge_rows]
    fixed_a = np.where(var_a < 0, dense_fixed[edges[edge_rows[0], 0], edge_rows[1]], 0.0)
    fixed_b = np.where(var_b < 0, dense_fixed[edges[edge_rows[0], 1], edge_rows[1]], 0.0)
    smooth_row = np.arange(len(var_a))
    has_a, has_b = var_a >= 0, var_b >= 0
    smooth_matrix = sp.csr_matrix(
        (
            np.concatenate([np.ones(has_a.sum()), -np.ones(has_b.sum())]),
            (
                np.concatenate([smooth_row[has_a], smooth_row[has_b]]),
                np.concatenate([var_a[has_a], var_b[has_b]]),
            ),
        ),
        shape=(len(var_a), num_variables),
    )
    smooth_offset = fixed_b - fixed_a  # residual = D x - offset
    # Scaled by the data term's size, so the solver's absolute tolerances mean the same thing
    # for a face in metres as for one in millimetres.
    quadratic = (
        2.0 * (data_quadratic / data_scale + smoothness * (smooth_matrix.T @ smooth_matrix))
    ).tocsc()
    linear_term = -2.0 * (data_linear / data_scale + smoothness * (smooth_matrix.T @ smooth_offset))
    sum_matrix = sp.csr_matrix(
        (np.ones(num_variables), (free_positions[0], np.arange(num_variables))),
        shape=(num_vertices, num_variables),
    )
    capacity = 1.0 - fixed_weight.sum(axis=1)
    has_free = free.any(axis=1)
    most = np.ones(num_variables) if influences.upper is None else influences.upper[free_positions]
    solution = _solve_weight_qp(
        quadratic, linear_term, sum_matrix[has_free], capacity[has_free], most, solver
    )
    solution = np.clip(solution, 0.0, most)
    solution[solution < WEIGHT_EPSILON] = 0.0
    weight = influences.weight.copy()
    weight[free_positions] = solution
    totals = weight.sum(axis=1, keepdims=True)
    weight = np.where(totals > 1.0, weight / np.maximum(totals, NONZERO_FLOOR), weight)
    return influences.with_weight(weight)


def _solve_weight_qp(
    quadratic: sp.csc_matrix,
    linear: FloatArray,
    sums: sp.csr_matrix,
    capacity: FloatArray,
    most: FloatArray,
    solver: str,
) -> FloatArray:
    """argmin ``0.5 x^T P x + q^T x`` subject to ``0 <= x``, ``sums @ x <= capacity`` and
    ``x <= most`` (only the variables with ``most < 1`` get that row)."""
    num_variables = len(linear)
    capped = np.nonzero(most < 1.0)[0]
    caps = sp.csr_matrix(
        (np.ones(len(capped)), (np.arange(len(capped)), capped)), shape=(len(capped), num_variables)
    )
    rows = sp.vstack([sums, caps]).tocsr()
    limits = np.concatenate([capacity, most[capped]])
    if solver == "clarabel":
        import clarabel

        constraints = sp.vstack([-sp.eye(num_variables, format="csr"), rows]).tocsc()
        bounds = np.concatenate([np.zeros(num_variables), limits])
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        # Weights to 1e-7 are far finer than any servo can tell apart; fewer iterations.
        settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = 1e-7
        result = clarabel.DefaultSolver(
            sp.triu(quadratic).tocsc(), linear, constraints, bounds,
            [clarabel.NonnegativeConeT(num_variables), clarabel.NonnegativeConeT(len(limits))], settings,
        )  # fmt: skip
        solution = result.solve()
        status = str(solution.status)
        if "Solved" not in status:
            raise DesignError(f"the weight QP ended {status!r} in solver clarabel")
        return np.asarray(solution.x)
    import cvxpy as cp

    x = cp.Variable(num_variables)
    problem = cp.Problem(
        cp.Minimize(0.5 * cp.quad_form(x, cp.psd_wrap(quadratic)) + linear @ x),
        [x >= 0, rows @ x <= limits],
    )
    backend = {"cvxpy-clarabel": "CLARABEL", "cvxpy-scs": "SCS"}[solver]
    try:
        problem.solve(solver=backend)
    except cp.error.SolverError as error:
        raise DesignError(f"the weight QP failed in solver {solver}: {error}") from error
    if x.value is None or problem.status not in ("optimal", "optimal_inaccurate"):
        raise DesignError(f"the weight QP ended {problem.status!r} in solver {solver}")
    return np.asarray(x.value)
