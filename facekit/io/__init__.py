"""Input and output: coefficient files, servo backends, the servo protocol, calibration.

* :mod:`facekit.io.coefficients`: :class:`CoefficientSequence`, read/write facekit, Live Link
  Face and OpenRoboExp CSVs, resampling by time.
* :mod:`facekit.io.backends`: the :class:`~facekit.io.backends.ServoBackend` interface and
  ``create_backend("sim" | "serial" | "livelink", spec, ...)``, one module per backend.
* :mod:`facekit.io.protocol`, :mod:`facekit.io.backends.serial`: the binary servo protocol
  (``docs/protocol.md``) and its host side.
* :mod:`facekit.io.fake_device`: a pty running the firmware's C core, for tests.
* :mod:`facekit.io.calibration`: one-channel-at-a-time servo calibration.
"""

from .coefficients import CoefficientSequence, read_coefficients, resample, write_coefficients

__all__ = ["CoefficientSequence", "read_coefficients", "resample", "write_coefficients"]
