"""The embedded default model: a listening network that hears the articulation, fully offline.

Speech goes through the mel front-end (:mod:`.frontends.mel`, 40 bands, four 10 ms sub-frames
per 25 Hz frame), the causal live normalisation of :mod:`.acoustic` (the voice's and the room's
colour and level cancel), and a small temporal convolution network
(:mod:`.articulation_net`, numpy, ``facekit/data/speech_articulation.npz``) that gives the 51
coefficients directly (opened or closed further by the acoustic cues of :mod:`.opening_cues`:
first formant and loudness above the noise floor, weighted by their reliability and by the
network's own confidence), and the probability that the lips are closed for a bilabial (b, m, p),
which blends in the articulator's closure posture before and again after the 7 Hz smoothing
(:func:`close_lips`), so that closures of 40-120 ms are not washed out. The network was trained (``scripts/train_speech_default.py``) on speech
the project synthesises itself: eSpeak NG voices in 25 languages and Festival's recorded-diphone
and HTS voices, with exact phone timings, augmented with speed, level, tilt, rooms, telephone
band, noise and babble. Its targets are what the embedded viseme articulator
(:mod:`.visemes`, :mod:`.coarticulation`) makes of those exact phones, so it opens and closes
the mouth with every syllable and shapes it by what is said, in any voice and language. No
reference data went into it.

:class:`PhoneArticulator` is the previous default, kept for comparison and for benchmarks:
pocketsphinx's English phones (1-best) driving the same articulator.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Final, Literal, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import NUM_BLENDSHAPES
from ..errors import SpeechError, require_choice
from .acoustic import LOG_FLOOR, NUM_BANDS, LiveNormaliser, voiced
from .articulation_net import ArticulationNet, default_net
from .coarticulation import CoarticulationParams, articulate
from .frontends.base import FEATURE_RATE_HZ, features_chunked, frame_count
from .frontends.mel import DELAY_S, SUBFRAMES, MelFrontend
from .frontends.phonemes import PhonemeFrontend, PhonemeSegment, segments_chunked
from .onsets import PreOnsetParams, open_to_breath, pre_onset_frames
from .opening_cues import OpeningCueParams, OpeningCues
from .visemes import phone_target

#: Name of the embedded model on the command line (``--model default``).
DEFAULT_MODEL_NAME = "default"


class Articulation(NamedTuple):
    """The default model's raw (unsmoothed) 25 Hz frames.

    Attributes:
        values: (T, 51) coefficients in [0, 1], the closure posture blended in
            (:func:`close_lips`).
        closure: (T,) weight of the closure posture in [0, 1] (:func:`closure_weight` of the
            network's probability that the lips are closed for a bilabial); zeros for a network
            without the closure output.
    """

    values: NDArray[np.float64]
    closure: NDArray[np.float64]


#: Closure probability below which the lips are left alone, and from which they close fully:
#: the network's probability is mapped linearly between the two (clipped), so that the small
#: probabilities it gives in noise do not pull every frame a little shut. Chosen by hand,
#: judged on held-out synthetic speech (``benchmarks/bench_speech_default.py`` prints the
#: closure recall and r they give; it does not sweep them), never on the reference clips.
CLOSURE_FLOOR, CLOSURE_FULL = 0.2, 0.6


def closure_weight(probability: NDArray[np.floating]) -> NDArray[np.float64]:
    """(T,) blend weight of the closure posture for (T,) closure probabilities."""
    p = np.asarray(probability, np.float64)
    return np.clip((p - CLOSURE_FLOOR) / (CLOSURE_FULL - CLOSURE_FLOOR), 0.0, 1.0)


def closure_posture() -> NDArray[np.float64]:
    """(51,) the articulator's bilabial target (jaw shut, lips pressed: :mod:`.visemes`)."""
    return phone_target("M")


def close_lips(values: NDArray[np.floating], closure: NDArray[np.floating]) -> NDArray[np.float64]:
    """(T, 51) frames moved towards :func:`closure_posture` by the closure weight.

    Args:
        values: (T, 51) coefficients.
        closure: (T,) weight in [0, 1] (:attr:`Articulation.closure`).
    """
    p = np.asarray(closure, np.float64)[:, None]
    return np.asarray(values, np.float64) * (1.0 - p) + p * closure_posture()


def finish(
    values: NDArray[np.floating], closure: NDArray[np.floating], smoothing: str
) -> NDArray[np.float64]:
    """(T, 51) output coefficients in [0, 1] of raw frames and their closure weights.

    The raw frames are smoothed, then the closure posture is blended in once more
    (:func:`close_lips`), so that the filter does not open a closure of two or three frames,
    then clipped. The one ending of the default model's frames, with or without a transcript.

    Args:
        values: (T, 51) raw coefficients, the closures blended in once
            (:attr:`Articulation.values`).
        closure: (T,) closure weights in [0, 1] (:attr:`Articulation.closure`).
        smoothing: one of :data:`facekit.speech.openroboexp.SMOOTHING`; with ``"none"`` the
            frames are only clipped (their closures are already blended in once).

    Raises:
        SpeechError: frames that are not (T, 51) or weights of another length.
        InvalidChoiceError: an unknown smoothing.
    """
    from .openroboexp import smooth

    raw = np.asarray(values, np.float64)
    weight = np.asarray(closure, np.float64)
    if raw.ndim != 2 or weight.shape != (len(raw),):
        raise SpeechError(
            f"need (T, 51) frames and (T,) closure weights, got {raw.shape} and {weight.shape}"
        )
    smoothed = smooth(raw, smoothing, FEATURE_RATE_HZ)
    if smoothing == "none":
        return np.clip(smoothed, 0.0, 1.0)
    return np.clip(close_lips(smoothed, weight), 0.0, 1.0)


def split_outputs(net: ArticulationNet, out: NDArray[np.float64]) -> Articulation:
    """The network's (T, outputs) frames as an :class:`Articulation`."""
    closure = closure_weight(out[:, NUM_BLENDSHAPES]) if net.has_closure else np.zeros(len(out))
    return Articulation(close_lips(out[:, :NUM_BLENDSHAPES], closure), closure)


#: The pre-onset lead named rather than given, and the default ``pre_onset``: the
#: pre-phonation opening of :class:`PreOnsetParams` with its lead cut to what the network sees
#: ahead (:meth:`PreOnsetParams.within` its future frames): 120 ms for the default network,
#: 40 ms for the low-latency one.
NETWORK_LEAD: Final = "network"

#: What ``pre_onset`` takes: explicit parameters, :data:`NETWORK_LEAD`, or None (no opening).
PreOnset = PreOnsetParams | Literal["network"] | None


def network_pre_onset(net: ArticulationNet, pre_onset: PreOnset) -> PreOnsetParams | None:
    """The pre-phonation opening that ``net``'s frames can carry, stream and file alike.

    Args:
        net: the articulation network.
        pre_onset: :data:`NETWORK_LEAD` (:class:`PreOnsetParams`, its lead cut to the
            network's future frames; None for a network that sees no future frame), explicit
            parameters (their lead must lie within the future frames), or None.

    Returns:
        The parameters in use: explicit ones as given, :data:`NETWORK_LEAD`'s resolved for
        ``net``; None for no opening.

    Raises:
        SpeechError: a lead longer than the network's future frames (a frame could not know of
            the onset when it is emitted), or a value of another type.
        InvalidChoiceError: a string other than :data:`NETWORK_LEAD`.
    """
    if not isinstance(pre_onset, PreOnsetParams | str | None):
        raise SpeechError(
            f"pre_onset must be PreOnsetParams, {NETWORK_LEAD!r} (the lead cut to the "
            f"network's future frames) or None (no opening), got {type(pre_onset).__name__} "
            f"{pre_onset!r}"
        )
    if isinstance(pre_onset, str):
        require_choice("pre-onset opening", pre_onset, (NETWORK_LEAD,))
        return PreOnsetParams().within(net.future_frames)
    if pre_onset is not None and pre_onset.lead_frames > net.future_frames:
        raise SpeechError(
            f"a pre-onset lead of {pre_onset.lead_frames} frames needs as many future frames; "
            f"the network sees {net.future_frames} (lead_s <= "
            f"{net.future_frames / FEATURE_RATE_HZ:g} s)"
        )
    return pre_onset


def default_workers() -> int:
    """Decoder processes: one per available CPU core, at most 4."""
    import os

    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(4, cores))


