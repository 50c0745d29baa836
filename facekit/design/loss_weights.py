"""The optimiser's loss weights: per blendshape (size, region balance, emphasis) and per vertex.

The loss is the paper's: squared vertex error plus ``mouth_weight`` times the mouth vertices'
squared error, each blendshape scaled by its own size (floored) so small shapes count too and
balanced across regions; skin a shape leaves still weighs less next to the skin it moves and
as much far from it. The command rounds raise the emphasis of regions behind their goal
(:func:`raise_region_emphasis`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..arkit import region_of
from ..errors import DesignError
from ..rig.face_rig import FaceRig
from ..tolerances import MOVED_VERTEX_THRESHOLD
from .options import DesignOptions

FloatArray = NDArray[np.float64]


#: A shape's loss weight is divided by its region's shape count to this power: 0 would let the
#: mouth's 23 shapes drown the nose's 2 in the per-region medians, 1/2 (every region alike)
#: starves the large mouth and eye shapes that make up most of the overall error [-].
REGION_BALANCE_EXPONENT = 0.25
#: Default extra loss weight per region (others: 1), for regions of small shapes whose
#: few handles serve several of them: without it FLAME's brow median is 0.25, its nose 0.28
#: (docs/design.md, "Skin far from a shape") [-].
REGION_EMPHASIS: dict[str, float] = {"brow": 2.0, "nose": 1.5, "cheek": 1.2}

#: Shapes smaller than this fraction of the face's scale
#: (:attr:`~facekit.rig.face_rig.FaceRig.face_scale`) count as that size
#: (:func:`derived_shape_floor`): 8 mm on FLAME and on the default face, whose moving skin
#: spans 243 mm [-].
SHAPE_FLOOR_FRACTION = 0.0329
#: The far-skin ramp, as fractions of the face's scale (:func:`derived_far_skin`): 15-30 mm
#: on FLAME and on the default face, whose moving skin spans 243 mm [-].
FAR_SKIN_FRACTIONS = (0.0617, 0.1234)
#: Most the command rounds may raise a region's emphasis (:func:`raise_region_emphasis`), in
#: units of the least-emphasised region's whole emphasis (:func:`emphasis_ceiling`); the rig's
#: lift (:func:`derived_region_emphasis`) comes on top, so a lifted region's whole emphasis may
#: reach lift x 4 x the least (the eyeless FLAME faces' eye: x11.3) [-].
REGION_EMPHASIS_MAX = 4.0


def blendshape_loss_weights(
    rig: FaceRig, floor_mm: float | None = None, emphasis: Mapping[str, float] | None = None
) -> FloatArray:
    """Per-blendshape loss weights: 1 / size (floored), balanced across regions.

    Validation takes the median per region, so a region with few shapes (nose: 2) must not be
    drowned by one with many (mouth: 23): each shape is also divided by its region's shape
    count to the power :data:`REGION_BALANCE_EXPONENT`, and multiplied by its region's
    ``emphasis`` (default :func:`derived_region_emphasis`; regions not named: 1).

    Args:
        rig: the face rig.
        floor_mm: sizes below this count as this (default :func:`derived_shape_floor`) [mm].
        emphasis: region -> extra weight.

    Returns:
        (B,) weights, the largest 1.
    """
    floor_mm = derived_shape_floor(rig) if floor_mm is None else floor_mm
    emphasis = derived_region_emphasis(rig, floor_mm) if emphasis is None else emphasis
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


def derived_shape_floor(rig: FaceRig) -> float:
    """The size below which a blendshape's loss weight stops growing: :data:`SHAPE_FLOOR_FRACTION`
    of :attr:`~facekit.rig.face_rig.FaceRig.face_scale` [mm].

    It follows the face's size, not its units or resolution: the same face in centimetres, cut
    out of its head, or meshed finer gets the same floor.
    """
    return float(SHAPE_FLOOR_FRACTION * rig.face_scale * 1e3)


def derived_far_skin(rig: FaceRig) -> tuple[float, float]:
    """(start, end) of the far-skin ramp (:func:`far_skin_ramp`): :data:`FAR_SKIN_FRACTIONS`
    of :attr:`~facekit.rig.face_rig.FaceRig.face_scale` [mm]."""
    scale = rig.face_scale * 1e3
    return (FAR_SKIN_FRACTIONS[0] * scale, FAR_SKIN_FRACTIONS[1] * scale)


def derived_region_emphasis(rig: FaceRig, floor_mm: float) -> dict[str, float]:
    """Region emphasis: at least :data:`REGION_EMPHASIS`, more for a region that counts less.

    The per-region medians of relative error are what the design is judged by, but a
    blendshape's share of the loss for a given relative error is ``s_b^2 |d_b|^2`` (its loss
    weight squared times its squared size over the vertices it moves): a region whose shapes
    are smaller than the floor, or move fewer vertices (an eye region whose gaze shapes move
    only eyelid skin, no eyeball; a brow), counts less. The reference is the median shape of
    the region with the most blendshapes (the mouth's 23 on an ARKit rig), which neither a
    region of small shapes nor a missing eyeball moves. Each region whose median shape has a
    smaller share is lifted by the square root of the ratio, so its median shape counts as
    much (at most :data:`REGION_EMPHASIS_MAX`). The hand-tuned :data:`REGION_EMPHASIS` stays
    as the least emphasis: the lift alone gives FLAME brow 1.8, nose 1.2, cheek 1.05 and cost
    it 0.0023 in overall error (0.1450 -> 0.1473, measured before the per-blink goal of the
    command rounds landed). What the lift adds: eye 2.8 on FLAME's face
    without eyeballs or with static ones (their gaze shapes move only lid skin: a ninth of
    the mouth's share, against 1.2 times with FLAME's turning eyeballs), nose 1.8 on the
    default face; FLAME, its decimated, subdivided, Z-up and asymmetric members get exactly
    :data:`REGION_EMPHASIS`.

    Args:
        rig: the face rig.
        floor_mm: the shape-size floor of :func:`blendshape_loss_weights` [mm].

    Returns:
        region -> factor (>= 1), for the regions of the rig's blendshapes.
    """
    weights = blendshape_loss_weights(rig, floor_mm, {})
    magnitude = np.linalg.norm(rig.displacements, axis=2)
    moved = magnitude > MOVED_VERTEX_THRESHOLD
    share = weights**2 * np.where(moved, magnitude**2, 0.0).sum(axis=1)
    regions = np.array([region_of(n) for n in rig.blendshape_names])
    moving = share > 0
    if not moving.any():
        raise DesignError(f"no blendshape of rig {rig.name!r} moves any vertex")
    # The reference: the median shape of the region with the most blendshapes (the mouth on
    # an ARKit rig), which neither a region of small shapes nor a missing eyeball moves.
    names, counts = np.unique(regions[moving], return_counts=True)
    largest = names[np.argmax(counts)]
    reference = float(np.median(share[(regions == largest) & moving]))
    emphasis = {}
    for region in dict.fromkeys(regions.tolist()):
        members = (regions == region) & moving
        factor = np.sqrt(reference / np.median(share[members])) if members.any() else 1.0
        hand = REGION_EMPHASIS.get(str(region), 1.0)
        emphasis[region] = float(max(hand, min(factor, REGION_EMPHASIS_MAX)))
    return emphasis


def resolved_options(rig: FaceRig, options: DesignOptions) -> DesignOptions:
    """``options`` with the loss settings derived from the rig filled in.

    ``shape_floor_mm`` and ``far_skin_mm`` left at None take :func:`derived_shape_floor` and
    :func:`derived_far_skin`; given ones are kept. ``region_emphasis`` gives the regions it
    names their factor and the others :func:`derived_region_emphasis`'s (all of them when
    None), so ``facekit design --region-emphasis brow=3`` changes the brow alone.
    """
    floor = derived_shape_floor(rig) if options.shape_floor_mm is None else options.shape_floor_mm
    far = derived_far_skin(rig) if options.far_skin_mm is None else options.far_skin_mm
    emphasis = {**derived_region_emphasis(rig, floor), **(options.region_emphasis or {})}
    return replace(options, shape_floor_mm=floor, far_skin_mm=far, region_emphasis=emphasis)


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
#: Most a region's emphasis grows in one round (in all: :data:`REGION_EMPHASIS_MAX`) [-].
REGION_EMPHASIS_STEP = 2.0


def raise_region_emphasis(
    medians: Mapping[str, float],
    emphasis: Mapping[str, float],
    goal: float,
    lowest: Mapping[str, float] | None = None,
    least: float = 1.0,
) -> dict[str, float]:
    """Per-region multipliers of the blendshapes' loss weights for the next round.

    A region whose median relative error exceeds ``goal * REGION_GOAL_MARGIN`` gets its
    emphasis raised by the squared ratio (the loss weights are squared in the loss, so its
    shapes count about ``ratio^4`` more), at most :data:`REGION_EMPHASIS_STEP` per round and
    :data:`REGION_EMPHASIS_MAX` in all; the others keep theirs. Emphasis only grows: lowering
    a region that meets its goal would give its share to regions that already fail.

    The cap bounds the rounds' raise, the multiplier, at :data:`REGION_EMPHASIS_MAX` times
    ``least``, the least whole emphasis of any region (:func:`emphasis_ceiling`). The
    emphasis a region's loss weights already carry (its base,
    :func:`derived_region_emphasis` or the designer's) comes on top: the rig's lift makes a
    region whose shapes move little (the eyes of a rig without moving eyeballs, x2.83) count
    as much as the others, it is not a raise, and capping lift times raise left such a
    region x1.41 of room where the others had x4, so the region goal could not hold it:
    ``flame_face_no_eyes_cm`` ended with its eye at 0.198 and ``flame_static_eyes`` at
    0.192, and with other placement seeds of the same rigs at 0.204-0.206, over the goal
    (docs/design.md, "The rounds' cap bounds their raises, not the rig's lift").

    A region also slips behind when the others' raises take its share: with ``lowest`` (the
    least median each region reached in the earlier rounds), a region now above its own
    lowest median is raised by its slip measured on the goal's scale, ``(1 + (median -
    lowest) / aim)^2`` (the larger of the two growths), so the raises of the regions behind
    their goal do not buy their gain from a region that already met it (flame_static_eyes:
    the jaw met its goal at 0.110 and, never raised, slipped to 0.168 while the others rose
    x2-2.7; held, it ends at 0.120, overall 0.1675 -> 0.1623). On the goal's scale, not the
    region's own (``median / lowest``): a region far under its goal whose small median
    wobbles (the default face's nose, 0.015 -> 0.02) is not raised x2 at the others' cost
    (default face with teeth and tongue: 0.0384, against 0.0403 by the ratio, 0.0387 before).

    The cap bounds a region's emphasis against the least-emphasised region's (``least``:
    :func:`least_emphasis`), not in absolute terms: the loss does not change when every
    region's weight is multiplied by the same factor (the weight QP divides its data term by
    its scale, the refinement's damping is relative, the rounds compare losses under the same
    weights), so when every region is behind the goal and every one is raised, an absolute
    cap only demotes the region that reached it. A rig's lifted eye region (x2.83) met the cap
    in the first raise and fell behind the others as they rose toward it
    (``flame_face_no_eyes_cm``: eye 0.202 -> 0.189 with the cap relative to the least).

    Args:
        medians: region -> median relative error now [-].
        emphasis: region -> current multiplier (missing: 1).
        goal: the median relative error each region should stay under [-].
        lowest: region -> the least median relative error it reached in earlier rounds
            (missing: not held to an earlier level) [-].
        least: the least whole emphasis (base times multiplier) of any region now, the
            cap's unit (:func:`least_emphasis`; 1: the cap is absolute) [-].

    Raises:
        DesignError: ``goal`` or ``least`` is not positive, or a median or lowest level is
            negative or not finite.
    """
    if not goal > 0:
        raise DesignError(f"region goal must be > 0, got {goal!r}")
    if not (np.isfinite(least) and least > 0):
        raise DesignError(f"the least emphasis must be finite and > 0, got {least!r}")
    levels = [*medians.items(), *(lowest or {}).items()]  # a lowest level must not hide a median
    bad = {r: v for r, v in levels if not (np.isfinite(v) and v >= 0)}
    if bad:
        raise DesignError(
            f"median relative errors must be finite and >= 0, got {bad} (region -> value)"
        )
    aim = goal * REGION_GOAL_MARGIN
    out = dict(emphasis)
    for region, median in medians.items():
        current = out.get(region, 1.0)
        ratio = median / aim
        held = (lowest or {}).get(region)
        if held is not None and median > held:
            ratio = max(ratio, 1.0 + (median - held) / aim)
        growth = min(REGION_EMPHASIS_STEP, max(1.0, ratio**2))
        most = max(1.0, emphasis_ceiling(least))
        out[region] = max(current, min(most, current * growth))
    return out


def least_emphasis(
    regions: Iterable[str], emphasis: Mapping[str, float], base: Mapping[str, float] | None = None
) -> float:
    """The least whole emphasis (``base`` times ``emphasis``, missing: 1) among ``regions``.

    The unit of :data:`REGION_EMPHASIS_MAX`: a region's whole emphasis is at most that many
    times the least-emphasised region's (:func:`raise_region_emphasis`). A base below 1 (a
    designer's ``region_emphasis={"mouth": 0.25}``, which asks the mouth to count less)
    counts as 1 here, so it does not also cap every other region at x1; the derived bases are
    at least 1, so this changes nothing for them.

    Args:
        regions: the regions to take the least of.
        emphasis: region -> the command rounds' multiplier so far (missing: 1).
        base: region -> the emphasis already in the loss weights (missing: 1).

    Returns:
        The least whole emphasis [-]; 1 where ``regions`` is empty.
    """
    base = base or {}
    wholes = [max(base.get(r, 1.0), 1.0) * emphasis.get(r, 1.0) for r in regions]
    return float(min(wholes)) if wholes else 1.0


def emphasis_ceiling(least: float) -> float:
    """The most multiplier the command rounds may raise a region (or a shape) to [-].

    :data:`REGION_EMPHASIS_MAX` times the ``least`` whole emphasis
    (:func:`least_emphasis`); the emphasis a region's loss weights already carry comes on
    top (:func:`raise_region_emphasis`). The one home of the cap for
    :func:`raise_region_emphasis` and the shapes' own raises
    (:meth:`facekit.design.optimise.Emphasis.factors`).
    """
    return REGION_EMPHASIS_MAX * least


def vertex_loss_weights(
    rig: FaceRig, shape_weights: FloatArray, options: DesignOptions
) -> FloatArray:
    """(B, U) loss weight per vertex and blendshape.

    Mouth vertices weigh ``1 + options.mouth_weight``; the vertices a blendshape leaves still
    weigh :func:`still_skin_weights` of that near the skin it moves, rising to 1 far from it by
    :func:`far_skin_ramp` over ``options.far_skin_mm`` (None: :func:`derived_far_skin`).

    Args:
        rig: the face rig (regions labelled).
        shape_weights: (B,) from :func:`blendshape_loss_weights`.
        options: the settings.
    """
    mouth = np.where(rig.vertex_regions == "mouth", 1.0 + options.mouth_weight, 1.0)
    moved = np.linalg.norm(rig.displacements, axis=2) > MOVED_VERTEX_THRESHOLD
    near = still_skin_weights(shape_weights, options.unmoved_weight, options.unmoved_floor)
    far_mm = derived_far_skin(rig) if options.far_skin_mm is None else options.far_skin_mm
    start, end = (distance * 1e-3 for distance in far_mm)
    far = far_skin_ramp(rig.neutral, moved, start, end)
    still = near[:, None] + (1.0 - near[:, None]) * far
    return mouth[None, :] * np.where(moved, 1.0, still)
