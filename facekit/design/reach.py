"""Reach-box geometry: the box of poses a control point's servos reach, kept inside its bounds."""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple

import numpy as np
import scipy.linalg
import scipy.sparse as sp
from numpy.typing import NDArray

from ..errors import DesignError
from ..spec.control_points import (
    MAX_ROTATION_DEG,
    MAX_TRANSLATION_MM,
    ControlPoint,
    stack_control_points,
)
from ..tolerances import NEGLIGIBLE_REACH, REACH_TOLERANCE

FloatArray = NDArray[np.float64]


def servo_bounds(points: tuple[ControlPoint, ...], fixed: frozenset[str]) -> FloatArray:
    """(J, 6, 2) the box each control point's servos must stay in [rad, m].

    A designer-fixed control point keeps its own bounds; an optimiser-placed one may reach up
    to what any control point may have (:data:`MAX_ROTATION_DEG`, :data:`MAX_TRANSLATION_MM`),
    and later takes the box its servos reach as its bounds (:func:`bounds_from_hull`).
    """
    _, _, bounds = stack_control_points(points)
    return np.where(
        np.array([p.name in fixed for p in points])[:, None, None],
        bounds,
        np.array([[-1.0, 1.0]] * 3 + [[-1.0, 1.0]] * 3)
        * np.array([[np.radians(MAX_ROTATION_DEG)]] * 3 + [[MAX_TRANSLATION_MM * 1e-3]] * 3),
    )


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
        ratio = np.where(np.abs(hull) > NEGLIGIBLE_REACH, bounds / hull, np.inf)
    factor = np.minimum(1.0, ratio.min(axis=2)).ravel()  # (6J,)
    return mapping * factor[:, None]


def command_limits(commands: FloatArray, headroom: float) -> tuple[FloatArray, FloatArray]:
    """The command limits (A,) lower and (A,) upper that span each actuator's commands.

    ``headroom`` times the commands' extent, one-sided where every command has the same sign;
    an actuator with no non-zero command (idle) gets [-1, 1], which its mapping column (at
    scale 1, :func:`facekit.design.actuation.normalise_directions`) reaches both ways.

    Args:
        commands: (B, A) the commands of each blendshape.
        headroom: limits per unit extent of the commands [-].
    """
    lower = np.minimum(0.0, commands.min(axis=0, initial=0.0) * headroom)
    upper = np.maximum(0.0, commands.max(axis=0, initial=0.0) * headroom)
    idle = ~np.any(commands != 0, axis=0)
    lower[idle], upper[idle] = -1.0, 1.0
    return lower, upper


def rounded_outward(values: FloatArray) -> FloatArray:
    """(N, 2) [low, high] rows rounded outward to two decimals (low down, high up)."""
    return np.column_stack([np.floor(values[:, 0] * 100) / 100, np.ceil(values[:, 1] * 100) / 100])


def bounds_from_hull(
    points: tuple[ControlPoint, ...], hull: FloatArray, fixed: frozenset[str]
) -> tuple[ControlPoint, ...]:
    """Optimiser-placed control points take the box their servos reach as their bounds
    (rounded outward to 0.01 mm / deg); designer-fixed ones keep theirs."""
    return tuple(
        point if point.name in fixed else replace(
            point,
            rotation_bounds_deg=np.clip(rounded_outward(np.degrees(hull[j, :3])), -MAX_ROTATION_DEG, MAX_ROTATION_DEG),
            translation_bounds_mm=np.clip(rounded_outward(hull[j, 3:] * 1e3), -MAX_TRANSLATION_MM, MAX_TRANSLATION_MM),
        )
        for j, point in enumerate(points)
    )  # fmt: skip


class ReachLimits(NamedTuple):
    """What a mapping's reach must stay inside while it is refined.

    The command limits are set later at ``headroom`` times the extent of the commands
    (:func:`facekit.design.actuation.normalise_directions`), so the box a control point's
    servos reach is ``headroom * sum_a M_ra [min(0, min_b s_ba), max(0, max_b s_ba)]`` whatever
    the scale of each actuator's column: that is the reach held inside ``bounds``.
    """

    bounds: FloatArray  # (J, 6, 2) B6DOF bounds [rad, m], as :func:`servo_bounds`
    headroom: float  # command limits per unit extent of the commands [-]


