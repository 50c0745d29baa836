"""The one box-constrained QP: minimise 1/2 x'Hx + g'x subject to lower <= x <= upper."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.boxqp import BoxQPSolution, build_box_qp, solve_box_qp
from facekit.design.pose_fit import DAMPING
from facekit.errors import FacekitError


def objective(hessian: np.ndarray, gradient: np.ndarray, step: np.ndarray) -> float:
    return float(0.5 * step @ hessian @ step + gradient @ step)


def brute_force(
    hessian: np.ndarray, gradient: np.ndarray, lower: np.ndarray, upper: np.ndarray
) -> np.ndarray:
    """Exact minimiser by enumerating which variables sit at which bound (3^n faces)."""
    n = len(gradient)
    best, best_value = None, np.inf
    for status in itertools.product((0, 1, 2), repeat=n):  # free, at lower, at upper
        x = np.zeros(n)
        at = np.array(status)
        x[at == 1], x[at == 2] = lower[at == 1], upper[at == 2]
        free = at == 0
        if free.any():
            rhs = -(gradient[free] + hessian[np.ix_(free, ~free)] @ x[~free])
            x[free] = np.linalg.lstsq(hessian[np.ix_(free, free)], rhs, rcond=None)[0]
        if np.all(x >= lower - 1e-12) and np.all(x <= upper + 1e-12):
            value = objective(hessian, gradient, x)
            if value < best_value:
                best, best_value = x, value
    assert best is not None
    return best


def random_problem(rng: np.random.Generator, n: int, rank: int | None = None):  # type: ignore[no-untyped-def]
    factor = rng.normal(size=(rank or n + 2, n))
    hessian = factor.T @ factor
    gradient = rng.normal(size=n) * 3.0
    lower = -rng.uniform(0.0, 1.0, n)
    upper = rng.uniform(0.0, 1.0, n)
    return hessian, gradient, lower, upper


@pytest.mark.parametrize("seed", range(12))
def test_solve_box_qp_matches_brute_force(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    n = 1 + seed % 5
    hessian, gradient, lower, upper = random_problem(rng, n)
    step = solve_box_qp(hessian, gradient, lower, upper, ridge=DAMPING).x
    exact = brute_force(hessian, gradient, lower, upper)
    assert np.all(step >= lower - 1e-12) and np.all(step <= upper + 1e-12)
    scale = 1.0 + abs(objective(hessian, gradient, exact))
    assert objective(hessian, gradient, step) <= objective(hessian, gradient, exact) + 1e-8 * scale
    np.testing.assert_allclose(step, exact, atol=1e-5)


@pytest.mark.parametrize("seed", range(6))
def test_solve_box_qp_with_pinned_variables(seed: int) -> None:
    rng = np.random.default_rng(200 + seed)
    n = 5
    hessian, gradient, lower, upper = random_problem(rng, n)
    pinned = rng.choice(n, size=1 + seed % 3, replace=False)
    value = rng.uniform(-0.5, 0.5, size=len(pinned))
    lower[pinned] = upper[pinned] = value
    step = solve_box_qp(hessian, gradient, lower, upper, ridge=DAMPING).x
    np.testing.assert_array_equal(step[pinned], value)
    np.testing.assert_allclose(step, brute_force(hessian, gradient, lower, upper), atol=1e-5)


def test_solve_box_qp_everything_pinned_and_interior() -> None:
    rng = np.random.default_rng(300)
    hessian, gradient, _, _ = random_problem(rng, 4)
    pins = np.array([0.1, -0.2, 0.0, 0.3])
    np.testing.assert_array_equal(
        solve_box_qp(hessian, gradient, pins, pins, ridge=DAMPING).x, pins
    )
    # wide bounds: the Newton step itself (to the damping's precision)
    wide = np.full(4, 1e6)
    newton = -np.linalg.solve(hessian, gradient)
    np.testing.assert_allclose(
        solve_box_qp(hessian, gradient, -wide, wide, ridge=DAMPING).x, newton, rtol=1e-4
    )


@pytest.mark.parametrize("seed", range(4))
def test_solve_box_qp_on_a_singular_hessian(seed: int) -> None:
    # fewer residuals than variables, like a control point that no vertex constrains fully
    rng = np.random.default_rng(400 + seed)
    hessian, gradient, lower, upper = random_problem(rng, 4, rank=2)
    gradient = hessian @ rng.normal(size=4)  # a consistent (bounded-below) problem
    step = solve_box_qp(hessian, gradient, lower, upper, ridge=DAMPING).x
    assert np.all(step >= lower - 1e-12) and np.all(step <= upper + 1e-12)
    best = objective(hessian, gradient, brute_force(hessian, gradient, lower, upper))
    assert objective(hessian, gradient, step) <= best + 1e-6 * (1.0 + abs(best))


def test_solve_box_qp_matches_cvxpy() -> None:
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(500)
    for _ in range(3):
        hessian, gradient, lower, upper = random_problem(rng, 8)
        lower[2] = upper[2] = 0.25
        x = cp.Variable(8)
        problem = cp.Problem(
            cp.Minimize(0.5 * cp.quad_form(x, cp.psd_wrap(hessian)) + gradient @ x),
            [x >= lower, x <= upper],
        )
        problem.solve(solver="CLARABEL")
        step = solve_box_qp(hessian, gradient, lower, upper, ridge=DAMPING).x
        np.testing.assert_allclose(step, x.value, atol=1e-5)


def test_batch_active_set_matches_bvls_on_random_problems() -> None:
    rng = np.random.default_rng(4)
    size = 12
    factor = rng.normal(size=(size, size))
    qp = build_box_qp(factor @ factor.T + 0.1 * np.eye(size))
    g = rng.normal(size=(200, size)) * 3
    lower = -rng.uniform(0, 1, (200, size))
    upper = rng.uniform(0, 1, (200, size))
    fast = qp.solve(g, lower, upper, np.zeros((200, size)))
    exact = qp.solve_bvls(g, lower, upper).x
    np.testing.assert_allclose(fast.x, exact, atol=1e-7)
    assert np.all(fast.x >= lower) and np.all(fast.x <= upper)
    assert fast.bvls < 10  # active sets cycle rarely, even for this dense random H
    # with no room to iterate every frame takes the fallback, and gets the same answer
    hurried = build_box_qp(qp.hessian, max_iterations=1)
    rushed = hurried.solve(g, lower, upper, np.zeros_like(g))
    np.testing.assert_allclose(rushed.x, exact, atol=1e-7)
    assert rushed.bvls > 100
    one = hurried.solve(g[:1], lower[:1], upper[:1], g[:1] * 0)
    np.testing.assert_allclose(one.x, exact[:1], atol=1e-7)
    assert one.x.shape == (1, size)


def test_both_solvers_share_the_convention() -> None:
    # the same problem through the dense and the batch solver: the same minimiser
    rng = np.random.default_rng(7)
    hessian, gradient, lower, upper = random_problem(rng, 5)
    hessian += 0.5 * np.eye(5)
    dense = solve_box_qp(hessian, gradient, lower, upper)
    batch = build_box_qp(hessian).solve(gradient[None], lower[None], upper[None], lower[None])
    exact = brute_force(hessian, gradient, lower, upper)
    np.testing.assert_allclose(dense.x, exact, atol=1e-7)
    np.testing.assert_allclose(batch.x[0], exact, atol=1e-7)
    assert isinstance(dense, BoxQPSolution) and isinstance(batch, BoxQPSolution)


def test_solve_box_qp_reports_when_bvls_ran() -> None:
    hessian = np.diag([1.0, 2.0])
    inside = solve_box_qp(hessian, np.array([-0.5, 0.5]), -np.ones(2), np.ones(2))
    np.testing.assert_allclose(inside.x, [0.5, -0.25])
    assert inside.bvls == 0  # the unconstrained minimiser is in the box
    clipped = solve_box_qp(hessian, np.array([-5.0, 0.5]), -np.ones(2), np.ones(2))
    np.testing.assert_allclose(clipped.x, [1.0, -0.25], atol=1e-9)
    assert clipped.bvls == 1


def test_batch_solver_with_pinned_boxes() -> None:
    qp = build_box_qp(np.array([[2.0, 0.5], [0.5, 1.0]]))
    lower = np.array([[0.3, -2.0], [-1.0, -1.0]])
    upper = np.array([[0.3, 1.0], [1.0, 1.0]])
    g = np.array([[1.0, 1.0], [0.0, 0.0]])
    for solution in (qp.solve(g, lower, upper, np.zeros((2, 2))), qp.solve_bvls(g, lower, upper)):
        assert solution.x[0, 0] == 0.3
        np.testing.assert_allclose(solution.x[0, 1], -1.15, atol=1e-7)
        np.testing.assert_allclose(solution.x[1], 0.0, atol=1e-12)


@pytest.mark.parametrize(
    ("hessian", "message"),
    [
        (np.ones((2, 3)), "square"),
        (np.zeros((0, 0)), "square"),
        (np.array([[1.0, np.nan], [np.nan, 1.0]]), "NaN or infinite"),
        (np.array([[1.0, 2.0], [2.0, 1.0]]), "not positive definite"),
    ],
)
def test_build_box_qp_refuses_a_bad_hessian(hessian: np.ndarray, message: str) -> None:
    with pytest.raises(FacekitError, match=message):
        build_box_qp(hessian)


def test_build_box_qp_refuses_negative_iterations() -> None:
    with pytest.raises(FacekitError, match="max_iterations must be >= 0"):
        build_box_qp(np.eye(2), max_iterations=-1)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(1, 4),
    frames=st.integers(1, 5),
    iterations=st.integers(0, 6),
)
def test_batch_solver_matches_brute_force(seed: int, n: int, frames: int, iterations: int) -> None:
    rng = np.random.default_rng(seed)
    factor = rng.normal(size=(n + 2, n))
    hessian = factor.T @ factor + 0.1 * np.eye(n)
    qp = build_box_qp(hessian, max_iterations=iterations)
    g = rng.normal(size=(frames, n)) * 3.0
    lower = -rng.uniform(0.0, 1.0, (frames, n))
    upper = rng.uniform(0.0, 1.0, (frames, n))
    solution = qp.solve(g, lower, upper, rng.uniform(lower, upper))
    assert 0 <= solution.bvls <= frames
    for k in range(frames):
        exact = brute_force(hessian, g[k], lower[k], upper[k])
        np.testing.assert_allclose(solution.x[k], exact, atol=1e-6)
