"""The design optimiser: control points, skinning weights and actuators for a face rig.

Alternating convex blocks, as skinning-decomposition methods (SSDR, Dem Bones) do:

1. place control points under the per-group budget (designer-fixed ones kept),
2. fit every blendshape's control-point poses inside their B6DOF bounds (bounded
   Gauss-Newton on exact FK), then solve the skinning weights (one convex QP); repeat,
3. derive the actuation topology from those poses (:mod:`facekit.design.actuation`),
4. fit every blendshape's actuator commands inside their limits, then refine the servos'
   directions and the weights; repeat, regions behind their goal weighing more each round
   (and the shapes with a goal of their own, :data:`OWN_GOAL_SHAPES`, each on its own),
5. the reached blendshapes are the exact FK of the final commands.

The settings are :class:`~facekit.design.options.DesignOptions`, the loss weights
:mod:`facekit.design.loss_weights`, the parallel blendshape fits
:mod:`facekit.design.shape_fits` and the reach-box geometry :mod:`facekit.design.reach`.
Deterministic for a given rig, options and layout.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import region_of
from ..errors import DesignError
from ..kinematics import skin_displacements
from ..rig.components import find_components
from ..rig.face_rig import FaceRig
from ..rig.inspection import face_problems
from ..rig.orientation import DEFAULT_FRAME, FaceFrame, detect_frame
from ..spec.control_points import ControlPoint, stack_control_points
from ..spec.model import RobotSpec
from ..threads import one_blas_thread
from .actuation import (
    LIMIT_HEADROOM,
    NECK_AXES,
    ActuatorDirections,
    build_actuators,
    choose_couplings,
    derive_directions,
    loss_shares,
    normalise_directions,
    skin_metrics,
)
from .influences import Influences
from .layout import Layout
from .loss_weights import (
    REGION_EMPHASIS,
    REGION_EMPHASIS_MAX,
    REGION_EMPHASIS_STEP,
    REGION_GOAL_MARGIN,
    blendshape_loss_weights,
    emphasis_ceiling,
    least_emphasis,
    raise_region_emphasis,
    resolved_options,
    vertex_loss_weights,
)
from .options import DesignOptions
from .placement import PAPER_BUDGET, place_control_points, validate_budget
from .pose_fit import (
    ShapeFitter,
    actuator_costs,
    build_shape_fitter,
    coupling_gains,
    direction_problem,
    refine_actuation,
)
from .reach import (
    ReachLimits,
    bounds_from_hull,
    fit_mapping_into_bounds,
    reach_hull,
    servo_bounds,
)
from .shape_fits import LinearisationJob, ShapeFitJob, ShapeFits, fit_shapes, linearise_shapes
from .skinning import build_influences, solve_weights
from .validation import MotionSpaceReport, motion_space_report, shape_errors

__all__ = [
    "REGION_EMPHASIS",
    "DesignOptions",
    "DesignProblem",
    "DesignResult",
    "build_design_problem",
    "design_robot",
    "solve_design",
]

FloatArray = NDArray[np.float64]
Progress = Callable[[str], None]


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
        notes: what was assumed or changed (the frame; e.g. the eye budget spent on eyelids).
        frame: the face's up and forward (given or detected).
    """

    rig: FaceRig
    options: DesignOptions
    control_points: tuple[ControlPoint, ...]
    fixed_names: frozenset[str]
    rigid_vertices: dict[str, NDArray[np.int64]]
    influences: Influences
    vertex_weights: FloatArray
    shape_weights: FloatArray
    notes: tuple[str, ...] = ()
    frame: FaceFrame = DEFAULT_FRAME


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
    #: what the design assumed or changed, for the designer (frame, warnings, placement)
    notes: tuple[str, ...] = ()
    #: (B,) each blendshape's relative error with free control-point poses
    free_pose_relative: FloatArray = field(default_factory=lambda: np.zeros(0))
    #: blendshape -> what the goal multiplied its own loss weight by, on top of its region's
    #: (:data:`OWN_GOAL_SHAPES`; raised only)
    raised_shape_emphasis: Mapping[str, float] = field(default_factory=dict)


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
    check_actuator_budget(PAPER_BUDGET if budget is None else budget, options)
    fixed = layout.control_points if layout is not None else ()
    frame = detect_frame(
        rig,
        None if options.up is None else np.asarray(options.up, dtype=np.float64),
        None if options.forward is None else np.asarray(options.forward, dtype=np.float64),
    )
    errors, warnings = face_problems(rig, find_components(rig), frame)
    if errors:
        raise DesignError(f"rig {rig.name!r} cannot be designed for: " + "; ".join(errors))
    placement = place_control_points(rig, budget, fixed, seed=options.seed, up=frame.up)
    points, rigid = placement.points, placement.rigid_vertices
    influences = build_influences(rig, points, rigid, options.max_influences, placement.attachments)
    resolved = resolved_options(rig, options)
    shape_weights = blendshape_loss_weights(rig, resolved.shape_floor_mm, resolved.region_emphasis)
    vertex_weights = vertex_loss_weights(rig, shape_weights, resolved)
    notes = (frame.note, *warnings, *placement.notes, *_derived_notes(options, resolved))
    return DesignProblem(
        rig, resolved, points, frozenset(p.name for p in fixed), rigid, influences,
        vertex_weights, shape_weights, notes, frame,
    )  # fmt: skip


