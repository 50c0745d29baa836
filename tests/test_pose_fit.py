"""Fitting poses and actuator commands to blendshapes (public behaviour)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pytest

from facekit.design.actuation import LIMIT_HEADROOM, ActuatorDirections, normalise_directions
from facekit.design.influences import Influences
from facekit.design.pose_fit import (
    ShapeFit,
    actuator_costs,
    build_direction_problem,
    build_shape_fitter,
    coupling_gains,
    refine_actuation,
)
from facekit.design.reach import ReachLimits, command_limits, fit_mapping_into_bounds, reach_hull
from facekit.errors import DesignError
from facekit.kinematics import exp_so3, skin_displacements


class Rig(NamedTuple):
    neutral: np.ndarray
    influences: Influences
    pivots: np.ndarray
    frames: np.ndarray


def small_rig(seed: int = 60) -> Rig:
    """A curved 8 x 7 grid, three control points with smooth weights; 4 vertices unweighted."""
    rng = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.linspace(0.0, 0.05, 8), np.linspace(0.0, 0.04, 7))
    neutral = np.column_stack([xs.ravel(), ys.ravel(), 0.004 * np.sin(60 * xs.ravel())])
    pivots = np.array([[0.01, 0.01, 0.0], [0.04, 0.01, -0.01], [0.025, 0.035, 0.005]])
    distance = np.linalg.norm(neutral[:, None] - pivots[None], axis=2)
    weight = np.clip(1.0 - distance / 0.045, 0.0, None)
    weight /= np.maximum(1.0, weight.sum(axis=1, keepdims=True) / 0.95)
    weight[[0, 7, 48, 55]] = 0.0  # the grid's corners stay on the skull
    index = np.tile(np.arange(3), (len(neutral), 1))
    frames = exp_so3(rng.normal(size=(3, 3)))
    return Rig(neutral, Influences(index, weight, weight > 0), pivots, frames)


def target_of(rig: Rig, poses: np.ndarray) -> np.ndarray:
    return skin_displacements(rig.neutral, rig.influences.dense(3), rig.pivots, rig.frames, poses)


def fitter_for(  # type: ignore[no-untyped-def]
    rig: Rig,
    shapes: int = 1,
    vertex_weights: np.ndarray | None = None,
    moments: bool = True,
):
    weights = np.ones((shapes, len(rig.neutral))) if vertex_weights is None else vertex_weights
    return build_shape_fitter(
        rig.neutral, rig.influences, rig.pivots, rig.frames, weights, moments=moments
    )


TRUE_POSES = np.array(
    [[0.15, -0.1, 0.05, 0.002, -0.001, 0.003],
     [-0.05, 0.2, 0.1, -0.002, 0.002, 0.0],
     [0.1, 0.0, -0.15, 0.001, 0.003, -0.002]]
)  # fmt: skip
WIDE = np.tile([np.radians(60.0)] * 3 + [0.02] * 3, 3)


def test_fit_recovers_known_poses() -> None:
    rig = small_rig()
    target = target_of(rig, TRUE_POSES)
    fitter = fitter_for(rig)
    fit = fitter.fit(0, target, np.eye(18), -WIDE, WIDE, np.zeros(18), iterations=20)
    assert isinstance(fit, ShapeFit)
    np.testing.assert_allclose(fit.parameters.reshape(3, 6), TRUE_POSES, atol=1e-6)
    assert fit.cost < 1e-14
    np.testing.assert_allclose(fit.reached, target, atol=1e-8)
    assert fit.reached.shape == target.shape
    np.testing.assert_allclose(fitter.reach(fit.parameters.reshape(3, 6)), fit.reached, atol=1e-15)


def test_fit_lowers_the_cost_from_any_start() -> None:
    rig = small_rig()
    target = target_of(rig, TRUE_POSES)
    fitter = fitter_for(rig)
    start = np.random.default_rng(61).uniform(-0.5, 0.5, 18) * WIDE
    initial_cost = fitter.cost(0, target, start.reshape(3, 6))
    one_step = fitter.fit(0, target, np.eye(18), -WIDE, WIDE, start, iterations=1)
    many = fitter.fit(0, target, np.eye(18), -WIDE, WIDE, start, iterations=30)
    assert one_step.cost < initial_cost
    assert many.cost <= one_step.cost
    assert many.cost < 1e-3 * initial_cost


def test_fit_respects_bounds_when_the_target_is_out_of_reach() -> None:
    rig = small_rig()
    poses = TRUE_POSES.copy()
    poses[0, 3] = 0.012  # 12 mm along point 0's local x ...
    target = target_of(rig, poses)
    upper = WIDE.copy()
    upper[3] = 0.005  # ... but it may only move 5 mm
    lower = -WIDE
    lower[9:12] = 0.0  # and point 1 may not rotate back
    fitter = fitter_for(rig)
    fit = fitter.fit(0, target, np.eye(18), lower, upper, np.full(18, 0.5) * WIDE, iterations=20)
    assert np.all(fit.parameters >= lower - 1e-12) and np.all(fit.parameters <= upper + 1e-12)
    assert fit.parameters[3] == pytest.approx(0.005)  # pressed against its bound
    unconstrained = fitter.fit(0, target, np.eye(18), -WIDE, WIDE, np.zeros(18), iterations=20)
    assert unconstrained.cost < 1e-14 < fit.cost
    # a bounded fit is at least as good as any other point inside the bounds
    rng = np.random.default_rng(62)
    for _ in range(20):
        other = np.clip(fit.parameters + rng.normal(scale=1e-3, size=18), lower, upper)
        assert fitter.cost(0, target, other.reshape(3, 6)) >= fit.cost - 1e-15


def test_fit_commands_through_an_actuation_mapping() -> None:
    rig = small_rig()
    # four actuators: two on point 0, one each on points 1 and 2; command -> pose is linear
    directions = np.array(
        [[0.0, 0.0, 0.0, 0.004, 0.002, 0.0],
         [0.3, 0.0, 0.0, 0.0, 0.0, 0.003],
         [0.0, 0.25, 0.1, 0.002, 0.0, 0.0],
         [0.0, 0.0, 0.0, 0.0, -0.003, 0.003]]
    )  # fmt: skip
    point_of = [0, 0, 1, 2]
    mapping = np.zeros((18, 4))
    for a, (j, d) in enumerate(zip(point_of, directions, strict=True)):
        mapping[6 * j : 6 * j + 6, a] = d
    commands = np.array([0.6, -0.4, 0.9, 0.3])
    target = target_of(rig, (mapping @ commands).reshape(3, 6))
    fitter = fitter_for(rig)
    lower, upper = -np.ones(4), np.ones(4)
    fit = fitter.fit(0, target, mapping, lower, upper, np.zeros(4), iterations=20)
    assert fit.parameters.shape == (4,)
    np.testing.assert_allclose(fit.parameters, commands, atol=1e-6)
    assert fit.cost < 1e-14
    # limits on the commands hold
    upper[2] = 0.5
    limited = fitter.fit(0, target, mapping, lower, upper, np.zeros(4), iterations=20)
    assert limited.parameters[2] == pytest.approx(0.5)
    assert np.all(limited.parameters <= upper + 1e-12) and np.all(
        limited.parameters >= lower - 1e-12
    )
    # the initial guess is clipped into the limits
    clipped = fitter.fit(0, target, mapping, lower, upper, np.full(4, 5.0), iterations=0)
    np.testing.assert_allclose(clipped.parameters, np.minimum(5.0, upper))


def test_fit_selects_each_shapes_vertex_weights() -> None:
    rig = small_rig()
    target = target_of(rig, TRUE_POSES)
    weights = np.ones((2, len(rig.neutral)))
    weights[1] = 4.0
    fitter = fitter_for(rig, shapes=2, vertex_weights=weights)
    start = np.zeros(18)
    cost_0 = fitter.cost(0, target, start.reshape(3, 6))
    assert fitter.cost(1, target, start.reshape(3, 6)) == pytest.approx(4.0 * cost_0)
    np.testing.assert_allclose(
        fitter.fit(1, target, np.eye(18), -WIDE, WIDE, start, iterations=20).parameters.reshape(3, 6),
        TRUE_POSES, atol=1e-6,
    )  # fmt: skip


def test_cost_counts_the_vertices_no_control_point_moves() -> None:
    rig = small_rig()
    target = target_of(rig, TRUE_POSES)
    target[0] = [0.0, 0.0, 0.002]  # an unweighted corner the target still moves
    fit = fitter_for(rig).fit(0, target, np.eye(18), -WIDE, WIDE, np.zeros(18), iterations=20)
    assert fit.cost == pytest.approx(np.sum((fit.reached - target) ** 2), rel=1e-9)
    assert fit.cost >= 0.002**2 * (1.0 - 1e-9)
    np.testing.assert_array_equal(fit.reached[0], 0.0)


def test_cost_weights_the_vertices_no_control_point_moves() -> None:
    rig = small_rig()
    target = target_of(rig, TRUE_POSES)
    target[0] = [0.0, 0.0, 0.002]
    weights = np.full((1, len(rig.neutral)), 0.5)
    fit = fitter_for(rig, vertex_weights=weights).fit(0, target, np.eye(18), -WIDE, WIDE,
                                                      np.zeros(18), iterations=20)  # fmt: skip
    expected = float(weights[0] @ np.sum((fit.reached - target) ** 2, axis=1))
    assert fit.cost == pytest.approx(expected, rel=1e-6)


def _coupled_problem():  # type: ignore[no-untyped-def]
    """Six shapes made by two servos; servo 0 moves points 0 and 1 together, servo 1 point 2."""
    rig = small_rig()
    true_mapping = np.zeros((18, 2))
    true_mapping[0:6, 0] = [0.1, 0.0, 0.05, 0.003, 0.0, 0.001]
    true_mapping[6:12, 0] = [0.0, -0.08, 0.0, 0.0, 0.002, -0.002]
    true_mapping[12:18, 1] = [0.0, 0.1, 0.0, 0.002, 0.0, 0.002]
    commands = np.random.default_rng(4).uniform(-1.0, 1.0, (6, 2))
    targets = np.stack([target_of(rig, (true_mapping @ c).reshape(3, 6)) for c in commands])
    return rig, true_mapping, commands, targets


def test_coupling_gains_point_at_the_missing_coupling() -> None:
    rig, true_mapping, commands, targets = _coupled_problem()
    start = true_mapping.copy()
    start[6:12, 0] = 0.0  # the optimiser does not know servo 0 also moves point 1
    fitter = fitter_for(rig, shapes=6)
    problem = build_direction_problem(fitter, targets, np.ones(6), start, commands)
    gains = coupling_gains(problem, commands, np.ones(18, dtype=bool))
    assert gains.shape == (3, 2) and np.all(gains >= -1e-18)
    assert int(np.argmax(gains[:, 0])) == 1, "servo 0 should also move point 1"
    assert gains[1, 0] == gains.max(), "no other entry promises as much"
    assert gains[1, 0] < problem.cost, "a first-order gain, not more than the whole cost"


def test_actuator_costs_weigh_each_shapes_cost_by_its_command() -> None:
    rig, true_mapping, commands, targets = _coupled_problem()
    start = true_mapping.copy()
    start[6:12, 0] = 0.0
    fitter = fitter_for(rig, shapes=6)
    problem = build_direction_problem(fitter, targets, np.ones(6), start, commands)
    assert problem.costs.shape == (6,) and problem.cost == pytest.approx(problem.costs.sum())
    shares = (commands / np.abs(commands).max(axis=0)) ** 2
    np.testing.assert_allclose(actuator_costs(problem, commands), problem.costs @ shares)
    # A servo driven in one shape only works on that shape's cost; an idle one on none.
    alone = np.zeros_like(commands)
    alone[2, 0] = -0.5
    np.testing.assert_allclose(actuator_costs(problem, alone), [problem.costs[2], 0.0])
    assert np.all(actuator_costs(problem, commands) <= problem.cost * (1 + 1e-12))


def test_refining_a_coupled_mapping_recovers_it() -> None:
    rig, true_mapping, commands, targets = _coupled_problem()
    fitter = fitter_for(rig, shapes=6)
    free = true_mapping != 0
    start = true_mapping * 0.7
    start[6:12, 0] = 0.0
    lower, upper = -1.5 * np.ones(2), 1.5 * np.ones(2)

    def refined(free_entries: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        mapping, shape_commands = start, 0.8 * commands
        for _ in range(6):
            problem = build_direction_problem(fitter, targets, np.ones(6), mapping, shape_commands)
            mapping, shape_commands, cost = refine_actuation(
                fitter, targets, np.ones(6), problem, mapping, shape_commands, lower, upper,
                free_entries,
            )  # fmt: skip
            assert cost <= problem.cost
            assert np.all(shape_commands >= lower) and np.all(shape_commands <= upper)
        return mapping, shape_commands, cost

    coupled, coupled_commands, cost = refined(free)
    # Mapping and commands are found up to each actuator's scale: compare the poses.
    np.testing.assert_allclose(coupled_commands @ coupled.T, commands @ true_mapping.T, atol=1e-6)
    assert cost < 1e-14
    uncoupled_free = free.copy()
    uncoupled_free[6:12, 0] = False
    uncoupled, _, floor = refined(uncoupled_free)
    assert not np.any(uncoupled[6:12, 0]), "entries that are not free stay where they were"
    assert floor > 1e6 * max(cost, 1e-24)


def test_refinement_keeps_a_start_it_cannot_improve() -> None:
    rig, true_mapping, commands, targets = _coupled_problem()
    fitter = fitter_for(rig, shapes=6)
    problem = build_direction_problem(fitter, targets, np.ones(6), true_mapping, commands)
    result = refine_actuation(
        fitter, targets, np.ones(6), problem, true_mapping, commands, -np.ones(2), np.ones(2),
        true_mapping != 0,
    )  # fmt: skip
    assert result.cost <= problem.cost
    np.testing.assert_allclose(
        result.commands @ result.mapping.T, commands @ true_mapping.T, atol=1e-9
    )


def test_refinement_needs_an_alternation() -> None:
    rig, true_mapping, commands, targets = _coupled_problem()
    fitter = fitter_for(rig, shapes=6)
    problem = build_direction_problem(fitter, targets, np.ones(6), true_mapping, commands)
    with pytest.raises(DesignError, match="alternations must be >= 1"):
        refine_actuation(
            fitter, targets, np.ones(6), problem, true_mapping, commands, -np.ones(2),
            np.ones(2), true_mapping != 0, alternations=0,
        )  # fmt: skip


def shared_slot_rig() -> Rig:
    """small_rig with one more slot per vertex, naming a control point a slot already names."""
    rig = small_rig(62)
    index = np.column_stack([rig.influences.index, np.full(len(rig.neutral), 1)])
    weight = np.column_stack([0.5 * rig.influences.weight, 0.5 * rig.influences.weight[:, 1]])
    weight[:, 1] *= 2.0
    return rig._replace(influences=Influences(index, weight, weight > 0))


@pytest.mark.parametrize("rig", [small_rig(), shared_slot_rig()], ids=["plain", "shared-slot"])
def test_moment_fits_equal_the_fits_on_every_vertex(rig: Rig) -> None:
    rng = np.random.default_rng(63)
    vertex_weights = rng.uniform(0.2, 2.0, size=(2, len(rig.neutral)))
    rows = fitter_for(rig, 2, vertex_weights, moments=False)
    moments = fitter_for(rig, 2, vertex_weights, moments=True)
    assert rows.features is None and moments.features is not None
    target = target_of(rig, TRUE_POSES) + rng.normal(scale=1e-4, size=rig.neutral.shape)
    poses = 0.5 * TRUE_POSES
    for a, b in zip(
        rows.linearise(1, target, poses), moments.linearise(1, target, poses), strict=True
    ):
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-14 * np.max(np.abs(a)))
    mapping = rng.normal(size=(18, 4))
    for fit_mapping, lower, upper in (
        (np.eye(18), -WIDE, WIDE),
        (mapping, -np.ones(4), np.ones(4)),
    ):
        initial = np.zeros(len(lower))
        a = rows.fit(1, target, fit_mapping, lower, upper, initial, iterations=6)
        b = moments.fit(1, target, fit_mapping, lower, upper, initial, iterations=6)
        np.testing.assert_allclose(b.parameters, a.parameters, rtol=1e-8, atol=1e-12)
        np.testing.assert_allclose(b.reached, a.reached, atol=1e-12)
        assert b.cost == pytest.approx(a.cost, rel=1e-9)
        assert np.all(b.reached[[0, 7, 48, 55]] == 0.0)  # the skull's vertices stay put


def test_fitters_use_the_moments_unless_told_to_fit_every_row() -> None:
    rig = small_rig()
    weights = np.ones((1, len(rig.neutral)))
    default = build_shape_fitter(rig.neutral, rig.influences, rig.pivots, rig.frames, weights)
    assert default.features is not None and len(default.jacobian_order) == 0
    rows = fitter_for(rig, moments=False)
    assert rows.features is None and len(rows.jacobian_order) > 0


def test_a_fits_moments_linearise_as_moments_computed_afresh() -> None:
    # The moments depend on the skinning, the vertex weights and the target, not the poses:
    # the fit's own moments give the linearisation it would compute, bit for bit.
    rig = small_rig()
    rng = np.random.default_rng(64)
    vertex_weights = rng.uniform(0.2, 2.0, size=(2, len(rig.neutral)))
    fitter = fitter_for(rig, 2, vertex_weights)
    target = target_of(rig, TRUE_POSES) + rng.normal(scale=1e-4, size=rig.neutral.shape)
    fit = fitter.fit(1, target, np.eye(18), -WIDE, WIDE, np.zeros(18), iterations=4)
    assert fit.moments is not None
    fresh = fitter.moments(1, target)
    for a, b in zip(fit.moments, fresh, strict=True):
        np.testing.assert_array_equal(a, b)
    poses = fit.parameters.reshape(3, 6)
    afresh = fitter.linearise(1, target, poses)
    for reused in (
        fitter.linearise(1, target, poses, fit.moments),
        fitter.linearise(1, target, poses, fit.moments, fit.reached),
    ):
        for a, b in zip(reused, afresh, strict=True):
            np.testing.assert_array_equal(a, b)
    with pytest.raises(
        DesignError, match=r"reached must be \(56, 3\), the full mesh, got \(52, 3\)"
    ):
        fitter.linearise(1, target, poses, fit.moments, fit.reached[fitter.active])
    # another shape's moments are another shape's: its vertex weights differ
    assert not np.array_equal(fitter.moments(0, target).second, fresh.second)


def test_the_row_form_has_no_moments() -> None:
    rig = small_rig()
    rows = fitter_for(rig, moments=False)
    target = target_of(rig, TRUE_POSES)
    assert rows.fit(0, target, np.eye(18), -WIDE, WIDE, np.zeros(18)).moments is None
    with pytest.raises(
        DesignError, match="moments exist only for a fitter built with moments=True"
    ):
        rows.moments(0, target)
    moments = fitter_for(rig).moments(0, target)
    with pytest.raises(
        DesignError, match="moments were given to a fitter built with moments=False"
    ):
        rows.linearise(0, target, TRUE_POSES, moments)


def _bounded_problem():  # type: ignore[no-untyped-def]
    """:func:`_coupled_problem` with its fitter, bounds where servo 0 (0.08 rad a unit command
    on point 1's ry) may turn point 1 only 0.04 rad, and a start mapping off the true one."""
    rig, true_mapping, commands, targets = _coupled_problem()
    fitter = fitter_for(rig, shapes=6)
    bounds = np.zeros((3, 6, 2))
    bounds[:, :3], bounds[:, 3:] = [-0.2, 0.2], [-0.01, 0.01]
    bounds[1, 1] = [-0.04, 0.04]
    start = true_mapping.copy()
    start[7, 0] = -0.02
    return true_mapping, commands, targets, fitter, bounds, start


def test_a_reach_held_refinement_fits_the_bounds_and_beats_shrinking_afterwards() -> None:
    # Servo 0 should turn point 1 by 0.08 rad a unit command, but point 1 may turn only 0.04:
    # refined without the bounds, the mapping overshoots them and the shrink into them (as the
    # design does after each refinement) takes back more than a step inside them would cost.
    true_mapping, commands, targets, fitter, bounds, start = _bounded_problem()
    lower, upper = -np.ones(2), np.ones(2)
    problem = build_direction_problem(fitter, targets, np.ones(6), start, commands)
    free = true_mapping != 0

    def refined_and_fitted(reach: ReachLimits | None) -> tuple[float, float, np.ndarray]:
        result = refine_actuation(
            fitter, targets, np.ones(6), problem, start, commands, lower, upper, free,
            reach=reach,
        )  # fmt: skip
        directions, low, high = normalise_directions(
            ActuatorDirections(np.array([0, 2]), result.mapping, result.commands)
        )
        fitted = fit_mapping_into_bounds(bounds, directions.mapping, low, high)
        poses = directions.commands @ fitted.T
        cost = sum(fitter.cost(b, targets[b], poses[b].reshape(3, 6)) for b in range(6))
        return result.cost, cost, reach_hull(directions.mapping, low, high)

    free_cost, free_shrunk, free_hull = refined_and_fitted(None)
    held_cost, held_shrunk, held_hull = refined_and_fitted(ReachLimits(bounds, LIMIT_HEADROOM))
    assert free_hull[1, 1, 0] < -0.06, "without the bounds the refinement overshoots them"
    assert np.all(held_hull[..., 0] >= bounds[..., 0] - 1e-8)
    assert np.all(held_hull[..., 1] <= bounds[..., 1] + 1e-8)
    assert held_cost < problem.cost and held_shrunk == pytest.approx(held_cost, rel=1e-6)
    assert free_cost < held_cost < free_shrunk, "the shrink costs more than holding the reach"


def test_a_halved_step_the_line_search_takes_fits_the_bounds() -> None:
    # From a mapping 10x the true one with commands at a tenth (inside the bounds), the step
    # ends inside them too, but the blend of the two ends is bilinear in the fraction: the
    # half step's reach would be 1.66x point 1's bound. Here the exact check refuses the full
    # step (and takes any other), and the half step returned must be shrunk into the bounds.
    true_mapping, commands, targets, fitter, bounds, start = _bounded_problem()
    start, commands = 10.0 * start, commands / 10.0
    problem = build_direction_problem(fitter, targets, np.ones(6), start, commands)

    class FullStepRefused:
        def __init__(self) -> None:
            self.pivots, self.calls = fitter.pivots, 0

        def cost(self, *args: object) -> float:
            self.calls += 1
            return np.inf if self.calls <= len(targets) else 0.0

    limits = ReachLimits(bounds, LIMIT_HEADROOM)
    result = refine_actuation(
        FullStepRefused(), targets, np.ones(6), problem, start, commands,  # type: ignore[arg-type]
        -np.ones(2), np.ones(2), true_mapping != 0, reach=limits,
    )  # fmt: skip
    assert result.cost == 0.0, "the half step was taken"
    hull = reach_hull(result.mapping, *command_limits(result.commands, LIMIT_HEADROOM))
    assert hull[1, 1, 0] == pytest.approx(-0.04, rel=1e-9), "shrunk onto the bound, not past it"
    assert np.all(hull[..., 0] >= bounds[..., 0] - 1e-12)
    assert np.all(hull[..., 1] <= bounds[..., 1] + 1e-12)
