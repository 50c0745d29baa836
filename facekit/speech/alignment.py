"""Forced alignment: a transcript and its recording -> timed ARPAbet phones.

Pocketsphinx's bundled US-English acoustic model aligns the words of the transcript to the
audio in two passes: a word-level pass over a linear grammar of the transcript (optional
silence between words, alternative pronunciations of the bundled ``cmudict-en-us.dict``),
then a phone/state-level pass inside those word boundaries. The timed phones are the same
:class:`~facekit.speech.frontends.phonemes.PhonemeSegment` s that TTS phoneme timings give, so
they drive the articulator exactly as ``--phonemes`` does
(:func:`facekit.speech.phoneme_timings.timings_coefficients`).

Text normalisation is deliberately small: case is folded, punctuation around words is dropped,
hyphenated words are split when the joined form is not in the dictionary. Pocketsphinx has no
grapheme-to-phoneme model: a word missing from the dictionary (names, numbers written as
digits, typos) gets a guessed pronunciation (:mod:`facekit.speech.pronunciation`), listed in
:attr:`TranscriptAlignment.guessed`; ``pronunciations={"facekit": "F EY S K IH T"}`` (on the
command line ``--pronounce facekit="F EY S K IH T"``) gives one instead.

Every word carries its acoustic fit and a confidence (:func:`word_confidences`), and
:func:`animate_transcript` (the ``--text`` pipeline) hands the spans whose words do not fit
the audio to the acoustic default model, so that a transcript that does not match the speech
degrades to the default model and says so, instead of moving the lips to words not said.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import AlignmentError, SpeechError
from ..tolerances import LOG_AMPLITUDE_FLOOR, TIME_SLACK_S
from .audio import SPEECH_RATE_HZ, Audio
from .coarticulation import CoarticulationParams
from .frontends.base import FEATURE_RATE_HZ, frame_count
from .frontends.phonemes import (
    ARPABET_PHONES,
    SILENCE_FLOOR_DB,
    SPHINX_FRAME_S,
    PhonemeSegment,
    decoder_word,
    is_filler,
    phone_class,
)
from .phoneme_timings import timings_coefficients

#: Longest recording aligned [s]: the phone pass runs on pieces of at most :data:`PIECE_S`,
#: but the word pass keeps a backtrace per 10 ms frame for the whole utterance, so longer
#: audio should be split with its transcript.
MAX_ALIGN_S = 20 * 60.0

#: Fewest 10 ms frames a phone occupies (the acoustic model's HMMs have three emitting states).
MIN_PHONE_FRAMES = 3

_WORD_EDGE = re.compile(r"^[^\w']+|[^\w']+$")


class AlignedWord(NamedTuple):
    """One transcript word in time.

    Attributes:
        word: the word as aligned (dictionary spelling, lower case).
        start: onset [s].
        end: offset [s], > start.
        score: goodness of fit, the aligned path's mean acoustic log-likelihood per 10 ms
            below the best-scoring model state of each frame (pocketsphinx's per-frame
            normalisation) [nats per 10 ms]; small where the audio says this word.
        confidence: 0..1 from ``score`` (:func:`word_confidences`): 1 fits as well as
            correctly transcribed speech does, 0 as badly as a word that is not said.
        guessed: the pronunciation came from :func:`~facekit.speech.pronunciation.guess_pronunciation`,
            not the dictionary.
    """

    word: str
    start: float
    end: float
    score: float = 0.0
    confidence: float = 1.0
    guessed: bool = False


class TranscriptAlignment(NamedTuple):
    """Result of :func:`align_transcript`.

    Attributes:
        words: the transcript's words in time order (silences left out).
        phones: consecutive timed phones covering the whole recording, ``SIL`` between words
            (:data:`~facekit.speech.frontends.phonemes.PHONE_CLASSES` labels).
        duration_s: length of the recording [s].
        frame_rate_hz: analysis rate the alignment succeeded at (100, or 200 for speech too
            fast for three 10 ms frames per phone) [Hz].
    """

    words: list[AlignedWord]
    phones: list[PhonemeSegment]
    duration_s: float
    frame_rate_hz: float = 100.0

    @property
    def confidence(self) -> float:
        """Mean word confidence (0 with no words): about the share of words that fit.

        Not weighted by duration: a word that is not said is squeezed into a few frames.
        """
        if not self.words:
            return 0.0
        return float(np.mean([w.confidence for w in self.words]))

    @property
    def guessed(self) -> list[str]:
        """Words whose pronunciation was guessed (not in the dictionary), once each."""
        return list(dict.fromkeys(w.word for w in self.words if w.guessed))


def load_transcript(path: str | Path) -> str:
    """Read a UTF-8 transcript file.

    Raises:
        SpeechError: missing or unreadable file.
    """
    file = Path(path)
    try:
        return file.read_text(encoding="utf-8")
    except FileNotFoundError as error:
        raise SpeechError(f"transcript file {file} does not exist") from error
    except (OSError, UnicodeDecodeError) as error:
        raise SpeechError(f"cannot read transcript {file} as UTF-8 text ({error})") from error


def transcript_words(text: str) -> list[str]:
    """Lower-case words of a transcript, punctuation around them dropped (apostrophes kept)."""
    words = []
    for token in text.lower().split():
        word = _WORD_EDGE.sub("", token)
        if word:
            words.append(word)
    return words


def parse_pronunciation(item: str) -> tuple[str, str]:
    """``WORD=PH ON ES`` (ARPAbet, stress digits allowed) -> (word, phones).

    Raises:
        SpeechError: no ``=``, an empty side, or a phone that is not ARPAbet.
    """
    word, sep, phones = item.partition("=")
    word, phones = word.strip().lower(), phones.strip().strip("\"'")
    if not sep or not word or not phones:
        raise SpeechError(f'pronunciation {item!r} must read WORD="PH ON ES" (ARPAbet)')
    return word, _check_phones(word, phones)


def _check_phones(word: str, phones: str) -> str:
    out = []
    for phone in phones.split():
        label = phone.upper().rstrip("012")
        if label not in ARPABET_PHONES:
            raise SpeechError(
                f"pronunciation of {word!r}: {phone!r} is not an ARPAbet phone "
                f"({', '.join(ARPABET_PHONES)})"
            )
        out.append(label)
    return " ".join(out)


#: Per-frame fit (:attr:`AlignedWord.score`) at which a word's confidence is 1 and 0 on its
#: own, per analysis rate [nats per 10 ms]. Pocketsphinx normalises each frame by its best
#: state, so a word the audio says costs little below that best, a word forced onto other
#: sounds several times more. On held-out synthetic English aligned in the first attempt
#: (100 Hz, 1e-48 beam) correct words have a 90th percentile of 2.5 and words substituted
#: into the transcript a median of 2.6 and a 90th percentile of 10 (the words around them
#: included); at 200 Hz, 13.4 for correct words (one-off measurements made while setting the
#: limits; the benchmark does not print them). Voices that only the later attempts align
#: (fast or unusual, TTS) fit worse throughout: there most words fall below 1 and the
#: default model takes a larger share, which is the behaviour wanted where the aligner
#: is unsure (``benchmarks/bench_speech_alignment.py`` prints the shares).
SCORE_LIMITS: dict[float, tuple[float, float]] = {100.0: (2.5, 6.0), 200.0: (13.5, 20.0)}

#: A word's fit relative to the utterance's typical fit at which its confidence is 1 and 0
#: (:func:`word_confidences`). The first is the 90th percentile of that ratio for the words of
#: correct held-out transcripts; a word that is not said costs two to ten times the typical
#: (one-off measurements, as for :data:`SCORE_LIMITS`).
RATIO_LIMITS = (1.75, 3.0)

#: Pocketsphinx's log base and the shift of its acoustic scores: score units -> nats.
_LOG_BASE = 1.0001
_SCORE_SHIFT = 10


def word_confidences(scores: Sequence[float], frame_rate_hz: float = 100.0) -> list[float]:
    """0..1 confidence of each word of an utterance from its per-frame fit.

    The lower of two judgements: the fit itself against :data:`SCORE_LIMITS` (a transcript
    that is wrong throughout fits badly everywhere), and the fit against the utterance's own
    median fit (:data:`RATIO_LIMITS`; speakers, voices and recordings differ in how well any
    word fits, and a word that is not said stands out from its neighbours).
    """
    if not scores:
        return []
    fit = np.asarray(scores, np.float64)
    good, bad = SCORE_LIMITS[frame_rate_hz]
    absolute = np.clip((bad - fit) / (bad - good), 0.0, 1.0)
    low, high = RATIO_LIMITS
    ratio = fit / max(float(np.median(fit)), 1e-9)
    relative = np.clip((high - ratio) / (high - low), 0.0, 1.0)
    return [float(c) for c in np.minimum(absolute, relative)]


#: Decoding attempts in order: (frame rate [Hz], beam). The first uses the aligner's beam;
#: the second keeps every path (a narrow beam loses the grammar's end on unusual voices,
#: fast speech and TTS); the last analyses at 200 Hz: the en-us HMMs have three emitting
#: states without skips, so a phone needs three frames, 30 ms at 100 Hz and 15 ms at 200 Hz
#: (same 25.6 ms window). At 200 Hz the model is off its training rate and less precise
#: (``benchmarks/bench_speech_alignment.py`` prints the boundary error per rate).
DECODE_PLANS: tuple[tuple[float, float], ...] = ((100.0, 1e-48), (100.0, 1e-300), (200.0, 1e-80))


class ForcedAligner:
    """Pocketsphinx forced alignment with the bundled en-us model and dictionary.

    Args:
        pronunciations: extra or replacement dictionary entries, word -> ARPAbet phones.
        beam: pruning beam of the first attempt (see :data:`DECODE_PLANS`); wider (smaller)
            keeps hard audio aligned at some cost in speed.
    """

    def __init__(self, pronunciations: Mapping[str, str] | None = None, beam: float = 1e-48):
        if not 0 < beam < 1:
            raise SpeechError(f"beam must lie in (0, 1), got {beam}")
        self.beam = float(beam)
        self.pronunciations = {
            w.lower(): _check_phones(w, p) for w, p in (pronunciations or {}).items()
        }
        self._decoders: dict[tuple[float, float], Any] = {}
        self._guessed: dict[str, str] = {}

    def _plans(self) -> tuple[tuple[float, float], ...]:
        return ((DECODE_PLANS[0][0], self.beam), *DECODE_PLANS[1:])

    def _get_decoder(self, frame_rate_hz: float = 100.0, beam: float | None = None) -> Any:
        beam = self.beam if beam is None else beam
        if (frame_rate_hz, beam) not in self._decoders:
            import pocketsphinx

            root = pocketsphinx.get_model_path()
            hmm = os.path.join(root, "en-us", "en-us")
            dictionary = os.path.join(root, "en-us", "cmudict-en-us.dict")
            if not (os.path.isdir(hmm) and os.path.isfile(dictionary)):
                raise SpeechError(f"pocketsphinx's bundled en-us model is missing under {root}")
            # bestpath off: a lattice best path can give a phone fewer frames than its HMM
            # has states, which makes the second (phone) pass fail (pocketsphinx #339, #500).
            decoder = pocketsphinx.Decoder(
                hmm=hmm, dict=dictionary, lm=None, bestpath=False, beam=beam,
                wbeam=beam, pbeam=beam, loglevel="FATAL", frate=int(frame_rate_hz),
            )  # fmt: skip
            for word, phones in {**self._guessed, **self.pronunciations}.items():
                decoder.add_word(word, phones, True)
            self._decoders[frame_rate_hz, beam] = decoder
        return self._decoders[frame_rate_hz, beam]

    def dictionary_words(self, text: str) -> list[str]:
        """The transcript as dictionary words; missing ones get a guessed pronunciation.

        A word the dictionary lacks is first split at hyphens when every part is known, then
        given :func:`~facekit.speech.pronunciation.guess_pronunciation` (numbers read out,
        acronyms spelt, compounds cut into dictionary words, letter-to-sound rules);
        :attr:`TranscriptAlignment.guessed` lists them.

        Raises:
            SpeechError: an empty transcript.
        """
        from .pronunciation import guess_pronunciation

        decoder = self._get_decoder()
        words: list[str] = []
        for word in transcript_words(text):
            if decoder.lookup_word(word) is not None:
                words.append(word)
                continue
            parts = [p for p in re.split(r"[-_]", word) if p]
            if len(parts) > 1 and all(decoder.lookup_word(p) is not None for p in parts):
                words.extend(parts)
                continue
            try:
                phones = guess_pronunciation(word, decoder.lookup_word)
            except SpeechError:
                continue  # nothing to say in it (a lone symbol): not a word to align
            self._guessed[word] = phones
            for other in self._decoders.values():
                other.add_word(word, phones, True)
            words.append(word)
        if not words:
            raise SpeechError("the transcript holds no words to align")
        return words

    def align(self, audio: Audio, text: str) -> TranscriptAlignment:
        """Align a transcript to a 16 kHz recording.

        Args:
            audio: the speech, 16 kHz mono.
            text: what is said in it.

        Returns:
            The timed words (with their fit and confidence) and phones.

        Raises:
            SpeechError: wrong rate, empty, silent or too long audio; a transcript that is
                empty or too long for the audio.
            AlignmentError: alignment failure at every frame rate (the words do not fit).
        """
        if audio.rate_hz != SPEECH_RATE_HZ:
            raise SpeechError(f"alignment needs {SPEECH_RATE_HZ} Hz audio, got {audio.rate_hz}")
        samples = audio.samples
        if len(samples) == 0:
            raise SpeechError("audio holds no samples")
        words = self.dictionary_words(text)
        if audio.duration_s > MAX_ALIGN_S:
            raise SpeechError(
                f"{audio.duration_s:.0f} s of audio is longer than the {MAX_ALIGN_S:.0f} s "
                "aligned in one piece; split the recording and its transcript"
            )
        rms = float(np.sqrt(np.mean(samples.astype(np.float64) ** 2)))
        if 20 * np.log10(rms + LOG_AMPLITUDE_FLOOR) < SILENCE_FLOOR_DB:
            raise SpeechError(
                f"the audio is silent (below {SILENCE_FLOOR_DB:.0f} dBFS): there is no speech "
                "to align the transcript to"
            )
        decoder = self._get_decoder()
        num_phones = sum(len(decoder.lookup_word(w).split()) for w in words)
        fastest = max(rate for rate, _ in self._plans())
        frames = audio.duration_s * fastest
        if num_phones * MIN_PHONE_FRAMES > frames:
            raise SpeechError(
                f"{audio.duration_s:.2f} s of audio is too short for {len(words)} words "
                f"({num_phones} phones need at least "
                f"{num_phones * MIN_PHONE_FRAMES * 1000 / fastest:.0f} ms); "
                "does the transcript belong to this recording?"
            )
        pcm = (np.clip(samples, -1.0, 1.0) * 32767.0).astype(np.int16).tobytes()
        failure = ""
        for rate, beam in self._plans():
            decoder = self._get_decoder(rate, beam)
            try:
                decoder.set_align_text(" ".join(words))
                _decode(decoder, pcm)
                if decoder.hyp() is None:
                    raise RuntimeError("no word alignment")
                spans = _chunks([(seg.word, seg.start_frame, seg.end_frame + 1)
                                 for seg in decoder.seg()], rate)  # fmt: skip
                phones: list[PhonemeSegment] = []
                aligned: list[AlignedWord] = []
                for first, stop, chunk_words in spans:
                    size = _frame_bytes(rate)
                    piece = pcm[first * size : None if stop is None else stop * size]
                    if len(spans) > 1:  # each piece its own utterance: bounded memory
                        decoder.set_align_text(" ".join(chunk_words))
                        _decode(decoder, piece)
                        if decoder.hyp() is None:
                            raise RuntimeError("no word alignment of a piece")
                    decoder.set_alignment()
                    _decode(decoder, piece)
                    alignment = decoder.get_alignment()
                    phones += _phones(alignment, rate, first)
                    aligned += _words(alignment, rate, set(self._guessed), first)
            except (RuntimeError, TypeError) as error:  # pocketsphinx signals failure so
                failure = str(error)
                continue
            if phones:
                confidences = word_confidences([w.score for w in aligned], rate)
                aligned = [
                    w._replace(confidence=c) for w, c in zip(aligned, confidences, strict=True)
                ]
                return TranscriptAlignment(
                    aligned, _fill_silence(phones, audio.duration_s), audio.duration_s, rate
                )
            failure = "alignment produced no phones"
        raise AlignmentError(
            f"could not align the {len(words)}-word transcript to {audio.duration_s:.1f} s "
            f"of audio ({failure}); check that the transcript is what is said, in English"
        )


def _decode(decoder: Any, pcm: bytes) -> None:
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()


#: Longest piece of a recording given to the phone/state pass at once [s]: that pass keeps a
#: backtrace of every state for every frame (about 5 MB per second of audio), so a long
#: recording is cut in the middle of its pauses, found by the word pass, into pieces of at
#: most this much (a piece without a pause inside stays whole).
PIECE_S = 30.0

#: A pause at least this long may cut a recording into pieces [s].
CUT_PAUSE_S = 0.2


def _frame_bytes(rate_hz: float) -> int:
    """Bytes of 16-bit audio per analysis frame."""
    return 2 * round(SPEECH_RATE_HZ / rate_hz)


def _chunks(
    segments: list[tuple[str, int, int]], rate_hz: float
) -> list[tuple[int, int | None, list[str]]]:
    """(first frame, stop frame or None for the end, words) of the pieces of a recording.

    Args:
        segments: the word pass's (word, first frame, stop frame), silences and fillers too.
        rate_hz: frames per second.
    """
    limit, pause = PIECE_S * rate_hz, CUT_PAUSE_S * rate_hz
    pieces: list[tuple[int, int | None, list[str]]] = []
    first = 0
    current: list[str] = []
    last_cut: tuple[int, int] | None = None  # (frame, words before it) of the latest pause
    for name, a, b in segments:
        if is_filler(name):
            if b - a >= pause and current:
                last_cut = ((a + b) // 2, len(current))
            continue
        if b - first > limit and last_cut is not None:  # this word would overfill the piece
            cut, count = last_cut
            pieces.append((first, cut, current[:count]))
            first, current, last_cut = cut, current[count:], None
        current.append(decoder_word(name))
    pieces.append((first, None, current))
    return pieces


def _span(entry: Any, rate_hz: float, offset: int = 0) -> tuple[float, float]:
    # Frame counts over the frame rate, rounded so that times print as the milliseconds
    # they are.
    start = entry.start + offset
    return round(start / rate_hz, 4), round((start + entry.duration) / rate_hz, 4)


def _phones(alignment: Any, rate_hz: float, offset: int = 0) -> list[PhonemeSegment]:
    out = []
    for phone in alignment.phones():
        start, end = _span(phone, rate_hz, offset)
        if end > start:
            out.append(PhonemeSegment(phone_class(phone.name), start, end))
    return out


def _fit(entry: Any, rate_hz: float) -> float:
    """Per-10-ms acoustic cost of an aligned entry below each frame's best state [nats]."""
    nats = -entry.score * (1 << _SCORE_SHIFT) * np.log(_LOG_BASE)
    return float(nats / max(entry.duration, 1) * rate_hz * SPHINX_FRAME_S)


