"""Fitting control-point poses (or actuator commands) to each blendshape, inside their bounds.

For one blendshape, the parameters ``x`` map linearly to control-point poses ``q = M x``
(``M`` the identity for free poses, the actuation matrix for actuator commands) and the skin
follows exact LBS forward kinematics. The fit minimises the vertex-weighted squared distance to
the target displacement by bounded Gauss-Newton: each step linearises the exact FK, solves the
box-constrained least-squares subproblem and backtracks if the exact cost went up.

:func:`build_shape_fitter` precomputes what depends only on the skinning (the vertices that
move at all, the sparsity pattern of the pose Jacobian); its
:meth:`ShapeFitter.fit` then fits one blendshape.

The weighted sums over the vertices reduce exactly to moments: LBS moves vertex ``i`` by
``A phi_i``, linear in the control points' affine maps ``A`` (3, 4J)
(:func:`facekit.kinematics.pose_affines`) with ``phi_i = w_i (x) [x_i; 1]``, so the cost, its
gradient and its Gauss-Newton Hessian need only ``S = sum c_i phi_i phi_i^T``,
``C = sum c_i phi_i y_i^T`` and ``e = sum c_i |y_i|^2``. The fits work on these (O(J^2) a
step, whatever the resolution) and return the reached displacements and costs of every vertex,
as the row form does. Both forms are exact and agree to round-off (~1e-13 relative on FLAME's
and the default face's overall error, ~1e-11 on a 9,615-vertex rig's whole design), and the
moments are faster at every resolution measured (``facekit design`` end to end: FLAME 52.6 ->
34.9 s, the default face 41.8 -> 28.6 s), so :func:`build_shape_fitter` uses them; the row form
(``moments=False``) stays as the reference the moment form is tested against.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple, TypeVar

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ..boxqp import solve_box_qp
from ..errors import DesignError
from ..kinematics import (
    pose_affine_jacobians,
    pose_affines,
    sparse_skin_displacements,
    sparse_skin_jacobian,
)
from ..tolerances import GAIN_RIDGE, NONZERO_FLOOR
from .influences import Influences
from .reach import (
    ReachLimits,
    command_limits,
    entry_reach,
    fit_mapping_into_bounds,
    solve_within_reach,
)

FloatArray = NDArray[np.float64]

#: Relative Levenberg damping added to the Gauss-Newton Hessian's diagonal [-] (the box QPs'
#: ``ridge``, see :func:`facekit.boxqp.solve_box_qp`).
DAMPING = 1e-6


class Moments(NamedTuple):
    """One blendshape's weighted vertex moments: its cost is a quadratic in the affine maps.

    With ``phi_i`` (4J,) vertex ``i``'s features and ``c_i`` its weight: ``second`` (4J, 4J)
    ``sum c_i phi_i phi_i^T``, ``cross`` (4J, 3) ``sum c_i phi_i y_i^T`` [m], ``energy``
    ``sum c_i |y_i|^2`` [m^2]. They depend on the skinning, the shape's vertex weights and its
    target, not on the poses: one fit's moments serve every later use of the same fitter and
    target (:meth:`ShapeFitter.linearise`).
    """

    second: FloatArray
    cross: FloatArray
    energy: float


class ShapeFit(NamedTuple):
    """Result of fitting one blendshape.

    Attributes:
        parameters: (n,) the fitted parameters.
        reached: (U, 3) metres, the displacement they reach on the full mesh.
        cost: weighted sum of squared errors over all vertices [m^2].
        moments: the moments the fit worked on (a moment fitter), or None (the row form).
    """

    parameters: FloatArray
    reached: FloatArray
    cost: float
    moments: Moments | None = None


def _flat_affines(pivots: FloatArray, frames: FloatArray, poses: FloatArray) -> FloatArray:
    """(3, 4J) every control point's affine map side by side: displacement ``= A phi_i``."""
    return pose_affines(pivots, frames, poses).transpose(1, 0, 2).reshape(3, -1)


State = TypeVar("State")


