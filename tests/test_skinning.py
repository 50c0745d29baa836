"""Skinning weights (public behaviour): influence lists on the default face, the weight QP."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pytest
from test_placement import with_static_body

from facekit.design.influences import Influences
from facekit.design.placement import place_control_points
from facekit.design.skinning import WEIGHT_SOLVERS, build_influences, solve_weights
from facekit.errors import DesignError, InvalidChoiceError
from facekit.kinematics import exp_so3, skin_displacements
from facekit.rig import FaceRig, default_face, load_default_face
from facekit.rig.mesh_graph import mesh_edges, vertex_normals
from facekit.spec.control_points import ControlPoint, normal_aligned_frame


class Placed(NamedTuple):
    face: FaceRig
    points: tuple[ControlPoint, ...]
    rigid: dict[str, np.ndarray]
    influences: Influences


@pytest.fixture(scope="module")
def placed() -> Placed:
    face = load_default_face()
    points, rigid = place_control_points(face)[:2]
    return Placed(face, points, rigid, build_influences(face, points, rigid))


# --- influence lists on the default face -----------------------------------------------------


def test_influences_are_valid_weights(placed: Placed) -> None:
    influences = placed.influences
    num_vertices = placed.face.num_vertices
    assert influences.index.shape == influences.weight.shape == influences.free.shape
    assert influences.index.shape == (num_vertices, 4)
    assert influences.index.min() >= 0 and influences.index.max() < len(placed.points)
    assert np.all(influences.weight >= 0.0)
    assert np.all(influences.weight.sum(axis=1) <= 1.0 + 1e-12)
    # away from the rigid eyeballs, slots the optimiser may not change carry nothing
    rigid = np.zeros(num_vertices, dtype=bool)
    for vertices in placed.rigid.values():
        rigid[vertices] = True
    assert np.all(influences.weight[~rigid][~influences.free[~rigid]] == 0.0)
    assert np.all(influences.weight[influences.free] > 0.0)
    dense = influences.dense(len(placed.points))
    assert np.all(np.count_nonzero(dense, axis=1) <= 4)
    # slots of one vertex name different control points
    for row_index, row_weight in zip(influences.index, influences.weight, strict=True):
        used = row_index[row_weight > 0]
        assert len(set(used.tolist())) == len(used)
    # every skin handle moves its own vertex, as much as nearly any other
    for j, point in enumerate(placed.points):
        if point.kind == "skin":
            assert dense[point.vertex, j] > 0.5 * dense[:, j].max(), point.name


@pytest.mark.parametrize("max_influences", [1, 2, 6])
def test_at_most_k_influences(placed: Placed, max_influences: int) -> None:
    influences = build_influences(placed.face, placed.points, placed.rigid, max_influences)
    assert influences.num_slots == max_influences
    assert np.all(influences.weight.sum(axis=1) <= 1.0 + 1e-12)
    assert np.all(np.count_nonzero(influences.dense(len(placed.points)), axis=1) <= max_influences)


def test_max_influences_must_be_positive(placed: Placed) -> None:
    with pytest.raises(DesignError, match="max_influences must be >= 1, got 0"):
        build_influences(placed.face, placed.points, placed.rigid, 0)


def test_eyeballs_carry_their_vertices_rigidly(placed: Placed) -> None:
    influences = placed.influences
    names = [p.name for p in placed.points]
    assert set(placed.rigid) == {"eyeball_left", "eyeball_right"}
    for name, vertices in placed.rigid.items():
        j = names.index(name)
        assert len(vertices) == 162
        np.testing.assert_array_equal(influences.index[vertices, 0], j)
        np.testing.assert_array_equal(influences.weight[vertices, 0], 1.0)
        np.testing.assert_array_equal(influences.weight[vertices, 1:], 0.0)
        assert not influences.free[vertices].any()
        dense = influences.dense(len(names))[vertices]
        np.testing.assert_array_equal(dense[:, j], 1.0)
        assert np.count_nonzero(dense) == len(vertices)  # nothing else moves an eyeball


def test_static_skin_far_from_every_handle_is_not_free(placed: Placed) -> None:
    face, influences = placed.face, placed.influences
    back = face.neutral[:, 2] < -0.03  # the shell behind the ears
    assert back.any()
    assert not influences.free[back].any()
    np.testing.assert_array_equal(influences.weight[back], 0.0)


class Lips(NamedTuple):
    upper: np.ndarray  # vertex indices above the mouth opening
    lower: np.ndarray  # below it
    centre: np.ndarray  # upper and lower lip outside the corners' shared skin


def lips(face: FaceRig) -> Lips:
    """Upper and lower lip vertices, found from the mouth opening's boundary loop."""
    x = face.neutral
    edges = np.sort(
        np.concatenate([face.faces[:, [0, 1]], face.faces[:, [1, 2]], face.faces[:, [2, 0]]]),
        axis=1,
    )
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = unique[counts == 1]
    mouth_zone = (np.abs(x[:, 0]) < 0.035) & (np.abs(x[:, 1] + 0.047) < 0.012) & (x[:, 2] > 0.07)
    loop_edges = boundary[mouth_zone[boundary].all(axis=1)]
    loop = np.unique(loop_edges)
    assert len(loop) > 20  # the opening is a hole in the mesh, not a seam
    # split the loop at its corners into an upper and a lower margin
    left_corner, right_corner = loop[np.argmax(x[loop, 0])], loop[np.argmin(x[loop, 0])]
    neighbours: dict[int, list[int]] = {int(v): [] for v in loop}
    for a, b in loop_edges:
        neighbours[int(a)].append(int(b))
        neighbours[int(b)].append(int(a))
    assert all(len(n) == 2 for n in neighbours.values())  # one closed loop
    margins = []
    for start in neighbours[int(left_corner)]:
        path, previous = [int(left_corner), start], int(left_corner)
        while path[-1] != right_corner:
            following = next(n for n in neighbours[path[-1]] if n != previous)
            previous = path[-1]
            path.append(following)
        margins.append(np.array(path))
    upper_margin, lower_margin = sorted(margins, key=lambda m: -x[m, 1].mean())

    def margin_y(margin: np.ndarray) -> np.ndarray:
        order = np.argsort(x[margin, 0])
        return np.interp(x[:, 0], x[margin, 0][order], x[margin, 1][order])

    between_corners = np.abs(x[:, 0]) < default_face.MOUTH_HALF_WIDTH * 0.9
    near = between_corners & (np.abs(x[:, 1] + 0.047) < 0.012) & (x[:, 2] > 0.07)
    upper = np.nonzero(near & (x[:, 1] >= margin_y(upper_margin) - 1e-9))[0]
    lower = np.nonzero(near & (x[:, 1] <= margin_y(lower_margin) + 1e-9))[0]
    # the corners' last 8 mm are skin both lips share (the default face blends them there)
    centre = np.nonzero(np.abs(x[:, 0]) < default_face.MOUTH_HALF_WIDTH - 0.008)[0]
    return Lips(upper, lower, centre)


