"""facekit.npz.read_npz: broken archives and arrays of the wrong kind are facekit errors."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest
from file_damage import damaged
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.errors import FacekitError, SpecError
from facekit.npz import ArrayRule, read_npz

RULES = {
    "points": ArrayRule("f", 2),
    "faces": ArrayRule("iu", 2),
    "names": ArrayRule("U", 1),
    "note": ArrayRule("U", 0, required=False),
}


def good(path: Path) -> Path:
    np.savez(path, points=np.zeros((4, 3)), faces=np.zeros((2, 3), np.int32),
             names=np.array(["a", "b"]), extra=np.ones(2))  # fmt: skip
    return path


def test_reads_the_arrays_of_the_rules(tmp_path: Path) -> None:
    arrays = read_npz(good(tmp_path / "a.npz"), RULES, SpecError)
    assert set(arrays) == {"points", "faces", "names"}  # the optional note is absent
    assert arrays["faces"].dtype == np.int32, "stored dtypes are kept"


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("points", np.zeros((4, 3), np.int64), r"'points' must be a floating-point array with 2 dimension\(s\), got int64"),
        ("points", np.array(["1.0"] * 3), "got <U3"),
        ("points", np.zeros((4, 3), complex), "got complex128"),
        ("points", np.array(1.0), r"got float64 with shape \(\)"),
        ("faces", np.zeros((2, 3)), "'faces' must be a integer or unsigned integer array"),
        ("faces", np.zeros((2, 3), bool), "got bool"),
        ("names", np.arange(2), "'names' must be a text array"),
        ("note", np.array(["x", "y"]), r"'note' must be a text array with 0 dimension\(s\)"),
    ],
)  # fmt: skip
def test_wrong_kinds_and_ranks_are_refused_by_name(
    tmp_path: Path, key: str, value: np.ndarray, message: str
) -> None:
    path = good(tmp_path / "a.npz")
    with np.load(path) as archive:
        arrays = {k: archive[k] for k in archive.files}
    arrays[key] = value
    np.savez(path, **arrays)
    with pytest.raises(SpecError, match=message):
        read_npz(path, RULES, SpecError, what="spec npz")


def test_broken_archives(tmp_path: Path) -> None:
    empty = tmp_path / "empty.npz"
    empty.write_bytes(b"")
    with pytest.raises(
        SpecError, match=r"empty.npz: not a readable npz archive \(the file is empty\)"
    ):
        read_npz(empty, RULES, SpecError)
    cut = good(tmp_path / "cut.npz")
    cut.write_bytes(cut.read_bytes()[:300])
    with pytest.raises(SpecError, match=r"cut\.npz: not a readable npz archive"):
        read_npz(cut, RULES, SpecError)
    text = tmp_path / "text.npz"
    text.write_text("neutral: [1, 2, 3]\n")
    with pytest.raises(SpecError, match=r"text\.npz: not a readable npz archive \(an npz is a zip"):
        read_npz(text, RULES, SpecError)
    with pytest.raises(SpecError, match=r"missing\.npz: cannot be read \(No such file"):
        read_npz(tmp_path / "missing.npz", RULES, SpecError)
    objects = tmp_path / "objects.npz"
    np.savez(objects, points=np.array([{"x": 1}, None], dtype=object), faces=np.zeros((1, 3), int),
             names=np.array(["a"]))  # fmt: skip
    with pytest.raises(SpecError, match="holds Python objects; facekit reads only") as info:
        read_npz(objects, RULES, SpecError)
    assert "allow_pickle" not in str(info.value), "numpy's unsafe advice is not passed on"
    partial = tmp_path / "partial.npz"
    np.savez(partial, points=np.zeros((4, 3)))
    with pytest.raises(SpecError, match=r"missing arrays \['faces', 'names'\]"):
        read_npz(partial, RULES, SpecError)


def test_a_corrupt_member_is_refused(tmp_path: Path) -> None:
    path = good(tmp_path / "a.npz")
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("points.npy")
    start = info.header_offset + 30 + len(info.filename) + 10 + 128  # inside the array data
    data[start] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(SpecError, match="not a readable npz archive"):
        read_npz(path, RULES, SpecError)


@settings(max_examples=150, deadline=None)
@given(st.binary(max_size=600))
def test_any_bytes_are_arrays_or_a_facekit_error(data: bytes) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "x.npz"
        path.write_bytes(data)
        try:
            read_npz(path, RULES, SpecError)
        except FacekitError as error:
            assert isinstance(error, SpecError)


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 10**6), st.integers(0, 255), st.booleans())
def test_any_damaged_archive_is_arrays_or_a_facekit_error(
    position: int, value: int, cut: bool
) -> None:
    import io

    buffer = io.BytesIO()
    np.savez(buffer, points=np.arange(12.0).reshape(4, 3), faces=np.zeros((2, 3), int),
             names=np.array(["a", "b"]))  # fmt: skip
    data = damaged(buffer.getvalue(), position, bytes([value]), cut=cut)
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "x.npz"
        path.write_bytes(data)
        try:
            arrays = read_npz(path, RULES, SpecError)
        except SpecError:
            return
        assert arrays["points"].dtype.kind == "f" and arrays["faces"].dtype.kind in "iu"
