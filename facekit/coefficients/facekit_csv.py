"""The facekit CSV: ``time`` then ARKit names, optional head pose and eye rotation columns.

Header ``time`` then ARKit camelCase names (any subset, any order, any accepted spelling;
missing channels are 0; ``tongueOut`` is accepted and ignored), optionally ``HeadYaw,
HeadPitch, HeadRoll`` and ``LeftEyeYaw ... RightEyeRoll`` [rad] (the Live Link Face app's
names; all of a group or none). Floats are written with ``repr`` so a file round-trips bit for
bit.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from .csv_table import CsvTable
from .sequence import EYE_POSE_NAMES, HEAD_POSE_NAMES, CoefficientSequence


def read_facekit(table: CsvTable) -> CoefficientSequence:
    """The sequence in a facekit CSV (see the module docstring)."""
    header = table.header
    if header[0] != "time":
        raise table.error(0, f"first column is {header[0]!r}; facekit CSV starts 'time'")
    channels, poses = table.blendshape_columns(  # value column -> field
        header[1:],
        1,
        (*HEAD_POSE_NAMES, *EYE_POSE_NAMES),
        f"time, {', '.join(BLENDSHAPE_NAMES)}, tongueOut (ignored), "
        f"{', '.join(HEAD_POSE_NAMES + EYE_POSE_NAMES)}",
    )
    groups = []
    for names in (HEAD_POSE_NAMES, EYE_POSE_NAMES):
        present = [n for n in names if n in poses]
        if present and len(present) != len(names):
            raise table.error(0, f"a pose needs all of {', '.join(names)}, got {present}")
        groups.append([poses[n] for n in names] if present else None)
    frames = table.num_rows
    time = np.empty(frames)
    values = np.zeros((frames, NUM_BLENDSHAPES))
    head = None if groups[0] is None else np.empty((frames, 3))
    eyes = None if groups[1] is None else np.empty((frames, 6))
    targets = list(channels)
    fields = [channels[t] for t in targets]
    width = len(header)
    for first, rows in table.chunks(width, f"time and {width - 1} named columns"):
        data = table.numbers(rows, first, slice(0, width), "time and coefficients")
        part = slice(first, first + len(rows))
        time[part] = data[:, 0]
        values[part, targets] = data[:, fields]
        if head is not None and groups[0] is not None:
            head[part] = data[:, groups[0]]
        if eyes is not None and groups[1] is not None:
            eyes[part] = data[:, groups[1]]
    return table.sequence(time, values, head, eyes)


def facekit_lines(sequence: CoefficientSequence) -> Iterator[str]:
    """The facekit CSV's lines, header first (no newlines)."""
    head, eyes = sequence.head_pose, sequence.eye_pose
    header = ["time", *BLENDSHAPE_NAMES]
    header += list(HEAD_POSE_NAMES) if head is not None else []
    header += list(EYE_POSE_NAMES) if eyes is not None else []
    yield ",".join(header)
    for k in range(sequence.num_frames):
        cells = [sequence.time[k : k + 1], sequence.values[k]]
        if head is not None:
            cells.append(head[k])
        if eyes is not None:
            cells.append(eyes[k])
        # repr of Python floats is the shortest text that reads back to the same double
        yield ",".join(map(repr, np.concatenate(cells).tolist()))


__all__ = ["facekit_lines", "read_facekit"]
