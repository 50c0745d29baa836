"""The design optimiser end to end on the project's default face (draft settings, for speed)."""

from __future__ import annotations

import re

import numpy as np
import pytest

from facekit.design.layout import parse_layout
from facekit.design.loss_weights import (
    REGION_EMPHASIS_MAX,
    REGION_EMPHASIS_STEP,
    REGION_GOAL_MARGIN,
    blendshape_loss_weights,
    derived_region_emphasis,
    emphasis_ceiling,
    far_skin_ramp,
    least_emphasis,
    raise_region_emphasis,
    still_skin_weights,
)
from facekit.design.optimise import (
    OWN_GOAL_SHAPES,
    Emphasis,
    build_design_problem,
    design_robot,
    missed_goals,
    raise_emphasis,
    solve_design,
)
from facekit.design.options import DesignOptions
from facekit.design.validation import motion_space_report
from facekit.errors import DesignError, InvalidChoiceError
from facekit.kinematics import skin_displacements
from facekit.tolerances import MOVED_VERTEX_THRESHOLD, RANGE_CROSSING_TIME_S


@pytest.fixture(scope="module")
def face(default_face):  # type: ignore[no-untyped-def]
    return default_face


@pytest.fixture(scope="module")
def result(default_draft_design):  # type: ignore[no-untyped-def]
    """The default face's draft design (the session's, shared with other test modules)."""
    return default_draft_design


def test_paper_topology(result) -> None:  # type: ignore[no-untyped-def]
    spec = result.spec
    groups = [p.group for p in spec.control_points]
    assert len(spec.control_points) == 21
    assert {g: groups.count(g) for g in set(groups)} == {
        "brow": 4, "eyelid": 4, "eyeball": 2, "nose": 2, "cheek": 2, "mouth": 6, "jaw": 1,
    }  # fmt: skip
    assert len(spec.actuators) <= 31
    assert [a.module for a in spec.actuators].count("neck") == 3
    driven = {a.control_point for a in spec.actuators if a.module != "neck"}
    assert driven == {p.name for p in spec.control_points}, "every control point has a servo"


def test_reached_blendshapes_are_forward_kinematics_of_commands(result) -> None:  # type: ignore[no-untyped-def]
    spec = result.spec
    limits = spec.command_limits
    assert np.all(spec.blendshape_commands >= limits[:, 0] - 1e-12)
    assert np.all(spec.blendshape_commands <= limits[:, 1] + 1e-12)
    pivots, frames, bounds = spec.control_point_arrays()
    poses = spec.poses_from_commands(spec.blendshape_commands)
    np.testing.assert_allclose(
        skin_displacements(spec.neutral, spec.weights, pivots, frames, poses),
        spec.blendshapes,
        atol=1e-12,
    )
    assert np.all(poses >= bounds[None, :, :, 0] - 1e-9) and np.all(
        poses <= bounds[None, :, :, 1] + 1e-9
    )


def test_servos_cross_their_range_within_40_ms(result) -> None:  # type: ignore[no-untyped-def]
    spec = result.spec
    speed = spec.servo_model.degrees_per_second
    for actuator in spec.actuators:
        if actuator.module == "neck":
            continue
        travel = abs(
            float(
                actuator.servo_angle_deg(actuator.upper) - actuator.servo_angle_deg(actuator.lower)
            )
        )
        assert travel / speed <= RANGE_CROSSING_TIME_S + 1e-9, actuator.name


def test_design_moves_the_face_much_better_than_standing_still(result, face) -> None:  # type: ignore[no-untyped-def]
    report = result.report
    assert report.relative_error < 0.35
    for region, row in report.regions.items():
        assert row["median_relative"] < 0.6, region
    assert set(report.to_dict()) >= {
        "blendshapes",
        "regions",
        "relative_error",
        "control_points",
        "actuators",
        "seconds",
    }
    jaw_open = face.blendshape_names.index("jawOpen")
    reached = result.spec.blendshapes[jaw_open]
    target = face.displacements[jaw_open]
    moved = np.linalg.norm(target, axis=1) > 1e-3
    cosine = np.sum(reached[moved] * target[moved]) / (
        np.linalg.norm(reached[moved]) * np.linalg.norm(target[moved])
    )
    assert cosine > 0.95, "jawOpen moves the jaw the same way as the rig"


