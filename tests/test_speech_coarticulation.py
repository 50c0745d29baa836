"""Visemes and coarticulation: targets, dominance, IPA/ARPAbet, errors."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.rig.face_rig import FaceRig
from facekit.speech.coarticulation import CoarticulationParams, articulate, closure_fraction
from facekit.speech.evaluation import check_closures, mouth_opening
from facekit.speech.frontends.phonemes import (
    ARPABET_PHONES,
    PHONE_CLASSES,
    SILENT_PHONES,
    PhonemeSegment,
)
from facekit.speech.onsets import PreOnsetParams, breath_segments
from facekit.speech.phoneme_timings import finished_values
from facekit.speech.visemes import (
    DOMINANCE,
    SILENCE_DOMINANCE,
    arpabet,
    phone_dominance,
    phone_target,
    target_table,
)

JAW = BLENDSHAPE_NAMES.index("jawOpen")
PRESS = BLENDSHAPE_NAMES.index("mouthPressLeft")
PUCKER = BLENDSHAPE_NAMES.index("mouthPucker")
BROW = BLENDSHAPE_NAMES.index("browInnerUp")


def test_targets_follow_phonetics() -> None:
    assert phone_target("AA")[JAW] > phone_target("IY")[JAW] > phone_target("M")[JAW]
    assert phone_target("M")[PRESS] > 0.3 and phone_target("AA")[PRESS] == 0
    assert phone_target("UW")[PUCKER] > 0.3
    table = target_table()
    assert table.shape[1] == 51 and np.all((table >= 0) & (table <= 1))


def test_silent_phones_are_the_non_speech_classes_everywhere() -> None:
    assert set(SILENT_PHONES) == set(PHONE_CLASSES) - set(ARPABET_PHONES) == {"SIL", "NOISE"}
    # The articulator's dominance and the pre-onset breath read the same silent labels.
    assert SILENCE_DOMINANCE not in DOMINANCE.values()
    assert [p for p in PHONE_CLASSES if phone_dominance(p) == SILENCE_DOMINANCE] == list(
        SILENT_PHONES
    )
    for silent in SILENT_PHONES:
        segs = [PhonemeSegment(silent, 0.0, 1.0), PhonemeSegment("AA", 1.0, 1.3)]
        # Silence or noise before the vowel is a pause: the breath comes before the vowel.
        breaths = breath_segments(segs, PreOnsetParams())
        assert [(b.start, b.end) for b in breaths] == [(pytest.approx(0.88), 1.0)], silent


def test_arpabet_and_ipa() -> None:
    assert arpabet("AA1") == "AA" and arpabet("ae") == "AE"
    assert arpabet("ʃ") == "SH" and arpabet("aɪ") == "AY" and arpabet("ˈɑː") == "AA"
    assert arpabet("sil") == "SIL" and arpabet("") == "SIL"
    # decoder fillers are silence, by the one filler test (frontends.phonemes.is_filler)
    assert arpabet("<sil>") == "SIL" and arpabet("[NOISE]") == "SIL"
    assert arpabet("+breath+") == "SIL" and arpabet("</s>") == "SIL"
    with pytest.raises(SpeechError, match="unknown phoneme"):
        arpabet("ʘ")  # a click: no lip posture of English is near it
    with pytest.raises(SpeechError, match="unknown phoneme"):
        arpabet("ʲ")  # a mark alone is no phone


def test_ipa_of_other_languages_maps_to_the_nearest_posture() -> None:
    # eSpeak NG's IPA for German, French, Czech, Mandarin, Japanese...
    cases = {"ʏ": "UH", "ʁ": "G", "ɯ": "IY", "ɕ": "SH", "β": "V", "ɲ": "N", "ø": "OW",
             "ts.h": "T", "?ɑ": "AA", "r̝": "R", "ɑ̃": "AA", "eː": "EH", "t̪": "T"}  # fmt: skip
    assert {k: arpabet(k) for k in cases} == cases


def test_bilabial_closes_between_vowels() -> None:
    segs = [
        PhonemeSegment("AA", 0.0, 0.3),
        PhonemeSegment("M", 0.3, 0.38),
        PhonemeSegment("AA", 0.38, 0.7),
    ]
    out = articulate(segs, 20, CoarticulationParams(anticipation_s=0.0))
    jaw = out[:, JAW]
    mid = round(0.34 * 25)
    assert jaw[mid] < 0.5 * jaw[3] and jaw[mid] < 0.5 * jaw[14]
    assert out[mid, PRESS] > 0.2


def test_anticipation_leads_the_sound() -> None:
    segs = [PhonemeSegment("SIL", 0.0, 0.5), PhonemeSegment("AA", 0.5, 1.0)]
    early = articulate(segs, 30, CoarticulationParams(anticipation_s=0.08))[:, JAW]
    late = articulate(segs, 30, CoarticulationParams(anticipation_s=0.0))[:, JAW]
    assert early[12] > late[12]  # 0.48 s: the lips already open


def test_long_vowels_raise_brows_and_silence_rests() -> None:
    segs = [PhonemeSegment("AA", 0.2, 0.6)]
    out = articulate(segs, 50)
    assert out[:, BROW].max() > 0.05
    assert out[-1, JAW] < out[10, JAW]
    rest = articulate([], 5)
    assert np.allclose(rest, rest[0]) and rest[0, JAW] < 0.2


def test_bad_segments() -> None:
    with pytest.raises(SpeechError, match=r"segment 0 \(AA\): need 0 <= start < end"):
        articulate([PhonemeSegment("AA", 0.5, 0.4)], 10)
    with pytest.raises(SpeechError, match="segment 0: unknown phone 'XX'"):
        articulate([PhonemeSegment("XX", 0.0, 0.4)], 10)
    with pytest.raises(SpeechError, match="need decay_s > 0"):
        CoarticulationParams(decay_s=0)


def _lip_rig() -> FaceRig:
    """Two lip vertices 2 mm apart; the jaw and lip shapes part them as a human face's do."""
    neutral = np.array([[0, 0.001, 0], [0, -0.001, 0], [1, 0, 0], [0, 0, 1.0]])
    moves = {"jawOpen": (1, -0.04), "mouthLowerDownLeft": (1, -0.005),
             "mouthLowerDownRight": (1, -0.005), "mouthUpperUpLeft": (0, 0.003),
             "mouthUpperUpRight": (0, 0.003), "mouthPressLeft": (1, 0.0005),
             "mouthPressRight": (1, 0.0005)}  # fmt: skip
    disp = np.zeros((len(moves), 4, 3))
    for i, (vertex, dy) in enumerate(moves.values()):
        disp[i, vertex, 1] = dy
    return FaceRig(neutral, np.array([[0, 1, 2], [0, 2, 3]]), tuple(moves), disp)


