"""A coefficient sequence driven through the simulated robot, ready to look at.

The viewer, the renderer and the demo all show the same thing: the coefficients go through the
one offline pipeline (:func:`facekit.runtime.pipeline.simulate_sequence`, the one ``facekit
simulate`` and the tracking report run) and the skin the simulated robot reaches is compared
with the rig's own target face for the same coefficients.

The neck turns the whole face: the displayed faces (:meth:`SimulatedPlayback.shown`) are
rotated about the spec's ``head_pivot`` by the rotation the simulated neck servos reach
(:func:`head_rotations`, the inverse of the IK's head pose -> neck mapping). This is for
display only: the skin displacements, poses, commands and exports stay in the head's frame.
A playback without neck motion is shown exactly as its skin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..coefficients import CoefficientSequence
from ..errors import RuntimeLayerError
from ..kinematics import exp_so3
from ..runtime.pipeline import PipelineOptions, SimulationResult, simulate_sequence, skin_chunks
from ..spec.model import RobotSpec
from ..tolerances import WHOLE_NUMBER_SLACK

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SimulatedPlayback:
    """A sequence played on the simulated robot, one row per control tick, with its skin.

    Attributes:
        result: the pipeline's result (commands, servo commands, what was clipped).
        skin: (T, U, 3) float32 metres, the simulated robot's skin displacement from neutral
            (in the head's frame).
        target: (T, U, 3) float32 metres, the rig's own displacement for the same coefficients.
        head_rotation: (T, 3) the neck's reached rotation vectors [rad] (spec frame), or None
            when the neck does not move; both faces are shown turned by it (:meth:`shown`).
        pivot: (3,) the head's rotation centre [m] (with ``head_rotation``).
        neutral: (U, 3) the neutral face [m] (with ``head_rotation``).
    """

    result: SimulationResult
    skin: NDArray[np.float32]
    target: NDArray[np.float32]
    head_rotation: FloatArray | None = None
    pivot: FloatArray | None = None
    neutral: FloatArray | None = None

    def shown(
        self, frames: NDArray[np.float32], rows: NDArray[np.int64] | slice | int
    ) -> NDArray[np.float32]:
        """Displacements from neutral of ``frames[rows]`` as displayed, the face turned
        with the head.

        Args:
            frames: :attr:`skin` or :attr:`target` (T, U, 3).
            rows: which frames.

        Returns:
            (n, U, 3) float32 metres (U, 3 for an int ``rows``); ``frames[rows]`` itself
            where the neck does not turn.
        """
        picked = frames[rows]
        if self.head_rotation is None or self.pivot is None or self.neutral is None:
            return picked
        rotation = self.head_rotation[rows]
        return turn_head(picked, rotation, self.neutral, self.pivot)

    @property
    def time(self) -> FloatArray:
        """(T,) seconds from the first frame."""
        return self.result.time - float(self.result.time[0])

    @property
    def coefficients(self) -> FloatArray:
        """(T, 51) the coefficients IK saw (checked and clipped to [0, 1])."""
        return self.result.sequence.values

    @property
    def commands(self) -> FloatArray:
        """(T, A) the IK's actuator commands [-]."""
        return self.result.commands

    @property
    def servo_commands(self) -> FloatArray:
        """(T, A) where the simulated servos were [-]."""
        return self.result.servo_commands

    @property
    def rate_hz(self) -> float:
        """The control rate the rows are sampled at [Hz]."""
        return self.result.sequence.rate_hz if len(self.result.time) > 1 else math.inf


def head_rotations(spec: RobotSpec, servo_commands: FloatArray) -> FloatArray | None:
    """The head rotation the neck servos reach, per frame: (T, 3) rotation vectors [rad] in
    the spec's frame, about :attr:`RobotSpec.head_pivot`; None without neck motion.

    ``sum over neck servos of command * pose_per_unit[:3]``: the IK commands the neck with
    ``pinv(neck_rotation.T)`` of the head's rotation vector, so this is the rotation it
    reaches (exactly, within the servos' range).

    Args:
        spec: the robot.
        servo_commands: (T, A) where the simulated servos were [-].
    """
    neck = spec.neck_actuator_indices
    if len(neck) == 0:
        return None
    axes = np.array([spec.actuators[int(i)].pose_per_unit[:3] for i in neck], dtype=np.float64)
    rotation = np.asarray(servo_commands, dtype=np.float64)[:, neck] @ axes
    return rotation if np.any(rotation) else None


def turn_head(
    displacement: NDArray[np.float32],
    rotation: FloatArray,
    neutral: FloatArray,
    pivot: FloatArray,
) -> NDArray[np.float32]:
    """Displacements of a face turned rigidly about a pivot (display only).

    Args:
        displacement: (T, U, 3) or (U, 3) skin displacement from neutral [m].
        rotation: (T, 3) or (3,) rotation vectors [rad] (frames without rotation are
            returned as they are, bit for bit).
        neutral: (U, 3) the neutral face [m].
        pivot: (3,) the rotation centre [m].

    Returns:
        Displacement from neutral of ``pivot + R (neutral + displacement - pivot)``, float32,
        the shape of ``displacement``.
    """
    single = displacement.ndim == 2
    moved = np.array(displacement[None] if single else displacement, dtype=np.float32)
    vectors = np.asarray(rotation, dtype=np.float64).reshape(-1, 3)
    turning = np.nonzero(np.any(vectors != 0.0, axis=1))[0]
    if len(turning):
        matrices = exp_so3(vectors[turning])  # (n, 3, 3)
        about = neutral - pivot  # (U, 3)
        points = about[None] + moved[turning].astype(np.float64)
        turned = points @ matrices.transpose(0, 2, 1) - about[None]
        moved[turning] = turned.astype(np.float32)
    return moved[0] if single else moved


def shown_extremes(
    playback: SimulatedPlayback, frames: NDArray[np.float32], chunk: int = 256
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """Per-vertex (U, 3) minimum and maximum over time of ``frames`` as displayed
    (:meth:`SimulatedPlayback.shown`), e.g. to frame a camera on the turning head."""
    if playback.head_rotation is None:
        return frames.min(axis=0), frames.max(axis=0)
    low, high = None, None
    for start in range(0, len(frames), chunk):
        part = playback.shown(frames, slice(start, start + chunk))
        low = part.min(axis=0) if low is None else np.minimum(low, part.min(axis=0))
        high = part.max(axis=0) if high is None else np.maximum(high, part.max(axis=0))
    assert low is not None and high is not None
    return low, high


def playback_from_result(spec: RobotSpec, result: SimulationResult) -> SimulatedPlayback:
    """The skin and the rig's target face of an already simulated sequence.

    Args:
        spec: the robot that was simulated.
        result: :func:`facekit.runtime.pipeline.simulate_sequence`'s result.
    """
    values = result.sequence.values
    columns = np.array([BLENDSHAPE_NAMES.index(n) for n in spec.blendshape_names])
    targets = spec.target_blendshapes.reshape(len(columns), -1).astype(np.float32)
    frames, vertices = result.num_frames, len(spec.neutral)
    skin = np.empty((frames, vertices, 3), np.float32)
    target = np.empty((frames, vertices, 3), np.float32)
    for part, displacement in skin_chunks(spec, result):
        skin[part] = displacement
        target[part] = (values[part][:, columns].astype(np.float32) @ targets).reshape(
            -1, vertices, 3
        )
    rotation = head_rotations(spec, result.servo_commands)
    if rotation is None:
        return SimulatedPlayback(result, skin, target)
    pivot = np.asarray(spec.head_pivot, dtype=np.float64)
    return SimulatedPlayback(result, skin, target, rotation, pivot, spec.neutral)


def simulate_playback(
    spec: RobotSpec,
    coefficients: CoefficientSequence | FloatArray,
    *,
    dynamics: bool = True,
    clip: bool = False,
    strict: bool = False,
    source: str = "the coefficients",
) -> SimulatedPlayback:
    """Run coefficients through the offline pipeline, from the neutral pose, with the skin.

    Args:
        spec: the robot.
        coefficients: a :class:`facekit.coefficients.CoefficientSequence` (any rate; brought
            to ``spec.control_rate_hz`` by the one resampling rule) or a (T, 51) array at the
            control rate.
        dynamics: simulate servo speed, lag and delay (else ideal servos).
        clip: clip every out-of-range coefficient (the value rule's ``--clip``).
        strict: refuse any coefficient outside [0, 1] (``--strict``).
        source: what the coefficients came from, for messages.

    Raises:
        SafetyError: coefficients the value rule refuses.
        RuntimeLayerError: a bad shape.
    """
    options = PipelineOptions(dynamics=dynamics, clip=clip, strict=strict)
    return playback_from_result(spec, simulate_sequence(spec, coefficients, options, source=source))


#: The fewest video frames per second a render takes [Hz]: ffmpeg takes the rate with two
#: decimals (``-r 0.00`` for 1e-9 fps), and below one frame a second no player shows motion.
MIN_FPS = 1.0

#: The most video frames per second a render takes [Hz].
MAX_FPS = 240.0


def check_fps(fps: object) -> float:
    """Return ``fps`` if it is a video frame rate a render takes: a number in
    [:data:`MIN_FPS`, :data:`MAX_FPS`] (the one home of that range).

    Raises:
        RuntimeLayerError: ``fps`` is not a finite number in that range.
    """
    if not (
        isinstance(fps, (int, float))
        and not isinstance(fps, bool)
        and math.isfinite(fps)
        and MIN_FPS <= fps <= MAX_FPS
    ):
        raise RuntimeLayerError(
            f"fps must be a number in [{MIN_FPS:g}, {MAX_FPS:g}] frames/s, got {fps!r}"
        )
    return float(fps)


def frame_times(duration_s: float, fps: float) -> FloatArray:
    """Times [s] of the video frames covering ``[0, duration_s]`` at ``fps``.

    Raises:
        RuntimeLayerError: ``fps`` is not in [:data:`MIN_FPS`, :data:`MAX_FPS`]
            (:func:`check_fps`).
    """
    check_fps(fps)
    return np.arange(math.floor(duration_s * fps + WHOLE_NUMBER_SLACK) + 1) / fps
