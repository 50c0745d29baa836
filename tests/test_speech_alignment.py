"""Forced alignment of a transcript: real alignment on a shared clip, and the error paths."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.errors import AlignmentError, SpeechError
from facekit.speech.alignment import (
    AlignedWord,
    ForcedAligner,
    TranscriptAlignment,
    align_transcript,
    alignment_coefficients,
    alignment_summary,
    blend_with_acoustic,
    confidence_track,
    load_transcript,
    parse_pronunciation,
    transcript_words,
)
from facekit.speech.audio import Audio, load_audio
from facekit.speech.frontends.phonemes import PHONE_CLASSES, PhonemeSegment

#: The first sentences of jobs_speech_1 (from the public text of the 2005 Stanford address;
#: benchmarks/jobs_speech_1.txt is the whole clip).
JOBS_OPENING = (
    "I'm convinced that the only thing that kept me going was that I loved what I did. "
    "You've got to find what you love. And that is as true for your work as it is for your "
    "lovers."
)
#: Words that are not said in that audio (the opening of the same speech).
NOT_SAID = "Thank you. I am honored to be with you today for your commencement."
JOBS_OPENING_S = 10.0


@pytest.fixture(scope="module")
def aligner() -> ForcedAligner:
    return ForcedAligner()


def _buzz(seconds: float) -> Audio:
    t = np.arange(int(seconds * 16000)) / 16000
    buzz = sum(np.sin(2 * np.pi * 150 * k * t) / k for k in range(1, 12))
    return Audio((0.2 * buzz * (np.mod(t, 0.4) < 0.25)).astype(np.float32), 16000)


def test_real_alignment_is_ordered_inside_the_audio_and_covers_the_speech(
    speech_dir: Path, aligner: ForcedAligner
) -> None:
    audio = load_audio(speech_dir / "jobs_speech_1.wav")
    clip = Audio(audio.samples[: int(JOBS_OPENING_S * 16000)], 16000)
    result = aligner.align(clip, JOBS_OPENING)
    assert [w.word for w in result.words] == transcript_words(JOBS_OPENING)
    phones = result.phones
    assert all(p.phoneme in PHONE_CLASSES for p in phones)
    assert phones[0].start == 0.0 and abs(phones[-1].end - clip.duration_s) < 1e-6
    for before, after in itertools.pairwise(phones):
        assert before.end <= after.start + 1e-9 and before.start < before.end
    starts = [w.start for w in result.words]
    assert starts == sorted(starts)
    # The words must sit on the speech: most of the loud 10 ms frames lie inside words.
    frames = clip.samples[: len(clip.samples) // 160 * 160].reshape(-1, 160)
    loud = 20 * np.log10(np.sqrt(np.mean(frames.astype(np.float64) ** 2, axis=1)) + 1e-12)
    loud_frames = np.flatnonzero(loud > np.percentile(loud, 60))
    inside = np.zeros(len(frames), bool)
    for w in result.words:
        inside[int(w.start * 100) : int(np.ceil(w.end * 100))] = True
    assert inside[loud_frames].mean() > 0.9
    speech_phones = [p for p in phones if p.phoneme != "SIL"]
    assert len(speech_phones) >= 50
    # A word's phones are its dictionary pronunciation (cmudict has K EH P T and K AE P T
    # for "kept"; the aligner picks the one that fits), in order and inside the word.
    kept = next(w for w in result.words if w.word == "kept")
    inside_kept = [p.phoneme for p in phones if kept.start <= p.start < kept.end]
    assert inside_kept in (["K", "EH", "P", "T"], ["K", "AE", "P", "T"])


def test_alignment_coefficients_follow_the_phones(speech_dir: Path, aligner: ForcedAligner) -> None:
    from facekit.arkit import BLENDSHAPE_NAMES

    audio = load_audio(speech_dir / "jobs_speech_1.wav")
    clip = Audio(audio.samples[: int(JOBS_OPENING_S * 16000)], 16000)
    result = aligner.align(clip, JOBS_OPENING)
    values = alignment_coefficients(result)
    assert values.shape == (250, 51)
    jaw = values[:, BLENDSHAPE_NAMES.index("jawOpen")]
    open_vowel = max((p for p in result.phones if p.phoneme == "AY"), key=lambda p: p.end - p.start)
    silence = result.phones[0]  # the leading pause
    mid_vowel = round((open_vowel.start + open_vowel.end) / 2 * 25)
    mid_silence = round((silence.start + silence.end) / 2 * 25)
    assert jaw[mid_vowel] > jaw[mid_silence] + 0.1


def test_transcript_normalisation() -> None:
    assert transcript_words('Hello, World! It\'s  "time"...') == ["hello", "world", "it's", "time"]
    assert transcript_words(" \n ,.; ") == []


def test_empty_transcript_is_refused(aligner: ForcedAligner) -> None:
    with pytest.raises(SpeechError, match="no words"):
        aligner.align(_buzz(1.0), "  ... ")


def test_unknown_words_get_guessed_pronunciations() -> None:
    aligner = ForcedAligner()
    assert aligner.dictionary_words("hello zorblax world 42 zorblax") == [
        "hello", "zorblax", "world", "42", "zorblax"
    ]  # fmt: skip
    assert aligner._guessed == {"zorblax": "Z AO R B L AE K S", "42": "F AO R T IY T UW"}
    assert aligner.dictionary_words("hello ... & world") == ["hello", "world"]


def test_confidence_tells_a_transcript_from_words_not_said(
    speech_dir: Path, aligner: ForcedAligner
) -> None:
    audio = load_audio(speech_dir / "jobs_speech_1.wav")
    clip = Audio(audio.samples[: int(JOBS_OPENING_S * 16000)], 16000)
    right = aligner.align(clip, JOBS_OPENING)
    wrong = aligner.align(clip, NOT_SAID)
    assert right.confidence > 0.8 > 0.4 > wrong.confidence
    assert "warning" not in alignment_summary(right).lower()
    summary = alignment_summary(wrong)
    assert "do not fit the audio" in summary and "acoustic default model" in summary
    # Where the words do not fit, the acoustic model's frames take over.
    frames = len(alignment_coefficients(wrong))
    acoustic = np.full((frames, 51), 0.5)
    blended = blend_with_acoustic(alignment_coefficients(wrong), acoustic, wrong)
    trust = confidence_track(wrong, frames)
    assert np.all((trust >= 0) & (trust <= 1)) and trust.mean() < 0.4
    low = trust < 0.05
    assert low.sum() > frames // 4
    assert np.allclose(blended[low], 0.5, atol=0.03)
    with pytest.raises(SpeechError, match=r"\(T, 51\)"):
        blend_with_acoustic(np.zeros((5, 51)), np.zeros((5, 3)), wrong)


def test_a_misspelt_word_is_guessed_and_aligned(speech_dir: Path) -> None:
    audio = load_audio(speech_dir / "jobs_speech_1.wav")
    clip = Audio(audio.samples[: int(JOBS_OPENING_S * 16000)], 16000)
    result = ForcedAligner().align(clip, JOBS_OPENING.replace("convinced", "konvinsed"))
    assert result.guessed == ["konvinsed"]
    word = next(w for w in result.words if w.word == "konvinsed")
    assert word.guessed and 0.5 < word.start < 1.0 and word.end - word.start > 0.25
    assert "konvinsed" in alignment_summary(result)


def test_pronunciations_add_words() -> None:
    aligner = ForcedAligner({"zorblax": "Z AO1 R B L AE K S"})
    assert aligner.dictionary_words("Zorblax well-known") == ["zorblax", "well-known"]
    assert parse_pronunciation('facekit="F EY S K IH T"') == ("facekit", "F EY S K IH T")
    for bad, message in (
        ("facekit", "must read WORD="),
        ("=AH", "must read WORD="),
        ('facekit="F EY Q"', "'Q' is not an ARPAbet phone"),
    ):
        with pytest.raises(SpeechError, match=message):
            parse_pronunciation(bad)
    with pytest.raises(SpeechError, match="ARPAbet"):
        ForcedAligner({"x": "XX"})


def test_silent_audio_is_refused(aligner: ForcedAligner) -> None:
    with pytest.raises(SpeechError, match="silent"):
        aligner.align(Audio(np.zeros(32000, np.float32), 16000), "hello world")


def test_audio_too_short_for_the_transcript(aligner: ForcedAligner) -> None:
    with pytest.raises(SpeechError, match="too short"):
        aligner.align(_buzz(0.2), "hello world this is a sentence with many words in it")


def test_failed_alignment_is_an_alignment_error(aligner: ForcedAligner) -> None:
    # White noise holds no speech for the words' phones to follow: the grammar's end is
    # never reached at either frame rate and pocketsphinx gives up.
    noise = np.random.default_rng(0).standard_normal(16000).astype(np.float32) * 0.1
    with pytest.raises(AlignmentError, match="could not align"):
        aligner.align(Audio(noise, 16000), "hello world this is a long sentence with words")


def _default_models_ending(samples: np.ndarray) -> np.ndarray:
    """What ``facekit animate`` gives without a transcript, computed from the raw articulation
    here (not through ``finish`` or ``animate``): the 7 Hz zero-phase filter, then the closure
    posture blended in by the closure weight, clipped to [0, 1]."""
    from facekit.coefficients.smoothing import smooth_offline
    from facekit.speech.default_model import DefaultArticulator, closure_posture

    raw = DefaultArticulator().articulation([samples])
    w = raw.closure[:, None]
    smoothed = smooth_offline(raw.values, 25.0)
    return np.clip((1.0 - w) * smoothed + w * closure_posture(), 0.0, 1.0)


def test_nothing_aligned_gives_the_default_models_own_output(aligner: ForcedAligner) -> None:
    """When the transcript cannot be aligned, ``--text`` hands the whole recording to the
    default model: its frames filtered and the lips closed again after the filter, with a
    warning."""
    from facekit.speech.alignment import animate_transcript

    noise = np.random.default_rng(0).standard_normal(16000).astype(np.float32) * 0.1
    result = animate_transcript(
        Audio(noise, 16000), "hello world this is a long sentence with words", aligner
    )
    assert result.alignment is None and result.message.startswith("warning: ")
    np.testing.assert_allclose(result.values, _default_models_ending(noise), rtol=0, atol=1e-12)


class _RefusingAligner(ForcedAligner):
    """Aligns nothing (no pocketsphinx): the hand-over on speech with closures."""

    def __init__(self) -> None:
        pass

    def align(self, audio: Audio, text: str) -> TranscriptAlignment:
        raise AlignmentError("could not align the transcript (test)")


def test_nothing_aligned_keeps_the_default_models_closures_shut() -> None:
    """The hand-over on speech with b, m, p: the frames the default model closes are the
    closure posture after the filter, the frames it leaves open are the filtered frames."""
    from facekit.speech.alignment import animate_transcript
    from facekit.speech.default_model import DefaultArticulator, closure_posture

    audio = _hello_audio()
    result = animate_transcript(audio, "hello", _RefusingAligner())
    assert result.alignment is None and "could not align the transcript (test)" in result.message
    np.testing.assert_allclose(
        result.values, _default_models_ending(audio.samples), rtol=0, atol=1e-12
    )
    closure = DefaultArticulator().articulation([audio.samples]).closure
    assert closure.max() == 1.0
    assert np.abs(result.values[closure == 1.0] - closure_posture()).max() < 1e-12


class _FixedAligner(ForcedAligner):
    """Gives one alignment whatever the audio (no pocketsphinx): the hand-over's arithmetic."""

    def __init__(self, alignment: TranscriptAlignment) -> None:
        self.alignment = alignment

    def align(self, audio: Audio, text: str) -> TranscriptAlignment:
        return self.alignment


