"""The design optimiser: control points, skinning weights and actuators for a face rig.

Alternating convex blocks, as skinning-decomposition methods (SSDR, Dem Bones) do:

1. place control points under the per-group budget (designer-fixed ones kept),
2. fit every blendshape's control-point poses inside their B6DOF bounds (bounded
   Gauss-Newton on exact FK), then solve the skinning weights (one convex QP); repeat,
3. derive the actuation topology from those poses (:mod:`facekit.design.actuation`),
4. fit every blendshape's actuator commands inside their limits, then refine the servos'
   directions and the weights; repeat, regions behind their goal weighing more each round,
5. the reached blendshapes are the exact FK of the final commands.

The loss is the paper's: squared vertex error plus ``mouth_weight`` times the mouth vertices'
squared error, each blendshape scaled by its own size (floored) so small shapes count too and
balanced across regions; skin a shape leaves still weighs less next to the skin it moves and as
much far from it. Deterministic for a given rig, options and layout.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..arkit import REGIONS, region_of
from ..errors import DesignError, require_choice
from ..kinematics import skin_displacements
from ..rig.face_rig import FaceRig
from ..spec.control_points import (
    MAX_ROTATION_DEG,
    MAX_TRANSLATION_MM,
    ControlPoint,
    stack_control_points,
)
from ..spec.model import RobotSpec
from ..threads import one_blas_thread
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .actuation import (
    NECK_AXES,
    ActuatorDirections,
    build_actuators,
    choose_couplings,
    derive_directions,
    normalise_directions,
    skin_metrics,
)
from .influences import Influences
from .layout import Layout
from .placement import place_control_points, validate_budget
from .pose_fit import (
    build_direction_problem,
    build_shape_fitter,
    coupling_gains,
    refine_actuation,
)
from .skinning import WEIGHT_SOLVERS, build_influences, solve_weights
from .validation import MotionSpaceReport, motion_space_report

FloatArray = NDArray[np.float64]
Progress = Callable[[str], None]


@dataclass(frozen=True)
class DesignOptions:
    """Settings of the design optimiser.

    Attributes:
        budget: control points per group (default: the paper's 21).
        max_actuators: servo budget including the 3-servo neck (paper: 31).
        neck: include the 3-servo neck.
        max_couplings: further control points one actuator may move (0: each servo moves
            one control point, as in the paper).
        max_influences: K, control points per vertex.
        smoothness: weight smoothness relative to the data term.
        mouth_weight: w_m, extra weight of mouth vertices (paper: 1).
        shape_floor_mm: blendshapes are weighted by 1 / max(their RMS, this) [mm].
        unmoved_weight: weight of the vertices a blendshape moves by less than
            :data:`MOVED_VERTEX_THRESHOLD` in that blendshape's loss, for the blendshape of
            least loss weight (the largest); see :func:`still_skin_weights` [-].
        unmoved_floor: the least such weight any blendshape gets (at most ``unmoved_weight``) [-].
        far_skin_mm: (start, end) distances from the nearest vertex a blendshape moves over which
            the weight of the skin it leaves still rises from the weights above to 1, the moving
            skin's; see :func:`far_skin_ramp` [mm].
        region_emphasis: region -> extra loss weight of its blendshapes (regions not named: 1;
            None: :data:`REGION_EMPHASIS`); see :func:`blendshape_loss_weights` [-].
        region_goal: median relative error per region that the command rounds steer toward:
            a region above it gets more loss weight for the next round (see
            :func:`raise_region_emphasis`); None keeps the weights fixed [-].
        pose_rounds: alternations of pose fit and weights before actuation.
        command_rounds: alternations of command fit and weights after actuation.
        gauss_newton_steps: Gauss-Newton steps per blendshape fit.
        weight_solver: QP solver for the weights, one of :data:`WEIGHT_SOLVERS`.
        seed: placement seed.
        workers: processes fitting blendshapes in parallel (default: up to 2 on Linux).
    """

    budget: Mapping[str, int] | None = None
    max_actuators: int = 31
    neck: bool = True
    max_couplings: int = 6
    max_influences: int = 6
    smoothness: float = 0.005
    mouth_weight: float = 1.0
    shape_floor_mm: float = 8.0
    unmoved_weight: float = 1.0
    unmoved_floor: float = 0.05
    far_skin_mm: tuple[float, float] = (15.0, 30.0)
    region_emphasis: Mapping[str, float] | None = None
    region_goal: float | None = 0.2
    pose_rounds: int = 3
    command_rounds: int = 5
    gauss_newton_steps: int = 3
    weight_solver: str = "clarabel"
    seed: int = 0
    workers: int | None = None

    def resolved_workers(self) -> int:
        """Processes for the blendshape fits: ``workers``, or up to 2 where the OS forks."""
        if self.workers is not None:
            return self.workers
        if sys.platform != "linux" or "fork" not in multiprocessing.get_all_start_methods():
            return 1
        return max(1, min(2, os.cpu_count() or 1))

    @classmethod
    def draft(cls, **changes: object) -> DesignOptions:
        """Quick settings for iterating on a layout: one pose round, three command rounds, fewer steps.

        The second and third command rounds refine the servos' directions and add couplings;
        with two, a single-servo handle of the default face (a cheek, serving the puff and
        the squints) still kept the one direction its largest shapes ask for: cheek median
        relative 0.97 (three rounds: 0.06, 9 s).
        """
        settings: dict[str, object] = {
            "pose_rounds": 1,
            "command_rounds": 3,
            "gauss_newton_steps": 2,
        }
        settings.update(changes)
        return cls(**settings)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        if self.budget is not None:
            validate_budget(self.budget)
        require_choice("weight solver", self.weight_solver, WEIGHT_SOLVERS)
        for region, factor in (self.region_emphasis or {}).items():
            require_choice("region_emphasis region", region, REGIONS)
            if not (isinstance(factor, int | float) and np.isfinite(factor) and factor > 0):
                raise DesignError(f"region_emphasis[{region!r}] must be > 0, got {factor}")
        try:
            far = tuple(float(distance) for distance in self.far_skin_mm)
        except (TypeError, ValueError):
            far = ()
        if len(far) == 2:
            object.__setattr__(self, "far_skin_mm", far)
        checks = {
            "max_actuators": self.max_actuators >= 1,
            "max_couplings": self.max_couplings >= 0,
            "max_influences": self.max_influences >= 1,
            "smoothness": self.smoothness >= 0,
            "mouth_weight": self.mouth_weight >= 0,
            "shape_floor_mm": self.shape_floor_mm > 0,
            "unmoved_weight": 0 <= self.unmoved_weight <= 1,
            "unmoved_floor": 0 <= self.unmoved_floor <= 1,
            "far_skin_mm": len(far) == 2 and 0 <= far[0] < far[1],
            "region_goal": self.region_goal is None or self.region_goal > 0,
            "pose_rounds": self.pose_rounds >= 1,
            "command_rounds": self.command_rounds >= 1,
            "gauss_newton_steps": self.gauss_newton_steps >= 1,
            "workers": self.workers is None or self.workers >= 1,
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise DesignError(
                f"invalid design options {bad}: actuators/influences/rounds/steps must be >= 1, "
                "smoothness, mouth_weight and max_couplings >= 0, shape_floor_mm > 0, "
                "unmoved_weight and unmoved_floor in [0, 1], far_skin_mm two distances "
                "0 <= start < end, region_goal > 0 or None"
            )


@dataclass(frozen=True)
class DesignProblem:
    """Everything the optimiser needs, prepared by :func:`build_design_problem`.

    Attributes:
        rig: the face rig (regions labelled).
        options: the settings.
        control_points: placed control points (J,).
        fixed_names: names of control points the designer fixed.
        rigid_vertices: joint name -> vertices it carries rigidly.
        influences: initial skinning influences.
        vertex_weights: (B, U) loss weight per vertex and blendshape (mouth: 1 + w_m;
            vertices a shape leaves still: :func:`still_skin_weights` of that near the skin
            it moves, rising to 1 far from it by :func:`far_skin_ramp`).
        shape_weights: (B,) loss weight per blendshape.
    """

    rig: FaceRig
    options: DesignOptions
    control_points: tuple[ControlPoint, ...]
    fixed_names: frozenset[str]
    rigid_vertices: dict[str, NDArray[np.int64]]
    influences: Influences
    vertex_weights: FloatArray
    shape_weights: FloatArray


@dataclass(frozen=True)
class DesignResult:
    """A finished design: the spec, its validation and the optimiser's intermediate state."""

    spec: RobotSpec
    report: MotionSpaceReport
    influences: Influences
    free_poses: FloatArray  # (B, J, 6) poses before actuation
    history: tuple[str, ...] = field(default=())
    #: region -> what the region goal multiplied its loss weights by at the end (raised only)
    raised_emphasis: Mapping[str, float] = field(default_factory=dict)


#: A shape's loss weight is divided by its region's shape count to this power: 0 would let the
#: mouth's 23 shapes drown the nose's 2 in the per-region medians, 1/2 (every region alike)
#: starves the large mouth and eye shapes that make up most of the overall error [-].
REGION_BALANCE_EXPONENT = 0.25
#: Default extra loss weight per region (others: 1), for regions of small shapes whose
#: few handles serve several of them: without it FLAME's brow median is 0.25, its nose 0.28
#: (docs/design.md, "Skin far from a shape") [-].
REGION_EMPHASIS: dict[str, float] = {"brow": 2.0, "nose": 1.5, "cheek": 1.2}


def blendshape_loss_weights(
    rig: FaceRig, floor_mm: float, emphasis: Mapping[str, float] | None = None
) -> FloatArray:
    """Per-blendshape loss weights: 1 / size (floored), balanced across regions.

    Validation takes the median per region, so a region with few shapes (nose: 2) must not be
    drowned by one with many (mouth: 23): each shape is also divided by its region's shape
    count to the power :data:`REGION_BALANCE_EXPONENT`, and multiplied by its region's
    ``emphasis`` (default :data:`REGION_EMPHASIS`; regions not named: 1).

    Args:
        rig: the face rig.
        floor_mm: sizes below this count as this [mm].
        emphasis: region -> extra weight.

    Returns:
        (B,) weights, the largest 1.
    """
    emphasis = REGION_EMPHASIS if emphasis is None else emphasis
    regions = [region_of(n) for n in rig.blendshape_names]
    weights = []
    for displacement, region in zip(rig.displacements, regions, strict=True):
        magnitude = np.linalg.norm(displacement, axis=1)
        moved = magnitude > MOVED_VERTEX_THRESHOLD
        rms = float(np.sqrt(np.mean(magnitude[moved] ** 2))) if moved.any() else 0.0
        balance = regions.count(region) ** REGION_BALANCE_EXPONENT
        weights.append(emphasis.get(region, 1.0) / max(rms, floor_mm * 1e-3) / balance)
    array = np.array(weights)
    return array / array.max()


def still_skin_weights(shape_weights: FloatArray, largest: float, floor: float) -> FloatArray:
    """(B,) weight of the skin each blendshape leaves still, relative to the skin it moves.

    A blendshape's loss is scaled by its shape weight ``s_b`` (about 1 / its size), so its own
    motion counts as a relative error, as the per-region medians measure it. Skin it should
    leave still but drags along counts in the overall error in millimetres, whatever the
    shape's size: weighting it ``largest * (min s / s_b)^2`` gives it the same absolute weight
    in every shape's loss, down to ``floor``. (docs/design.md, "Skin far from a shape", has
    what this and single weights measured on FLAME.)

    Args:
        shape_weights: (B,) loss weight per blendshape (> 0).
        largest: the weight for the blendshape of least shape weight [-].
        floor: the least weight (at most ``largest``) [-].
    """
    return np.clip(largest * (shape_weights.min() / shape_weights) ** 2, min(floor, largest), 1.0)


def far_skin_ramp(
    neutral: FloatArray, moved: NDArray[np.bool_], start: float, end: float
) -> FloatArray:
    """(B, U) how far each vertex lies from the skin each blendshape moves, as a 0..1 ramp.

    0 within ``start`` of the nearest vertex blendshape b moves, 1 beyond ``end``, linear
    between. Skin near a moving region follows it wherever the skinning weights fall off
    smoothly, so it may spill; skin far from it only moves when a servo or a coupling drags a
    distant control point along, which a robot can avoid (docs/design.md, "Skin far from a
    shape").

    Args:
        neutral: (U, 3) metres.
        moved: (B, U) the vertices each blendshape moves.
        start, end: ramp distances (0 <= start < end) [m].
    """
    from scipy.spatial import cKDTree

    ramp = np.zeros(moved.shape)
    for b, mask in enumerate(moved):
        if mask.any():
            distance, _ = cKDTree(neutral[mask]).query(neutral)
            ramp[b] = np.clip((distance - start) / (end - start), 0.0, 1.0)
    return ramp


#: The command rounds aim each region's median relative error this far under the goal [-].
REGION_GOAL_MARGIN = 0.9
#: Most a region's emphasis grows in one round, and in all [-].
REGION_EMPHASIS_STEP = 2.0
REGION_EMPHASIS_MAX = 4.0


def raise_region_emphasis(
    medians: Mapping[str, float], emphasis: Mapping[str, float], goal: float
) -> dict[str, float]:
    """Per-region multipliers of the blendshapes' loss weights for the next round.

    A region whose median relative error exceeds ``goal * REGION_GOAL_MARGIN`` gets its
    emphasis raised by the squared ratio (the loss weights are squared in the loss, so its
    shapes count about ``ratio^4`` more), at most :data:`REGION_EMPHASIS_STEP` per round and
    :data:`REGION_EMPHASIS_MAX` in all; the others keep theirs. Emphasis only grows: lowering
    a region that meets its goal would give its share to regions that already fail.

    Args:
        medians: region -> median relative error now [-].
        emphasis: region -> current multiplier (missing: 1).
        goal: the median relative error each region should stay under [-].
    """
    aim = goal * REGION_GOAL_MARGIN
    out = dict(emphasis)
    for region, median in medians.items():
        current = out.get(region, 1.0)
        growth = min(REGION_EMPHASIS_STEP, max(1.0, (median / aim) ** 2))
        out[region] = min(REGION_EMPHASIS_MAX, current * growth)
    return out


def build_design_problem(
    rig: FaceRig, options: DesignOptions | None = None, layout: Layout | None = None
) -> DesignProblem:
    """Place the control points and prepare the optimisation.

    Args:
        rig: a face rig with vertex regions labelled (as :func:`facekit.rig.load_rig` returns).
        options: settings (defaults: the paper's budget and loss).
        layout: control points the designer fixed, and optionally a budget.
    """
    options = options or DesignOptions()
    if len(rig.blendshape_names) == 0:
        raise DesignError(f"rig {rig.name!r} has no blendshapes to design for")
    budget = options.budget
    if layout is not None and layout.budget is not None:
        budget = layout.budget
    fixed = layout.control_points if layout is not None else ()
    points, rigid = place_control_points(rig, budget, fixed, seed=options.seed)
    influences = build_influences(rig, points, rigid, options.max_influences)
    mouth = np.where(rig.vertex_regions == "mouth", 1.0 + options.mouth_weight, 1.0)
    moved = np.linalg.norm(rig.displacements, axis=2) > MOVED_VERTEX_THRESHOLD
    shape_weights = blendshape_loss_weights(rig, options.shape_floor_mm, options.region_emphasis)
    near = still_skin_weights(shape_weights, options.unmoved_weight, options.unmoved_floor)
    start, end = (distance * 1e-3 for distance in options.far_skin_mm)
    far = far_skin_ramp(rig.neutral, moved, start, end)
    still = near[:, None] + (1.0 - near[:, None]) * far
    vertex_weights = mouth[None, :] * np.where(moved, 1.0, still)
    return DesignProblem(
        rig, options, points, frozenset(p.name for p in fixed), rigid, influences,
        vertex_weights, shape_weights,
    )  # fmt: skip


#: Refinements of the directions that may add couplings (the first ones) [-].
COUPLING_ROUNDS = 2
#: Couplings must promise at least this fraction of the current cost in first-order gain [-].
COUPLING_MIN_GAIN = 1e-3

#: State a forked worker fits blendshapes with (set by :func:`_fit_all` before forking).
_WORKER_STATE: dict[str, object] = {}


def _fit_one(b: int) -> tuple[FloatArray, FloatArray]:
    state = _WORKER_STATE
    fit = state["fitter"].fit(  # type: ignore[attr-defined]
        b, state["targets"][b], state["mapping"], state["lower"], state["upper"],  # type: ignore[index]
        state["initial"][b], state["steps"],  # type: ignore[index]
    )  # fmt: skip
    return fit.parameters, fit.reached


def _fit_all(
    problem: DesignProblem, influences: Influences, pivots: FloatArray, frames: FloatArray,
    mapping: FloatArray, lower: FloatArray, upper: FloatArray, initial: FloatArray,
) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """Fit every blendshape; returns parameters (B, n) and reached displacements (B, U, 3).

    Blendshapes are independent given the skinning, so they are fitted by ``options.workers``
    forked processes where the platform forks (the results are identical to a serial run).
    """
    rig = problem.rig
    fitter = build_shape_fitter(rig.neutral, influences, pivots, frames, problem.vertex_weights)
    _WORKER_STATE.update(
        fitter=fitter, targets=rig.displacements, mapping=mapping, lower=lower, upper=upper,
        initial=initial, steps=problem.options.gauss_newton_steps,
    )  # fmt: skip
    shapes = range(len(rig.blendshape_names))
    workers = problem.options.resolved_workers()
    try:
        if workers > 1:
            context = multiprocessing.get_context("fork")
            with context.Pool(workers) as pool:
                results = pool.map(_fit_one, shapes, chunksize=max(1, len(shapes) // (4 * workers)))
        else:
            results = [_fit_one(b) for b in shapes]
    finally:
        _WORKER_STATE.clear()
    parameters = np.stack([r[0] for r in results])
    reached = np.stack([r[1] for r in results])
    return parameters, reached


def reach_hull(mapping: FloatArray, lower: FloatArray, upper: FloatArray) -> FloatArray:
    """(J, 6, 2) the box of local poses each control point's servos can reach.

    Args:
        mapping: (6J, A) local poses per unit command.
        lower, upper: (A,) command limits.
    """
    ends = np.stack([mapping * lower[None, :], mapping * upper[None, :]])  # (2, 6J, A)
    hull = np.stack([ends.min(axis=0).sum(axis=1), ends.max(axis=0).sum(axis=1)], axis=-1)
    return hull.reshape(-1, 6, 2)


def fit_mapping_into_bounds(
    bounds: FloatArray, mapping: FloatArray, lower: FloatArray, upper: FloatArray
) -> FloatArray:
    """Scale the mapping so every control point's reachable box lies inside its bounds.

    Each pose component whose box overshoots is scaled, for every actuator that moves it, by
    the factor its tighter side needs; the commands and limits stay as they are. (Shrinking
    the actuators' limits instead would clip every blendshape's commands, and so every pose
    component they move, for the one that overshoots.)

    Args:
        bounds: (J, 6, 2) B6DOF bounds [rad, m].
        mapping: (6J, A) local poses per unit command.
        lower, upper: (A,) command limits.

    Returns:
        (6J, A) the scaled mapping.
    """
    hull = reach_hull(mapping, lower, upper)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(np.abs(hull) > 1e-15, bounds / hull, np.inf)
    factor = np.minimum(1.0, ratio.min(axis=2)).ravel()  # (6J,)
    return mapping * factor[:, None]


def _rounded_outward(values: FloatArray) -> FloatArray:
    return np.column_stack([np.floor(values[:, 0] * 100) / 100, np.ceil(values[:, 1] * 100) / 100])


def _bounds_from_hull(
    points: tuple[ControlPoint, ...], hull: FloatArray, fixed: frozenset[str]
) -> tuple[ControlPoint, ...]:
    """Optimiser-placed control points take the box their servos reach as their bounds
    (rounded outward to 0.01 mm / deg); designer-fixed ones keep theirs."""
    from dataclasses import replace

    return tuple(
        point if point.name in fixed else replace(
            point,
            rotation_bounds_deg=np.clip(_rounded_outward(np.degrees(hull[j, :3])), -MAX_ROTATION_DEG, MAX_ROTATION_DEG),
            translation_bounds_mm=np.clip(_rounded_outward(hull[j, 3:] * 1e3), -MAX_TRANSLATION_MM, MAX_TRANSLATION_MM),
        )
        for j, point in enumerate(points)
    )  # fmt: skip


def solve_design(
    problem: DesignProblem, name: str | None = None, progress: Progress | None = None
) -> DesignResult:
    """Run the optimiser on a prepared problem and build the robot spec.

    BLAS runs with one thread meanwhile: the work is many small products, in up to
    ``options.workers`` processes, which a BLAS pool only slows down (measured on FLAME,
    2 cores: 47 s with the pool, 25 s without).

    Args:
        problem: from :func:`build_design_problem`.
        name: the spec's name (default: the rig's).
        progress: called with a short message at each stage (e.g. a progress bar's update).
    """
    with one_blas_thread():
        return _solve_design(problem, name, progress)


def _solve_design(
    problem: DesignProblem, name: str | None, progress: Progress | None
) -> DesignResult:
    started = time.perf_counter()
    say = progress or (lambda message: None)
    rig, options = problem.rig, problem.options
    points = problem.control_points
    pivots, frames, bounds = stack_control_points(points)
    # The servos of a designer-fixed control point must stay inside its bounds; an optimiser-placed
    # one takes the box its servos reach as its bounds, up to what a control point may have.
    servo_bounds = np.where(
        np.array([p.name in problem.fixed_names for p in points])[:, None, None],
        bounds,
        np.array([[-1.0, 1.0]] * 3 + [[-1.0, 1.0]] * 3)
        * np.array([[np.radians(MAX_ROTATION_DEG)]] * 3 + [[MAX_TRANSLATION_MM * 1e-3]] * 3),
    )
    num_points, num_shapes = len(points), len(rig.blendshape_names)
    influences = problem.influences
    history: list[str] = []

    regions = np.array([region_of(n) for n in rig.blendshape_names])
    emphasis: dict[str, float] = {}
    shape_weights = problem.shape_weights

    def weights_step(poses: FloatArray) -> Influences:
        return solve_weights(
            rig.neutral, rig.faces, influences, pivots, frames, poses, rig.displacements,
            problem.vertex_weights, shape_weights, options.smoothness, options.weight_solver,
        )  # fmt: skip

    def loss_of(reached: FloatArray) -> float:
        squared = np.sum((reached - rig.displacements) ** 2, axis=2)  # (B, U)
        return float(np.sum(shape_weights**2 * np.sum(problem.vertex_weights * squared, 1)))

    def note(stage: str, reached: FloatArray) -> float:
        """Report a stage; returns the optimiser's loss there."""
        total = max(float(np.linalg.norm(rig.displacements)), 1e-30)
        error = float(np.linalg.norm(reached - rig.displacements)) / total
        loss = loss_of(reached)
        message = (
            f"{stage}: relative error {error:.3f}, loss {loss:.4g} "
            f"({time.perf_counter() - started:.1f} s)"
        )
        history.append(message)
        say(message)
        return loss

    identity = np.eye(6 * num_points)
    pose_lower, pose_upper = bounds[:, :, 0].ravel(), bounds[:, :, 1].ravel()
    pose_parameters = np.zeros((num_shapes, 6 * num_points))
    for round_index in range(options.pose_rounds):
        pose_parameters, reached = _fit_all(
            problem, influences, pivots, frames, identity, pose_lower, pose_upper, pose_parameters
        )
        note(f"poses {round_index + 1}/{options.pose_rounds}", reached)
        influences = weights_step(pose_parameters.reshape(num_shapes, num_points, 6))
    free_poses = pose_parameters.reshape(num_shapes, num_points, 6)
    metrics = skin_metrics(
        rig.neutral, influences, pivots, frames, problem.vertex_weights.mean(axis=0)
    )
    face_budget = options.max_actuators - (len(NECK_AXES) if options.neck else 0)
    if face_budget < num_points:
        raise DesignError(
            f"{options.max_actuators} actuators cannot drive {num_points} control points"
            f"{' and the 3-servo neck' if options.neck else ''}; allow at least "
            f"{num_points + (len(NECK_AXES) if options.neck else 0)}"
        )
    directions, lower, upper = normalise_directions(
        derive_directions(points, free_poses, metrics, problem.shape_weights, face_budget)
    )
    movable = (bounds[:, :, 1] > bounds[:, :, 0]).ravel()  # (6J,)
    free = np.zeros_like(directions.mapping, dtype=bool)  # mapping entries the refinement moves
    free[directions.own_entries()] = True
    free &= movable[:, None]
    directions = directions._replace(
        mapping=fit_mapping_into_bounds(servo_bounds, directions.mapping, lower, upper)
    )
    say(f"actuation: {len(directions.point_index)} face/jaw actuators")
    commands = directions.commands
    coupled = np.zeros((num_points, len(directions.point_index)), dtype=bool)
    # The blocks alternate, but shrinking the mapping into the bounds can cost more than a
    # round gains: the alternation stops at the first round that does not lower the loss (both
    # measured under the latest region emphasis), and keeps the one before.
    best: tuple[FloatArray, ActuatorDirections, FloatArray, FloatArray, Influences] | None
    best = None
    for round_index in range(options.command_rounds):
        commands, reached = _fit_all(
            problem, influences, pivots, frames, directions.mapping, lower, upper, commands
        )
        loss = note(f"commands {round_index + 1}/{options.command_rounds}", reached)
        if best is not None and loss >= loss_of(best[0]):
            say("commands: the last round did not lower the loss; keeping the one before")
            break
        best = (reached, directions._replace(commands=commands), lower, upper, influences)
        if round_index == options.command_rounds - 1:
            break
        if options.region_goal is not None and round_index >= 1:
            # From the second fit on (the first is before any refinement), regions behind
            # their goal weigh more in the refinement, the weights and the next comparison.
            medians = {
                region: row["median_relative"]
                for region, row in motion_space_report(
                    rig.blendshape_names, reached, rig.displacements, num_points, 0, 0.0
                ).regions.items()
            }
            raised = raise_region_emphasis(medians, emphasis, options.region_goal)
            if raised != emphasis:
                emphasis = raised
                shape_weights = problem.shape_weights * np.array(
                    [emphasis.get(r, 1.0) for r in regions]
                )
                message = "emphasis: " + ", ".join(
                    f"{r} x{e:.2f}" for r, e in sorted(emphasis.items()) if e > 1
                )
                history.append(message)
                say(message)
        fitter = build_shape_fitter(rig.neutral, influences, pivots, frames, problem.vertex_weights)
        linearised = build_direction_problem(
            fitter, rig.displacements, shape_weights, directions.mapping, commands
        )
        if round_index < COUPLING_ROUNDS and options.max_couplings > 0:
            coupled = choose_couplings(
                points, directions.point_index, coupling_gains(linearised, commands, movable),
                options.max_couplings, COUPLING_MIN_GAIN * linearised.cost, coupled,
            )  # fmt: skip
            free |= np.repeat(coupled, 6, axis=0) & movable[:, None]
            say(f"couplings: {int(coupled.sum())} further control points moved by servos")
        refined = refine_actuation(
            fitter, rig.displacements, shape_weights, linearised, directions.mapping,
            commands, lower, upper, free,
        )  # fmt: skip
        directions, lower, upper = normalise_directions(
            ActuatorDirections(directions.point_index, refined.mapping, refined.commands)
        )
        directions = directions._replace(
            mapping=fit_mapping_into_bounds(servo_bounds, directions.mapping, lower, upper)
        )
        commands = directions.commands
        influences = weights_step(
            (commands @ directions.mapping.T).reshape(num_shapes, num_points, 6)
        )
    assert best is not None  # command_rounds >= 1
    _, directions, lower, upper, influences = best
    topology = build_actuators(points, directions, lower, upper, options.neck)
    actuators = topology.actuators
    points = _bounds_from_hull(
        points,
        reach_hull(directions.mapping, lower, upper),
        problem.fixed_names,
    )
    face = [i for i, a in enumerate(actuators) if a.module != "neck"]
    all_commands = np.zeros((num_shapes, len(actuators)))
    all_commands[:, face] = directions.commands
    weights = influences.dense(num_points)
    reached = skin_displacements(
        rig.neutral,
        weights,
        pivots,
        frames,
        (directions.commands @ directions.mapping.T).reshape(num_shapes, num_points, 6),
    )
    spec = RobotSpec(
        name=name or rig.name,
        control_points=points,
        actuators=actuators,
        neutral=rig.neutral,
        faces=rig.faces,
        blendshape_names=rig.blendshape_names,
        blendshapes=reached,
        target_blendshapes=rig.displacements,
        blendshape_commands=all_commands,
        weights=weights,
        vertex_regions=rig.vertex_regions,
        head_pivot=_head_pivot(rig),
    )
    seconds = time.perf_counter() - started
    report = motion_space_report(
        rig.blendshape_names, reached, rig.displacements, num_points, len(actuators), seconds
    )
    return DesignResult(spec, report, influences, free_poses, tuple(history), emphasis)


def _head_pivot(rig: FaceRig) -> FloatArray:
    """The neck's rotation centre: below the face's centre, at the bottom of the mesh."""
    low, high = rig.neutral.min(axis=0), rig.neutral.max(axis=0)
    centre = 0.5 * (low + high)
    return np.array([centre[0], low[1], centre[2] - 0.25 * (high[2] - low[2])])


def design_robot(
    rig: FaceRig, options: DesignOptions | None = None, layout: Layout | None = None,
    name: str | None = None, progress: Progress | None = None,
) -> DesignResult:  # fmt: skip
    """Build and solve the design of a robot face for a rig in one call."""
    return solve_design(build_design_problem(rig, options, layout), name=name, progress=progress)
