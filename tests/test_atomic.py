"""Tests for facekit.atomic: the one atomic-write helper and the output rule."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import numpy as np
import pytest

from facekit.atomic import atomic_path, atomic_write, check_output, default_file_mode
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
    assert not target.exists() and list((tmp_path / "new").iterdir()) == []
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


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
