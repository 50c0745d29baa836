"""Input and output: servo backends, the servo protocol, calibration.

Coefficient files live in :mod:`facekit.coefficients`.

* :mod:`facekit.io.backends`: the :class:`~facekit.io.backends.ServoBackend` interface and
  ``create_backend("sim" | "serial" | "livelink", spec, ...)``, one module per backend.
* :mod:`facekit.io.protocol`, :mod:`facekit.io.backends.serial`: the binary servo protocol
  (``docs/protocol.md``) and its host side.
* :mod:`facekit.io.fake_device`: a pty running the firmware's C core, for tests.
* :mod:`facekit.io.calibration`: one-channel-at-a-time servo calibration.
* :mod:`facekit.io.livelink_face`: the Live Link Face app's UDP packet (encode, decode, send,
  receive), what Unreal's ARKit face source and an iPhone running the app speak.
"""