def influenced(influences: Influences, j: int) -> np.ndarray:
    return np.nonzero(((influences.index == j) & (influences.weight > 0)).any(axis=1))[0]


def test_the_lip_helper_finds_both_lips(placed: Placed) -> None:
    found = lips(placed.face)
    assert len(found.upper) > 30 and len(found.lower) > 30
    assert not np.intersect1d(found.upper, found.lower).size
    x = placed.face.neutral
    assert x[found.upper, 1].min() > x[found.lower, 1].max() - 0.004  # corners overlap a little
    # across the opening the lips are millimetres apart in space
    gap = np.linalg.norm(x[found.upper][:, None] - x[found.lower][None], axis=2).min()
    assert gap < 0.003


def test_upper_lip_handles_do_not_reach_across_the_mouth(placed: Placed) -> None:
    found = lips(placed.face)
    upper_handles = [
        j for j, p in enumerate(placed.points)
        if p.kind == "skin" and p.vertex in found.upper and p.vertex in found.centre
    ]  # fmt: skip
    assert upper_handles, "the paper budget puts a handle on the upper lip"
    across = np.intersect1d(found.lower, found.centre)
    for j in upper_handles:
        reached = np.intersect1d(influenced(placed.influences, j), across)
        assert reached.size == 0, f"{placed.points[j].name} moves lower-lip vertices {reached}"


