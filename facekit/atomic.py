"""Atomic file output: the one way facekit writes a file.

Every writer in facekit goes through :func:`atomic_path` or :func:`atomic_write`: the data is
written to a temporary file in the destination's own folder, flushed to disk (``fsync``), given
the mode a plain ``open()`` would have given it (``0o666`` less the umask), and renamed over the
destination in one step. A reader therefore sees the old file or the new one, never half of
one, and a failed or interrupted write leaves no debris and the previous file intact.

:func:`check_output` is the one output rule that commands apply before long work starts: the
destination's folder exists (or can be made) and is writable, and the output is not one of the
inputs.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Literal, cast, overload

from facekit.errors import OutputError

__all__ = ["atomic_folder", "atomic_path", "atomic_write", "check_output", "default_file_mode"]


def _umask() -> int:
    """The process umask (read by setting it and putting it back)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def default_file_mode() -> int:
    """Return the mode a new file gets from ``open()``: ``0o666`` less the process umask."""
    return 0o666 & ~_umask()


def _prepare_folder(destination: Path) -> Path:
    folder = destination.parent if str(destination.parent) else Path(".")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise OutputError(
            f"cannot create the folder {folder} for {destination}: {error}"
        ) from error
    if destination.is_dir():
        raise OutputError(f"{destination} is a folder; give a file name to write")
    return folder


@contextlib.contextmanager
def atomic_path(destination: str | os.PathLike[str], suffix: str = "") -> Iterator[Path]:
    """Yield a temporary path beside ``destination``; on success it replaces ``destination``.

    For libraries that write by file name (``np.savez``, matplotlib, ffmpeg). The temporary
    name ends with ``suffix`` (default: the destination's own suffix, so format detection by
    extension works). On an exception the temporary file is removed and ``destination`` is
    untouched.

    Args:
        destination: the file to produce.
        suffix: the temporary file's suffix; empty means ``destination``'s suffix.

    Raises:
        OutputError: the folder cannot be created or written, or ``destination`` is a folder.
    """
    target = Path(destination)
    folder = _prepare_folder(target)
    try:
        handle, name = tempfile.mkstemp(
            prefix=f".{target.name}.part.", suffix=suffix or target.suffix, dir=folder
        )
    except OSError as error:
        raise OutputError(f"cannot write in {folder}: {error}") from error
    os.close(handle)
    temporary = Path(name)
    try:
        yield temporary
        with open(temporary, "rb+") as stream:
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, default_file_mode())
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(OSError):
            temporary.unlink()
        raise


