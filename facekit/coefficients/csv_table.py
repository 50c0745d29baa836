"""A CSV file read in bounded memory: a header, then data rows parsed chunk by chunk.

The file is read twice as bytes: once to count the data rows (so the readers allocate their
arrays once, at their final size), once to parse :data:`CHUNK_ROWS` rows at a time with numpy's
C parser. Memory is the result arrays plus one chunk, whatever the file's length. Errors name
the file, the line and what is valid.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator, Sequence
from pathlib import Path
from typing import BinaryIO

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, map_names
from ..errors import CoefficientFileError
from .sequence import RATE_RANGE_HZ, CoefficientSequence, nominal_rate, timestamp_problem

_INDEX = {name: i for i, name in enumerate(BLENDSHAPE_NAMES)}

FloatArray = NDArray[np.float64]

#: Rows parsed at once.
CHUNK_ROWS = 16384

_BOM = b"\xef\xbb\xbf"


def _open(path: Path) -> BinaryIO:
    try:
        return open(path, "rb")
    except FileNotFoundError:
        raise CoefficientFileError(f"{path}: no such coefficient file") from None
    except IsADirectoryError:
        raise CoefficientFileError(f"{path}: is a directory, not a coefficient file") from None
    except OSError as error:
        raise CoefficientFileError(f"{path}: cannot be read ({error.strerror})") from None


class CsvTable:
    """A comma-separated file: its header fields and its data rows, read in chunks.

    Attributes:
        path: the file.
        header: the header's fields, stripped.
        num_rows: the number of data rows (non-blank lines after the header).
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self._header_line = 0
        header: str | None = None
        count = 0
        offset = 0
        with _open(path) as stream:
            try:
                for number, raw in enumerate(stream, start=1):
                    if header is None:
                        if number == 1 and raw.startswith(_BOM):
                            raw, offset = raw[len(_BOM) :], len(_BOM)
                        if raw.strip():
                            header = self._decode(raw, offset)
                            self._header_line = number
                        offset += len(raw)
                    elif raw.strip():
                        count += 1
            except OSError as error:
                raise CoefficientFileError(f"{path}: cannot be read ({error.strerror})") from None
        if header is None:
            raise CoefficientFileError(f"{path}: empty file; expected a header and frames")
        self.header = [field.strip() for field in header.split(",")]
        self.num_rows = count
        #: line number of every data row, filled while :meth:`chunks` reads them
        self.lines = np.zeros(count, dtype=np.int64)

    def _decode(self, raw: bytes, offset: int) -> str:
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError as error:
            raise CoefficientFileError(
                f"{self.path}: not a text CSV file (byte {offset + error.start} is not UTF-8)"
            ) from None

    def error(self, row: int, message: str) -> CoefficientFileError:
        """An error at data row ``row`` (1-based; 0 is the header)."""
        line = self._header_line if row == 0 else int(self.lines[row - 1])
        return CoefficientFileError(f"{self.path}, line {line}: {message}")

    def chunks(self, width: int, what: str) -> Iterator[tuple[int, list[str]]]:
        """The data rows in chunks of :data:`CHUNK_ROWS`: (index of the first row, rows' text).

        Row indices start at 0 for the first data row. Each row is checked to have ``width``
        comma-separated fields.

        Raises:
            CoefficientFileError: no data rows, a row of another width, a byte not UTF-8.
        """
        if self.num_rows == 0:
            raise CoefficientFileError(f"{self.path}: header only, no frames")
        rows: list[str] = []
        first = 0
        index = 0
        offset = 0
        with _open(self.path) as stream:
            for number, raw in enumerate(stream, start=1):
                size = len(raw)
                if number <= self._header_line or not raw.strip():
                    offset += size
                    continue
                text = self._decode(raw, offset).rstrip("\r\n")
                offset += size
                self.lines[index] = number
                index += 1
                fields = text.count(",") + 1
                if fields != width:
                    raise self.error(
                        index,
                        f"{fields} fields, expected {width} ({what}); truncated or corrupt row",
                    )
                rows.append(text)
                if len(rows) == CHUNK_ROWS:
                    yield first, rows
                    first, rows = index, []
        if index != self.num_rows:
            raise CoefficientFileError(f"{self.path}: changed while it was read")
        if rows:
            yield first, rows

    @staticmethod
    def first_fields(rows: list[str]) -> list[str]:
        """The first field of every row."""
        return [row.split(",", 1)[0].strip() for row in rows]

    def numbers(self, rows: list[str], first: int, columns: slice, what: str) -> FloatArray:
        """Parse ``columns`` of every row of a chunk as finite floats, naming the first bad cell.

        Args:
            rows: the chunk's rows (from :meth:`chunks`).
            first: the index of the chunk's first row.
            columns: which fields.
            what: what the fields hold, for the message.

        Returns:
            (len(rows), number of columns) floats.
        """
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
        for index, row in enumerate(rows, start=first + 1):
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

    def blendshape_columns(
        self, names: Sequence[str], first: int, pose_names: Collection[str], valid: str
    ) -> tuple[dict[int, int], dict[str, int]]:
        """Map the header's value columns (every format's one rule for column names).

        Args:
            names: the header cells after the format's leading columns.
            first: the position ``names[0]`` has in the format's value block.
            pose_names: the format's head/eye pose columns.
            valid: the valid column names, for the error message.

        Returns:
            (index in :data:`facekit.arkit.BLENDSHAPE_NAMES` -> position, pose name -> position);
            names ARKit does not drive (``tongueOut``) are accepted and ignored.

        Raises:
            CoefficientFileError: an unknown column; a blendshape twice (in any spelling); a
                pose column twice.
        """
        poses: dict[str, int] = {}
        shape_positions: list[int] = []
        for position, name in enumerate(names, start=first):
            if name in pose_names:
                if name in poses:
                    raise self.error(0, f"column {name!r} repeats")
                poses[name] = position
            else:
                shape_positions.append(position)
        shape_names = [names[p - first] for p in shape_positions]
        mapping = map_names(shape_names)
        if mapping.unknown:
            raise self.error(
                0, f"unknown column {shape_names[mapping.unknown[0]]!r}; valid: {valid}"
            )
        if mapping.repeated:
            earlier, later = mapping.repeated[0]
            raise self.error(0, f"column {shape_names[later]!r} repeats {shape_names[earlier]!r}")
        channels = {_INDEX[name]: shape_positions[i] for name, i in mapping.driven().items()}
        return channels, poses

    def sequence(
        self,
        time: FloatArray,
        values: FloatArray,
        head_pose: FloatArray | None = None,
        eye_pose: FloatArray | None = None,
    ) -> CoefficientSequence:
        """The file's sequence, its timestamps checked with the file's line numbers.

        The arrays are the reader's own; they are made read-only and kept, not copied.

        Raises:
            CoefficientFileError: times breaking the timestamp rule
                (:func:`~facekit.coefficients.sequence.timestamp_problem`) or a frame rate
                outside :data:`~facekit.coefficients.sequence.RATE_RANGE_HZ`.
        """
        problem = timestamp_problem(time)
        if problem is not None:
            frame, message = problem
            raise self.error(frame + 1, message)
        rate = nominal_rate(time)
        if not RATE_RANGE_HZ[0] <= rate <= RATE_RANGE_HZ[1]:
            step = float(np.median(np.diff(time)))
            raise CoefficientFileError(
                f"{self.path}: frames are {step:g} s apart ({rate:g} Hz); frame rates must be in "
                f"[{RATE_RANGE_HZ[0]:g}, {RATE_RANGE_HZ[1]:g}] Hz: is the time column in seconds?"
            )
        for array in (time, values, head_pose, eye_pose):
            if array is not None:
                array.setflags(write=False)
        return CoefficientSequence(time, values, rate, head_pose, eye_pose)


__all__ = ["CHUNK_ROWS", "CsvTable"]
