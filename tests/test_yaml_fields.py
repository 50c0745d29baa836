"""The one YAML reader: safe loading, typed fields whose errors name the file and the field."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from facekit.errors import LayoutError, SpecError
from facekit.yaml_fields import YamlFields, read_yaml


def test_read_yaml_parses_and_refuses_what_it_cannot_read(tmp_path: Path) -> None:
    good = tmp_path / "good.yaml"
    good.write_text("a: [1, 2.5]\nb: text\n", encoding="utf-8")
    assert read_yaml(good, SpecError) == {"a": [1, 2.5], "b": "text"}
    empty = tmp_path / "empty.yaml"
    empty.write_text("", encoding="utf-8")
    assert read_yaml(empty, SpecError) is None
    with pytest.raises(LayoutError, match=r"cannot read layout .*missing\.yaml"):
        read_yaml(tmp_path / "missing.yaml", LayoutError, "layout")
    broken = tmp_path / "broken.yaml"
    broken.write_text("a: [unclosed\n", encoding="utf-8")
    with pytest.raises(SpecError, match=r"broken\.yaml: not valid YAML"):
        read_yaml(broken, SpecError)
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00bad")
    with pytest.raises(SpecError, match=r"binary\.yaml: not UTF-8 text"):
        read_yaml(binary, SpecError)
    unsafe = tmp_path / "unsafe.yaml"
    unsafe.write_text("!!python/object/apply:os.system ['true']\n", encoding="utf-8")
    with pytest.raises(SpecError, match="not valid YAML"):
        read_yaml(unsafe, SpecError)


def test_errors_name_the_file_and_the_field() -> None:
    fields = YamlFields("robot.yaml", SpecError)
    with pytest.raises(SpecError, match=r"^robot\.yaml: field a\.b: must be a mapping, got list$"):
        fields.mapping([], "a.b")
    with pytest.raises(SpecError, match=r"unknown keys \['z'\]; valid keys: x, y"):
        fields.mapping({"x": 1, "z": 2}, "p", ("x",), ("y",))
    with pytest.raises(SpecError, match=r"field p: missing keys \['x'\]"):
        fields.mapping({"y": 1}, "p", ("x",), ("y",))
    assert fields.mapping({"x": 1}, "p", ("x",), ("y",)) == {"x": 1}
    with pytest.raises(SpecError, match=r"field v\[1\]: must be a finite number, got True"):
        fields.vector([1, True, 3], "v", 3)
    with pytest.raises(SpecError, match=r"field v: must be a list of 3 numbers"):
        fields.vector([1, 2], "v", 3)
    with pytest.raises(SpecError, match=r"field k: must be an integer, got 2\.0"):
        fields.integer(2.0, "k")
    with pytest.raises(SpecError, match=r"field s: must be a string, got 3"):
        fields.string(3, "s")
    with pytest.raises(SpecError, match=r"field g: unknown group 'lips'; valid: brow, mouth"):
        fields.choice("lips", "g", ("brow", "mouth"), "group")
    with pytest.raises(SpecError, match=r"field l: must be a non-empty list"):
        fields.sequence([], "l", non_empty=True)
    assert fields.sequence([], "l") == []


def test_build_names_the_field_once() -> None:
    fields = YamlFields("f.yaml", LayoutError)

    def inner() -> object:
        fields.number("x", "outer.inner")  # a field inside the factory is wrong
        return None

    with pytest.raises(LayoutError) as info:
        fields.build("outer", inner)
    assert str(info.value) == "f.yaml: field outer.inner: must be a finite number, got 'x'"

    def refuses() -> object:
        raise SpecError("bounds must contain 0")  # a dataclass' own validation

    with pytest.raises(LayoutError, match=r"^f\.yaml: field outer: bounds must contain 0$"):
        fields.build("outer", refuses)

    def bug() -> object:
        raise TypeError("a bug")

    with pytest.raises(TypeError, match="a bug"):  # not a user error
        fields.build("outer", bug)


@given(
    st.one_of(
        st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True), st.text(max_size=5),
        st.lists(st.integers(), max_size=3),
    )
)  # fmt: skip
def test_number_accepts_exactly_the_finite_numbers(value: object) -> None:
    fields = YamlFields("f.yaml", SpecError)
    finite = isinstance(value, int | float) and not isinstance(value, bool) and _finite(value)
    if finite:
        assert fields.number(value, "n") == float(value)  # type: ignore[arg-type]
    else:
        with pytest.raises(SpecError, match=r"^f\.yaml: field n: must be a finite number"):
            fields.number(value, "n")


@given(
    st.lists(st.one_of(st.floats(), st.integers(), st.booleans(), st.text(max_size=2)), max_size=5)
)
def test_vector_is_a_list_of_finite_numbers_or_a_field_error(values: list[object]) -> None:
    fields = YamlFields("f.yaml", SpecError)
    ok = len(values) == 3 and all(
        isinstance(v, int | float) and not isinstance(v, bool) and _finite(v) for v in values
    )
    if ok:
        np.testing.assert_array_equal(fields.vector(values, "v", 3), np.array(values, float))
    else:
        with pytest.raises(SpecError, match=r"^f\.yaml: field v"):
            fields.vector(values, "v", 3)


def _finite(value: float) -> bool:
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def test_an_integer_beyond_the_float_range_is_refused() -> None:
    with pytest.raises(SpecError, match="must be a finite number"):
        YamlFields("f.yaml", SpecError).number(10**400, "n")