def test_lower_lip_handles_do_not_reach_across_the_mouth(placed: Placed) -> None:
    found = lips(placed.face)
    lower_handles = [
        j for j, p in enumerate(placed.points)
        if p.kind == "skin" and p.vertex in found.lower and p.vertex in found.centre
    ]  # fmt: skip
    assert lower_handles
    across = np.intersect1d(found.upper, found.centre)
    for j in lower_handles:
        reached = np.intersect1d(influenced(placed.influences, j), across)
        assert reached.size == 0, f"{placed.points[j].name} moves upper-lip vertices {reached}"


def test_a_lone_upper_lip_handle_does_not_reach_the_lower_lip(placed: Placed) -> None:
    # a designer's single mouth handle in the middle of the upper lip, with nothing nearby to
    # shrink its radius: the lower lip 2 mm below it is 50 mm away along the skin
    face = placed.face
    found = lips(face)
    x = face.neutral
    middle = found.upper[np.argmin(np.abs(x[found.upper, 0]) + np.abs(x[found.upper, 1] + 0.046))]
    normals = vertex_normals(x, face.faces)
    handle = ControlPoint("upper_lip", "mouth", "skin", x[middle], normal_aligned_frame(normals[middle]),
                          np.full((3, 2), [-5.0, 5.0]), np.full((3, 2), [-10.0, 10.0]), int(middle))  # fmt: skip
    jaw = next(p for p in placed.points if p.name == "jaw")
    influences = build_influences(face, (handle, jaw), {})
    reached = np.intersect1d(influenced(influences, 0), np.intersect1d(found.lower, found.centre))
    assert influenced(influences, 0).size > 20
    assert reached.size == 0, f"the upper-lip handle moves {reached.size} lower-lip vertices"


# --- the weight QP on a synthetic problem -----------------------------------------------------


class Problem(NamedTuple):
    neutral: np.ndarray
    faces: np.ndarray
    pivots: np.ndarray
    frames: np.ndarray
    poses: np.ndarray
    truth: np.ndarray  # (U, 3) dense weights
    targets: np.ndarray


def synthetic_problem(seed: int = 50, shapes: int = 6) -> Problem:
    """An 8 x 7 grid 5 x 4 cm, three control points, targets made from known weights."""
    rng = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.linspace(0.0, 0.05, 8), np.linspace(0.0, 0.04, 7))
    neutral = np.column_stack([xs.ravel(), ys.ravel(), 0.003 * np.sin(60 * xs.ravel())])
    faces = []
    for r in range(6):
        for c in range(7):
            i = r * 8 + c
            faces += [[i, i + 1, i + 8], [i + 1, i + 9, i + 8]]
    pivots = np.array([[0.01, 0.01, 0.0], [0.04, 0.01, -0.01], [0.025, 0.035, 0.005]])
    frames = exp_so3(rng.normal(size=(3, 3)))
    distance = np.linalg.norm(neutral[:, None] - pivots[None], axis=2)
    truth = np.clip(1.0 - distance / 0.035, 0.0, None)
    truth /= np.maximum(1.0, truth.sum(axis=1, keepdims=True) / 0.95)
    poses = rng.normal(scale=[0.2] * 3 + [0.004] * 3, size=(shapes, 3, 6))
    targets = skin_displacements(neutral, truth, pivots, frames, poses)
    return Problem(neutral, np.array(faces), pivots, frames, poses, truth, targets)


def all_slots(problem: Problem, weight: np.ndarray, free: np.ndarray | None = None) -> Influences:
    count = len(problem.neutral)
    index = np.tile(np.arange(3), (count, 1))
    return Influences(index, weight, np.ones((count, 3), bool) if free is None else free)