def test_deterministic(face) -> None:  # type: ignore[no-untyped-def]
    options = DesignOptions.draft(
        budget={"jaw": 1, "eyeball": 2, "mouth": 2}, max_actuators=12, neck=False
    )
    first = design_robot(face, options)
    second = design_robot(face, options)
    np.testing.assert_array_equal(first.spec.blendshape_commands, second.spec.blendshape_commands)
    np.testing.assert_array_equal(first.spec.weights, second.spec.weights)


def test_no_couplings_means_one_control_point_per_servo(face) -> None:  # type: ignore[no-untyped-def]
    # Three servos for a mouth pair: one is left after each twin's first. With couplings off
    # it may not drive both twins (before: it did, the twin a coupling in the spec).
    options = DesignOptions.draft(budget={"mouth": 2}, max_actuators=3, neck=False, max_couplings=0)
    spec = design_robot(face, options).spec
    assert len(spec.actuators) == 3
    assert all(not a.couplings for a in spec.actuators), [
        (a.name, [c.control_point for c in a.couplings]) for a in spec.actuators
    ]


def test_layout_fixed_points_keep_their_bounds(face) -> None:  # type: ignore[no-untyped-def]
    corner = int(np.argmax(np.linalg.norm(face.displacement("mouthSmileLeft"), axis=1)))
    layout = parse_layout(
        {
            "budget": {"jaw": 1, "eyeball": 2, "mouth": 2},
            "control_points": [
                {
                    "name": "corner_left",
                    "group": "mouth",
                    "vertex": corner,
                    "translation_bounds_mm": 3,
                    "rotation_bounds_deg": 5,
                }
            ],
        },
        face,
    )
    spec = design_robot(face, DesignOptions.draft(max_actuators=12, neck=False), layout).spec
    names = [p.name for p in spec.control_points]
    assert "corner_left" in names and len(names) == 5
    fixed = spec.control_points[names.index("corner_left")]
    np.testing.assert_array_equal(fixed.translation_bounds_mm, np.full((3, 2), [-3.0, 3.0]))
    poses = spec.poses_from_commands(spec.blendshape_commands)[:, names.index("corner_left")]
    assert np.all(np.abs(poses[:, 3:]) <= 3e-3 + 1e-9), "servos stay inside the designer's bounds"


def test_infeasible_budgets(face) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(DesignError, match="cannot drive 21 control points"):
        design_robot(face, DesignOptions.draft(max_actuators=20))
    with pytest.raises(DesignError, match=r"\(--max-actuators\), or no neck \(--no-neck\)$"):
        design_robot(face, DesignOptions.draft(max_actuators=2))  # never "at most -1"
    with pytest.raises(
        DesignError,
        match=r"^invalid design options: max_influences = 0 \(must be a whole number >= 1\)$",
    ):
        DesignOptions(max_influences=0)
    with pytest.raises(InvalidChoiceError, match="valid choices: clarabel"):
        DesignOptions(weight_solver="gurobi")


def test_problem_is_inspectable_before_solving(face) -> None:  # type: ignore[no-untyped-def]
    problem = build_design_problem(
        face,
        DesignOptions.draft(
            budget={"jaw": 1, "eyeball": 2, "brow": 2}, max_actuators=10, neck=False
        ),
    )
    assert [p.group for p in problem.control_points].count("brow") == 2
    weights = problem.influences.dense(len(problem.control_points))
    assert np.all(weights >= 0) and np.all(weights.sum(axis=1) <= 1 + 1e-9)
    result = solve_design(problem)
    assert result.history and "commands" in result.history[-1]


def test_still_skin_weighs_the_same_in_millimetres_for_every_shape() -> None:
    shape_weights = np.array([1.0, 2.0, 0.5, 40.0])
    still = still_skin_weights(shape_weights, largest=0.8, floor=0.01)
    # The largest shape (least weight, 0.5) gets 0.8; a shape weighted twice as much a quarter.
    np.testing.assert_allclose(still[:3], [0.2, 0.05, 0.8])
    assert still[3] == 0.01, "the floor holds for a tiny shape"
    assert np.all(still_skin_weights(shape_weights, largest=0.0, floor=0.05) == 0.0)


