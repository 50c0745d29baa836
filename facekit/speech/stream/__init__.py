"""Causal streaming: audio chunks in, 25 Hz coefficient frames out, with carried state.

Modules: :mod:`.protocol` (the animator interface), :mod:`.incremental` (the incremental
recogniser), :mod:`.default_animator` and :mod:`.network_animator` (the two animators),
:mod:`.features` (front-ends run chunk by chunk), :mod:`.sources` (paced file and microphone
chunks), :mod:`.driver` (:func:`run_stream`, :func:`iter_stream`) and :mod:`.loader`
(``--model`` -> an animator). The thread bridge to a robot is
:mod:`facekit.runtime.bridge` (runtime does not import speech).

Frame ``k`` (time ``t_k = k / 25`` s) is emitted as soon as the audio up to ``t_k + lookahead``
has arrived. Two animators share one interface (:class:`StreamingAnimator`: ``prepare``,
``feed``, ``finish``, ``lookahead_s``) and one driver (:func:`run_stream`).

:class:`StreamingDefault`, the default model; latency budget from a sample entering to its
frame leaving:

* look-ahead (``lookahead_s``, default 120 ms): how much future the phone decisions see;
* chunk granularity: up to one input chunk (40 ms for ``chunk_s = 0.04``);
* compute: a few ms per frame on a CPU (incremental pocketsphinx + articulator + filter).

:class:`StreamingNetwork`, a trained checkpoint: the front-end runs chunk by chunk, the
network sees the same K-frame windows (``t - K/2 .. t + K/2 - 1``) as offline, and its
look-ahead is the front-end's own reach past a frame plus the network's future frames:

* ``mel``: exact; a frame's features are final 27.5 ms after its time (the last 25 ms STFT
  window of its fourth 10 ms sub-frame), so the full window costs 27.5 + 3 x 40 = 147.5 ms;
* ``phonemes``: the incremental allphone decoder (live cepstral normalisation); a frame's phone
  occupancy is read from the current best path once 20 ms + :data:`PHONE_SETTLE_S` past it
  have arrived, and re-read for every later window, so later windows see revised phones.
  Offline decoding normalises over the utterance and sees all of it, so the phones differ
  (a random-weight network's raw outputs correlate at a median r of 0.83 with offline); full
  window 40 + 120 = 160 ms;
* ``wav2vec2``: the model re-analyses the last :data:`WAV2VEC2_LEFT_S` of audio for each
  chunk and keeps the logits up to :data:`WAV2VEC2_RIGHT_S` before the newest sample (offline
  pieces see 20 s with 1 s context), so features differ near the analysis edge; full window
  40 + 120 = 160 ms. Each chunk costs one model pass over about a second of audio; whether
  the paper's 300M-parameter XLSR-53 keeps up depends on the hardware (the latency report
  shows it; untested here, its weights are not available offline).

A smaller look-ahead budget (``max_lookahead_s``) drops network future frames; the missing
future is zero-padded exactly as past the end of a file, so output then differs from offline
by design (every frame still independent of how the audio was chunked).

The causal 7 Hz Butterworth adds its own smoothing (group delay ~50 ms at low frequency) but
no waiting; it is the same filter as offline, run forward only with state carried across
chunks (:class:`facekit.coefficients.smoothing.CausalSmoother`).
"""

from .default_animator import DEFAULT_LOOKAHEAD_S, StreamingDefault
from .driver import FrameTiming, iter_stream, run_stream
from .features import (
    PHONE_SETTLE_S,
    STREAMING_FRONTENDS,
    WAV2VEC2_LEFT_S,
    WAV2VEC2_RIGHT_S,
    FeatureStream,
    PhoneFeatures,
    WindowedFeatures,
    feature_stream,
)
from .incremental import MAX_UTTERANCE_S, MIN_UTTERANCE_S, IncrementalPhones
from .loader import load_streaming_animator
from .network_animator import StreamingNetwork
from .protocol import FrameCallback, Frames, StreamingAnimator
from .sources import microphone_blocks, paced_blocks

__all__ = [
    "DEFAULT_LOOKAHEAD_S",
    "MAX_UTTERANCE_S",
    "MIN_UTTERANCE_S",
    "PHONE_SETTLE_S",
    "STREAMING_FRONTENDS",
    "WAV2VEC2_LEFT_S",
    "WAV2VEC2_RIGHT_S",
    "FeatureStream",
    "FrameCallback",
    "FrameTiming",
    "Frames",
    "IncrementalPhones",
    "PhoneFeatures",
    "StreamingAnimator",
    "StreamingDefault",
    "StreamingNetwork",
    "WindowedFeatures",
    "feature_stream",
    "iter_stream",
    "load_streaming_animator",
    "microphone_blocks",
    "paced_blocks",
    "run_stream",
]
