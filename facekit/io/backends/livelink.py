"""The ``livelink`` backend: a Live Link Face CSV of the played coefficients, and a UDP twin.

Every frame is appended to the CSV and flushed, so a crash keeps what was played; optionally
each frame is also streamed as one JSON datagram over UDP to a virtual twin (format in
``docs/protocol.md``). The pulses go through the same bookkeeping as every backend.
"""

from __future__ import annotations

import json
import os
import socket
from collections.abc import Callable
from pathlib import Path
from typing import TextIO

import numpy as np
from numpy.typing import NDArray

from ...arkit import BLENDSHAPE_NAMES, live_link_csv_name
from ...coefficients.livelink_csv import LIVELINK_HEADER, livelink_row
from ...errors import OutputError, ServoIOError
from ...spec.model import RobotSpec
from .base import BaseBackend
from .protocol import ServoFrame

FloatArray = NDArray[np.float64]


def parse_host_port(text: str) -> tuple[str, int]:
    """``"host:port"`` -> (host, port); raises ServoIOError if malformed."""
    host, _, port_text = text.rpartition(":")
    try:
        port = int(port_text)
    except ValueError:
        port = -1
    if not host or not 0 < port < 65536:
        raise ServoIOError(f"stream address {text!r} must be HOST:PORT, e.g. 127.0.0.1:11111")
    return host, port


class LiveLinkBackend(BaseBackend):
    """A Live Link Face CSV of the played coefficients, optionally streamed as JSON over UDP.

    Every frame is appended and flushed, so a crash keeps everything played until then.

    Args:
        spec: the robot (for the pulse bookkeeping shared with the other backends).
        path: the CSV to write.
        stream: optional ``"HOST:PORT"`` to send one JSON datagram per frame to.
        subject: subject name put in every datagram.
        timecode_fps: the CSV timecode's frame rate [Hz].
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
        self.subject = subject
        self.timecode_fps = float(timecode_fps)
        self._file: TextIO | None = None
        self._socket: socket.socket | None = None
        self._start: float | None = None
        self._names = [live_link_csv_name(n) for n in BLENDSHAPE_NAMES]
        self.datagrams_failed = 0

    def open(self) -> None:
        if self._file is not None:
            return
        try:
            self._file = self.path.open("w", encoding="utf-8", newline="")
        except OSError as error:
            raise OutputError(f"{self.path}: cannot be written ({error.strerror})") from None
        self._file.write(",".join(LIVELINK_HEADER) + "\n")
        self._file.flush()
        if self.address is not None:
            self._socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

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
        if self._socket is not None and self.address is not None:
            self._datagram(elapsed, values, frame.head_pose)
        self.frames_sent += 1

    def _datagram(self, elapsed: float, values: FloatArray, head: FloatArray | None) -> None:
        assert self._socket is not None and self.address is not None
        message = {
            "format": "facekit-livelink",
            "version": 1,
            "subject": self.subject,
            "frame": self.frames_sent,
            "time": round(elapsed, 6),
            "blendshapes": {n: float(v) for n, v in zip(self._names, values, strict=True)},
            "head": None if head is None else {
                "yaw": float(head[0]), "pitch": float(head[1]), "roll": float(head[2]),
            },
        }  # fmt: skip
        try:
            self._socket.sendto(json.dumps(message).encode(), self.address)
        except OSError as error:
            # a twin that is not listening must not stop the robot
            self.datagrams_failed += 1
            if self.datagrams_failed == 1:
                self.report(f"livelink: cannot stream to {self.address}: {error.strerror}")

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None
        if self._socket is not None:
            self._socket.close()
            self._socket = None
