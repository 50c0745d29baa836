"""Loading a robot spec folder (facekit.spec.io): damaged or hand-edited files are SpecErrors.

The reproductions of issue 15 items 6 and 11, and hypothesis properties: any change to the
bytes of robot.yaml or robot.npz, or any array of any kind and shape in robot.npz, gives a
spec or a SpecError, never another exception.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import build_tiny_spec
from file_damage import damage_file
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from facekit.errors import FacekitError, SpecError
from facekit.spec import load_spec, save_spec
from facekit.spec.io import NPZ_RULES

_SAVED: dict[str, Path] = {}


def saved_spec() -> Path:
    """A tiny spec saved once per run (a read-only original; tests copy it)."""
    if "tiny" not in _SAVED:
        _SAVED["tiny"] = save_spec(build_tiny_spec(), Path(tempfile.mkdtemp()) / "tiny")
    return _SAVED["tiny"]


@contextmanager
def spec_copy() -> Iterator[Path]:
    with tempfile.TemporaryDirectory() as folder:
        copy = Path(folder) / "robot"
        shutil.copytree(saved_spec(), copy)
        yield copy


def replace_array(folder: Path, key: str, value: np.ndarray) -> None:
    with np.load(folder / "robot.npz") as archive:
        arrays = {k: archive[k] for k in archive.files}
    arrays[key] = value
    np.savez(folder / "robot.npz", **arrays)


def loads_or_spec_error(folder: Path) -> None:
    try:
        load_spec(folder)
    except FacekitError as error:
        assert isinstance(error, SpecError), f"{type(error).__name__}: {error}"


# --- the reproductions -----------------------------------------------------------------------


def test_a_latin1_byte_in_robot_yaml() -> None:  # issue 15 item 11
    with spec_copy() as folder:
        text = (folder / "robot.yaml").read_bytes()
        (folder / "robot.yaml").write_bytes(text.replace(b"name: tiny", b"name: t\xe9ny"))
        with pytest.raises(SpecError, match=r"robot\.yaml: not UTF-8 text"):
            load_spec(folder)


@pytest.mark.parametrize(
    ("damage", "message"),
    [
        (lambda data: b"", r"robot\.npz: not a readable npz archive \(the file is empty\)"),
        (lambda data: data[:500], r"robot\.npz: not a readable npz archive"),
        (lambda data: data[: len(data) // 2], r"robot\.npz: not a readable npz archive"),
        (lambda data: b"neutral: [0, 0, 0]\n", r"an npz is a zip file; this one starts with"),
    ],
    ids=["empty", "truncated-500", "truncated-half", "text"],
)  # fmt: skip
def test_an_empty_or_truncated_robot_npz(damage, message: str) -> None:  # type: ignore[no-untyped-def]  # item 11
    with spec_copy() as folder:
        npz = folder / "robot.npz"
        npz.write_bytes(damage(npz.read_bytes()))
        with pytest.raises(SpecError, match=message):
            load_spec(folder)


@pytest.mark.parametrize(
    ("key", "convert", "message"),
    [
        ("neutral", lambda a: np.array(0.5), r"'neutral' must be a floating-point array with 2 dimension\(s\), got float64 with shape \(\)"),  # item 11
        ("neutral", lambda a: np.rint(a * 1000).astype(np.int64), "'neutral' must be a floating-point array .* got int64"),  # item 6
        ("neutral", lambda a: a.astype(str), "'neutral' must be a floating-point array .* got <U"),
        ("neutral", lambda a: a.astype(complex), "got complex128"),
        ("faces", lambda a: a.astype(np.float64), "'faces' must be a integer or unsigned integer array"),
        ("weights", lambda a: a > 0, "'weights' must be a floating-point array .* got bool"),
        ("blendshape_names", lambda a: np.arange(len(a)), "'blendshape_names' must be a text array"),
        ("vertex_regions", lambda a: np.zeros(len(a)), "'vertex_regions' must be a text array"),
        ("blendshape_commands", lambda a: a.astype(object), "an array holds Python objects"),
    ],
)  # fmt: skip
def test_robot_npz_arrays_of_the_wrong_kind_are_refused_not_converted(  # type: ignore[no-untyped-def]
    key: str, convert, message: str
) -> None:
    with spec_copy() as folder:
        with np.load(folder / "robot.npz") as archive:
            original = archive[key]
        replace_array(folder, key, convert(original))
        with pytest.raises(SpecError, match=message) as info:
            load_spec(folder)
        assert "allow_pickle" not in str(info.value), "numpy's advice is not passed on"


def test_a_float32_spec_still_loads() -> None:
    with spec_copy() as folder:
        with np.load(folder / "robot.npz") as archive:
            neutral = archive["neutral"]
        replace_array(folder, "neutral", neutral.astype(np.float32))
        assert load_spec(folder).neutral.dtype == np.float64


# --- properties ------------------------------------------------------------------------------


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_any_damage_to_robot_yaml_bytes_gives_a_spec_or_a_spec_error(data: st.DataObject) -> None:
    with spec_copy() as folder:
        path = folder / "robot.yaml"
        text = bytearray(path.read_bytes())
        how = data.draw(st.sampled_from(["cut", "bytes", "insert"]))
        position = data.draw(st.integers(0, len(text) - 1))
        if how == "cut":
            text = text[:position]
        elif how == "bytes":
            for offset, value in enumerate(data.draw(st.binary(min_size=1, max_size=8))):
                if position + offset < len(text):
                    text[position + offset] = value
        else:
            text[position:position] = data.draw(st.binary(min_size=1, max_size=16))
        path.write_bytes(bytes(text))
        loads_or_spec_error(folder)


yaml_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=3)
    ),
    max_leaves=8,
)


def _paths(node: object, prefix: tuple = ()) -> list[tuple]:  # type: ignore[type-arg]
    found = [prefix] if prefix else []
    if isinstance(node, dict):
        for key, value in node.items():
            found += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            found += _paths(value, (*prefix, index))
    return found


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data(), yaml_values)
def test_any_field_of_robot_yaml_replaced_gives_a_spec_or_a_spec_error(
    data: st.DataObject, value: object
) -> None:
    with spec_copy() as folder:
        path = folder / "robot.yaml"
        document = yaml.safe_load(path.read_text(encoding="utf-8"))
        where = data.draw(st.sampled_from(_paths(document)))
        parent = document
        for step in where[:-1]:
            parent = parent[step]
        if data.draw(st.booleans()) and isinstance(parent, dict):
            del parent[where[-1]]  # a field left out
        else:
            parent[where[-1]] = value
        path.write_text(yaml.safe_dump(document), encoding="utf-8")
        loads_or_spec_error(folder)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from(sorted(NPZ_RULES)),
    hnp.arrays(
        st.sampled_from([np.float64, np.float32, np.int64, np.int8, np.uint16, np.bool_,
                         np.complex128, np.dtype("<U4")]),
        hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=5),
    ),
)  # fmt: skip
def test_any_array_in_robot_npz_gives_a_spec_or_a_spec_error(key: str, value: np.ndarray) -> None:
    with spec_copy() as folder:
        replace_array(folder, key, value)
        loads_or_spec_error(folder)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**7), st.binary(min_size=1, max_size=8), st.booleans())
# found by this test: bytes in an .npy header that numpy's header parser tokenizes as an
# unclosed statement (tokenize.TokenError escaped numpy)
@example(position=1361, patch=b"\x80\x00\x13", cut=False)
def test_any_damage_to_robot_npz_bytes_gives_a_spec_or_a_spec_error(
    position: int, patch: bytes, cut: bool
) -> None:
    with spec_copy() as folder:
        damage_file(folder / "robot.npz", position, patch, cut=cut)
        loads_or_spec_error(folder)
