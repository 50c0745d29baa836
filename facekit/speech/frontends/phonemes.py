"""Phoneme front-end: pocketsphinx's bundled US-English acoustic model in allphone mode.

The decoder finds the best phone sequence under the bundled phone language model
(``en-us-phone.lm.bin``) with 10 ms resolution; :meth:`PhonemeFrontend.segments` returns the
timed phones and :meth:`PhonemeFrontend.features` their per-frame one-hot occupancy: the
fraction of each 40 ms frame (centred on its time) that each phone covers, which is the
one-hot track integrated over the frame rather than sampled.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from typing import Any, ClassVar, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ...tolerances import LOG_AMPLITUDE_FLOOR
from ..audio import SPEECH_RATE_HZ, Audio
from .base import FEATURE_RATE_HZ, Frontend, frame_count

#: The 39 ARPAbet phones of CMUdict, the en-us model's phone set.
ARPABET_PHONES: tuple[str, ...] = (
    "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH",
    "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "T", "TH",
    "UH", "UW", "V", "W", "Y", "Z", "ZH",
)  # fmt: skip

#: Feature columns: silence, the ARPAbet phones, then non-speech noise.
PHONE_CLASSES: tuple[str, ...] = ("SIL", *ARPABET_PHONES, "NOISE")

#: The :data:`PHONE_CLASSES` that are not speech: silence and noise (gaps between segments are
#: silence too).
SILENT_PHONES: tuple[str, ...] = ("SIL", "NOISE")

#: Pocketsphinx frame period [s].
SPHINX_FRAME_S = 0.01


class PhonemeSegment(NamedTuple):
    """One timed phone.

    Attributes:
        phoneme: a :data:`PHONE_CLASSES` label.
        start: onset [s].
        end: offset [s], > start.
    """

    phoneme: str
    start: float
    end: float


#: pocketsphinx's alternative-pronunciation suffix of a dictionary word: ``read(2)``.
_ALTERNATIVE = re.compile(r"\(\d+\)$")


def decoder_word(label: str) -> str:
    """A decoder's word label without its alternative-pronunciation suffix (``read(2)`` ->
    ``read``)."""
    return _ALTERNATIVE.sub("", label.strip())


def is_filler(label: str) -> bool:
    """True for a decoder token that is no word or phone: silence and sentence markers
    (``<sil>``, ``<s>``, ``</s>``), bracketed noise (``[NOISE]``) and ``+filler+`` words
    (``+breath+``), an alternative-pronunciation suffix ignored.

    The one test of it, for the aligner's words and pieces
    (:mod:`facekit.speech.alignment`) and for phone labels (:func:`facekit.speech.visemes.arpabet`).
    """
    name = decoder_word(label)
    return name.startswith(("<", "[")) or (name.startswith("+") and name.endswith("+"))


def phone_class(label: str) -> str:
    """Map a decoder label to a :data:`PHONE_CLASSES` entry (fillers -> NOISE)."""
    upper = label.strip().upper()
    if upper in ("SIL", "<SIL>", "<S>", "</S>"):
        return "SIL"
    stripped = upper.rstrip("012")
    if stripped in ARPABET_PHONES:
        return stripped
    return "NOISE"


def occupancy(segments: list[PhonemeSegment], num_frames: int) -> NDArray[np.float32]:
    """(T, len(PHONE_CLASSES)) fraction of each frame window covered by each phone.

    Frame ``k`` integrates ``[k/25 - 20 ms, k/25 + 20 ms)``; time no segment covers counts as
    silence, so every row sums to 1.
    """
    half = 0.5 / FEATURE_RATE_HZ
    out = np.zeros((num_frames, len(PHONE_CLASSES)), np.float32)
    centres = np.arange(num_frames) / FEATURE_RATE_HZ
    lo, hi = centres - half, centres + half
    for seg in segments:
        col = PHONE_CLASSES.index(seg.phoneme)
        first = max(0, int(np.floor((seg.start - half) * FEATURE_RATE_HZ)))
        last = min(num_frames, int(np.ceil((seg.end + half) * FEATURE_RATE_HZ)) + 1)
        if first >= last:
            continue
        overlap = np.minimum(hi[first:last], seg.end) - np.maximum(lo[first:last], seg.start)
        out[first:last, col] += np.clip(overlap, 0.0, None) * FEATURE_RATE_HZ
    covered = out.sum(axis=1)
    out[:, 0] += np.clip(1.0 - covered, 0.0, None)
    return out / out.sum(axis=1, keepdims=True)


class PhonemeFrontend(Frontend):
    """Allphone decoding with pocketsphinx's bundled English model (offline).

    Args:
        beam: HMM beam; pruning beyond it speeds decoding but loses phones on hard audio.
        language_weight: weight of the phone language model against the acoustic score.
        frame_step: search every n-th 10 ms frame (pocketsphinx ``ds``); 2 decodes about 1.3x
            faster at a small cost in phone timing.
    """

    name: ClassVar[str] = "phonemes"
    context_s: ClassVar[float] = 1.0

    def __init__(
        self, beam: float = 1e-20, language_weight: float = 2.0, frame_step: int = 1
    ) -> None:
        if not (0 < beam < 1) or not language_weight > 0:
            raise SpeechError(
                f"beam must lie in (0, 1) and language_weight be > 0, got {beam}, {language_weight}"
            )
        if frame_step not in (1, 2, 3):
            raise SpeechError(
                f"frame_step must be 1, 2 or 3 (10 ms frames searched), got {frame_step}"
            )
        self.beam = float(beam)
        self.language_weight = float(language_weight)
        self.frame_step = int(frame_step)
        self._decoder: Any = None

    @property
    def dim(self) -> int:
        return len(PHONE_CLASSES)

    def config(self) -> dict[str, Any]:
        return {
            "name": self.name, "beam": self.beam, "language_weight": self.language_weight,
            "frame_step": self.frame_step,
        }  # fmt: skip

    def _get_decoder(self) -> Any:
        """The incremental (streaming) decoder, kept across calls: live normalisation."""
        if self._decoder is None:
            self._decoder = self.new_decoder(live=True)
        return self._decoder

    def new_decoder(self, live: bool = False) -> Any:
        """A fresh pocketsphinx decoder (about 0.15 s to build).

        Args:
            live: running cepstral mean normalisation for incremental decoding; otherwise the
                whole utterance's mean (batch), which needs the utterance complete.
        """
        try:
            import pocketsphinx
        except ImportError as error:  # pragma: no cover - a declared dependency
            raise SpeechError(
                "the phonemes front-end needs pocketsphinx (pip install pocketsphinx)"
            ) from error
        root = pocketsphinx.get_model_path()
        hmm = os.path.join(root, "en-us", "en-us")
        phone_lm = os.path.join(root, "en-us", "en-us-phone.lm.bin")
        if not (os.path.isdir(hmm) and os.path.isfile(phone_lm)):
            raise SpeechError(f"pocketsphinx's bundled en-us model is missing under {root}")
        return pocketsphinx.Decoder(
            hmm=hmm, allphone=phone_lm, beam=self.beam, pbeam=self.beam,
            lw=self.language_weight, ds=self.frame_step, cmn="live" if live else "batch",
            loglevel="FATAL",
        )  # fmt: skip

    def segments(self, audio: Audio) -> list[PhonemeSegment]:
        """Timed phones of a 16 kHz recording, consecutive, covering the speech."""
        samples = self._check(audio)
        pcm = (np.clip(samples, -1.0, 1.0) * 32767.0).astype(np.int16)
        # A fresh decoder per call: pocketsphinx carries normalisation state from one
        # utterance to the next, which would make a chunk's phones depend on the chunks before.
        decoder = self.new_decoder()
        decoder.start_utt()
        decoder.process_raw(pcm.tobytes(), full_utt=True)
        decoder.end_utt()
        return gate_silence(segments_from_decoder(decoder), samples)

    def features(self, audio: Audio) -> NDArray[np.float32]:
        return occupancy(self.segments(audio), frame_count(len(audio.samples)))


#: Segments quieter than this (RMS, dB re full scale) are silence whatever the decoder says.
SILENCE_FLOOR_DB = -55.0


def gate_silence(
    segments: list[PhonemeSegment], samples: NDArray[np.float32], floor_db: float = SILENCE_FLOOR_DB
) -> list[PhonemeSegment]:
    """Relabel as SIL the segments whose audio is below ``floor_db`` (the decoder hallucinates
    phones in digital silence and hum)."""
    out = []
    for seg in segments:
        piece = samples[int(seg.start * SPEECH_RATE_HZ) : int(seg.end * SPEECH_RATE_HZ)]
        rms = float(np.sqrt(np.mean(piece.astype(np.float64) ** 2))) if len(piece) else 0.0
        quiet = 20 * np.log10(rms + LOG_AMPLITUDE_FLOOR) < floor_db
        out.append(PhonemeSegment("SIL", seg.start, seg.end) if quiet else seg)
    return out


def segments_from_decoder(decoder: Any) -> list[PhonemeSegment]:
    """The decoder's current best path as :class:`PhonemeSegment` s."""
    out = []
    # seg() is None when the decoder found no path at all (a few samples of audio).
    for seg in decoder.seg() or ():
        start = seg.start_frame * SPHINX_FRAME_S
        end = (seg.end_frame + 1) * SPHINX_FRAME_S
        if end > start:
            out.append(PhonemeSegment(phone_class(seg.word), start, end))
    return out


