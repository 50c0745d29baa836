"""The ``livelink`` backend: a Live Link Face take of the played coefficients, and a live twin.

The take is a Live Link Face CSV (the app's export format), written through
:func:`facekit.atomic.atomic_write`: rows go to a temporary file beside the destination,
flushed as they are played, and the file replaces the destination only when the playback ends
(also when it is interrupted and has eased to neutral). A run that is killed outright leaves
the previous take untouched; what it had played is in the hidden ``.NAME.part.*`` file beside
it.

With ``stream="HOST:PORT"`` every frame is also sent as a Live Link Face UDP packet
(:mod:`facekit.io.livelink_face`: what the iPhone app sends and Unreal's Live Link Face source
reads), so a MetaHuman twin in Unreal follows the robot. A twin that is not listening never
slows or stops the robot. The pulses go through the same bookkeeping as every backend.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import IO

import numpy as np
from numpy.typing import NDArray

from ...arkit import BLENDSHAPE_NAMES
from ...atomic import atomic_write
from ...coefficients.livelink_csv import LIVELINK_HEADER, livelink_row
from ...errors import ServoIOError, StreamError
from ...runtime.servo_io import ServoFrame
from ...spec.model import RobotSpec
from ..livelink_face import LiveLinkFaceSender, parse_address
from .base import BaseBackend

FloatArray = NDArray[np.float64]


def parse_host_port(text: str) -> tuple[str, int]:
    """``"host:port"`` (or ``"port"``: this machine) -> (host, port).

    Raises:
        ServoIOError: malformed, or a port outside 1..65535.
    """
    try:
        return parse_address(text)
    except StreamError as error:
        raise ServoIOError(f"stream {error}") from None


class LiveLinkBackend(BaseBackend):
    """A Live Link Face take (CSV, replaced atomically) and optional Live Link Face packets.

    Args:
        spec: the robot (for the pulse bookkeeping shared with the other backends).
        path: the CSV to write.
        stream: optional ``"HOST:PORT"`` to send one Live Link Face packet per frame to
            (Unreal's Live Link Face source listens on port 11111).
        subject: the Live Link subject name sent in every packet.
        timecode_fps: the frame rate of the CSV's timecode and of the packets' frame times [Hz].
        on_event: see :class:`BaseBackend`.
    """

    name = "livelink"

    def __init__(
        self,
        spec: RobotSpec,
        path: str | os.PathLike[str],
        *,
        stream: str | None = None,
        subject: str = "facekit",
        timecode_fps: float = 60.0,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        super().__init__(spec, on_event=on_event)
        self.path = Path(path)
        self.address = parse_host_port(stream) if stream else None
        if not subject:
            raise ServoIOError("livelink backend: the subject name must not be empty")
        self.subject = subject
        if not (np.isfinite(timecode_fps) and 1.0 <= timecode_fps <= 1000.0):
            raise ServoIOError(
                f"livelink backend: timecode_fps must be in [1, 1000], got {timecode_fps}"
            )
        self.timecode_fps = float(timecode_fps)
        rate = Fraction(self.timecode_fps).limit_denominator(1001)
        self.rate = (rate.numerator, rate.denominator)
        self._take: contextlib.AbstractContextManager[IO[str]] | None = None
        self._file: IO[str] | None = None
        self._sender: LiveLinkFaceSender | None = None
        self._start: float | None = None

    @property
    def datagrams_failed(self) -> int:
        """Packets that could not be sent to the twin."""
        return 0 if self._sender is None else self._sender.failed

    def open(self) -> None:
        """Start the take (a temporary file beside :attr:`path`) and the stream.

        Raises:
            OutputError: the take's folder cannot be created or written.
        """
        if self._file is not None:
            return
        take = atomic_write(self.path, "w", newline="")
        stream = take.__enter__()
        self._take, self._file = take, stream
        stream.write(",".join(LIVELINK_HEADER) + "\n")
        stream.flush()
        self._start = None
        if self.address is not None:
            self._sender = LiveLinkFaceSender(
                self.address, subject=self.subject, rate=self.rate, on_event=self.report
            )
            self._sender.open()

    def send(self, frame: ServoFrame) -> None:
        if self._file is None:
            raise ServoIOError("livelink backend: send() before open()")
        self.safe_pulses(frame)
        values = (
            np.zeros(len(BLENDSHAPE_NAMES))
            if frame.coefficients is None
            else np.asarray(frame.coefficients, dtype=np.float64)
        )
        if self._start is None:
            self._start = float(frame.time_s)
        elapsed = float(frame.time_s) - self._start
        try:
            self._file.write(
                livelink_row(elapsed, values, frame.head_pose, self.timecode_fps) + "\n"
            )
            self._file.flush()
        except OSError as error:  # a full disk must not stop the robot
            self.frames_dropped += 1
            if self.frames_dropped == 1:
                self.report(f"livelink: cannot write {self.path}: {error.strerror}")
            return
        if self._sender is not None:
            self._sender.send(values, elapsed, frame.head_pose)
        self.frames_sent += 1

    def close(self) -> None:
        """Replace :attr:`path` with the take (fsynced), and stop the stream."""
        take, self._take, self._file = self._take, None, None
        try:
            if take is not None:
                take.__exit__(None, None, None)
        finally:
            if self._sender is not None:
                self._sender.close()
                self._sender = None
