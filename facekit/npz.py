"""Reading facekit's own ``.npz`` files (a rig, a spec's arrays): plain arrays of known kinds.

numpy converts silently: ``np.asarray(strings, dtype=float)`` parses text, a complex array loses
its imaginary part with only a warning, integer vertex positions become floats at whatever
scale they were written in. :func:`read_npz` therefore checks every array against its
:class:`ArrayRule` (the dtype *kind*, the number of dimensions) before anyone converts it, and
turns every way an archive can be broken (empty, truncated, not a zip, a corrupt member, an
array of Python objects, which would need unpickling) into the caller's facekit error, with
the file and the array named.
"""

from __future__ import annotations

import os
import struct
import tokenize
import zipfile
import zlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from .errors import FacekitError

#: What each dtype kind is called in messages.
KIND_NAMES: dict[str, str] = {
    "f": "floating-point",
    "i": "integer",
    "u": "unsigned integer",
    "U": "text",
    "b": "boolean",
}


class ArrayRule(NamedTuple):
    """What one array of an archive must be.

    Attributes:
        kinds: accepted dtype kinds (``"f"`` floats, ``"iu"`` integers, ``"U"`` text, ...).
        ndim: the number of dimensions, or None for any.
        required: whether the archive must hold it.
    """

    kinds: str
    ndim: int | None = None
    required: bool = True

    def describe(self) -> str:
        kinds = " or ".join(dict.fromkeys(KIND_NAMES.get(k, k) for k in self.kinds))
        shape = "" if self.ndim is None else f" with {self.ndim} dimension(s)"
        return f"a {kinds} array{shape}"


def read_npz(
    path: str | os.PathLike[str],
    rules: Mapping[str, ArrayRule],
    error: type[FacekitError],
    *,
    what: str = "npz",
) -> dict[str, NDArray[Any]]:
    """The arrays of an ``.npz`` file, each checked against its rule (others are ignored).

    Args:
        path: the archive.
        rules: array name -> :class:`ArrayRule`.
        error: the facekit error type to raise (:class:`~facekit.errors.SpecError`, ...).
        what: what the file is, for messages (e.g. ``"rig npz"``).

    Returns:
        name -> array for every rule whose array is present, in the stored dtype.

    Raises:
        error: the file cannot be read as an npz archive, an array holds Python objects, a
            required array is missing, or an array has the wrong kind or dimensions.
    """
    source = Path(path)
    arrays: dict[str, NDArray[Any]] = {}
    try:
        with open(source, "rb") as stream:
            magic = stream.read(4)
    except OSError as problem:
        raise error(f"{what} {source}: cannot be read ({problem.strerror})") from None
    if not magic:
        raise error(f"{what} {source}: not a readable npz archive (the file is empty)")
    if magic not in (b"PK\x03\x04", b"PK\x05\x06"):
        raise error(
            f"{what} {source}: not a readable npz archive (an npz is a zip file; this one "
            f"starts with {magic!r})"
        )
    try:
        with np.load(source, allow_pickle=False) as archive:
            names = set(archive.files)
            missing = [k for k, rule in rules.items() if rule.required and k not in names]
            if missing:
                raise error(
                    f"{what} {source}: missing arrays {missing}; it holds "
                    f"{sorted(names) or 'none'} and needs {[k for k, r in rules.items() if r.required]}"
                )
            for key in rules:
                if key in names:
                    arrays[key] = archive[key]
    except FacekitError:
        raise
    except ValueError as problem:
        if "allow_pickle" in str(problem) or "pickle" in str(problem).lower():
            raise error(
                f"{what} {source}: an array holds Python objects; facekit reads only numeric "
                "and text arrays (it never unpickles a file)"
            ) from None
        raise error(f"{what} {source}: not a readable npz archive ({problem})") from None
    except (
        OSError, EOFError, zipfile.BadZipFile, zlib.error, KeyError, struct.error,
        UnicodeDecodeError, OverflowError, MemoryError,
        NotImplementedError,  # zipfile: a member's compression method is unknown
        RuntimeError,  # zipfile: a member is marked encrypted
        SyntaxError, tokenize.TokenError,  # numpy: a damaged .npy header it parses as Python
    ) as problem:  # fmt: skip
        raise error(f"{what} {source}: not a readable npz archive ({problem})") from None
    for key, value in arrays.items():
        rule = rules[key]
        if value.dtype.kind not in rule.kinds or (
            rule.ndim is not None and value.ndim != rule.ndim
        ):
            raise error(
                f"{what} {source}: array {key!r} must be {rule.describe()}, got {value.dtype} "
                f"with shape {value.shape}"
            )
    return arrays