class _ChunkJob(NamedTuple):
    """One piece of audio to decode and the time range whose segments it owns [s]."""

    samples: NDArray[np.float32]
    offset_s: float
    owned_from_s: float
    owned_to_s: float


def _chunk_jobs(
    blocks: Iterable[NDArray[np.float32]], chunk: int, context: int
) -> Iterator[_ChunkJob]:
    buffer = np.zeros(0, np.float32)
    buffer_start = 0
    owned_from = 0  # first sample whose segments no job owns yet
    total = 0
    rate = float(SPEECH_RATE_HZ)
    for block in blocks:
        block = np.asarray(block, np.float32)
        total += len(block)
        buffer = np.concatenate([buffer, block])
        while buffer_start + len(buffer) >= owned_from + chunk + context:
            first = max(0, owned_from - context)
            stop = owned_from + chunk + context
            yield _ChunkJob(
                buffer[first - buffer_start : stop - buffer_start].copy(), first / rate,
                owned_from / rate, (owned_from + chunk) / rate,
            )  # fmt: skip
            owned_from += chunk
            drop = owned_from - context - buffer_start
            if drop > 0:
                buffer = buffer[drop:]
                buffer_start += drop
    if total == 0:
        raise SpeechError("audio holds no samples")
    if owned_from < total:
        first = max(0, owned_from - context)
        yield _ChunkJob(
            buffer[first - buffer_start :].copy(), first / rate, owned_from / rate, np.inf
        )


