"""An ``.npz`` archive written member by member, large members row block by row block.

For outputs too large to hold in memory at once (a long simulation's skin vertices): each
member is an uncompressed ``.npy`` inside the zip, its header written first and its rows
appended in order. The archive is written through :func:`facekit.atomic.atomic_path`, so it
appears under its name only when complete; an exception inside ``with`` leaves no file and
the previous one intact. ``numpy.load`` reads the result like any ``np.savez`` archive.
"""

from __future__ import annotations

import contextlib
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .atomic import atomic_path
from .errors import OutputError


class NpzStreamWriter:
    """Use as ``with NpzStreamWriter(path) as archive: archive.write(...)``.

    Args:
        path: the ``.npz`` to produce.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self._stack = contextlib.ExitStack()
        self._zip: zipfile.ZipFile | None = None

    def __enter__(self) -> NpzStreamWriter:
        temporary = self._stack.enter_context(atomic_path(self.path))
        self._zip = zipfile.ZipFile(temporary, "w", zipfile.ZIP_STORED, allowZip64=True)
        return self

    def __exit__(self, kind: Any, value: Any, traceback: Any) -> None:
        try:
            if self._zip is not None:
                self._zip.close()
        except BaseException as error:  # the archive is broken: drop it like any failure
            if kind is None:
                kind, value, traceback = type(error), error, error.__traceback__
            self._stack.__exit__(kind, value, traceback)
            raise
        # atomic_path renames the finished file, or removes it when the block failed
        self._stack.__exit__(kind, value, traceback)

    def _archive(self) -> zipfile.ZipFile:
        if self._zip is None:
            raise OutputError(f"{self.path}: the archive is not open (use it in a with block)")
        return self._zip

    def write(self, name: str, array: NDArray[Any]) -> None:
        """Write a whole array as member ``name``."""
        with self._archive().open(f"{name}.npy", "w", force_zip64=True) as stream:
            np.lib.format.write_array(stream, np.asarray(array), allow_pickle=False)

    def stream(self, name: str, shape: tuple[int, ...], dtype: np.dtype[Any]) -> MemberStream:
        """Open member ``name`` of the given shape; write its rows in order with ``.write``."""
        return MemberStream(self._archive(), name, shape, dtype)


class MemberStream:
    """One member of an :class:`NpzStreamWriter`, written in row blocks.

    Raises:
        OutputError: rows that do not fit, or fewer rows than the shape says at the end.
    """

    def __init__(
        self, archive: zipfile.ZipFile, name: str, shape: tuple[int, ...], dtype: np.dtype[Any]
    ) -> None:
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self._rows = 0
        self._stream = archive.open(f"{name}.npy", "w", force_zip64=True)
        header = {
            "descr": np.lib.format.dtype_to_descr(self.dtype),
            "fortran_order": False,
            "shape": self.shape,
        }
        np.lib.format.write_array_header_1_0(self._stream, header)

    def __enter__(self) -> MemberStream:
        return self

    def __exit__(self, kind: object, value: object, traceback: object) -> None:
        self._stream.close()
        if kind is None and self._rows != self.shape[0]:
            raise OutputError(f"wrote {self._rows} of {self.shape[0]} rows of an npz member")

    def write(self, rows: NDArray[Any]) -> None:
        """Append rows (n, *shape[1:])."""
        block = np.ascontiguousarray(rows, dtype=self.dtype)
        if block.shape[1:] != self.shape[1:] or self._rows + len(block) > self.shape[0]:
            raise OutputError(f"rows of shape {block.shape} do not fit a member of {self.shape}")
        self._stream.write(block.tobytes())
        self._rows += len(block)


__all__ = ["MemberStream", "NpzStreamWriter"]
