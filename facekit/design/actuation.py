"""Actuation topology: the servos each control point needs, derived from the poses it takes.

For every control point the poses it takes across the blendshapes are analysed in the metric of
the skin they move (a control point's pose direction matters by how far it moves its skin):
weighted principal components of the poses are candidate actuator directions, and a greedy
allocation hands the actuator budget to the components that capture the most skin motion,
every control point getting at least one. A component becomes a servo whose command ``u``
moves the control point by ``u * pose_per_unit``; its command limits span the projections of
the blendshapes' poses (one-sided where the poses are, as a tendon that only pulls). The
transmission is sized so that the servo crosses the whole range within the paper's 40 ms
(servo 0.12 s / 60 deg: 20 deg of travel). Jaw servos drive the jaw's ball-joint linkage; three
neck servos (yaw, pitch, roll) complete the head as in the paper.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import DesignError
from ..tolerances import RANGE_CROSSING_TIME_S, SERVO_SECONDS_PER_60_DEG
from .actuators import CHANNELS_PER_BOARD, Actuator, ServoCalibration, ServoChannel
from .control_points import ControlPoint
from .influences import Influences, skin_jacobian_from_influences

FloatArray = NDArray[np.float64]

#: Neck servos of the paper's head: name, rotation axis in the face's frame, range [deg].
NECK_AXES: tuple[tuple[str, tuple[float, float, float], float], ...] = (
    ("neck.yaw", (0.0, 1.0, 0.0), 45.0),
    ("neck.pitch", (1.0, 0.0, 0.0), 25.0),
    ("neck.roll", (0.0, 0.0, 1.0), 20.0),
)
#: Headroom of command limits beyond the largest pose a blendshape needs [-].
LIMIT_HEADROOM = 1.1
#: A component capturing less than this fraction of its control point's skin motion gets no
#: servo even if budget is left [-].
MIN_ENERGY_FRACTION = 1e-3
#: Servo pulse calibration defaults: a standard 180-degree hobby servo.
PULSE_RANGE_US = (500.0, 2500.0)
SERVO_ANGLE_RANGE_DEG = 180.0
#: Margin of the calibrated pulse limits around the pulses the command limits need [us].
PULSE_MARGIN_US = 5.0


class ActuationTopology(NamedTuple):
    """The derived actuators and the commands that reproduce the given poses."""

    actuators: tuple[Actuator, ...]  # face and jaw first, then the neck
    commands: FloatArray  # (B, A) commands of each blendshape (neck 0)


def servo_travel_deg(
    seconds_per_60deg: float = SERVO_SECONDS_PER_60_DEG, crossing_s: float = RANGE_CROSSING_TIME_S
) -> float:
    """Servo rotation [deg] that fits in the range-crossing time at the servo's speed."""
    return 60.0 * crossing_s / seconds_per_60deg


def skin_metrics(
    neutral: FloatArray,
    influences: Influences,
    pivots: FloatArray,
    frames: FloatArray,
    vertex_weights: FloatArray,
) -> FloatArray:
    """(J, 6, 6): for each control point, skin motion squared per pose change, at neutral.

    ``dq^T G_j dq`` is the vertex-weighted sum of squared skin displacements that a small pose
    change ``dq`` of control point ``j`` alone causes.
    """
    num_points = len(pivots)
    jacobian = skin_jacobian_from_influences(
        neutral, influences, pivots, frames, np.zeros((num_points, 6))
    )
    weighted = jacobian * vertex_weights[:, None, None, None]
    metric = np.zeros((num_points, 6, 6))
    for k in range(influences.num_slots):
        blocks = np.einsum("uap,uaq->upq", weighted[:, :, k], jacobian[:, :, k])
        np.add.at(metric, influences.index[:, k], blocks)
    return metric


def _calibration(
    half_range_deg: float, lower: float, upper: float, direction: int
) -> ServoCalibration:
    """Pulse limits just around what the command limits need, at the servo's own us/deg."""
    per_degree = (PULSE_RANGE_US[1] - PULSE_RANGE_US[0]) / SERVO_ANGLE_RANGE_DEG
    neutral = 0.5 * (PULSE_RANGE_US[0] + PULSE_RANGE_US[1])
    ends = sorted(neutral + direction * per_degree * half_range_deg * np.array([lower, upper]))
    minimum = float(np.floor(ends[0] - PULSE_MARGIN_US))
    maximum = float(np.ceil(ends[1] + PULSE_MARGIN_US))
    return ServoCalibration(
        min_pulse_us=minimum,
        max_pulse_us=maximum,
        neutral_pulse_us=neutral,
        direction=direction,
        # The rotation between the calibrated limits, so that us/deg stays the servo's own.
        angle_range_deg=(maximum - minimum) / per_degree,
    )


