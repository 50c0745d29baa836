"""Shared test fixtures: the reference data beside the checkout, skipped cleanly when absent."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """``../shared/data`` (see its README); skips the test where it is absent."""
    if not (SHARED_DATA / "README.md").exists():
        pytest.skip(f"reference data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def flame_rig_dir(shared_data: Path) -> Path:
    """The FLAME-topology ARKit rig folder (ABase.obj + 51 blendshape OBJs)."""
    path = shared_data / "flame-arkit"
    if not (path / "ABase.obj").exists():
        pytest.skip(f"FLAME ARKit rig not found at {path}")
    return path


@pytest.fixture(scope="session")
def speech_dir(shared_data: Path) -> Path:
    """Real speech clips with the paper model's coefficient output for each."""
    path = shared_data / "speech"
    if not path.is_dir():
        pytest.skip(f"speech clips not found at {path}")
    return path


def build_tiny_spec():  # type: ignore[no-untyped-def]
    """A small but complete robot spec: a 10x10 skin grid, one skin handle, one jaw joint.

    Three blendshapes (jawOpen, mouthSmileLeft, browInnerUp) reached by forward kinematics of
    their commands, three actuators (two face, one jaw) plus one neck actuator.
    """
    import numpy as np

    from facekit.kinematics import skin_displacements
    from facekit.spec import Actuator, ControlPoint, RobotSpec, ServoChannel

    xs, ys = np.meshgrid(np.linspace(-0.05, 0.05, 10), np.linspace(-0.05, 0.05, 10))
    neutral = np.column_stack([xs.ravel(), ys.ravel(), np.zeros(100)])
    faces = []
    for r in range(9):
        for c in range(9):
            i = r * 10 + c
            faces += [[i, i + 1, i + 10], [i + 1, i + 11, i + 10]]
    handle = ControlPoint(
        "mouth_corner_left", "mouth", "skin", neutral[55], np.eye(3),
        [[-5, 5], [-5, 5], [-3, 3]], [[-10, 10], [-10, 10], [-10, 10]], vertex=55,
    )  # fmt: skip
    jaw = ControlPoint(
        "jaw", "jaw", "joint", np.array([0.0, 0.0, -0.08]), np.eye(3),
        [[-2, 2], [-2, 2], [-2, 2]], [[-5, 25], [-5, 5], [-5, 5]],
    )  # fmt: skip
    points = (handle, jaw)
    weights = np.zeros((100, 2))
    distance = np.linalg.norm(neutral - neutral[55], axis=1)
    weights[:, 0] = np.clip(1.0 - distance / 0.03, 0.0, 1.0) * 0.9
    weights[neutral[:, 1] < -0.02, 1] = 1.0 - weights[neutral[:, 1] < -0.02, 0]
    actuators = (
        Actuator("mouth_corner_left.a0", "face", "mouth_corner_left",
                 np.array([0, 0, 0, 0.004, 0.003, 0.0]), -1.0, 1.0, "pulley", 14.0, 10.0,
                 ServoChannel(0, 0)),
        Actuator("mouth_corner_left.a1", "face", "mouth_corner_left",
                 np.array([0, 0, 0, 0.0, 0.0, 0.002]), 0.0, 1.0, "rocker", 12.0, 10.0,
                 ServoChannel(0, 1)),
        Actuator("jaw.a0", "jaw", "jaw", np.array([np.radians(20.0), 0, 0, 0, 0, 0]),
                 0.0, 1.0, "linkage", 20.0, 10.0, ServoChannel(0, 2)),
        Actuator("neck.yaw", "neck", "", np.array([0, np.radians(30.0), 0, 0, 0, 0]),
                 -1.0, 1.0, "linkage", 20.0, 30.0, ServoChannel(1, 0)),
    )  # fmt: skip
    names = ("jawOpen", "mouthSmileLeft", "browInnerUp")
    commands = np.array([[0.0, 0.0, 0.8, 0.0], [0.9, 0.3, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0]])
    matrix = np.zeros((12, 4))
    for a, act in enumerate(actuators[:3]):
        j = 0 if act.control_point == "mouth_corner_left" else 1
        matrix[6 * j : 6 * j + 6, a] = act.pose_per_unit
    poses = (commands @ matrix.T).reshape(3, 2, 6)
    pivots = np.stack([p.pivot for p in points])
    frames = np.stack([p.frame for p in points])
    reached = skin_displacements(neutral, weights, pivots, frames, poses)
    regions = np.where(neutral[:, 1] < -0.02, "jaw", "mouth")
    return RobotSpec(
        name="tiny", control_points=points, actuators=actuators, neutral=neutral,
        faces=np.array(faces), blendshape_names=names, blendshapes=reached,
        target_blendshapes=reached * 1.05, blendshape_commands=commands, weights=weights,
        vertex_regions=regions,
    )  # fmt: skip


@pytest.fixture()
def tiny_spec():  # type: ignore[no-untyped-def]
    """A small complete :class:`facekit.spec.RobotSpec` (see :func:`build_tiny_spec`)."""
    return build_tiny_spec()
