"""Box-constrained convex quadratic programs, in one convention for the whole package::

    minimise   1/2 x'Hx + g'x
    subject to lower <= x <= upper

``H`` (n, n) is symmetric positive definite (or made so by a ridge), ``g`` (n,) the linear term,
``lower <= upper`` (n,) the box. Two solvers, for the two ways facekit meets these problems:

* :func:`solve_box_qp`: one problem with its own ``H`` (the design's bounded Gauss-Newton steps
  in :mod:`facekit.design.pose_fit`): a Levenberg ridge, the unconstrained minimiser when it
  lies in the box, else scipy's bounded-variable least squares (BVLS) on the Cholesky factor.
  Variables whose box has no room are held at their bound.
* :func:`build_box_qp` -> :class:`BoxQP`: many problems sharing one ``H`` (the runtime IK's
  Newton steps, one per frame): a primal-dual active-set method vectorised over the batch,
  with the reduced inverses cached per active set (speech revisits few sets) and BVLS as the
  fallback for a problem whose active sets cycle.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .errors import FacekitError
from .tolerances import BVLS_TOLERANCE, PINNED_BOX_WIDTH

FloatArray = NDArray[np.float64]

#: Active-set iterations per problem before :class:`BoxQP` falls back to BVLS.
MAX_ACTIVE_SET_ITERATIONS = 25

#: Cached reduced inverses (one per active set) before :class:`BoxQP`'s cache is emptied.
CACHE_SIZE = 4096


class BoxQPSolution(NamedTuple):
    """Minimisers of box QPs and how they were found.

    Attributes:
        x: (n,) or (N, n) the minimisers, inside their boxes.
        bvls: how many of the problems were solved by scipy's BVLS (:func:`solve_box_qp`: the
            unconstrained minimiser left the box; :class:`BoxQP`: the active sets cycled).
    """

    x: FloatArray
    bvls: int


def _bvls(
    lower_factor: FloatArray,
    rhs: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    tolerance: float | None,
) -> FloatArray:
    """BVLS on ``H = L L'``: the box QP is ``min 1/2 ||L'x - b||^2`` with ``rhs = b = -L^-1 g``.

    ``tolerance`` None is scipy's default.
    """
    from scipy.optimize import lsq_linear

    if tolerance is None:
        result = lsq_linear(lower_factor.T, rhs, bounds=(lower, upper), method="bvls")
    else:
        result = lsq_linear(
            lower_factor.T, rhs, bounds=(lower, upper), method="bvls", tol=tolerance
        )
    return np.asarray(result.x)


def solve_box_qp(
    hessian: FloatArray,
    gradient: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    *,
    ridge: float = 0.0,
) -> BoxQPSolution:
    """Solve one box QP densely.

    Args:
        hessian: (n, n) symmetric positive semi-definite.
        gradient: (n,) the linear term ``g``.
        lower: (n,) lower bounds.
        upper: (n,) upper bounds; where ``upper <= lower`` the variable is held at
            ``min(lower, upper)``.
        ridge: Levenberg ridge added to the diagonal, relative to the largest diagonal entry
            of ``hessian`` (> 0 makes a singular ``hessian`` positive definite).

    Returns:
        The minimiser (n,) of ``1/2 x'(H + ridge max(diag H) I)x + g'x`` in the box.
    """
    pinned = upper <= lower
    if np.any(pinned):
        # Variables with no room (e.g. an eyeball's translation) are held at their bound.
        x = np.where(pinned, np.minimum(lower, upper), 0.0)
        movable = ~pinned
        bvls = 0
        if np.any(movable):
            sub_gradient = gradient[movable] + hessian[np.ix_(movable, pinned)] @ x[pinned]
            sub = solve_box_qp(
                hessian[np.ix_(movable, movable)],
                sub_gradient,
                lower[movable],
                upper[movable],
                ridge=ridge,
            )
            x[movable], bvls = sub.x, sub.bvls
        return BoxQPSolution(x, bvls)
    from scipy.linalg import cho_factor, solve_triangular

    n = len(gradient)
    scale = max(float(np.max(np.diag(hessian))), 1e-30)
    regularised = hessian + ridge * scale * np.eye(n)
    factor, _ = cho_factor(regularised, lower=True)
    lower_factor = np.tril(factor)
    rhs = -solve_triangular(lower_factor, gradient, lower=True)
    unconstrained = solve_triangular(lower_factor.T, rhs, lower=False)
    if np.all(unconstrained >= lower) and np.all(unconstrained <= upper):
        return BoxQPSolution(unconstrained, 0)
    return BoxQPSolution(_bvls(lower_factor, rhs, lower, upper, BVLS_TOLERANCE), 1)


class BoxQP:
    """Many box QPs sharing one ``H``; build it with :func:`build_box_qp`.

    Each :meth:`solve` call solves N problems ``min 1/2 x'Hx + g_k'x, lower_k <= x <= upper_k``
    together. The reduced inverses of ``H`` are cached per active set across calls.

    Args:
        hessian: (n, n) symmetric positive definite.
        max_iterations: active-set iterations before a problem falls back to BVLS.
    """

    def __init__(
        self, hessian: FloatArray, max_iterations: int = MAX_ACTIVE_SET_ITERATIONS
    ) -> None:
        self.hessian = np.ascontiguousarray(hessian)
        self.diagonal = np.diag(self.hessian).copy()
        self.max_iterations = max_iterations
        self._factor = np.asarray(np.linalg.cholesky(self.hessian), dtype=np.float64)  # H = F F'
        self._cache: dict[bytes, FloatArray] = {}
        self._bit_values = np.uint64(1) << np.arange(min(len(self.diagonal), 64), dtype=np.uint64)

    @property
    def size(self) -> int:
        """n, variables per problem."""
        return len(self.diagonal)

    def _embedded_inverse(self, free: NDArray[np.bool_]) -> FloatArray:
        """(n, n): the inverse of H restricted to ``free``, zero in the fixed rows and columns."""
        key = np.packbits(free).tobytes()
        inverse = self._cache.get(key)
        if inverse is None:
            if len(self._cache) >= CACHE_SIZE:
                self._cache.clear()
            index = np.nonzero(free)[0]
            inverse = np.zeros_like(self.hessian)
            inverse[np.ix_(index, index)] = np.linalg.inv(self.hessian[np.ix_(index, index)])
            self._cache[key] = inverse
        return inverse

    def _solve_sets(
        self, gradient: FloatArray, bounds: FloatArray, free: NDArray[np.bool_]
    ) -> FloatArray:
        """Minimisers with the non-free variables fixed at ``bounds`` (0 where free): (N, n)."""
        residual = gradient + bounds @ self.hessian  # the gradient at ``bounds``
        if free.shape[1] <= 64:
            keys = free @ self._bit_values
        else:
            packed = np.ascontiguousarray(np.packbits(free, axis=1))
            keys = packed.view(np.dtype((np.void, packed.shape[1]))).ravel()
        if np.all(keys == keys[0]):
            return bounds - residual @ self._embedded_inverse(free[0])
        order = np.argsort(keys, kind="stable")
        ordered = keys[order]
        starts = np.flatnonzero(ordered[1:] != ordered[:-1]) + 1
        out = bounds.copy()
        for rows in np.split(order, starts):
            out[rows] -= residual[rows] @ self._embedded_inverse(free[rows[0]])
        return out

    def solve(
        self, gradient: FloatArray, lower: FloatArray, upper: FloatArray, warm: FloatArray
    ) -> BoxQPSolution:
        """Solve N problems by the active-set method (BVLS for those whose sets cycle).

        Args:
            gradient: (N, n) linear terms ``g``.
            lower: (N, n) lower bounds.
            upper: (N, n) upper bounds, ``>= lower``.
            warm: (N, n) starting points (their active sets seed the iteration).

        Returns:
            The minimisers (N, n), inside the bounds.
        """
        if len(gradient) == 1:
            one, bvls = self._solve_one(gradient[0], lower[0], upper[0], warm[0])
            return BoxQPSolution(one[None], bvls)
        out = np.clip(warm, lower, upper)
        rows = np.arange(len(gradient))
        x, g, lo, hi = out, gradient, np.asarray(lower), np.asarray(upper)
        state: NDArray[np.int8] | None = None
        for _ in range(self.max_iterations + 1):
            trial = x - (x @ self.hessian + g) / self.diagonal
            sets = (trial >= hi).view(np.int8) - (trial <= lo).view(np.int8)
            if state is not None:
                changed = np.any(sets != state, axis=1)
                if not changed.all():
                    out[rows] = x
                    rows, sets = rows[changed], sets[changed]
                    x, g, lo, hi = x[changed], g[changed], lo[changed], hi[changed]
                    if len(rows) == 0:
                        return BoxQPSolution(out, 0)
            state = sets
            bounds = np.where(sets < 0, lo, np.where(sets > 0, hi, 0.0))
            x = self._solve_sets(g, bounds, sets == 0)
        out[rows] = self.solve_bvls(g, lo, hi).x
        return BoxQPSolution(out, len(rows))

    def _solve_one(
        self, gradient: FloatArray, lower: FloatArray, upper: FloatArray, warm: FloatArray
    ) -> tuple[FloatArray, int]:
        """:meth:`solve` for one problem (n,), with less per-call overhead (streaming)."""
        x = np.clip(warm, lower, upper)
        state: NDArray[np.int8] | None = None
        for _ in range(self.max_iterations + 1):
            trial = x - (self.hessian @ x + gradient) / self.diagonal
            sets = (trial >= upper).view(np.int8) - (trial <= lower).view(np.int8)
            if state is not None and np.array_equal(sets, state):
                return x, 0
            state = sets
            bounds = np.where(sets < 0, lower, np.where(sets > 0, upper, 0.0))
            x = bounds - self._embedded_inverse(sets == 0) @ (self.hessian @ bounds + gradient)
        return self.solve_bvls(gradient[None], lower[None], upper[None]).x[0], 1

    def solve_bvls(
        self, gradient: FloatArray, lower: FloatArray, upper: FloatArray
    ) -> BoxQPSolution:
        """Solve N problems one by one with scipy's BVLS (exact, slow).

        Args:
            gradient: (N, n) linear terms.
            lower: (N, n) lower bounds.
            upper: (N, n) upper bounds, ``>= lower``; a box narrower than
                :data:`~facekit.tolerances.PINNED_BOX_WIDTH` is given that width (BVLS needs
                room) and its answer clipped back.

        Returns:
            The minimisers (N, n); ``bvls`` is N.
        """
        from scipy.linalg import solve_triangular

        out = np.empty_like(gradient)
        for k in range(len(gradient)):
            rhs = -solve_triangular(self._factor, gradient[k], lower=True)
            lo, hi = lower[k], upper[k]
            fixed = hi - lo <= PINNED_BOX_WIDTH
            x = _bvls(self._factor, rhs, lo, np.where(fixed, lo + PINNED_BOX_WIDTH, hi), None)
            out[k] = np.clip(x, lo, hi)
        return BoxQPSolution(out, len(gradient))


def build_box_qp(hessian: FloatArray, *, max_iterations: int = MAX_ACTIVE_SET_ITERATIONS) -> BoxQP:
    """Factor ``H`` once for many box QPs.

    Args:
        hessian: (n, n) symmetric positive definite, finite.
        max_iterations: active-set iterations per problem before the BVLS fallback (>= 0).

    Returns:
        The batch solver.

    Raises:
        FacekitError: ``hessian`` is not a finite square positive definite matrix,
            or ``max_iterations`` is negative.
    """
    h = np.asarray(hessian, dtype=np.float64)
    if h.ndim != 2 or h.shape[0] != h.shape[1] or h.shape[0] == 0:
        raise FacekitError(f"box QP: the Hessian must be a square (n, n) matrix, got {h.shape}")
    if not np.all(np.isfinite(h)):
        raise FacekitError("box QP: the Hessian has NaN or infinite entries")
    if max_iterations < 0:
        raise FacekitError(f"box QP: max_iterations must be >= 0, got {max_iterations}")
    try:
        return BoxQP(h, max_iterations)
    except np.linalg.LinAlgError:
        raise FacekitError("box QP: the Hessian is not positive definite") from None