class ActuatorDirections(NamedTuple):
    """Actuators as arrays, while the optimiser still changes them."""

    point_index: NDArray[np.int64]  # (A,) control point each actuator drives
    pose_per_unit: FloatArray  # (A, 6) local pose at command +1 [rad, m]
    commands: FloatArray  # (B, A) commands of each blendshape, within [-1, 1]


def normalise_directions(
    directions: ActuatorDirections,
) -> tuple[ActuatorDirections, FloatArray, FloatArray]:
    """Scale each actuator so its blendshapes' commands peak at ``1 / LIMIT_HEADROOM``.

    Returns:
        The rescaled directions, and the command limits (A,) lower and (A,) upper that span
        the commands with headroom (one-sided where every command has the same sign).
    """
    peak = np.max(np.abs(directions.commands), axis=0)
    peak = np.where(peak > 0, peak, 1.0 / LIMIT_HEADROOM)
    scale = peak * LIMIT_HEADROOM
    commands = directions.commands / scale
    pose_per_unit = directions.pose_per_unit * scale[:, None]
    lower = np.minimum(0.0, commands.min(axis=0) * LIMIT_HEADROOM)
    upper = np.maximum(0.0, commands.max(axis=0) * LIMIT_HEADROOM)
    idle = upper - lower < 1e-6
    lower[idle], upper[idle] = -1.0, 1.0
    return ActuatorDirections(directions.point_index, pose_per_unit, commands), lower, upper


def derive_directions(
    points: Sequence[ControlPoint],
    poses: FloatArray,
    metrics: FloatArray,
    shape_weights: FloatArray,
    face_budget: int,
) -> ActuatorDirections:
    """Allocate ``face_budget`` actuators to control points and choose their directions.

    Args:
        points: (J,) control points.
        poses: (B, J, 6) local poses [rad, m] per blendshape.
        metrics: (J, 6, 6) from :func:`skin_metrics`.
        shape_weights: (B,) importance of each blendshape.
        face_budget: actuators for the control points (not the neck); >= J.
    """
    num_points = len(points)
    if face_budget < num_points:
        raise DesignError(
            f"{face_budget} actuators cannot drive {num_points} control points; each needs one"
        )
    components: list[
        tuple[FloatArray, FloatArray]
    ] = []  # per point: directions (6, r), energies (r,)
    for j in range(num_points):
        metric = metrics[j] + 1e-12 * max(np.trace(metrics[j]), 1e-30) * np.eye(6)
        bounds = points[j].pose_bounds
        pinned = bounds[:, 1] <= bounds[:, 0]
        metric[pinned] = 0.0
        metric[:, pinned] = 0.0
        metric[pinned, pinned] = 1.0
        root = np.linalg.cholesky(metric)  # metric = root root^T
        samples = poses[:, j] * shape_weights[:, None]
        _, singular, vt = np.linalg.svd(samples @ root, full_matrices=False)
        directions = np.linalg.solve(root.T, vt.T)  # pose-space directions, columns
        directions[pinned] = 0.0
        components.append((directions, singular**2))
    allocation = np.ones(num_points, dtype=int)
    total_energy = np.array([max(float(e.sum()), 1e-30) for _, e in components])
    # Mirror twins (``*_left*`` / ``*_right*``) get their servos together, so a symmetric face
    # gets a symmetric robot.
    names = [p.name for p in points]
    groups: list[list[int]] = []
    seen: set[int] = set()
    for j, name in enumerate(names):
        if j in seen:
            continue
        if "_left" in name:
            twin_name = name.replace("_left", "_right")
        else:
            twin_name = name.replace("_right", "_left")
        twin = names.index(twin_name) if twin_name != name and twin_name in names else -1
        members = [j] if twin < 0 or twin in seen else [j, twin]
        seen.update(members)
        groups.append(members)
    remaining = face_budget - num_points

    def next_energy(j: int) -> float:
        energies = components[j][1]
        return float(energies[allocation[j]]) if allocation[j] < len(energies) else -1.0

    while remaining > 0:
        best, best_gain, chosen = -1, 0.0, []
        for g, members in enumerate(groups):
            if len(members) > remaining:
                # One servo left for a pair: it goes to the pair's stronger side.
                members = [max(members, key=next_energy)]
            if any(allocation[j] >= len(components[j][1]) for j in members):
                continue
            gain = sum(float(components[j][1][allocation[j]]) for j in members) / len(members)
            threshold = MIN_ENERGY_FRACTION * max(total_energy[j] for j in members)
            if gain > threshold and gain > best_gain:
                best, best_gain, chosen = g, gain, members
        if best < 0:
            break
        for j in chosen:
            allocation[j] += 1
        remaining -= len(chosen)
    point_index, pose_per_unit, columns = [], [], []
    for j in range(num_points):
        basis = components[j][0][:, : allocation[j]]
        gram = basis.T @ metrics[j] @ basis + 1e-15 * np.eye(allocation[j])
        coefficients = np.linalg.solve(gram, basis.T @ metrics[j] @ poses[:, j].T).T  # (B, r)
        for r in range(allocation[j]):
            point_index.append(j)
            pose_per_unit.append(basis[:, r])
            columns.append(coefficients[:, r])
    return ActuatorDirections(
        np.array(point_index), np.array(pose_per_unit), np.column_stack(columns)
    )


