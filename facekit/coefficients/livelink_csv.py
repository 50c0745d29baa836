"""The Live Link Face app's CSV export.

Header ``Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,...,RightEyeRoll``, one
row per frame, timecode ``HH:MM:SS:FF.mmm`` (FF the frame within the second at the timecode
rate, ``.mmm`` the sub-frame fraction). Head and eye angles in radians. Columns after the first
two are read by name, so other tools' orders and subsets work too. Times are read from the
take's first frame (the first frame is at 0 s).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray

from ..arkit import (
    BLENDSHAPE_NAMES,
    LIVE_LINK_CSV_NAMES,
    LIVE_LINK_POSE_NAMES,
    NUM_BLENDSHAPES,
    canonical_name,
)
from .csv_table import CsvTable
from .sequence import EYE_POSE_NAMES, HEAD_POSE_NAMES, CoefficientSequence, check_rate

#: Frame rates a Live Link timecode may count in [Hz]. A file whose rate is not given gets the
#: smallest of these above its highest frame number if it crosses a second boundary, else 60.
TIMECODE_RATES_HZ: tuple[float, ...] = (24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 120.0)

#: Header of a Live Link Face CSV as facekit writes it.
LIVELINK_HEADER: tuple[str, ...] = (
    "Timecode", "BlendShapeCount", *LIVE_LINK_CSV_NAMES, *LIVE_LINK_POSE_NAMES,
)  # fmt: skip

_INDEX = {name: i for i, name in enumerate(BLENDSHAPE_NAMES)}
_LIVELINK_ORDER = [_INDEX.get(canonical_name(n), -1) for n in LIVE_LINK_CSV_NAMES]


def parse_timecode(text: str) -> tuple[int, float] | None:
    """``HH:MM:SS:FF[.fff]`` -> (whole seconds, frame number with sub-frame fraction)."""
    parts = text.split(":")
    if len(parts) != 4:
        return None
    try:
        hours, minutes, seconds = (int(p) for p in parts[:3])
        frame = float(parts[3])
    except ValueError:
        return None
    if not (0 <= hours < 24 and 0 <= minutes < 60 and 0 <= seconds < 60 and 0 <= frame < 1000):
        return None
    return hours * 3600 + minutes * 60 + seconds, frame


def read_livelink(table: CsvTable, timecode_fps: float | None = None) -> CoefficientSequence:
    """The sequence in a Live Link Face CSV.

    Args:
        table: the file.
        timecode_fps: the rate its timecode frames count in [Hz]; None infers it from the
            highest frame number (see :data:`TIMECODE_RATES_HZ`).
    """
    header = table.header
    for index, want in enumerate(("Timecode", "BlendShapeCount")):
        if len(header) <= index or header[index] != want:
            got = header[index] if len(header) > index else "nothing"
            raise table.error(
                0, f"column {index + 1} is {got!r}, a Live Link Face CSV has {want!r} there"
            )
    channels, poses = table.blendshape_columns(  # value column -> position in the numeric block
        header[2:],
        1,
        LIVE_LINK_POSE_NAMES,
        f"{', '.join(LIVE_LINK_CSV_NAMES)}, {', '.join(LIVE_LINK_POSE_NAMES)}",
    )
    head_fields = (
        [poses[n] for n in HEAD_POSE_NAMES] if all(n in poses for n in HEAD_POSE_NAMES) else None
    )
    eye_fields = (
        [poses[n] for n in EYE_POSE_NAMES] if all(n in poses for n in EYE_POSE_NAMES) else None
    )
    frames_total = table.num_rows
    seconds = np.empty(frames_total)
    frames = np.empty(frames_total)
    values = np.zeros((frames_total, NUM_BLENDSHAPES))
    head = None if head_fields is None else np.empty((frames_total, 3))
    eyes = None if eye_fields is None else np.empty((frames_total, 6))
    targets = list(channels)
    fields = [channels[t] for t in targets]
    width = len(header)
    for first, rows in table.chunks(width, "Timecode, BlendShapeCount, blendshapes and pose"):
        for index, text in enumerate(table.first_fields(rows), start=first):
            stamp = parse_timecode(text)
            if stamp is None:
                raise table.error(index + 1, f"timecode {text!r}; expected HH:MM:SS:FF.mmm")
            seconds[index], frames[index] = stamp
        data = table.numbers(rows, first, slice(1, width), "BlendShapeCount, blendshapes and pose")
        part = slice(first, first + len(rows))
        values[part, targets] = data[:, fields]
        if head is not None and head_fields is not None:
            head[part] = data[:, head_fields]
        if eyes is not None and eye_fields is not None:
            eyes[part] = data[:, eye_fields]
    if timecode_fps is None:
        highest = float(np.floor(frames.max()))
        above = [r for r in TIMECODE_RATES_HZ if r > highest]
        if not above:
            raise table.error(
                1,
                f"timecode frame numbers reach {highest:.0f}; no known rate "
                f"({', '.join(f'{r:g}' for r in TIMECODE_RATES_HZ)}) has that many frames",
            )
        # frames count up to the rate only if the take crosses a second; a shorter take
        # cannot tell, and gets the Live Link Face app's (and facekit's) 60 fps
        crosses_second = bool(np.any(np.diff(seconds) != 0))
        fps = above[0] if crosses_second or 60.0 not in above else 60.0
    else:
        fps = check_rate(timecode_fps, "timecode_fps")
        if np.any(frames >= fps):
            bad = int(np.argmax(frames >= fps)) + 1
            raise table.error(bad, f"timecode frame {frames[bad - 1]:g} >= timecode rate {fps:g}")
    time = seconds + frames / fps
    # a recording that runs past midnight restarts its time of day
    wraps = np.concatenate([[0.0], np.cumsum(np.diff(time) < -43200.0) * 86400.0])
    time += wraps
    time -= time[0]
    return table.sequence(time, values, head, eyes)


def livelink_timecode(seconds: float, fps: float = 60.0) -> str:
    """``HH:MM:SS:FF.mmm`` for a time [s] with a timecode counting ``fps`` frames a second."""
    thousandths = round(seconds * fps * 1000.0)  # in thousandths of a timecode frame
    per_second = round(fps * 1000.0)
    whole, within = divmod(thousandths, per_second)
    hours, rest = divmod(int(whole) % 86400, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours:02d}:{minutes:02d}:{secs:02d}:{within // 1000:02d}.{within % 1000:03d}"


def livelink_row(
    seconds: float,
    values: NDArray[np.float64],
    head_pose: NDArray[np.float64] | None = None,
    fps: float = 60.0,
    eye_pose: NDArray[np.float64] | None = None,
) -> str:
    """One Live Link Face CSV row (no newline).

    Args:
        seconds: the frame's time from the start of the take [s].
        values: (51,) coefficients in :data:`BLENDSHAPE_NAMES` order.
        head_pose: optional (3,) head yaw, pitch, roll [rad] (0 when None).
        fps: the timecode's frame rate [Hz].
        eye_pose: optional (6,) left and right eye yaw, pitch, roll [rad] (0 when None).
    """
    numbers = np.asarray(values, dtype=np.float64).tolist()
    cells = [livelink_timecode(seconds, fps), str(len(LIVELINK_HEADER) - 2)]
    cells += [repr(numbers[i]) if i >= 0 else "0.0" for i in _LIVELINK_ORDER]
    head = [0.0] * 3 if head_pose is None else np.asarray(head_pose, dtype=np.float64).tolist()
    eyes = [0.0] * 6 if eye_pose is None else np.asarray(eye_pose, dtype=np.float64).tolist()
    cells += [*map(repr, head), *map(repr, eyes)]
    return ",".join(cells)


def livelink_lines(sequence: CoefficientSequence, timecode_fps: float = 60.0) -> Iterator[str]:
    """The Live Link Face CSV's lines, header first (no newlines); times from the first frame."""
    start = float(sequence.time[0])
    head, eyes = sequence.head_pose, sequence.eye_pose
    yield ",".join(LIVELINK_HEADER)
    for k in range(sequence.num_frames):
        yield livelink_row(
            float(sequence.time[k]) - start,
            sequence.values[k],
            None if head is None else head[k],
            timecode_fps,
            None if eyes is None else eyes[k],
        )


__all__ = [
    "LIVELINK_HEADER",
    "TIMECODE_RATES_HZ",
    "livelink_lines",
    "livelink_row",
    "livelink_timecode",
    "parse_timecode",
    "read_livelink",
]
