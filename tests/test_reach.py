"""The reach box of a control point's servos, and mapping steps that keep it inside its bounds."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design import reach
from facekit.design.actuation import LIMIT_HEADROOM, ActuatorDirections, normalise_directions
from facekit.design.reach import entry_reach, reach_hull, row_reach, solve_within_reach
from facekit.errors import DesignError


def test_row_reach_is_the_reach_hull_of_the_normalised_mapping() -> None:
    # The reach the refinement holds is the one the shrink into the bounds will check, after
    # each actuator's column is rescaled and its limits are set from its commands.
    rng = np.random.default_rng(70)
    mapping = rng.normal(scale=0.05, size=(12, 4)) * (rng.uniform(size=(12, 4)) < 0.6)
    mapping[:2, 3] = [0.02, -0.03]
    commands = rng.uniform(-1.0, 1.0, (5, 4)) * np.array([0.3, 1.7, 1.0, 0.0])
    commands[:, 1] = np.abs(commands[:, 1])  # a one-sided actuator; the last is idle
    rows, columns = np.nonzero(mapping)
    rise, fall = entry_reach(columns, commands, LIMIT_HEADROOM)
    directions, lower, upper = normalise_directions(
        ActuatorDirections(np.array([0, 1, 0, 1]), mapping, commands)
    )
    np.testing.assert_allclose(
        row_reach(mapping[rows, columns], rows, rise, fall, 12),
        reach_hull(directions.mapping, lower, upper).reshape(12, 2),
        rtol=1e-12, atol=1e-15,
    )  # fmt: skip
    assert np.all(fall[columns == 1] == 0), "a one-sided actuator reaches one way only"
    assert np.all(rise[columns == 3] == 1) and np.all(fall[columns == 3] == 1), "idle: [-1, 1]"


def test_a_step_that_fits_is_the_unconstrained_one() -> None:
    rng = np.random.default_rng(71)
    a = rng.normal(size=(6, 6))
    hessian, linear = a @ a.T + np.eye(6), rng.normal(size=6)
    bounds = np.tile([-100.0, 100.0], (2, 1))
    x = solve_within_reach(
        hessian, linear, np.array([0, 0, 0, 1, 1, 1]), np.ones(6), np.ones(6), bounds
    )
    assert np.array_equal(x, np.linalg.solve(hessian, -linear))


def test_the_step_is_the_nearest_point_whose_reach_fits() -> None:
    # H = I: the step is the projection of (2, 1.5) onto |x0| + |x1| <= 1, (0.75, 0.25); the
    # second row, reached one way (rise 1, fall 0), keeps its entry in [-0.5 / 2, 0.5] ...
    hessian = np.eye(3)
    linear = -np.array([2.0, 1.5, -3.0])
    rows = np.array([0, 0, 1])
    rise, fall = np.array([1.0, 1.0, 1.0]), np.array([1.0, 1.0, 0.0])
    bounds = np.array([[-1.0, 1.0], [-0.5, 2.0]])
    x = solve_within_reach(hessian, linear, rows, rise, fall, bounds)
    # ... where an entry x < 0 pushes the bottom by rise * |x|: x2 = -0.5.
    np.testing.assert_allclose(x, [0.75, 0.25, -0.5], atol=1e-6)
    reach = row_reach(x, rows, rise, fall, 2)
    assert np.all(reach[:, 0] >= bounds[:, 0] - 1e-7) and np.all(reach[:, 1] <= bounds[:, 1] + 1e-7)


@pytest.mark.parametrize(
    ("still", "units"),
    [(None, 1.0), (0.0, 1.0), (0.0, 1e-3), (1e-8, 1e-3), (1e-13, 1e-3)],
    ids=["moving", "still", "still-mm", "barely-moving-mm", "all-but-still-mm"],
)
def test_the_held_step_is_the_convex_optimum(still: float | None, units: float) -> None:
    # ``still``: three entries that move their rows' reach by that rate (0: not at all, an
    # idle actuator's); each entry's own size / rate used to scale them ~1e12 above the
    # rest, and the answer ended worse than x = 0. ``units``: bounds of millimetres in metres.
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(72)
    n, num_rows = 30, 6
    a = rng.normal(size=(n, n))
    hessian, linear = a @ a.T + 0.1 * np.eye(n), 5.0 * rng.normal(size=n)
    rows = rng.integers(0, num_rows, n)
    rise, fall = rng.uniform(0.0, 1.1, n), rng.uniform(0.0, 1.1, n)
    fall[:4] = 0.0
    bounds = units * np.column_stack(
        [-rng.uniform(0.2, 1.0, num_rows), rng.uniform(0.2, 1.0, num_rows)]
    )
    if still is not None:
        rise[4:7], fall[4:7] = still, still
    x = solve_within_reach(hessian, linear, rows, rise, fall, bounds)
    reach = row_reach(x, rows, rise, fall, num_rows)
    slack = 1e-6 * units
    assert np.all(reach[:, 1] <= bounds[:, 1] + slack) and np.all(
        reach[:, 0] >= bounds[:, 0] - slack
    )
    assert np.any(np.isclose(reach, bounds, atol=slack, rtol=0)), "some row is held at its bound"
    v = cp.Variable(n)
    held = []
    for r in range(num_rows):
        i = rows == r
        held.append(
            cp.sum(cp.maximum(cp.multiply(rise[i], v[i]), cp.multiply(-fall[i], v[i])))
            <= bounds[r, 1]
        )
        held.append(
            cp.sum(cp.maximum(cp.multiply(fall[i], v[i]), cp.multiply(-rise[i], v[i])))
            <= -bounds[r, 0]
        )
    reference = cp.Problem(cp.Minimize(0.5 * cp.quad_form(v, hessian) + linear @ v), held)
    reference.solve()

    def objective(y: np.ndarray) -> float:
        return float(0.5 * y @ hessian @ y + linear @ y)

    # Both are interior-point answers to ~1e-8 of the objective's scale.
    assert objective(x) <= reference.value + 1e-4 * abs(reference.value)
    np.testing.assert_allclose(x, v.value, atol=1e-3 * units)


def test_bounds_without_the_neutral_pose_are_refused() -> None:
    bounds = np.tile([-0.1, 0.1], (8, 1))
    bounds[7] = [0.1, 0.2]
    with pytest.raises(
        DesignError, match=r"neutral pose \(0\): control point 1, axis 1 \(ry\) has \[0.1, 0.2\]"
    ):
        solve_within_reach(
            np.eye(1), np.ones(1), np.zeros(1, np.int64), np.ones(1), np.ones(1), bounds
        )


def test_a_held_row_the_solver_leaves_outside_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    # Rows once held are checked again after the last solve: a solver answer that leaves one
    # outside (here the unconstrained step, returned as if it were held) is an error.
    hessian, linear = np.eye(2), -np.array([3.0, 0.0])
    bounds = np.tile([-1.0, 1.0], (9, 1))
    monkeypatch.setattr(reach, "_solve_constrained", lambda *args: -linear)
    with pytest.raises(
        DesignError,
        match=r"leaves control point 1, axis 2 \(rz\) at \[-3, 3\], outside its bounds \[-1, 1\]",
    ):
        solve_within_reach(hessian, linear, np.array([8, 0]), np.ones(2), np.ones(2), bounds)