def _hello_audio() -> Audio:
    from importlib import resources

    with resources.as_file(resources.files("facekit") / "data" / "speech_hello.wav") as path:
        return load_audio(path)


@pytest.mark.parametrize("confidence", [0.0, 0.4, 1.0])
def test_the_default_models_share_closes_the_lips_again_after_the_filter(
    confidence: float,
) -> None:
    """Where the words do not fit, ``--text`` is the default model's output as ``facekit
    animate`` gives it without a transcript: its closures blended in again after the filter,
    in its share of each frame; where they fit, the aligned articulation alone."""
    from facekit.speech.alignment import animate_transcript
    from facekit.speech.default_model import DefaultArticulator, closure_posture
    from facekit.speech.phoneme_timings import finished_values

    audio = _hello_audio()
    phones = [PhonemeSegment("SIL", 0.0, 0.2), PhonemeSegment("AA", 0.2, 4.0),
              PhonemeSegment("SIL", 4.0, audio.duration_s)]  # fmt: skip
    words = [AlignedWord("ah", 0.2, 4.0, 2.0, confidence)]
    alignment = TranscriptAlignment(words, phones, audio.duration_s)
    result = animate_transcript(audio, "ah", _FixedAligner(alignment))
    model = DefaultArticulator()
    acoustic = model.articulation([audio.samples])
    assert acoustic.closure.max() == 1.0  # the clip's bilabials: closures to keep
    aligned = alignment_coefficients(alignment)
    weight = confidence_track(alignment, len(aligned))
    if confidence == 0.0:  # all the default model's: exactly its own output
        np.testing.assert_allclose(
            result.values, model.animate([audio.samples], "zero-phase"), atol=1e-12
        )
    elif confidence == 1.0:  # all the aligned articulation's
        inside = weight == 1.0
        np.testing.assert_allclose(result.values[inside], finished_values(aligned)[inside])
    else:  # a closed frame of the default model's share is pulled to the closure posture
        blended = finished_values(blend_with_acoustic(aligned, acoustic.values, alignment))
        shut = (acoustic.closure == 1.0) & np.isclose(weight, confidence)
        assert shut.sum() >= 3
        posture = closure_posture()
        moved = (blended[shut] > 0) & (blended[shut] < 1)  # values the filter did not clip
        assert moved.sum() >= 3 * 5  # the opening channels at least
        pulled = posture + confidence * (blended[shut] - posture)
        np.testing.assert_allclose(result.values[shut][moved], pulled[moved], atol=1e-12)
    assert result.values.shape == aligned.shape