def _derived_notes(given: DesignOptions, resolved: DesignOptions) -> tuple[str, ...]:
    """A note of the loss settings that were derived from the rig (those ``given`` left None)."""
    parts = []
    if given.shape_floor_mm is None:
        parts.append(f"shape-size floor {resolved.shape_floor_mm:.2f} mm")
    if given.far_skin_mm is None and resolved.far_skin_mm is not None:
        parts.append("far-skin ramp {:.1f}-{:.1f} mm".format(*resolved.far_skin_mm))
    if resolved.region_emphasis is not None:
        given_regions = given.region_emphasis or {}
        lifted = [
            f"{region} x{factor:.2f}"
            for region, factor in sorted(resolved.region_emphasis.items())
            if region not in given_regions and factor > REGION_EMPHASIS.get(region, 1.0)
        ]
        if lifted:
            parts.append(f"region emphasis lifted where the shapes count less: {', '.join(lifted)}")
    return (f"loss derived from the rig: {'; '.join(parts)}",) if parts else ()


def check_actuator_budget(budget: Mapping[str, int], options: DesignOptions) -> None:
    """Refuse, before any fitting, a servo budget that cannot drive the control points.

    Every control point needs at least one servo, and the neck takes three.

    Raises:
        DesignError: ``options.max_actuators`` is too small for the budget's control points.
    """
    points = sum(validate_budget(budget).values())
    neck = len(NECK_AXES) if options.neck else 0
    if options.max_actuators - neck < points:
        spare = options.max_actuators - neck
        fewer = (
            f", or fewer control points (at most {spare})"
            if spare >= 1
            else (", or no neck (--no-neck)" if options.neck and options.max_actuators >= 1 else "")
        )
        raise DesignError(
            f"{options.max_actuators} actuators cannot drive {points} control points"
            f"{' and the 3-servo neck' if options.neck else ''}: each control point needs a "
            f"servo; allow at least {points + neck} actuators (--max-actuators){fewer}"
        )


#: Shapes the command rounds hold to the region goal one by one, not only through their
#: region's median: a robot face that cannot close its eyes fails however good the eye
#: region's median is, and one blink is one of 14 eye shapes, so the median never sees it.
#: Each is raised by :func:`raise_region_emphasis`'s rule on its own relative error, on top
#: of its region's emphasis (measured on FLAME, whose eye median is 0.134 while its right
#: blink ended at 0.329: docs/design.md, "Blinks").
OWN_GOAL_SHAPES: tuple[str, ...] = ("eyeBlinkLeft", "eyeBlinkRight")
#: Refinements of the directions that may add couplings (the first ones) [-].
COUPLING_ROUNDS = 2
#: Couplings must promise at least this fraction, in first-order gain, of the current cost of
#: the shapes their servo drives (:func:`~facekit.design.pose_fit.actuator_costs`) [-].
COUPLING_MIN_GAIN = 1e-3


