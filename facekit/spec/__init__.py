"""The robot spec: the design layer's output and the runtime layer's input."""

from .io import load_spec, save_spec
from .model import SPEC_VERSION, RobotSpec, ServoModel

__all__ = ["SPEC_VERSION", "RobotSpec", "ServoModel", "load_spec", "save_spec"]