def _decode_job(frontend: PhonemeFrontend, job: _ChunkJob) -> list[PhonemeSegment]:
    out = []
    for seg in frontend.segments(Audio(job.samples, SPEECH_RATE_HZ)):
        start, end = seg.start + job.offset_s, seg.end + job.offset_s
        if job.owned_from_s <= (start + end) / 2 < job.owned_to_s:
            out.append(PhonemeSegment(seg.phoneme, start, end))
    return out


_WORKER_FRONTEND: PhonemeFrontend | None = None


def _init_worker(config: dict[str, Any]) -> None:
    global _WORKER_FRONTEND
    _WORKER_FRONTEND = PhonemeFrontend(
        config["beam"], config["language_weight"], config.get("frame_step", 1)
    )


def _decode_in_worker(job: _ChunkJob) -> list[PhonemeSegment]:
    assert _WORKER_FRONTEND is not None
    return _decode_job(_WORKER_FRONTEND, job)


def segments_chunked(
    frontend: PhonemeFrontend,
    blocks: Iterable[NDArray[np.float32]],
    chunk_s: float = 30.0,
    workers: int = 1,
) -> Iterator[PhonemeSegment]:
    """Timed phones of a long recording, decoded chunk by chunk with bounded memory.

    Each chunk is decoded with ``frontend.context_s`` of audio either side; a segment belongs
    to the chunk that holds its midpoint, so none is lost or doubled at a border.

    Args:
        frontend: the phoneme front-end.
        blocks: consecutive 16 kHz mono sample blocks.
        chunk_s: chunk length [s].
        workers: decoder processes; chunks are independent, so ``workers`` of them decode in
            parallel (at most ``2 * workers`` chunks in flight, so memory stays bounded).

    Yields:
        Segments in time order, times from the start of the recording [s].
    """
    chunk = max(1, round(chunk_s * SPEECH_RATE_HZ))
    context = round(frontend.context_s * SPEECH_RATE_HZ)
    jobs = _chunk_jobs(blocks, chunk, context)
    first = next(jobs)
    second = next(jobs, None)
    if workers <= 1 or second is None:  # a short file is not worth starting workers for
        for job in (first, *(() if second is None else (second,))):
            yield from _decode_job(frontend, job)
        for job in jobs:
            yield from _decode_job(frontend, job)
        return
    import itertools
    import multiprocessing
    from collections import deque
    from concurrent.futures import Future, ProcessPoolExecutor

    # fork: no torch is loaded on this path, and workers start in milliseconds.
    context_mp = multiprocessing.get_context("fork")
    with ProcessPoolExecutor(workers, context_mp, _init_worker, (frontend.config(),)) as pool:
        pending: deque[Future[list[PhonemeSegment]]] = deque()
        for job in itertools.chain((first, second), jobs):
            pending.append(pool.submit(_decode_in_worker, job))
            while len(pending) >= 2 * workers:
                yield from pending.popleft().result()
        while pending:
            yield from pending.popleft().result()