@contextlib.contextmanager
def atomic_folder(destination: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield an empty temporary folder; on success its files go to ``destination``.

    For outputs that are a folder of files (a report). The block writes everything into the
    temporary folder (with :func:`atomic_write` / :func:`atomic_path` as anywhere). When it
    ends without an exception:

    * a ``destination`` that did not exist: the temporary folder was made beside it and is
      renamed to it, so it appears whole, in one step;
    * an existing ``destination`` (a folder, a symbolic link to one or a mount point): the
      temporary folder was made inside it (``.facekit.part.XXXX``: the same file system, and
      writable where ``destination`` is) and each file is renamed to its place, sub-folders
      made as needed, replacing a file of its name and keeping the files the block did not
      write. That is one rename per file, not one for the whole: a reader may see some files
      new and others old while the files move. Every move is checked before the first
      (:class:`OutputError` where an existing file stands where a folder goes, a folder
      where a file goes, or a sub-folder is on another file system or not writable), so a
      clash leaves ``destination`` as it was.

    On an exception (or a clash) the temporary folder and all in it are removed, and so are
    the parent folders of a new ``destination`` that were made for it: ``destination`` is as
    it was, and is not created.

    Raises:
        OutputError: ``destination`` is a file or a broken symbolic link, its folder cannot be
            created or written, a file's place holds a folder or a file holds a folder's
            place, or a file cannot be moved into place.
    """
    target = Path(destination)
    if target.exists() and not target.is_dir():
        raise OutputError(f"{target} exists and is not a folder")
    if target.is_symlink() and not target.exists():
        raise OutputError(
            f"{target} is a symbolic link to a missing folder ({os.readlink(target)})"
        )
    merge = target.exists()
    made: list[Path] = []  # the parent folders made for a new destination, outermost first
    try:
        if merge:
            staging = Path(tempfile.mkdtemp(prefix=".facekit.part.", dir=target))
        else:
            made = [p for p in reversed(target.absolute().parents) if not p.exists()]
            target.parent.mkdir(parents=True, exist_ok=True)
            staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.part.", dir=target.parent))
    except OSError as error:
        _remove_folders(made)
        raise OutputError(f"cannot write the folder {target}: {error.strerror or error}") from None
    try:
        yield staging
        moved = files = 0
        try:
            if not merge:
                os.chmod(staging, 0o777 & ~_umask())  # mkdtemp's folder is the owner's only
                os.replace(staging, target)
                return
            moves = _planned_moves(staging, target)
            files = sum(1 for source, _ in moves if not _is_folder(source))
            for source, place in moves:
                if _is_folder(source):
                    place.mkdir(exist_ok=True)
                else:
                    os.replace(source, place)
                    moved += 1
        except OSError as error:
            where = f" ({error.filename})" if error.filename else ""
            done = (
                f"; {moved} of {files} files had been moved in, the others were not written"
                if merge and moved
                else ""
            )
            raise OutputError(
                f"cannot write the folder {target}: {error.strerror or error}{where}{done}"
            ) from None
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        _remove_folders(made)  # emptied first: the staging folder is inside them
        raise
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _is_folder(path: Path) -> bool:
    """A folder, not a symbolic link to one."""
    return path.is_dir() and not path.is_symlink()


def _remove_folders(made: list[Path]) -> None:
    """Remove the folders ``made`` (outermost first) that are still empty, innermost first."""
    for folder in reversed(made):
        with contextlib.suppress(OSError):
            folder.rmdir()


def _planned_moves(staging: Path, target: Path) -> list[tuple[Path, Path]]:
    """Every (staged entry, its place under ``target``), parents before children, checked.

    Raises:
        OutputError: a place's folder is an existing file, leads to another file system or
            is not writable, or a file's place is an existing folder (or a folder's an
            existing file).
    """
    device = os.stat(staging).st_dev
    moves = []
    for source in sorted(staging.rglob("*"), key=lambda p: p.relative_to(staging).parts):
        relative = source.relative_to(staging)
        place = target / relative
        if place.parent.is_dir() and not os.access(place.parent, os.W_OK | os.X_OK):
            raise OutputError(
                f"cannot write the folder {target}: {place.parent} is not writable; "
                "nothing was changed"
            )
        for depth in range(1, len(relative.parts)):
            folder = target.joinpath(*relative.parts[:depth])
            if os.path.lexists(folder):
                if not folder.is_dir():
                    raise OutputError(
                        f"cannot write the folder {target}: {folder} is a file where the output "
                        f"has a folder ({relative.parts[depth - 1]}/); move it away or write "
                        "somewhere else; nothing was changed"
                    )
                if os.stat(folder).st_dev != device:
                    raise OutputError(
                        f"cannot write the folder {target}: {folder} is on another file system "
                        "(a symbolic link or a mount point), where files cannot be moved in "
                        "one step; nothing was changed"
                    )
        folder_here = _is_folder(source)
        if folder_here and os.path.lexists(place) and not place.is_dir():
            raise OutputError(
                f"cannot write the folder {target}: {place} is a file where the output has a "
                f"folder ({relative.as_posix()}/); move it away or write somewhere else; "
                "nothing was changed"
            )
        if not folder_here and place.is_dir() and not place.is_symlink():
            raise OutputError(
                f"cannot write the folder {target}: {place} is a folder where the output has "
                f"a file ({relative.as_posix()}); move it away or write somewhere else; "
                "nothing was changed"
            )
        moves.append((source, place))
    return moves


@overload
def atomic_write(
    destination: str | os.PathLike[str],
    mode: Literal["w"] = "w",
    *,
    encoding: str = "utf-8",
    newline: str | None = None,
) -> contextlib.AbstractContextManager[IO[str]]: ...


@overload
def atomic_write(
    destination: str | os.PathLike[str],
    mode: Literal["wb"],
    *,
    encoding: str = "utf-8",
    newline: str | None = None,
) -> contextlib.AbstractContextManager[IO[bytes]]: ...


def atomic_write(
    destination: str | os.PathLike[str],
    mode: Literal["w", "wb"] = "w",
    *,
    encoding: str = "utf-8",
    newline: str | None = None,
) -> contextlib.AbstractContextManager[IO[str]] | contextlib.AbstractContextManager[IO[bytes]]:
    """Open ``destination`` for writing atomically (``"w"`` text or ``"wb"`` binary).

    The stream writes a temporary file; when the ``with`` block ends without an exception the
    file is flushed, fsynced and renamed over ``destination``.

    Raises:
        OutputError: the folder cannot be created or written, or ``destination`` is a folder.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_write mode must be 'w' or 'wb', not {mode!r}")
    stream = _atomic_stream(Path(destination), mode, encoding, newline)
    return cast("contextlib.AbstractContextManager[IO[str]]", stream)


