"""facekit: turn a face mesh into a buildable animatronic robot face and drive it from speech.

Layers (see ``docs/architecture.md``): ``facekit.rig`` (face rigs), ``facekit.design``
(control points, skinning, optimisation, actuation), ``facekit.spec`` (the robot spec),
``facekit.runtime`` (decoder, IK, simulator, safety), ``facekit.io`` (coefficient files, servo
backends), ``facekit.speech`` (speech -> coefficients) and ``facekit.viz`` (viewer, plots).
Submodules are imported on use, so ``import facekit`` stays cheap.
"""

from .errors import FacekitError

__version__ = "0.1.0"
__all__ = ["FacekitError", "__version__"]