def solve(problem: Problem, influences: Influences, **options: object) -> Influences:
    shapes, count = len(problem.poses), len(problem.neutral)
    return solve_weights(
        problem.neutral, problem.faces, influences, problem.pivots, problem.frames,
        problem.poses, problem.targets, np.ones((shapes, count)), np.ones(shapes),
        **options,  # type: ignore[arg-type]
    )  # fmt: skip


def perturbed(problem: Problem, seed: int = 51) -> np.ndarray:
    rng = np.random.default_rng(seed)
    start = np.clip(problem.truth + rng.normal(scale=0.2, size=problem.truth.shape), 0.0, None)
    return start / np.maximum(1.0, start.sum(axis=1, keepdims=True))


def reach(problem: Problem, weight: np.ndarray) -> np.ndarray:
    return skin_displacements(
        problem.neutral, weight, problem.pivots, problem.frames, problem.poses
    )


#: How closely the QP recovers exact weights (it is scaled before the solver, so metres and
#: millimetres recover alike).
QP_ATOL = 1e-4


def test_solve_weights_recovers_known_weights() -> None:
    problem = synthetic_problem()
    solved = solve(problem, all_slots(problem, perturbed(problem)), smoothness=0.0)
    np.testing.assert_allclose(solved.weight, problem.truth, atol=QP_ATOL)
    assert np.abs(reach(problem, solved.dense(3)) - problem.targets).max() < 2e-5
    assert np.all(solved.weight >= 0.0) and np.all(solved.weight.sum(axis=1) <= 1.0 + 1e-9)
    np.testing.assert_array_equal(solved.index, np.tile(np.arange(3), (56, 1)))


def test_solve_weights_recovers_known_weights_to_the_drop_threshold() -> None:
    problem = synthetic_problem()
    solved = solve(problem, all_slots(problem, perturbed(problem)), smoothness=0.0)
    np.testing.assert_allclose(solved.weight, problem.truth, atol=2e-4)


def test_smoothness_trades_fit_for_smoother_weights() -> None:
    problem = synthetic_problem()
    edges = mesh_edges(problem.faces)

    def roughness(weight: np.ndarray) -> float:
        return float(np.sum((weight[edges[:, 0]] - weight[edges[:, 1]]) ** 2))

    def misfit(weight: np.ndarray) -> float:
        return float(np.sum((reach(problem, weight) - problem.targets) ** 2))

    start = all_slots(problem, np.full_like(problem.truth, 0.1))
    loose = solve(problem, start, smoothness=0.0).weight
    smooth = solve(problem, start, smoothness=0.05).weight
    smoother = solve(problem, start, smoothness=1.0).weight
    assert roughness(smoother) < roughness(smooth) < roughness(loose)
    assert misfit(loose) < misfit(smooth) < misfit(smoother)
    np.testing.assert_allclose(smooth, problem.truth, atol=0.2)


def test_fixed_slots_keep_their_weights() -> None:
    problem = synthetic_problem()
    free = np.ones_like(problem.truth, dtype=bool)
    free[::2, 1] = False  # every other vertex has its slot 1 held at the true weight
    start = perturbed(problem)
    start[~free] = problem.truth[~free]
    start /= np.maximum(1.0, start.sum(axis=1, keepdims=True))
    start[~free] = problem.truth[~free]
    solved = solve(problem, all_slots(problem, start, free), smoothness=0.0)
    np.testing.assert_array_equal(solved.weight[~free], problem.truth[~free])
    np.testing.assert_allclose(solved.weight, problem.truth, atol=QP_ATOL)
    assert solved.free is free


def test_weights_never_exceed_one_even_when_the_target_wants_more() -> None:
    problem = synthetic_problem(shapes=3)
    problem = problem._replace(targets=3.0 * problem.targets)
    solved = solve(problem, all_slots(problem, problem.truth), smoothness=0.0)
    totals = solved.weight.sum(axis=1)
    assert np.all(totals <= 1.0 + 1e-9)
    assert totals.max() > 0.99  # the constraint is active where the target pulls hardest
    assert np.all(solved.weight >= 0.0)


