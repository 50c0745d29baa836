"""Every view looks at the face from its front whatever the rig's frame (facekit.viz.framing):
a Z-up rig facing -Y renders, frames and reports exactly like the same face in facekit's
own Y-up, +Z-forward frame; poses and exports stay in the rig's frame."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from facekit.viz.framing import face_basis, to_view
from facekit.viz.render import Rasteriser, build_camera

# facekit frame -> a Z-up rig looking along -Y: +Y -> +Z, +Z -> -Y, +X (the left) stays +X
TURN = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def _z_up(spec):  # type: ignore[no-untyped-def]
    return dataclasses.replace(
        spec,
        neutral=spec.neutral @ TURN.T,
        blendshapes=spec.blendshapes @ TURN.T,
        target_blendshapes=spec.target_blendshapes @ TURN.T,
        up=np.array([0.0, 0.0, 1.0]),
        forward=np.array([0.0, -1.0, 0.0]),
    )


def test_face_basis_turns_the_rig_into_the_face_frame(tiny_spec) -> None:
    assert face_basis(tiny_spec) is None  # facekit's own frame: no turn at all
    assert to_view(tiny_spec.neutral, None) is tiny_spec.neutral
    turned = _z_up(tiny_spec)
    np.testing.assert_allclose(to_view(turned.neutral, face_basis(turned)), tiny_spec.neutral,
                               atol=1e-15)  # fmt: skip


def test_z_up_rig_facing_minus_y_renders_from_the_front(tiny_spec) -> None:
    turned = _z_up(tiny_spec)
    jaw = tiny_spec.blendshape_names.index("jawOpen")
    images = []
    for spec in (tiny_spec, turned):
        camera = build_camera(spec.neutral, 128, 128, basis=face_basis(spec))
        rasteriser = Rasteriser(spec.faces, camera)
        images.append(rasteriser.draw(spec.neutral + spec.blendshapes[jaw]))
        # a landmark: the jaw's lowest vertex projects to the same pixel
        lowest = int(np.argmin(tiny_spec.neutral[:, 1]))
        images.append(camera.project(spec.neutral[lowest : lowest + 1]))
    np.testing.assert_allclose(images[1], images[3], atol=1e-9)
    difference = np.abs(images[0].astype(int) - images[2].astype(int))
    assert difference.max() <= 2  # the same picture (rounding only)
    # without the spec's frame the Z-up face would be seen from below: a different picture
    side = Rasteriser(turned.faces, build_camera(turned.neutral, 128, 128))
    wrong = side.draw(turned.neutral + turned.blendshapes[jaw])
    assert np.abs(wrong.astype(int) - images[0].astype(int)).max() > 50


def test_viewer_and_design_report_frame_the_face_from_the_front(tiny_spec) -> None:
    pytest.importorskip("meshcat")
    from facekit.viz.design_report import front_view
    from facekit.viz.viewer import FaceViewer

    turned = _z_up(tiny_spec)
    np.testing.assert_allclose(front_view(turned), front_view(tiny_spec), atol=1e-15)
    plain, rotated = FaceViewer(tiny_spec), FaceViewer(turned)

    def world(viewer, points):  # type: ignore[no-untyped-def]
        return points @ viewer.rig_to_world[:3, :3].T + viewer.rig_to_world[:3, 3]

    np.testing.assert_allclose(world(rotated, turned.neutral), world(plain, tiny_spec.neutral),
                               atol=1e-12)  # fmt: skip
    assert (rotated.width_m, rotated.height_m) == pytest.approx((plain.width_m, plain.height_m))
    np.testing.assert_array_equal(turned.up, [0.0, 0.0, 1.0])  # the spec keeps the rig's frame
