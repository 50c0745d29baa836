"""Servo I/O backends behind one small interface.

Every backend takes :class:`ServoFrame` objects (one per control tick: time, actuator
commands, the pulses they map to and the coefficients they came from) and is chosen by name:

* ``sim`` (default, :mod:`.sim`): no hardware; records every frame, and optionally steps a
  simulator.
* ``serial`` (:mod:`.serial`): the facekit binary protocol to an ESP32 with two PCA9685 boards
  (``docs/protocol.md``).
* ``livelink`` (:mod:`.livelink`): a Live Link Face take (CSV) of the played coefficients,
  replacing the destination only when complete, and optionally the Live Link Face app's own
  UDP packets (:mod:`facekit.io.livelink_face`) to a twin in Unreal.

:mod:`facekit.runtime.servo_io` is the interface the runtime drives (:class:`ServoBackend`,
:class:`ServoFrame`, :class:`BackendStatus`; re-exported here), :mod:`.base` the shared
bookkeeping: whatever a caller passes, a
backend never emits a pulse outside the actuator's limits
(:meth:`facekit.spec.pulses.PulseMap.to_wire`); it clamps, counts the clamp and reports it.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from ...errors import ServoIOError, require_choice
from ...runtime.servo_io import BackendStatus, ServoBackend, ServoFrame
from ...spec.model import RobotSpec
from .base import MAX_KEPT_ERRORS, BaseBackend
from .livelink import LiveLinkBackend, parse_host_port
from .serial import SerialBackend
from .sim import SimBackend, Stepper, dynamic_simulator

#: Backend names accepted by :func:`create_backend`.
BACKENDS: tuple[str, ...] = ("sim", "serial", "livelink")

#: What each kind of option must be: (test, description for the error message).
_KINDS: dict[str, tuple[Callable[[object], bool], str]] = {
    "flag": (lambda v: isinstance(v, bool), "True or False"),
    "integer": (lambda v: isinstance(v, int) and not isinstance(v, bool), "an integer"),
    "number": (lambda v: isinstance(v, int | float) and not isinstance(v, bool), "a number"),
    "text": (lambda v: isinstance(v, str), "a string"),
    "path": (lambda v: isinstance(v, str | os.PathLike), "a file path"),
    "function": (callable, "a function"),
    "simulator": (lambda v: callable(getattr(v, "step", None)), "an object with step(commands)"),
}

#: The options :func:`create_backend` takes per backend, and the kind of each.
BACKEND_OPTIONS: dict[str, dict[str, str]] = {
    "sim": {"simulate": "flag", "simulator": "simulator", "on_event": "function"},
    "serial": {
        "port": "text", "baudrate": "integer", "watchdog_s": "number", "ease_s": "number",
        "timeout_s": "number", "reconnect_interval_s": "number", "on_event": "function",
        "clock": "function",
    },
    "livelink": {
        "path": "path", "stream": "text", "subject": "text", "timecode_fps": "number",
        "on_event": "function",
    },
}  # fmt: skip

#: Options a backend cannot do without, with an example for the error message.
REQUIRED_OPTIONS: dict[str, dict[str, str]] = {
    "sim": {},
    "serial": {"port": "a port, e.g. port='/dev/ttyUSB0'"},
    "livelink": {"path": "path='take.csv' for its recording"},
}

__all__ = [
    "BACKENDS",
    "BACKEND_OPTIONS",
    "MAX_KEPT_ERRORS",
    "BackendStatus",
    "BaseBackend",
    "LiveLinkBackend",
    "SerialBackend",
    "ServoBackend",
    "ServoFrame",
    "SimBackend",
    "Stepper",
    "create_backend",
    "dynamic_simulator",
    "parse_host_port",
]


def _checked_options(name: str, options: dict[str, Any]) -> dict[str, Any]:
    """The options without None values, after checking names, required ones and kinds."""
    valid = BACKEND_OPTIONS[name]
    unknown = sorted(set(options) - set(valid))
    if unknown:
        raise ServoIOError(
            f"{name} backend: unknown option(s) {', '.join(unknown)}; valid: {', '.join(valid)}"
        )
    given = {key: value for key, value in options.items() if value is not None}
    for key, example in REQUIRED_OPTIONS[name].items():
        if key not in given or given[key] == "":
            raise ServoIOError(f"the {name} backend needs {example}")
    for key, value in given.items():
        test, description = _KINDS[valid[key]]
        if not test(value):
            raise ServoIOError(f"{name} backend: option {key} must be {description}, got {value!r}")
    return given


def create_backend(name: str, spec: RobotSpec, **options: Any) -> ServoBackend:
    """Build a backend by name (not opened yet).

    Args:
        name: one of :data:`BACKENDS`.
        spec: the robot.
        **options: the backend's keyword arguments, :data:`BACKEND_OPTIONS` (an option given
            as None takes the backend's default): ``sim``: ``simulate`` (step
            :func:`dynamic_simulator`), ``simulator``; ``serial``: ``port`` (required) and
            :class:`SerialBackend`'s options; ``livelink``: ``path`` (required), ``stream``,
            ``subject``, ``timecode_fps``; all: ``on_event``.

    Raises:
        InvalidChoiceError: unknown backend.
        ServoIOError: a required option is missing, an option is unknown or of the wrong type.
    """
    require_choice("servo backend", name, BACKENDS)
    given = _checked_options(name, options)
    if name == "sim":
        simulator = given.get("simulator")
        if given.pop("simulate", False) and simulator is None:
            given["simulator"] = dynamic_simulator(spec)
        return SimBackend(spec, **given)
    if name == "serial":
        return SerialBackend(spec, given.pop("port"), **given)
    return LiveLinkBackend(spec, given.pop("path"), **given)