def network_lookahead_s(net: ArticulationNet) -> float:
    """Audio after a frame's time that the frame depends on, file or stream.

    Args:
        net: the articulation network.

    Returns:
        The look-ahead [s]: the network's future 25 Hz frames and the mel window
        (:data:`.frontends.mel.DELAY_S`, 27.5 ms); 147.5 ms for the default network, 67.5 ms
        for the low-latency one.
    """
    return net.future_frames / FEATURE_RATE_HZ + DELAY_S


def mel_frontend() -> MelFrontend:
    """The default model's mel analysis: :data:`.acoustic.NUM_BANDS` bands, four 10 ms sub-frames
    a 25 Hz frame, floor :data:`.acoustic.LOG_FLOOR` (the one place it is configured: the whole
    file, the stream and the training script use it)."""
    return MelFrontend(NUM_BANDS, LOG_FLOOR)


def log_mel_frames(blocks: Iterable[NDArray[np.float32]]) -> Iterator[NDArray[np.float32]]:
    """(m, 160) log-mel frames of 16 kHz blocks, chunk by chunk: the default model's analysis.

    The mel front-end of :mod:`.frontends.mel` (:data:`.acoustic.NUM_BANDS` bands, four 10 ms
    sub-frames a 25 Hz frame, floor :data:`.acoustic.LOG_FLOOR`), in the chunks of
    :func:`.frontends.base.features_chunked`; what :meth:`DefaultArticulator.raw_frames` reads.
    """
    return features_chunked(mel_frontend(), blocks)


