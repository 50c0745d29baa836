"""IK: exact-FK objective, limits and rate limits, streaming == batch, blendshapes reached."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import InvalidChoiceError, RuntimeLayerError, SafetyError
from facekit.kinematics import skin_displacements
from facekit.runtime import RobotDecoder, Simulator, SkinModel, build_ik
from facekit.spec import load_spec
from facekit.spec.actuators import Coupling
from facekit.spec.transmissions import Transmissions


def _rotating_spec(spec):  # type: ignore[no-untyped-def]
    """tiny_spec whose handle also rotates, about two axes (the jaw rotates about one)."""
    actuators = list(spec.actuators)
    actuators[0] = dataclasses.replace(
        actuators[0], pose_per_unit=np.array([0.0, 0.2, 0.0, 0.004, 0.003, 0.0])
    )
    actuators[1] = dataclasses.replace(
        actuators[1], pose_per_unit=np.array([0.25, 0.0, 0.15, 0.0, 0.0, 0.002])
    )
    return _reaching(dataclasses.replace(spec, actuators=tuple(actuators)))


def _reaching(spec):  # type: ignore[no-untyped-def]
    """The spec with its blendshapes (and targets) the exact FK of its blendshape commands."""
    pivots, frames, _ = spec.control_point_arrays()
    poses = spec.poses_from_commands(spec.blendshape_commands)
    reached = skin_displacements(spec.neutral, spec.weights, pivots, frames, poses)
    return dataclasses.replace(spec, blendshapes=reached, target_blendshapes=reached)


def _coupled_spec(spec):  # type: ignore[no-untyped-def]
    """The rotating spec whose jaw servo also carries the handle (rotating it about a third axis)."""
    probe = _rotating_spec(spec)
    carried = Coupling("mouth_corner_left", np.array([0.0, 0.0, 0.2, 0.0, -0.003, 0.001]), 5.0)
    actuators = list(probe.actuators)
    actuators[2] = dataclasses.replace(actuators[2], couplings=(carried,))
    return _reaching(dataclasses.replace(probe, actuators=tuple(actuators)))


def _coefficients(spec, rng, frames: int, high: float = 1.0) -> np.ndarray:  # type: ignore[no-untyped-def]
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    for name in spec.blendshape_names:
        values[:, BLENDSHAPE_NAMES.index(name)] = rng.uniform(0, high, frames)
    return values


def _exact_objective(spec, ik, u_face, target) -> float:  # type: ignore[no-untyped-def]
    commands = np.zeros(len(spec.actuators))
    commands[ik.problem.face] = u_face
    pivots, frames, _ = spec.control_point_arrays()
    skin = skin_displacements(
        spec.neutral, spec.weights, pivots, frames, spec.poses_from_commands(commands)
    )
    weights = ik.problem.vertex_weights[:, None]
    return 0.5 * float(np.sum(weights * (skin - target) ** 2))


def test_a_coupled_servo_moves_both_its_points_exactly(tiny_spec) -> None:
    spec = _coupled_spec(tiny_spec)
    model = SkinModel.from_spec(spec)
    commands = np.zeros((1, len(spec.actuators)))
    commands[0, 2] = 0.7  # the jaw servo alone
    poses = spec.poses_from_commands(commands)[0]
    np.testing.assert_allclose(poses[0], 0.7 * spec.actuators[2].couplings[0].pose_per_unit)
    pivots, frames, _ = spec.control_point_arrays()
    exact = skin_displacements(spec.neutral, spec.weights, pivots, frames, poses[None])
    np.testing.assert_allclose(model.displacements(commands), exact, rtol=0, atol=1e-15)


def test_skin_model_is_exact_forward_kinematics(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    model = SkinModel.from_spec(spec)
    rng = np.random.default_rng(0)
    limits = spec.command_limits
    commands = rng.uniform(limits[:, 0], limits[:, 1], (20, len(limits)))
    pivots, frames, _ = spec.control_point_arrays()
    exact = skin_displacements(
        spec.neutral, spec.weights, pivots, frames, spec.poses_from_commands(commands)
    )
    np.testing.assert_allclose(model.displacements(commands), exact, rtol=0, atol=1e-15)
    # the linear part alone is off by the rotations' second-order terms: bounded, not zero
    linear = (commands @ model.linear.T).reshape(exact.shape)
    error = np.abs(linear - exact).max()
    jaw_reach = 0.08 * np.radians(20.0)  # pivot distance x largest jaw angle
    assert 1e-5 < error < jaw_reach**2 / 0.08


def test_newton_gradient_matches_exact_fk_finite_differences(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    ik = build_ik(spec, region_weights={"jaw": 2.0})
    assert ik.problem.axis_rates.shape == (1, 3) and ik.problem.rotation_maps.shape == (1, 3, 3)
    rng = np.random.default_rng(1)
    coefficients = _coefficients(spec, rng, 1)
    terms = ik._coefficient_terms(coefficients)
    target = RobotDecoder(spec).decode(coefficients[0])
    lam = ik.problem.regularisation
    face = ik.problem.face
    limits = spec.command_limits[face]
    u = rng.uniform(limits[:, 0], limits[:, 1])

    def full(x: np.ndarray) -> float:
        diff = x - terms.reference[0]
        return _exact_objective(spec, ik, x, target) + 0.5 * lam * float(diff @ diff)

    value, g = ik._evaluate(u[None], terms)  # g: the Newton QP's linear term, gradient - H u
    gradient = g[0] + u @ ik.problem.hessian
    step = 1e-6
    numeric = np.array(
        [(full(u + step * e) - full(u - step * e)) / (2 * step) for e in np.eye(len(u))]
    )
    np.testing.assert_allclose(gradient, numeric, rtol=1e-6, atol=1e-12)
    # the objective differs from the exact one by a constant only
    other = rng.uniform(limits[:, 0], limits[:, 1])
    other_value, _ = ik._evaluate(other[None], terms)
    assert other_value[0] - value[0] == pytest.approx(full(other) - full(u), rel=1e-9, abs=1e-15)


@pytest.mark.parametrize("solver", ["active-set", "bvls"])
def test_solution_is_optimal_for_exact_fk(tiny_spec, solver) -> None:
    spec = _rotating_spec(tiny_spec)
    ik = build_ik(spec, rate_limit=False, solver=solver)
    coefficients = _coefficients(spec, np.random.default_rng(2), 8)
    commands = ik.solve_batch(coefficients)
    decoder = RobotDecoder(spec)
    face = ik.problem.face
    bounds = spec.command_limits[face]
    for k in range(len(coefficients)):
        target = decoder.decode(coefficients[k])
        ours = _exact_objective(spec, ik, commands[k, face], target)
        best = minimize(
            lambda x, y=target: _exact_objective(spec, ik, x, y),
            np.clip(np.zeros(len(face)), bounds[:, 0], bounds[:, 1]),
            method="L-BFGS-B",
            bounds=bounds,
            options={"ftol": 1e-16, "gtol": 1e-14},
        )
        assert ours <= best.fun + 1e-10  # never worse than a general solver from neutral


def test_active_set_and_bvls_agree(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    coefficients = _coefficients(spec, np.random.default_rng(3), 50)
    fast = build_ik(spec, rate_limit=False).solve_batch(coefficients)
    slow = build_ik(spec, rate_limit=False, solver="bvls").solve_batch(coefficients)
    np.testing.assert_allclose(fast, slow, atol=1e-4)


@pytest.mark.parametrize("kind", ["translating", "rotating", "coupled"])
def test_every_blendshape_is_reached_through_ik_and_fk(tiny_spec, kind) -> None:
    spec = {"translating": lambda s: s, "rotating": _rotating_spec, "coupled": _coupled_spec}[kind](
        tiny_spec
    )
    ik = build_ik(spec)
    hold = math.ceil(0.5 * spec.control_rate_hz)
    for b, name in enumerate(spec.blendshape_names):
        values = np.zeros((hold, len(BLENDSHAPE_NAMES)))
        values[:, BLENDSHAPE_NAMES.index(name)] = 1.0
        ik.reset()
        skin = Simulator(spec, dynamics=True).run(ik.solve_batch(values)).skin
        rms = np.sqrt(np.mean(np.sum((skin[-1] - spec.blendshapes[b]) ** 2, axis=1)))
        assert rms < 0.1e-3, name


def test_streaming_equals_batch_and_respects_rate_limits(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    # a slow servo model makes the rate limit bind
    spec = dataclasses.replace(
        spec, servo_model=dataclasses.replace(spec.servo_model, seconds_per_60deg=2.0)
    )
    rng = np.random.default_rng(5)
    coefficients = _coefficients(spec, rng, 60)
    coefficients[20:25] = 0.0  # jumps in and out of neutral
    stream = build_ik(spec)
    streamed = np.array([stream.solve(c) for c in coefficients])
    batch = build_ik(spec)
    batched = batch.solve_batch(coefficients)
    # the same frames to within the solver's tolerance (a step moving the skin < 10 um RMS)
    np.testing.assert_allclose(batched, streamed, atol=1e-3)
    model = SkinModel.from_spec(spec)
    assert np.abs(model.displacements(batched) - model.displacements(streamed)).max() < 20e-6
    assert batch.statistics.rate_limited_frames > 0
    transmissions = Transmissions.from_spec(spec)
    previous = np.vstack([np.zeros(len(spec.actuators)), streamed[:-1]])
    low, high = transmissions.rate_bounds(previous)
    assert np.all(streamed >= low - 1e-12) and np.all(streamed <= high + 1e-12)


def test_commands_stay_inside_limits_for_extreme_coefficients(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    limits = spec.command_limits
    ik = build_ik(spec, rate_limit=False)
    rng = np.random.default_rng(6)
    extremes = rng.choice([0.0, 1.0], size=(64, len(BLENDSHAPE_NAMES)))
    for commands in (ik.solve_batch(extremes), ik.solve_targets(rng.normal(0, 0.05, (5, 100, 3)))):
        assert np.all(commands >= limits[:, 0]) and np.all(commands <= limits[:, 1])


def test_solve_targets_recovers_reachable_skin(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    limits = spec.command_limits
    rng = np.random.default_rng(7)
    ik = build_ik(spec, rate_limit=False)
    model = SkinModel.from_spec(spec)
    for _ in range(5):
        commands = rng.uniform(limits[:, 0], limits[:, 1]) * 0.8
        commands[spec.neck_actuator_indices] = 0.0
        target = model.displacements(commands[None])[0]
        solved = ik.solve_targets(target)
        skin = model.displacements(solved[None])[0]
        assert np.sqrt(np.mean(np.sum((skin - target) ** 2, axis=1))) < 1e-6


def test_neck_follows_head_pose_only(tiny_spec) -> None:
    ik = build_ik(tiny_spec, rate_limit=False)
    neck = tiny_spec.neck_actuator_indices
    coefficients = np.zeros(len(BLENDSHAPE_NAMES))
    assert np.all(ik.solve(coefficients)[neck] == 0.0)
    yaw = np.radians(15.0)  # neck.yaw turns 30 deg about y per unit command
    assert ik.solve(coefficients, head_pose=np.array([yaw, 0.0, 0.0]))[neck][0] == pytest.approx(
        0.5
    )
    extreme = ik.solve(coefficients, head_pose=np.array([3.0, 0.0, 0.0]))
    assert extreme[neck][0] == pytest.approx(1.0)
    with pytest.raises(RuntimeLayerError, match="head_pose"):
        ik.solve(coefficients, head_pose=np.array([np.nan, 0.0, 0.0]))


def test_bad_input_is_refused_before_solving(tiny_spec) -> None:
    ik = build_ik(tiny_spec)
    frame = np.zeros(len(BLENDSHAPE_NAMES))
    frame[0] = np.nan
    with pytest.raises(SafetyError, match="eyeBlinkLeft"):
        ik.solve(frame)
    frame[0] = 1.5  # beyond the overshoot band: refused (the one value rule)
    with pytest.raises(SafetyError, match=r"eyeBlinkLeft = 1.5 at frame 1 .*outside \[-0.1, 1.4\]"):
        ik.solve_batch(np.vstack([np.zeros(51), frame]))
    assert ik.statistics.frames == 0 and np.all(ik.previous == 0.0)
    with pytest.raises(RuntimeLayerError, match="51"):
        ik.solve(np.zeros(50))
    with pytest.raises(RuntimeLayerError, match="solve_batch"):
        ik.solve(np.zeros((2, 51)))
    with pytest.raises(RuntimeLayerError, match="skin targets"):
        ik.solve_targets(np.zeros((99, 3)))
    with pytest.raises(RuntimeLayerError, match="NaN"):
        ik.solve_targets(np.full((100, 3), np.nan))


def test_build_errors(tiny_spec) -> None:
    with pytest.raises(InvalidChoiceError, match="IK solver"):
        build_ik(tiny_spec, solver="magic")
    with pytest.raises(InvalidChoiceError, match="region"):
        build_ik(tiny_spec, region_weights={"forehead": 1.0})
    with pytest.raises(RuntimeLayerError, match="region_weights"):
        build_ik(tiny_spec, region_weights={"mouth": -1.0})
    with pytest.raises(RuntimeLayerError, match="positive weight"):
        build_ik(tiny_spec, region_weights={"mouth": 0.0, "jaw": 0.0})
    with pytest.raises(RuntimeLayerError, match="regularisation"):
        build_ik(tiny_spec, regularisation=0.0)


def test_without_rotations_one_step_is_exact(tiny_spec) -> None:
    actuators = list(tiny_spec.actuators)
    actuators[2] = dataclasses.replace(
        actuators[2], pose_per_unit=np.array([0.0, 0.0, 0.0, 0.0, -0.002, 0.001])
    )
    probe = dataclasses.replace(tiny_spec, actuators=tuple(actuators))
    pivots, frames, _ = probe.control_point_arrays()
    poses = probe.poses_from_commands(probe.blendshape_commands)
    reached = skin_displacements(probe.neutral, probe.weights, pivots, frames, poses)
    spec = dataclasses.replace(probe, blendshapes=reached, target_blendshapes=reached)
    ik = build_ik(spec, rate_limit=False)
    assert ik.problem.rotation_gram.shape == (0, 0)
    coefficients = _coefficients(spec, np.random.default_rng(8), 20)
    commands = ik.solve_batch(coefficients)
    assert ik.statistics.newton_steps == 1
    exact = build_ik(spec, rate_limit=False, solver="bvls").solve_batch(coefficients)
    np.testing.assert_allclose(commands, exact, atol=1e-8)


DESIGNS = sorted((Path(__file__).resolve().parents[1] / "designs").glob("*/robot.yaml"))


@pytest.mark.parametrize(
    "design", [p.parent for p in DESIGNS], ids=[p.parent.name for p in DESIGNS]
)
def test_committed_designs_reach_every_blendshape(design: Path) -> None:
    spec = load_spec(design)
    ik = build_ik(spec)
    hold = math.ceil(0.5 * spec.control_rate_hz)
    for b, name in enumerate(spec.blendshape_names):
        values = np.zeros((hold, len(BLENDSHAPE_NAMES)))
        values[:, BLENDSHAPE_NAMES.index(name)] = 1.0
        ik.reset()
        skin = Simulator(spec, dynamics=True).run(ik.solve_batch(values)).skin
        rms = np.sqrt(np.mean(np.sum((skin[-1] - spec.blendshapes[b]) ** 2, axis=1)))
        assert rms < 0.1e-3, f"{design.name}: {name} reached to {rms * 1e3:.3f} mm RMS"


def test_adversarial_targets_stream_inside_limits_and_rates(tiny_spec) -> None:
    spec = _rotating_spec(tiny_spec)
    ik = build_ik(spec)
    transmissions = Transmissions.from_spec(spec)
    limits = spec.command_limits
    rng = np.random.default_rng(9)
    previous = np.zeros(len(spec.actuators))
    for k in range(60):
        scale = [1e-4, 1e-2, 1.0, 100.0][k % 4]
        if k % 3 == 0:
            commands = ik.solve_targets(rng.normal(0, scale, (100, 3)))
        else:
            commands = ik.solve(rng.choice([0.0, 1.0], len(BLENDSHAPE_NAMES)))
        low, high = transmissions.rate_bounds(previous)
        assert np.all(commands >= limits[:, 0]) and np.all(commands <= limits[:, 1])
        assert np.all(commands >= low - 1e-12) and np.all(commands <= high + 1e-12)
        previous = commands