def _words(alignment: Any, rate_hz: float, guessed: set[str], offset: int = 0) -> list[AlignedWord]:
    """The aligned words (confidence still 1: :func:`word_confidences` sets it)."""
    out = []
    for word in alignment.words():
        name = decoder_word(word.name)
        start, end = _span(word, rate_hz, offset)
        if end > start and not is_filler(name):
            out.append(AlignedWord(name, start, end, _fit(word, rate_hz), 1.0, name in guessed))
    return out


def _fill_silence(phones: list[PhonemeSegment], duration_s: float) -> list[PhonemeSegment]:
    """Time-ordered phones with gaps and the ends of the recording marked SIL."""
    out: list[PhonemeSegment] = []
    cursor = 0.0
    for seg in sorted(phones, key=lambda s: s.start):
        if seg.start > cursor + TIME_SLACK_S:
            out.append(PhonemeSegment("SIL", cursor, seg.start))
        start = max(seg.start, cursor)
        end = min(seg.end, duration_s)
        if end > start:
            out.append(PhonemeSegment(seg.phoneme, start, end))
            cursor = end
    if duration_s > cursor + TIME_SLACK_S:
        out.append(PhonemeSegment("SIL", cursor, duration_s))
    merged: list[PhonemeSegment] = []
    for seg in out:  # one SIL per pause, however the aligner split it
        if merged and seg.phoneme == "SIL" == merged[-1].phoneme:
            merged[-1] = PhonemeSegment("SIL", merged[-1].start, seg.end)
        else:
            merged.append(seg)
    return merged


