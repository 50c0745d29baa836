"""Gaze: fixations and saccades, aversion and return, micro-saccades, targets, eyes-then-head.

Angles are degrees, per eye ``(yaw, pitch)``: yaw toward the subject's left (+x), pitch
downward (the robot's rotation convention: +x rotation tilts the forward axis down). The
*gaze* is the eye's direction in the head's neutral frame (head motion included); the
*eye-in-head* angle is what the eyeball servos show (gaze minus the head's own rotation, so
the eyes stay on their target while the head nods and sways: the vestibulo-ocular reflex).

A fixation point is the listener (straight ahead, or the gaze target) or a glance away from it
(:class:`facekit.behaviour.config.GazeConfig` cites the distributions). A saccade moves the
gaze along a minimum-jerk profile whose duration follows the main sequence and is never
shorter than the eyeball servos need. The head follows the gaze with a critically damped lag
for the part beyond the eyes' comfortable range (plus a small share of the rest), so large
shifts are made by the eyes first and the head after (Freedman 2008).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..errors import BehaviourError
from ..tolerances import NEGLIGIBLE_DIRECTION
from .config import GazeConfig
from .prosody import ProsodyFrame
from .robot import EYE_LOOK_NAMES, RobotCapabilities
from .shapes import clamp, minimum_jerk

FloatArray = NDArray[np.float64]

#: Main sequence of saccades: duration = intercept + slope x amplitude (Carpenter 1988).
MAIN_SEQUENCE_S = (0.021, 0.0022)

#: A minimum-jerk profile's steepest slope relative to its mean slope.
MINIMUM_JERK_PEAK_SLOPE = 1.875

#: A gaze target must lie at least this far in front of each eye [m].
MIN_TARGET_DEPTH_M = 0.05

#: The eyes are kept this far inside their reach [-].
EYE_RANGE_MARGIN = 0.95

#: Largest micro-saccade [deg].
MAX_MICROSACCADE_DEG = 1.0

_LOOK_FLAT = np.array([BLENDSHAPE_NAMES.index(n) for eye in EYE_LOOK_NAMES for n in eye])


class EyeLook:
    """The eyeLook* coefficients of a robot as eye angles and back, on floats.

    Args:
        robot: the robot's eye rotation at eyeLook weight 1.
    """

    def __init__(self, robot: RobotCapabilities) -> None:
        self._columns = [int(c) for c in _LOOK_FLAT]
        self._deg = [float(v) for v in robot.eye_deg.ravel()]

    def angles(self, values: list[float]) -> list[list[float]]:
        """Eye-in-head angles, per eye ``[yaw, pitch]`` [deg], that 51 coefficients show."""
        d = self._deg  # per eye: toward +x, toward -x, up, down
        # each eyeLook weight clamped to [0, 1] (the same floats as min(max(v, 0), 1))
        w = [
            1.0 if v > 1.0 else (0.0 if v < 0.0 else v)
            for v in map(values.__getitem__, self._columns)
        ]
        return [
            [w[i] * d[i] - w[i + 1] * d[i + 1], w[i + 3] * d[i + 3] - w[i + 2] * d[i + 2]]
            for i in (0, 4)
        ]

    def write(self, values: list[float], out: FloatArray | None, angles: list[list[float]]) -> None:
        """Set the eyeLook* coefficients of ``values`` (and of ``out`` (51,), if given) in
        place to show per-eye ``[yaw, pitch]`` angles [deg]."""
        columns, deg = self._columns, self._deg
        for e, (yaw, pitch) in enumerate(angles):
            # per eye: toward +x, toward -x, up, down
            for j, signed in enumerate((yaw, -yaw, -pitch, pitch)):
                i = 4 * e + j
                value = (0.0 if signed < 0.0 else signed) / deg[i]  # min(max(s, 0) / d, 1)
                value = 1.0 if value > 1.0 else value
                values[columns[i]] = value
                if out is not None:
                    out[columns[i]] = value


def eye_look_angles(values: FloatArray, robot: RobotCapabilities) -> FloatArray:
    """Eye-in-head angles (2 eyes, yaw/pitch) [deg] that (51,) coefficients' eyeLook* show."""
    return np.array(EyeLook(robot).angles(np.asarray(values, dtype=np.float64).tolist()))


def write_eye_look(values: FloatArray, angles: FloatArray, robot: RobotCapabilities) -> None:
    """Set the eyeLook* coefficients of ``values`` (51,) in place to show ``angles`` (2, 2)."""
    EyeLook(robot).write(values.tolist(), values, np.asarray(angles, dtype=np.float64).tolist())


