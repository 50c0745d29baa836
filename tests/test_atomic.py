"""Tests for facekit.atomic: the one atomic-write helper and the output rule."""

from __future__ import annotations

import errno
import os
import shutil
import stat
import tempfile
from pathlib import Path

import numpy as np
import pytest

from facekit.atomic import atomic_folder, atomic_path, atomic_write, check_output, default_file_mode
from facekit.errors import OutputError


def test_atomic_write_text_replaces_and_leaves_no_debris(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    target.write_text("old\n")
    with atomic_write(target) as stream:
        stream.write("new\n")
        assert target.read_text() == "old\n"  # not visible until the block ends
    assert target.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]


def test_atomic_write_failure_keeps_previous_file(tmp_path: Path) -> None:
    target = tmp_path / "out.bin"
    target.write_bytes(b"good")
    with pytest.raises(RuntimeError, match="boom"), atomic_write(target, "wb") as stream:
        stream.write(b"half")
        raise RuntimeError("boom")
    assert target.read_bytes() == b"good"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.bin"]


def test_atomic_path_keeps_suffix_for_format_detection(tmp_path: Path) -> None:
    target = tmp_path / "sub" / "arrays.npz"
    with atomic_path(target) as temporary:
        assert temporary.suffix == ".npz"
        assert temporary.parent == target.parent
        np.savez(temporary, a=np.arange(3))
    assert np.load(target)["a"].tolist() == [0, 1, 2]


def test_mode_follows_umask(tmp_path: Path) -> None:
    previous = os.umask(0o022)
    try:
        target = tmp_path / "m.txt"
        with atomic_write(target) as stream:
            stream.write("x")
        assert stat.S_IMODE(target.stat().st_mode) == 0o644 == default_file_mode()
    finally:
        os.umask(previous)


def test_destination_folder_is_refused(tmp_path: Path) -> None:
    with pytest.raises(OutputError, match="is a folder"), atomic_write(tmp_path) as stream:
        stream.write("x")


def test_invalid_mode_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="'w' or 'wb'"):
        atomic_write(tmp_path / "x", "a")  # type: ignore[call-overload]


def test_check_output_refuses_an_input_file(tmp_path: Path) -> None:
    source = tmp_path / "v.wav"
    source.write_bytes(b"RIFF")
    with pytest.raises(OutputError, match="also an input"):
        check_output(tmp_path / "." / "v.wav", [source])


def test_check_output_refuses_a_file_inside_an_input_folder(tmp_path: Path) -> None:
    spec = tmp_path / "spec"
    spec.mkdir()
    with pytest.raises(OutputError, match="inside the input folder"):
        check_output(spec / "robot.npz", [spec])


def test_check_output_refuses_unwritable_folder(tmp_path: Path) -> None:
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        if os.access(locked, os.W_OK):
            pytest.skip("running as a user who can write anywhere (root)")
        with pytest.raises(OutputError, match="not a writable folder"):
            check_output(locked / "out.csv")
    finally:
        locked.chmod(0o700)


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="no /proc file system")
def test_check_output_refuses_a_file_system_that_refuses_every_write(tmp_path: Path) -> None:
    # /proc refuses new files whoever asks, though access() says yes to root
    with pytest.raises(OutputError, match=r"cannot write the output /proc/x/out.csv: /proc is"):
        check_output("/proc/x/out.csv")
    before = sorted(tmp_path.iterdir())
    check_output(tmp_path / "out.csv")
    assert sorted(tmp_path.iterdir()) == before, "the probe leaves nothing behind"


def test_check_output_accepts_new_file_in_new_folder(tmp_path: Path) -> None:
    assert check_output(tmp_path / "a" / "b.csv", [tmp_path / "in.csv"]) == tmp_path / "a" / "b.csv"
    assert not (tmp_path / "a").exists()


def test_atomic_folder_appears_whole_or_not_at_all(tmp_path: Path) -> None:
    from facekit.atomic import atomic_folder

    target = tmp_path / "new" / "report"
    with pytest.raises(RuntimeError, match="midway"), atomic_folder(target) as staging:
        (staging / "a.txt").write_text("a")
        raise RuntimeError("midway")
    assert not target.exists() and not (tmp_path / "new").exists(), "the parent made is removed"
    with atomic_folder(target) as staging:
        assert staging.parent == target.parent and staging.name.startswith(".report.part.")
        (staging / "sub").mkdir()
        (staging / "sub" / "b.txt").write_text("b")
    assert (target / "sub" / "b.txt").read_text() == "b"
    assert stat.S_IMODE(target.stat().st_mode) == 0o777 & ~_umask()
    # into an existing folder: its files are replaced, the others kept, nothing on failure
    (target / "mine.txt").write_text("mine")
    with pytest.raises(KeyboardInterrupt), atomic_folder(target) as staging:
        (staging / "mine.txt").write_text("half")
        raise KeyboardInterrupt
    assert (target / "mine.txt").read_text() == "mine"
    with atomic_folder(target) as staging:
        (staging / "sub").mkdir()
        (staging / "sub" / "b.txt").write_text("b2")
        (staging / "c.txt").write_text("c")
    assert sorted(p.relative_to(target).as_posix() for p in target.rglob("*") if p.is_file()) == [
        "c.txt", "mine.txt", "sub/b.txt"
    ]  # fmt: skip
    assert (target / "sub" / "b.txt").read_text() == "b2"
    assert sorted(p.name for p in target.parent.iterdir()) == ["report"]
    (tmp_path / "file").write_text("x")
    with (
        pytest.raises(OutputError, match="exists and is not a folder"),
        atomic_folder(tmp_path / "file"),
    ):
        pass


