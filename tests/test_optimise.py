"""The design optimiser end to end on the project's default face (draft settings, for speed)."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.design.layout import parse_layout
from facekit.design.optimise import (
    DesignOptions,
    build_design_problem,
    design_robot,
    solve_design,
    still_skin_weights,
)
from facekit.errors import DesignError, InvalidChoiceError
from facekit.kinematics import skin_displacements
from facekit.rig import load_default_face
from facekit.tolerances import MOVED_VERTEX_THRESHOLD, RANGE_CROSSING_TIME_S


@pytest.fixture(scope="module")
def face():  # type: ignore[no-untyped-def]
    return load_default_face()


@pytest.fixture(scope="module")
def result(face):  # type: ignore[no-untyped-def]
    return design_robot(face, DesignOptions.draft(), name="draft")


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
    with pytest.raises(DesignError, match="actuators/influences"):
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
    problem = build_design_problem(face, DesignOptions(unmoved_weight=0.5, unmoved_floor=0.1))
    moved = np.linalg.norm(face.displacements, axis=2) > MOVED_VERTEX_THRESHOLD
    expected = still_skin_weights(problem.shape_weights, 0.5, 0.1)
    mouth = face.vertex_regions == "mouth"
    for b in range(len(face.blendshape_names)):
        still = ~moved[b] & ~mouth
        np.testing.assert_allclose(problem.vertex_weights[b, still], expected[b])
    assert problem.vertex_weights[moved & ~mouth[None, :]].min() == 1.0


def test_still_skin_options_are_checked() -> None:
    with pytest.raises(DesignError, match="unmoved_floor"):
        DesignOptions(unmoved_floor=1.5)