def directions_matrix(num_points: int, directions: ActuatorDirections) -> FloatArray:
    """(6J, A) local poses per unit command of array-form actuators."""
    matrix = np.zeros((6 * num_points, len(directions.point_index)))
    for a, j in enumerate(directions.point_index):
        matrix[6 * j : 6 * j + 6, a] = directions.pose_per_unit[a]
    return matrix


def build_actuators(
    points: Sequence[ControlPoint],
    directions: ActuatorDirections,
    lower: FloatArray,
    upper: FloatArray,
    neck: bool = True,
    seconds_per_60deg: float = SERVO_SECONDS_PER_60_DEG,
) -> ActuationTopology:
    """Servos, transmissions, channels and calibration for array-form actuators (+ the neck)."""
    travel = servo_travel_deg(seconds_per_60deg)
    actuators: list[Actuator] = []
    counts: dict[int, int] = {}
    for a, j in enumerate(directions.point_index):
        point = points[j]
        r = counts.get(int(j), 0)
        counts[int(j)] = r + 1
        half_range = travel / (upper[a] - lower[a])
        pose = directions.pose_per_unit[a]
        joint = point.kind == "joint"
        lever_mm = (
            20.0
            if joint
            else max(float(np.linalg.norm(pose[3:])) * 1e3 / np.sin(np.radians(half_range)), 1.0)
        )
        actuators.append(
            Actuator(
                name=f"{point.name}.a{r}",
                module="jaw" if point.group == "jaw" else "face",
                control_point=point.name,
                pose_per_unit=pose,
                lower=float(lower[a]),
                upper=float(upper[a]),
                transmission="linkage" if joint else "rocker",
                lever_mm=float(lever_mm),
                half_range_deg=float(half_range),
                channel=ServoChannel(a // CHANNELS_PER_BOARD, a % CHANNELS_PER_BOARD),
                calibration=_calibration(
                    half_range, float(lower[a]), float(upper[a]), 1 if a % 2 == 0 else -1
                ),
            )
        )
    columns = [directions.commands[:, a] for a in range(len(actuators))]
    if neck:
        for name, axis, range_deg in NECK_AXES:
            index = len(actuators)
            pose = np.concatenate([np.radians(range_deg) * np.asarray(axis), np.zeros(3)])
            actuators.append(
                Actuator(
                    name=name,
                    module="neck",
                    control_point="",
                    pose_per_unit=pose,
                    lower=-1.0,
                    upper=1.0,
                    transmission="linkage",
                    lever_mm=20.0,
                    half_range_deg=range_deg,
                    channel=ServoChannel(index // CHANNELS_PER_BOARD, index % CHANNELS_PER_BOARD),
                    calibration=_calibration(range_deg, -1.0, 1.0, 1),
                )
            )
            columns.append(np.zeros(len(directions.commands)))
    return ActuationTopology(tuple(actuators), np.column_stack(columns))


def actuation_matrix(points: Sequence[ControlPoint], actuators: Sequence[Actuator]) -> FloatArray:
    """(6J, A_face): local poses per unit command, for the actuators that drive control points."""
    index = {p.name: j for j, p in enumerate(points)}
    face = [a for a in actuators if a.module != "neck"]
    matrix = np.zeros((6 * len(points), len(face)))
    for column, actuator in enumerate(face):
        j = index[actuator.control_point]
        matrix[6 * j : 6 * j + 6, column] = actuator.pose_per_unit
    return matrix
