"""Blendshape-coefficient files: one sequence type, three file formats, resampling by time.

A :class:`CoefficientSequence` holds T frames of the 51 driven ARKit coefficients
(:data:`facekit.arkit.BLENDSHAPE_NAMES` order) with their timestamps. Files:

* ``facekit``: CSV, header ``time`` then ARKit camelCase names (any subset, any order; missing
  channels are 0; ``tongueOut`` is accepted and ignored), optionally ``HeadYaw``, ``HeadPitch``,
  ``HeadRoll`` [rad]. Floats are written with ``repr`` so a file round-trips bit for bit.
* ``livelink``: the Live Link Face app's CSV export, header
  ``Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,...,RightEyeRoll``, one row per
  frame, timecode ``HH:MM:SS:FF.mmm`` (FF the frame within the second at the timecode rate,
  ``.mmm`` the sub-frame fraction). Head angles in radians. Columns after the first two are
  read by name, so other tools' orders and subsets work too.
* ``openroboexp``: the CSV written by OpenRoboExp (``utils/livelink_utils.py``): header
  ``bs,<52 names with _L/_R suffixes>``, rows
  ``k,<milliseconds>,<head position x3 [m]>,<head rotation x3 [deg]>,<left eye x2 [deg]>,
  <right eye x2 [deg]>,<52 coefficients in header order>``.

``read_coefficients`` detects the format from the header. Every malformed file raises
:class:`facekit.errors.CoefficientFileError` naming the file, the line and what is valid.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..arkit import (
    BLENDSHAPE_NAMES,
    LIVE_LINK_CSV_NAMES,
    LIVE_LINK_POSE_NAMES,
    NUM_BLENDSHAPES,
    canonical_name,
    is_blendshape_name,
    suffix_name,
)
from ..errors import CoefficientFileError, OutputError, require_choice
from ..tolerances import CONTROL_RATE_HZ

#: File formats :func:`read_coefficients` understands (``"auto"`` detects one of them).
READ_FORMATS: tuple[str, ...] = ("auto", "facekit", "livelink", "openroboexp")

#: File formats :func:`write_coefficients` writes.
WRITE_FORMATS: tuple[str, ...] = ("facekit", "livelink", "openroboexp")

#: Frame rates a Live Link timecode may count in [Hz]. A file whose rate is not given gets the
#: smallest of these above its highest frame number if it crosses a second boundary, else 60.
TIMECODE_RATES_HZ: tuple[float, ...] = (24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 120.0)

#: Accepted frame/control rates [Hz].
RATE_RANGE_HZ = (0.1, 1000.0)

#: Head-pose column names in a facekit CSV (yaw, pitch, roll [rad]).
HEAD_POSE_NAMES: tuple[str, ...] = LIVE_LINK_POSE_NAMES[:3]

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


def _check_rate(rate_hz: float, what: str) -> float:
    rate = float(rate_hz)
    if not (math.isfinite(rate) and RATE_RANGE_HZ[0] <= rate <= RATE_RANGE_HZ[1]):
        raise CoefficientFileError(
            f"{what} must be a finite rate in [{RATE_RANGE_HZ[0]}, {RATE_RANGE_HZ[1]}] Hz, "
            f"got {rate_hz!r}"
        )
    return rate


@dataclass(frozen=True)
class CoefficientSequence:
    """T frames of the 51 driven ARKit coefficients with their times.

    Attributes:
        time: (T,) seconds, strictly increasing.
        values: (T, 51) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        rate_hz: nominal frame rate [Hz] (the files' actual spacing may vary).
        head_pose: (T, 3) head yaw, pitch, roll [rad], or None.
    """

    time: NDArray[np.float64]
    values: NDArray[np.float64]
    rate_hz: float
    head_pose: NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        time = np.array(self.time, dtype=np.float64)
        values = np.array(self.values, dtype=np.float64)
        if time.ndim != 1 or len(time) == 0:
            raise CoefficientFileError(f"time must be (T,) with T >= 1, got shape {time.shape}")
        if values.shape != (len(time), NUM_BLENDSHAPES):
            raise CoefficientFileError(
                f"values must be (T, {NUM_BLENDSHAPES}) = ({len(time)}, {NUM_BLENDSHAPES}), "
                f"got {values.shape}"
            )
        if not np.all(np.isfinite(time)):
            raise CoefficientFileError("time has NaN or infinite entries")
        steps = np.diff(time)
        if np.any(steps <= 0):
            frame = int(np.argmax(steps <= 0)) + 1
            raise CoefficientFileError(
                f"time must strictly increase; frame {frame} is at {time[frame]!r} s after "
                f"{time[frame - 1]!r} s"
            )
        if not np.all(np.isfinite(values)):
            frame = int(np.argmax(~np.all(np.isfinite(values), axis=1)))
            raise CoefficientFileError(f"values has NaN or infinite entries (frame {frame})")
        head_pose = None
        if self.head_pose is not None:
            head_pose = np.array(self.head_pose, dtype=np.float64)
            if head_pose.shape != (len(time), 3):
                raise CoefficientFileError(
                    f"head_pose must be (T, 3) = ({len(time)}, 3), got {head_pose.shape}"
                )
            if not np.all(np.isfinite(head_pose)):
                raise CoefficientFileError("head_pose has NaN or infinite entries")
            head_pose.setflags(write=False)
        time.setflags(write=False)
        values.setflags(write=False)
        object.__setattr__(self, "time", time)
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "head_pose", head_pose)
        object.__setattr__(self, "rate_hz", _check_rate(self.rate_hz, "rate_hz"))

    @classmethod
    def from_rate(
        cls,
        values: NDArray[np.float64],
        rate_hz: float,
        *,
        start_s: float = 0.0,
        head_pose: NDArray[np.float64] | None = None,
    ) -> CoefficientSequence:
        """A sequence sampled evenly: frame ``k`` at ``start_s + k / rate_hz`` seconds.

        Args:
            values: (T, 51) coefficients.
            rate_hz: frame rate [Hz].
            start_s: time of the first frame [s].
            head_pose: optional (T, 3) yaw, pitch, roll [rad].
        """
        rate = _check_rate(rate_hz, "rate_hz")
        count = len(np.asarray(values))
        return cls(start_s + np.arange(count) / rate, values, rate, head_pose)

    @property
    def num_frames(self) -> int:
        """Number of frames T."""
        return len(self.time)

    @property
    def duration_s(self) -> float:
        """Time from the first frame to the last [s]."""
        return float(self.time[-1] - self.time[0])

    @property
    def names(self) -> tuple[str, ...]:
        """Column names of :attr:`values` (:data:`facekit.arkit.BLENDSHAPE_NAMES`)."""
        return BLENDSHAPE_NAMES

    def channel(self, name: str) -> NDArray[np.float64]:
        """(T,) one blendshape's coefficients (any accepted spelling of its name)."""
        canonical = canonical_name(name)
        if canonical not in _INDEX:
            raise CoefficientFileError(
                f"{name!r} is not driven by facekit; valid: {', '.join(BLENDSHAPE_NAMES)}"
            )
        return self.values[:, _INDEX[canonical]]


def nominal_rate(time: NDArray[np.float64]) -> float:
    """Nominal frame rate [Hz] of timestamps: 1 / median step, rounded to 1e-6 Hz.

    A single frame gets the default control rate.
    """
    if len(time) < 2:
        return CONTROL_RATE_HZ
    return round(1.0 / float(np.median(np.diff(time))), 6)


# --------------------------------------------------------------------------- reading


class _Table:
    """Rows of a CSV file split into fields, remembering their line numbers."""

    def __init__(self, path: Path) -> None:
        self.path = path
        try:
            text = path.read_text(encoding="utf-8-sig")
        except FileNotFoundError:
            raise CoefficientFileError(f"{path}: no such coefficient file") from None
        except IsADirectoryError:
            raise CoefficientFileError(f"{path}: is a directory, not a coefficient file") from None
        except UnicodeDecodeError as error:
            raise CoefficientFileError(
                f"{path}: not a text CSV file (byte {error.start} is not UTF-8)"
            ) from None
        except OSError as error:
            raise CoefficientFileError(f"{path}: cannot be read ({error.strerror})") from None
        self.lines: list[int] = []
        self.texts: list[str] = []
        for number, line in enumerate(text.splitlines(), start=1):
            if line.strip():
                self.lines.append(number)
                self.texts.append(line)
        if not self.texts:
            raise CoefficientFileError(f"{path}: empty file; expected a header and frames")
        self.header = [field.strip() for field in self.texts[0].split(",")]

    def error(self, row: int, message: str) -> CoefficientFileError:
        return CoefficientFileError(f"{self.path}, line {self.lines[row]}: {message}")

    def body(self, width: int, what: str) -> list[str]:
        """The data rows' text (after the header), each checked to have ``width`` fields."""
        rows = self.texts[1:]
        if not rows:
            raise CoefficientFileError(f"{self.path}: header only, no frames")
        for index, row in enumerate(rows, start=1):
            fields = row.count(",") + 1
            if fields != width:
                raise self.error(
                    index, f"{fields} fields, expected {width} ({what}); truncated or corrupt row"
                )
        return rows

    @staticmethod
    def first_fields(rows: list[str]) -> list[str]:
        """The first field of every row."""
        return [row.split(",", 1)[0].strip() for row in rows]

    def numbers(self, rows: list[str], columns: slice, what: str) -> NDArray[np.float64]:
        """Parse ``columns`` of every row as finite floats, naming the first bad cell."""
        start, stop = columns.start or 0, columns.stop
        try:
            # numpy's C parser; the slow path below only runs to explain a failure
            array = np.loadtxt(
                rows, delimiter=",", usecols=range(start, stop), ndmin=2, dtype=np.float64
            )
        except ValueError:
            array = None
        if array is not None and array.shape[0] == len(rows) and np.all(np.isfinite(array)):
            return array
        for index, row in enumerate(rows, start=1):
            for offset, cell in enumerate(row.split(",")[start:stop]):
                cell = cell.strip()
                try:
                    number = float(cell)
                except ValueError:
                    number = None
                if number is None or not math.isfinite(number):
                    position = start + offset
                    name = self.header[position] if position < len(self.header) else ""
                    label = f" ({name})" if name else ""
                    raise self.error(
                        index,
                        f"field {position + 1}{label} is {cell!r}; {what} must be finite numbers",
                    )
        raise AssertionError("unreachable: a bad cell was detected but not found")


def _sequence(
    table: _Table,
    time: NDArray[np.float64],
    values: NDArray[np.float64],
    head_pose: NDArray[np.float64] | None,
) -> CoefficientSequence:
    steps = np.diff(time)
    if np.any(steps <= 0):
        frame = int(np.argmax(steps <= 0)) + 1
        raise table.error(
            frame + 1,  # row 0 is the header
            f"time {float(time[frame])!r} s does not increase after {float(time[frame - 1])!r} s; "
            "times must strictly increase",
        )
    rate = nominal_rate(time)
    if not RATE_RANGE_HZ[0] <= rate <= RATE_RANGE_HZ[1]:
        step = float(np.median(np.diff(time)))
        raise CoefficientFileError(
            f"{table.path}: frames are {step:g} s apart ({rate:g} Hz); frame rates must be in "
            f"[{RATE_RANGE_HZ[0]:g}, {RATE_RANGE_HZ[1]:g}] Hz: is the time column in seconds?"
        )
    return CoefficientSequence(time, values, rate, head_pose)


def _read_facekit(table: _Table) -> CoefficientSequence:
    header = table.header
    columns: list[int] = []
    pose_columns: dict[int, int] = {}
    seen: dict[str, int] = {}
    for position, name in enumerate(header[1:], start=1):
        if name in HEAD_POSE_NAMES:
            pose_columns[HEAD_POSE_NAMES.index(name)] = position
            columns.append(-1)
            continue
        if not is_blendshape_name(name):
            raise table.error(
                0,
                f"unknown column {name!r}; valid: time, {', '.join(BLENDSHAPE_NAMES)}, "
                f"tongueOut (ignored), {', '.join(HEAD_POSE_NAMES)}",
            )
        canonical = canonical_name(name)
        if canonical in seen:
            raise table.error(0, f"column {name!r} repeats {header[seen[canonical]]!r}")
        seen[canonical] = position
        columns.append(_INDEX.get(canonical, -1))
    rows = table.body(len(header), f"time and {len(header) - 1} named columns")
    data = table.numbers(rows, slice(0, len(header)), "time and coefficients")
    values = np.zeros((len(rows), NUM_BLENDSHAPES))
    for position, target in enumerate(columns, start=1):
        if target >= 0:
            values[:, target] = data[:, position]
    head_pose = None
    if pose_columns:
        if len(pose_columns) != 3:
            raise table.error(0, f"head pose needs all of {', '.join(HEAD_POSE_NAMES)}")
        head_pose = data[:, [pose_columns[k] for k in range(3)]]
    return _sequence(table, data[:, 0], values, head_pose)


def _parse_timecode(text: str) -> tuple[int, float] | None:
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


def _read_livelink(table: _Table, timecode_fps: float | None) -> CoefficientSequence:
    header = table.header
    for index, want in enumerate(("Timecode", "BlendShapeCount")):
        if len(header) <= index or header[index] != want:
            got = header[index] if len(header) > index else "nothing"
            raise table.error(
                0, f"column {index + 1} is {got!r}, a Live Link Face CSV has {want!r} there"
            )
    # the app writes LIVE_LINK_CSV_NAMES then LIVE_LINK_POSE_NAMES; read columns by name so
    # that other tools' column orders (or subsets) work too
    channels: dict[int, int] = {}
    poses: dict[str, int] = {}
    seen: set[str] = set()
    for position, name in enumerate(header[2:], start=1):  # position in the numeric block
        if name in LIVE_LINK_POSE_NAMES:
            poses[name] = position
            continue
        if not is_blendshape_name(name):
            raise table.error(
                0,
                f"unknown column {name!r}; valid: {', '.join(LIVE_LINK_CSV_NAMES)}, "
                f"{', '.join(LIVE_LINK_POSE_NAMES)}",
            )
        canonical = canonical_name(name)
        if canonical in seen:
            raise table.error(0, f"column {name!r} appears twice")
        seen.add(canonical)
        if canonical in _INDEX:
            channels[_INDEX[canonical]] = position
    rows = table.body(len(header), "Timecode, BlendShapeCount, blendshapes and pose")
    stamps: list[tuple[int, float]] = []
    for index, first in enumerate(table.first_fields(rows), start=1):
        stamp = _parse_timecode(first)
        if stamp is None:
            raise table.error(index, f"timecode {first!r}; expected HH:MM:SS:FF.mmm")
        stamps.append(stamp)
    data = table.numbers(rows, slice(1, len(header)), "BlendShapeCount, blendshapes and pose")
    seconds = np.array([s for s, _ in stamps], dtype=np.float64)
    frames = np.array([f for _, f in stamps])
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
        fps = _check_rate(timecode_fps, "timecode_fps")
        if np.any(frames >= fps):
            bad = int(np.argmax(frames >= fps)) + 1
            raise table.error(bad, f"timecode frame {frames[bad - 1]:g} >= timecode rate {fps:g}")
    time = seconds + frames / fps
    # a recording that runs past midnight restarts its time of day
    wraps = np.concatenate([[0.0], np.cumsum(np.diff(time) < -43200.0) * 86400.0])
    time = time + wraps
    time = time - time[0]
    values = np.zeros((len(rows), NUM_BLENDSHAPES))
    for target, position in channels.items():
        values[:, target] = data[:, position]
    head_pose = None
    if all(name in poses for name in HEAD_POSE_NAMES):
        head_pose = data[:, [poses[name] for name in HEAD_POSE_NAMES]]
    return _sequence(table, time, values, head_pose)


def _read_openroboexp(table: _Table) -> CoefficientSequence:
    header = table.header
    names: list[str] = []
    for position, name in enumerate(header[1:], start=2):
        if not is_blendshape_name(name):
            raise table.error(
                0,
                f"field {position} {name!r} is not a blendshape name; valid: "
                f"{', '.join(suffix_name(n) for n in OPENROBOEXP_NAMES)}",
            )
        names.append(canonical_name(name))
    if len(set(names)) != len(names):
        raise table.error(0, "a blendshape name repeats in the header")
    width = 2 + OPENROBOEXP_POSE_VALUES + len(names)
    rows = table.body(
        width,
        f"'k', milliseconds, {OPENROBOEXP_POSE_VALUES} pose values, {len(names)} coefficients",
    )
    for index, lead in enumerate(table.first_fields(rows), start=1):
        if lead != "k":
            raise table.error(index, f"row starts with {lead!r}; OpenRoboExp rows start with 'k'")
    data = table.numbers(rows, slice(1, width), "milliseconds, pose and coefficients")
    values = np.zeros((len(rows), NUM_BLENDSHAPES))
    first = 1 + OPENROBOEXP_POSE_VALUES
    for offset, name in enumerate(names):
        if name in _INDEX:
            values[:, _INDEX[name]] = data[:, first + offset]
    head_pose = np.radians(data[:, 4:7])
    return _sequence(table, data[:, 0] / 1000.0, values, head_pose)


def _detect(table: _Table) -> str:
    first = table.header[0]
    if first == "time":
        return "facekit"
    if first == "Timecode":
        return "livelink"
    if first == "bs":
        return "openroboexp"
    raise table.error(
        0,
        f"unrecognised header starting {first!r}; expected 'time,...' (facekit), "
        "'Timecode,BlendShapeCount,...' (Live Link Face) or 'bs,...' (OpenRoboExp)",
    )


def read_coefficients(
    path: str | os.PathLike[str], *, format: str = "auto", timecode_fps: float | None = None
) -> CoefficientSequence:
    """Read a coefficient file.

    Args:
        path: the file.
        format: one of :data:`READ_FORMATS`; ``"auto"`` decides from the header.
        timecode_fps: Live Link Face only: the rate its timecode frames count in [Hz]; None
            infers it from the highest frame number (see :data:`TIMECODE_RATES_HZ`).

    Returns:
        The sequence, times starting where the file starts (Live Link: at 0).

    Raises:
        CoefficientFileError: the file is missing, empty, truncated or malformed.
    """
    require_choice("coefficient file format", format, READ_FORMATS)
    table = _Table(Path(path))
    kind = _detect(table) if format == "auto" else format
    if kind == "facekit":
        if table.header[0] != "time":
            raise table.error(0, f"first column is {table.header[0]!r}; facekit CSV starts 'time'")
        return _read_facekit(table)
    if kind == "livelink":
        return _read_livelink(table, timecode_fps)
    if table.header[0] != "bs":
        raise table.error(0, f"first field is {table.header[0]!r}; OpenRoboExp files start 'bs'")
    return _read_openroboexp(table)


# --------------------------------------------------------------------------- writing


def livelink_timecode(seconds: float, fps: float = 60.0) -> str:
    """``HH:MM:SS:FF.mmm`` for a time [s] with a timecode counting ``fps`` frames a second."""
    thousandths = round(seconds * fps * 1000.0)  # in thousandths of a timecode frame
    per_second = round(fps * 1000.0)
    whole, within = divmod(thousandths, per_second)
    hours, rest = divmod(int(whole) % 86400, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours:02d}:{minutes:02d}:{secs:02d}:{within // 1000:02d}.{within % 1000:03d}"


#: Header of a Live Link Face CSV as facekit writes it.
LIVELINK_HEADER: tuple[str, ...] = (
    "Timecode", "BlendShapeCount", *LIVE_LINK_CSV_NAMES, *LIVE_LINK_POSE_NAMES,
)  # fmt: skip

_LIVELINK_ORDER = [_INDEX.get(canonical_name(n), -1) for n in LIVE_LINK_CSV_NAMES]


def livelink_row(
    seconds: float,
    values: NDArray[np.float64],
    head_pose: NDArray[np.float64] | None = None,
    fps: float = 60.0,
) -> str:
    """One Live Link Face CSV row (no newline).

    Args:
        seconds: the frame's time from the start of the take [s].
        values: (51,) coefficients in :data:`BLENDSHAPE_NAMES` order.
        head_pose: optional (3,) head yaw, pitch, roll [rad]; eye angles are written as 0.
        fps: the timecode's frame rate [Hz].
    """
    numbers = np.asarray(values, dtype=np.float64).tolist()
    cells = [livelink_timecode(seconds, fps), str(len(LIVELINK_HEADER) - 2)]
    cells += [repr(numbers[i]) if i >= 0 else "0.0" for i in _LIVELINK_ORDER]
    head = (
        [0.0, 0.0, 0.0] if head_pose is None else np.asarray(head_pose, dtype=np.float64).tolist()
    )
    cells += [*map(repr, head), *["0.0"] * 6]
    return ",".join(cells)


def _lines(sequence: CoefficientSequence, format: str, timecode_fps: float) -> Iterator[str]:
    """The file's lines, one at a time (header first)."""
    pose = sequence.head_pose
    if format == "facekit":
        header = ["time", *BLENDSHAPE_NAMES, *(HEAD_POSE_NAMES if pose is not None else ())]
        yield ",".join(header)
        for k in range(sequence.num_frames):
            cells = [sequence.time[k : k + 1], sequence.values[k]]
            if pose is not None:
                cells.append(pose[k])
            # repr of Python floats is the shortest text that reads back to the same double
            yield ",".join(map(repr, np.concatenate(cells).tolist()))
        return
    if format == "livelink":
        start = float(sequence.time[0])
        yield ",".join(LIVELINK_HEADER)
        for k in range(sequence.num_frames):
            head = None if pose is None else pose[k]
            yield livelink_row(
                float(sequence.time[k]) - start, sequence.values[k], head, timecode_fps
            )
        return
    header = ["bs", *(suffix_name(n) for n in OPENROBOEXP_NAMES)]
    order = [_INDEX.get(n, -1) for n in OPENROBOEXP_NAMES]
    yield ",".join(header)
    for k in range(sequence.num_frames):
        head = np.degrees(pose[k]) if pose is not None else np.zeros(3)
        cells = ["k", repr(float(sequence.time[k]) * 1000.0), "0.0", "0.0", "0.0"]
        cells += [repr(float(v)) for v in head] + ["0.0"] * 4
        cells += [repr(float(sequence.values[k, i])) if i >= 0 else "0.0" for i in order]
        yield ",".join(cells)


def write_coefficients(
    path: str | os.PathLike[str],
    sequence: CoefficientSequence,
    *,
    format: str = "facekit",
    timecode_fps: float = 60.0,
) -> Path:
    """Write a sequence atomically (to a temporary file in the same folder, then renamed).

    Args:
        path: destination file.
        sequence: what to write.
        format: one of :data:`WRITE_FORMATS`. ``facekit`` round-trips exactly.
        timecode_fps: Live Link Face only: the timecode's frame rate [Hz].

    Returns:
        The written path.

    Raises:
        OutputError: the destination cannot be written.
    """
    require_choice("coefficient file format", format, WRITE_FORMATS)
    fps = _check_rate(timecode_fps, "timecode_fps")
    destination = Path(path)
    folder = destination.parent if str(destination.parent) else Path(".")
    if not folder.is_dir():
        raise OutputError(f"{destination}: folder {folder} does not exist")
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{destination.name}.", dir=folder)
    except OSError as error:
        raise OutputError(f"{destination}: cannot write in {folder} ({error.strerror})") from None
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="") as stream:
            # Line by line, so an hour of frames never sits in memory as one string.
            for line in _lines(sequence, format, fps):
                stream.write(line)
                stream.write("\n")
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, destination)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
    return destination