def coupling_slots(max_couplings: int, round_index: int) -> int:
    """Couplings each servo may have after coupling round ``round_index`` (from 0).

    The :data:`COUPLING_ROUNDS` share the ``max_couplings`` slots evenly (rounded up), so the
    first, linearised at commands fitted before any refinement, does not spend them all:
    with the gain measured against the servo's own shapes (:func:`actuator_costs`) every
    slot finds a taker at once (the default face: 0.0352 spending all six in the first
    round, 0.0323 with three; docs/design.md, "Couplings measured against their own servo's
    shapes").

    Raises:
        DesignError: ``max_couplings`` or ``round_index`` is negative.
    """
    if max_couplings < 0 or round_index < 0:
        raise DesignError(
            f"max_couplings and round_index must be >= 0, got {max_couplings} and {round_index}"
        )
    rounds = min(round_index + 1, COUPLING_ROUNDS)
    return -(-max_couplings * rounds // COUPLING_ROUNDS)


class FreePoses(NamedTuple):
    """The pose stage's outcome: free control-point poses and the skinning they were fit with.

    Attributes:
        poses: (B, J, 6) each blendshape's local control-point poses [rad, m].
        influences: the skinning weights solved for those poses.
        relative: (B,) each blendshape's relative error with those poses (before the last
            weight solve) [-].
    """

    poses: FloatArray
    influences: Influences
    relative: FloatArray


class Emphasis(NamedTuple):
    """What the region goal raised so far, by region and by shape (:data:`OWN_GOAL_SHAPES`).

    Attributes:
        regions: region -> multiplier of its blendshapes' loss weights (missing: 1).
        shapes: blendshape name -> further multiplier of its own loss weight (missing: 1).
        lowest: region -> the least median relative error it reached in the rounds measured
            so far (a region is held to it: :func:`raise_region_emphasis`) [-].
        overall: the overall goal's emphasis (1: none): raised while the design misses its
            ``overall_goal`` in its last rounds (:func:`raise_emphasis`), it adds the overall
            error's own loss to the shapes' weights (:meth:`weights`) [-].
    """

    regions: dict[str, float]
    shapes: dict[str, float]
    lowest: Mapping[str, float] = MappingProxyType({})
    overall: float = 1.0

    def factors(
        self, names: tuple[str, ...], base: Mapping[str, float] | None = None
    ) -> FloatArray:
        """(B,) each blendshape's region and own multipliers together.

        A shape's region and own raises together are at most
        :data:`~facekit.design.loss_weights.REGION_EMPHASIS_MAX` times the least whole
        emphasis (``base``, what the loss weights already carry, times the raise:
        :func:`~facekit.design.loss_weights.least_emphasis`) of the regions of ``names`` (or
        its region's raise alone, where that is already more; the cap of
        :func:`~facekit.design.loss_weights.emphasis_ceiling`): a blink whose eye region is
        already raised to the cap weighs no more than the region's other shapes (its own raise
        on top of the region's, x16, would let a blink that no servo can reach take over the
        weights and the directions). The rig's lift of a region comes on top, as for the
        region (:func:`~facekit.design.loss_weights.raise_region_emphasis`): a blink of a
        lifted eye may weigh lift x 4 the least (x11.3 on the eyeless FLAME faces), as much as
        the region's other shapes.

        Args:
            names: (B,) blendshape names.
            base: region -> the emphasis already in the loss weights (missing: 1).

        Returns:
            (B,) multipliers of the blendshapes' loss weights (>= 1).
        """
        base = base or {}
        least = least_emphasis({region_of(name) for name in names}, self.regions, base)
        factors = []
        for name in names:
            region = region_of(name)
            own = self.regions.get(region, 1.0)
            most = max(own, emphasis_ceiling(least))
            factors.append(min(most, own * self.shapes.get(name, 1.0)))
        return np.array(factors, dtype=np.float64)

    def weights(
        self,
        shape_weights: FloatArray,
        names: tuple[str, ...],
        base: Mapping[str, float] | None = None,
    ) -> FloatArray:
        """(B,) the blendshapes' loss weights under this emphasis.

        Each weight times :meth:`factors`; with an :attr:`overall` emphasis ``e`` above 1,
        every shape's squared weight also gains ``(e - 1)`` times the mean squared weight,
        ``w_b^2 + (e - 1) mean(w^2)``: the loss gains the overall error's own loss (every
        shape by its squared size, as the overall relative error counts them) at ``e - 1``
        times the loss's mean weight. The region goal weighs each shape by its relative
        error, so on its own it cannot see that a design misses the overall goal through its
        largest shapes (``jawOpen``, ``mouthClose``: docs/design.md).

        Args:
            shape_weights: (B,) the problem's loss weights (the rig's lift included).
            names: (B,) blendshape names.
            base: region -> the emphasis already in the loss weights (missing: 1).
        """
        weighted = shape_weights * self.factors(names, base)
        if self.overall <= 1.0:
            return weighted
        extra = (self.overall - 1.0) * float(np.mean(weighted**2))
        return np.asarray(np.sqrt(weighted**2 + extra), dtype=np.float64)


def missed_goals(
    report: MotionSpaceReport, options: DesignOptions, margin: float = 1.0
) -> list[str]:
    """The design goals a round's ``report`` misses: the overall relative error above
    ``options.overall_goal`` and each region whose median relative error is above
    ``options.region_goal``, each goal times ``margin``, described (empty: every goal met,
    or none set).

    Args:
        report: the round's :func:`~facekit.design.validation.motion_space_report`.
        options: the goals (None: not a goal).
        margin: the goals' factor (1: the goals; ``REGION_GOAL_MARGIN``: the aim the
            emphasis steers to) [-].

    Raises:
        DesignError: ``margin`` is not in (0, 1].
    """
    if not 0 < margin <= 1:
        raise DesignError(f"the goals' margin must be in (0, 1], got {margin!r}")
    missed = []
    overall = None if options.overall_goal is None else options.overall_goal * margin
    if overall is not None and report.relative_error > overall:
        missed.append(f"overall {report.relative_error:.3f} > {overall:g}")
    if options.region_goal is not None:
        region = options.region_goal * margin
        missed += [
            f"{name} {row['median_relative']:.3f} > {region:g}"
            for name, row in report.regions.items()
            if row["median_relative"] > region
        ]
    return missed


def raise_emphasis(
    emphasis: Emphasis, names: tuple[str, ...], reached: FloatArray, targets: FloatArray,
    goal: float, base: Mapping[str, float] | None = None,
    report: MotionSpaceReport | None = None, overall_goal: float | None = None,
) -> Emphasis:  # fmt: skip
    """The next round's emphasis: regions by their median relative error (against the goal
    and against the least median each reached in the earlier rounds), each of
    :data:`OWN_GOAL_SHAPES` the rig has by its own (:func:`raise_region_emphasis`'s rule),
    and, with an ``overall_goal``, the overall goal's emphasis while the overall relative
    error is above it, by the same rule on the goal itself: ``(overall / overall_goal)^2``,
    at most :data:`~facekit.design.loss_weights.REGION_EMPHASIS_STEP` a round.

    Args:
        emphasis: the emphasis so far.
        names: (B,) blendshape names.
        reached, targets: (B, U, 3) displacements [m].
        goal: the relative error each region's median, and each such shape, should stay under.
        base: region -> the emphasis the loss weights already carry (what
            :func:`least_emphasis` counts).
        report: ``motion_space_report`` of ``reached`` and ``targets`` where the caller has
            it (None: computed here).
        overall_goal: the overall relative error to steer under (None: the overall
            emphasis stays as it is; the command rounds pass it in the rounds that decide
            whether more run; :func:`raise_overall`) [-].
    """
    if report is None:
        report = motion_space_report(names, reached, targets, 0, 0, 0.0)
    medians = {region: row["median_relative"] for region, row in report.regions.items()}
    own = {s.name: s.relative for s in report.shapes if s.name in OWN_GOAL_SHAPES}
    lowest = dict(emphasis.lowest)
    for region, median in medians.items():
        lowest[region] = min(median, lowest.get(region, median))
    least = least_emphasis(medians, emphasis.regions, base)
    shapes = dict(emphasis.shapes)
    for name, relative in own.items():
        # A shape's own raise stops where its region's raise and its own together reach
        # the cap, as :meth:`Emphasis.factors` holds it.
        raised = emphasis.regions.get(region_of(name), 1.0)
        shapes.update(raise_region_emphasis({name: relative}, shapes, goal, least=least / raised))
    return Emphasis(
        raise_region_emphasis(medians, emphasis.regions, goal, emphasis.lowest, least),
        shapes,
        MappingProxyType(lowest),
        raise_overall(emphasis.overall, report, overall_goal),
    )


def raise_overall(overall: float, report: MotionSpaceReport, overall_goal: float | None) -> float:
    """The overall goal's next emphasis: raised while ``report`` misses ``overall_goal``.

    By the region goal's rule on the goal itself, ``(overall error / overall_goal)^2``, at
    most :data:`~facekit.design.loss_weights.REGION_EMPHASIS_STEP` a round and
    :data:`~facekit.design.loss_weights.REGION_EMPHASIS_MAX` in all (as a region's raise:
    past it the added term would flatten every shape's weight to the mean and erase the
    regions' balance and the shapes' floors).

    Args:
        overall: the overall emphasis so far (1: none) [-].
        report: the round's motion-space report.
        overall_goal: the overall relative error to steer under (None: unchanged) [-].
    """
    if overall_goal is None or report.relative_error <= overall_goal:
        return overall
    growth = min(REGION_EMPHASIS_STEP, (report.relative_error / overall_goal) ** 2)
    return max(overall, min(REGION_EMPHASIS_MAX, overall * growth))


class CommandRound(NamedTuple):
    """The state of one command round: what the actuators reach and how.

    Attributes:
        reached: (B, U, 3) the displacements the commands reach [m].
        directions: the actuators' directions, with the fitted commands.
        lower, upper: (A,) command limits.
        influences: the skinning weights the commands were fit with.
    """

    reached: FloatArray
    directions: ActuatorDirections
    lower: FloatArray
    upper: FloatArray
    influences: Influences


class _Stages:
    """The solve's shared state: the problem, its stacked control points, and the history."""

    def __init__(self, problem: DesignProblem, progress: Progress | None) -> None:
        self.problem = problem
        self.rig = problem.rig
        self.options = problem.options
        self.pivots, self.frames, self.bounds = stack_control_points(problem.control_points)
        self.started = time.perf_counter()
        self.say = progress or (lambda message: None)
        self.history: list[str] = []

    def fitter(self, influences: Influences) -> ShapeFitter:
        """The blendshape fitter of one skinning (built once, used by every fit of it)."""
        return build_shape_fitter(
            self.rig.neutral, influences, self.pivots, self.frames, self.problem.vertex_weights
        )

    def fit(
        self, fitter: ShapeFitter, mapping: FloatArray, lower: FloatArray,
        upper: FloatArray, initial: FloatArray,
    ) -> ShapeFits:  # fmt: skip
        """Fit every blendshape's parameters (poses or commands) for one skinning."""
        job = ShapeFitJob(
            fitter, self.rig.displacements, mapping, lower, upper, initial,
            self.options.gauss_newton_steps,
        )  # fmt: skip
        return fit_shapes(job, self.options.resolved_workers())

    def weights(
        self, influences: Influences, poses: FloatArray, shape_weights: FloatArray
    ) -> Influences:
        """The skinning weights for (B, J, 6) poses, starting from ``influences``."""
        rig, options = self.rig, self.options
        return solve_weights(
            rig.neutral, rig.faces, influences, self.pivots, self.frames, poses,
            rig.displacements, self.problem.vertex_weights, shape_weights, options.smoothness,
            options.weight_solver,
        )  # fmt: skip

    def loss(self, reached: FloatArray, shape_weights: FloatArray) -> float:
        """The optimiser's loss of (B, U, 3) reached displacements."""
        squared = np.sum((reached - self.rig.displacements) ** 2, axis=2)  # (B, U)
        vertex_weights = self.problem.vertex_weights
        return float(np.sum(shape_weights**2 * np.sum(vertex_weights * squared, 1)))

    def note(self, stage: str, reached: FloatArray, shape_weights: FloatArray) -> float:
        """Report a stage; returns the optimiser's loss there."""
        targets = self.rig.displacements
        total = max(float(np.linalg.norm(targets)), 1e-30)
        error = float(np.linalg.norm(reached - targets)) / total
        loss = self.loss(reached, shape_weights)
        message = (
            f"{stage}: relative error {error:.3f}, loss {loss:.4g} "
            f"({time.perf_counter() - self.started:.1f} s)"
        )
        self.history.append(message)
        self.say(message)
        return loss

    def tell(self, message: str) -> None:
        """Report a message and keep it in the history."""
        self.history.append(message)
        self.say(message)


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

    Raises:
        DesignError: the actuator budget cannot drive the control points.
    """
    with one_blas_thread():
        stages = _Stages(problem, progress)
        free = _solve_free_poses(stages)
        best, emphasis = _solve_commands(stages, free)
        return _finish(stages, free, best, emphasis, name)


def _solve_free_poses(stages: _Stages) -> FreePoses:
    """Alternate free-pose fits and weight solves ``options.pose_rounds`` times."""
    options, problem = stages.options, stages.problem
    num_shapes, num_points = len(stages.rig.blendshape_names), len(problem.control_points)
    identity = np.eye(6 * num_points)
    pose_lower, pose_upper = stages.bounds[:, :, 0].ravel(), stages.bounds[:, :, 1].ravel()
    parameters = np.zeros((num_shapes, 6 * num_points))
    influences = problem.influences
    for round_index in range(options.pose_rounds):
        parameters, reached, _ = stages.fit(
            stages.fitter(influences), identity, pose_lower, pose_upper, parameters
        )
        stages.note(
            f"poses {round_index + 1}/{options.pose_rounds}", reached, problem.shape_weights
        )
        influences = stages.weights(
            influences, parameters.reshape(num_shapes, num_points, 6), problem.shape_weights
        )
    errors = shape_errors(stages.rig.blendshape_names, reached, stages.rig.displacements)
    relative = np.array([e.relative for e in errors])
    return FreePoses(parameters.reshape(num_shapes, num_points, 6), influences, relative)


def _solve_commands(stages: _Stages, free_poses: FreePoses) -> tuple[CommandRound, Emphasis]:
    """Derive the actuators from the free poses and alternate command fits and refinements.

    Returns:
        The best round (the last that lowered the loss) and the emphasis raised so far.
    """
    rig, options, problem = stages.rig, stages.options, stages.problem
    points = problem.control_points
    num_shapes, num_points = len(rig.blendshape_names), len(points)
    influences = free_poses.influences
    bounds = stages.bounds
    limits = servo_bounds(points, problem.fixed_names)
    metrics = skin_metrics(
        rig.neutral, influences, stages.pivots, stages.frames, problem.vertex_weights.mean(axis=0)
    )
    face_budget = options.max_actuators - (len(NECK_AXES) if options.neck else 0)
    if face_budget < num_points:
        raise DesignError(
            f"{options.max_actuators} actuators cannot drive {num_points} control points"
            f"{' and the 3-servo neck' if options.neck else ''}; allow at least "
            f"{num_points + (len(NECK_AXES) if options.neck else 0)}"
        )
    # Without eyeball joints the lid handles make the gaze shapes too, and the incidental lid
    # motion of the brow, cheek and mouth fits bends their directions away from them: there a
    # shape's pose counts in a handle's directions by its loss share on the handle's skin
    # (measured on FLAME with eyeballs it costs the eye region: docs/design.md).
    shares = (
        None
        if any(p.group == "eyeball" for p in points)
        else loss_shares(rig.displacements, problem.vertex_weights, influences, num_points)
    )
    directions, lower, upper = normalise_directions(
        derive_directions(
            points,
            free_poses.poses,
            metrics,
            problem.shape_weights,
            face_budget,
            shares,
            allow_shared=options.max_couplings > 0,
        )
    )
    movable = (bounds[:, :, 1] > bounds[:, :, 0]).ravel()  # (6J,)
    free = np.zeros_like(directions.mapping, dtype=bool)  # mapping entries the refinement moves
    free[directions.own_entries()] = True
    free &= movable[:, None]
    directions = directions._replace(
        mapping=fit_mapping_into_bounds(limits, directions.mapping, lower, upper)
    )
    stages.say(f"actuation: {len(directions.point_index)} face/jaw actuators")
    commands = directions.commands
    # A servo derive_directions gave to two twins starts with the second as its coupling.
    coupled = np.any(directions.mapping.reshape(num_points, 6, -1) != 0, axis=1)
    coupled[directions.point_index, np.arange(len(directions.point_index))] = False
    free |= np.repeat(coupled, 6, axis=0) & movable[:, None]
    emphasis = Emphasis({}, {})
    shape_weights = problem.shape_weights
    # The blocks alternate, but shrinking the mapping into the bounds can cost more than a
    # round gains: the alternation stops at the first round that does not lower the loss (both
    # measured under the latest region emphasis), and keeps the one before.
    best: CommandRound | None = None
    # The last round that met every goal, while extra rounds go on toward the aim: a later
    # round that lowers the loss (a weighted sum, its weights changing) may miss a goal again.
    met: tuple[int, CommandRound] | None = None
    best_missed: list[str] | None = None  # the goals best's round missed, where measured
    rounds = options.command_rounds + options.extra_command_rounds
    for round_index in range(rounds):
        # One fitter per skinning: the fits, the linearisation and the refinement share it,
        # and the linearisation, at the fitted poses, reuses the fits' moments and reached
        # displacements (no Jacobian and no moments are built again).
        fitter = stages.fitter(influences)
        fits = stages.fit(fitter, directions.mapping, lower, upper, commands)
        commands, reached = fits.parameters, fits.reached
        extra = " (extra)" if round_index >= options.command_rounds else ""
        loss = stages.note(
            f"commands {round_index + 1}/{options.command_rounds}{extra}", reached, shape_weights
        )
        if best is not None and loss >= stages.loss(best.reached, shape_weights):
            stages.tell("commands: the last round did not lower the loss; keeping the one before")
            break
        best = CommandRound(
            reached, directions._replace(commands=commands), lower, upper, influences
        )
        best_missed = None
        if round_index == rounds - 1:
            break
        goals_due = round_index >= options.command_rounds - 1
        emphasis_due = options.region_goal is not None and round_index >= 1
        # the overall goal steers its rounds whether or not a region goal is set
        overall_due = goals_due and options.overall_goal is not None
        # One report of this round's fits serves the goals and the emphasis.
        report = (
            motion_space_report(rig.blendshape_names, reached, rig.displacements, 0, 0, 0.0)
            if goals_due or emphasis_due
            else None
        )
        before = emphasis
        if goals_due:
            assert report is not None
            # A design that met its goals after ``command_rounds`` stops there; one that
            # missed them, and so runs extra rounds, goes on until it meets the aim its
            # emphasis steers to (the goals times REGION_GOAL_MARGIN), or they run out: a
            # design that stops the moment it meets a goal meets it by a hair.
            extra_now = round_index >= options.command_rounds
            best_missed = missed_goals(report, options)
            if not best_missed:
                met = (round_index, best)
            missed = missed_goals(report, options, REGION_GOAL_MARGIN) if extra_now else best_missed
            if not missed:
                break
            aim = "its aim " if extra_now else ""
            stages.tell(
                f"commands: after {round_index + 1} rounds the design misses {aim}"
                f"{', '.join(missed)}: one more round ({rounds - round_index - 1} left)"
            )
        if overall_due and not emphasis_due:
            assert report is not None
            emphasis = emphasis._replace(
                overall=raise_overall(emphasis.overall, report, options.overall_goal)
            )
        if emphasis_due:
            assert options.region_goal is not None
            # From the second fit on (the first is before any refinement), regions behind
            # their goal, and shapes with a goal of their own, weigh more in the refinement,
            # the weights and the next comparison.
            # In the rounds that decide whether more run, a missed overall goal steers the
            # weights too (the region goal alone does not see the largest shapes' error).
            raised = raise_emphasis(
                emphasis,
                rig.blendshape_names,
                reached,
                rig.displacements,
                options.region_goal,
                options.region_emphasis,
                report,
                options.overall_goal if goals_due else None,
            )
            emphasis = raised  # the lowest medians, whether or not a weight changed
        changed = (emphasis.regions, emphasis.shapes, emphasis.overall) != (
            before.regions, before.shapes, before.overall
        )  # fmt: skip
        if changed:
            shape_weights = emphasis.weights(
                problem.shape_weights, rig.blendshape_names, options.region_emphasis
            )
            raised_now = {**emphasis.regions, **emphasis.shapes, "overall": emphasis.overall}
            listed = [f"{r} x{e:.2f}" for r, e in sorted(raised_now.items()) if e > 1]
            if listed:
                stages.tell("emphasis: " + ", ".join(listed))
        linearised = direction_problem(
            linearise_shapes(
                LinearisationJob.from_fits(fitter, rig.displacements, directions.mapping, fits),
                options.resolved_workers(),
            ),
            shape_weights,
        )
        if round_index < COUPLING_ROUNDS and options.max_couplings > 0:
            coupled = choose_couplings(
                points, directions.point_index, coupling_gains(linearised, commands, movable),
                coupling_slots(options.max_couplings, round_index),
                COUPLING_MIN_GAIN * actuator_costs(linearised, commands), coupled,
            )  # fmt: skip
            free |= np.repeat(coupled, 6, axis=0) & movable[:, None]
            stages.say(f"couplings: {int(coupled.sum())} further control points moved by servos")
        refined = refine_actuation(
            fitter, rig.displacements, shape_weights, linearised, directions.mapping,
            commands, lower, upper, free, reach=ReachLimits(limits, LIMIT_HEADROOM),
        )  # fmt: skip
        directions, lower, upper = normalise_directions(
            ActuatorDirections(directions.point_index, refined.mapping, refined.commands)
        )
        directions = directions._replace(
            mapping=fit_mapping_into_bounds(limits, directions.mapping, lower, upper)
        )
        commands = directions.commands
        influences = stages.weights(
            influences,
            (commands @ directions.mapping.T).reshape(num_shapes, num_points, 6),
            shape_weights,
        )
    assert best is not None  # command_rounds >= 1
    if met is not None and met[1] is not best:
        if best_missed is None:  # the last round: its goals were not measured in the loop
            report = motion_space_report(
                rig.blendshape_names, best.reached, rig.displacements, 0, 0, 0.0
            )
            best_missed = missed_goals(report, options)
        if best_missed:
            stages.tell(
                f"commands: the last round kept misses {', '.join(best_missed)}; keeping round "
                f"{met[0] + 1}, which met every goal"
            )
            best = met[1]
    return best, emphasis


def _finish(
    stages: _Stages, free: FreePoses, best: CommandRound, emphasis: Emphasis, name: str | None
) -> DesignResult:
    """The spec and its validation from the best command round."""
    rig, problem = stages.rig, stages.problem
    directions, influences = best.directions, best.influences
    num_shapes, num_points = len(rig.blendshape_names), len(problem.control_points)
    topology = build_actuators(
        problem.control_points, directions, best.lower, best.upper, stages.options.neck
    )
    actuators = topology.actuators
    points = bounds_from_hull(
        problem.control_points,
        reach_hull(directions.mapping, best.lower, best.upper),
        problem.fixed_names,
    )
    face = [i for i, a in enumerate(actuators) if a.module != "neck"]
    all_commands = np.zeros((num_shapes, len(actuators)))
    all_commands[:, face] = directions.commands
    weights = influences.dense(num_points)
    reached = skin_displacements(
        rig.neutral,
        weights,
        stages.pivots,
        stages.frames,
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
        head_pivot=_head_pivot(rig, problem.frame),
        up=problem.frame.up,
        forward=problem.frame.forward,
    )
    seconds = time.perf_counter() - stages.started
    report = motion_space_report(
        rig.blendshape_names, reached, rig.displacements, num_points, len(actuators), seconds
    )
    return DesignResult(
        spec, report, influences, free.poses, tuple(stages.history), emphasis.regions,
        problem.notes, free.relative, emphasis.shapes,
    )  # fmt: skip


def _head_pivot(rig: FaceRig, frame: FaceFrame) -> FloatArray:
    """The neck's rotation centre: below the face's centre, at the bottom of the mesh.

    Measured in the face's frame (left, up, forward): mid-way across, at the lowest point,
    a quarter of the depth behind the middle.
    """
    basis = frame.basis()
    local = rig.neutral @ basis
    low, high = local.min(axis=0), local.max(axis=0)
    centre = 0.5 * (low + high)
    return np.asarray(basis @ np.array([centre[0], low[1], centre[2] - 0.25 * (high[2] - low[2])]))


def design_robot(
    rig: FaceRig, options: DesignOptions | None = None, layout: Layout | None = None,
    name: str | None = None, progress: Progress | None = None,
) -> DesignResult:  # fmt: skip
    """Build and solve the design of a robot face for a rig in one call."""
    return solve_design(build_design_problem(rig, options, layout), name=name, progress=progress)
