"""What the robot can do, read from its spec: eyes, neck, eyelid and eyeball servo speeds.

The behaviour layer shapes its gestures to the robot: a blink closes no faster than the eyelid
servos can travel (so the IK's rate limit never cuts it into a twitch), saccades last at least
as long as the eyeball servos need, the head stays inside the neck's range and speed, and the
eyeLook coefficients are scaled by the eye rotation the robot reaches at weight 1. A spec
without eyeball or neck servos gives :class:`RobotCapabilities` whose ``notices`` say what the
layer leaves out; without a spec the layer assumes a free-moving face.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..spec.model import RobotSpec
from ..spec.transmissions import Transmissions
from ..tolerances import CONTROL_RATE_HZ, NEGLIGIBLE_GAIN

FloatArray = NDArray[np.float64]

#: eyeLook channels per eye and direction: [eye][direction], eye 0 left / 1 right,
#: direction 0 toward the subject's left (+x), 1 toward the right, 2 up, 3 down.
EYE_LOOK_NAMES: tuple[tuple[str, str, str, str], ...] = (
    ("eyeLookOutLeft", "eyeLookInLeft", "eyeLookUpLeft", "eyeLookDownLeft"),
    ("eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight", "eyeLookDownRight"),
)

#: The shapes the behaviour layer writes (besides an emotion's).
WRITTEN_SHAPES: tuple[str, ...] = (
    "eyeBlinkLeft", "eyeBlinkRight", "eyeSquintLeft", "eyeSquintRight", "browInnerUp",
    "browOuterUpLeft", "browOuterUpRight", "noseSneerLeft", "noseSneerRight",
    *(n for eye in EYE_LOOK_NAMES for n in eye),
)  # fmt: skip

#: Eye rotation at eyeLook weight 1 assumed without a robot [deg] (a rig-free face).
NOMINAL_EYE_DEG = 25.0

#: Eye pivots assumed without a robot (left, right), a typical adult head [m]: x toward the
#: subject's left, y up, z forward (facekit's rig frame).
NOMINAL_EYE_PIVOTS = np.array([[0.031, 0.03, 0.07], [-0.031, 0.03, 0.07]])

#: Head range assumed without a robot, (yaw, pitch, roll) [rad].
NOMINAL_HEAD_RANGE_RAD = np.radians([[-40.0, 40.0], [-25.0, 25.0], [-20.0, 20.0]])

#: A blink profile's steepest slope relative to its mean slope (raised-cosine ramps: pi/2).
RAMP_PEAK_SLOPE = math.pi / 2

#: An actuator that a shape moves by less than this command is not part of the gesture [-].
_COMMAND_FLOOR = 0.05


@dataclass(frozen=True)
class RobotCapabilities:
    """The parts of a robot the behaviour layer uses.

    Attributes:
        rate_hz: control rate [Hz].
        has_eyes: eyeball servos move the eyes (eyeLook* reach an eye rotation).
        eye_deg: (2, 4) eye rotation at eyeLook weight 1, per eye (left, right) and direction
            (toward the subject's left, right, up, down) [deg], from the spec's reached poses.
        eye_pivots: (2, 3) eye rotation centres (left, right) [m].
        eye_limit_deg: (2,) largest eye yaw and pitch the eyes reach [deg].
        eye_seconds_per_deg: eyeball servo time per degree of eye rotation [s/deg].
        head_range_rad: (3, 2) head (yaw, pitch, roll) range the neck reaches [rad]; zero rows
            for axes without a servo.
        neck_axes: (3,) which head axes a neck servo turns.
        head_step_rad: (3,) largest head change per control tick [rad].
        blink_close_min_s: (2,) shortest closing time the eyelid servos can follow, per eye
            (0 where no servo closes that eye) [s].
        blink_shapes: (2,) whether the robot has each eye's eyeBlink shape.
        channels: (51,) which of the driven ARKit shapes the robot has; the layer writes no
            other (a coefficient for a shape the robot lacks would move nothing, and the
            viewer and the simulator refuse such channels).
        notices: one line per thing the layer degrades (empty for a complete robot).
    """

    rate_hz: float
    has_eyes: bool
    eye_deg: FloatArray
    eye_pivots: FloatArray
    eye_limit_deg: FloatArray
    eye_seconds_per_deg: float
    head_range_rad: FloatArray
    neck_axes: NDArray[np.bool_]
    head_step_rad: FloatArray
    blink_close_min_s: FloatArray
    blink_shapes: NDArray[np.bool_]
    channels: NDArray[np.bool_]
    notices: tuple[str, ...]

    @property
    def has_neck(self) -> bool:
        """True if any head axis has a neck servo."""
        return bool(self.neck_axes.any())


def free_face(rate_hz: float = CONTROL_RATE_HZ) -> RobotCapabilities:
    """Capabilities of a face without a robot: nominal eyes and head, no servo limits."""
    return RobotCapabilities(
        rate_hz=float(rate_hz),
        has_eyes=True,
        eye_deg=np.full((2, 4), NOMINAL_EYE_DEG),
        eye_pivots=NOMINAL_EYE_PIVOTS.copy(),
        eye_limit_deg=np.array([NOMINAL_EYE_DEG, NOMINAL_EYE_DEG]),
        eye_seconds_per_deg=0.0,
        head_range_rad=NOMINAL_HEAD_RANGE_RAD.copy(),
        neck_axes=np.ones(3, dtype=bool),
        head_step_rad=np.full(3, np.inf),
        blink_close_min_s=np.zeros(2),
        blink_shapes=np.ones(2, dtype=bool),
        channels=np.ones(len(BLENDSHAPE_NAMES), dtype=bool),
        notices=(),
    )


def _servo_time(spec: RobotSpec, transmissions: Transmissions, name: str) -> float:
    """Time [s] the servos moved by one blendshape need to travel from neutral to it."""
    if name not in spec.blendshape_names:
        return 0.0
    row = spec.blendshape_commands[spec.blendshape_names.index(name)]
    moved = np.abs(row) >= _COMMAND_FLOOR
    if not moved.any():
        return 0.0
    travel = float(np.max(np.abs(transmissions.angle_deg(row))[moved]))
    model = spec.servo_model
    return travel / model.degrees_per_second + 2.0 * model.time_constant_s


def robot_capabilities(spec: RobotSpec | None) -> RobotCapabilities:
    """What the behaviour layer can use of a robot (see :class:`RobotCapabilities`).

    Args:
        spec: the robot, or None for a free face (:func:`free_face`).
    """
    if spec is None:
        return free_face()
    notices: list[str] = []
    rate = float(spec.control_rate_hz)
    transmissions = Transmissions.from_spec(spec)
    eyeballs = [i for i, p in enumerate(spec.control_points) if p.group == "eyeball"]
    eye_deg = np.zeros((2, 4))
    seconds_per_deg = 0.0
    pivots = NOMINAL_EYE_PIVOTS.copy()
    if len(eyeballs) >= 1:
        chosen = sorted(eyeballs, key=lambda i: -spec.control_points[i].pivot[0])[:2]
        if len(chosen) == 2:
            pivots = np.stack([spec.control_points[i].pivot for i in chosen])
        for eye, looks in enumerate(EYE_LOOK_NAMES):
            joint = chosen[min(eye, len(chosen) - 1)]
            for direction, name in enumerate(looks):
                if name not in spec.blendshape_names:
                    continue
                row = spec.blendshape_commands[spec.blendshape_names.index(name)]
                rotation = spec.poses_from_commands(row)[joint, :3]
                # yaw toward +x is +y rotation; looking down is +x rotation
                component = rotation[1] if direction < 2 else rotation[0]
                sign = (1.0, -1.0, -1.0, 1.0)[direction]
                eye_deg[eye, direction] = max(0.0, math.degrees(sign * float(component)))
                reached = eye_deg[eye, direction]
                if reached > 0:
                    seconds_per_deg = max(
                        seconds_per_deg, _servo_time(spec, transmissions, name) / reached
                    )
    has_eyes = bool(np.all(eye_deg > 0.5))
    if not has_eyes:
        missing = (
            "no eyeball control points" if not eyeballs else "eyeLook shapes that turn no eyeball"
        )
        notices.append(
            f"robot {spec.name!r} has {missing}: gaze moves the head only and leaves the "
            "eyeLook coefficients as they come"
        )
        eye_deg = np.full((2, 4), NOMINAL_EYE_DEG)
    neck = spec.neck_actuator_indices
    head_range = np.zeros((3, 2))
    for a in neck:
        actuator = spec.actuators[int(a)]
        rotation = actuator.pose_per_unit[:3][
            [1, 0, 2]
        ]  # (yaw about y, pitch about x, roll about z)
        ends = np.stack([actuator.lower * rotation, actuator.upper * rotation])
        head_range[:, 0] += ends.min(axis=0)
        head_range[:, 1] += ends.max(axis=0)
    neck_axes = (head_range[:, 1] - head_range[:, 0]) > math.radians(0.5)
    axes = ("yaw", "pitch", "roll")
    if not neck_axes.any():
        notices.append(
            f"robot {spec.name!r} has no neck servos: head gestures and head gaze-following are "
            "off (the head pose passes through unchanged)"
        )
    elif not neck_axes.all():
        lacking = [axes[i] for i in range(3) if not neck_axes[i]]
        notices.append(
            f"robot {spec.name!r} has no neck servo for head {', '.join(lacking)}: those head "
            "motions are off"
        )
    step = math.radians(spec.servo_model.degrees_per_second / rate)
    head_step = np.full(3, np.inf)
    for a in neck:
        actuator = spec.actuators[int(a)]
        rotation = np.abs(actuator.pose_per_unit[:3][[1, 0, 2]])
        per_degree = rotation / math.radians(
            actuator.half_range_deg
        )  # rad of head per rad of servo
        for axis in range(3):
            if per_degree[axis] > NEGLIGIBLE_GAIN:
                head_step[axis] = min(head_step[axis], step * per_degree[axis])
    blink_shapes = np.array([n in spec.blendshape_names for n in ("eyeBlinkLeft", "eyeBlinkRight")])
    channels = np.array([n in spec.blendshape_names for n in BLENDSHAPE_NAMES])
    lacking = [n for n in WRITTEN_SHAPES if n not in spec.blendshape_names]
    if lacking:
        notices.append(
            f"robot {spec.name!r} lacks {len(lacking)} of the shapes the behaviour layer "
            f"writes ({', '.join(lacking)}): those gestures are left out"
        )
    close_min = np.array(
        [
            RAMP_PEAK_SLOPE * _servo_time(spec, transmissions, n)
            for n in ("eyeBlinkLeft", "eyeBlinkRight")
        ]
    )
    limit = np.array([eye_deg[:, :2].min(), eye_deg[:, 2:].min()])
    return RobotCapabilities(
        rate_hz=rate,
        has_eyes=has_eyes,
        eye_deg=eye_deg,
        eye_pivots=pivots,
        eye_limit_deg=limit,
        eye_seconds_per_deg=seconds_per_deg,
        head_range_rad=head_range,
        neck_axes=neck_axes,
        head_step_rad=head_step,
        blink_close_min_s=close_min,
        blink_shapes=blink_shapes,
        channels=channels,
        notices=tuple(notices),
    )