@contextlib.contextmanager
def _atomic_stream(
    destination: Path, mode: str, encoding: str, newline: str | None
) -> Iterator[IO[str] | IO[bytes]]:
    with atomic_path(destination) as temporary:
        if mode == "wb":
            with open(temporary, "wb") as binary:
                yield binary
        else:
            with open(temporary, "w", encoding=encoding, newline=newline) as text:
                yield text


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def check_output(
    destination: str | os.PathLike[str],
    inputs: Iterable[str | os.PathLike[str]] = (),
    *,
    what: str = "output",
) -> Path:
    """Refuse an output that cannot be written or that would overwrite an input.

    Run before long work starts. ``inputs`` may hold files or folders: an output inside an
    input folder (e.g. a spec's ``robot.npz``) is refused as well as an output that is an input
    file. Nothing is left behind (the folder is probed with an unnamed temporary file).

    Returns:
        ``destination`` as a :class:`~pathlib.Path`.

    Raises:
        OutputError: the output is an input or inside an input folder, is a folder, or its
            folder is not writable.
    """
    target = Path(destination)
    resolved = target.resolve()
    for item in inputs:
        source = Path(item)
        if source.is_dir():
            if resolved.parent == source.resolve() or source.resolve() in resolved.parents:
                raise OutputError(
                    f"{what} {target} is inside the input folder {source}; "
                    "write it somewhere else so the input is not overwritten"
                )
        elif resolved == source.resolve() or _same_file(target, source):
            raise OutputError(
                f"{what} {target} is also an input; give another output file so the input "
                "is not overwritten"
            )
    if target.is_dir():
        raise OutputError(f"{what} {target} is a folder; give a file name to write")
    folder = resolved.parent
    probe = folder
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir() or not os.access(probe, os.W_OK | os.X_OK):
        raise OutputError(f"cannot write the {what} {target}: {probe} is not a writable folder")
    try:  # access() answers yes for root and on some file systems that refuse every write
        with tempfile.TemporaryFile(dir=probe):
            pass
    except OSError as error:
        raise OutputError(
            f"cannot write the {what} {target}: {probe} is not a writable folder "
            f"({error.strerror or error})"
        ) from None
    if target.exists() and not os.access(target, os.W_OK) and not os.access(folder, os.W_OK):
        raise OutputError(f"cannot write the {what} {target}: permission denied")
    return target
