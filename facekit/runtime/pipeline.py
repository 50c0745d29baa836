"""The one offline pipeline: a coefficient sequence -> the simulated robot.

``facekit simulate``, the viewer's playback, rendering, the tracking report and the demo all
run a sequence through :func:`simulate_sequence`, so the same take gives the same commands
everywhere:

1. :func:`facekit.coefficients.to_rate` (the one resampling rule) to the spec's control rate;
2. :func:`facekit.coefficients.check_values` (the one value rule: NaN refused, overshoot
   clipped with a summary, the rest refused unless ``clip``; ``strict`` refuses all);
3. optionally the zero-phase 7 Hz Butterworth (:func:`facekit.coefficients.smooth_offline`),
   clipped to [0, 1] again;
4. IK (:func:`facekit.runtime.ik.build_ik`, batch, rate-limited) and the servo simulator
   (:class:`facekit.runtime.simulator.Simulator`), from neutral, :data:`CHUNK_FRAMES` frames
   at a time.

The skin is not kept (a minute of the FLAME rig's skin is 0.5 GB): :func:`skin_chunks` computes
it from the servo commands, :data:`SKIN_CHUNK_FRAMES` frames at a time, for whoever needs it.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..coefficients import CoefficientSequence, ValueCheck, check_values, to_rate
from ..errors import RuntimeLayerError
from ..spec.model import RobotSpec
from .ik import IKSolver, IKStatistics, build_ik
from .simulator import Simulator
from .skin_model import SkinModel

FloatArray = NDArray[np.float64]

#: Frames solved by IK and simulated at once (bounds the temporaries of long sequences).
CHUNK_FRAMES = 1024

#: Frames of skin computed at once (a chunk of the FLAME rig's 5023 vertices holds ~100 MB of
#: temporaries).
SKIN_CHUNK_FRAMES = 256

#: A coefficient this large on a channel the robot lacks is reported as ignored.
FOREIGN_CHANNEL_THRESHOLD = 1e-3


@dataclass(frozen=True)
class PipelineOptions:
    """How :func:`simulate_sequence` runs.

    Attributes:
        dynamics: simulate servo speed, lag and delay from the spec's servo model (else ideal).
        clip: clip every out-of-range coefficient (``--clip``), also beyond the overshoot band.
        strict: refuse any coefficient outside [0, 1] (``--strict``).
        smooth: zero-phase 5th-order 7 Hz Butterworth on the coefficients before IK.
        region_weights: per-region skin weights of the IK (see
            :func:`facekit.runtime.ik.build_ik`); None: the IK's defaults.

    Raises:
        RuntimeLayerError: both ``clip`` and ``strict``.
    """

    dynamics: bool = True
    clip: bool = False
    strict: bool = False
    smooth: bool = False
    region_weights: Mapping[str, float] | None = field(default=None, hash=False)

    def __post_init__(self) -> None:
        if self.clip and self.strict:
            raise RuntimeLayerError("choose clip or strict, not both")


class SimulationResult(NamedTuple):
    """A sequence played on the simulated robot, one row per control tick.

    Attributes:
        sequence: the coefficients IK saw, at the control rate (resampled, checked, clipped,
            smoothed), with the head pose and eye rotations.
        check: what the value rule clipped (its ``values`` are ``sequence.values``).
        commands: (T, A) the IK's actuator commands [-].
        servo_commands: (T, A) where the simulated servos were [-].
        dynamics: whether servo dynamics were simulated.
        statistics: the IK's statistics after the sequence.
        ignored_channels: blendshapes the sequence drives that the robot was not designed
            for (IK ignores them).
    """

    sequence: CoefficientSequence
    check: ValueCheck
    commands: FloatArray
    servo_commands: FloatArray
    dynamics: bool
    statistics: IKStatistics
    ignored_channels: tuple[str, ...]

    @property
    def time(self) -> FloatArray:
        """(T,) seconds, the sequence's times."""
        return self.sequence.time

    @property
    def num_frames(self) -> int:
        """T."""
        return self.sequence.num_frames

    def notes(self, source: str = "coefficients") -> list[str]:
        """One line per thing a user should know: what was clipped, what was ignored."""
        lines = []
        clipped = self.check.summary(source)
        if clipped:
            lines.append(clipped)
        if self.ignored_channels:
            lines.append(
                f"{source}: ignored {', '.join(self.ignored_channels)} (the robot was not "
                "designed for them)"
            )
        return lines