def test_problem_weights_still_skin_per_shape(face) -> None:  # type: ignore[no-untyped-def]
    options = DesignOptions(unmoved_weight=0.5, unmoved_floor=0.1, far_skin_mm=(15.0, 30.0))
    problem = build_design_problem(face, options)
    moved = np.linalg.norm(face.displacements, axis=2) > MOVED_VERTEX_THRESHOLD
    near = still_skin_weights(problem.shape_weights, 0.5, 0.1)
    far = far_skin_ramp(face.neutral, moved, 0.015, 0.030)
    mouth = face.vertex_regions == "mouth"
    for b in range(len(face.blendshape_names)):
        still = ~moved[b] & ~mouth
        expected = near[b] + (1.0 - near[b]) * far[b, still]
        np.testing.assert_allclose(problem.vertex_weights[b, still], expected)
        assert np.any(far[b, still] == 0.0) and np.any(far[b, still] == 1.0)
    assert problem.vertex_weights[moved & ~mouth[None, :]].min() == 1.0


def test_far_skin_ramp_rises_with_the_distance_from_the_moving_skin() -> None:
    neutral = np.array([[0.0, 0, 0], [0.005, 0, 0], [0.02, 0, 0], [0.03, 0, 0], [0.1, 0, 0]])
    moved = np.array([[True, False, False, False, False], [False] * 5])
    ramp = far_skin_ramp(neutral, moved, 0.01, 0.04)
    np.testing.assert_allclose(ramp[0], [0.0, 0.0, 1 / 3, 2 / 3, 1.0])
    assert np.all(ramp[1] == 0.0), "a shape that moves nothing has no far skin"


def test_region_emphasis_raises_only_regions_behind_their_goal() -> None:
    aim = 0.2 * REGION_GOAL_MARGIN
    medians = {"brow": aim * 1.2, "mouth": aim * 0.5, "nose": aim * 10, "eye": aim * 1.1}
    raised = raise_region_emphasis(medians, {"mouth": 1.5, "eye": 3.5}, goal=0.2)
    assert raised["brow"] == pytest.approx(1.44)
    assert raised["mouth"] == 1.5, "a region that meets its goal keeps its emphasis"
    assert raised["nose"] == REGION_EMPHASIS_STEP, "at most one step per round"
    assert raised["eye"] == REGION_EMPHASIS_MAX, "at most the cap in all"
    assert raise_region_emphasis({"jaw": 0.01}, {}, goal=0.2) == {"jaw": 1.0}


def test_region_emphasis_weighs_a_region_more(face) -> None:  # type: ignore[no-untyped-def]
    plain = blendshape_loss_weights(face, 8.0, {})
    brow = np.array([n.startswith("brow") for n in face.blendshape_names])
    heavier = blendshape_loss_weights(face, 8.0, {"brow": 3.0})
    np.testing.assert_allclose(
        heavier[brow] / heavier[~brow].max(), 3 * plain[brow] / plain[~brow].max()
    )
    assert heavier.max() == 1.0
    np.testing.assert_allclose(
        blendshape_loss_weights(face, 8.0),
        blendshape_loss_weights(face, 8.0, derived_region_emphasis(face, 8.0)),
    )


def test_still_skin_options_are_checked() -> None:
    with pytest.raises(DesignError, match="unmoved_floor"):
        DesignOptions(unmoved_floor=1.5)


def test_region_options_are_checked() -> None:
    with pytest.raises(InvalidChoiceError, match="eye, brow, nose, cheek, mouth, jaw"):
        DesignOptions(region_emphasis={"forehead": 2.0})
    with pytest.raises(DesignError, match=r"region_emphasis\['brow'\] must be > 0"):
        DesignOptions(region_emphasis={"brow": 0.0})
    with pytest.raises(DesignError, match=r"region_emphasis\['nose'\] must be > 0"):
        DesignOptions(region_emphasis={"nose": "much"})  # type: ignore[dict-item]
    for far in [(30.0, 15.0), (10.0,), "near", (-1.0, 5.0)]:
        with pytest.raises(DesignError, match="far_skin_mm"):
            DesignOptions(far_skin_mm=far)  # type: ignore[arg-type]
    assert DesignOptions(far_skin_mm=[10, 20]).far_skin_mm == (10.0, 20.0)  # type: ignore[arg-type]
    with pytest.raises(DesignError, match="region_goal"):
        DesignOptions(region_goal=-0.1)
    with pytest.raises(DesignError, match="overall_goal"):
        DesignOptions(overall_goal=0.0)
    with pytest.raises(DesignError, match="extra_command_rounds"):
        DesignOptions(extra_command_rounds=-1)
    assert DesignOptions.draft().extra_command_rounds == 0, "a draft spends no extra rounds"


