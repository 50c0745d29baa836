"""A coefficient sequence driven through the simulated robot, ready to look at.

The viewer, the renderer and the demo all show the same thing: the coefficients go through the
one offline pipeline (:func:`facekit.runtime.pipeline.simulate_sequence`, the one ``facekit
simulate`` and the tracking report run) and the skin the simulated robot reaches is compared
with the rig's own target face for the same coefficients.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..coefficients import CoefficientSequence
from ..errors import RuntimeLayerError
from ..runtime.pipeline import PipelineOptions, SimulationResult, simulate_sequence, skin_chunks
from ..spec.model import RobotSpec
from ..tolerances import WHOLE_NUMBER_SLACK

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SimulatedPlayback:
    """A sequence played on the simulated robot, one row per control tick, with its skin.

    Attributes:
        result: the pipeline's result (commands, servo commands, what was clipped).
        skin: (T, U, 3) float32 metres, the simulated robot's skin displacement from neutral.
        target: (T, U, 3) float32 metres, the rig's own displacement for the same coefficients.
    """

    result: SimulationResult
    skin: NDArray[np.float32]
    target: NDArray[np.float32]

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
    return SimulatedPlayback(result, skin, target)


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


#: The most video frames per second the renderer and the viewer accept [Hz].
MAX_FPS = 240.0


def frame_times(duration_s: float, fps: float) -> FloatArray:
    """Times [s] of the video frames covering ``[0, duration_s]`` at ``fps``.

    Raises:
        RuntimeLayerError: ``fps`` outside (0, :data:`MAX_FPS`].
    """
    if not (math.isfinite(fps) and 0 < fps <= MAX_FPS):
        raise RuntimeLayerError(f"fps must be a number in (0, {MAX_FPS:g}] frames/s, got {fps}")
    return np.arange(math.floor(duration_s * fps + WHOLE_NUMBER_SLACK) + 1) / fps
