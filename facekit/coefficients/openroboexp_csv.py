"""The coefficient file written by OpenRoboExp (``utils/livelink_utils.py``).

Header ``bs,<52 names with _L/_R suffixes>``, rows ``k,<milliseconds>,<head position x3 [m]>,
<head rotation x3 [deg]>,<left eye x2 [deg]>,<right eye x2 [deg]>,<52 coefficients in header
order>``. The head rotation is read as the head pose (yaw, pitch, roll, converted to radians);
the eye angles (two per eye, their axes undocumented) are not read, and written as 0.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES, map_names, suffix_name
from .csv_table import CsvTable
from .sequence import CoefficientSequence

#: The OpenRoboExp header's blendshape order (Live Link pose-asset order, tongueOut last).
OPENROBOEXP_NAMES: tuple[str, ...] = (
    "browInnerUp", "browDownLeft", "browDownRight", "browOuterUpLeft", "browOuterUpRight",
    "eyeLookUpLeft", "eyeLookUpRight", "eyeLookDownLeft", "eyeLookDownRight", "eyeLookInLeft",
    "eyeLookInRight", "eyeLookOutLeft", "eyeLookOutRight", "eyeBlinkLeft", "eyeBlinkRight",
    "eyeSquintLeft", "eyeSquintRight", "eyeWideLeft", "eyeWideRight", "cheekPuff",
    "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "jawOpen",
    "jawForward", "jawLeft", "jawRight", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight",
    "mouthRollUpper", "mouthRollLower", "mouthShrugUpper", "mouthShrugLower", "mouthClose",
    "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight", "mouthDimpleLeft",
    "mouthDimpleRight", "mouthUpperUpLeft", "mouthUpperUpRight", "mouthLowerDownLeft",
    "mouthLowerDownRight", "mouthPressLeft", "mouthPressRight", "mouthStretchLeft",
    "mouthStretchRight", "tongueOut",
)  # fmt: skip

#: Number of pose values between the milliseconds and the coefficients in an OpenRoboExp row.
OPENROBOEXP_POSE_VALUES = 10

_INDEX = {name: i for i, name in enumerate(BLENDSHAPE_NAMES)}


def read_openroboexp(table: CsvTable) -> CoefficientSequence:
    """The sequence in an OpenRoboExp file (see the module docstring)."""
    header = table.header
    if header[0] != "bs":
        raise table.error(0, f"first field is {header[0]!r}; OpenRoboExp files start 'bs'")
    mapping = map_names(header[1:])
    if mapping.unknown:
        position = mapping.unknown[0]
        raise table.error(
            0,
            f"field {position + 2} {header[position + 1]!r} is not a blendshape name; valid: "
            f"{', '.join(suffix_name(n) for n in OPENROBOEXP_NAMES)}",
        )
    if mapping.repeated:
        raise table.error(0, "a blendshape name repeats in the header")
    names = [str(n) for n in mapping.canonical]
    width = 2 + OPENROBOEXP_POSE_VALUES + len(names)
    lead = 1 + OPENROBOEXP_POSE_VALUES  # first coefficient in the numeric block
    targets = [_INDEX[n] for n in names if n in _INDEX]
    fields = [lead + k for k, n in enumerate(names) if n in _INDEX]
    frames = table.num_rows
    time = np.empty(frames)
    values = np.zeros((frames, NUM_BLENDSHAPES))
    head = np.empty((frames, 3))
    what = f"'k', milliseconds, {OPENROBOEXP_POSE_VALUES} pose values, {len(names)} coefficients"
    for first, rows in table.chunks(width, what):
        for index, text in enumerate(table.first_fields(rows), start=first + 1):
            if text != "k":
                raise table.error(
                    index, f"row starts with {text!r}; OpenRoboExp rows start with 'k'"
                )
        data = table.numbers(rows, first, slice(1, width), "milliseconds, pose and coefficients")
        part = slice(first, first + len(rows))
        time[part] = data[:, 0] / 1000.0
        values[part, targets] = data[:, fields]
        head[part] = np.radians(data[:, 4:7])
    return table.sequence(time, values, head)


def openroboexp_lines(sequence: CoefficientSequence) -> Iterator[str]:
    """The OpenRoboExp file's lines, header first (no newlines)."""
    pose = sequence.head_pose
    order = [_INDEX.get(n, -1) for n in OPENROBOEXP_NAMES]
    yield ",".join(["bs", *(suffix_name(n) for n in OPENROBOEXP_NAMES)])
    for k in range(sequence.num_frames):
        head = np.degrees(pose[k]) if pose is not None else np.zeros(3)
        cells = ["k", repr(float(sequence.time[k]) * 1000.0), "0.0", "0.0", "0.0"]
        cells += [repr(float(v)) for v in head] + ["0.0"] * 4
        cells += [repr(float(sequence.values[k, i])) if i >= 0 else "0.0" for i in order]
        yield ",".join(cells)


__all__ = ["OPENROBOEXP_NAMES", "OPENROBOEXP_POSE_VALUES", "openroboexp_lines", "read_openroboexp"]
