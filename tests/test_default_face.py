"""The default robot face: geometry, topology, and each blendshape family's direction and size."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES, MIRROR_PAIRS
from facekit.rig import FaceRig, build_default_face, load_default_face, load_rig
from facekit.rig import default_face as df

MM = 1e-3


@pytest.fixture(scope="module")
def face() -> FaceRig:
    return build_default_face()


@pytest.fixture(scope="module")
def geometry() -> df._Geometry:
    return df._build_geometry()


@pytest.fixture(scope="module")
def uv(geometry: df._Geometry) -> np.ndarray:
    """(S, 2) parameter-plane coordinates of the skin vertices (the first S vertices)."""
    return geometry.uv


def at(uv: np.ndarray, u: float, v: float) -> int:
    """The skin vertex nearest to (u, v) in the parameter plane."""
    return int(np.argmin(np.hypot(uv[:, 0] - u, uv[:, 1] - v)))


def moved(face: FaceRig, name: str, vertex: int) -> np.ndarray:
    return face.displacement(name)[vertex]


# landmarks of the left side (subject's left = +X = +u) in the parameter plane
EU, EV = df.EYE_CENTRE
MV = df.MOUTH_CENTRE_V
LEFT_CORNER = (df.MOUTH_HALF_WIDTH, MV)
UPPER_LIP = (0.0, MV + df.MOUTH_HALF_GAP)
LOWER_LIP = (0.0, MV - df.MOUTH_HALF_GAP)
UPPER_LID = (EU, EV + df.EYE_UPPER_HEIGHT)
LOWER_LID = (EU, EV - df.EYE_LOWER_HEIGHT)
CHIN = (0.0, -0.098)


# ---------------------------------------------------------------------------- the mesh


def test_all_shapes_finite_and_sized(face: FaceRig, uv: np.ndarray) -> None:
    assert face.blendshape_names == BLENDSHAPE_NAMES
    assert 3000 <= face.num_vertices <= 6000
    assert np.all(np.isfinite(face.neutral)) and np.all(np.isfinite(face.displacements))
    skin = face.neutral[: len(uv)]
    front = skin[skin[:, 2] > 0.0]
    assert 0.15 <= np.ptp(front[:, 0]) <= 0.18  # about 0.16 m wide
    assert 0.21 <= np.ptp(front[:, 1]) <= 0.25  # about 0.22 m tall
    nose_tip = face.neutral[np.argmax(face.neutral[:, 2])]
    assert abs(nose_tip[0]) < 1e-9 and -0.03 < nose_tip[1] < 0.01  # faces +Z, nose on x = 0


def test_generation_is_deterministic(face: FaceRig) -> None:
    again = build_default_face()
    np.testing.assert_array_equal(again.neutral, face.neutral)
    np.testing.assert_array_equal(again.faces, face.faces)
    np.testing.assert_array_equal(again.displacements, face.displacements)


def test_committed_folder_matches_the_generator(face: FaceRig) -> None:
    if not (df.COMMITTED_FACE_DIR / "neutral.obj").is_file():
        pytest.skip("meshes/default_face not present beside the package")
    committed = load_default_face()
    assert committed.blendshape_names == face.blendshape_names
    np.testing.assert_array_equal(committed.faces, face.faces)
    np.testing.assert_allclose(committed.neutral, face.neutral, atol=1e-6, rtol=0)
    np.testing.assert_allclose(committed.displacements, face.displacements, atol=1e-6, rtol=0)
    assert np.mean(committed.vertex_regions == face.vertex_regions) > 0.99


def test_generator_command_writes_a_loadable_folder(tmp_path: Path, face: FaceRig) -> None:
    lines: list[str] = []
    assert df.main(["--out", str(tmp_path / "face")], write=lines.append) == 0
    assert "3425 vertices" in lines[0] or f"{face.num_vertices} vertices" in lines[0]
    assert len(list((tmp_path / "face").glob("*.obj"))) == 52
    loaded = load_rig(tmp_path / "face")
    assert any("assumed m" in note for note in loaded.notes)
    np.testing.assert_allclose(loaded.neutral, face.neutral, atol=1e-6, rtol=0)
    assert df.main(["--out", str(tmp_path / "face")], write=lines.append) == 1
    assert "exists and is not empty" in lines[-1]


def test_eyeballs_are_separate_spheres_in_the_sockets(
    face: FaceRig, geometry: df._Geometry
) -> None:
    for side in (1.0, -1.0):
        ball = geometry.eyeballs[side]
        assert len(ball) == 162
        centre = geometry.eye_centres[side]
        radius = np.linalg.norm(face.neutral[ball] - centre, axis=1)
        np.testing.assert_allclose(radius, df.EYEBALL_RADIUS, rtol=1e-9)
        in_ball = np.isin(face.faces, ball)
        assert np.all(in_ball.all(axis=1) | ~in_ball.any(axis=1)), "eyeball shares a triangle"
        opening = df._skin_positions(np.array([[side * EU, EV]]))[0]
        assert abs(centre[0] - opening[0]) < 1e-9 and abs(centre[1] - opening[1]) < 1e-9
        assert centre[2] < opening[2]  # behind the opening


def test_lips_and_lids_meet_only_at_the_corners(face: FaceRig, uv: np.ndarray) -> None:
    skin_edges = np.concatenate(
        [face.faces[:, [0, 1]], face.faces[:, [1, 2]], face.faces[:, [2, 0]]]
    )
    skin_edges = skin_edges[(skin_edges < len(uv)).all(axis=1)]
    a, b = uv[skin_edges[:, 0]], uv[skin_edges[:, 1]]
    for opening in df._openings():
        inner = opening.half_width - 0.001
        near = (np.abs(a[:, 0] - opening.uc) < inner) & (np.abs(b[:, 0] - opening.uc) < inner)
        crossing = (a[:, 1] - opening.vc) * (b[:, 1] - opening.vc) < 0
        close = (np.abs(a[:, 1] - opening.vc) < 0.012) & (np.abs(b[:, 1] - opening.vc) < 0.012)
        assert not np.any(near & crossing & close), f"an edge spans the opening at {opening}"
    # and the openings are open: no triangle centre lies inside one
    centres = uv[face.faces[(face.faces < len(uv)).all(axis=1)]].mean(axis=1)
    for opening in df._openings():
        assert not opening.contains(centres).any()


def test_triangles_face_outward(face: FaceRig, geometry: df._Geometry) -> None:
    corners = face.neutral[face.faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    front = corners.mean(axis=1)[:, 2] > 0.09
    assert np.all(normals[front, 2] > 0)  # the face looks along +Z
    for side in (1.0, -1.0):  # eyeball triangles point away from the eyeball centre
        ball = np.isin(face.faces, geometry.eyeballs[side]).all(axis=1)
        outward = corners[ball].mean(axis=1) - geometry.eye_centres[side]
        assert np.all(np.einsum("ij,ij->i", normals[ball], outward) > 0)
    # every interior edge is used once in each direction: consistent winding
    directed = np.concatenate([face.faces[:, [0, 1]], face.faces[:, [1, 2]], face.faces[:, [2, 0]]])
    assert len(np.unique(directed, axis=0)) == len(directed)


def test_no_degenerate_triangles(face: FaceRig) -> None:
    corners = face.neutral[face.faces]
    areas = 0.5 * np.linalg.norm(
        np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1
    )
    assert areas.min() > 1e-8


# ---------------------------------------------------------------------------- symmetry


def test_mirror_pairs_are_mirror_images(face: FaceRig) -> None:
    from scipy.spatial import cKDTree

    flip = np.array([-1.0, 1.0, 1.0])
    distance, partner = cKDTree(face.neutral).query(face.neutral * flip)
    assert distance.max() < 1e-12  # the vertex set is mirror-symmetric
    for left, right in MIRROR_PAIRS:
        mirrored = face.displacement(right)[partner] * flip
        np.testing.assert_allclose(mirrored, face.displacement(left), atol=1e-12, err_msg=left)
    for name in ("jawOpen", "mouthPucker", "browInnerUp", "cheekPuff"):  # symmetric shapes
        d = face.displacement(name)
        np.testing.assert_allclose(d[partner] * flip, d, atol=1e-12, err_msg=name)
    assert df._mirror_check(face) < 1e-12


def test_left_shapes_leave_the_right_side_of_the_upper_face(face: FaceRig) -> None:
    right_upper = (face.neutral[:, 0] < -0.005) & (face.neutral[:, 1] > -0.02)
    for name in BLENDSHAPE_NAMES:
        if name.endswith("Left") and not name.startswith(("mouth", "jaw")):
            assert np.abs(face.displacement(name)[right_upper]).max() < 1e-12, name


def test_back_of_head_is_static(face: FaceRig) -> None:
    back = face.neutral[:, 2] < -0.02
    assert back.sum() > 200
    assert np.abs(face.displacements[:, back]).max() == 0.0


def test_every_shape_moves_a_plausible_amount(face: FaceRig) -> None:
    peak = np.linalg.norm(face.displacements, axis=2).max(axis=1)
    for name, size in zip(face.blendshape_names, peak, strict=True):
        assert 1.0 * MM < size < 45 * MM, f"{name} peaks at {size / MM:.1f} mm"


# ---------------------------------------------------------------------------- jaw


def test_jaw_open_drops_the_chin(face: FaceRig, uv: np.ndarray) -> None:
    chin = moved(face, "jawOpen", at(uv, *CHIN))
    assert -50 * MM < chin[1] < -15 * MM
    assert 25 * MM < np.linalg.norm(chin) < 40 * MM
    lower = moved(face, "jawOpen", at(uv, *LOWER_LIP))
    upper = moved(face, "jawOpen", at(uv, *UPPER_LIP))
    assert lower[1] < -15 * MM and np.linalg.norm(upper) < 0.5 * MM  # opens the mouth
    above_cheeks = face.neutral[:, 1] > 0.01
    assert np.abs(face.displacement("jawOpen")[above_cheeks]).max() == 0.0


def test_jaw_sideways_and_forward(face: FaceRig, uv: np.ndarray) -> None:
    chin = at(uv, *CHIN)
    assert moved(face, "jawLeft", chin)[0] > 5 * MM
    assert moved(face, "jawRight", chin)[0] < -5 * MM
    assert moved(face, "jawForward", chin)[2] > 5 * MM


# ---------------------------------------------------------------------------- eyes


def test_blink_closes_the_left_upper_lid_onto_the_lower(face: FaceRig, uv: np.ndarray) -> None:
    top, bottom = at(uv, *UPPER_LID), at(uv, *LOWER_LID)
    before = np.linalg.norm(face.neutral[top] - face.neutral[bottom])
    blinked = face.neutral + face.displacement("eyeBlinkLeft")
    after = np.linalg.norm(blinked[top] - blinked[bottom])
    assert before > 8 * MM and after < 1.5 * MM
    assert moved(face, "eyeBlinkLeft", top)[1] < -7 * MM
    assert np.abs(face.displacement("eyeBlinkLeft")[face.neutral[:, 0] < 0]).max() == 0.0


def test_wide_and_squint_move_the_lids(face: FaceRig, uv: np.ndarray) -> None:
    top, bottom = at(uv, *UPPER_LID), at(uv, *LOWER_LID)
    assert moved(face, "eyeWideLeft", top)[1] > 1 * MM
    assert moved(face, "eyeSquintLeft", bottom)[1] > 1 * MM


@pytest.mark.parametrize(
    ("name", "axis", "sign"),
    [("eyeLookUpLeft", 1, 1), ("eyeLookDownLeft", 1, -1), ("eyeLookOutLeft", 0, 1),
     ("eyeLookInLeft", 0, -1), ("eyeLookOutRight", 0, -1), ("eyeLookInRight", 0, 1)],
)  # fmt: skip
def test_eye_look_turns_the_eyeball_rigidly(
    face: FaceRig, geometry: df._Geometry, name: str, axis: int, sign: int
) -> None:
    side = 1.0 if name.endswith("Left") else -1.0
    ball = geometry.eyeballs[side]
    before = face.neutral[ball] - geometry.eye_centres[side]
    after = before + face.displacement(name)[ball]
    rotation, *_ = np.linalg.lstsq(before, after, rcond=None)
    np.testing.assert_allclose(before @ rotation, after, atol=1e-12)
    np.testing.assert_allclose(rotation.T @ rotation, np.eye(3), atol=1e-12)
    angle = np.degrees(np.arccos((np.trace(rotation) - 1.0) / 2.0))
    assert angle == pytest.approx(df.EYE_LOOK_DEG, abs=0.01)
    pupil = np.array([0.0, 0.0, df.EYEBALL_RADIUS])  # the front of the eyeball
    assert sign * (pupil @ rotation)[axis] > 5 * MM
    other = geometry.eyeballs[-side]
    assert np.abs(face.displacement(name)[other]).max() == 0.0


# ---------------------------------------------------------------------------- brows, cheeks, nose


def test_brows(face: FaceRig, uv: np.ndarray) -> None:
    inner_left, inner_right = at(uv, 0.017, 0.049), at(uv, -0.017, 0.049)
    outer_left = at(uv, 0.047, 0.046)
    assert moved(face, "browInnerUp", inner_left)[1] > 4 * MM
    assert moved(face, "browInnerUp", inner_right)[1] > 4 * MM
    assert moved(face, "browDownLeft", inner_left)[1] < -4 * MM
    assert moved(face, "browDownLeft", inner_left)[0] < 0  # drawn towards the nose
    assert moved(face, "browOuterUpLeft", outer_left)[1] > 4 * MM
    assert np.linalg.norm(moved(face, "browOuterUpLeft", inner_right)) == 0.0


def test_cheeks_and_nose(face: FaceRig, uv: np.ndarray) -> None:
    cheek_left, cheek_right = at(uv, 0.045, -0.025), at(uv, -0.045, -0.025)
    assert moved(face, "cheekPuff", cheek_left)[0] > 3 * MM
    assert moved(face, "cheekPuff", cheek_right)[0] < -3 * MM
    assert moved(face, "cheekSquintLeft", cheek_left)[1] > 3 * MM
    ala = at(uv, 0.011, -0.008)
    assert moved(face, "noseSneerLeft", ala)[1] > 2.5 * MM


# ---------------------------------------------------------------------------- mouth


def test_smile_lifts_the_left_corner_outward(face: FaceRig, uv: np.ndarray) -> None:
    corner = at(uv, *LEFT_CORNER)
    smile = moved(face, "mouthSmileLeft", corner)
    assert smile[1] > 5 * MM and smile[0] > 3 * MM
    assert np.linalg.norm(moved(face, "mouthSmileLeft", at(uv, -LEFT_CORNER[0], MV))) == 0.0


def test_corner_shapes(face: FaceRig, uv: np.ndarray) -> None:
    corner = at(uv, *LEFT_CORNER)
    assert moved(face, "mouthFrownLeft", corner)[1] < -4 * MM
    assert moved(face, "mouthStretchLeft", corner)[0] > 5 * MM
    assert moved(face, "mouthDimpleLeft", corner)[2] < -3 * MM
    assert moved(face, "mouthPucker", corner)[0] < -5 * MM  # drawn in
    assert moved(face, "mouthFunnel", corner)[0] < -2 * MM


def test_lip_shapes(face: FaceRig, uv: np.ndarray) -> None:
    upper, lower = at(uv, *UPPER_LIP), at(uv, *LOWER_LIP)
    upper_left, lower_left = at(uv, 0.012, MV + 0.0015), at(uv, 0.012, MV - 0.0015)
    upper_right, lower_right = at(uv, -0.012, MV + 0.0015), at(uv, -0.012, MV - 0.0015)
    assert moved(face, "mouthPucker", upper)[2] > 5 * MM
    assert moved(face, "mouthPucker", lower)[2] > 5 * MM
    assert moved(face, "mouthFunnel", upper)[1] > 1 * MM > 0 > moved(face, "mouthFunnel", lower)[1]
    gap = face.neutral[upper, 1] - face.neutral[lower, 1]
    closed = face.neutral + face.displacement("mouthClose")
    assert closed[upper, 1] - closed[lower, 1] < gap - 5 * MM
    assert moved(face, "mouthRollLower", lower)[2] < -3 * MM
    assert moved(face, "mouthRollUpper", upper)[2] < -3 * MM
    assert moved(face, "mouthShrugLower", lower)[1] > 3 * MM
    assert moved(face, "mouthShrugUpper", upper)[1] > 2 * MM
    down_left = moved(face, "mouthLowerDownLeft", lower_left)[1]
    assert down_left < -3 * MM and down_left < moved(face, "mouthLowerDownLeft", lower_right)[1]
    up_left = moved(face, "mouthUpperUpLeft", upper_left)[1]
    assert up_left > 3 * MM and up_left > moved(face, "mouthUpperUpLeft", upper_right)[1]
    press = face.displacement("mouthPressLeft")
    assert press[upper_left, 1] < -1 * MM and press[lower_left, 1] > 1 * MM
    assert moved(face, "mouthLeft", upper)[0] > 6 * MM
    assert moved(face, "mouthRight", lower)[0] < -6 * MM


def test_shapes_are_smooth(face: FaceRig) -> None:
    # strain |d(a) - d(b)| / |a - b| along every edge: smooth fields stretch the skin by at most
    # about its own length; the jaw stretches the mouth corners more (FLAME's jawOpen: 6.2)
    edges = np.concatenate([face.faces[:, [0, 1]], face.faces[:, [1, 2]], face.faces[:, [2, 0]]])
    length = np.linalg.norm(face.neutral[edges[:, 0]] - face.neutral[edges[:, 1]], axis=1)
    for name in BLENDSHAPE_NAMES:
        d = face.displacement(name)
        strain = np.linalg.norm(d[edges[:, 0]] - d[edges[:, 1]], axis=1) / length
        assert strain.max() < (6.0 if name == "jawOpen" else 1.5), name


# ---------------------------------------------------------------------------- regions


@pytest.mark.parametrize(
    ("point", "region"),
    [(UPPER_LIP, "mouth"), (LOWER_LIP, "mouth"), (LEFT_CORNER, "mouth"), (CHIN, "jaw"),
     (UPPER_LID, "eye"), (LOWER_LID, "eye"), ((0.017, 0.049), "brow"), ((0.047, 0.046), "brow"),
     ((0.011, -0.008), "nose"), ((0.045, -0.025), "cheek"), ((0.0, 0.15), "static")],
)  # fmt: skip
def test_regions_from_the_blendshapes(
    face: FaceRig, uv: np.ndarray, point: tuple[float, float], region: str
) -> None:
    assert face.vertex_regions[at(uv, *point)] == region


def test_eyeballs_are_eye_region(face: FaceRig, geometry: df._Geometry) -> None:
    for side in (1.0, -1.0):
        assert set(face.vertex_regions[geometry.eyeballs[side]].tolist()) == {"eye"}