def test_options_that_are_not_finite_or_whole_are_named_with_their_value_and_rule() -> None:
    inf = float("inf")
    for name, value, rule in (
        ("shape_floor_mm", inf, "a finite number > 0, or None"),
        ("overall_goal", inf, "a finite number > 0, or None"),
        ("region_goal", float("nan"), "a finite number > 0, or None"),
        ("smoothness", inf, "a finite number >= 0"),
        ("far_skin_mm", (1.0, inf), "two finite distances 0 <= start < end, or None"),
        ("max_actuators", 2.5, "a whole number >= 1"),
        ("command_rounds", True, "a whole number >= 1"),
    ):
        shown = re.escape(f"{name} = {value!r} (must be {rule})")
        with pytest.raises(DesignError, match=rf"^invalid design options: {shown}$"):
            DesignOptions(**{name: value})  # type: ignore[arg-type]
    with pytest.raises(DesignError, match=r"max_couplings = -1 \(.*\); unmoved_floor = 1\.5"):
        DesignOptions(max_couplings=-1, unmoved_floor=1.5)
    assert DesignOptions(max_actuators=np.int64(20)).max_actuators == 20  # type: ignore[arg-type]


def test_missed_goals_names_the_overall_error_and_each_region_behind() -> None:
    names, reached, targets = _shapes_reached(
        {"jawOpen": 0.1, "mouthClose": 0.1, "browInnerUp": 0.3, "eyeBlinkLeft": 0.1}
    )
    report = motion_space_report(names, reached, targets, 0, 0, 0.0)
    both = DesignOptions(overall_goal=0.12, region_goal=0.2)
    assert missed_goals(report, both) == [
        "overall 0.173 > 0.12", "brow 0.300 > 0.2"
    ]  # fmt: skip
    assert missed_goals(report, DesignOptions(overall_goal=0.2)) == ["brow 0.300 > 0.2"]
    assert missed_goals(report, DesignOptions(region_goal=0.5, overall_goal=0.2)) == []
    unset = DesignOptions(overall_goal=None, region_goal=None)
    assert missed_goals(report, unset) == []
    # In the extra rounds the goals are the aim the emphasis steers to (x REGION_GOAL_MARGIN).
    near = DesignOptions(overall_goal=0.18, region_goal=0.32)
    assert missed_goals(report, near) == []
    assert missed_goals(report, near, REGION_GOAL_MARGIN) == [
        "overall 0.173 > 0.162", "brow 0.300 > 0.288"
    ]  # fmt: skip
    with pytest.raises(DesignError, match=r"margin must be in \(0, 1\], got 1\.5"):
        missed_goals(report, near, 1.5)


def test_extra_rounds_run_only_while_a_goal_is_missed(face) -> None:  # type: ignore[no-untyped-def]
    draft = {"pose_rounds": 1, "command_rounds": 2, "gauss_newton_steps": 2}
    met = design_robot(face, DesignOptions(**draft, extra_command_rounds=2, overall_goal=0.9))
    without = design_robot(face, DesignOptions(**draft, extra_command_rounds=0))
    rounds = [line for line in met.history if line.startswith("commands ")]
    assert len(rounds) == 2 and not any("misses" in line for line in met.history)
    np.testing.assert_array_equal(met.spec.blendshape_commands, without.spec.blendshape_commands)
    missed = design_robot(face, DesignOptions(**draft, extra_command_rounds=2, overall_goal=1e-3))
    extra = [line for line in missed.history if "misses overall" in line]
    assert extra and extra[0].startswith("commands: after 2 rounds the design misses overall")
    ran = [line for line in missed.history if line.startswith("commands ")]
    # every round runs while the goal is missed, unless one stops lowering the loss
    assert len(ran) == 4 or any("did not lower the loss" in line for line in missed.history)
    assert len(ran) > 2
    if len(ran) == 4:  # past the first extra round, the rounds go on to the aim
        assert any(
            line.startswith("commands: after 3 rounds the design misses its aim overall")
            for line in missed.history
        ), missed.history


