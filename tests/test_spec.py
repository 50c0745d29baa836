"""Robot spec: exact round trips, safe loading, errors that name the field."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from facekit.errors import OutputError, SpecError
from facekit.spec import ServoChannel, load_spec, save_spec
from facekit.spec.actuators import Coupling


def _assert_specs_equal(a, b) -> None:  # type: ignore[no-untyped-def]
    assert a.name == b.name and a.blendshape_names == b.blendshape_names
    for field in (
        "neutral",
        "faces",
        "blendshapes",
        "target_blendshapes",
        "blendshape_commands",
        "weights",
        "vertex_regions",
        "head_pivot",
    ):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    for p, q in zip(a.control_points, b.control_points, strict=True):
        assert p.name == q.name and p.group == q.group and p.kind == q.kind and p.vertex == q.vertex
        np.testing.assert_array_equal(p.pivot, q.pivot)
        np.testing.assert_array_equal(p.frame, q.frame)
        np.testing.assert_array_equal(p.translation_bounds_mm, q.translation_bounds_mm)
        np.testing.assert_array_equal(p.rotation_bounds_deg, q.rotation_bounds_deg)
    for p, q in zip(a.actuators, b.actuators, strict=True):
        assert (p.name, p.module, p.control_point, p.lower, p.upper, p.transmission) == (
            q.name,
            q.module,
            q.control_point,
            q.lower,
            q.upper,
            q.transmission,
        )
        np.testing.assert_array_equal(p.pose_per_unit, q.pose_per_unit)
        assert p.channel == q.channel and p.calibration == q.calibration
        assert [(c.control_point, c.lever_mm) for c in p.couplings] == [
            (c.control_point, c.lever_mm) for c in q.couplings
        ]
        for c, d in zip(p.couplings, q.couplings, strict=True):
            np.testing.assert_array_equal(c.pose_per_unit, d.pose_per_unit)
    assert a.servo_model == b.servo_model and a.control_rate_hz == b.control_rate_hz


def test_round_trip_is_exact(tiny_spec, tmp_path: Path) -> None:
    save_spec(tiny_spec, tmp_path / "robot")
    loaded = load_spec(tmp_path / "robot")
    _assert_specs_equal(tiny_spec, loaded)
    save_spec(loaded, tmp_path / "again")
    assert (tmp_path / "robot" / "robot.yaml").read_text() == (
        tmp_path / "again" / "robot.yaml"
    ).read_text()
    assert sorted(p.name for p in (tmp_path).iterdir()) == ["again", "robot"]  # no staging left


def test_actuation_matrix_reproduces_commands(tiny_spec) -> None:
    poses = tiny_spec.poses_from_commands(tiny_spec.blendshape_commands)
    assert poses.shape == (3, 2, 6)
    np.testing.assert_allclose(poses[0, 1, 0], 0.8 * np.radians(20.0))


def _with_jaw_carrying_the_handle(spec):  # type: ignore[no-untyped-def]
    jaw = spec.actuators[2]
    carried = Coupling("mouth_corner_left", np.array([0.3, 0.0, 0.0, 0.0, -0.004, 0.001]), 6.5)
    actuators = (
        *spec.actuators[:2],
        dataclasses.replace(jaw, couplings=(carried,)),
        spec.actuators[3],
    )
    return dataclasses.replace(spec, actuators=actuators)


def test_couplings_round_trip_and_enter_the_actuation_matrix(tiny_spec, tmp_path: Path) -> None:
    spec = _with_jaw_carrying_the_handle(tiny_spec)
    loaded = load_spec(save_spec(spec, tmp_path / "coupled"))
    _assert_specs_equal(spec, loaded)
    assert loaded.actuators[2].couplings[0].control_point == "mouth_corner_left"
    matrix = loaded.actuation_matrix
    np.testing.assert_array_equal(matrix[0:6, 2], [0.3, 0.0, 0.0, 0.0, -0.004, 0.001])
    np.testing.assert_array_equal(matrix[6:12, 2], tiny_spec.actuators[2].pose_per_unit)
    poses = loaded.poses_from_commands(np.array([0.0, 0.0, 0.5, 0.0]))
    np.testing.assert_allclose(poses[0], [0.15, 0.0, 0.0, 0.0, -0.002, 0.0005])


def test_coupling_errors(tiny_spec, tmp_path: Path) -> None:
    jaw = tiny_spec.actuators[2]
    with pytest.raises(SpecError, match="appear once"):
        dataclasses.replace(jaw, couplings=(Coupling("jaw", np.ones(6), 5.0),))
    with pytest.raises(SpecError, match="not all 0"):
        Coupling("mouth_corner_left", np.zeros(6), 5.0)
    with pytest.raises(SpecError, match="neck actuators have no couplings"):
        dataclasses.replace(tiny_spec.actuators[3], couplings=(Coupling("jaw", np.ones(6), 5.0),))
    spec = _with_jaw_carrying_the_handle(tiny_spec)

    def rename(document) -> None:  # type: ignore[no-untyped-def]
        document["actuators"][2]["couplings"][0]["control_point"] = "nose_tip"

    with pytest.raises(SpecError, match="unknown control point 'nose_tip'"):
        load_spec(_edit(tmp_path, spec, rename))

    def break_lever(document) -> None:  # type: ignore[no-untyped-def]
        document["actuators"][2]["couplings"][0]["lever_mm"] = "long"

    with pytest.raises(SpecError, match=re.escape("actuators[2].couplings[0].lever_mm")) as error:
        load_spec(_edit(tmp_path / "lever", spec, break_lever))
    assert str(error.value).count("field ") == 1, "the wrong field is named once, not nested"


def _edit(tmp_path: Path, spec, change) -> Path:  # type: ignore[no-untyped-def]
    folder = save_spec(spec, tmp_path / "edited")
    path = folder / "robot.yaml"
    document = yaml.safe_load(path.read_text())
    change(document)
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    return folder


@pytest.mark.parametrize(
    ("change", "field"),
    [
        (
            lambda d: d["actuators"][1]["servo"].__setitem__("max_pulse_us", 9000.0),
            "actuators[1].servo",
        ),
        (lambda d: d["actuators"][0].__setitem__("command_limits", [0.5, 1.0]), "actuators[0]"),
        (
            lambda d: d["control_points"][0]["rotation_bounds_deg"].__setitem__("x", [5.0, 10.0]),
            "control_points[0]",
        ),
        (lambda d: d["control_points"][1].__setitem__("colour", "red"), "control_points[1]"),
        (lambda d: d["control_points"][0].__setitem__("group", "ear"), "control_points[0]"),
        (lambda d: d["actuators"][2].__setitem__("lever_mm", "long"), "actuators[2].lever_mm"),
        (lambda d: d["counts"].__setitem__("vertices", 7), "counts.vertices"),
        (lambda d: d.__setitem__("facekit_robot_spec", 99), "facekit_robot_spec"),
    ],
)
def test_hand_edited_wrong_value_names_the_field(
    tiny_spec, tmp_path: Path, change, field: str
) -> None:  # type: ignore[no-untyped-def]
    folder = _edit(tmp_path, tiny_spec, change)
    with pytest.raises(SpecError, match="field " + re.escape(field)):
        load_spec(folder)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("board", 9, r"field actuators\[1\]\.servo\.board: servo board 9 is not in 0\.\.3 "),
        ("board", -1, r"field actuators\[1\]\.servo\.board: servo board -1 is not in 0\.\.3"),
        ("channel", 16, r"field actuators\[1\]\.servo\.channel: servo channel 16 is not in 0\.\.15"),
        ("board", "two", r"field actuators\[1\]\.servo\.board: must be an integer"),
    ],
)  # fmt: skip
def test_a_servo_the_hardware_lacks_is_refused_on_load(
    tiny_spec, tmp_path: Path, key: str, value: object, message: str
) -> None:  # type: ignore[no-untyped-def]
    folder = _edit(
        tmp_path, tiny_spec, lambda d: d["actuators"][1]["servo"].__setitem__(key, value)
    )
    with pytest.raises(SpecError, match=message):
        load_spec(folder)
    with pytest.raises(SpecError, match=r"servo board 9 is not in 0\.\.3"):
        dataclasses.replace(tiny_spec.actuators[1], channel=ServoChannel(9, 0))


def test_unknown_group_lists_valid_choices(tiny_spec, tmp_path: Path) -> None:
    folder = _edit(
        tmp_path, tiny_spec, lambda d: d["control_points"][0].__setitem__("group", "ear")
    )
    with pytest.raises(SpecError, match="valid choices: brow, eyelid, eyeball"):
        load_spec(folder)


def test_arrays_that_do_not_match_the_yaml(tiny_spec, tmp_path: Path) -> None:
    folder = save_spec(tiny_spec, tmp_path / "s")
    with np.load(folder / "robot.npz") as archive:
        arrays = dict(archive)
    arrays["weights"] = arrays["weights"][:, :1]
    np.savez(folder / "robot.npz", **arrays)
    with pytest.raises(SpecError, match=r"does not match robot\.yaml.*weights"):
        load_spec(folder)


def test_unsafe_yaml_is_refused(tiny_spec, tmp_path: Path) -> None:
    folder = save_spec(tiny_spec, tmp_path / "s")
    (folder / "robot.yaml").write_text("!!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(SpecError, match="not valid YAML"):
        load_spec(folder)


def test_missing_files(tmp_path: Path) -> None:
    with pytest.raises(SpecError, match=r"robot\.yaml not found"):
        load_spec(tmp_path)


def test_unwritable_output(tiny_spec, tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OutputError, match=r"cannot write a spec under .*file"):
        save_spec(tiny_spec, blocker / "robot")


def test_save_is_atomic_and_takes_the_umask_mode(tiny_spec, tmp_path: Path) -> None:
    import os

    from facekit.atomic import default_file_mode

    folder = save_spec(tiny_spec, tmp_path / "robot", extra_files={"note.txt": _write_note})
    assert sorted(p.name for p in folder.iterdir()) == ["note.txt", "robot.npz", "robot.yaml"]
    for item in folder.iterdir():
        assert os.stat(item).st_mode & 0o777 == default_file_mode()
    before = {p.name: p.read_bytes() for p in folder.iterdir()}

    def broken(path: Path) -> None:
        path.write_text("half")
        raise OSError("disk full")

    other = dataclasses.replace(tiny_spec, name="other")
    with pytest.raises(OutputError, match="disk full"):
        save_spec(other, folder, extra_files={"report.json": broken})
    # the previous spec is intact and no temporary file is left behind
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before


def _write_note(path: Path) -> None:
    path.write_text("hello\n")
