"""The design optimiser's settings (:class:`DesignOptions`), validated on construction."""

from __future__ import annotations

import multiprocessing
import numbers
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..arkit import REGIONS
from ..errors import DesignError, require_choice
from .placement import validate_budget
from .skinning import WEIGHT_SOLVERS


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
        shape_floor_mm: blendshapes are weighted by 1 / max(their RMS, this); None: derived
            from how much the rig moves (:func:`facekit.design.loss_weights.derived_shape_floor`)
            [mm].
        unmoved_weight: weight of the vertices a blendshape moves by less than
            :data:`facekit.tolerances.MOVED_VERTEX_THRESHOLD` in that blendshape's loss, for the blendshape of
            least loss weight (the largest); see :func:`facekit.design.loss_weights.still_skin_weights` [-].
        unmoved_floor: the least such weight any blendshape gets (at most ``unmoved_weight``) [-].
        far_skin_mm: (start, end) distances from the nearest vertex a blendshape moves over which
            the weight of the skin it leaves still rises from the weights above to 1, the moving
            skin's; see :func:`facekit.design.loss_weights.far_skin_ramp`; None: derived from
            the size of the face (:func:`facekit.design.loss_weights.derived_far_skin`) [mm].
        region_emphasis: region -> extra loss weight of its blendshapes, instead of the one
            derived from the rig (at least :data:`facekit.design.loss_weights.REGION_EMPHASIS`,
            :func:`facekit.design.loss_weights.derived_region_emphasis`) for the regions named;
            the others (all where None) keep the derived one; see
            :func:`facekit.design.loss_weights.resolved_options` [-].
        region_goal: median relative error per region that the command rounds steer toward:
            a region above it gets more loss weight for the next round (see
            :func:`facekit.design.loss_weights.raise_region_emphasis`); None keeps the weights fixed [-].
        overall_goal: the overall relative error the design aims under; with the region goal,
            what decides whether the command rounds go on past ``command_rounds`` (see
            ``extra_command_rounds``), and while it is missed from then on (with or without a
            region goal), what the overall error's own loss is raised by in the weights, at
            most x4 (:func:`facekit.design.optimise.raise_overall`); None: no overall goal [-].
        pose_rounds: alternations of pose fit and weights before actuation.
        command_rounds: alternations of command fit and weights after actuation.
        extra_command_rounds: further command rounds for a design that misses a goal after
            ``command_rounds`` (the overall relative error above ``overall_goal`` or a
            region's median above ``region_goal``); they go on while it misses the aim (each
            goal times :data:`facekit.design.loss_weights.REGION_GOAL_MARGIN`) and the rounds
            still lower the loss, and a last round that misses a goal an earlier extra round
            met gives way to it: a rig that meets its goals after ``command_rounds`` runs no
            extra round.
        gauss_newton_steps: Gauss-Newton steps per blendshape fit.
        weight_solver: QP solver for the weights, one of :data:`WEIGHT_SOLVERS`.
        seed: placement seed.
        workers: processes fitting blendshapes in parallel (default: up to 2 on Linux).
        up: the face's up direction in the rig's coordinates, e.g. ``(0, 0, 1)``
            (None: detected from the shapes, see :func:`facekit.rig.orientation.detect_frame`).
        forward: the direction the face looks (None: detected).
    """

    budget: Mapping[str, int] | None = None
    max_actuators: int = 31
    neck: bool = True
    max_couplings: int = 6
    max_influences: int = 6
    smoothness: float = 0.005
    mouth_weight: float = 1.0
    shape_floor_mm: float | None = None
    unmoved_weight: float = 1.0
    unmoved_floor: float = 0.05
    far_skin_mm: tuple[float, float] | None = None
    region_emphasis: Mapping[str, float] | None = None
    region_goal: float | None = 0.2
    overall_goal: float | None = 0.15
    pose_rounds: int = 3
    command_rounds: int = 5
    extra_command_rounds: int = 3
    gauss_newton_steps: int = 3
    weight_solver: str = "clarabel"
    seed: int = 0
    workers: int | None = None
    up: tuple[float, float, float] | None = None
    forward: tuple[float, float, float] | None = None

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
            "extra_command_rounds": 0,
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
        far: tuple[float, ...] = ()
        if self.far_skin_mm is not None:
            try:
                far = tuple(float(distance) for distance in self.far_skin_mm)
            except (TypeError, ValueError):
                far = ()  # refused below: not two numbers
            if len(far) == 2:
                object.__setattr__(self, "far_skin_mm", far)

        def number(value: object, low: float, high: float = np.inf, *, above: bool = False) -> bool:
            """A finite number in [low, high] (above: > low)."""
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                return False
            x = float(value)
            if not np.isfinite(x):
                return False
            return (x > low if above else x >= low) and x <= high

        def count(value: object, low: int) -> bool:
            """A whole number >= low."""
            return number(value, low) and float(value).is_integer()  # type: ignore[arg-type]

        whole, fraction, positive = (
            "a whole number >= {}",
            "a number in [0, 1]",
            "a finite number > 0",
        )
        checks = {  # option: (valid?, the rule)
            "max_actuators": (count(self.max_actuators, 1), whole.format(1)),
            "max_couplings": (count(self.max_couplings, 0), whole.format(0)),
            "max_influences": (count(self.max_influences, 1), whole.format(1)),
            "smoothness": (number(self.smoothness, 0), "a finite number >= 0"),
            "mouth_weight": (number(self.mouth_weight, 0), "a finite number >= 0"),
            "shape_floor_mm": (
                self.shape_floor_mm is None or number(self.shape_floor_mm, 0, above=True),
                f"{positive}, or None",
            ),
            "unmoved_weight": (number(self.unmoved_weight, 0, 1), fraction),
            "unmoved_floor": (number(self.unmoved_floor, 0, 1), fraction),
            "far_skin_mm": (
                self.far_skin_mm is None
                or (len(far) == 2 and bool(np.all(np.isfinite(far))) and 0 <= far[0] < far[1]),
                "two finite distances 0 <= start < end, or None",
            ),
            "region_goal": (
                self.region_goal is None or number(self.region_goal, 0, above=True),
                f"{positive}, or None",
            ),
            "overall_goal": (
                self.overall_goal is None or number(self.overall_goal, 0, above=True),
                f"{positive}, or None",
            ),
            "pose_rounds": (count(self.pose_rounds, 1), whole.format(1)),
            "command_rounds": (count(self.command_rounds, 1), whole.format(1)),
            "extra_command_rounds": (count(self.extra_command_rounds, 0), whole.format(0)),
            "gauss_newton_steps": (count(self.gauss_newton_steps, 1), whole.format(1)),
            "workers": (
                self.workers is None or count(self.workers, 1),
                f"{whole.format(1)}, or None",
            ),
        }
        for axis_name in ("up", "forward"):
            axis = getattr(self, axis_name)
            if axis is None:
                continue
            try:
                vector = tuple(float(v) for v in axis)
            except (TypeError, ValueError):
                vector = ()
            if len(vector) != 3 or not np.all(np.isfinite(vector)) or not any(vector):
                raise DesignError(
                    f"{axis_name} must be three finite numbers, not all 0; got {axis}"
                )
            object.__setattr__(self, axis_name, vector)
        bad = [
            f"{name} = {getattr(self, name)!r} (must be {rule})"
            for name, (ok, rule) in checks.items()
            if not ok
        ]
        if bad:
            raise DesignError(f"invalid design options: {'; '.join(bad)}")