def as_sequence(
    coefficients: CoefficientSequence | FloatArray, rate_hz: float
) -> CoefficientSequence:
    """A :class:`CoefficientSequence` from a sequence or a (T, 51) array sampled at ``rate_hz``.

    Raises:
        RuntimeLayerError: an array of another shape.
    """
    if isinstance(coefficients, CoefficientSequence):
        return coefficients
    values = np.asarray(coefficients, dtype=np.float64)
    if values.ndim != 2 or values.shape[1] != len(BLENDSHAPE_NAMES):
        raise RuntimeLayerError(
            f"coefficients must be a CoefficientSequence or (T, {len(BLENDSHAPE_NAMES)}), got "
            f"shape {values.shape}"
        )
    return CoefficientSequence.from_rate(values, rate_hz)


def foreign_channels(spec: RobotSpec, values: FloatArray) -> tuple[str, ...]:
    """Blendshapes that ``values`` (T, 51) move but the robot was not designed for."""
    present = set(spec.blendshape_names)
    peaks = np.max(np.abs(np.atleast_2d(values)), axis=0)
    return tuple(
        name
        for name, peak in zip(BLENDSHAPE_NAMES, peaks, strict=True)
        if name not in present and peak > FOREIGN_CHANNEL_THRESHOLD
    )


def prepare_coefficients(
    spec: RobotSpec,
    coefficients: CoefficientSequence | FloatArray,
    options: PipelineOptions = PipelineOptions(),
    *,
    source: str = "coefficients",
) -> tuple[CoefficientSequence, ValueCheck]:
    """Steps 1-3 of the pipeline: the sequence IK will see, and what the value rule clipped.

    Raises:
        SafetyError: values the value rule refuses (the message names frame and channel).
        CoefficientFileError: a bad control rate.
    """
    rate = spec.control_rate_hz
    framed = to_rate(as_sequence(coefficients, rate), rate)
    check = check_values(framed.values, clip=options.clip, strict=options.strict, source=source)
    values = check.values
    if options.smooth:
        from ..coefficients.smoothing import smooth_offline

        values = np.clip(smooth_offline(values, rate), 0.0, 1.0)
        check = check._replace(values=values)
    values.setflags(write=False)
    return framed.with_values(values), check


def simulate_sequence(
    spec: RobotSpec,
    coefficients: CoefficientSequence | FloatArray,
    options: PipelineOptions = PipelineOptions(),
    *,
    source: str = "coefficients",
    ik: IKSolver | None = None,
) -> SimulationResult:
    """Run a sequence through the offline pipeline, from the neutral pose.

    Args:
        spec: the robot.
        coefficients: a :class:`~facekit.coefficients.CoefficientSequence` (any rate) or a
            (T, 51) array at ``spec.control_rate_hz``.
        options: how to run.
        source: what the coefficients came from (a file name), for messages.
        ik: a solver of this spec to reuse (reset to neutral first); None builds one with
            ``options.region_weights``.

    Returns:
        Commands and servo commands per control tick, the sequence IK saw, what was clipped.

    Raises:
        SafetyError: coefficients the value rule refuses.
        RuntimeLayerError: bad shapes or options.
    """
    sequence, check = prepare_coefficients(spec, coefficients, options, source=source)
    if ik is None:
        weights = None if options.region_weights is None else dict(options.region_weights)
        ik = build_ik(spec, region_weights=weights)
    else:
        ik.reset()
    simulator = Simulator(spec, dynamics=options.dynamics)
    values, head = sequence.values, sequence.head_pose
    count = len(values)
    commands = np.empty((count, len(spec.actuators)))
    servo = np.empty_like(commands)
    for start in range(0, count, CHUNK_FRAMES):
        part = slice(start, start + CHUNK_FRAMES)
        commands[part] = ik.solve_batch(values[part], None if head is None else head[part])
        servo[part] = simulator.run(commands[part], with_skin=False).servo_commands
    return SimulationResult(
        sequence=sequence,
        check=check,
        commands=commands,
        servo_commands=servo,
        dynamics=options.dynamics,
        statistics=ik.statistics,
        ignored_channels=foreign_channels(spec, values),
    )


def skin_chunks(
    spec: RobotSpec, result: SimulationResult, chunk_frames: int = SKIN_CHUNK_FRAMES
) -> Iterator[tuple[slice, FloatArray]]:
    """The simulated robot's skin, chunk by chunk.

    Yields:
        (frames, (n, U, 3) skin displacements from neutral [m]) for consecutive chunks.
    """
    model = SkinModel.from_spec(spec)
    for start in range(0, result.num_frames, chunk_frames):
        part = slice(start, min(start + chunk_frames, result.num_frames))
        yield part, model.displacements(result.servo_commands[part])


__all__ = [
    "CHUNK_FRAMES",
    "SKIN_CHUNK_FRAMES",
    "PipelineOptions",
    "SimulationResult",
    "as_sequence",
    "foreign_channels",
    "prepare_coefficients",
    "simulate_sequence",
    "skin_chunks",
]