def _open_close(closure_s: float) -> list[PhonemeSegment]:
    """SIL, then AA b AA m AA p AA with bilabials of ``closure_s``, then SIL."""
    out, t = [PhonemeSegment("SIL", 0.0, 0.3)], 0.3
    for phone in ("AA", "B", "AA", "M", "AA", "P", "AA"):
        length = closure_s if phone in ("B", "M", "P") else 0.15
        out.append(PhonemeSegment(phone, t, t + length))
        t += length
    return [*out, PhonemeSegment("SIL", t, t + 0.3)]


def test_closures_close_even_when_short() -> None:
    rig = _lip_rig()
    for closure_s in (0.03, 0.05, 0.08, 0.15):
        segments = _open_close(closure_s)
        values = finished_values(articulate(segments, int(segments[-1].end * 25) + 1))
        check = check_closures(values, segments, rig, upper=0, lower=1)
        assert check.closures == 3
        assert check.recall == 1.0, (closure_s, check.excess_mm, check.limit_mm)
        assert check.neutral_mm == pytest.approx(2.0)
        # ... and the open vowels between them open far past the closed gap
        assert mouth_opening(values, rig, 0, 1).max() * 1e3 > check.limit_mm + 10
    # The check can fail: without the minimum closure a 30 ms /p/ between open vowels,
    # averaged into 40 ms frames and filtered at 7 Hz, stays open.
    segments = _open_close(0.03)
    frames = int(segments[-1].end * 25) + 1
    loose = finished_values(articulate(segments, frames, CoarticulationParams(min_closure_s=0)))
    assert check_closures(loose, segments, rig, upper=0, lower=1).recall < 1.0
    with pytest.raises(SpeechError, match="min_closure_s"):
        CoarticulationParams(min_closure_s=-0.01)


def test_closure_fraction_marks_the_held_closures() -> None:
    segments = _open_close(0.03)
    frames = int(segments[-1].end * 25) + 1
    fraction = closure_fraction(segments, frames)
    assert fraction.shape == (frames,) and np.all((fraction >= 0) & (fraction <= 1))
    # three closures of 80 ms (the minimum): 0.24 s of closed lips, moved 40 ms earlier
    assert fraction.sum() / 25 == pytest.approx(0.24, abs=0.011)
    p = next(s for s in segments if s.phoneme == "P")
    centre = round(((p.start + p.end) / 2 - 0.04) * 25)
    assert fraction[centre] == 1.0 and fraction[:5].max() == 0.0
    unwidened = closure_fraction(segments, frames, CoarticulationParams(min_closure_s=0))
    assert unwidened.sum() / 25 == pytest.approx(0.09, abs=0.011)
