"""The robot spec: everything the runtime needs to drive a designed robot face.

Stored as ``DIR/robot.yaml`` (human-readable: control points, actuators, servo channels and
calibration, regions) plus ``DIR/robot.npz`` (arrays); see :mod:`facekit.spec.io`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, VERTEX_REGIONS
from ..errors import SpecError
from ..tolerances import COMMAND_SLACK, CONTROL_RATE_HZ
from .actuators import Actuator
from .control_points import ControlPoint, stack_control_points
from .servo import ServoModel

#: Version of the spec format this facekit writes and reads.
SPEC_VERSION = 1


@dataclass(frozen=True)
class RobotSpec:
    """A designed robot face.

    Attributes:
        name: the design's name.
        control_points: (J,) the B6DOF control points.
        actuators: (A,) the servos, face and jaw first, neck last.
        neutral: (U, 3) metres, the rig's neutral vertices in the rig's order.
        faces: (F, 3) triangles.
        blendshape_names: (B,) ARKit names in :data:`BLENDSHAPE_NAMES` order.
        blendshapes: (B, U, 3) metres, the displacement the robot *reaches* for each
            blendshape at weight 1 (forward kinematics of :attr:`blendshape_commands`); the robot
            blendshape decoder's basis.
        target_blendshapes: (B, U, 3) metres, the rig's own displacements (the design target).
        blendshape_commands: (B, A) actuator commands that reach each blendshape.
        weights: (U, J) skinning weights (rows sum to <= 1; the rest stays on the skull).
        vertex_regions: (U,) region label per vertex.
        control_rate_hz: the runtime's control rate [Hz].
        servo_model: servo dynamics for simulation.
        head_pivot: (3,) metres, the neck's rotation centre.
        up: (3,) unit vector, the face's up in the rig's coordinates (views look at the face
            from ``forward``; poses and bounds stay in the rig's frame).
        forward: (3,) unit vector, the direction the face looks, perpendicular to ``up``.
    """

    name: str
    control_points: tuple[ControlPoint, ...]
    actuators: tuple[Actuator, ...]
    neutral: NDArray[np.float64]
    faces: NDArray[np.int64]
    blendshape_names: tuple[str, ...]
    blendshapes: NDArray[np.float64]
    target_blendshapes: NDArray[np.float64]
    blendshape_commands: NDArray[np.float64]
    weights: NDArray[np.float64]
    vertex_regions: NDArray[np.str_]
    control_rate_hz: float = CONTROL_RATE_HZ
    servo_model: ServoModel = field(default_factory=ServoModel)
    head_pivot: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    up: NDArray[np.float64] = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    forward: NDArray[np.float64] = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def __post_init__(self) -> None:
        neutral = np.asarray(self.neutral, dtype=np.float64)
        faces = np.asarray(self.faces, dtype=np.int64)
        blendshapes = np.asarray(self.blendshapes, dtype=np.float64)
        targets = np.asarray(self.target_blendshapes, dtype=np.float64)
        commands = np.asarray(self.blendshape_commands, dtype=np.float64)
        weights = np.asarray(self.weights, dtype=np.float64)
        regions = np.asarray(self.vertex_regions).astype("<U6")
        names = tuple(str(n) for n in self.blendshape_names)
        num_vertices = len(neutral)
        num_shapes = len(names)
        num_points = len(self.control_points)
        num_actuators = len(self.actuators)
        stack_control_points(self.control_points)  # validates names

        def check(name: str, array: NDArray[np.generic], shape: tuple[int, ...]) -> None:
            if array.shape != shape:
                raise SpecError(f"{name} must have shape {shape}, got {array.shape}")
            if array.dtype.kind == "f" and not np.all(np.isfinite(array)):
                raise SpecError(f"{name} has NaN or infinite values")

        if neutral.ndim != 2 or neutral.shape[1] != 3:
            raise SpecError(f"neutral must be (U, 3), got {neutral.shape}")
        check("neutral", neutral, (num_vertices, 3))
        if (
            faces.ndim != 2
            or faces.shape[1] != 3
            or faces.min(initial=0) < 0
            or faces.max(initial=0) >= num_vertices
        ):
            raise SpecError(f"faces must be (F, 3) indices into {num_vertices} vertices")
        unknown = [n for n in names if n not in BLENDSHAPE_NAMES]
        if unknown:
            raise SpecError(
                f"blendshape_names {unknown} are not driven ARKit names; valid: {', '.join(BLENDSHAPE_NAMES)}"
            )
        if list(names) != sorted(names, key=BLENDSHAPE_NAMES.index) or len(set(names)) != len(
            names
        ):
            raise SpecError(
                "blendshape_names must be unique and in facekit.arkit.BLENDSHAPE_NAMES order"
            )
        check("blendshapes", blendshapes, (num_shapes, num_vertices, 3))
        check("target_blendshapes", targets, (num_shapes, num_vertices, 3))
        check("blendshape_commands", commands, (num_shapes, num_actuators))
        check("weights", weights, (num_vertices, num_points))
        check("vertex_regions", regions, (num_vertices,))
        if np.any(weights < 0) or np.any(weights.sum(axis=1) > 1.0 + 1e-6):
            raise SpecError("weights must be non-negative with rows summing to at most 1")
        bad_regions = sorted(set(regions.tolist()) - set(VERTEX_REGIONS))
        if bad_regions:
            raise SpecError(
                f"vertex_regions has unknown regions {bad_regions}; valid: {', '.join(VERTEX_REGIONS)}"
            )
        point_names = {p.name for p in self.control_points}
        actuator_names = [a.name for a in self.actuators]
        if len(set(actuator_names)) != len(actuator_names):
            raise SpecError("actuator names must be unique")
        channels = [a.channel.index for a in self.actuators]
        if len(set(channels)) != len(channels):
            raise SpecError("two actuators share a servo channel")
        for index, actuator in enumerate(self.actuators):
            for driven, _ in actuator.driven:
                if driven not in point_names:
                    raise SpecError(
                        f"actuators[{index}] ({actuator.name}) drives unknown control point "
                        f"{driven!r}; control points: {', '.join(sorted(point_names))}"
                    )
        lower = np.array([a.lower for a in self.actuators])
        upper = np.array([a.upper for a in self.actuators])
        if np.any(commands < lower - COMMAND_SLACK) or np.any(commands > upper + COMMAND_SLACK):
            raise SpecError("blendshape_commands must lie inside every actuator's command limits")
        if not (np.isfinite(self.control_rate_hz) and 1.0 <= self.control_rate_hz <= 1000.0):
            raise SpecError(f"control_rate_hz must be in [1, 1000], got {self.control_rate_hz}")
        head_pivot = np.asarray(self.head_pivot, dtype=np.float64)
        check("head_pivot", head_pivot, (3,))
        up, forward = np.asarray(self.up, np.float64), np.asarray(self.forward, np.float64)
        check("up", up, (3,))
        check("forward", forward, (3,))
        lengths = np.linalg.norm([up, forward], axis=1)
        if not np.allclose(lengths, 1.0, atol=1e-6) or abs(float(up @ forward)) > 1e-6:
            raise SpecError(f"up {up.tolist()} and forward {forward.tolist()} must be "
                            "perpendicular unit vectors")  # fmt: skip
        for attribute, value in (
            ("neutral", neutral), ("faces", faces), ("blendshapes", blendshapes),
            ("target_blendshapes", targets), ("blendshape_commands", commands),
            ("weights", weights), ("vertex_regions", regions), ("blendshape_names", names),
            ("head_pivot", head_pivot), ("control_rate_hz", float(self.control_rate_hz)),
            ("up", up), ("forward", forward),
        ):  # fmt: skip
            object.__setattr__(self, attribute, value)

    @property
    def face_actuator_indices(self) -> NDArray[np.int64]:
        """Indices of actuators that drive control points (face and jaw)."""
        return np.array(
            [i for i, a in enumerate(self.actuators) if a.module != "neck"], dtype=np.int64
        )

    @property
    def neck_actuator_indices(self) -> NDArray[np.int64]:
        """Indices of neck actuators."""
        return np.array(
            [i for i, a in enumerate(self.actuators) if a.module == "neck"], dtype=np.int64
        )

    @property
    def command_limits(self) -> NDArray[np.float64]:
        """(A, 2) lower/upper command limits of every actuator."""
        return np.array([[a.lower, a.upper] for a in self.actuators])

    @property
    def actuation_matrix(self) -> NDArray[np.float64]:
        """(J * 6, A): control-point local poses (row ``6 j + k``) per unit command."""
        index = {p.name: j for j, p in enumerate(self.control_points)}
        matrix = np.zeros((6 * len(self.control_points), len(self.actuators)))
        for a, actuator in enumerate(self.actuators):
            for driven, pose in actuator.driven:
                j = index[driven]
                matrix[6 * j : 6 * j + 6, a] = pose
        return matrix

    def poses_from_commands(self, commands: NDArray[np.float64]) -> NDArray[np.float64]:
        """Control-point local poses for commands: (..., A) -> (..., J, 6)."""
        flat = np.asarray(commands, dtype=np.float64) @ self.actuation_matrix.T
        return flat.reshape(*flat.shape[:-1], len(self.control_points), 6)

    def control_point_arrays(
        self,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Pivots (J, 3), frames (J, 3, 3) and pose bounds (J, 6, 2)."""
        return stack_control_points(self.control_points)
