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
grapheme-to-phoneme model, so a word missing from the dictionary (names, numbers written as
digits, typos) is refused with a :class:`SpeechError` naming every such word; give their
pronunciations in ARPAbet (``pronunciations={"facekit": "F EY S K IH T"}``, on the command line
``--pronounce facekit="F EY S K IH T"``) or spell them as dictionary words.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import SpeechError
from ..tolerances import LOG_AMPLITUDE_FLOOR, TIME_SLACK_S
from .audio import SPEECH_RATE_HZ, Audio
from .coarticulation import CoarticulationParams
from .frontends.base import frame_count
from .frontends.phonemes import (
    ARPABET_PHONES,
    SILENCE_FLOOR_DB,
    SPHINX_FRAME_S,
    PhonemeSegment,
    phone_class,
)
from .phoneme_timings import timings_coefficients

#: Longest recording aligned in one piece [s]: the aligner keeps a backtrace per 10 ms frame
#: for the whole utterance, so longer audio should be split with its transcript.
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
    """

    word: str
    start: float
    end: float


class TranscriptAlignment(NamedTuple):
    """Result of :func:`align_transcript`.

    Attributes:
        words: the transcript's words in time order (silences left out).
        phones: consecutive timed phones covering the whole recording, ``SIL`` between words
            (:data:`~facekit.speech.frontends.phonemes.PHONE_CLASSES` labels).
        duration_s: length of the recording [s].
    """

    words: list[AlignedWord]
    phones: list[PhonemeSegment]
    duration_s: float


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


class ForcedAligner:
    """Pocketsphinx forced alignment with the bundled en-us model and dictionary.

    Args:
        pronunciations: extra or replacement dictionary entries, word -> ARPAbet phones.
        beam: pruning beam of both passes; wider (smaller) keeps hard audio aligned at some
            cost in speed.
    """

    def __init__(self, pronunciations: Mapping[str, str] | None = None, beam: float = 1e-48):
        if not 0 < beam < 1:
            raise SpeechError(f"beam must lie in (0, 1), got {beam}")
        self.beam = float(beam)
        self.pronunciations = {
            w.lower(): _check_phones(w, p) for w, p in (pronunciations or {}).items()
        }
        self._decoder: Any = None

    def _get_decoder(self) -> Any:
        if self._decoder is None:
            import pocketsphinx

            root = pocketsphinx.get_model_path()
            hmm = os.path.join(root, "en-us", "en-us")
            dictionary = os.path.join(root, "en-us", "cmudict-en-us.dict")
            if not (os.path.isdir(hmm) and os.path.isfile(dictionary)):
                raise SpeechError(f"pocketsphinx's bundled en-us model is missing under {root}")
            # bestpath off: a lattice best path can give a phone fewer frames than its HMM
            # has states, which makes the second (phone) pass fail (pocketsphinx #339, #500).
            self._decoder = pocketsphinx.Decoder(
                hmm=hmm, dict=dictionary, lm=None, bestpath=False, beam=self.beam,
                wbeam=self.beam, pbeam=self.beam, loglevel="FATAL",
            )  # fmt: skip
            for word, phones in self.pronunciations.items():
                self._decoder.add_word(word, phones, True)
        return self._decoder

    def dictionary_words(self, text: str) -> list[str]:
        """The transcript as dictionary words.

        Raises:
            SpeechError: an empty transcript, or words the dictionary lacks (all named).
        """
        decoder = self._get_decoder()
        words: list[str] = []
        missing: list[str] = []
        for word in transcript_words(text):
            if decoder.lookup_word(word) is not None:
                words.append(word)
                continue
            parts = [p for p in re.split(r"[-_]", word) if p]
            if len(parts) > 1 and all(decoder.lookup_word(p) is not None for p in parts):
                words.extend(parts)
            elif word not in missing:
                missing.append(word)
        if missing:
            raise SpeechError(
                "not in the pronunciation dictionary: " + ", ".join(repr(w) for w in missing)
                + "; spell them as words (numbers too) or give their ARPAbet, e.g. --pronounce "
                f"{missing[0]}=\"HH AH L OW\""
            )  # fmt: skip
        if not words:
            raise SpeechError("the transcript holds no words to align")
        return words

    def align(self, audio: Audio, text: str) -> TranscriptAlignment:
        """Align a transcript to a 16 kHz recording.

        Args:
            audio: the speech, 16 kHz mono.
            text: what is said in it.

        Returns:
            The timed words and phones.

        Raises:
            SpeechError: wrong rate, empty, silent or too long audio; a transcript that is
                empty, has unknown words or is too long for the audio; alignment failure.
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
        frames = len(samples) / SPEECH_RATE_HZ / SPHINX_FRAME_S
        if num_phones * MIN_PHONE_FRAMES > frames:
            raise SpeechError(
                f"{audio.duration_s:.2f} s of audio is too short for {len(words)} words "
                f"({num_phones} phones need at least {num_phones * MIN_PHONE_FRAMES * 10} ms); "
                "does the transcript belong to this recording?"
            )
        pcm = (np.clip(samples, -1.0, 1.0) * 32767.0).astype(np.int16).tobytes()
        try:
            decoder.set_align_text(" ".join(words))
            _decode(decoder, pcm)
            if decoder.hyp() is None:
                raise RuntimeError("no word alignment")
            decoder.set_alignment()
            _decode(decoder, pcm)
            alignment = decoder.get_alignment()
            phones = _phones(alignment)
            aligned = _words(alignment)
        except (RuntimeError, TypeError) as error:  # pocketsphinx signals failure with these
            raise SpeechError(
                f"could not align the {len(words)}-word transcript to {audio.duration_s:.1f} s "
                f"of audio ({error}); check that the transcript is what is said, in English"
            ) from error
        if not phones:
            raise SpeechError("alignment produced no phones")
        return TranscriptAlignment(aligned, _fill_silence(phones, audio.duration_s),
                                   audio.duration_s)  # fmt: skip


def _decode(decoder: Any, pcm: bytes) -> None:
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()


def _span(entry: Any) -> tuple[float, float]:
    # Frame counts times 10 ms, rounded so that times print as the milliseconds they are.
    return round(entry.start * SPHINX_FRAME_S, 3), round(
        (entry.start + entry.duration) * SPHINX_FRAME_S, 3
    )


def _phones(alignment: Any) -> list[PhonemeSegment]:
    out = []
    for phone in alignment.phones():
        start, end = _span(phone)
        if end > start:
            out.append(PhonemeSegment(phone_class(phone.name), start, end))
    return out


def _words(alignment: Any) -> list[AlignedWord]:
    out = []
    for word in alignment.words():
        name = re.sub(r"\(\d+\)$", "", word.name)
        start, end = _span(word)
        filler = name.startswith(("<", "[")) or (name.startswith("+") and name.endswith("+"))
        if end > start and not filler:
            out.append(AlignedWord(name, start, end))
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
    raw = timings_coefficients(alignment.phones, params)
    if len(raw) < frames:  # the timings end before the audio: rest until it does
        raw = np.concatenate([raw, np.repeat(raw[-1:], frames - len(raw), axis=0)])
    return raw[:frames]


def align_transcript(
    audio: Audio, text: str, pronunciations: Mapping[str, str] | None = None
) -> TranscriptAlignment:
    """Timed words and phones of ``text`` in ``audio`` (see :class:`ForcedAligner`)."""
    return ForcedAligner(pronunciations).align(audio, text)