def check_features(net: ArticulationNet) -> None:
    """Refuse a network that does not take the default model's features.

    Raises:
        SpeechError: another feature size than :func:`.acoustic.articulation_features`'.
    """
    if net.input_dim != SUBFRAMES * (NUM_BANDS + 1):
        raise SpeechError(
            f"the articulation network takes {net.input_dim}-d features; the default "
            f"model gives {SUBFRAMES * (NUM_BANDS + 1)}-d"
        )


class NetFrames:
    """Feature frames in, network frames out, chunk by chunk, as soon as their context is in.

    Frame t is emitted once the features of frame ``t + future_frames`` are known; before the
    first and after the last frame the features are repeated, as
    :meth:`ArticulationNet.forward` pads a whole sequence, so the output does not depend on
    how the input was chunked. With the model's ``cues`` the 51 coefficients of each emitted
    frame are opened by the acoustic cues of its audio (:mod:`.opening_cues`, causal, so the
    stream and the whole file still give the same frames). With its pre-onset opening
    (:attr:`DefaultArticulator.pre_onset_params`) the frames in the lead of an onset after a
    pause (:mod:`.onsets`; activity: :func:`.acoustic.voiced`) open to the breath posture: the
    lead lies within the network's future frames, which a frame already waits for, so this too
    is the same in a stream. The one place where the network, its cues and the pre-onset
    opening are put together, for the whole file (:meth:`DefaultArticulator.raw_frames`) and
    for the stream (:class:`~facekit.speech.stream.articulator.StreamingArticulator`); the
    configuration is the model's, validated and resolved there (:func:`network_pre_onset`).

    Args:
        model: the default model's configuration (usually through
            :meth:`DefaultArticulator.frames`).

    Attributes:
        net: the model's network.
        cues: the model's acoustic cues (fresh state for this recording); None without.
        pre_onset: the pre-onset opening in use (:attr:`DefaultArticulator.pre_onset_params`);
            None without.
    """

    def __init__(self, model: DefaultArticulator) -> None:
        self.net = model.net
        self.cues = None if model.cues is None else OpeningCues(model.cues)
        self.pre_onset = model.pre_onset_params
        self._normalise = LiveNormaliser()
        # The normalised features of the frames still needed: the network's past frames before
        # the next frame to emit, and the pre-onset opening's shortest pause (its onsets are
        # read from these same features, :func:`.acoustic.voiced`); the first frame is repeated
        # as the past before it.
        self._buffer = np.zeros((0, self.net.input_dim), np.float32)
        self._buffer_start = -self.net.past_frames  # frame index of _buffer[0]
        pause = 0 if self.pre_onset is None else self.pre_onset.pause_frames
        self._history = max(self.net.past_frames, pause)  # frames kept before the next one
        self._emitted = 0
        self._finished = False

    def push(self, log_mel: NDArray[np.floating]) -> NDArray[np.float64]:
        """(n, outputs) network frames made ready by (m, 160) more log-mel frames.

        Raises:
            SpeechError: frames pushed after :meth:`finish`.
        """
        if self._finished:
            raise SpeechError("NetFrames.push after finish: the recording has ended")
        if len(log_mel) == 0:
            return np.zeros((0, len(self.net.output_names)))
        if self.cues is not None:
            self.cues.push(log_mel)
        feats = self._normalise(log_mel)
        if len(self._buffer) == 0:  # the first frames: repeat the first as the past
            feats = np.concatenate([np.repeat(feats[:1], self.net.past_frames, 0), feats])
        self._buffer = np.concatenate([self._buffer, feats])
        return self._run(self._buffer_start + len(self._buffer) - self.net.future_frames)

    def finish(self) -> NDArray[np.float64]:
        """The frames left, the last input frame repeated as the future; nothing when called again."""
        if self._finished or len(self._buffer) == 0:
            self._finished = True
            return np.zeros((0, len(self.net.output_names)))
        self._finished = True
        stop = self._buffer_start + len(self._buffer)
        self._buffer = np.concatenate(
            [self._buffer, np.repeat(self._buffer[-1:], self.net.future_frames, 0)]
        )
        return self._run(stop)

    def _run(self, stop: int) -> NDArray[np.float64]:
        if stop <= self._emitted:
            return np.zeros((0, len(self.net.output_names)))
        lo = self._emitted - self.net.past_frames - self._buffer_start
        hi = stop + self.net.future_frames - self._buffer_start
        out = self.net.forward(self._buffer[lo:hi], pad=False)
        if self.cues is not None:
            out[:, :NUM_BLENDSHAPES] = self.cues.apply(out[:, :NUM_BLENDSHAPES])
        if self.pre_onset is not None:
            # Every onset within the lead of these frames is known (lead <= future frames),
            # and the window reaches back a whole shortest pause before the first of them
            # (not into the repeated first frame: before it the activity is unknown).
            first = max(0, self._emitted - self.pre_onset.pause_frames)
            active = voiced(self._buffer[first - self._buffer_start :])
            marked = pre_onset_frames(active, self.pre_onset)
            lo = self._emitted - first
            out[:, :NUM_BLENDSHAPES] = open_to_breath(
                out[:, :NUM_BLENDSHAPES], marked[lo : lo + len(out)]
            )
        self._emitted = stop
        keep = self._emitted - self._history - self._buffer_start
        if keep > 0:
            self._buffer = self._buffer[keep:]
            self._buffer_start += keep
        return out


