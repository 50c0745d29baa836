"""The loss settings derived from the rig: its face scale, shape-size floor and far-skin ramp."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import region_of
from facekit.design.loss_weights import (
    FAR_SKIN_FRACTIONS,
    REGION_EMPHASIS,
    REGION_EMPHASIS_MAX,
    REGION_EMPHASIS_STEP,
    REGION_GOAL_MARGIN,
    SHAPE_FLOOR_FRACTION,
    blendshape_loss_weights,
    derived_far_skin,
    derived_region_emphasis,
    derived_shape_floor,
    least_emphasis,
    raise_region_emphasis,
    resolved_options,
    vertex_loss_weights,
)
from facekit.design.optimise import DesignOptions, build_design_problem
from facekit.errors import DesignError, RigError
from facekit.rig.edit import (
    freeze_components,
    move_rig,
    remove_components,
)
from facekit.rig.face_rig import FaceRig


def _with_displacements(rig: FaceRig, displacements: np.ndarray) -> FaceRig:
    return FaceRig(
        rig.neutral, rig.faces, rig.blendshape_names, displacements, rig.vertex_regions, rig.name
    )


def test_far_skin_ramp_is_a_fraction_of_the_face(face) -> None:  # type: ignore[no-untyped-def]
    start, end = derived_far_skin(face)
    scale_mm = face.face_scale * 1e3
    assert (start, end) == pytest.approx(tuple(f * scale_mm for f in FAR_SKIN_FRACTIONS))
    half = derived_far_skin(move_rig(face, scale=0.5))
    assert half == pytest.approx((start / 2, end / 2), rel=0.02)


def test_shape_floor_is_a_fraction_of_the_face(face) -> None:  # type: ignore[no-untyped-def]
    floor = derived_shape_floor(face)
    assert floor == pytest.approx(SHAPE_FLOOR_FRACTION * face.face_scale * 1e3)
    assert derived_shape_floor(move_rig(face, scale=2.0)) == pytest.approx(2 * floor, rel=0.01)
    # A shape at the floor and one below it weigh the same; above it, less.
    weights = blendshape_loss_weights(face)
    np.testing.assert_allclose(weights, blendshape_loss_weights(face, floor))
    assert not np.allclose(weights, blendshape_loss_weights(face, floor / 4))


def test_a_region_that_counts_less_in_the_loss_is_lifted(face) -> None:  # type: ignore[no-untyped-def]
    floor = derived_shape_floor(face)
    emphasis = derived_region_emphasis(face, floor)
    assert set(emphasis) == {region_of(n) for n in face.blendshape_names}
    assert emphasis["mouth"] == 1.0, "the region with the most shapes is the reference"
    for region, factor in emphasis.items():
        assert factor >= REGION_EMPHASIS.get(region, 1.0)
    # Without eyeball geometry (removed, or left still) the gaze shapes move only lid skin:
    # they count less, and the eye region is lifted; the other regions keep theirs.
    for eyeless in (remove_components(face, "eyeball"), freeze_components(face, "eyeball")):
        lifted = derived_region_emphasis(eyeless, derived_shape_floor(eyeless))
        assert lifted["eye"] > 1.5 and emphasis["eye"] == 1.0
        assert {r: e for r, e in lifted.items() if r != "eye"} == pytest.approx(
            {r: e for r, e in emphasis.items() if r != "eye"}
        )
    # Smaller eye shapes count less and are lifted more, up to the cap.
    eye = np.array([region_of(n) == "eye" for n in face.blendshape_names])
    lifts = []
    for factor in (0.5, 0.2, 0.1):
        displacements = face.displacements.copy()
        displacements[eye] *= factor
        lifts.append(derived_region_emphasis(_with_displacements(face, displacements), floor))
    eye_lifts = [lift["eye"] for lift in lifts]
    assert eye_lifts == sorted(eye_lifts) and eye_lifts[-1] > 1.0
    assert eye_lifts[-1] == REGION_EMPHASIS_MAX, "a tenth the size: the cap"
    # The loss weights' default emphasis is this one.
    np.testing.assert_allclose(
        blendshape_loss_weights(face), blendshape_loss_weights(face, floor, emphasis)
    )


def test_design_problem_uses_and_notes_the_derived_settings(face) -> None:  # type: ignore[no-untyped-def]
    problem = build_design_problem(face, DesignOptions.draft())
    floor = derived_shape_floor(face)
    assert problem.options.shape_floor_mm == pytest.approx(floor)
    assert problem.options.far_skin_mm == pytest.approx(derived_far_skin(face))
    assert problem.options.region_emphasis == derived_region_emphasis(face, floor)
    derived = [n for n in problem.notes if n.startswith("loss derived from the rig")]
    assert len(derived) == 1 and f"{floor:.2f} mm" in derived[0]
    np.testing.assert_allclose(
        problem.vertex_weights, vertex_loss_weights(face, problem.shape_weights, DesignOptions())
    )
    assert resolved_options(face, DesignOptions.draft()) == problem.options
    # Given settings are kept and not noted.
    flat = dict.fromkeys(derived_region_emphasis(face, floor), 1.0)
    given = DesignOptions.draft(shape_floor_mm=5.0, far_skin_mm=(10.0, 20.0), region_emphasis=flat)
    problem = build_design_problem(face, given)
    assert (problem.options.shape_floor_mm, problem.options.far_skin_mm) == (5.0, (10.0, 20.0))
    assert problem.options.region_emphasis == flat
    np.testing.assert_allclose(problem.shape_weights, blendshape_loss_weights(face, 5.0, {}))
    assert not [n for n in problem.notes if n.startswith("loss derived")]


def test_given_region_emphasis_replaces_the_derived_one_region_by_region(face) -> None:  # type: ignore[no-untyped-def]
    floor = derived_shape_floor(face)
    derived = derived_region_emphasis(face, floor)
    lifted = max(derived, key=lambda region: derived[region] / REGION_EMPHASIS.get(region, 1.0))
    assert derived[lifted] > REGION_EMPHASIS.get(lifted, 1.0), "the default face lifts a region"
    resolved = resolved_options(face, DesignOptions.draft(region_emphasis={"brow": 3.0}))
    assert resolved.region_emphasis == {**derived, "brow": 3.0}
    # The note names the lifted regions the designer left to the rig, not the ones given.
    kept = build_design_problem(face, DesignOptions.draft(region_emphasis={"brow": 3.0})).notes
    assert any(f"{lifted} x{derived[lifted]:.2f}" in note for note in kept)
    given = build_design_problem(face, DesignOptions.draft(region_emphasis={lifted: 1.0})).notes
    assert not any(f"{lifted} x" in note for note in given)


def test_a_rig_that_moves_nothing_is_refused(face) -> None:  # type: ignore[no-untyped-def]
    still = _with_displacements(face, np.zeros_like(face.displacements))
    with pytest.raises(RigError, match="moves any vertex"):
        derived_shape_floor(still)
    with pytest.raises(RigError, match="moves any vertex"):
        derived_far_skin(still)
    with pytest.raises(DesignError, match="moves any vertex"):
        derived_region_emphasis(still, 8.0)


def test_derived_settings_validate() -> None:
    assert DesignOptions().shape_floor_mm is None and DesignOptions().far_skin_mm is None
    with pytest.raises(DesignError, match="shape_floor_mm"):
        DesignOptions(shape_floor_mm=0.0)
    assert DesignOptions(shape_floor_mm=6).shape_floor_mm == 6


def test_the_rounds_cap_their_raise_and_the_rigs_lift_comes_on_top() -> None:
    behind = {"eye": 10.0, "brow": 10.0, "jaw": 0.0}
    # The cap bounds the multiplier (x4 the least whole emphasis); the base is not in it.
    raised = raise_region_emphasis(behind, {"eye": 3.0, "brow": 1.0}, goal=0.2)
    assert raised["eye"] == REGION_EMPHASIS_MAX, "one step (x2) would pass the cap"
    assert raised["brow"] == REGION_EMPHASIS_STEP
    assert raised["jaw"] == 1.0, "a region that meets its goal keeps its emphasis"
    # Emphasis only grows, even where a raise would pass the cap.
    assert raise_region_emphasis(behind, {"eye": 5.0}, goal=0.2)["eye"] == 5.0
    # The cap's unit is the least whole emphasis.
    assert raise_region_emphasis(behind, {"eye": 3.0}, goal=0.2, least=2.0)["eye"] == 6.0
    aim = 0.2 * REGION_GOAL_MARGIN
    assert raise_region_emphasis({"nose": aim * 1.2}, {}, goal=0.2)["nose"] == pytest.approx(1.44)


def test_a_region_that_slips_above_its_own_lowest_median_is_raised() -> None:
    aim = 0.2 * REGION_GOAL_MARGIN
    medians = {"jaw": aim * 0.8, "eye": aim * 0.5, "nose": aim * 1.1, "brow": aim * 0.03}
    lowest = {"jaw": aim * 0.5, "eye": aim * 0.5, "nose": aim * 0.5, "brow": aim * 0.01}
    raised = raise_region_emphasis(medians, {"jaw": 1.5}, goal=0.2, lowest=lowest)
    assert raised["jaw"] == pytest.approx(1.5 * 1.3**2), "under the goal, but slipped 0.3 aim"
    assert raised["eye"] == 1.0, "at its lowest level: no raise"
    assert raised["nose"] == REGION_EMPHASIS_STEP, "the larger growth (1.6^2), one step"
    # A small median that triples but moves 0.02 aim is measured on the goal's scale.
    assert raised["brow"] == pytest.approx(1.02**2)
    # Without a lowest level a region under the goal is never raised (the rule before).
    assert raise_region_emphasis(medians, {}, goal=0.2)["jaw"] == 1.0
    # The cap holds for the slip's raise too.
    capped = raise_region_emphasis(medians, {"jaw": 3.0}, 0.2, lowest=lowest)
    assert capped["jaw"] == REGION_EMPHASIS_MAX
    # A slip of a whole aim or more takes the full step.
    assert raise_region_emphasis({"jaw": aim}, {}, 0.2, lowest={"jaw": 0.0})["jaw"] == 2.0


def test_the_cap_is_relative_to_the_least_emphasised_region() -> None:
    # Every region behind its goal and raised: the eye, lifted x2.83 by the rig, rises with
    # the others instead of falling behind them.
    behind = {"eye": 10.0, "mouth": 10.0, "jaw": 10.0}
    base = {"eye": 2.83}
    emphasis = {"eye": REGION_EMPHASIS_MAX / 2.83, "mouth": 2.0, "jaw": 2.0}
    least = least_emphasis(behind, emphasis, base)
    assert least == 2.0, "mouth and jaw: base 1 x 2"
    raised = raise_region_emphasis(behind, emphasis, 0.2, least=least)
    assert raised["eye"] == pytest.approx(2 * REGION_EMPHASIS_MAX / 2.83), "one step (x2)"
    assert raised["mouth"] == raised["jaw"] == 4.0, "one step (x2) each"
    # With the least at 1 (a region not raised, no lift) the cap is x4, as before.
    assert least_emphasis({"eye": 1.0, "nose": 1.0}, {"eye": 3.0}) == 1.0
    assert raise_region_emphasis(behind, {"eye": 3.0}, 0.2)["eye"] == REGION_EMPHASIS_MAX
    assert least_emphasis((), {"eye": 3.0}) == 1.0
    with pytest.raises(DesignError, match=r"least emphasis must be finite and > 0, got 0\.0"):
        raise_region_emphasis(behind, emphasis, 0.2, least=0.0)


def test_raising_the_emphasis_refuses_bad_levels() -> None:
    with pytest.raises(DesignError, match="region goal must be > 0"):
        raise_region_emphasis({"jaw": 0.1}, {}, goal=0.0)
    with pytest.raises(DesignError, match=r"finite and >= 0, got \{'jaw': nan\}"):
        raise_region_emphasis({"jaw": float("nan")}, {}, goal=0.2)
    with pytest.raises(DesignError, match=r"finite and >= 0.*'eye': -0\.1"):
        raise_region_emphasis({"jaw": 0.1}, {}, goal=0.2, lowest={"eye": -0.1})
    with pytest.raises(DesignError, match=r"finite and >= 0, got \{'jaw': nan\}"):
        # a region's lowest level must not hide its bad median
        raise_region_emphasis({"jaw": float("nan")}, {}, goal=0.2, lowest={"jaw": 0.1})


def test_an_eyeless_rig_is_told_its_eye_region_was_lifted(face) -> None:  # type: ignore[no-untyped-def]
    eyeless = remove_components(face, "eyeball")
    notes = build_design_problem(eyeless, DesignOptions.draft()).notes
    derived = [n for n in notes if n.startswith("loss derived from the rig")]
    assert len(derived) == 1 and "lifted where the shapes count less" in derived[0]
    assert "eye x1.9" in derived[0] or "eye x2" in derived[0], derived[0]
    assert any("eyelid handles instead" in n for n in notes), "the eye budget goes to the lids"
