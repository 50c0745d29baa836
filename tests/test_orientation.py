"""The face's frame (up, forward) detected from its shapes, given, and recorded in the spec."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.errors import RigError
from facekit.rig import FaceRig
from facekit.rig.edit import move_rig, swap_sides
from facekit.rig.orientation import DEFAULT_FRAME, FaceFrame, detect_frame, parse_axis

#: Z-up, facing -Y (a Blender OBJ export).
Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def test_default_face_is_y_up_facing_z(face: FaceRig) -> None:
    frame = detect_frame(face)
    assert frame.source == "detected" and not frame.swapped
    np.testing.assert_array_equal(frame.up, [0, 1, 0])
    np.testing.assert_array_equal(frame.forward, [0, 0, 1])
    np.testing.assert_array_equal(frame.left, [1, 0, 0])
    assert frame.is_default() and "up +Y, forward +Z" in frame.note


@pytest.mark.parametrize(
    ("rotation", "up", "forward"),
    [
        (Z_UP, [0, 0, 1], [0, -1, 0]),
        (np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), [-1, 0, 0], [0, 0, 1]),
        (np.array([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]), [0, 1, 0], [0, 0, -1]),
    ],
)
def test_turned_rigs_are_detected(face: FaceRig, rotation, up, forward) -> None:  # type: ignore[no-untyped-def]
    moved = move_rig(face, rotation, np.array([0.4, -1.0, 0.3]), scale=1000.0)
    frame = detect_frame(moved)
    np.testing.assert_array_equal(frame.up, up)
    np.testing.assert_array_equal(frame.forward, forward)
    assert not frame.swapped


def test_swapped_left_and_right_are_found(face: FaceRig) -> None:
    frame = detect_frame(swap_sides(face))
    assert frame.swapped and "swapped" in frame.note
    np.testing.assert_array_equal(frame.forward, [0, 0, 1])  # the relief still says where it looks


def test_given_axes_are_used_and_checked(face: FaceRig) -> None:
    frame = detect_frame(face, up=parse_axis("+y"), forward=parse_axis("z"))
    assert frame.source == "given" and "as given" in frame.note
    with pytest.raises(RigError, match="perpendicular"):
        detect_frame(face, up=parse_axis("+y"), forward=parse_axis("-y"))
    with pytest.raises(RigError, match="not one of"):
        parse_axis("sideways")
    with pytest.raises(RigError, match="two finite"):
        FaceFrame(np.array([0.0, 1.0]), np.array([0.0, 0.0, 1.0]))


def test_no_paired_shapes_falls_back_to_the_default(face: FaceRig) -> None:
    keep = [b for b, n in enumerate(face.blendshape_names) if n == "jawOpen"]
    rig = FaceRig(face.neutral, face.faces, ("jawOpen",), face.displacements[keep])
    frame = detect_frame(rig)
    assert frame.source == "default" and "assumed +Y up" in frame.note
    np.testing.assert_array_equal(frame.up, DEFAULT_FRAME.up)


def test_the_spec_records_the_frame(tmp_path) -> None:  # type: ignore[no-untyped-def]
    import dataclasses
    from pathlib import Path

    from facekit.errors import SpecError
    from facekit.spec import load_spec, save_spec

    designs = Path(__file__).resolve().parents[1] / "designs" / "default"
    spec = load_spec(designs)  # written before the frame was recorded: the default frame
    np.testing.assert_array_equal(spec.up, [0, 1, 0])
    turned = dataclasses.replace(
        spec, up=np.array([0.0, 0.0, 1.0]), forward=np.array([0.0, -1.0, 0.0])
    )
    save_spec(turned, tmp_path / "turned")
    again = load_spec(tmp_path / "turned")
    np.testing.assert_array_equal(again.up, [0, 0, 1])
    np.testing.assert_array_equal(again.forward, [0, -1, 0])
    assert "frame:" in (tmp_path / "turned" / "robot.yaml").read_text()
    with pytest.raises(SpecError, match="perpendicular unit vectors"):
        dataclasses.replace(spec, forward=np.array([0.0, 1.0, 0.0]))
