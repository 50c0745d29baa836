"""Actuation topology: allocation, directions, limits, transmissions and calibration."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.actuation import (
    NECK_AXES,
    PULSE_RANGE_US,
    SERVO_ANGLE_RANGE_DEG,
    ActuatorDirections,
    _shared_component,
    build_actuators,
    choose_couplings,
    coupling_candidates,
    derive_directions,
    loss_shares,
    normalise_directions,
    servo_travel_deg,
)
from facekit.design.influences import Influences
from facekit.design.reach import fit_mapping_into_bounds, reach_hull
from facekit.errors import DesignError
from facekit.spec.control_points import ControlPoint


def _points() -> tuple[ControlPoint, ...]:
    bounds_mm = np.full((3, 2), [-20.0, 20.0])
    bounds_deg = np.full((3, 2), [-30.0, 30.0])
    return (
        ControlPoint(
            "mouth_left_0", "mouth", "skin", np.zeros(3), np.eye(3), bounds_mm, bounds_deg, 0
        ),
        ControlPoint(
            "mouth_right_0", "mouth", "skin", np.ones(3) * 0.01, np.eye(3), bounds_mm, bounds_deg, 1
        ),
        ControlPoint(
            "jaw", "jaw", "joint", np.array([0, -0.03, -0.04]), np.eye(3), bounds_mm, bounds_deg
        ),
    )


def _poses(rng: np.random.Generator) -> np.ndarray:
    # The handles move along x and (less) y; the jaw rotates about x only.
    poses = np.zeros((20, 3, 6))
    poses[:, 0, 3] = rng.uniform(0, 0.01, 20)
    poses[:, 0, 4] = rng.uniform(-0.002, 0.002, 20)
    poses[:, 1, 3] = -poses[:, 0, 3]
    poses[:, 1, 4] = poses[:, 0, 4]
    poses[:, 2, 0] = rng.uniform(0, 0.4, 20)
    return poses


def test_allocation_gives_every_point_one_and_keeps_twins_together() -> None:
    rng = np.random.default_rng(0)
    metrics = np.stack([np.eye(6)] * 3)
    directions = derive_directions(_points(), _poses(rng), metrics, np.ones(20), face_budget=5)
    counts = np.bincount(directions.point_index, minlength=3)
    assert counts.tolist() == [2, 2, 1], "the second servo goes to both mirror twins"
    jaw = directions.own_poses()[directions.point_index == 2][0]
    assert abs(jaw[0]) > 0.99 * np.linalg.norm(jaw), "the jaw's servo is its hinge rotation"


def test_an_odd_servo_left_for_a_pair_drives_both_twins() -> None:
    # Four servos for two mirror twins and the jaw: one is left after each point's first, and
    # the jaw needs no second (it only hinges). It drives both twins along what their own
    # servos leave (y, the same on both), not the stronger side alone.
    rng = np.random.default_rng(0)
    metrics = np.stack([np.eye(6)] * 3)
    directions = derive_directions(_points(), _poses(rng), metrics, np.ones(20), face_budget=4)
    assert np.bincount(directions.point_index, minlength=3).tolist() == [2, 1, 1]
    shared = directions.mapping[:, 3].reshape(3, 6)
    assert np.all(shared[2] == 0), "the jaw's rows are untouched"
    for twin in (0, 1):
        assert abs(shared[twin, 4]) > 0.99 * np.linalg.norm(shared[twin]), "along y"
    assert shared[0, 4] == pytest.approx(shared[1, 4]), "both twins alike: a symmetric robot"
    own = directions.own_poses()
    assert abs(own[0, 3]) > 0.99 * np.linalg.norm(own[0]) and abs(
        own[1, 3]
    ) > 0.99 * np.linalg.norm(own[1])
    # In the spec the second twin is a coupling of the shared servo.
    directions, lower, upper = normalise_directions(directions)
    servo = build_actuators(_points(), directions, lower, upper, neck=False).actuators[3]
    assert servo.control_point == "mouth_left_0"
    assert [c.control_point for c in servo.couplings] == ["mouth_right_0"]


def test_without_couplings_the_odd_servo_goes_to_the_stronger_twin_alone() -> None:
    # max_couplings=0 means one control point per servo: the servo left for the pair is not
    # shared; it goes to the twin whose next direction captures more.
    rng = np.random.default_rng(0)
    metrics = np.stack([np.eye(6)] * 3)
    poses = _poses(rng)
    poses[:, 1, 4] *= 0.5  # the left twin's second direction (y) is the stronger
    directions = derive_directions(
        _points(), poses, metrics, np.ones(20), face_budget=4, allow_shared=False
    )
    assert np.bincount(directions.point_index, minlength=3).tolist() == [2, 1, 1]
    blocks = np.abs(directions.mapping).reshape(3, 6, -1).sum(axis=1)  # (J, servos)
    assert np.all((blocks > 0).sum(axis=0) == 1), "every servo moves one control point"


def test_the_shared_candidate_is_scored_by_its_principal_energy() -> None:
    # With loss shares the direction comes from other samples than the energy: the score is
    # still the principal energy of what is left of the measured samples, as for every other
    # candidate, not what the decomposed samples' direction happens to capture.
    rng = np.random.default_rng(1)
    measured = [rng.normal(size=(20, 6)) for _ in range(2)]
    decomposed = [m * np.array([1.0, 1.0, 0.1, 0.1, 0.1, 0.1]) for m in measured]
    spans = [np.eye(6)[:, :1]] * 2
    energy, direction = _shared_component(decomposed, measured, spans)
    left = np.hstack([m - m @ q @ q.T for m, q in zip(measured, spans, strict=True)])
    # the leftover's principal energy: the largest eigenvalue of its Gram matrix
    assert energy == pytest.approx(np.linalg.eigvalsh(left.T @ left)[-1])
    assert direction.shape == (12,)
    assert energy > np.sum((left @ direction) ** 2), "more than the weighted direction captures"


def test_too_small_budget() -> None:
    with pytest.raises(DesignError, match="each needs one"):
        derive_directions(
            _points(), np.zeros((4, 3, 6)), np.stack([np.eye(6)] * 3), np.ones(4), face_budget=2
        )


def _influences() -> Influences:
    # Vertex 0 is the first handle's alone, vertex 1 is split between the handles, vertex 2 is
    # the jaw's.
    return Influences(
        np.array([[0, 0], [0, 1], [2, 0]]),
        np.array([[1.0, 0.0], [0.5, 0.5], [1.0, 0.0]]),
        np.zeros((3, 2), dtype=bool),
    )


def test_loss_shares_split_each_shape_by_the_skinning() -> None:
    displacements = np.zeros((2, 3, 3))
    displacements[0, 0, 0] = 0.002  # shape 0 moves vertex 0 only
    displacements[1, 1, 1] = 0.001  # shape 1 moves the shared vertex and the jaw's
    displacements[1, 2, 2] = 0.001
    weights = np.ones((2, 3))
    weights[1, 2] = 3.0
    shares = loss_shares(displacements, weights, _influences(), 3)
    np.testing.assert_allclose(shares, [[1.0, 0.0, 0.0], [0.125, 0.125, 0.75]])
    # A shape that moves nothing owns nothing, without dividing by zero.
    np.testing.assert_allclose(loss_shares(np.zeros((1, 3, 3)), weights[:1], _influences(), 3), 0)


def test_loss_shares_refuse_mismatched_shapes() -> None:
    with pytest.raises(DesignError, match=r"displacements must be \(B, U, 3\)"):
        loss_shares(np.zeros((2, 4, 3)), np.ones((2, 3)), _influences(), 3)
    with pytest.raises(DesignError, match="influences cover 3 vertices; the shapes move 4"):
        loss_shares(np.zeros((2, 4, 3)), np.ones((2, 4)), _influences(), 3)


def test_shares_turn_a_handles_direction_to_the_shapes_on_its_skin() -> None:
    # The first handle's own shapes move it along y; other shapes' fits move it further along x
    # but their loss lies elsewhere. One servo each: without shares it follows x, with them y.
    poses = np.zeros((20, 3, 6))
    poses[:10, 0, 4] = 0.004
    poses[10:, 0, 3] = 0.006
    poses[:, 1, 3] = 0.003
    poses[:, 2, 0] = 0.2
    shares = np.ones((20, 3))
    shares[10:, 0] = 0.01
    metrics = np.stack([np.eye(6)] * 3)
    plain = derive_directions(_points(), poses, metrics, np.ones(20), 3).own_poses()[0]
    owned = derive_directions(_points(), poses, metrics, np.ones(20), 3, shares).own_poses()[0]
    assert abs(plain[3]) > 0.99 * np.linalg.norm(plain)
    assert abs(owned[4]) > 0.99 * np.linalg.norm(owned)
    with pytest.raises(DesignError, match=r"shares must be \(B, J\) = \(20, 3\)"):
        derive_directions(_points(), poses, metrics, np.ones(20), 3, shares[:, :2])


def test_normalised_commands_fit_their_limits_with_headroom() -> None:
    rng = np.random.default_rng(1)
    raw = ActuatorDirections(
        np.array([0, 1]),
        rng.normal(size=(12, 2)),
        np.column_stack([rng.uniform(0, 3, 9), rng.uniform(-2, 5, 9)]),
    )
    directions, lower, upper = normalise_directions(raw)
    assert lower[0] == 0.0, "all-positive commands give a one-sided (tendon) actuator"
    assert lower[1] < 0 < upper[1]
    assert np.all(directions.commands >= lower) and np.all(directions.commands <= upper)
    assert np.all(np.maximum(-lower, upper) <= 1.0 + 1e-12)
    # The poses themselves are unchanged by the rescaling.
    np.testing.assert_allclose(
        directions.commands @ directions.mapping.T, raw.commands @ raw.mapping.T
    )


def test_built_servos_cross_their_range_in_40_ms_and_pulse_inside_calibration() -> None:
    rng = np.random.default_rng(2)
    directions, lower, upper = normalise_directions(
        derive_directions(_points(), _poses(rng), np.stack([np.eye(6)] * 3), np.ones(20), 5)
    )
    topology = build_actuators(_points(), directions, lower, upper, neck=True)
    assert [a.module for a in topology.actuators].count("neck") == len(NECK_AXES)
    assert topology.commands.shape == (20, len(topology.actuators))
    per_degree = (PULSE_RANGE_US[1] - PULSE_RANGE_US[0]) / SERVO_ANGLE_RANGE_DEG
    for actuator in topology.actuators:
        calibration = actuator.calibration
        assert calibration.microseconds_per_degree == pytest.approx(per_degree), (
            "calibration keeps the servo's us/deg"
        )
        for command in (actuator.lower, actuator.upper, -5.0, 5.0):
            assert (
                calibration.min_pulse_us
                <= float(actuator.pulse_us(command))
                <= calibration.max_pulse_us
            )
        if actuator.module != "neck":
            travel = float(
                actuator.servo_angle_deg(actuator.upper) - actuator.servo_angle_deg(actuator.lower)
            )
            assert 0.99 * servo_travel_deg() <= travel <= servo_travel_deg() + 1e-9
            assert travel * 0.12 / 60.0 <= 0.040 + 1e-12
            # The full command range really turns the servo by that much.
            span = float(actuator.pulse_us(actuator.upper) - actuator.pulse_us(actuator.lower))
            assert abs(span) == pytest.approx(travel * per_degree)


def test_mapping_shrinks_into_bounds() -> None:
    mapping = np.array([[0, 0, 0, 0.02, 0, 0], [0, 0, 0, 0.01, 0.01, 0]]).T
    lower, upper = np.array([-1.0, 0.0]), np.array([1.0, 1.0])
    hull = reach_hull(mapping, lower, upper)
    np.testing.assert_allclose(hull[0, 3], [-0.02, 0.03])
    bounds = np.zeros((1, 6, 2))
    bounds[0, :, 0], bounds[0, :, 1] = -0.01, 0.015
    scaled = fit_mapping_into_bounds(bounds, mapping, lower, upper)
    shrunk = reach_hull(scaled, lower, upper)
    assert np.all(shrunk[..., 0] >= bounds[..., 0] - 1e-12) and np.all(
        shrunk[..., 1] <= bounds[..., 1] + 1e-12
    )
    # Component x overshoots on both sides (factor 0.5); y (0.01 of 0.015) fits as it was.
    np.testing.assert_allclose(scaled[3], 0.5 * mapping[3])
    np.testing.assert_allclose(scaled[4], mapping[4])


def test_only_the_overshooting_component_of_a_coupled_actuator_shrinks() -> None:
    # Actuator 0 moves point 0 within its bounds and point 1 twice as far as point 1 allows.
    mapping = np.zeros((12, 2))
    mapping[3, 0], mapping[9, 0] = 0.01, 0.04
    mapping[10, 1] = 0.01
    bounds = np.zeros((2, 6, 2))
    bounds[..., 0], bounds[..., 1] = -0.02, 0.02
    scaled = fit_mapping_into_bounds(bounds, mapping, np.array([-1.0, -1.0]), np.ones(2))
    assert scaled[3, 0] == pytest.approx(0.01), "point 0 keeps its full motion"
    assert scaled[9, 0] == pytest.approx(0.02)
    assert scaled[10, 1] == pytest.approx(0.01)


def test_coupling_candidates_follow_neighbouring_groups() -> None:
    points = _points()
    # Actuators 0, 1 on the mouth handles, 2 on the jaw.
    allowed = coupling_candidates(points, np.array([0, 1, 2]))
    assert allowed.tolist() == [[False, True, True], [True, False, True], [True, True, False]]
    eyelid = ControlPoint(
        "eyelid_left_0", "eyelid", "skin", np.zeros(3), np.eye(3), np.zeros((3, 2)),
        np.zeros((3, 2)), 2,
    )  # fmt: skip
    allowed = coupling_candidates((*points, eyelid), np.array([0, 3]))
    assert not allowed[3, 0] and not allowed[0, 1], "an eyelid servo never pulls the mouth"


def test_chosen_couplings_are_mirrored_and_capped() -> None:
    points = _points()
    point_index = np.array([0, 1, 2])
    gains = np.zeros((3, 3))
    gains[2, 0], gains[2, 1] = 5.0, 3.0  # both mouth servos would gain from moving the jaw
    gains[1, 0], gains[0, 1] = 1.0, 0.5  # ... and a little from the other mouth handle
    gains[0, 2], gains[1, 2] = 4.0, 0.0  # the jaw from its left handle only
    chosen = choose_couplings(points, point_index, gains, max_couplings=1, min_gain=0.1)
    assert chosen[:, 0].tolist() == [False, False, True]
    assert chosen[:, 1].tolist() == [False, False, True], "the twin mirrors the jaw coupling"
    assert chosen[:, 2].tolist() == [True, False, False]
    none = choose_couplings(points, point_index, gains, max_couplings=2, min_gain=10.0)
    assert not none.any(), "no coupling promises enough"


def test_each_actuator_may_have_its_own_least_gain() -> None:
    points = _points()
    point_index = np.array([0, 1, 2])
    gains = np.zeros((3, 3))
    gains[2, 0], gains[2, 1] = 5.0, 3.0
    gains[0, 2] = 4.0
    # The jaw servo's own shapes cost little: a gain of 4 is worth a coupling there only.
    thresholds = np.array([10.0, 10.0, 1.0])
    chosen = choose_couplings(points, point_index, gains, max_couplings=1, min_gain=thresholds)
    assert chosen.tolist() == [[False, False, True], [False, False, False], [False] * 3]
    # Twins choose together, by the smaller of their two thresholds (mirrored pair 0/1).
    twins = choose_couplings(points, point_index, gains, 1, np.array([10.0, 2.0, 100.0]))
    assert twins[2, 0] and twins[2, 1] and not twins[:, 2].any()
    with pytest.raises(DesignError, match=r"one per actuator \(3\), got shape \(2,\)"):
        choose_couplings(points, point_index, gains, 1, np.array([1.0, 2.0]))


def test_built_actuators_carry_their_couplings() -> None:
    rng = np.random.default_rng(3)
    directions, lower, upper = normalise_directions(
        derive_directions(_points(), _poses(rng), np.stack([np.eye(6)] * 3), np.ones(20), 3)
    )
    mapping = directions.mapping.copy()
    mapping[6 * 2, 0] = 0.05  # the left handle's servo also turns the jaw
    topology = build_actuators(
        _points(), directions._replace(mapping=mapping), lower, upper, neck=False
    )
    first = topology.actuators[0]
    assert [c.control_point for c in first.couplings] == ["jaw"]
    np.testing.assert_allclose(first.couplings[0].pose_per_unit, mapping[12:18, 0])
    assert all(not a.couplings for a in topology.actuators[1:])


def test_an_eyeball_gets_two_servos_however_small_its_motion() -> None:
    rng = np.random.default_rng(5)
    eye = ControlPoint(
        "eyeball_left", "eyeball", "joint", np.array([0.03, 0.03, 0.0]), np.eye(3),
        np.zeros((3, 2)), np.full((3, 2), [-30.0, 30.0]),
    )  # fmt: skip
    points = (*_points(), eye)
    poses = np.zeros((20, 4, 6))
    poses[:, :3] = _poses(rng)
    poses[:10, 3, 0] = rng.uniform(-0.01, 0.01, 10)  # tiny look up / down ...
    poses[10:, 3, 1] = rng.uniform(-0.01, 0.01, 10)  # ... and left / right
    metrics = np.stack([np.eye(6)] * 4)
    directions = derive_directions(points, poses, metrics, np.ones(20), face_budget=6)
    counts = np.bincount(directions.point_index, minlength=4)
    assert counts[3] == 2, "one servo per eye cannot look both up and sideways"
    assert counts.sum() == 6