def test_the_cvxpy_solver_agrees() -> None:
    pytest.importorskip("cvxpy")
    problem = synthetic_problem(shapes=4)
    start = all_slots(problem, problem.truth)
    direct = solve(problem, start, smoothness=0.02)
    via_cvxpy = solve(problem, start, smoothness=0.02, solver="cvxpy-clarabel")
    np.testing.assert_allclose(via_cvxpy.weight, direct.weight, atol=QP_ATOL)


def test_nothing_free_returns_the_influences() -> None:
    problem = synthetic_problem(shapes=2)
    fixed = all_slots(problem, problem.truth, np.zeros_like(problem.truth, dtype=bool))
    assert solve(problem, fixed) is fixed


def test_unknown_solver_lists_the_valid_ones() -> None:
    problem = synthetic_problem(shapes=2)
    with pytest.raises(InvalidChoiceError, match="unknown weight solver 'gurobi'") as info:
        solve(problem, all_slots(problem, problem.truth), solver="gurobi")
    assert info.value.valid == WEIGHT_SOLVERS


# --- eyeball joints carry lid skin only as far as it follows the gaze -------------------------


def lids_against_and_with_the_gaze(
    face: FaceRig, rigid: dict[str, np.ndarray]
) -> tuple[FaceRig, np.ndarray, np.ndarray]:
    """The default face whose left ``eyeLook*`` shapes push half the left blink's lid skin
    against the gaze (0.5 of the eyeball's motion there) and drag the other half with it
    (0.3); returns the rig and the two halves."""
    from facekit.rig.rigid_fit import fit_rigid_motion

    ball = rigid["eyeball_left"]
    lid = np.nonzero(np.linalg.norm(face.displacement("eyeBlinkLeft"), axis=1) > 5e-4)[0]
    lid = np.setdiff1d(lid, ball)
    against, along = lid[::2], lid[1::2]
    displacements = face.displacements.copy()
    for b, name in enumerate(face.blendshape_names):
        if name.startswith("eyeLook") and name.endswith("Left"):
            motion = fit_rigid_motion(face.neutral[ball], displacements[b, ball])
            field = face.neutral @ motion.rotation.T + motion.translation - face.neutral
            displacements[b, against] = -0.5 * field[against]
            displacements[b, along] = 0.3 * field[along]
    rig = FaceRig(
        face.neutral, face.faces, face.blendshape_names, displacements, face.vertex_regions
    )
    return rig, against, along


def test_lid_skin_that_moves_against_the_gaze_is_not_bound_to_the_eyeball(placed: Placed) -> None:
    rig, against, along = lids_against_and_with_the_gaze(placed.face, placed.rigid)
    j = [p.name for p in placed.points].index("eyeball_left")
    influences = build_influences(rig, placed.points, placed.rigid, 6)
    # the blink moves it, the gaze pushes it the other way: no eyeball slot at all
    assert not ((influences.index[against] == j) & influences.free[against]).any()
    assert not influences.dense(len(placed.points))[against, j].any()
    # skin that follows the gaze by 0.3 may carry at most 0.3 of the eyeball
    slot = (influences.index[along] == j) & influences.free[along]
    assert slot.any(axis=1).all()
    assert influences.upper is not None
    np.testing.assert_allclose(influences.upper[along][slot], 0.3, atol=1e-9)
    assert np.all(influences.weight[along][slot] <= 0.3 + 1e-12)


def test_weight_solve_keeps_eyeball_weights_under_the_gaze_share(placed: Placed) -> None:
    rig, _, along = lids_against_and_with_the_gaze(placed.face, placed.rigid)
    j = [p.name for p in placed.points].index("eyeball_left")
    influences = build_influences(rig, placed.points, placed.rigid, 6)
    pivots = np.array([p.pivot for p in placed.points])
    frames = np.array([p.frame for p in placed.points])
    # poses in which the eyeball turns as in the shapes and nothing else moves: the weight
    # solve would like the lid skin to follow fully, and must stop at its share
    poses = np.zeros((2, len(placed.points), 6))
    poses[0, j, :3] = [0.3, 0.0, 0.0]
    poses[1, j, :3] = [0.0, 0.3, 0.0]
    targets = skin_displacements(
        rig.neutral, np.eye(len(placed.points))[np.full(rig.num_vertices, j)], pivots, frames, poses
    )
    solved = solve_weights(
        rig.neutral, rig.faces, influences, pivots, frames, poses, targets,
        np.ones((2, rig.num_vertices)), np.ones(2), smoothness=0.0,
    )  # fmt: skip
    dense = solved.dense(len(placed.points))
    assert np.all(dense[along, j] <= 0.3 + 1e-9)
    assert np.median(dense[along, j]) > 0.29  # it goes as far as allowed