def _bounded_gauss_newton(
    x: FloatArray,
    evaluate: Callable[[FloatArray], tuple[State, float]],
    normal_equations: Callable[[State], tuple[FloatArray, FloatArray]],
    lower: FloatArray,
    upper: FloatArray,
    iterations: int,
) -> tuple[FloatArray, State, float]:
    """Bounded Gauss-Newton from ``x`` (inside the bounds), the loop of :meth:`ShapeFitter.fit`.

    Each step solves the box QP of the Gauss-Newton model, halves it (at most 6 times) until
    the exact cost does not go up, and stops when no halving helps, after ``iterations``
    steps, or once a step gains less than 1e-6 of the cost.

    Args:
        x: (n,) start.
        evaluate: parameters -> (what ``normal_equations`` needs there, exact cost).
        normal_equations: that state -> Hessian (n, n) and gradient (n,) in parameter space.
        lower, upper: (n,) bounds.
        iterations: at most this many steps.

    Returns:
        The last accepted parameters, their state and cost.
    """
    state, cost = evaluate(x)
    for _ in range(iterations):
        hessian, gradient = normal_equations(state)
        step = solve_box_qp(hessian, gradient, lower - x, upper - x, ridge=DAMPING).x
        for _ in range(6):
            candidate = np.clip(x + step, lower, upper)
            new_state, new_cost = evaluate(candidate)
            if new_cost <= cost:
                break
            step *= 0.5
        else:
            break
        improvement = cost - new_cost
        x, state, cost = candidate, new_state, new_cost
        if improvement <= 1e-6 * max(cost, 1e-30):
            break
    return x, state, cost


