"""Reading and writing coefficient files in every format facekit knows.

* ``facekit``: :mod:`.facekit_csv` (``time`` then ARKit names, head pose and eye rotation
  columns; round-trips bit for bit);
* ``livelink``: :mod:`.livelink_csv` (the Live Link Face app's CSV export);
* ``openroboexp``: :mod:`.openroboexp_csv` (OpenRoboExp's output).

:func:`read_coefficients` detects the format from the header and reads in bounded memory
(:mod:`.csv_table`). Every malformed file raises :class:`facekit.errors.CoefficientFileError`
naming the file, the line and what is valid. :func:`write_coefficients` writes through
:func:`facekit.atomic.atomic_write`, line by line.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..atomic import atomic_write
from ..errors import OutputError, require_choice
from .csv_table import CsvTable
from .facekit_csv import facekit_lines, read_facekit
from .livelink_csv import livelink_lines, read_livelink
from .openroboexp_csv import openroboexp_lines, read_openroboexp
from .sequence import CoefficientSequence, check_rate

#: File formats :func:`read_coefficients` understands (``"auto"`` detects one of them).
READ_FORMATS: tuple[str, ...] = ("auto", "facekit", "livelink", "openroboexp")

#: File formats :func:`write_coefficients` writes.
WRITE_FORMATS: tuple[str, ...] = ("facekit", "livelink", "openroboexp")

_DELIMITERS = {";": "semicolons", "\t": "tabs", "|": "vertical bars"}


def _detect(table: CsvTable) -> str:
    first = table.header[0]
    if first == "time":
        return "facekit"
    if first == "Timecode":
        return "livelink"
    if first == "bs":
        return "openroboexp"
    hint = ""
    if len(table.header) == 1:
        for delimiter, name in _DELIMITERS.items():
            if delimiter in first:
                hint = f" (the header is separated by {name}; coefficient files use commas)"
                break
    raise table.error(
        0,
        f"unrecognised header starting {first[:40]!r}{hint}; expected 'time,...' (facekit), "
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
            infers it from the highest frame number.

    Returns:
        The sequence, times as in the file (Live Link: from the take's first frame, at 0).

    Raises:
        CoefficientFileError: the file is missing, empty, truncated or malformed, or its times
            break the timestamp rule (negative, not increasing, an outlier gap).
    """
    require_choice("coefficient file format", format, READ_FORMATS)
    table = CsvTable(Path(path))
    kind = _detect(table) if format == "auto" else format
    if kind == "facekit":
        return read_facekit(table)
    if kind == "livelink":
        return read_livelink(table, timecode_fps)
    return read_openroboexp(table)


def write_coefficients(
    path: str | os.PathLike[str],
    sequence: CoefficientSequence,
    *,
    format: str = "facekit",
    timecode_fps: float = 60.0,
) -> Path:
    """Write a sequence atomically (through :func:`facekit.atomic.atomic_write`).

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
    fps = check_rate(timecode_fps, "timecode_fps")
    if format == "facekit":
        lines = facekit_lines(sequence)
    elif format == "livelink":
        lines = livelink_lines(sequence, fps)
    else:
        lines = openroboexp_lines(sequence)
    destination = Path(path)
    try:
        with atomic_write(destination, "w", newline="") as stream:
            # line by line, so an hour of frames never sits in memory as one string
            for line in lines:
                stream.write(line)
                stream.write("\n")
    except OSError as error:
        raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
    return destination


__all__ = ["READ_FORMATS", "WRITE_FORMATS", "read_coefficients", "write_coefficients"]