@pytest.mark.parametrize("solver", WEIGHT_SOLVERS)
def test_solve_weights_respects_upper_bounds(solver: str) -> None:
    problem = synthetic_problem()
    upper = np.ones_like(problem.truth)
    capped = problem.truth[:, 0] > 0.3
    upper[capped, 0] = 0.3
    start = all_slots(problem, np.minimum(perturbed(problem), upper))
    bounded = Influences(start.index, start.weight, start.free, upper)
    solved = solve(problem, bounded, smoothness=0.0, solver=solver)
    assert np.all(solved.weight[:, 0] <= upper[:, 0] + 1e-9)
    assert np.any(solved.weight[capped, 0] > 0.3 - 1e-3)
    np.testing.assert_array_equal(solved.upper, upper)


def test_influences_refuse_mismatched_shapes() -> None:
    index = np.zeros((4, 2), dtype=np.int64)
    with pytest.raises(DesignError, match=r"share one \(U, K\) shape"):
        Influences(index, np.zeros((4, 3)), np.zeros((4, 2), bool))
    with pytest.raises(DesignError, match=r"upper bounds must be \(U, K\) = \(4, 2\)"):
        Influences(index, np.zeros((4, 2)), np.zeros((4, 2), bool), np.ones(4))


def test_a_handle_reaches_skin_two_edges_round_a_fold() -> None:
    # a corrugated sheet, 3 mm edges folded 60 degrees: the vertex 3 mm from the handle is two
    # edges (6 mm) round the fold, a detour of 2x that the edges make, not an opening
    columns, rows = 41, 21  # 60 x 60 mm: the handle's radius (a share of the size) spans 6 mm
    x = np.arange(columns) * 0.0015
    z = np.where(np.arange(columns) % 2 == 1, 0.0026, 0.0)
    y = np.arange(rows) * 0.003
    neutral = np.array([[x[c], y[r], z[c]] for r in range(rows) for c in range(columns)])
    faces = []
    for r in range(rows - 1):
        for c in range(columns - 1):
            i = r * columns + c
            faces += [[i, i + 1, i + columns], [i + 1, i + columns + 1, i + columns]]
    displacements = np.zeros((1, len(neutral), 3))
    displacements[0, :, 2] = 0.002
    rig = FaceRig(neutral, np.array(faces), ("browInnerUp",), displacements)
    anchor = 10 * columns + 20
    normals = vertex_normals(neutral, rig.faces)
    handle = ControlPoint("brow_0", "brow", "skin", neutral[anchor], normal_aligned_frame(normals[anchor]),
                          np.full((3, 2), [-5.0, 5.0]), np.full((3, 2), [-30.0, 30.0]), anchor)  # fmt: skip
    influences = build_influences(rig, (handle,), {})
    across_the_fold = anchor + 2
    straight = np.linalg.norm(neutral[across_the_fold] - neutral[anchor])
    assert straight == pytest.approx(0.003)
    assert influences.weight[across_the_fold].sum() > 0.0


def test_a_static_body_far_from_the_face_changes_no_influence(placed: Placed) -> None:
    # The influence radii and the detour slack follow the skin the shapes move (its face
    # scale), not the mesh's box: a body 40 cm below the face leaves every list as it was.
    body = with_static_body(placed.face)
    points, rigid = place_control_points(body)[:2]
    influences = build_influences(body, points, rigid)
    face = slice(0, placed.face.num_vertices)
    np.testing.assert_array_equal(influences.index[face], placed.influences.index)
    np.testing.assert_allclose(influences.weight[face], placed.influences.weight)
    assert not influences.free[placed.face.num_vertices :].any(), "the body is skull"