def test_wrong_rate_and_empty_audio(aligner: ForcedAligner) -> None:
    with pytest.raises(SpeechError, match="16000"):
        aligner.align(Audio(np.ones(800, np.float32) * 0.1, 8000), "hello")
    with pytest.raises(SpeechError, match="no samples"):
        align_transcript(Audio(np.zeros(0, np.float32), 16000), "hello")


def test_transcript_file_errors(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="does not exist"):
        load_transcript(tmp_path / "missing.txt")
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"\xff\xfe\xfa")
    with pytest.raises(SpeechError, match="UTF-8"):
        load_transcript(bad)


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=60))
def test_any_transcript_gives_pronounceable_words_or_a_clear_error(text: str) -> None:
    aligner = _shared_aligner()
    try:
        words = aligner.dictionary_words(text)
    except SpeechError as error:
        assert "no words to align" in str(error)
        return
    decoder = aligner._get_decoder()
    for word in words:
        phones = decoder.lookup_word(word)
        assert phones and all(p in PHONE_CLASSES for p in phones.split())


_ALIGNER: list[ForcedAligner] = []


def _shared_aligner() -> ForcedAligner:
    if not _ALIGNER:
        _ALIGNER.append(ForcedAligner())
    return _ALIGNER[0]


def test_long_recordings_are_aligned_in_pieces_cut_in_pauses() -> None:
    from facekit.speech import alignment

    segments = [("<sil>", 0, 50), ("a", 50, 900), ("<sil>", 900, 960), ("b(2)", 960, 1500),
                ("<sil>", 1500, 1510), ("c", 1510, 4000), ("<sil>", 4000, 4100)]  # fmt: skip
    pieces = alignment._chunks(segments, 100.0)  # 30 s pieces at 100 frames per second
    assert pieces == [(0, 930, ["a"]), (930, None, ["b", "c"])]  # the 10-frame pause is short
    assert alignment._chunks([("<sil>", 0, 10)], 100.0) == [(0, None, [])]


def test_pieces_give_the_alignment_of_the_whole(
    speech_dir: Path, aligner: ForcedAligner, monkeypatch: pytest.MonkeyPatch
) -> None:
    from facekit.speech import alignment

    audio = load_audio(speech_dir / "jobs_speech_1.wav")
    clip = Audio(audio.samples[: int(JOBS_OPENING_S * 16000)], 16000)
    whole = aligner.align(clip, JOBS_OPENING)
    monkeypatch.setattr(alignment, "PIECE_S", 2.0)
    pieces = ForcedAligner().align(clip, JOBS_OPENING)
    assert [w.word for w in pieces.words] == [w.word for w in whole.words]
    starts = np.array([w.start for w in pieces.words]) - [w.start for w in whole.words]
    assert np.median(np.abs(starts)) < 0.02
    for before, after in itertools.pairwise(pieces.phones):
        assert before.end <= after.start + 1e-9
    assert abs(pieces.phones[-1].end - clip.duration_s) < 1e-6
