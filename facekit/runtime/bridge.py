"""The live bridge: any stream of coefficient frames -> a robot, in real time.

A producer (the speech streamer, a Live Link receiver, the behaviour layer, a file read
frame by frame) yields frames at its own pace on its own thread; the :class:`Player` ticks
at the control rate and takes the newest frame at each tick (:class:`FrameSlot`). A frame the
player had no tick for is superseded (only the newest pose matters); a tick without a new
frame is a watchdog tick (hold, then ease to neutral). The runtime knows nothing of where the
frames come from: it imports no speech code.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .playback import PlaybackReport, Player

FloatArray = NDArray[np.float64]

#: A frame as producers yield it: coefficients (51,), (time [s], coefficients (51,)), or
#: (time [s], coefficients (51,), head pose (3,) yaw, pitch, roll [rad]).
StreamFrame = FloatArray | tuple[float, FloatArray] | tuple[float, FloatArray, FloatArray]

#: What :meth:`FrameSlot.next_frame` hands the player: coefficients, or coefficients and a
#: head pose.
SlotFrame = FloatArray | tuple[FloatArray, FloatArray]


class FrameSlot:
    """Hands frames from a producer thread to a real-time consumer.

    :meth:`on_frame` (or :meth:`put`) is the producer side; :meth:`next_frame` is the
    consumer side in the shape :meth:`facekit.runtime.playback.Player.play_stream` polls: it
    never blocks, returns the newest frame not yet taken or None, and raises StopIteration
    once the stream has ended and its last frame was taken.

    Attributes:
        delivered: frames the consumer took.
        dropped: frames superseded before the consumer took them.
        closed: set by :meth:`close` when the consumer stops; producers should stop too.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._latest: SlotFrame | None = None
        self._ended = False
        self.delivered = 0
        self.dropped = 0
        self.closed = threading.Event()

    def put(self, coefficients: FloatArray, head_pose: FloatArray | None = None) -> None:
        """Offer the newest frame (51,) (and its head pose (3,) [rad]); an untaken older one
        is superseded."""
        values = np.array(coefficients, dtype=np.float64)
        frame: SlotFrame = (
            values if head_pose is None else (values, np.array(head_pose, dtype=np.float64))
        )
        with self._lock:
            if self._latest is not None:
                self.dropped += 1  # the consumer missed it; only the newest pose matters
            self._latest = frame

    def on_frame(self, time_s: float, coefficients: FloatArray) -> None:
        """:meth:`put` in the shape of a frame callback ``on_frame(time_s, coefficients)``."""
        self.put(coefficients)

    def end(self) -> None:
        """The producer has no more frames."""
        with self._lock:
            self._ended = True

    def close(self) -> None:
        """The consumer has stopped; a producer checking :attr:`closed` stops too."""
        self.closed.set()

    def next_frame(self) -> SlotFrame | None:
        """The newest frame not yet taken (coefficients, or coefficients and head pose), or
        None; StopIteration after the end."""
        with self._lock:
            frame, self._latest = self._latest, None
            if frame is None and self._ended:
                raise StopIteration
            if frame is not None:
                self.delivered += 1
            return frame


class BridgeReport(NamedTuple):
    """What a live bridge did.

    Attributes:
        playback: the player's report (ticks, late ticks, watchdog ticks, interruption).
        produced: frames the producer yielded.
        delivered: frames the player took.
        dropped: frames superseded before a tick took them.
    """

    playback: PlaybackReport
    produced: int
    delivered: int
    dropped: int


def stream_to_robot(player: Player, frames: Iterable[StreamFrame]) -> BridgeReport:
    """Play a stream of frames on a robot in real time, the stream consumed on its own thread.

    The robot starts at neutral and ends at neutral (the player's rules), also when the
    stream fails or the playback is interrupted. Frames go through the player's safety guard
    and IK like any other (NaN or out-of-range coefficients are refused).

    Args:
        player: the robot's player (spec, backend, IK, guard).
        frames: coefficients (51,), (time [s], coefficients) or (time [s], coefficients,
            head pose (3,) [rad]) per frame, yielded as they become ready (e.g.
            :func:`facekit.speech.stream.iter_stream`, or the behaviour layer's frames).

    Returns:
        The report; the producer's exception, if any, is raised after the robot is at neutral.
    """
    slot = FrameSlot()
    failure: list[BaseException] = []
    produced = 0

    def produce() -> None:
        nonlocal produced
        try:
            for item in frames:
                if slot.closed.is_set():
                    break
                if isinstance(item, tuple):
                    slot.put(item[1], item[2] if len(item) > 2 else None)
                else:
                    slot.put(item)
                produced += 1
        except BaseException as error:  # handed to the calling thread below
            failure.append(error)
        finally:
            slot.end()

    worker = threading.Thread(target=produce, name="coefficient-stream", daemon=True)
    worker.start()
    try:
        report = player.play_stream(slot.next_frame)
    finally:
        slot.close()
        worker.join(timeout=1.0)
    if failure:
        raise failure[0]
    return BridgeReport(report, produced, slot.delivered, slot.dropped)


__all__ = ["BridgeReport", "FrameSlot", "SlotFrame", "StreamFrame", "stream_to_robot"]