@dataclass(frozen=True)
class DefaultArticulator:
    """Audio -> raw (unsmoothed) 25 Hz coefficients through the articulation network.

    The one configuration of the default model, for the whole file and for the stream
    (:class:`~facekit.speech.stream.articulator.StreamingArticulator` holds one).

    Attributes:
        net: the network; the shipped one of the default latency by default
            (:func:`.articulation_net.shipped_net` ``("low")`` for live use).
        cues: how the acoustic cues open the network's frames (:mod:`.opening_cues`); None
            leaves the network's frames as they are.
        pre_onset: the pre-phonation opening before onsets after a pause (:mod:`.onsets`), as
            given: by default :data:`NETWORK_LEAD` (:class:`PreOnsetParams` with the lead cut
            to the network's future frames, resolved for whatever ``net`` is:
            :attr:`pre_onset_params`); explicit parameters with a longer lead are refused; None
            leaves the pauses as the network gives them.

    Raises:
        SpeechError: a network that does not take the default model's features
            (:func:`check_features`), a pre-onset lead longer than its future frames or a
            ``pre_onset`` of another type (:func:`network_pre_onset`).
        InvalidChoiceError: a ``pre_onset`` string other than :data:`NETWORK_LEAD`.
    """

    net: ArticulationNet = field(default_factory=default_net)
    cues: OpeningCueParams | None = field(default_factory=OpeningCueParams)
    pre_onset: PreOnset = NETWORK_LEAD

    def __post_init__(self) -> None:
        check_features(self.net)
        network_pre_onset(self.net, self.pre_onset)  # refused now, not at the first frame

    @property
    def pre_onset_params(self) -> PreOnsetParams | None:
        """The pre-onset opening in use with :attr:`net` (:func:`network_pre_onset`)."""
        return network_pre_onset(self.net, self.pre_onset)

    def frames(self) -> NetFrames:
        """A fresh :class:`NetFrames` of this configuration, for one recording or stream."""
        return NetFrames(self)

    @property
    def lookahead_s(self) -> float:
        """Audio after a frame's time that the frame depends on [s] (:func:`network_lookahead_s`)."""
        return network_lookahead_s(self.net)

    def raw_frames(self, blocks: Iterable[NDArray[np.float32]]) -> Iterator[NDArray[np.float64]]:
        """(n, outputs) network frames (:attr:`ArticulationNet.output_names`) of a recording
        given as 16 kHz blocks."""
        return self.mel_raw_frames(log_mel_frames(blocks))

    def mel_raw_frames(
        self, log_mel: Iterable[NDArray[np.floating]]
    ) -> Iterator[NDArray[np.float64]]:
        """(n, outputs) network frames of a recording's (m, 160) log-mel frames
        (:func:`log_mel_frames`) given chunk by chunk: :meth:`raw_frames` of its audio."""
        frames = self.frames()
        for chunk in log_mel:
            out = frames.push(chunk)
            if len(out):
                yield out
        out = frames.finish()
        if len(out):
            yield out

    def articulation(self, blocks: Iterable[NDArray[np.float32]]) -> Articulation:
        """The raw frames and closure probabilities of a recording given as 16 kHz blocks."""
        return self.mel_articulation(log_mel_frames(blocks))

    def mel_articulation(self, log_mel: Iterable[NDArray[np.floating]]) -> Articulation:
        """:meth:`articulation` of a recording's log-mel frames (:func:`log_mel_frames`), so
        that one analysis serves several configurations."""
        parts = list(self.mel_raw_frames(log_mel))
        out = np.concatenate(parts) if parts else np.zeros((0, len(self.net.output_names)))
        return split_outputs(self.net, out)

    def coefficients(self, blocks: Iterable[NDArray[np.float32]]) -> NDArray[np.float64]:
        """(T, 51) raw coefficients for a whole recording given as 16 kHz blocks."""
        return self.articulation(blocks).values

    def animate(self, blocks: Iterable[NDArray[np.float32]], smoothing: str) -> NDArray[np.float64]:
        """(T, 51) coefficients in [0, 1]: the raw frames smoothed, then the lips closed again.

        Args:
            blocks: 16 kHz mono blocks.
            smoothing: one of :data:`facekit.speech.openroboexp.SMOOTHING`; after any smoothing
                the closure posture is blended in once more (:func:`close_lips`), so that the
                filter does not open a closure of two or three frames.
        """
        raw = self.articulation(blocks)
        return finish(raw.values, raw.closure, smoothing)


