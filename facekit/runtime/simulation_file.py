"""The ``facekit simulate`` output: a simulation as an ``.npz``, skin streamed to disk.

Members: ``time`` (T,) s, ``commands`` (T, A) the IK's actuator commands, ``servo_commands``
(T, A) where the simulated servos actually were, ``head_pose`` (T, 3) yaw, pitch, roll [rad]
when the input had one and, unless ``with_skin`` is False, ``vertices`` (T, U, 3) float32
metres (neutral plus the simulated skin), streamed chunk by chunk (never all frames in
memory). Written atomically (:class:`facekit.npz_stream.NpzStreamWriter`).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import OutputError
from ..npz_stream import NpzStreamWriter
from ..spec.model import RobotSpec
from .pipeline import SimulationResult, skin_chunks


def save_simulation(
    path: str | os.PathLike[str],
    spec: RobotSpec,
    result: SimulationResult,
    *,
    with_skin: bool = True,
) -> Path:
    """Write a simulation (see the module docstring).

    Args:
        path: the ``.npz`` to produce.
        spec: the robot that was simulated.
        result: :func:`facekit.runtime.pipeline.simulate_sequence`'s result.
        with_skin: also write the skin's vertices.

    Returns:
        The written path.

    Raises:
        OutputError: the file cannot be written.
    """
    destination = Path(path)
    try:
        with NpzStreamWriter(destination) as archive:
            archive.write("time", result.time)
            archive.write("commands", result.commands)
            archive.write("servo_commands", result.servo_commands)
            if result.sequence.head_pose is not None:
                archive.write("head_pose", result.sequence.head_pose)
            if with_skin:
                shape = (result.num_frames, len(spec.neutral), 3)
                with archive.stream("vertices", shape, np.dtype(np.float32)) as vertices:
                    for _, skin in skin_chunks(spec, result):
                        vertices.write((spec.neutral + skin).astype(np.float32))
    except OSError as error:
        raise OutputError(f"{destination}: cannot be written ({error.strerror or error})") from None
    return destination


__all__ = ["save_simulation"]