# --------------------------------------------------------------------------- resampling


def resample(sequence: CoefficientSequence, rate_hz: float) -> CoefficientSequence:
    """Resample by time to ``rate_hz``, linearly interpolating between frames.

    New frames lie at ``time[0] + k / rate_hz`` for every k that does not pass the last frame,
    so any input rate (even uneven timestamps) comes out evenly spaced.

    Args:
        sequence: the input, any frame rate.
        rate_hz: output rate [Hz], in :data:`RATE_RANGE_HZ`.
    """
    rate = _check_rate(rate_hz, "resampling rate")
    start = float(sequence.time[0])
    # a tolerance of a microsecond keeps a last frame that lands on the grid up to rounding
    count = math.floor(sequence.duration_s * rate + 1e-6) + 1
    time = start + np.arange(count) / rate
    source = sequence.time
    values = _interpolate(time, source, sequence.values)
    head = None if sequence.head_pose is None else _interpolate(time, source, sequence.head_pose)
    return CoefficientSequence(time, values, rate, head)


def _interpolate(
    time: NDArray[np.float64], source: NDArray[np.float64], values: NDArray[np.float64]
) -> NDArray[np.float64]:
    """(N, C) linear interpolation of (T, C) ``values`` sampled at ``source`` onto ``time``."""
    if len(source) == 1:
        return np.repeat(values[:1], len(time), axis=0)
    upper = np.clip(np.searchsorted(source, time, side="right"), 1, len(source) - 1)
    lower = upper - 1
    span = source[upper] - source[lower]
    weight = np.clip((time - source[lower]) / span, 0.0, 1.0)[:, None]
    return values[lower] * (1.0 - weight) + values[upper] * weight


__all__ = [
    "HEAD_POSE_NAMES",
    "LIVELINK_HEADER",
    "OPENROBOEXP_NAMES",
    "READ_FORMATS",
    "WRITE_FORMATS",
    "CoefficientSequence",
    "livelink_row",
    "livelink_timecode",
    "nominal_rate",
    "read_coefficients",
    "resample",
    "write_coefficients",
]
