"""Pronunciations of English words the dictionary lacks: numbers, acronyms, compounds, rules.

The forced aligner's dictionary (pocketsphinx's bundled ``cmudict-en-us.dict``, 135 000
words) misses names, technical words, compounds and digits. :func:`guess_pronunciation` gives
such a word a plausible ARPAbet pronunciation the way rule-based text-to-speech front-ends
do (MITalk's decomposition, then letter-to-sound rules):

1. digits are read as an English number (``2005`` -> two thousand five);
2. a word without a vowel letter is spelt out letter by letter (``tty``, ``pcm``), as
   speakers read acronyms;
3. otherwise the word is cut into the fewest pieces that are dictionary words of two or
   more letters (``newline`` -> new + line, ``unstaged`` -> un + staged), and what no
   dictionary word covers is read by English letter-to-sound rules (digraphs such as
   ``th``, ``sh``, ``ee`` before single letters; a final silent ``e`` lengthens the vowel
   before it).

Lip motion needs the consonant classes (closures, lip-teeth contacts, rounding) and the
vowel count right more than the exact vowel quality, which the rules mostly preserve; the
benchmark ``bench_speech_alignment.py`` measures the phone error rate of these guesses on
dictionary words held out of the lookup.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from ..errors import SpeechError

#: Letter names (how an acronym's letters are read).
LETTER_NAMES: dict[str, str] = {
    "a": "EY", "b": "B IY", "c": "S IY", "d": "D IY", "e": "IY", "f": "EH F", "g": "JH IY",
    "h": "EY CH", "i": "AY", "j": "JH EY", "k": "K EY", "l": "EH L", "m": "EH M", "n": "EH N",
    "o": "OW", "p": "P IY", "q": "K Y UW", "r": "AA R", "s": "EH S", "t": "T IY", "u": "Y UW",
    "v": "V IY", "w": "D AH B AH L Y UW", "x": "EH K S", "y": "W AY", "z": "Z IY",
}  # fmt: skip

#: Letter-to-sound rules, graphemes tried longest first (a grapheme's usual English sound).
GRAPHEMES: dict[str, str] = {
    "tion": "SH AH N", "sion": "ZH AH N", "ough": "AO", "augh": "AO", "eigh": "EY",
    "igh": "AY", "tch": "CH", "dge": "JH", "sch": "S K", "ture": "CH ER",
    "ch": "CH", "sh": "SH", "th": "TH", "ph": "F", "wh": "W", "ck": "K", "ng": "NG",
    "qu": "K W", "gh": "G", "kn": "N", "wr": "R", "ee": "IY", "ea": "IY", "oo": "UW",
    "ou": "AW", "ow": "OW", "oi": "OY", "oy": "OY", "ai": "EY", "ay": "EY", "au": "AO",
    "aw": "AO", "ei": "EY", "ey": "IY", "ie": "IY", "ue": "UW", "ui": "UW", "oa": "OW",
    "er": "ER", "ir": "ER", "ur": "ER", "ar": "AA R", "or": "AO R",
    "a": "AE", "e": "EH", "i": "IH", "o": "AA", "u": "AH", "y": "IY", "b": "B", "c": "K",
    "d": "D", "f": "F", "g": "G", "h": "HH", "j": "JH", "k": "K", "l": "L", "m": "M",
    "n": "N", "p": "P", "q": "K", "r": "R", "s": "S", "t": "T", "v": "V", "w": "W",
    "x": "K S", "z": "Z",
}  # fmt: skip

#: A vowel letter before consonant + final silent ``e`` says its name (``mate``, ``line``).
_LONG_VOWEL = {"a": "EY", "e": "IY", "i": "AY", "o": "OW", "u": "UW", "y": "AY"}
_SOFT = {"c": "S", "g": "JH"}  # before e, i, y
_LONGEST = max(len(g) for g in GRAPHEMES)

#: Cost of a piece read by rules, per grapheme, against 1 for a dictionary word: a word is
#: cut into dictionary words wherever that covers it, rules fill only what is left.
RULE_COST = 1.5

_ONES = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"]  # fmt: skip
_TENS = ["_", "_", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"]
_SCALES = ((10**9, "billion"), (10**6, "million"), (1000, "thousand"))


def number_words(number: int) -> list[str]:
    """English cardinal of a non-negative integer below 10**12, as words.

    Raises:
        SpeechError: a negative number or one of 10**12 or more.
    """
    if not 0 <= number < 10**12:
        raise SpeechError(f"cannot read {number} as words (0 .. 999999999999)")
    if number < 20:
        return [_ONES[number]]
    if number < 100:
        tens, ones = divmod(number, 10)
        return [_TENS[tens]] + ([_ONES[ones]] if ones else [])
    if number < 1000:
        hundreds, rest = divmod(number, 100)
        return [_ONES[hundreds], "hundred"] + (number_words(rest) if rest else [])
    for scale, name in _SCALES:
        if number >= scale:
            high, rest = divmod(number, scale)
            return number_words(high) + [name] + (number_words(rest) if rest else [])
    raise AssertionError("unreachable")  # pragma: no cover


def digit_words(token: str) -> list[str] | None:
    """Words of a token of digits (``2005``, ``1,000``, ``3.5``), or None if it is not one."""
    clean = token.replace(",", "")
    if re.fullmatch(r"\d+", clean) and len(clean) <= 12:
        return number_words(int(clean))
    match = re.fullmatch(r"(\d+)\.(\d+)", clean)
    if match and len(match.group(1)) <= 12:
        return (
            number_words(int(match.group(1))) + ["point"] + [_ONES[int(d)] for d in match.group(2)]
        )
    return None


def rule_phones(letters: str) -> list[str]:
    """ARPAbet of letters by the letter-to-sound rules (:data:`GRAPHEMES`)."""
    word = letters.lower()
    silent_e = (
        len(word) >= 3 and word.endswith("e") and word[-2] not in "aeiouy" and
        word[-3] in _LONG_VOWEL
    )  # fmt: skip
    stem = word[:-1] if silent_e else word
    phones: list[str] = []
    i = 0
    while i < len(stem):
        if i > 0 and stem[i] == stem[i - 1] and stem[i] not in "aeiouy":
            i += 1  # a doubled consonant is one sound
            continue
        for size in range(min(_LONGEST, len(stem) - i), 0, -1):
            grapheme = stem[i : i + size]
            if grapheme in GRAPHEMES:
                break
        else:
            i += 1  # a letter outside a-z (accents are removed before this) says nothing
            continue
        sound = GRAPHEMES[grapheme]
        following = stem[i + size : i + size + 1]
        if grapheme in _SOFT and following in ("e", "i", "y"):
            sound = _SOFT[grapheme]
        elif grapheme == "y" and i == 0:
            sound = "Y"
        elif silent_e and size == 1 and i == len(stem) - 2 and grapheme in _LONG_VOWEL:
            sound = _LONG_VOWEL[grapheme]
        if grapheme == "s" and i == len(stem) - 1 and phones and phones[-1] not in _VOICELESS:
            sound = "Z"  # plural and verb -s after a voiced sound
        phones.extend(sound.split())
        i += size
    return phones


_VOICELESS = {"P", "T", "K", "F", "TH", "S", "SH", "CH", "HH"}


def guess_pronunciation(word: str, lookup: Callable[[str], str | None]) -> str:
    """A plausible ARPAbet pronunciation of a word the dictionary lacks.

    Args:
        word: the word, lower case, punctuation around it removed.
        lookup: the dictionary: word -> its ARPAbet phones (space-separated) or None.

    Returns:
        Space-separated ARPAbet phones (at least one).

    Raises:
        SpeechError: a word with no letter or digit to read.
    """
    letters = re.sub(r"[^a-z0-9]", "", _strip_accents(word.lower()))
    if not letters:
        raise SpeechError(f"cannot pronounce {word!r}: it has no letters or digits")
    pieces = re.findall(r"[a-z]+|[0-9]+", letters)
    phones: list[str] = []
    for piece in pieces:
        if piece.isdigit():
            for number_word in digit_words(piece) or []:
                phones.extend((lookup(number_word) or "").split())
        elif not re.search(r"[aeiouy]", piece) or len(piece) == 1:
            for letter in piece:
                phones.extend(LETTER_NAMES[letter].split())
        else:
            phones.extend(_decompose(piece, lookup))
    if not phones:
        raise SpeechError(f"cannot pronounce {word!r}")
    return " ".join(phones)


def _decompose(word: str, lookup: Callable[[str], str | None]) -> list[str]:
    """Fewest dictionary pieces (2+ letters) covering the word, rules for the rest."""
    n = len(word)
    best: list[tuple[float, list[str]] | None] = [None] * (n + 1)
    best[0] = (0.0, [])
    for end in range(1, n + 1):
        for start in range(end):
            prior = best[start]
            if prior is None:
                continue
            piece = word[start:end]
            known = lookup(piece) if end - start >= 2 else None
            if known is not None:
                cost, phones = 1.0, known.split()
            else:  # rules read a whole stretch, so digraphs and a final silent e stay whole
                cost, phones = RULE_COST * (end - start), rule_phones(piece)
            total = prior[0] + cost
            current = best[end]
            if current is None or total < current[0]:
                best[end] = (total, prior[1] + phones)
    result = best[n]
    return result[1] if result and result[1] else rule_phones(word)


def _strip_accents(text: str) -> str:
    import unicodedata

    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(c for c in decomposed if not unicodedata.combining(c))
