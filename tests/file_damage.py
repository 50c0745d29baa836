"""Damaged copies of files, for the tests that prove bad bytes give a clear error."""

from __future__ import annotations

from pathlib import Path


def damaged(data: bytes, position: int, patch: bytes = b"", *, cut: bool = False,
            span: int | None = None) -> bytes:  # fmt: skip
    """``data`` cut at ``position``, or with ``patch`` written over it from there.

    ``position`` is taken modulo ``span`` (default: the length of ``data``), so any integer
    a property test draws lands inside the part under test.
    """
    position %= span if span is not None else len(data)
    if cut:
        return data[:position]
    out = bytearray(data)
    out[position : position + len(patch)] = patch
    return bytes(out)


def damage_file(path: Path, position: int, patch: bytes = b"", *, cut: bool = False,
                span: int | None = None) -> None:  # fmt: skip
    """Rewrite the file at ``path`` as :func:`damaged` makes its bytes."""
    path.write_bytes(damaged(path.read_bytes(), position, patch, cut=cut, span=span))