def test_a_later_round_that_misses_a_goal_an_earlier_one_met_is_not_kept(  # type: ignore[no-untyped-def]
    face, monkeypatch
) -> None:
    import facekit.design.optimise as optimise

    draft = {"pose_rounds": 1, "gauss_newton_steps": 2, "overall_goal": None}
    # Rounds 2 and 3 decide: round 2 misses, round 3 meets every goal but not the aim, so a
    # fourth runs; the fourth misses a goal again: the design is round 3's.
    script = iter([["overall"], [], ["aim"], ["brow 0.210 > 0.2"]])
    asked: list[float] = []

    def scripted(report, options, margin=1.0):  # type: ignore[no-untyped-def]
        asked.append(margin)
        return next(script)

    monkeypatch.setattr(optimise, "missed_goals", scripted)
    going_on = design_robot(face, DesignOptions(**draft, command_rounds=2, extra_command_rounds=2))
    monkeypatch.undo()
    third = design_robot(face, DesignOptions(**draft, command_rounds=3, extra_command_rounds=0))
    np.testing.assert_array_equal(going_on.spec.blendshape_commands, third.spec.blendshape_commands)
    # the fourth round lowered the loss, and was refused for its missed goal
    assert not any("did not lower the loss" in line for line in going_on.history)
    assert any(
        "misses brow 0.210 > 0.2; keeping round 3, which met every goal" in line
        for line in going_on.history
    ), going_on.history
    assert asked == [1.0, 1.0, REGION_GOAL_MARGIN, 1.0]


def test_the_overall_goal_steers_without_a_region_goal(face) -> None:  # type: ignore[no-untyped-def]
    draft = {"pose_rounds": 1, "command_rounds": 2, "gauss_newton_steps": 2}
    result = design_robot(
        face, DesignOptions(**draft, extra_command_rounds=1, region_goal=None, overall_goal=1e-3)
    )
    assert any(line.startswith("emphasis: overall x") for line in result.history), result.history


def test_regions_behind_the_goal_weigh_more_in_later_rounds(face) -> None:  # type: ignore[no-untyped-def]
    options = DesignOptions.draft(command_rounds=3, region_goal=1e-3)
    result = design_robot(face, options)
    raised = [line for line in result.history if line.startswith("emphasis:")]
    assert len(raised) == 1, result.history
    # every region is behind 0.001, and so is each blink on its own
    assert raised[0].count(f"x{REGION_EMPHASIS_STEP:.2f}") == 6 + len(OWN_GOAL_SHAPES)
    assert set(result.raised_emphasis.values()) == {REGION_EMPHASIS_STEP}
    assert len(result.raised_emphasis) == 6
    assert result.raised_shape_emphasis == dict.fromkeys(OWN_GOAL_SHAPES, REGION_EMPHASIS_STEP)