def target_angles(point: object, robot: RobotCapabilities) -> FloatArray:
    """Per-eye gaze (2, 2) [deg] that looks at a point of the head's neutral frame.

    Args:
        point: (3,) metres: x toward the robot's left, y up, z forward (the rig's frame).

    Raises:
        BehaviourError: not 3 finite numbers, or behind (or within 5 cm in front of) the eyes.
    """
    try:
        p = np.asarray(point, dtype=np.float64)
    except (TypeError, ValueError):
        p = np.full(1, np.nan)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise BehaviourError(
            f"a gaze target is 3 finite numbers (x left, y up, z forward) [m] in the head "
            f"frame, got {point!r}"
        )
    d = p - robot.eye_pivots
    if np.any(d[:, 2] < MIN_TARGET_DEPTH_M):
        eyes_z = float(robot.eye_pivots[:, 2].max())
        raise BehaviourError(
            f"gaze target {p.tolist()} m is behind the head (or closer than "
            f"{MIN_TARGET_DEPTH_M * 100:.0f} cm in front of the eyes): the robot looks forward "
            f"along +z, so a target needs z >= {eyes_z + MIN_TARGET_DEPTH_M:.3f} m"
        )
    yaw = np.degrees(np.arctan2(d[:, 0], d[:, 2]))
    pitch = np.degrees(np.arctan2(-d[:, 1], np.hypot(d[:, 0], d[:, 2])))
    return np.stack([yaw, pitch], axis=1)


