"""The behaviour layer on a live speech stream: audio chunks in, prosody beside the frames.

A speech stream emits frame ``k`` once the audio up to ``t_k + look-ahead`` has arrived; the
prosody tracker needs only about 45 ms past ``t_k``, so with any look-ahead of that much or
more each frame's prosody is ready when the frame is. :class:`BehaviourStream` taps the audio
chunks on their way to the speech animator (:meth:`BehaviourStream.tap`, same thread) and adds
behaviour to each speech frame as it comes (:meth:`BehaviourStream.frame`). A frame whose
prosody is not final yet (a look-ahead shorter than the tracker's) gets the newest prosody
with its events cleared, so the stream never waits.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

import numpy as np
from numpy.typing import NDArray

from .layer import Behaviour, BehaviourFrame
from .prosody import ProsodyFrame, ProsodyTracker, silent_frame

FloatArray = NDArray[np.float64]


class BehaviourStream:
    """Behaviour for a speech stream, frame by frame, with prosody from its own audio.

    Args:
        behaviour: the layer (configured, with its robot, emotion and seed).
    """

    def __init__(self, behaviour: Behaviour) -> None:
        self.behaviour = behaviour
        self.tracker = ProsodyTracker(behaviour.rate_hz)
        self._prosody: dict[int, ProsodyFrame] = {}
        self._newest: ProsodyFrame | None = None

    def push_audio(self, samples: NDArray[np.floating]) -> None:
        """Feed 16 kHz mono audio (the stream's own chunks)."""
        for frame in self.tracker.push(samples):
            index = round(frame.time_s * self.behaviour.rate_hz)
            self._prosody[index] = frame
            self._newest = frame

    def tap(
        self, blocks: Iterable[tuple[float, NDArray[np.float32]]]
    ) -> Iterator[tuple[float, NDArray[np.float32]]]:
        """Pass timed audio chunks through unchanged, feeding each to the prosody tracker."""
        for arrival, chunk in blocks:
            self.push_audio(chunk)
            yield arrival, chunk

    def frame(
        self, time_s: float, coefficients: FloatArray, head_pose: FloatArray | None = None
    ) -> BehaviourFrame:
        """The next speech frame (at ``time_s`` in the audio) with behaviour added.

        Frames are taken in order, one per control tick (the layer's own clock advances by one
        frame per call); ``time_s`` picks the prosody frame of the same audio time.
        """
        index = round(float(time_s) * self.behaviour.rate_hz)
        prosody = self._prosody.pop(index, None)
        for old in [k for k in self._prosody if k < index]:
            del self._prosody[old]
        if prosody is None:
            t = index / self.behaviour.rate_hz
            newest = self._newest
            prosody = (
                silent_frame(t)
                if newest is None
                else newest._replace(
                    time_s=t, phrase_start=False, phrase_end=False, question=False,
                    accent=0.0, emphasis=False,
                )
            )  # fmt: skip
        return self.behaviour.step(coefficients, prosody, head_pose=head_pose)