def _shapes_reached(errors: dict[str, float]) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Names, reached and targets (B, 2, 3) whose relative errors are ``errors``."""
    names = tuple(errors)
    targets = np.zeros((len(names), 2, 3))
    targets[:, :, 0] = 0.004
    reached = targets * (1.0 - np.array(list(errors.values())))[:, None, None]
    return names, reached, targets


def test_shapes_with_a_goal_of_their_own_are_raised_one_by_one() -> None:
    aim = 0.2 * REGION_GOAL_MARGIN
    # The eye region's median (three shapes) meets the goal; the left blink alone does not.
    errors = {"eyeBlinkLeft": aim * 1.2, "eyeBlinkRight": aim * 0.5, "eyeWideLeft": aim * 0.5,
              "eyeSquintLeft": aim * 3.0, "jawOpen": aim * 0.1}  # fmt: skip
    names, reached, targets = _shapes_reached(errors)
    raised = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.2)
    assert raised.regions == {"eye": 1.0, "jaw": 1.0}, "the eye median (0.5 aim) meets it"
    assert raised.shapes["eyeBlinkLeft"] == pytest.approx(1.44)
    assert raised.shapes["eyeBlinkRight"] == 1.0
    assert "eyeSquintLeft" not in raised.shapes, "only the shapes with a goal of their own"
    again = raise_emphasis(raised, names, reached, targets, 0.2)
    assert again.shapes["eyeBlinkLeft"] == pytest.approx(1.44**2), "raised again while behind"
    np.testing.assert_allclose(
        Emphasis({"eye": 2.0}, {"eyeBlinkLeft": 1.5}).factors(names), [3.0, 2.0, 2.0, 2.0, 1.0]
    )
    capped = Emphasis({"eye": REGION_EMPHASIS_MAX}, {"eyeBlinkLeft": 2.0}).factors(names)
    assert capped[0] == REGION_EMPHASIS_MAX, "region and own together stay under the cap"


def test_a_region_weighed_down_by_the_designer_does_not_cap_the_others() -> None:
    # region_emphasis={"mouth": 0.25} asks the mouth to count less; it is no unit of the cap:
    # a region behind its goal is still raised (before: least 0.25 capped everyone at x1).
    aim = 0.2 * REGION_GOAL_MARGIN
    base = {"mouth": 0.25}
    assert least_emphasis(["mouth", "eye"], {}, base) == 1.0
    raised = raise_region_emphasis(
        {"eye": aim * 1.2, "mouth": aim * 0.5}, {}, 0.2, least=least_emphasis(
            ["mouth", "eye"], {}, base)
    )  # fmt: skip
    assert raised["eye"] == pytest.approx(1.44), "raised by the squared ratio"
    assert raised.get("mouth", 1.0) == 1.0
    assert emphasis_ceiling(2.0) == 2.0 * REGION_EMPHASIS_MAX, "x4 the least (2)"


def test_the_rounds_cap_each_region_against_the_least_emphasised_one() -> None:
    aim = 0.2 * REGION_GOAL_MARGIN
    names, reached, targets = _shapes_reached({"eyeWideLeft": aim * 3, "jawOpen": aim * 3})
    # The eye lifted x2.83 and raised x1.41; the jaw raised x2: the least is the jaw's 2.
    emphasis = Emphasis({"eye": REGION_EMPHASIS_MAX / 2.83, "jaw": 2.0}, {})
    raised = raise_emphasis(emphasis, names, reached, targets, 0.2, {"eye": 2.83})
    assert raised.regions["eye"] == pytest.approx(2 * REGION_EMPHASIS_MAX / 2.83), "one step"
    assert raised.regions["jaw"] == 4.0
    # A blink's own raise stops at x4 of the least-emphasised region too.
    blink = Emphasis({"eye": 2.0, "jaw": 2.0}, {"eyeBlinkLeft": 4.0})
    factors = blink.factors(("eyeBlinkLeft", "eyeWideLeft", "jawOpen"))
    np.testing.assert_allclose(factors, [2 * REGION_EMPHASIS_MAX, 2.0, 2.0])


def test_the_rigs_lift_is_not_in_the_rounds_cap() -> None:
    # A rig without moving eyeballs lifts its eye x2.83 (its shapes move only lid skin);
    # the lift makes the eye count as much as the others and is not a raise: the rounds may
    # raise the eye as far as any region (before: lift times raise at most x4, the eye had
    # x1.41 of room while the others had x4, and stayed behind its goal).
    aim = 0.2 * REGION_GOAL_MARGIN
    names, reached, targets = _shapes_reached(
        {"eyeWideLeft": aim * 3, "eyeBlinkLeft": aim * 3, "jawOpen": 0.0}
    )
    lifted = {"eye": 2.83}
    emphasis = Emphasis({"eye": REGION_EMPHASIS_MAX / 2.83}, {})
    raised = raise_emphasis(emphasis, names, reached, targets, 0.2, lifted)
    assert raised.regions["eye"] == pytest.approx(2 * REGION_EMPHASIS_MAX / 2.83), "one step"
    again = raise_emphasis(raised, names, reached, targets, 0.2, lifted)
    assert again.regions["eye"] == REGION_EMPHASIS_MAX, "up to x4 the least (the jaw's 1)"
    # A shape's own raise: region raise and own raise together at most x4 the least.
    assert again.shapes["eyeBlinkLeft"] == pytest.approx(REGION_EMPHASIS_STEP)
    factors = again.factors(names, lifted)
    np.testing.assert_allclose(factors, [REGION_EMPHASIS_MAX, REGION_EMPHASIS_MAX, 1.0])
    plain = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.2)
    assert plain.shapes["eyeBlinkLeft"] == REGION_EMPHASIS_STEP, "FLAME: no lift, no change"


def test_a_missed_overall_goal_adds_the_overall_error_to_the_weights() -> None:
    names, reached, targets = _shapes_reached({"jawOpen": 0.3, "eyeWideLeft": 0.0})
    unsteered = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.9)
    assert unsteered.overall == 1.0, "without an overall goal the overall emphasis stays"
    report = motion_space_report(names, reached, targets, 0, 0, 0.0)
    goal = report.relative_error / 1.2
    steered = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.9, overall_goal=goal)
    assert steered.overall == pytest.approx(1.44), "(overall / goal)^2"
    far = raise_emphasis(steered, names, reached, targets, 0.9, overall_goal=goal / 10)
    assert far.overall == pytest.approx(1.44 * REGION_EMPHASIS_STEP), "one step a round"
    met = raise_emphasis(steered, names, reached, targets, 0.9, overall_goal=1.0)
    assert met.overall == steered.overall, "a met goal keeps it"
    # however many rounds miss it, the overall emphasis stops at the regions' cap
    capped = steered
    for _ in range(20):
        capped = raise_emphasis(capped, names, reached, targets, 0.9, overall_goal=goal / 10)
    assert capped.overall == REGION_EMPHASIS_MAX
    # The weights: w_b^2 + (e - 1) mean(w^2); at e = 1 exactly the region-weighted ones.
    weights = np.array([2.0, 1.0])
    emphasis = Emphasis({"jaw": 1.5}, {})
    np.testing.assert_array_equal(
        emphasis.weights(weights, names), weights * emphasis.factors(names)
    )
    overall = emphasis._replace(overall=3.0).weights(weights, names)
    np.testing.assert_allclose(overall**2, [9.0 + 2 * 5.0, 1.0 + 2 * 5.0])


def test_the_rounds_remember_each_regions_lowest_median_and_hold_it() -> None:
    aim = 0.2 * REGION_GOAL_MARGIN
    good = {"jawOpen": aim * 0.4, "jawLeft": aim * 0.4, "eyeWideLeft": aim * 0.5}
    names, reached, targets = _shapes_reached(good)
    first = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.2)
    assert first.regions == {"jaw": 1.0, "eye": 1.0}, "nothing was measured before"
    assert dict(first.lowest) == pytest.approx({"jaw": aim * 0.4, "eye": aim * 0.5})
    # The jaw slips to 0.6 aim (still under the goal): it is raised by (1 + 0.2)^2.
    names, reached, targets = _shapes_reached({**good, "jawOpen": aim * 0.6, "jawLeft": aim * 0.6})
    second = raise_emphasis(first, names, reached, targets, 0.2)
    assert second.regions["jaw"] == pytest.approx(1.2**2, rel=1e-6)
    assert second.regions["eye"] == 1.0
    assert second.lowest["jaw"] == pytest.approx(aim * 0.4), "the lowest level is kept"


def test_a_rig_without_blinks_has_no_shape_emphasis() -> None:
    names, reached, targets = _shapes_reached({"jawOpen": 0.9, "mouthClose": 0.9})
    raised = raise_emphasis(Emphasis({}, {}), names, reached, targets, 0.2)
    assert raised.shapes == {} and raised.regions == {"jaw": 2.0, "mouth": 2.0}


def test_shape_emphasis_refuses_mismatched_shapes() -> None:
    names, reached, targets = _shapes_reached({"eyeBlinkLeft": 0.5})
    with pytest.raises(DesignError, match=r"must both be \(1, U, 3\)"):
        raise_emphasis(Emphasis({}, {}), names, reached[:, :1], targets, 0.2)


def test_the_history_lists_only_emphasis_that_was_raised(default_draft_design) -> None:  # type: ignore[no-untyped-def]
    # The default face meets the goal: the rounds record each region at x1, and say nothing.
    lines = [line for line in default_draft_design.history if line.startswith("emphasis")]
    assert lines == [], lines


def test_the_coupling_rounds_share_the_slots() -> None:
    from facekit.design.optimise import COUPLING_ROUNDS, coupling_slots

    assert COUPLING_ROUNDS == 2
    assert [coupling_slots(6, r) for r in range(3)] == [3, 6, 6]
    assert [coupling_slots(5, r) for r in range(2)] == [3, 5], "rounded up, all in the end"
    assert coupling_slots(0, 0) == 0 and coupling_slots(1, 0) == 1
    with pytest.raises(DesignError, match=r"must be >= 0, got -1 and 0"):
        coupling_slots(-1, 0)
