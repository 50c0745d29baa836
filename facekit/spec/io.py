"""Saving, loading and validating robot specs (``DIR/robot.yaml`` + ``DIR/robot.npz``).

The YAML is for people: control points with frames and bounds (mm, deg), actuators, servo
channels and calibration, and a per-region summary. The npz holds the arrays. Every value the
YAML holds is stored in the unit the dataclasses use, so ``load_spec(save_spec(spec))`` returns
an equal spec, bit for bit. YAML is read with a safe loader; a wrong value is reported with the
path of the field that holds it, e.g. ``actuators[3].servo.max_pulse_us``.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import yaml

from ..arkit import REGIONS, VERTEX_REGIONS, region_of
from ..atomic import atomic_path
from ..errors import OutputError, SpecError
from ..npz import ArrayRule, read_npz
from ..tolerances import CONTROL_RATE_HZ
from ..yaml_fields import YamlFields, read_yaml
from .actuators import Actuator, Coupling
from .control_points import ControlPoint
from .model import SPEC_VERSION, RobotSpec
from .servo import ServoCalibration, ServoChannel, ServoModel, check_board, check_channel

YAML_NAME = "robot.yaml"
NPZ_NAME = "robot.npz"

#: Arrays stored in robot.npz, with their dtypes.
NPZ_ARRAYS: dict[str, str] = {
    "neutral": "float64",
    "faces": "int64",
    "blendshape_names": "str",
    "blendshapes": "float64",
    "target_blendshapes": "float64",
    "blendshape_commands": "float64",
    "weights": "float64",
    "vertex_regions": "str",
}

#: What each array of robot.npz must be on load (kind and rank), checked before any conversion:
#: an integer ``neutral`` (a 1000x scale), text or complex values, float ``faces`` are refused.
NPZ_RULES: dict[str, ArrayRule] = {
    "neutral": ArrayRule("f", 2),
    "faces": ArrayRule("iu", 2),
    "blendshape_names": ArrayRule("U", 1),
    "blendshapes": ArrayRule("f", 3),
    "target_blendshapes": ArrayRule("f", 3),
    "blendshape_commands": ArrayRule("f", 2),
    "weights": ArrayRule("f", 2),
    "vertex_regions": ArrayRule("U", 1),
}

T = TypeVar("T")


def _floats(values: Any) -> list[Any]:
    return np.asarray(values, dtype=np.float64).tolist()


def _control_point_to_yaml(point: ControlPoint) -> dict[str, Any]:
    axes = ("x", "y", "z")
    return {
        "name": point.name,
        "group": point.group,
        "kind": point.kind,
        "vertex": point.vertex,
        "pivot_m": _floats(point.pivot),
        "frame": {f"{axis}_axis": _floats(point.frame[:, i]) for i, axis in enumerate(axes)},
        "translation_bounds_mm": {
            a: _floats(point.translation_bounds_mm[i]) for i, a in enumerate(axes)
        },
        "rotation_bounds_deg": {
            a: _floats(point.rotation_bounds_deg[i]) for i, a in enumerate(axes)
        },
    }


def _pose_to_yaml(pose: np.ndarray) -> dict[str, list[float]]:
    return {"rotation_rad": _floats(pose[:3]), "translation_m": _floats(pose[3:])}


def _actuator_to_yaml(actuator: Actuator) -> dict[str, Any]:
    calibration = actuator.calibration
    return {
        "name": actuator.name,
        "module": actuator.module,
        "control_point": actuator.control_point,
        "pose_per_unit": _pose_to_yaml(actuator.pose_per_unit),
        "couplings": [
            {
                "control_point": coupling.control_point,
                "pose_per_unit": _pose_to_yaml(coupling.pose_per_unit),
                "lever_mm": float(coupling.lever_mm),
            }
            for coupling in actuator.couplings
        ],
        "command_limits": [actuator.lower, actuator.upper],
        "transmission": actuator.transmission,
        "lever_mm": float(actuator.lever_mm),
        "half_range_deg": float(actuator.half_range_deg),
        "stroke_mm": round(actuator.stroke_mm, 3),
        "rotation_range_deg": round(actuator.rotation_range_deg, 3),
        "servo": {
            "board": actuator.channel.board,
            "channel": actuator.channel.channel,
            "min_pulse_us": float(calibration.min_pulse_us),
            "max_pulse_us": float(calibration.max_pulse_us),
            "neutral_pulse_us": float(calibration.neutral_pulse_us),
            "direction": int(calibration.direction),
            "angle_range_deg": float(calibration.angle_range_deg),
        },
    }


def region_summary(spec: RobotSpec) -> dict[str, dict[str, Any]]:
    """Per region: vertex count, the control points serving it and its blendshapes."""
    summary: dict[str, dict[str, Any]] = {}
    for region in VERTEX_REGIONS:
        summary[region] = {
            "vertices": int(np.sum(spec.vertex_regions == region)),
            "control_points": [p.name for p in spec.control_points if p.region == region],
            "blendshapes": [
                n for n in spec.blendshape_names if region in REGIONS and region_of(n) == region
            ],
        }
    return summary


def spec_to_yaml(spec: RobotSpec) -> dict[str, Any]:
    """The YAML document of a spec, as plain Python data."""
    return {
        "facekit_robot_spec": SPEC_VERSION,
        "name": spec.name,
        "units": {"length": "m", "bounds": "mm and deg", "commands": "dimensionless, 0 = neutral"},
        "arrays": NPZ_NAME,
        "control_rate_hz": float(spec.control_rate_hz),
        "servo_model": {
            "seconds_per_60deg": float(spec.servo_model.seconds_per_60deg),
            "time_constant_s": float(spec.servo_model.time_constant_s),
            "delay_s": float(spec.servo_model.delay_s),
        },
        "head_pivot_m": _floats(spec.head_pivot),
        "frame": {"up": _floats(spec.up), "forward": _floats(spec.forward)},
        "counts": {
            "vertices": len(spec.neutral),
            "blendshapes": len(spec.blendshape_names),
            "control_points": len(spec.control_points),
            "actuators": len(spec.actuators),
        },
        "control_points": [_control_point_to_yaml(p) for p in spec.control_points],
        "actuators": [_actuator_to_yaml(a) for a in spec.actuators],
        "regions": region_summary(spec),
    }


def save_spec(
    spec: RobotSpec,
    directory: str | os.PathLike[str],
    extra_files: Mapping[str, Callable[[Path], object]] | None = None,
) -> Path:
    """Write ``robot.yaml`` and ``robot.npz`` into ``directory``, atomically.

    Every file is written through :func:`facekit.atomic.atomic_path` (a temporary file beside
    it, fsynced, the umask's mode); only when all of them are written are they renamed in
    place, ``robot.yaml`` last. A failed or interrupted save leaves the previous files as they
    were and no temporary files. An existing spec in ``directory`` is replaced; other files
    there are kept.

    Args:
        spec: the spec to save.
        directory: output folder; created if missing.
        extra_files: optional ``{file name: writer(path)}`` written into the same folder in the
            same transaction (reports, plots).

    Returns:
        The output folder.

    Raises:
        OutputError: the folder or a file cannot be written.
    """
    target = Path(directory)
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise OutputError(f"cannot write a spec under {target.parent}: {error.strerror}") from error
    try:
        # the stack renames in reverse order of entry: the extra files, then npz, then yaml
        with contextlib.ExitStack() as files:
            yaml_path = files.enter_context(atomic_path(target / YAML_NAME))
            npz_path = files.enter_context(atomic_path(target / NPZ_NAME))
            with open(yaml_path, "w", encoding="utf-8") as stream:
                stream.write(
                    f"# facekit robot spec, format {SPEC_VERSION}. Arrays live in {NPZ_NAME}.\n"
                )
                yaml.safe_dump(spec_to_yaml(spec), stream, sort_keys=False, width=100)
            np.savez_compressed(
                npz_path,
                neutral=spec.neutral,
                faces=spec.faces,
                blendshape_names=np.array(spec.blendshape_names),
                blendshapes=spec.blendshapes,
                target_blendshapes=spec.target_blendshapes,
                blendshape_commands=spec.blendshape_commands,
                weights=spec.weights,
                vertex_regions=spec.vertex_regions,
            )
            for file_name, writer in (extra_files or {}).items():
                writer(files.enter_context(atomic_path(target / file_name)))
    except OSError as error:
        raise OutputError(f"cannot write the spec to {target}: {error}") from error
    return target


def _control_point_from_yaml(fields: YamlFields, data: Any, path: str) -> ControlPoint:
    d = fields.mapping(
        data, path,
        ("name", "group", "kind", "vertex", "pivot_m", "frame", "translation_bounds_mm", "rotation_bounds_deg"),
    )  # fmt: skip
    frame_data = fields.mapping(d["frame"], f"{path}.frame", ("x_axis", "y_axis", "z_axis"))
    frame = np.column_stack(
        [fields.vector(frame_data[f"{a}_axis"], f"{path}.frame.{a}_axis", 3) for a in "xyz"]
    )

    def bounds(key: str) -> np.ndarray:
        b = fields.mapping(d[key], f"{path}.{key}", ("x", "y", "z"))
        return np.stack([fields.vector(b[a], f"{path}.{key}.{a}", 2) for a in "xyz"])

    return fields.build(
        path,
        lambda: ControlPoint(
            name=fields.string(d["name"], f"{path}.name"),
            group=fields.string(d["group"], f"{path}.group"),
            kind=fields.string(d["kind"], f"{path}.kind"),
            pivot=fields.vector(d["pivot_m"], f"{path}.pivot_m", 3),
            frame=frame,
            translation_bounds_mm=bounds("translation_bounds_mm"),
            rotation_bounds_deg=bounds("rotation_bounds_deg"),
            vertex=fields.integer(d["vertex"], f"{path}.vertex"),
        ),
    )


def _actuator_from_yaml(fields: YamlFields, data: Any, path: str) -> Actuator:
    d = fields.mapping(
        data, path,
        ("name", "module", "control_point", "pose_per_unit", "command_limits", "transmission",
         "lever_mm", "half_range_deg", "servo"),
        ("stroke_mm", "rotation_range_deg", "couplings"),
    )  # fmt: skip
    pose = _pose_from_yaml(fields, d["pose_per_unit"], f"{path}.pose_per_unit")
    listed = d.get("couplings") or []
    if not isinstance(listed, list):
        raise fields.fail(f"{path}.couplings", f"must be a list, got {type(listed).__name__}")
    couplings = tuple(
        _coupling_from_yaml(fields, item, f"{path}.couplings[{i}]") for i, item in enumerate(listed)
    )
    servo = fields.mapping(
        d["servo"], f"{path}.servo",
        ("board", "channel", "min_pulse_us", "max_pulse_us", "neutral_pulse_us", "direction", "angle_range_deg"),
    )  # fmt: skip
    limits = fields.vector(d["command_limits"], f"{path}.command_limits", 2)
    calibration = fields.build(
        f"{path}.servo",
        lambda: ServoCalibration(
            min_pulse_us=fields.number(servo["min_pulse_us"], f"{path}.servo.min_pulse_us"),
            max_pulse_us=fields.number(servo["max_pulse_us"], f"{path}.servo.max_pulse_us"),
            neutral_pulse_us=fields.number(
                servo["neutral_pulse_us"], f"{path}.servo.neutral_pulse_us"
            ),
            direction=fields.integer(servo["direction"], f"{path}.servo.direction"),
            angle_range_deg=fields.number(
                servo["angle_range_deg"], f"{path}.servo.angle_range_deg"
            ),
        ),
    )
    board = fields.integer(servo["board"], f"{path}.servo.board")
    number = fields.integer(servo["channel"], f"{path}.servo.channel")
    fields.build(f"{path}.servo.board", lambda: check_board(board))
    fields.build(f"{path}.servo.channel", lambda: check_channel(number))
    channel = ServoChannel(board, number)
    return fields.build(
        path,
        lambda: Actuator(
            name=fields.string(d["name"], f"{path}.name"),
            module=fields.string(d["module"], f"{path}.module"),
            control_point=fields.string(d["control_point"], f"{path}.control_point"),
            pose_per_unit=pose,
            lower=float(limits[0]),
            upper=float(limits[1]),
            transmission=fields.string(d["transmission"], f"{path}.transmission"),
            lever_mm=fields.number(d["lever_mm"], f"{path}.lever_mm"),
            half_range_deg=fields.number(d["half_range_deg"], f"{path}.half_range_deg"),
            channel=channel,
            calibration=calibration,
            couplings=couplings,
        ),
    )


def _coupling_from_yaml(fields: YamlFields, data: Any, path: str) -> Coupling:
    d = fields.mapping(data, path, ("control_point", "pose_per_unit", "lever_mm"))
    pose = _pose_from_yaml(fields, d["pose_per_unit"], f"{path}.pose_per_unit")
    return fields.build(
        path,
        lambda: Coupling(
            control_point=fields.string(d["control_point"], f"{path}.control_point"),
            pose_per_unit=pose,
            lever_mm=fields.number(d["lever_mm"], f"{path}.lever_mm"),
        ),
    )


def _pose_from_yaml(fields: YamlFields, data: Any, path: str) -> np.ndarray:
    """(6,) a pose per unit command: ``{rotation_rad: [3], translation_m: [3]}``."""
    pose = fields.mapping(data, path, ("rotation_rad", "translation_m"))
    return np.concatenate(
        [
            fields.vector(pose["rotation_rad"], f"{path}.rotation_rad", 3),
            fields.vector(pose["translation_m"], f"{path}.translation_m", 3),
        ]
    )


def load_spec(directory: str | os.PathLike[str]) -> RobotSpec:
    """Load and validate a spec folder written by :func:`save_spec` (or edited by hand).

    Raises:
        SpecError: a file is missing or unreadable, a field is wrong (the message names it), or
            the arrays do not match the YAML.
    """
    folder = Path(directory)
    yaml_path, npz_path = folder / YAML_NAME, folder / NPZ_NAME
    for path in (yaml_path, npz_path):
        if not path.is_file():
            raise SpecError(f"{path} not found: a spec folder holds {YAML_NAME} and {NPZ_NAME}")
    document = read_yaml(yaml_path, SpecError, "spec")
    fields = YamlFields(yaml_path, SpecError)
    top = fields.mapping(
        document, "(top level)",
        ("facekit_robot_spec", "name", "control_points", "actuators"),
        ("units", "arrays", "control_rate_hz", "servo_model", "head_pivot_m", "frame", "counts",
         "regions"),
    )  # fmt: skip
    version = fields.integer(top["facekit_robot_spec"], "facekit_robot_spec")
    if version != SPEC_VERSION:
        raise fields.fail(
            "facekit_robot_spec",
            f"format {version} is not supported; this facekit reads {SPEC_VERSION}",
        )
    if not isinstance(top["control_points"], list) or not top["control_points"]:
        raise fields.fail("control_points", "must be a non-empty list")
    if not isinstance(top["actuators"], list):
        raise fields.fail("actuators", "must be a list")
    points = tuple(
        _control_point_from_yaml(fields, p, f"control_points[{i}]")
        for i, p in enumerate(top["control_points"])
    )
    actuators = tuple(
        _actuator_from_yaml(fields, a, f"actuators[{i}]") for i, a in enumerate(top["actuators"])
    )
    servo_data = fields.mapping(
        top.get("servo_model", {}),
        "servo_model",
        (),
        ("seconds_per_60deg", "time_constant_s", "delay_s"),
    )
    servo_model = fields.build(
        "servo_model",
        lambda: ServoModel(
            **{k: fields.number(v, f"servo_model.{k}") for k, v in servo_data.items()}
        ),
    )
    arrays = read_npz(npz_path, NPZ_RULES, SpecError, what="spec npz")
    if "counts" in top:
        counts = fields.mapping(
            top["counts"], "counts", (), ("vertices", "blendshapes", "control_points", "actuators")
        )
        actual = {
            "vertices": len(arrays["neutral"]),
            "blendshapes": len(arrays["blendshape_names"]),
            "control_points": len(points),
            "actuators": len(actuators),
        }
        for key, value in counts.items():
            if fields.integer(value, f"counts.{key}") != actual[key]:
                raise fields.fail(
                    f"counts.{key}",
                    f"says {value} but the spec has {actual[key]} ({NPZ_NAME} and lists)",
                )
    control_rate = fields.number(top.get("control_rate_hz", CONTROL_RATE_HZ), "control_rate_hz")
    head_pivot = fields.vector(top.get("head_pivot_m", [0.0, 0.0, 0.0]), "head_pivot_m", 3)
    frame = fields.mapping(top.get("frame", {}), "frame", (), ("up", "forward"))
    up = fields.vector(frame.get("up", [0.0, 1.0, 0.0]), "frame.up", 3)
    forward = fields.vector(frame.get("forward", [0.0, 0.0, 1.0]), "frame.forward", 3)
    try:
        return RobotSpec(
            name=fields.string(top["name"], "name"),
            control_points=points,
            actuators=actuators,
            neutral=arrays["neutral"],
            faces=arrays["faces"],
            blendshape_names=tuple(str(n) for n in arrays["blendshape_names"]),
            blendshapes=arrays["blendshapes"],
            target_blendshapes=arrays["target_blendshapes"],
            blendshape_commands=arrays["blendshape_commands"],
            weights=arrays["weights"],
            vertex_regions=arrays["vertex_regions"],
            control_rate_hz=control_rate,
            servo_model=servo_model,
            head_pivot=head_pivot,
            up=up,
            forward=forward,
        )
    except SpecError as error:
        raise SpecError(f"{folder}: {NPZ_NAME} does not match {YAML_NAME}: {error}") from error