def entry_reach(
    columns: NDArray[np.int64], commands: FloatArray, headroom: float
) -> tuple[FloatArray, FloatArray]:
    """Per unit of each mapping entry, how far it pushes its row's reach up and down.

    The command limits the commands will get (:func:`command_limits`), so an idle actuator's
    entries reach their full size both ways, as :func:`reach_hull` counts them.

    Args:
        columns: (n,) the actuator of each entry.
        commands: (B, A) the commands the mapping is paired with.
        headroom: the command limits per unit extent of the commands.

    Returns:
        ``rise`` and ``fall`` (n,) >= 0: an entry of value ``x`` adds ``max(rise x, -fall x)``
        to the top of its row's reach and ``max(fall x, -rise x)`` below its bottom.
    """
    lower, upper = command_limits(commands, headroom)
    return upper[columns], -lower[columns]


def row_reach(
    x: FloatArray, rows: NDArray[np.int64], rise: FloatArray, fall: FloatArray, num_rows: int
) -> FloatArray:
    """(num_rows, 2) the [low, high] reach of each pose component from the entries ``x`` (n,)."""
    top = np.bincount(rows, np.maximum(rise * x, -fall * x), minlength=num_rows)
    bottom = np.bincount(rows, np.maximum(fall * x, -rise * x), minlength=num_rows)
    return np.column_stack([-bottom, top])


def _overshoot(reach: FloatArray, bounds: FloatArray) -> NDArray[np.bool_]:
    """(R,) rows whose reach leaves their bounds by more than the solver's tolerance."""
    slack = REACH_TOLERANCE * np.maximum(np.abs(bounds).max(axis=1), NEGLIGIBLE_REACH)
    return (reach[:, 1] > bounds[:, 1] + slack) | (reach[:, 0] < bounds[:, 0] - slack)


def solve_within_reach(
    hessian: FloatArray,
    linear: FloatArray,
    rows: NDArray[np.int64],
    rise: FloatArray,
    fall: FloatArray,
    bounds: FloatArray,
) -> FloatArray:
    """Minimise ``x^T H x / 2 + linear^T x`` with every row's reach inside its bounds.

    The reach of a row (:func:`row_reach`) is convex and piecewise linear in the entries, so
    this is a convex QP. The unconstrained minimiser is returned where it already fits;
    otherwise the rows that overshoot are constrained (more are added while the answer makes
    others overshoot), the entries of the other rows are eliminated exactly (their Schur
    complement), and the rest is solved by Clarabel, each entry scaled by its curvature. An
    entry that moves its row's reach neither way (``rise = fall = 0``) is never held.

    Args:
        hessian: (n, n) symmetric positive definite.
        linear: (n,).
        rows: (n,) the pose component (row of the mapping) of each entry.
        rise, fall: (n,) from :func:`entry_reach`.
        bounds: (R, 2) [low, high] of each row, low <= 0 <= high [rad, m].

    Returns:
        (n,) the minimiser.

    Raises:
        DesignError: a row's bounds exclude 0 (naming the first such row), the QP does not
            solve, or its answer (Clarabel's Solved or AlmostSolved) leaves a row, held or
            not, outside its bounds by more than :data:`REACH_TOLERANCE` of them.
    """
    excluded = np.nonzero((bounds[:, 0] > 0) | (bounds[:, 1] < 0))[0]
    if len(excluded):
        raise DesignError(
            f"a control point's bounds must contain its neutral pose (0): {_row_name(excluded[0])}"
            f" has [{bounds[excluded[0], 0]:.6g}, {bounds[excluded[0], 1]:.6g}]"
            f" ({len(excluded)} such row(s))"
        )
    x = np.asarray(np.linalg.solve(hessian, -linear), dtype=np.float64)
    num_rows = len(bounds)
    constrained = np.zeros(num_rows, dtype=bool)
    while True:
        reach = row_reach(x, rows, rise, fall, num_rows)
        outside = _overshoot(reach, bounds)
        over = outside & ~constrained
        if not over.any():
            break
        constrained |= over
        x = _solve_constrained(hessian, linear, rows, rise, fall, bounds, constrained)
    # The held rows too: the solver's answer must keep them inside, or the step is refused.
    out = np.nonzero(outside)[0]
    if len(out):
        raise DesignError(
            f"the reach-bounded mapping step leaves {_row_name(out[0])} at"
            f" [{reach[out[0], 0]:.6g}, {reach[out[0], 1]:.6g}], outside its bounds"
            f" [{bounds[out[0], 0]:.6g}, {bounds[out[0], 1]:.6g}] ({len(out)} such row(s))"
        )
    return x


def _row_name(row: int) -> str:
    """A reach row (mapping row) as its control point and pose axis."""
    return f"control point {row // 6}, axis {row % 6} ({_AXES[row % 6]})"


#: The pose axes of a mapping row, in the order of a B6DOF pose.
_AXES = ("rx", "ry", "rz", "tx", "ty", "tz")


