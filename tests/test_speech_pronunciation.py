"""Guessed pronunciations of words the dictionary lacks: numbers, acronyms, compounds, rules."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.errors import SpeechError
from facekit.speech.frontends.phonemes import ARPABET_PHONES
from facekit.speech.pronunciation import (
    digit_words,
    guess_pronunciation,
    number_words,
    rule_phones,
)

DICTIONARY = {"new": "N UW", "line": "L AY N", "un": "AH N", "staged": "S T EY JH D",
              "two": "T UW", "thousand": "TH AW Z AH N D", "five": "F AY V"}  # fmt: skip


def test_numbers_are_read_as_words() -> None:
    assert number_words(0) == ["zero"]
    assert number_words(2005) == ["two", "thousand", "five"]
    assert number_words(1_000_042) == ["one", "million", "forty", "two"]
    assert digit_words("1,000") == ["one", "thousand"]
    assert digit_words("3.14") == ["three", "point", "one", "four"]
    assert digit_words("abc") is None
    with pytest.raises(SpeechError, match="cannot read"):
        number_words(10**12)
    assert guess_pronunciation("2005", DICTIONARY.get) == "T UW TH AW Z AH N D F AY V"


def test_compounds_acronyms_and_rules() -> None:
    assert guess_pronunciation("newline", DICTIONARY.get) == "N UW L AY N"
    assert guess_pronunciation("unstaged", DICTIONARY.get) == "AH N S T EY JH D"
    assert guess_pronunciation("pcm", DICTIONARY.get) == "P IY S IY EH M"
    assert rule_phones("shipping") == ["SH", "IH", "P", "IH", "NG"]
    assert rule_phones("mate") == ["M", "EY", "T"]  # the final e is silent, the a says its name
    assert rule_phones("cell") == ["S", "EH", "L"]
    assert guess_pronunciation("María", {}.get) == "M AA R IH AE"  # accents dropped
    with pytest.raises(SpeechError, match="no letters or digits"):
        guess_pronunciation("&%", DICTIONARY.get)


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=24))
def test_any_text_gives_arpabet_or_a_clear_error(word: str) -> None:
    try:
        phones = guess_pronunciation(word, DICTIONARY.get)
    except SpeechError as error:
        assert "cannot pronounce" in str(error)
        return
    assert phones and all(p in ARPABET_PHONES for p in phones.split())


@settings(max_examples=100, deadline=None)
@given(st.integers(min_value=0, max_value=10**12 - 1))
def test_every_number_reads_as_known_words(number: int) -> None:
    words = number_words(number)
    assert words and all(w.isalpha() for w in words)
