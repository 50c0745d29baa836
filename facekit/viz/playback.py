"""A coefficient sequence driven through the simulated robot, ready to look at.

The viewer, the renderer and the demo all show the same thing: the coefficients go through the
runtime's IK and servo simulator (:mod:`facekit.runtime`) and the skin the simulated robot
reaches is compared with the rig's own target face for the same coefficients.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..errors import RuntimeLayerError
from ..spec.model import RobotSpec

FloatArray = NDArray[np.float64]

#: Frames run through IK and the simulator at once (bounds memory for long sequences).
CHUNK_FRAMES = 1024

#: A coefficient this large on a channel the robot lacks means the file is for another robot.
FOREIGN_CHANNEL_THRESHOLD = 1e-3


class SimulatedPlayback(NamedTuple):
    """A sequence played on the simulated robot, one row per control tick.

    Attributes:
        time: (T,) seconds from the first frame.
        coefficients: (T, 51) the coefficients after clipping to [0, 1].
        commands: (T, A) the IK's actuator commands [-].
        servo_commands: (T, A) where the simulated servos were [-].
        skin: (T, U, 3) float32 metres, the simulated robot's skin displacement from neutral.
        target: (T, U, 3) float32 metres, the rig's own displacement for the same coefficients.
    """

    time: FloatArray
    coefficients: FloatArray
    commands: FloatArray
    servo_commands: FloatArray
    skin: NDArray[np.float32]
    target: NDArray[np.float32]

    @property
    def rate_hz(self) -> float:
        """The control rate the rows are sampled at [Hz]."""
        return 1.0 / float(self.time[1] - self.time[0]) if len(self.time) > 1 else math.inf


def check_blendshape_sets(spec: RobotSpec, values: FloatArray, source: str) -> None:
    """Refuse coefficients that move blendshapes the robot was not designed for.

    Args:
        spec: the robot.
        values: (T, 51) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        source: what the coefficients came from (a file name), for the message.

    Raises:
        RuntimeLayerError: some channel the spec lacks is non-zero; names them and the spec's set.
    """
    present = set(spec.blendshape_names)
    peaks = np.max(np.abs(np.atleast_2d(values)), axis=0)
    foreign = [
        name
        for name, peak in zip(BLENDSHAPE_NAMES, peaks, strict=True)
        if name not in present and peak > FOREIGN_CHANNEL_THRESHOLD
    ]
    if foreign:
        raise RuntimeLayerError(
            f"{source} drives blendshapes {', '.join(foreign)} that robot {spec.name!r} was not "
            f"designed for; the robot has {len(present)}: {', '.join(spec.blendshape_names)}"
        )


def as_sequence(coefficients: Any, rate_hz: float) -> Any:
    """A :class:`CoefficientSequence` from a sequence or a (T, 51) array at ``rate_hz``."""
    from ..coefficients import CoefficientSequence

    if isinstance(coefficients, CoefficientSequence):
        return coefficients
    values = np.asarray(coefficients, dtype=np.float64)
    if values.ndim != 2 or values.shape[1] != len(BLENDSHAPE_NAMES):
        raise RuntimeLayerError(
            f"coefficients must be a CoefficientSequence or (T, {len(BLENDSHAPE_NAMES)}), got "
            f"shape {values.shape}"
        )
    return CoefficientSequence.from_rate(values, rate_hz)


def simulate_playback(
    spec: RobotSpec,
    coefficients: Any,
    *,
    dynamics: bool = True,
    clip: bool = True,
    source: str = "the coefficients",
) -> SimulatedPlayback:
    """Run coefficients through IK and the servo simulator, from the neutral pose.

    Args:
        spec: the robot.
        coefficients: a :class:`facekit.coefficients.CoefficientSequence` (any rate; it is
            resampled to ``spec.control_rate_hz``) or a (T, 51) array at the control rate.
        dynamics: simulate servo speed, lag and delay (else ideal servos).
        clip: clip a model's overshoot outside [0, 1] instead of refusing it.
        source: what the coefficients came from, for error messages.

    Raises:
        RuntimeLayerError: coefficients for blendshapes the robot lacks, or a bad shape.
        SafetyError: coefficients outside [0, 1] without ``clip``.
    """
    from ..coefficients import resample
    from ..runtime.ik import build_ik
    from ..runtime.safety import COEFFICIENT_TOLERANCE, check_coefficients
    from ..runtime.simulator import Simulator

    sequence = as_sequence(coefficients, spec.control_rate_hz)
    if abs(sequence.rate_hz - spec.control_rate_hz) > 1e-9:
        sequence = resample(sequence, spec.control_rate_hz)
    check_blendshape_sets(spec, sequence.values, source)
    values = check_coefficients(
        sequence.values, tolerance=math.inf if clip else COEFFICIENT_TOLERANCE
    )
    ik = build_ik(spec)
    simulator = Simulator(spec, dynamics=dynamics)
    columns = np.array([BLENDSHAPE_NAMES.index(n) for n in spec.blendshape_names])
    targets = spec.target_blendshapes.reshape(len(columns), -1).astype(np.float32)
    frames, vertices = len(values), len(spec.neutral)
    skin = np.empty((frames, vertices, 3), np.float32)
    target = np.empty((frames, vertices, 3), np.float32)
    commands = np.empty((frames, len(spec.actuators)))
    servo = np.empty_like(commands)
    head = sequence.head_pose
    for start in range(0, frames, CHUNK_FRAMES):
        part = slice(start, start + CHUNK_FRAMES)
        commands[part] = ik.solve_batch(values[part], None if head is None else head[part])
        state = simulator.run(commands[part], with_skin=True)
        assert state.skin is not None
        servo[part] = state.servo_commands
        skin[part] = state.skin
        target[part] = (values[part][:, columns].astype(np.float32) @ targets).reshape(
            -1, vertices, 3
        )
    time = np.asarray(sequence.time) - float(sequence.time[0])
    return SimulatedPlayback(time, values, commands, servo, skin, target)


def frame_times(duration_s: float, fps: float) -> FloatArray:
    """Times [s] of the video frames covering ``[0, duration_s]`` at ``fps``."""
    if not (math.isfinite(fps) and fps > 0):
        raise RuntimeLayerError(f"fps must be a positive number, got {fps}")
    return np.arange(math.floor(duration_s * fps + 1e-9) + 1) / fps
