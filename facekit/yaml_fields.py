"""Reading hand-written YAML files: safe loading and typed fields whose errors name the field.

Every YAML file facekit reads (robot specs, designer layouts) goes through :func:`read_yaml`
(libyaml's safe loader where available; unreadable, non-UTF-8 or malformed files refused with
the file's name) and a :class:`YamlFields` reader, whose errors say which file, which field
(``control_points[2].pivot[1]``) and what was wrong, e.g.::

    robot.yaml: field actuators[3].lower: must be a finite number, got 'abc'

Each caller raises its own layer's error type (``SpecError``, ``LayoutError``).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import yaml
from numpy.typing import NDArray

from .errors import FacekitError

T = TypeVar("T")

#: libyaml's safe loader where PyYAML was built with it (several times faster), else PyYAML's.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml(
    path: str | os.PathLike[str], error: type[FacekitError], what: str = "YAML file"
) -> Any:
    """Parse a YAML file with the safe loader.

    Args:
        path: the file.
        error: the exception type to raise (the caller's layer).
        what: what the file is, for the messages (``"layout"``, ``"spec"``).

    Returns:
        The parsed document (``None`` for an empty file).

    Raises:
        error: the file cannot be read, is not UTF-8 text, or is not valid YAML.
    """
    file = Path(path)
    try:
        with open(file, encoding="utf-8") as stream:
            return yaml.load(stream, Loader=SAFE_LOADER)
    except OSError as failure:
        raise error(f"cannot read {what} {file}: {failure.strerror}") from failure
    except UnicodeDecodeError as failure:
        raise error(
            f"{file}: not UTF-8 text ({failure.reason} at byte {failure.start})"
        ) from failure
    except yaml.YAMLError as failure:
        raise error(f"{file}: not valid YAML: {failure}") from failure


class YamlFields:
    """Reads typed values out of nested YAML data, naming the field on error.

    Args:
        source: the file (or a label) the data came from; it starts every message.
        error: the exception type raised (a :class:`~facekit.errors.FacekitError` subclass).
    """

    def __init__(self, source: str | os.PathLike[str], error: type[FacekitError]) -> None:
        self.source = str(source)
        self.error = error

    def fail(self, path: str, message: str) -> FacekitError:
        """The error for field ``path`` (to raise); its ``field`` attribute is ``path``."""
        failure = self.error(f"{self.source}: field {path}: {message}")
        failure.field = path  # type: ignore[attr-defined]
        return failure

    def mapping(
        self,
        value: Any,
        path: str,
        required: Sequence[str] = (),
        optional: Sequence[str] = (),
    ) -> dict[str, Any]:
        """A mapping with exactly the ``required`` keys and any of the ``optional`` ones."""
        if not isinstance(value, dict):
            raise self.fail(path, f"must be a mapping, got {type(value).__name__}")
        valid = (*required, *optional)
        unknown = sorted(set(value) - set(valid), key=str)
        if unknown:
            raise self.fail(path, f"unknown keys {unknown}; valid keys: {', '.join(valid)}")
        missing = [k for k in required if k not in value]
        if missing:
            raise self.fail(path, f"missing keys {missing}")
        return value

    def sequence(self, value: Any, path: str, *, non_empty: bool = False) -> list[Any]:
        """A list (non-empty if asked)."""
        if not isinstance(value, list) or (non_empty and not value):
            raise self.fail(path, "must be a non-empty list" if non_empty else "must be a list")
        return value

    def number(self, value: Any, path: str) -> float:
        """A finite number (not a bool)."""
        if not isinstance(value, bool) and isinstance(value, int | float):
            try:
                number = float(value)
            except OverflowError:  # an integer beyond the float range
                number = math.inf
            if math.isfinite(number):
                return number
        raise self.fail(path, f"must be a finite number, got {value!r}")

    def integer(self, value: Any, path: str) -> int:
        """An integer (not a bool)."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(path, f"must be an integer, got {value!r}")
        return value

    def string(self, value: Any, path: str) -> str:
        """A string."""
        if not isinstance(value, str):
            raise self.fail(path, f"must be a string, got {value!r}")
        return value

    def choice(self, value: Any, path: str, valid: Iterable[str], what: str = "value") -> str:
        """One of ``valid`` (``what`` names it in the message: ``unknown group 'lips'``)."""
        options = tuple(valid)
        if not isinstance(value, str) or value not in options:
            raise self.fail(path, f"unknown {what} {value!r}; valid: {', '.join(options)}")
        return value

    def vector(self, value: Any, path: str, length: int) -> NDArray[np.float64]:
        """A list of ``length`` finite numbers, as a (length,) array."""
        if not isinstance(value, list) or len(value) != length:
            raise self.fail(path, f"must be a list of {length} numbers, got {value!r}")
        return np.array([self.number(v, f"{path}[{i}]") for i, v in enumerate(value)])

    def build(self, path: str, factory: Callable[[], T]) -> T:
        """``factory()``, its facekit errors (a dataclass' validation) reported at ``path``."""
        try:
            return factory()
        except FacekitError as failure:
            if hasattr(failure, "field"):
                raise  # a field inside the factory was wrong, and its error names that field
            raise self.fail(path, str(failure)) from failure
