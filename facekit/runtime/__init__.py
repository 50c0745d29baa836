"""The runtime layer: coefficients -> skin targets -> actuator commands -> (simulated) servos.

* :class:`RobotDecoder` (:mod:`.decoder`): coefficients -> the skin the robot should show.
* :func:`build_ik` / :class:`IKSolver` (:mod:`.ik`): skin targets or coefficients -> commands.
* :class:`Simulator` (:mod:`.simulator`): commands -> servo positions -> poses -> skin.
* :class:`SafetyGuard` (:mod:`.safety`): the value rule, limits, slew, watchdog.
* :func:`validate_tracking` (:mod:`.tracking`): the paper's Fig. 7 in simulation.

Names are imported on first use, so ``import facekit.runtime`` stays cheap.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .decoder import RobotDecoder
    from .ik import IK_SOLVERS, IKSolver, IKStatistics, build_ik
    from .safety import SafetyGuard
    from .simulator import SimState, Simulator
    from .skin_model import SkinModel
    from .tracking import TrackingReport, validate_tracking

_EXPORTS: dict[str, str] = {
    "RobotDecoder": "decoder",
    "IK_SOLVERS": "ik",
    "IKSolver": "ik",
    "IKStatistics": "ik",
    "build_ik": "ik",
    "SafetyGuard": "safety",
    "SimState": "simulator",
    "Simulator": "simulator",
    "SkinModel": "skin_model",
    "TrackingReport": "tracking",
    "validate_tracking": "tracking",
}

__all__ = [
    "IK_SOLVERS",
    "IKSolver",
    "IKStatistics",
    "RobotDecoder",
    "SafetyGuard",
    "SimState",
    "Simulator",
    "SkinModel",
    "TrackingReport",
    "build_ik",
    "validate_tracking",
]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'facekit.runtime' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value