class GazeGenerator:
    """Gaze for one run, frame by frame.

    Args:
        config: gaze settings.
        robot: eye reach, servo speed, head range and control rate.
        rng: this generator's own random stream.
        head_range_deg: (2, 2) yaw/pitch range the head-following may use [deg].
    """

    def __init__(
        self,
        config: GazeConfig,
        robot: RobotCapabilities,
        rng: np.random.Generator,
        head_range_deg: FloatArray,
    ) -> None:
        self.config = config
        self.robot = robot
        self.rng = rng
        self.dt = 1.0 / robot.rate_hz
        self.head_range_deg = np.asarray(head_range_deg, dtype=np.float64)
        self._target: FloatArray | None = None
        self._base = np.zeros((2, 2))
        self._from = np.zeros((2, 2))
        self._to = np.zeros((2, 2))
        self._goal = np.zeros((2, 2))  # the fixation point (micro-saccades scatter around it)
        self._start = 0.0
        self._duration = self.dt
        self._next: float | None = None
        self._micro: float | None = None
        self._retarget = False
        self._to_list = [[0.0, 0.0], [0.0, 0.0]]  # self._to as floats (the per-frame path)
        self._end = self._start + self._duration
        self._head = [0.0, 0.0]  # the head's gaze-following (yaw, pitch) [deg] and its speed
        self._head_velocity = [0.0, 0.0]
        self._head_goal: list[float] | None = None
        self._zero = np.zeros((2, 2))
        self.saccades = 0
        #: largest saccade started by the last :meth:`step` [deg] (0 if none)
        self.shift_deg = 0.0
        limit = robot.eye_limit_deg * EYE_RANGE_MARGIN
        self._eye_low = (
            -np.stack([robot.eye_deg[:, 1], robot.eye_deg[:, 2]], axis=1) * EYE_RANGE_MARGIN
        )
        self._eye_high = (
            np.stack([robot.eye_deg[:, 0], robot.eye_deg[:, 3]], axis=1) * EYE_RANGE_MARGIN
        )
        self._eye_bounds = [
            [(float(a), float(b)) for a, b in zip(low, high, strict=True)]
            for low, high in zip(self._eye_low, self._eye_high, strict=True)
        ]
        self._comfort = np.minimum(config.eye_comfort_deg, limit)

    @property
    def target(self) -> FloatArray | None:
        """Per-eye gaze of the current target (2, 2) [deg], or None (the listener ahead)."""
        return None if self._target is None else self._target.copy()

    def set_target(self, angles: FloatArray | None) -> None:
        """Look at per-eye gaze angles from :func:`target_angles` (None: straight ahead)."""
        self._target = None if angles is None else np.array(angles, dtype=np.float64)
        self._retarget = True

    def _gaze(self, t: float) -> FloatArray:
        x = (t - self._start) / self._duration
        return self._from + (self._to - self._from) * minimum_jerk(x)

    def _saccade(self, t: float, to: FloatArray) -> None:
        current = self._gaze(t)
        amplitude = float(np.max(np.hypot(*(to - current).T)))
        duration = MAIN_SEQUENCE_S[0] + MAIN_SEQUENCE_S[1] * amplitude
        servo = MINIMUM_JERK_PEAK_SLOPE * amplitude * self.robot.eye_seconds_per_deg
        self._from, self._to = current, to
        self._to_list = to.tolist()
        self._start, self._duration = t, max(duration, servo, 1e-3)
        self._end = self._start + self._duration
        self.saccades += 1
        self.shift_deg = max(self.shift_deg, amplitude)

    def _fixation_s(self, speaking: bool) -> float:
        config = self.config
        mean = config.speaking_fixation_s if speaking else config.silent_fixation_s
        shape = config.fixation_shape
        return max(config.min_fixation_s, float(self.rng.gamma(shape, mean / shape)))

    def _glance(self, size_deg: float, upward: bool = False) -> FloatArray:
        angle = float(self.rng.uniform(0.0, 2.0 * math.pi))
        direction = np.array([math.cos(angle), 0.6 * math.sin(angle)])
        if upward:
            direction[1] = -abs(direction[1])  # looking away while speaking: sideways or up
        offset = size_deg * direction / max(float(np.hypot(*direction)), NEGLIGIBLE_DIRECTION)
        return self._base + offset[None, :]

    def step(
        self, t: float, prosody: ProsodyFrame, head_deg: FloatArray, bias_deg: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """Eye-in-head angles (2, 2) and the head's gaze-following (yaw, pitch) [deg] at ``t``.

        Args:
            t: frame time [s].
            prosody: the frame's prosody.
            head_deg: (2,) the rest of the layer's head rotation (yaw, pitch) [deg], which
                the eyes compensate.
            bias_deg: (2,) offset of the listener direction (an emotion looking down) [deg].
        """
        eyes, head = self.advance(
            t, prosody, float(head_deg[0]), float(head_deg[1]),
            float(bias_deg[0]), float(bias_deg[1]),
        )  # fmt: skip
        return np.array(eyes), np.array(head)

    def advance(
        self,
        t: float,
        prosody: ProsodyFrame,
        head_yaw: float,
        head_pitch: float,
        bias_yaw: float = 0.0,
        bias_pitch: float = 0.0,
    ) -> tuple[list[list[float]], tuple[float, float]]:
        """:meth:`step` on floats (the layer's per-frame path: no array is made per frame).

        Returns:
            eyes: per eye (left, right) ``[yaw, pitch]`` eye-in-head angles [deg].
            head: the head's gaze-following (yaw, pitch) [deg].
        """
        config = self.config
        self.shift_deg = 0.0
        rng = self.rng
        new: FloatArray | None = None
        if self._next is None:
            self._next = t + float(rng.uniform(0.0, 1.0)) * self._fixation_s(prosody.speaking)
        if self._retarget or prosody.phrase_start or prosody.phrase_end or t >= self._next:
            bias = np.array([bias_yaw, bias_pitch])
            self._base = (self._zero if self._target is None else self._target) + bias
        if self._retarget:
            new, self._retarget = self._base.copy(), False
        elif prosody.phrase_start and rng.random() < config.aversion_probability:
            new = self._glance(config.aversion_deg, upward=True)
        elif prosody.phrase_end and rng.random() < config.return_probability:
            new = self._base.copy()
        elif t >= self._next:
            mutual = (
                config.speaking_mutual_probability
                if prosody.speaking
                else config.silent_mutual_probability
            )
            if rng.random() < mutual:
                new = self._base + rng.normal(0.0, 0.5, 2)[None, :]
            else:
                size = min(config.max_amplitude_deg, float(rng.exponential(config.amplitude_deg)))
                new = self._glance(size)
        if new is not None:
            self._goal = new
            self._head_goal = None
            self._saccade(t, new)
            self._next = t + self._duration + self._fixation_s(prosody.speaking)
            self._micro = (
                t + self._duration + float(rng.exponential(config.microsaccade_interval_s))
            )
        elif self._micro is not None and t >= self._micro and self.robot.has_eyes:
            size = min(MAX_MICROSACCADE_DEG, float(rng.exponential(config.microsaccade_deg)))
            angle = float(rng.uniform(0.0, 2.0 * math.pi))
            jump = size * np.array([math.cos(angle), math.sin(angle)])
            self._saccade(t, self._goal + jump[None, :])
            self._micro = t + max(0.25, float(rng.exponential(config.microsaccade_interval_s)))
        gaze = self._to_list if t >= self._end else self._gaze(t).tolist()
        if self._head_goal is None:
            goal = 0.5 * (self._goal[0] + self._goal[1])
            if self.robot.has_eyes:
                comfortable = clamp(goal, -self._comfort, self._comfort)
                goal = goal - comfortable + config.head_fraction * comfortable
            self._head_goal = clamp(
                goal, self.head_range_deg[:, 0], self.head_range_deg[:, 1]
            ).tolist()
        omega = 1.0 / config.head_follow_s
        stiffness, damping, dt = omega * omega, 2.0 * omega, self.dt
        head, velocity, goal_list = self._head, self._head_velocity, self._head_goal
        for axis in (0, 1):  # a critically damped follower per axis
            acceleration = stiffness * (goal_list[axis] - head[axis]) - damping * velocity[axis]
            velocity[axis] = velocity[axis] + dt * acceleration
            head[axis] = head[axis] + dt * velocity[axis]
        own_yaw, own_pitch = head[0] + head_yaw, head[1] + head_pitch
        eyes = []
        for (yaw, pitch), ((yaw_low, yaw_high), (pitch_low, pitch_high)) in zip(
            gaze, self._eye_bounds, strict=True
        ):
            # min(max(x, low), high) as conditionals (the same floats, any bounds)
            yaw -= own_yaw
            yaw = yaw_low if yaw_low > yaw else yaw
            pitch -= own_pitch
            pitch = pitch_low if pitch_low > pitch else pitch
            eyes.append([
                yaw_high if yaw_high < yaw else yaw, pitch_high if pitch_high < pitch else pitch
            ])  # fmt: skip
        return eyes, (head[0], head[1])