def _solve_constrained(
    hessian: FloatArray,
    linear: FloatArray,
    rows: NDArray[np.int64],
    rise: FloatArray,
    fall: FloatArray,
    bounds: FloatArray,
    constrained: NDArray[np.bool_],
) -> FloatArray:
    """:func:`solve_within_reach` with the rows ``constrained`` (R,) held inside their bounds."""
    import clarabel

    # Entries in constrained rows that move their reach; one that moves neither side (its
    # actuator's limits reach nothing) is free wherever it lies.
    held = constrained[rows] & (np.maximum(rise, fall) > 0)  # (n,)
    c, f = np.nonzero(held)[0], np.nonzero(~held)[0]
    if not len(c):
        return np.asarray(np.linalg.solve(hessian, -linear), dtype=np.float64)
    # The free entries' minimiser given the held ones: x_f = -H_ff^-1 (l_f + H_fc x_c).
    if len(f):
        factor = scipy.linalg.cho_factor(
            hessian[np.ix_(f, f)], overwrite_a=True, check_finite=False
        )
        through = scipy.linalg.cho_solve(factor, hessian[np.ix_(f, c)], check_finite=False)
        offset = scipy.linalg.cho_solve(factor, linear[f], check_finite=False)
        reduced = hessian[np.ix_(c, c)] - hessian[np.ix_(c, f)] @ through
        reduced_linear = linear[c] - hessian[np.ix_(c, f)] @ offset
    else:
        reduced, reduced_linear = hessian[np.ix_(c, c)], linear[c]
    # Scale the held entries by their curvature (Jacobi: the scaled quadratic has a unit
    # diagonal), all by one common factor that makes the median entry's unit the size at
    # which it alone fills its row's wider bound. (Scaling each entry to its own such size
    # lets an entry that barely moves its row, size / rate huge, swamp every other's terms.)
    size = np.maximum(np.abs(bounds[rows[c]]).max(axis=1), NEGLIGIBLE_REACH)
    rate = np.maximum(rise[c], fall[c])  # > 0
    curvature = np.sqrt(np.maximum(np.diag(reduced), NEGLIGIBLE_REACH * np.max(np.diag(reduced))))
    common = float(np.median(curvature * size / rate))
    scale = common / curvature
    quadratic = scale[:, None] * reduced * scale[None, :] / common**2
    quadratic = 0.5 * (quadratic + quadratic.T)
    q = scale * reduced_linear / common**2
    m = len(c)
    # Variables [y (m), top (m), bottom (m)], x_c = scale y; an entry's push on its row's
    # top and bottom in units of the row's size.
    up, down = rise[c] * scale / size, fall[c] * scale / size
    row_ids, row_of = np.unique(rows[c], return_inverse=True)
    k, i = len(row_ids), np.arange(m)
    y, top, bottom = i, m + i, 2 * m + i
    # top_i >= up y_i, top_i >= -down y_i; bottom_i >= down y_i, bottom_i >= -up y_i; and the
    # sums of each row's tops and bottoms within its bounds.
    constraint_rows = np.concatenate(
        [np.tile(i, 2), np.tile(m + i, 2), np.tile(2 * m + i, 2), np.tile(3 * m + i, 2),
         4 * m + row_of, 4 * m + k + row_of]
    )  # fmt: skip
    constraint_columns = np.concatenate([y, top, y, top, y, bottom, y, bottom, top, bottom])
    values = np.concatenate([up, -np.ones(m), -down, -np.ones(m), down, -np.ones(m), -up,
                             -np.ones(m), np.ones(m), np.ones(m)])  # fmt: skip
    constraints = sp.csc_matrix(
        (values, (constraint_rows, constraint_columns)), shape=(4 * m + 2 * k, 3 * m)
    )
    row_size = np.maximum(np.abs(bounds[row_ids]).max(axis=1), NEGLIGIBLE_REACH)
    limits = np.concatenate(
        [np.zeros(4 * m), bounds[row_ids, 1] / row_size, -bounds[row_ids, 0] / row_size]
    )
    upper = np.triu_indices(m)
    p = sp.csc_matrix((quadratic[upper], upper), shape=(3 * m, 3 * m))
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    solution = clarabel.DefaultSolver(
        p, np.concatenate([q, np.zeros(2 * m)]), constraints, limits,
        [clarabel.NonnegativeConeT(len(limits))], settings,
    ).solve()  # fmt: skip
    # AlmostSolved passes here: solve_within_reach checks every row of its answer after.
    if "Solved" not in str(solution.status):
        raise DesignError(f"the reach-bounded mapping step ended {solution.status!s} in clarabel")
    x = np.empty(len(linear))
    x[c] = scale * np.asarray(solution.x)[:m]
    if len(f):
        x[f] = -offset - through @ x[c]
    return x
