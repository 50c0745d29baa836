"""Visemes and coarticulation: targets, dominance, IPA/ARPAbet, errors."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.speech.coarticulation import CoarticulationParams, articulate
from facekit.speech.frontends.phonemes import PhonemeSegment
from facekit.speech.visemes import arpabet, phone_target, target_table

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


def test_arpabet_and_ipa() -> None:
    assert arpabet("AA1") == "AA" and arpabet("ae") == "AE"
    assert arpabet("ʃ") == "SH" and arpabet("aɪ") == "AY" and arpabet("ˈɑː") == "AA"
    assert arpabet("sil") == "SIL" and arpabet("") == "SIL"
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
