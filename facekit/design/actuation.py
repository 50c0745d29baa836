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
from ..kinematics import sparse_skin_jacobian
from ..spec.actuators import Actuator, Coupling
from ..spec.control_points import ControlPoint
from ..spec.servo import ServoCalibration, ServoChannel
from ..tolerances import BASIS_RIDGE, METRIC_RIDGE, RANGE_CROSSING_TIME_S, SERVO_SECONDS_PER_60_DEG
from .influences import Influences
from .reach import command_limits

FloatArray = NDArray[np.float64]

#: Neck servos of the paper's head: name, rotation axis in the face's frame, range [deg].
NECK_AXES: tuple[tuple[str, tuple[float, float, float], float], ...] = (
    ("neck.yaw", (0.0, 1.0, 0.0), 45.0),
    ("neck.pitch", (1.0, 0.0, 0.0), 25.0),
    ("neck.roll", (0.0, 0.0, 1.0), 20.0),
)
#: The groups whose control points an actuator of each group may be coupled to: tendons on
#: one horn reach the same or a neighbouring part of the face (the brow pulls the nose's root
#: down, the cheek pushes the lower lid up); the jaw carries mouth handles.
COUPLED_GROUPS: dict[str, tuple[str, ...]] = {
    "brow": ("brow", "eyelid", "nose"),
    "eyelid": ("eyelid", "brow", "cheek"),
    "eyeball": ("eyeball",),
    "nose": ("nose", "cheek", "mouth"),
    "cheek": ("cheek", "nose", "mouth", "eyelid"),
    "mouth": ("mouth", "jaw", "cheek", "nose"),
    "jaw": ("jaw", "mouth", "cheek"),
}
#: Headroom of command limits beyond the largest pose a blendshape needs [-].
LIMIT_HEADROOM = 1.1
#: A component capturing less than this fraction of its control point's skin motion gets no
#: servo even if budget is left [-].
MIN_ENERGY_FRACTION = 1e-3
#: Servos a control point of a group gets before the rest of the budget is shared out (where
#: its poses need that many directions and the budget allows).
MIN_SERVOS_BY_GROUP: dict[str, int] = {"eyeball": 2}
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
    jacobian = sparse_skin_jacobian(
        neutral, influences.index, influences.weight, pivots, frames, np.zeros((num_points, 6))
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

    point_index: NDArray[np.int64]  # (A,) control point each actuator is mounted for
    mapping: FloatArray  # (6J, A) local poses of all control points at command +1 [rad, m]
    commands: FloatArray  # (B, A) commands of each blendshape, within [-1, 1]

    def own_entries(self) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Index arrays (A, 6) of each actuator's own control point's rows in :attr:`mapping`."""
        rows = 6 * self.point_index[:, None] + np.arange(6)
        return rows, np.broadcast_to(np.arange(len(self.point_index))[:, None], rows.shape)

    def own_poses(self) -> FloatArray:
        """(A, 6) each actuator's pose per unit command of its own control point."""
        return self.mapping[self.own_entries()]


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
    mapping = directions.mapping * scale[None, :]
    lower, upper = command_limits(commands, LIMIT_HEADROOM)
    return ActuatorDirections(directions.point_index, mapping, commands), lower, upper


def loss_shares(
    displacements: FloatArray,
    vertex_weights: FloatArray,
    influences: Influences,
    num_points: int,
) -> FloatArray:
    """(B, J): the share of each blendshape's loss that lies on each control point's skin.

    A vertex's weighted squared target displacement is split among the control points by its
    skinning weights, so a shape's shares sum to the skinned part of its loss (at most 1).

    Args:
        displacements: (B, U, 3) blendshape targets [m].
        vertex_weights: (B, U) loss weight per vertex and blendshape.
        influences: the skinning (U, K).
        num_points: J, the number of control points.
    """
    num_shapes, num_vertices = vertex_weights.shape
    if displacements.shape != (num_shapes, num_vertices, 3):
        raise DesignError(
            f"displacements must be (B, U, 3) = ({num_shapes}, {num_vertices}, 3) to match "
            f"the vertex weights; got {displacements.shape}"
        )
    if influences.index.shape[0] != num_vertices:
        raise DesignError(
            f"influences cover {influences.index.shape[0]} vertices; the shapes move {num_vertices}"
        )
    loss = vertex_weights * np.sum(displacements**2, axis=2)  # (B, U)
    total = np.maximum(loss.sum(axis=1, keepdims=True), 1e-300)
    return np.asarray((loss @ influences.dense(num_points)) / total)


def derive_directions(
    points: Sequence[ControlPoint],
    poses: FloatArray,
    metrics: FloatArray,
    shape_weights: FloatArray,
    face_budget: int,
    shares: FloatArray | None = None,
    allow_shared: bool = True,
) -> ActuatorDirections:
    """Allocate ``face_budget`` actuators to control points and choose their directions.

    Mirror twins (``*_left*`` / ``*_right*``) get their servos together. Where one servo is
    left for the pairs, it drives a pair's two twins together (one servo with a tendon to
    each, the twin's as a coupling in the mapping), along the pair's principal direction of
    what their own servos leave, so a symmetric face keeps a symmetric robot; it goes there
    when that captures more skin motion than any unpaired control point's next direction.

    Args:
        points: (J,) control points.
        poses: (B, J, 6) local poses [rad, m] per blendshape.
        metrics: (J, 6, 6) from :func:`skin_metrics`.
        shape_weights: (B,) importance of each blendshape.
        face_budget: actuators for the control points (not the neck); >= J.
        shares: (B, J) from :func:`loss_shares`, or None: each shape's pose counts in a
            control point's principal components by the share of the shape's loss on that
            point's skin (its energy scales by the share), so a point's directions follow the
            shapes it is there to make, not the incidental motion other shapes' fits give it.
        allow_shared: whether one servo may drive both twins of a pair (a servo moving two
            control points, so only where couplings are allowed: ``max_couplings > 0``);
            False: a servo left for a pair goes to the pair's stronger side alone.
    """
    num_points = len(points)
    if face_budget < num_points:
        raise DesignError(
            f"{face_budget} actuators cannot drive {num_points} control points; each needs one"
        )
    if shares is not None and shares.shape != poses.shape[:2]:
        raise DesignError(
            f"shares must be (B, J) = {poses.shape[:2]}, one per blendshape and control "
            f"point; got {shares.shape}"
        )
    components: list[
        tuple[FloatArray, FloatArray]
    ] = []  # per point: directions (6, r), energies (r,)
    # Per point, in its skin metric's root space: the samples the directions decompose, and
    # the samples the energies measure (the same without shares).
    decomposed: list[FloatArray] = []
    measured: list[FloatArray] = []
    roots: list[FloatArray] = []
    for j in range(num_points):
        metric = metrics[j] + METRIC_RIDGE * max(np.trace(metrics[j]), 1e-30) * np.eye(6)
        bounds = points[j].pose_bounds
        pinned = bounds[:, 1] <= bounds[:, 0]
        metric[pinned] = 0.0
        metric[:, pinned] = 0.0
        metric[pinned, pinned] = 1.0
        root = np.linalg.cholesky(metric)  # metric = root root^T
        samples = poses[:, j] * shape_weights[:, None]
        rooted = samples @ root  # the samples in the metric's root space
        _, singular, vt = np.linalg.svd(rooted, full_matrices=False)
        owned = rooted
        if shares is not None:
            owned = (samples * np.sqrt(shares[:, j])[:, None]) @ root
            vt = np.linalg.svd(owned, full_matrices=False)[2]
        directions = np.linalg.solve(root.T, vt.T)  # pose-space directions, columns
        directions[pinned] = 0.0
        components.append((directions, singular**2))
        roots.append(root)
        measured.append(rooted)
        decomposed.append(owned)
    # An eyeball gazes about two axes whatever the energies say: its look shapes are small
    # beside the mouth's, but one servo per eye cannot look both up and sideways.
    allocation = np.array(
        [
            min(
                MIN_SERVOS_BY_GROUP.get(p.group, 1),
                max(1, int(np.sum(e > MIN_ENERGY_FRACTION * e.sum()))),
            )
            for p, (_, e) in zip(points, components, strict=True)
        ]
    )
    if allocation.sum() > face_budget:
        allocation[:] = 1
    total_energy = np.array([max(float(e.sum()), 1e-30) for _, e in components])
    # Mirror twins (``*_left*`` / ``*_right*``) get their servos together, so a symmetric face
    # gets a symmetric robot.
    twins = _mirror_index(points)
    groups: list[list[int]] = []
    seen: set[int] = set()
    for j in range(num_points):
        if j in seen:
            continue
        twin = int(twins[j])
        members = [j] if twin == j or twin in seen else [j, twin]
        seen.update(members)
        groups.append(members)
    remaining = face_budget - int(allocation.sum())

    def next_energy(j: int) -> float:
        energies = components[j][1]
        return float(energies[allocation[j]]) if allocation[j] < len(energies) else -1.0

    def own_span(j: int) -> FloatArray:
        """(6, r) orthonormal root-space basis of point j's allocated directions."""
        return np.linalg.qr(roots[j].T @ components[j][0][:, : allocation[j]])[0]

    shared: tuple[int, int, FloatArray] | None = None  # twins and their joint direction
    while remaining > 0:
        best, best_gain, chosen, together = -1, 0.0, [], None
        for g, members in enumerate(groups):
            if len(members) > remaining and not allow_shared:
                # One servo left for a pair, none may drive two points: the stronger side.
                members = [max(members, key=next_energy)]
            if any(allocation[j] >= len(components[j][1]) for j in members):
                continue
            threshold = MIN_ENERGY_FRACTION * max(total_energy[j] for j in members)
            direction = None
            if len(members) > remaining:
                # One servo left for a pair: it drives both twins.
                gain, direction = _shared_component(
                    [decomposed[j] for j in members], [measured[j] for j in members],
                    [own_span(j) for j in members],
                )  # fmt: skip
            else:
                gain = sum(float(components[j][1][allocation[j]]) for j in members) / len(members)
            if gain > threshold and gain > best_gain:
                best, best_gain, chosen, together = g, gain, members, direction
        if best < 0:
            break
        if together is not None:
            shared = (chosen[0], chosen[1], together)
            break
        for j in chosen:
            allocation[j] += 1
        remaining -= len(chosen)
    point_index: list[int] = []
    columns: list[FloatArray] = []
    left_over: dict[int, FloatArray] = {}  # (B, 6) poses each point's own servos leave
    mapping = np.zeros((6 * num_points, face_budget))
    for j in range(num_points):
        basis = components[j][0][:, : allocation[j]]
        gram = basis.T @ metrics[j] @ basis + BASIS_RIDGE * np.eye(allocation[j])
        coefficients = np.linalg.solve(gram, basis.T @ metrics[j] @ poses[:, j].T).T  # (B, r)
        left_over[j] = poses[:, j] - coefficients @ basis.T
        for r in range(allocation[j]):
            mapping[6 * j : 6 * j + 6, len(point_index)] = basis[:, r]
            point_index.append(j)
            columns.append(coefficients[:, r])
    if shared is not None:
        # The shared servo sits on the first twin; its commands project what both twins' own
        # servos leave onto its direction, in their skin metrics.
        column = len(point_index)
        projected, norm = np.zeros(len(poses)), 0.0
        for i, j in enumerate(shared[:2]):
            half = np.linalg.solve(roots[j].T, shared[2][6 * i : 6 * i + 6])
            half[points[j].pose_bounds[:, 1] <= points[j].pose_bounds[:, 0]] = 0.0
            mapping[6 * j : 6 * j + 6, column] = half
            projected += left_over[j] @ metrics[j] @ half
            norm += float(half @ metrics[j] @ half)
        point_index.append(shared[0])
        columns.append(projected / max(norm, 1e-300))
    return ActuatorDirections(
        np.array(point_index), mapping[:, : len(point_index)], np.column_stack(columns)
    )


def _shared_component(
    decomposed: Sequence[FloatArray], measured: Sequence[FloatArray], spans: Sequence[FloatArray]
) -> tuple[float, FloatArray]:
    """The principal direction of what two twins' own servos leave, taken together.

    Args:
        decomposed: per twin, (B, 6) samples the directions come from (root space).
        measured: per twin, (B, 6) samples the energies measure (root space).
        spans: per twin, (6, r) orthonormal basis of its allocated directions (root space).

    Returns:
        The allocation's energy: the principal energy of what the twins' own servos leave of
        the measured samples, as every other candidate's next direction is scored (with loss
        shares the direction follows the decomposed samples, and the skin motion it captures of
        the measured ones may be less), and the (12,) direction, the first twin's six entries
        first.
    """
    left = [s - s @ q @ q.T for s, q in zip(decomposed, spans, strict=True)]
    direction = np.linalg.svd(np.hstack(left), full_matrices=False)[2][0]
    left_measured = [s - s @ q @ q.T for s, q in zip(measured, spans, strict=True)]
    energy = float(np.linalg.svd(np.hstack(left_measured), compute_uv=False)[0] ** 2)
    return energy, direction


def coupling_candidates(
    points: Sequence[ControlPoint], point_index: NDArray[np.int64]
) -> NDArray[np.bool_]:
    """(J, A): the control points each actuator may also move, by :data:`COUPLED_GROUPS`.

    A coupling is a second tendon on the servo's horn or a handle carried by the jaw, so it
    reaches only control points of the same or a neighbouring group, never the actuator's own.
    """
    allowed = np.zeros((len(points), len(point_index)), dtype=bool)
    for a, own in enumerate(point_index):
        neighbours = COUPLED_GROUPS[points[own].group]
        for j, point in enumerate(points):
            allowed[j, a] = j != own and point.group in neighbours
    return allowed


def _mirror_index(points: Sequence[ControlPoint]) -> NDArray[np.int64]:
    """(J,) each control point's mirror twin (``*_left*`` <-> ``*_right*``), or itself."""
    names = [p.name for p in points]
    twins = []
    for j, name in enumerate(names):
        if "_left" in name:
            swapped = name.replace("_left", "_right")
        else:
            swapped = name.replace("_right", "_left")
        twins.append(names.index(swapped) if swapped in names else j)
    return np.array(twins, dtype=np.int64)


def choose_couplings(
    points: Sequence[ControlPoint],
    point_index: NDArray[np.int64],
    gains: FloatArray,
    max_couplings: int,
    min_gain: float | FloatArray,
    existing: NDArray[np.bool_] | None = None,
) -> NDArray[np.bool_]:
    """(J, A): the control points each actuator couples to, by expected cost reduction.

    Each actuator keeps its ``existing`` couplings and takes, up to ``max_couplings`` in all,
    those of its :func:`coupling_candidates` with the largest gain above ``min_gain``.
    Mirror-twin actuators (same rank on twin control points) choose mirrored couplings by their
    summed gains, so a symmetric face gets a symmetric robot.

    Args:
        points: (J,) control points.
        point_index: (A,) each actuator's own control point.
        gains: (J, A) first-order cost reduction of coupling actuator a to point j.
        max_couplings: couplings per actuator.
        min_gain: smallest gain worth a coupling, for every actuator or (A,) for each (twins
            take the smaller of theirs).
        existing: (J, A) couplings chosen before (default: none).
    """
    allowed = coupling_candidates(points, point_index)
    thresholds = np.asarray(min_gain, dtype=np.float64)
    if thresholds.ndim == 0:
        thresholds = np.full(len(point_index), float(thresholds))
    if thresholds.shape != (len(point_index),):
        raise DesignError(
            f"min_gain must be one number or one per actuator ({len(point_index)}), "
            f"got shape {thresholds.shape}"
        )
    chosen = np.zeros_like(allowed) if existing is None else existing & allowed
    allowed &= ~chosen
    twin_point = _mirror_index(points)
    rank = np.zeros(len(point_index), dtype=np.int64)
    for a in range(len(point_index)):
        rank[a] = int(np.sum(point_index[:a] == point_index[a]))
    done: set[int] = set()
    for a in range(len(point_index)):
        if a in done:
            continue
        partners = np.nonzero((point_index == twin_point[point_index[a]]) & (rank == rank[a]))[0]
        twin = int(partners[0]) if len(partners) and int(partners[0]) != a else -1
        threshold = float(thresholds[a]) if twin < 0 else float(min(thresholds[[a, twin]]))
        score = np.where(allowed[:, a], gains[:, a], -np.inf)
        if twin >= 0:
            score = score + np.where(allowed[twin_point, twin], gains[twin_point, twin], -np.inf)
            score = score / 2
        slots = max_couplings - int(chosen[:, a].sum())
        if twin >= 0:
            slots = min(slots, max_couplings - int(chosen[:, twin].sum()))
        order = [j for j in np.argsort(score)[::-1][: max(slots, 0)] if score[j] > threshold]
        for j in order:
            chosen[j, a] = True
            if twin >= 0:
                chosen[twin_point[j], twin] = True
        done.update([a, twin])
    return chosen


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
    own_poses = directions.own_poses()
    for a, j in enumerate(directions.point_index):
        point = points[j]
        r = counts.get(int(j), 0)
        counts[int(j)] = r + 1
        half_range = travel / (upper[a] - lower[a])
        pose = own_poses[a]
        joint = point.kind == "joint"
        lever_mm = 20.0 if joint else _tendon_lever_mm(pose, half_range)
        couplings = tuple(
            Coupling(
                points[k].name,
                directions.mapping[6 * k : 6 * k + 6, a],
                _tendon_lever_mm(directions.mapping[6 * k : 6 * k + 6, a], half_range),
            )
            for k in range(len(points))
            if k != j and np.any(directions.mapping[6 * k : 6 * k + 6, a])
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
                channel=ServoChannel.from_index(a),
                calibration=_calibration(
                    half_range, float(lower[a]), float(upper[a]), 1 if a % 2 == 0 else -1
                ),
                couplings=couplings,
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
                    channel=ServoChannel.from_index(index),
                    calibration=_calibration(range_deg, -1.0, 1.0, 1),
                )
            )
            columns.append(np.zeros(len(directions.commands)))
    return ActuationTopology(tuple(actuators), np.column_stack(columns))


def _tendon_lever_mm(pose: FloatArray, half_range_deg: float) -> float:
    """Rocker arm [mm] that pulls a tendon by the pose's translation at the servo's half range."""
    return max(float(np.linalg.norm(pose[3:])) * 1e3 / np.sin(np.radians(half_range_deg)), 1.0)