def alignment_coefficients(
    alignment: TranscriptAlignment, params: CoarticulationParams | None = None
) -> NDArray[np.float64]:
    """(T, 51) raw (unsmoothed) 25 Hz coefficients of an alignment, T frames of its recording.

    The phones go through :func:`~facekit.speech.phoneme_timings.timings_coefficients`, the
    path of TTS phoneme timings, cut to the recording's frame count.
    """
    frames = frame_count(round(alignment.duration_s * SPEECH_RATE_HZ))
    # the timings end before the audio: rest until it does
    return _fit_length(timings_coefficients(alignment.phones, params), frames)


def confidence_track(alignment: TranscriptAlignment, num_frames: int) -> NDArray[np.float64]:
    """(T,) 0..1 trust in the alignment at each 25 Hz frame.

    A frame inside a word takes the word's confidence; a pause takes the lower confidence of
    the words either side (a pause is only where the aligner put it if its neighbours are
    right). The track is smoothed over 120 ms so that a hand-over is not a jump.
    """
    times = np.arange(num_frames) / FEATURE_RATE_HZ
    track = np.full(num_frames, np.nan)
    words = alignment.words
    for word in words:
        track[(times >= word.start) & (times < word.end)] = word.confidence
    if not words:
        return np.zeros(num_frames)
    starts = np.array([w.start for w in words])
    gaps = np.flatnonzero(np.isnan(track))
    after = np.searchsorted(starts, times[gaps])
    before_conf = np.array([words[max(i - 1, 0)].confidence for i in after])
    after_conf = np.array([words[min(i, len(words) - 1)].confidence for i in after])
    track[gaps] = np.minimum(before_conf, after_conf)
    width = max(1, round(0.12 * FEATURE_RATE_HZ))
    kernel = np.ones(width) / width
    padded = np.pad(track, (width // 2, width - 1 - width // 2), mode="edge")
    return np.asarray(np.convolve(padded, kernel, mode="valid"))


def blend_with_acoustic(
    aligned: NDArray[np.floating],
    acoustic: NDArray[np.floating],
    alignment: TranscriptAlignment,
) -> NDArray[np.float64]:
    """(T, 51) the aligned articulation where the transcript fits, the acoustic model elsewhere.

    Args:
        aligned: (T, 51) raw coefficients of the alignment (:func:`alignment_coefficients`).
        acoustic: (T', 51) raw coefficients of the same audio from a model that listens
            (the default model); the two are made one length (the last frame repeated).
        alignment: the alignment whose word confidences weigh the two.

    Returns:
        (T, 51) raw coefficients: ``w * aligned + (1 - w) * acoustic`` with ``w`` the
        :func:`confidence_track`.
    """
    a = np.asarray(aligned, np.float64)
    b = np.asarray(acoustic, np.float64)
    if a.ndim != 2 or b.ndim != 2 or a.shape[1] != b.shape[1]:
        raise SpeechError(f"need two (T, 51) coefficient arrays, got {a.shape} and {b.shape}")
    weight = confidence_track(alignment, len(a))[:, None]
    return np.asarray(weight * a + (1.0 - weight) * _fit_length(b, len(a)))


#: Word confidence below which a word is counted as not fitting the audio.
LOW_CONFIDENCE = 0.5

#: Share of the speech time in such words from which the summary warns (a few short
#: function words fit loosely in any correct transcript).
WARN_SHARE = 0.1


def alignment_summary(alignment: TranscriptAlignment) -> str:
    """What the alignment found, for the user: words, speech time, confidence, guesses."""
    covered = sum(w.end - w.start for w in alignment.words)
    lines = [
        f"aligned {len(alignment.words)} words, {len(alignment.phones)} phones "
        f"({covered:.1f} of {alignment.duration_s:.1f} s is speech, analysed at "
        f"{alignment.frame_rate_hz:.0f} Hz); confidence {alignment.confidence:.2f}"
    ]
    if alignment.guessed:
        lines.append(
            'pronunciation guessed (not in the dictionary; --pronounce WORD="PH ON ES" sets '
            "one): " + ", ".join(alignment.guessed)
        )
    low = [w for w in alignment.words if w.confidence < LOW_CONFIDENCE]
    share = sum(w.end - w.start for w in low) / max(covered, 1e-9)
    if share >= WARN_SHARE:
        shown = " ".join(w.word for w in low[:12]) + (" ..." if len(low) > 12 else "")
        lines.append(
            f"warning: {len(low)} words ({share:.0%} of the speech) do not fit the audio well "
            f"({shown}); there the acoustic default model animates instead. Check that the "
            "transcript is what is said."
        )
    return "\n".join(lines)


class TranscriptAnimation(NamedTuple):
    """Result of :func:`animate_transcript`.

    Attributes:
        values: (T, 51) coefficients in [0, 1] at 25 Hz, T frames of the recording.
        alignment: the alignment, or None where none could be made (then ``values`` are the
            acoustic model's alone).
        message: what to tell the user (:func:`alignment_summary`, or why the transcript
            was not used).
    """

    values: NDArray[np.float64]
    alignment: TranscriptAlignment | None
    message: str


def animate_transcript(
    audio: Audio, text: str, aligner: ForcedAligner | None = None
) -> TranscriptAnimation:
    """The ``--text`` pipeline: align, articulate, hand poorly fitting spans to the default model.

    The aligned phones drive the articulator (:func:`alignment_coefficients`); the default
    model takes over where the words do not fit (:func:`blend_with_acoustic`) and the result
    gets the 7 Hz zero-phase filter of every facekit model, after which the default model's
    closures are blended in again in its share of each frame (``1 -`` the
    :func:`confidence_track`), as :func:`~facekit.speech.default_model.finish` does without a
    transcript; the aligned closures are held long enough to survive the filter
    (:attr:`~facekit.speech.coarticulation.CoarticulationParams.min_closure_s`). When nothing
    aligns the output
    is the default model's own, as ``facekit animate`` without a transcript gives it
    (:meth:`~facekit.speech.default_model.DefaultArticulator.animate`: the lips closed again
    after the filter).

    Raises:
        SpeechError: bad audio or an empty transcript (see :meth:`ForcedAligner.align`).
    """
    from .default_model import DefaultArticulator, finish

    aligner = aligner or ForcedAligner()
    model = DefaultArticulator()
    try:
        alignment = aligner.align(audio, text)
    except AlignmentError as error:
        message = (f"warning: {error}; animated by the acoustic default model instead "
                   "(transcript confidence 0)")  # fmt: skip
        return TranscriptAnimation(model.animate([audio.samples], "zero-phase"), None, message)
    acoustic = model.articulation([audio.samples])
    aligned = alignment_coefficients(alignment)
    raw = blend_with_acoustic(aligned, acoustic.values, alignment)
    # The default model's closures are blended in again after the filter where it animates
    # (as without a transcript); the aligned phones' closures are held long enough to survive it.
    share = 1.0 - confidence_track(alignment, len(raw))
    closure = share * _fit_length(acoustic.closure, len(raw))
    values = finish(raw, closure, "zero-phase")
    return TranscriptAnimation(values, alignment, alignment_summary(alignment))


def _fit_length(frames: NDArray[np.floating], count: int) -> NDArray[np.float64]:
    """``frames`` (T, ...) cut, or their last frame repeated, to ``count`` frames (T >= 1)."""
    data = np.asarray(frames, np.float64)
    if len(data) >= count:
        return data[:count]
    return np.concatenate([data, np.repeat(data[-1:], count - len(data), axis=0)])


def align_transcript(
    audio: Audio, text: str, pronunciations: Mapping[str, str] | None = None
) -> TranscriptAlignment:
    """Timed words and phones of ``text`` in ``audio`` (see :class:`ForcedAligner`)."""
    return ForcedAligner(pronunciations).align(audio, text)
