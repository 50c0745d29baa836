"""The behaviour layer over a coefficient sequence (a file, a speech model's output).

:func:`behave_sequence` resamples the sequence to the layer's control rate when it is not on
that grid already, tracks the prosody of the recording if one is given (frame ``k`` of the
sequence, at ``time[k]`` seconds of the take, gets the prosody of the audio at that time), and
returns the sequence with behaviour added: coefficients, head pose and eye rotations (the
Live Link ``HeadYaw/HeadPitch/HeadRoll`` and eye columns that every coefficient file keeps).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..coefficients import CoefficientSequence, to_rate
from .layer import Behaviour
from .prosody import ProsodyFrame, silent_frame, track_prosody


def behave_sequence(
    behaviour: Behaviour,
    sequence: CoefficientSequence,
    audio: NDArray[np.floating] | None = None,
) -> CoefficientSequence:
    """``sequence`` with behaviour added, from its first frame (the layer is reset).

    Args:
        behaviour: the layer.
        sequence: any frame rate (resampled by time to ``behaviour.rate_hz`` if needed).
        audio: the take's 16 kHz mono recording (time 0 = the sequence's time 0), or None
            (speaking is then inferred from the coefficients).

    Returns:
        The sequence at the layer's rate, with the head pose (and eye rotations) it wrote.
    """
    rate = behaviour.rate_hz
    frames = to_rate(sequence, rate)
    prosody: list[ProsodyFrame] | None = None
    if audio is not None:
        track = track_prosody(audio, rate)
        prosody = []
        for t in frames.time:
            k = round(float(t) * rate)
            prosody.append(track[k] if 0 <= k < len(track) else silent_frame(float(t)))
    result = behaviour.apply(frames.values, frames.head_pose, prosody, frames.eye_pose)
    return CoefficientSequence(frames.time, result.values, rate, result.head_pose, result.eye_pose)
