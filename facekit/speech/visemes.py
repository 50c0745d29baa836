"""Phonemes -> visemes -> ARKit coefficient targets, for the embedded articulator.

Each ARPAbet phone has an *openness* (how far jaw and lips part, 0..1) and a lip *shape*
(neutral, rounded, spread, bilabial closure, labiodental, sibilant, ...). Its target is a 51-d
coefficient vector: openness drives ``jawOpen`` with ``mouthLowerDown``/``mouthUpperUp`` the way
a human mouth opens; the shape adds funnel/pucker, stretch/smile (with the cheek squint that
comes with it), press/close or lower-lip roll. Values follow standard visual-phonetics
groupings (Fisher's visemes, the Preston Blair set); nothing here was fitted to data.
IPA and ARPAbet spellings are both accepted (:func:`arpabet`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError
from .frontends.phonemes import ARPABET_PHONES, PHONE_CLASSES, SILENT_PHONES, is_filler

#: Openness per phone (1 = widest vowel). Silence and noise use :data:`REST_OPENNESS`.
OPENNESS: dict[str, float] = {
    "AA": 1.0, "AE": 0.9, "AH": 0.75, "AO": 0.85, "AW": 0.9, "AY": 0.9, "EH": 0.7, "ER": 0.45,
    "EY": 0.6, "IH": 0.5, "IY": 0.35, "OW": 0.6, "OY": 0.7, "UH": 0.45, "UW": 0.3,
    "B": 0.0, "M": 0.0, "P": 0.0, "F": 0.1, "V": 0.1, "TH": 0.25, "DH": 0.25,
    "T": 0.25, "D": 0.25, "N": 0.25, "L": 0.35, "S": 0.15, "Z": 0.15,
    "SH": 0.2, "ZH": 0.2, "CH": 0.2, "JH": 0.2, "K": 0.35, "G": 0.35, "NG": 0.3,
    "HH": 0.5, "R": 0.3, "W": 0.15, "Y": 0.3,
}  # fmt: skip

#: Openness of silence and noise: lips at rest, just parted.
REST_OPENNESS = 0.35

#: Lip shape per phone.
SHAPE: dict[str, str] = {
    **{p: "rounded" for p in ("UW", "UH", "OW", "OY", "AO", "W", "ER", "R", "AW")},
    **{p: "spread" for p in ("IY", "IH", "EY", "EH", "AE", "Y")},
    **{p: "bilabial" for p in ("B", "M", "P")},
    **{p: "labiodental" for p in ("F", "V")},
    **{p: "postalveolar" for p in ("SH", "ZH", "CH", "JH")},
    **{p: "dental" for p in ("TH", "DH", "S", "Z")},
}

#: Coefficients each shape adds at full strength.
SHAPE_TARGETS: dict[str, dict[str, float]] = {
    "neutral": {},
    "rounded": {"mouthFunnel": 0.1, "mouthPucker": 0.55},
    "spread": {
        "mouthStretchLeft": 0.25, "mouthStretchRight": 0.25, "mouthSmileLeft": 0.2,
        "mouthSmileRight": 0.2, "cheekSquintLeft": 0.12, "cheekSquintRight": 0.12,
        "mouthDimpleLeft": 0.1, "mouthDimpleRight": 0.1,
    },
    # Lips pressed; no mouthClose: it only means "lips together" on an open jaw, and the jaw
    # of a bilabial is already shut.
    "bilabial": {"mouthPressLeft": 0.5, "mouthPressRight": 0.5, "mouthRollLower": 0.05,
                 "mouthRollUpper": 0.05},
    "labiodental": {"mouthRollLower": 0.3, "mouthUpperUpLeft": 0.05, "mouthUpperUpRight": 0.05},
    "postalveolar": {"mouthFunnel": 0.15, "mouthPucker": 0.35},
    "dental": {"mouthStretchLeft": 0.15, "mouthStretchRight": 0.15},
}  # fmt: skip

#: How strongly each shape class holds its target against its neighbours (dominance).
DOMINANCE: dict[str, float] = {
    "bilabial": 3.0, "labiodental": 2.0, "postalveolar": 1.5, "rounded": 1.2, "spread": 1.0,
    "dental": 1.0, "neutral": 0.8,
}  # fmt: skip
SILENCE_DOMINANCE = 0.6

#: How openness maps onto the opening blendshapes (jaw carries most, lips follow).
OPENING: dict[str, float] = {
    "jawOpen": 0.45, "mouthLowerDownLeft": 0.45, "mouthLowerDownRight": 0.45,
    "mouthUpperUpLeft": 0.25, "mouthUpperUpRight": 0.25,
}  # fmt: skip

_IPA: dict[str, str] = {
    "ɑ": "AA", "ɒ": "AA", "a": "AA", "æ": "AE", "ʌ": "AH", "ə": "AH", "ɐ": "AH", "ɔ": "AO",
    "aʊ": "AW", "aɪ": "AY", "b": "B", "tʃ": "CH", "ʧ": "CH", "d": "D", "ð": "DH", "ɛ": "EH",
    "e": "EH", "ɝ": "ER", "ɚ": "ER", "ɜ": "ER", "eɪ": "EY", "f": "F", "ɡ": "G", "g": "G",
    "h": "HH", "ɪ": "IH", "i": "IY", "dʒ": "JH", "ʤ": "JH", "k": "K", "l": "L", "ɫ": "L",
    "m": "M", "n": "N", "ŋ": "NG", "oʊ": "OW", "o": "OW", "əʊ": "OW", "ɔɪ": "OY", "p": "P",
    "ɹ": "R", "r": "R", "ɾ": "D", "s": "S", "ʃ": "SH", "t": "T", "θ": "TH", "ʊ": "UH",
    "u": "UW", "v": "V", "w": "W", "j": "Y", "z": "Z", "ʒ": "ZH", "ʔ": "T", "x": "HH",
    "y": "UW", "ø": "OW", "œ": "AO",
    # Sounds of other languages (eSpeak NG's IPA), by the nearest English lip and jaw posture.
    "ɯ": "IY", "ɨ": "IH", "ᵻ": "IH", "ʉ": "UW", "ʏ": "UH", "ɵ": "UH", "ɤ": "AH", "ɘ": "AH",
    "ɞ": "AH", "ε": "EH", "ä": "AA", "ɶ": "AO", "ʁ": "G", "ʀ": "G", "ɣ": "G", "ɟ": "G",
    "ɢ": "G", "c": "K", "q": "K", "χ": "HH", "ħ": "HH", "ʕ": "HH", "ɦ": "HH", "ç": "HH",
    "β": "V", "ʋ": "V", "ɸ": "F", "ɲ": "N", "ɳ": "N", "ɴ": "NG", "ɭ": "L", "ʎ": "L", "ɬ": "L",
    "ɮ": "L", "ʟ": "L", "ɽ": "D", "ɖ": "D", "ʈ": "T", "ɕ": "SH", "ʂ": "SH", "ʑ": "ZH",
    "ʐ": "ZH", "ʝ": "Y", "ɰ": "W", "ɥ": "W", "ʍ": "W", "ɺ": "L", "ɻ": "R",
}  # fmt: skip

#: Marks dropped from an IPA symbol before lookup: stress, length, syllabicity, nasality,
#: aspiration, palatalisation, dental/lowered/raised/voiceless diacritics, and eSpeak NG's
#: ``.``/``-``/``?``/``:`` annotations.
_IPA_MARKS = "\u02c8\u02cc\u02d0\u02d1\u0329\u032f\u0303\u02b0\u02b2\u02b7\u032a\u031e\u031d\u0325\u030a\u0320\u031f\u0339\u031c\u02c0\u02e4.-?:'"
#: (Decoder fillers, ``<sil>``, ``[NOISE]``, ``+breath+``, are silence too:
#: :func:`~facekit.speech.frontends.phonemes.is_filler`.)
_SILENCE = {"", "SIL", "SP", "SPN", "PAU", "PAUSE", "_", "#", "NOISE"}


def arpabet(symbol: str) -> str:
    """A :data:`PHONE_CLASSES` label for an ARPAbet (stress digits allowed) or IPA symbol.

    Raises:
        SpeechError: a symbol that is neither.
    """
    raw = symbol.strip()
    upper = raw.upper().rstrip("012")
    if upper in ARPABET_PHONES:
        return upper
    if upper in _SILENCE or is_filler(upper):
        return "SIL"
    ipa = raw.lower().translate({ord(c): None for c in _IPA_MARKS})
    if ipa in _IPA:
        return _IPA[ipa]
    if ipa and ipa[0] in _IPA and all(c in _IPA for c in ipa):
        return _IPA[ipa[0]]  # an unlisted cluster: its first sound leads the lips
    raise SpeechError(
        f"unknown phoneme {symbol!r}; use ARPAbet ({', '.join(ARPABET_PHONES)}) or IPA"
    )


def phone_target(phone: str, rest_openness: float = REST_OPENNESS) -> NDArray[np.float64]:
    """(51,) coefficient target of one :data:`PHONE_CLASSES` phone."""
    if phone not in PHONE_CLASSES:
        raise SpeechError(f"unknown phone class {phone!r}; valid: {', '.join(PHONE_CLASSES)}")
    target = np.zeros(NUM_BLENDSHAPES)
    openness = OPENNESS.get(phone, rest_openness)
    for name, gain in OPENING.items():
        target[BLENDSHAPE_NAMES.index(name)] += gain * openness
    for name, value in SHAPE_TARGETS[SHAPE.get(phone, "neutral")].items():
        target[BLENDSHAPE_NAMES.index(name)] += value
    return np.clip(target, 0.0, 1.0)


def phone_dominance(phone: str) -> float:
    """Relative dominance (Cohen-Massaro alpha) of a phone."""
    if phone in SILENT_PHONES:
        return SILENCE_DOMINANCE
    return DOMINANCE[SHAPE.get(phone, "neutral")]


def target_table(rest_openness: float = REST_OPENNESS) -> NDArray[np.float64]:
    """(len(PHONE_CLASSES), 51) targets, row per :data:`PHONE_CLASSES` entry."""
    return np.stack([phone_target(p, rest_openness) for p in PHONE_CLASSES])
