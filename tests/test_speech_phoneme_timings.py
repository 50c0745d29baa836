"""TTS phoneme timings -> coefficients."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.speech.phoneme_timings import load_timings, parse_timings, timings_coefficients

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def test_arpabet_and_ipa_timings(tmp_path: Path) -> None:
    path = tmp_path / "t.json"
    path.write_text(json.dumps([
        {"phoneme": "HH", "start": 0.1, "end": 0.15}, {"phoneme": "ə", "start": 0.15, "end": 0.25},
        {"phoneme": "L", "start": 0.25, "end": 0.3}, {"phoneme": "OW1", "start": 0.3, "end": 0.5},
    ]))  # fmt: skip
    segments = load_timings(path)
    assert [s.phoneme for s in segments] == ["HH", "AH", "L", "OW"]
    out = timings_coefficients(segments)
    assert out.shape[1] == 51 and len(out) >= 20
    assert out[round(0.4 * 25), JAW] > out[0, JAW]


def test_milliseconds_and_wrapped_list() -> None:
    segs = parse_timings({"phonemes": [{"phoneme": "m", "start_ms": 0, "end_ms": 80}]})
    assert segs[0].phoneme == "M" and segs[0].end == pytest.approx(0.08)


def test_bad_timings(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="does not exist"):
        load_timings(tmp_path / "none.json")
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(SpeechError, match="JSON"):
        load_timings(tmp_path / "bad.json")
    with pytest.raises(SpeechError, match="start < end"):
        parse_timings([{"phoneme": "AA", "start": 0.5, "end": 0.2}])
    with pytest.raises(SpeechError, match="unknown phoneme"):
        parse_timings([{"phoneme": "??", "start": 0, "end": 0.2}])
    with pytest.raises(SpeechError, match="no phonemes"):
        parse_timings([])


def test_a_phone_past_a_day_is_refused_when_loaded(tmp_path: Path) -> None:
    """1e12 s once allocated 728 TiB in the articulator, 100000 s 9.4 GB before the writer
    refused it: the day limit of every coefficient sequence is checked on the timings."""
    from facekit.coefficients.sequence import MAX_DURATION_S

    for end in (1e12, 100000.0, MAX_DURATION_S + 0.01):
        with pytest.raises(SpeechError, match=r"entry 0 \(AA\) ends at .* s, later than 86400 s"):
            parse_timings([{"phoneme": "AA", "start": 0, "end": end}])
    path = tmp_path / "ms.json"
    path.write_text(json.dumps([{"phoneme": "AA", "start": 0, "end": 100000}]))
    with pytest.raises(SpeechError, match="'start_ms'/'end_ms' for milliseconds"):
        load_timings(path)
    # a phone ending at the limit is kept (its rest is cut there: the next test checks it)
    segments = parse_timings([{"phoneme": "AA", "start": MAX_DURATION_S - 0.1,
                               "end": MAX_DURATION_S}])  # fmt: skip
    assert segments[0].end == MAX_DURATION_S


def test_the_rest_after_a_phone_ending_at_the_limit_is_cut_there(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The day-limit test said the trailing rest is cut at MAX_DURATION_S but never checked
    it. A day at 25 Hz is 2.16 M frames (0.9 GB of coefficients), so the cut is checked at a
    smaller limit patched in: a phone ending there gets no rest past it."""
    import facekit.speech.phoneme_timings as phoneme_timings

    monkeypatch.setattr(phoneme_timings, "MAX_DURATION_S", 2.0)
    segments = parse_timings([{"phoneme": "AA", "start": 1.5, "end": 2.0}])
    raw = timings_coefficients(segments, tail_s=0.3)
    assert (len(raw) - 1) / 25.0 <= 2.0 and len(raw) == 51, "the last frame is at the limit"
    assert len(timings_coefficients(parse_timings([{"phoneme": "AA", "start": 1.0,
                                                    "end": 1.5}]), tail_s=0.3)) == 46  # fmt: skip
