"""The robot spec: the design layer's output and the runtime layer's input.

The contract types live here, and import only the foundation modules (``arkit``, ``errors``,
``tolerances``, ``kinematics``, ``atomic``), so loading a spec never imports the optimiser:

* :mod:`.control_points`: :class:`ControlPoint`, the robot's B6DOF "bones".
* :mod:`.servo`: the hardware (pulse envelope, boards, channels), :class:`ServoChannel`,
  :class:`ServoCalibration`, :class:`ServoModel`.
* :mod:`.transmissions`: command <-> servo angle (pulley, rocker, linkage), :class:`Transmissions`.
* :mod:`.actuators`: :class:`Actuator` and its :class:`Coupling` s.
* :mod:`.pulses`: :class:`PulseMap`, the one command <-> pulse conversion and its wire limits.
* :mod:`.model`: :class:`RobotSpec`; :mod:`.io`: :func:`load_spec`, :func:`save_spec`.
"""

from .actuators import Actuator, Coupling
from .control_points import ControlPoint
from .io import load_spec, save_spec
from .model import SPEC_VERSION, RobotSpec
from .pulses import PulseMap
from .servo import ServoCalibration, ServoChannel, ServoModel
from .transmissions import Transmissions

__all__ = [
    "SPEC_VERSION",
    "Actuator",
    "ControlPoint",
    "Coupling",
    "PulseMap",
    "RobotSpec",
    "ServoCalibration",
    "ServoChannel",
    "ServoModel",
    "Transmissions",
    "load_spec",
    "save_spec",
]