@dataclass(frozen=True)
class ShapeFitter:
    """Fits blendshapes for one fixed skinning. Build with :func:`build_shape_fitter`."""

    neutral: FloatArray  # (n, 3) active vertices only
    influences: Influences  # active rows only
    pivots: FloatArray
    frames: FloatArray
    vertex_weights: FloatArray  # (B, n) per blendshape, active vertices
    active: NDArray[np.int64]  # (n,) indices into the full mesh
    static: NDArray[np.int64]  # vertices no control point moves
    static_weights: FloatArray  # (B, U - n) their vertex weights
    num_vertices: int
    jacobian_order: NDArray[np.int64]  # entries of the (n, 3, K, 6) Jacobian in CSR order
    jacobian_indices: NDArray[np.int32]  # their CSR column indices
    jacobian_indptr: NDArray[np.int32]  # CSR row pointers of the (3n, 6J) pose Jacobian
    #: (n, 4J) ``w_ik [x_i; 1]`` in the columns of each vertex's control points (0 elsewhere),
    #: when the fits work on the vertices' moments (:func:`build_shape_fitter`); None: on every
    #: vertex row. Built with ``np.add.at`` rather than ``Influences.dense``: two slots naming
    #: one control point then add ``w1 x + w2 x``, as the rows' skinning does (bit-identical).
    features: FloatArray | None = None

    def moments(self, shape: int, target: FloatArray) -> Moments:
        """The weighted moments of blendshape ``shape``'s vertices.

        Args:
            shape: index of the blendshape (selects its vertex weights).
            target: (U, 3) metres, its displacement on the full mesh.

        Raises:
            DesignError: the fitter works on every vertex row (``moments=False``).
        """
        if self.features is None:
            raise DesignError("moments exist only for a fitter built with moments=True")
        return self._moments(shape, target[self.active])

    def _moments(self, shape: int, active_target: FloatArray) -> Moments:
        """:meth:`moments` of the active vertices' target (n, 3) metres."""
        assert self.features is not None, "moments exist only for a moment fitter"
        # Dense: each row has at most 4K of its 4J entries set, but one BLAS product over the
        # vertices is ~3x faster than the sparse one (9,615 vertices, J = 21, K = 6).
        weighted = self.features * self.vertex_weights[shape][:, None]
        second = self.features.T @ weighted
        return Moments(
            0.5 * (second + second.T),
            self.features.T @ (self.vertex_weights[shape][:, None] * active_target),
            float(self.vertex_weights[shape] @ np.sum(active_target**2, axis=1)),
        )

    def _moment_cost(self, moments: Moments, poses: FloatArray) -> float:
        """Weighted squared error at poses (J, 6), from the moments alone."""
        affine = _flat_affines(self.pivots, self.frames, poses)
        return float(
            np.sum((affine @ moments.second) * affine)
            - 2.0 * np.sum(affine * moments.cross.T)
            + moments.energy
        )

    def _moment_normal_equations(
        self, moments: Moments, poses: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """Pose-space Gauss-Newton Hessian (6J, 6J) and gradient (6J,) from the moments.

        Equal to :meth:`_normal_equations` of the identity mapping: with the residual
        ``r_i = A phi_i - y_i`` and ``dr_i / dq_ja = dA_ja phi_i``, the sums over the vertices
        are ``tr(dA_ja S dA_lb^T)`` and ``tr(dA_ja (S A^T - C))``.
        """
        num_points = len(self.pivots)
        affine = _flat_affines(self.pivots, self.frames, poses)
        derivative = pose_affine_jacobians(self.pivots, self.frames, poses)  # (J, 6, 3, 4)
        second = moments.second.reshape(num_points, 4, num_points, 4)
        residual = (moments.second @ affine.T - moments.cross).reshape(num_points, 4, 3)
        gradient = np.einsum("jamn,jnm->ja", derivative, residual).ravel()
        half = np.einsum("jamn,jnlp->jamlp", derivative, second)
        hessian = np.einsum("jamlp,lbmp->jalb", half, derivative)
        return hessian.reshape(6 * num_points, 6 * num_points), gradient

    def _skin(self, poses: FloatArray) -> FloatArray:
        """(n, 3) metres: exact LBS displacement of the active vertices at poses (J, 6)."""
        i = self.influences
        return sparse_skin_displacements(
            self.neutral, i.index, i.weight, self.pivots, self.frames, poses
        )

    def _skin_jacobian(self, poses: FloatArray) -> FloatArray:
        """(n, 3, K, 6): its Jacobian with respect to each influence's pose."""
        i = self.influences
        return sparse_skin_jacobian(
            self.neutral, i.index, i.weight, self.pivots, self.frames, poses
        )

    def _normal_equations(
        self,
        jacobian: FloatArray,
        residual: FloatArray,
        mapping: FloatArray,
        identity: bool,
        shape: int,
    ) -> tuple[FloatArray, FloatArray]:
        """Gauss-Newton Hessian and gradient in parameter space."""
        num_points = len(self.pivots)
        n = len(jacobian)
        # The pose Jacobian is sparse (each vertex row touches its K control points) with a
        # pattern fixed by the skinning: fill it, then multiply.
        pose_jacobian = sp.csr_matrix(
            (jacobian.ravel()[self.jacobian_order], self.jacobian_indices, self.jacobian_indptr),
            shape=(3 * n, 6 * num_points),
        )
        row_weights = np.repeat(self.vertex_weights[shape], 3)
        if identity:
            weighted = sp.diags(row_weights) @ pose_jacobian
            hessian = np.asarray((weighted.T @ pose_jacobian).toarray())
            return hessian, np.asarray(weighted.T @ residual.ravel())
        parameter_jacobian = np.asarray(pose_jacobian @ mapping)  # (3n, P)
        weighted_jacobian = parameter_jacobian * row_weights[:, None]
        hessian = weighted_jacobian.T @ parameter_jacobian
        return hessian, weighted_jacobian.T @ residual.ravel()

    def linearise(
        self,
        shape: int,
        target: FloatArray,
        poses: FloatArray,
        moments: Moments | None = None,
        reached: FloatArray | None = None,
    ) -> tuple[FloatArray, FloatArray, float]:
        """Pose-space Gauss-Newton Hessian (6J, 6J), gradient (6J,) and cost at poses (J, 6).

        With a fit's ``moments`` and ``reached`` a moment fitter's linearisation builds no
        Jacobian and no moments: its Hessian and gradient cost O(J^2); only the cost is a sum
        over the moved vertices (O(U), from the residual, which keeps it bit-identical).

        Args:
            shape: index of the blendshape.
            target: (U, 3) metres.
            poses: (J, 6) local poses to linearise at.
            moments: this fitter's :meth:`moments` of ``shape`` and ``target`` (e.g. the
                :attr:`ShapeFit.moments` of its fit), which do not depend on the poses; None:
                computed here. Only for a moment fitter.
            reached: (U, 3) metres, this fitter's displacement at exactly ``poses`` (e.g. the
                :attr:`ShapeFit.reached` of the fit that ended there); None: computed here.

        Raises:
            DesignError: ``moments`` given to a fitter that works on every vertex row, or
                ``reached`` not (U, 3).
        """
        active_target = target[self.active]
        if reached is None:
            reached = self._skin(poses)
        elif reached.shape != (self.num_vertices, 3):
            raise DesignError(
                f"reached must be ({self.num_vertices}, 3), the full mesh, got {reached.shape}"
            )
        else:
            reached = reached[self.active]
        residual = reached - active_target
        if moments is not None and self.features is None:
            raise DesignError("moments were given to a fitter built with moments=False")
        if self.features is not None:
            if moments is None:
                moments = self._moments(shape, active_target)
            hessian, gradient = self._moment_normal_equations(moments, poses)
            cost = float(self.vertex_weights[shape] @ np.sum(residual**2, axis=1))
            return hessian, gradient, cost
        jacobian = self._skin_jacobian(poses)
        hessian, gradient = self._normal_equations(
            jacobian, residual, np.zeros((0, 0)), True, shape
        )
        return hessian, gradient, float(self.vertex_weights[shape] @ np.sum(residual**2, axis=1))

    def cost(self, shape: int, target: FloatArray, poses: FloatArray) -> float:
        """Weighted squared error of blendshape ``shape`` at poses (J, 6)."""
        reached = self._skin(poses)
        return float(
            self.vertex_weights[shape] @ np.sum((reached - target[self.active]) ** 2, axis=1)
        )

    def reach(self, poses: FloatArray) -> FloatArray:
        """(U, 3) metres on the full mesh for local poses (J, 6)."""
        out = np.zeros((self.num_vertices, 3))
        out[self.active] = self._skin(poses)
        return out

    def fit(
        self,
        shape: int,
        target: FloatArray,
        mapping: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        initial: FloatArray,
        iterations: int = 4,
    ) -> ShapeFit:
        """Fit one blendshape by bounded Gauss-Newton on exact FK.

        Args:
            shape: index of the blendshape (selects its vertex weights).
            target: (U, 3) metres, the displacement to reach.
            mapping: (6J, n) parameters -> flattened local poses.
            lower: (n,) parameter lower bounds.
            upper: (n,) parameter upper bounds.
            initial: (n,) starting parameters (clipped into the bounds).
            iterations: at most this many Gauss-Newton steps.
        """
        num_points = len(self.pivots)
        active_target = target[self.active]
        # Vertices no control point moves keep their full error whatever the parameters.
        static_cost = float(self.static_weights[shape] @ np.sum(target[self.static] ** 2, axis=1))
        x = np.clip(np.asarray(initial, dtype=np.float64), lower, upper)
        if self.features is not None:
            return self._fit_moments(
                shape, active_target, mapping, lower, upper, x, iterations, static_cost
            )
        identity = mapping.shape[0] == mapping.shape[1] and np.array_equal(
            mapping, np.eye(len(mapping))
        )

        def evaluate(parameters: FloatArray) -> tuple[FloatArray, FloatArray, float]:
            poses = (mapping @ parameters).reshape(num_points, 6)
            reached = self._skin(poses)
            residual = reached - active_target
            return poses, reached, float(self.vertex_weights[shape] @ np.sum(residual**2, axis=1))

        def normal_equations(
            state: tuple[FloatArray, FloatArray],
        ) -> tuple[FloatArray, FloatArray]:
            poses, reached = state
            return self._normal_equations(
                self._skin_jacobian(poses), reached - active_target, mapping, identity, shape
            )

        def evaluate_state(parameters: FloatArray) -> tuple[tuple[FloatArray, FloatArray], float]:
            poses, reached, cost = evaluate(parameters)
            return (poses, reached), cost

        x, (_, reached), cost = _bounded_gauss_newton(
            x, evaluate_state, normal_equations, lower, upper, iterations
        )
        full = np.zeros((self.num_vertices, 3))
        full[self.active] = reached
        return ShapeFit(x, full, cost + static_cost)

    def _fit_moments(
        self,
        shape: int,
        active_target: FloatArray,
        mapping: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        x: FloatArray,
        iterations: int,
        static_cost: float,
    ) -> ShapeFit:
        """:meth:`fit`'s bounded Gauss-Newton on the vertices' moments (the same steps)."""
        num_points = len(self.pivots)
        moments = self._moments(shape, active_target)

        def evaluate(parameters: FloatArray) -> tuple[FloatArray, float]:
            poses = (mapping @ parameters).reshape(num_points, 6)
            return poses, self._moment_cost(moments, poses)

        def normal_equations(poses: FloatArray) -> tuple[FloatArray, FloatArray]:
            pose_hessian, pose_gradient = self._moment_normal_equations(moments, poses)
            return mapping.T @ pose_hessian @ mapping, mapping.T @ pose_gradient

        x, poses, _ = _bounded_gauss_newton(x, evaluate, normal_equations, lower, upper, iterations)
        reached = self._skin(poses)
        cost = float(self.vertex_weights[shape] @ np.sum((reached - active_target) ** 2, axis=1))
        full = np.zeros((self.num_vertices, 3))
        full[self.active] = reached
        return ShapeFit(x, full, cost + static_cost, moments)


def build_shape_fitter(
    neutral: FloatArray,
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    vertex_weights: FloatArray,
    moments: bool = True,
) -> ShapeFitter:
    """Precompute the fitting of blendshapes for one skinning.

    Args:
        neutral: (U, 3) metres.
        influences: skinning influence lists (U, K).
        pivots: (J, 3) metres.
        frames: (J, 3, 3).
        vertex_weights: (B, U) importance of each vertex's error in each blendshape.
        moments: fit on the vertices' moments (True) or on every vertex row (False: the
            reference the moment form is tested against).
    """
    active = np.nonzero(influences.weight.sum(axis=1) > 0)[0]
    sub = Influences(influences.index[active], influences.weight[active], influences.free[active])
    n = len(sub.index)
    weights = np.asarray(vertex_weights, dtype=np.float64)
    static = np.setdiff1d(np.arange(len(neutral)), active)
    features = None
    if moments:
        slot = sub.weight > 0
        homogeneous = np.concatenate([neutral[active], np.ones((n, 1))], axis=1)  # (n, 4)
        values = sub.weight[:, :, None] * homogeneous[:, None, :]  # (n, K, 4)
        vertex = np.broadcast_to(np.arange(n)[:, None, None], values.shape)
        column = (4 * sub.index)[:, :, None] + np.arange(4)
        features = np.zeros((n, 4 * len(pivots)))
        # add.at sums the slots of one vertex that name the same control point.
        np.add.at(features, (vertex[slot].ravel(), column[slot].ravel()), values[slot].ravel())
        # The moment form never builds the per-vertex Jacobian: no sparse pattern.
        order = np.zeros(0, np.int64)
        indices = np.zeros(0, np.int32)
        indptr = np.zeros(0, np.int32)
    else:
        order, indices, indptr = _jacobian_pattern(sub)
    return ShapeFitter(
        neutral[active], sub, pivots, frames, weights[:, active], active, static, weights[:, static],
        len(neutral), order, indices, indptr, features,
    )  # fmt: skip


def _jacobian_pattern(
    sub: Influences,
) -> tuple[NDArray[np.int64], NDArray[np.int32], NDArray[np.int32]]:
    """CSR layout of the (3n, 6J) pose Jacobian of the row form: the order of the (n, 3, K, 6)
    entries, their column indices and the row pointers."""
    n, k = sub.index.shape
    # Slots of weight 0 have a zero Jacobian; leaving them out makes every (row, column) unique.
    used = np.broadcast_to((sub.weight > 0)[:, None, :, None], (n, 3, k, 6)).ravel()
    rows = np.broadcast_to(
        (3 * np.arange(n)[:, None] + np.arange(3))[:, :, None, None], (n, 3, k, 6)
    )
    columns = np.broadcast_to((6 * sub.index)[:, None, :, None] + np.arange(6), (n, 3, k, 6))
    entries = np.nonzero(used)[0]
    order = entries[np.lexsort((columns.ravel()[entries], rows.ravel()[entries]))]
    indptr = np.searchsorted(rows.ravel()[order], np.arange(3 * n + 1)).astype(np.int32)
    return order, columns.ravel()[order].astype(np.int32), indptr


class DirectionProblem(NamedTuple):
    """Every blendshape's exact-FK error linearised in pose space, for the actuator mapping.

    Poses ``q_b = M s_b`` are bilinear in the mapping ``M`` (6J, A) and the commands ``s_b``;
    :func:`refine_actuation` and :func:`coupling_gains` work on this quadratic model of each
    blendshape's cost in pose space.
    """

    hessians: FloatArray  # (B, 6J, 6J), each scaled by its shape weight squared
    gradients: FloatArray  # (B, 6J), likewise
    cost: float  # shape-weighted sum of squared errors [m^2]
    costs: FloatArray  # (B,) each blendshape's share of ``cost`` [m^2]


def build_direction_problem(
    fitter: ShapeFitter,
    targets: FloatArray,
    shape_weights: FloatArray,
    mapping: FloatArray,
    commands: FloatArray,
) -> DirectionProblem:
    """Linearise every blendshape at the poses its commands give.

    Args:
        fitter: for the current skinning.
        targets: (B, U, 3) metres.
        shape_weights: (B,) importance of each blendshape (squared in the cost).
        mapping: (6J, A) local poses per unit command.
        commands: (B, A) commands of each blendshape.
    """
    num_points = len(fitter.pivots)
    linearisations = [
        fitter.linearise(b, targets[b], (mapping @ commands[b]).reshape(num_points, 6))
        for b in range(len(targets))
    ]
    return direction_problem(linearisations, shape_weights)


def direction_problem(
    linearisations: Sequence[tuple[FloatArray, FloatArray, float]], shape_weights: FloatArray
) -> DirectionProblem:
    """The :class:`DirectionProblem` of every blendshape's :meth:`ShapeFitter.linearise`.

    :func:`build_direction_problem` linearises in this process;
    :func:`facekit.design.shape_fits.linearise_shapes` in forked workers where a job has
    per-vertex work (without the fits' moments and reached displacements), else here: the
    design's command rounds give it both (the same result either way).

    Args:
        linearisations: (B,) each blendshape's Hessian (6J, 6J), gradient (6J,) and cost.
        shape_weights: (B,) importance of each blendshape (squared in the cost).

    Raises:
        DesignError: the two have different lengths.
    """
    if len(linearisations) != len(shape_weights):
        raise DesignError(
            f"{len(linearisations)} linearisations for {len(shape_weights)} shape weights"
        )
    weights = np.asarray(shape_weights, dtype=np.float64) ** 2
    hessians = np.stack([w * h for w, (h, _, _) in zip(weights, linearisations, strict=True)])
    gradients = np.stack([w * g for w, (_, g, _) in zip(weights, linearisations, strict=True)])
    costs = np.array([w * c for w, (_, _, c) in zip(weights, linearisations, strict=True)])
    return DirectionProblem(hessians, gradients, float(np.sum(costs)), costs)


def actuator_costs(problem: DirectionProblem, commands: FloatArray) -> FloatArray:
    """(A,) the cost each actuator works on: every blendshape's cost, by its command squared.

    ``sum_b cost_b (s_ba / max_b |s_ba|)^2``: a servo that drives the mouth's shapes works on
    most of the face's cost, an eyelid servo only on the eye shapes'. The gain of a coupling
    (:func:`coupling_gains`) is weighted by the same squared commands, so measured against
    this it is the share of its own servo's shapes' cost it would remove.

    Args:
        problem: from :func:`direction_problem` (or :func:`build_direction_problem`).
        commands: (B, A) the commands it was built at.

    Returns:
        (A,) [m^2]; 0 for an actuator no blendshape commands.
    """
    peak = np.max(np.abs(commands), axis=0)
    share = np.divide(commands, peak, out=np.zeros_like(commands), where=peak > 0) ** 2
    return np.asarray(problem.costs @ share)


def coupling_gains(
    problem: DirectionProblem, commands: FloatArray, movable: NDArray[np.bool_]
) -> FloatArray:
    """(J, A) first-order cost reduction of letting actuator ``a`` also move control point ``j``.

    The Gauss-Newton decrease ``g^T H^-1 g / 2`` of the mapping block (j, a) alone.

    Args:
        problem: from :func:`direction_problem` (or :func:`build_direction_problem`).
        commands: (B, A) the commands it was built at.
        movable: (6J,) False for pose components the control points' bounds pin at 0.
    """
    num_points = problem.hessians.shape[1] // 6
    blocks = problem.hessians.reshape(len(commands), num_points, 6, num_points, 6)
    diagonal = blocks[:, np.arange(num_points), :, np.arange(num_points)]  # (J, B, 6, 6)
    hessian = np.einsum("jbpq,ba->japq", diagonal, commands**2)
    gradient = np.einsum("bjp,ba->jap", problem.gradients.reshape(-1, num_points, 6), commands)
    keep = movable.reshape(num_points, 6)
    gains = np.zeros(hessian.shape[:2])
    for j in range(num_points):
        rows = keep[j]
        if not rows.any():
            continue
        h = hessian[j][:, rows][:, :, rows]
        g = gradient[j][:, rows]
        h = h + GAIN_RIDGE * np.maximum(np.trace(h, axis1=1, axis2=2), 1e-30)[
            :, None, None
        ] * np.eye(int(rows.sum()))
        gains[j] = 0.5 * np.einsum("ap,ap->a", g, np.linalg.solve(h, g[..., None])[..., 0])
    return gains


#: Alternations of commands and mapping on one linearisation in :func:`refine_actuation` [-]:
#: the model holds only near the poses it was built at; more alternations wander off (FLAME:
#: 10 lowered the exact cost most, 20 ended higher).
MODEL_ALTERNATIONS = 10
#: Levenberg damping of the mapping in :func:`refine_actuation`, relative to its largest
#: curvature [-].
MODEL_DAMPING = 1e-6
#: Headroom the commands keep inside their limits while the mapping is rescaled [-].
COMMAND_HEADROOM = 1.1


class RefinedActuation(NamedTuple):
    """Result of :func:`refine_actuation`."""

    mapping: FloatArray  # (6J, A) local poses per unit command
    commands: FloatArray  # (B, A) commands of each blendshape
    cost: float  # shape-weighted exact-FK cost there [m^2]


def refine_actuation(
    fitter: ShapeFitter,
    targets: FloatArray,
    shape_weights: FloatArray,
    problem: DirectionProblem,
    mapping: FloatArray,
    commands: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    free: NDArray[np.bool_],
    alternations: int = MODEL_ALTERNATIONS,
    reach: ReachLimits | None = None,
) -> RefinedActuation:
    """Refine the actuator mapping and every blendshape's commands together.

    Poses ``q_b = M s_b`` are bilinear in the mapping and the commands. On one exact-FK
    linearisation of every blendshape (``problem``) this alternates ``alternations`` times:
    each blendshape's commands inside their limits (a box least-squares each), then the
    mapping's free entries for all blendshapes together (one linear solve), each actuator's
    column rescaled so its commands keep :data:`COMMAND_HEADROOM` inside the limits. The
    alternation is cheap on the model, where one exact refit per alternation would not be.
    The result is then checked on the exact FK and pulled back toward the start (halving the
    step) until it lowers the cost.

    With ``reach``, each mapping solve keeps the box every control point's servos reach
    (paired with the commands just fitted) inside its bounds (:func:`solve_within_reach`),
    so the full step fits them and the shrink into the bounds that follows the refinement
    takes back nothing of it (without it the refinement may grow a mouth handle's reach to
    twice what a control point may have, and the shrink undoes more than it gained). The
    halved steps of the line search need not fit (a blend ``mapping + t d`` with
    ``commands + t e`` is bilinear in ``t``, and its reach may leave the bounds though both
    ends fit), so each is shrunk into the bounds (:func:`fit_mapping_into_bounds`) before
    the exact-FK check costs it.

    Args:
        fitter: for the current skinning.
        targets: (B, U, 3) metres.
        shape_weights: (B,) importance of each blendshape (squared in the cost).
        problem: from :func:`direction_problem` (or :func:`build_direction_problem`) at
            ``mapping`` and ``commands``.
        mapping: (6J, A) current local poses per unit command.
        commands: (B, A) commands of each blendshape, inside the limits.
        lower, upper: (A,) command limits.
        free: (6J, A) the mapping entries that may change (an actuator's own point and
            couplings, where the bounds leave room).
        alternations: command / mapping alternations on the model (>= 1).
        reach: the bounds the reach is held inside, and the limits' headroom; None leaves
            the reach free.

    Returns:
        The refined mapping and commands and their exact cost; the inputs where no step
        lowered the cost.
    """
    if alternations < 1:
        raise DesignError(f"alternations must be >= 1, got {alternations}")
    num_points = len(fitter.pivots)
    hessians = problem.hessians
    # The model of shape b: q^T H q + 2 q^T linear_b + const, around the current poses.
    start_poses = commands @ mapping.T  # (B, 6J)
    linear = problem.gradients - np.einsum("bpq,bq->bp", hessians, start_poses)
    rows, columns = np.nonzero(free)
    free_hessians = hessians[:, rows][:, :, rows]  # (B, n, n)
    reference = np.maximum(
        np.maximum(np.abs(lower), np.abs(upper)) / COMMAND_HEADROOM, NONZERO_FLOOR
    )
    new_mapping, new_commands = mapping.copy(), commands.copy()
    for _ in range(alternations):
        for b in range(len(new_commands)):
            new_commands[b] = solve_box_qp(
                new_mapping.T @ hessians[b] @ new_mapping,
                new_mapping.T @ linear[b],
                lower,
                upper,
                ridge=DAMPING,
            ).x
        s = new_commands[:, columns]  # (B, n)
        hessian = np.einsum("bij,bi,bj->ij", free_hessians, s, s)
        gradient = np.einsum("bi,bi->i", linear[:, rows], s)
        # Levenberg damping toward the previous mapping (not toward 0, which would bias the
        # answer): a trust region for the entries the model barely determines.
        damping = MODEL_DAMPING * max(float(np.max(np.diag(hessian), initial=0.0)), 1e-30)
        hessian[np.diag_indices_from(hessian)] += damping
        previous = new_mapping[rows, columns]
        new_mapping = np.zeros_like(mapping)
        if reach is None:
            new_mapping[rows, columns] = np.linalg.solve(hessian, damping * previous - gradient)
        else:
            rise, fall = entry_reach(columns, new_commands, reach.headroom)
            new_mapping[rows, columns] = solve_within_reach(
                hessian, gradient - damping * previous, rows, rise, fall,
                reach.bounds.reshape(-1, 2),
            )  # fmt: skip
        peak = np.max(np.abs(new_commands), axis=0)
        scale = np.where(peak > 0, peak / reference, 1.0)
        new_mapping *= scale[None, :]
        new_commands /= scale[None, :]

    def exact_cost(candidate_mapping: FloatArray, candidate_commands: FloatArray) -> float:
        poses = candidate_commands @ candidate_mapping.T
        return sum(
            shape_weights[b] ** 2 * fitter.cost(b, targets[b], poses[b].reshape(num_points, 6))
            for b in range(len(targets))
        )

    # Blends of the two ends keep the commands inside their limits (the box is convex).
    for fraction in (1.0, 0.5, 0.25, 0.125):
        candidate_mapping = mapping + fraction * (new_mapping - mapping)
        candidate_commands = commands + fraction * (new_commands - commands)
        if reach is not None and fraction < 1.0:
            # A blend's reach is bilinear in the fraction and may leave the bounds though both
            # ends fit: its rows are shrunk now, as the shrink after the refinement would, so
            # the exact cost counts only what is kept.
            candidate_mapping = fit_mapping_into_bounds(
                reach.bounds, candidate_mapping,
                *command_limits(candidate_commands, reach.headroom),
            )  # fmt: skip
        cost = exact_cost(candidate_mapping, candidate_commands)
        if cost < problem.cost:
            return RefinedActuation(candidate_mapping, candidate_commands, cost)
    return RefinedActuation(mapping, commands, problem.cost)