@dataclass
class PhoneArticulator:
    """The previous default: pocketsphinx's 1-best English phones -> coarticulated visemes.

    Attributes:
        params: the coarticulation timing.
        frontend: the phone recogniser; it searches every second 10 ms frame, which decodes
            about 1.3x faster for -0.01 of mouth correlation on the tuning clip.
        workers: decoder processes for long recordings (phone decoding is the bottleneck
            and 30 s chunks are independent); 1 decodes in this process.
    """

    params: CoarticulationParams = field(default_factory=CoarticulationParams)
    frontend: PhonemeFrontend = field(default_factory=lambda: PhonemeFrontend(frame_step=2))
    workers: int = field(default_factory=lambda: default_workers())

    @property
    def lookahead_s(self) -> float:
        """How far ahead of a frame the articulator looks: a phone's dominance reach [s]."""
        return self.params.reach_s + self.params.anticipation_s

    def segments(self, blocks: Iterable[NDArray[np.float32]]) -> Iterator[PhonemeSegment]:
        """Timed phones of 16 kHz blocks, chunked."""
        return segments_chunked(self.frontend, blocks, workers=self.workers)

    def coefficients_from_segments(
        self, segments: list[PhonemeSegment], num_frames: int
    ) -> NDArray[np.float64]:
        """(T, 51) raw coefficients for timed phones."""
        return articulate(segments, num_frames, self.params)

    def coefficients(self, blocks: Iterable[NDArray[np.float32]]) -> NDArray[np.float64]:
        """(T, 51) raw coefficients for a whole recording given as 16 kHz blocks.

        Segments are few (about 10 per second), so only they are kept in memory; the
        coefficients are articulated in 60 s spans.
        """
        total = 0

        def counted() -> Iterator[NDArray[np.float32]]:
            nonlocal total
            for block in blocks:
                total += len(block)
                yield block

        segments = list(self.segments(counted()))
        frames = frame_count(total)
        span = int(60 * FEATURE_RATE_HZ)
        reach = self.lookahead_s + 1.0
        out = np.empty((frames, 51))
        for first in range(0, frames, span):
            stop = min(frames, first + span)
            t0, t1 = first / FEATURE_RATE_HZ - reach, stop / FEATURE_RATE_HZ + reach
            near = [s for s in segments if s.end > t0 and s.start < t1]
            out[first:stop] = articulate(
                near, stop - first, self.params, start_s=first / FEATURE_RATE_HZ
            )
        return out