def _tree(folder: Path) -> dict[str, str | None]:
    """Every entry under ``folder``: a file's text, None for a folder."""
    return {
        p.relative_to(folder).as_posix(): None if p.is_dir() else p.read_text()
        for p in sorted(folder.rglob("*"))
    }


#: What :func:`_report` leaves in a folder that held only ``mine.txt``.
MERGED = {
    "a.txt": "new a", "mine.txt": "mine", "robot": None,
    "robot/robot.yaml": "new spec", "speech.csv": "new csv",
}  # fmt: skip


def _report(staging: Path) -> None:
    (staging / "a.txt").write_text("new a")
    (staging / "robot").mkdir()
    (staging / "robot" / "robot.yaml").write_text("new spec")
    (staging / "speech.csv").write_text("new csv")


def test_atomic_folder_merges_into_a_folder_on_another_file_system(tmp_path: Path) -> None:
    """An existing --out that is a symbolic link to (or a mount point of) another file system:
    the folder was staged beside it, every rename failed with EXDEV after the whole demo ran,
    and the staged files were deleted. It is now staged inside the destination."""
    shm = Path("/dev/shm")
    if not shm.is_dir() or os.stat(shm).st_dev == os.stat(tmp_path).st_dev:
        pytest.skip("no /dev/shm on another file system")
    elsewhere = Path(tempfile.mkdtemp(dir=shm))
    try:
        (elsewhere / "mine.txt").write_text("mine")
        out = tmp_path / "out"
        out.symlink_to(elsewhere, target_is_directory=True)
        with atomic_folder(out) as staging:
            _report(staging)
        assert _tree(elsewhere) == MERGED
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    finally:
        shutil.rmtree(elsewhere)


def test_atomic_folder_never_renames_across_file_systems(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The same as above with a rename that refuses to leave ``out`` (EXDEV), and an
    existing ``out`` whose parent refuses writes (tests may run as root: simulated)."""
    out = tmp_path / "mount"
    out.mkdir()
    (out / "mine.txt").write_text("mine")
    replace, mkdtemp = os.replace, tempfile.mkdtemp

    def same_device_only(source: object, place: object) -> None:
        inside = Path(str(source)).resolve().is_relative_to(out.resolve())
        if not inside and not Path(str(place)).resolve().parent == Path(str(source)).parent:
            raise OSError(errno.EXDEV, "Invalid cross-device link", str(source))
        replace(source, place)  # type: ignore[arg-type]

    def parent_refuses(*args: object, dir: object = None, **kwargs: object) -> str:
        if dir is not None and Path(str(dir)) == tmp_path:
            raise PermissionError(errno.EACCES, "Permission denied", str(dir))
        return mkdtemp(*args, dir=dir, **kwargs)  # type: ignore[call-overload]

    monkeypatch.setattr(os, "replace", same_device_only)
    monkeypatch.setattr(tempfile, "mkdtemp", parent_refuses)
    with atomic_folder(out) as staging:
        _report(staging)
    assert _tree(out) == MERGED


@pytest.mark.parametrize(
    ("clash", "message"),
    [
        ("robot", r"out/robot is a file where the output has a folder \(robot/\)"),
        ("speech.csv/", r"out/speech\.csv is a folder where the output has a file \(speech\.csv\)"),
    ],
)
def test_a_clash_in_an_existing_folder_changes_nothing(
    tmp_path: Path, clash: str, message: str
) -> None:
    """The first clash used to stop the moves midway: the files before it moved in, the rest
    deleted. Every move is now checked first: nothing in ``out`` changes, nothing staged stays."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "a.txt").write_text("old a")
    if clash.endswith("/"):
        (out / clash).mkdir()
        (out / clash / "kept.txt").write_text("kept")
    else:
        (out / clash).write_text("a file")
    before = _tree(out)
    changed = r"; move it away .*nothing was changed"
    with pytest.raises(OutputError, match=message + changed), atomic_folder(out) as staging:
        _report(staging)
    assert _tree(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_failed_move_says_what_was_moved(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "out"
    out.mkdir()
    replace, calls = os.replace, []

    def fails_second(source: object, place: object) -> None:
        calls.append(place)
        if len(calls) == 2:
            raise OSError(errno.EIO, "Input/output error", str(place))
        replace(source, place)  # type: ignore[arg-type]

    monkeypatch.setattr(os, "replace", fails_second)
    moved = r"Input/output error \(.*\); 1 of 3 files had been moved in, the others were not"
    with pytest.raises(OutputError, match=moved), atomic_folder(out) as staging:
        _report(staging)
    assert [p.name for p in out.iterdir() if p.name.startswith(".")] == []


def test_atomic_folder_refuses_a_broken_link_and_removes_the_parents_it_made(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "dangling").symlink_to(tmp_path / "gone")
    with (
        pytest.raises(OutputError, match="is a symbolic link to a missing folder"),
        atomic_folder(tmp_path / "dangling"),
    ):
        pass
    target = tmp_path / "a" / "b" / "report"

    def refuses(*args: object, **kwargs: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "replace", refuses)
    full = r"cannot write the folder .*: No space left on device"
    with pytest.raises(OutputError, match=full), atomic_folder(target) as staging:
        (staging / "x.txt").write_text("x")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dangling"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
