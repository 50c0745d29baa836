"""Emotions: names, intensities, valence/arousal, timelines (JSON/CSV) and the speech blend."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from facekit.arkit import BLENDSHAPE_NAMES, region_of
from facekit.behaviour.config import EmotionConfig
from facekit.behaviour.emotion import (
    CIRCUMPLEX,
    EMOTIONS,
    EXPRESSIONS,
    SPEECH_CHANNELS,
    EmotionEvent,
    EmotionState,
    EmotionTimeline,
    blend_emotion,
    emotion_mix,
    lip_opening,
    load_emotion_timeline,
    mix_valence_arousal,
    parse_emotion,
    valence_arousal_mix,
)
from facekit.errors import BehaviourError, InvalidChoiceError

C = {n: i for i, n in enumerate(BLENDSHAPE_NAMES)}


def test_the_seven_expressions_are_arkit_combinations() -> None:
    assert {"neutral", "happy", "sad", "angry", "surprised", "afraid", "disgusted"} <= set(EMOTIONS)
    assert EXPRESSIONS["neutral"] == {}
    for name, shapes in EXPRESSIONS.items():
        assert all(s in BLENDSHAPE_NAMES and 0 < w <= 1 for s, w in shapes.items()), name
        assert name in CIRCUMPLEX
    assert EXPRESSIONS["happy"]["mouthSmileLeft"] > 0 and EXPRESSIONS["sad"]["mouthFrownLeft"] > 0


@given(st.sampled_from(EMOTIONS), st.floats(0.0, 1.0))
def test_parse_round_trips(name: str, intensity: float) -> None:
    assert parse_emotion(f"{name}={intensity!r}") == (name, intensity)
    assert parse_emotion(f"  {name.upper()} = {intensity!r} ") == (name, intensity)


@given(st.text(max_size=20))
def test_parse_never_crashes(text: str) -> None:
    try:
        name, intensity = parse_emotion(text)
    except (BehaviourError, InvalidChoiceError):
        return
    assert name in EMOTIONS and 0.0 <= intensity <= 1.0


def test_parse_errors_say_what_is_valid() -> None:
    assert parse_emotion("happy") == ("happy", 1.0)
    with pytest.raises(InvalidChoiceError, match=r"unknown emotion 'joyful'.*happy, sad"):
        parse_emotion("joyful=0.5")
    for bad in ("happy=1.5", "happy=-0.1", "happy=nan", "happy=lots"):
        with pytest.raises(BehaviourError, match=r"\[0, 1\]"):
            parse_emotion(bad)
    with pytest.raises(BehaviourError, match="NAME=INTENSITY"):
        parse_emotion("")


def test_valence_arousal_blends_neighbours() -> None:
    v, a = CIRCUMPLEX["happy"]
    mix = valence_arousal_mix(v, a)
    assert mix[EMOTIONS.index("happy")] == pytest.approx(min(1.0, np.hypot(v, a)))
    between = valence_arousal_mix(-0.6, 0.72)  # between afraid and angry
    assert between[EMOTIONS.index("afraid")] > 0 and between[EMOTIONS.index("angry")] > 0
    assert np.count_nonzero(between) == 2
    assert not valence_arousal_mix(0.0, 0.0).any()
    assert mix_valence_arousal(emotion_mix("sad", 1.0)) == CIRCUMPLEX["sad"]
    with pytest.raises(BehaviourError, match="valence"):
        valence_arousal_mix(2.0, 0.0)


def test_state_ramps_smoothly() -> None:
    state = EmotionState()
    state.set(1.0, emotion_mix("happy", 0.8), 0.5)
    happy = EMOTIONS.index("happy")
    assert state.mix(1.0)[happy] == 0.0 and state.ramping(1.2)
    assert 0.0 < state.mix(1.25)[happy] < 0.8
    assert state.mix(1.5)[happy] == pytest.approx(0.8) and not state.ramping(1.6)


def test_timeline_files(tmp_path) -> None:  # type: ignore[no-untyped-def]
    events = [
        {"time": 0, "emotion": "happy", "intensity": 0.6},
        {"time": 2.5, "emotion": "sad", "ramp": 1},
    ]
    path = tmp_path / "t.json"
    path.write_text(json.dumps(events))
    timeline = load_emotion_timeline(path)
    assert [(e.time_s, e.emotion, e.intensity, e.ramp_s) for e in timeline.events] == [
        (0.0, "happy", 0.6, 0.5), (2.5, "sad", 1.0, 1.0),
    ]  # fmt: skip
    (tmp_path / "w.json").write_text(json.dumps({"events": events}))
    assert load_emotion_timeline(tmp_path / "w.json") == timeline
    csv = tmp_path / "t.csv"
    csv.write_text("time,emotion,intensity,ramp\n0,happy,0.6,\n2.5,sad,,1\n")
    assert load_emotion_timeline(csv) == timeline


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("time,emotion,intensity\n2,happy,0.5\n1,sad,0.5\n", "not sorted: event 1 at 1.0 s"),
        ("time,emotion,intensity\n1,happy,0.5\n1,sad,0.5\n", "not sorted"),
        ("time,emotion,intensity,ramp\n0,happy,0.5,2\n1,sad,0.5,0\n", "overlap.*ramp ends at 2.0"),
        ("time,emotion,intensity\n0,glee,0.5\n", "unknown emotion 'glee'"),
        ("time,emotion,intensity\n0,happy,2\n", r"line 2: .*\[0, 1\]"),
        ("time,emotion,intensity\nsoon,happy,0.5\n", "line 2: time must be a number"),
        ("time,emotion,intensity\n-1,happy,0.5\n", ">= 0"),
        ("when,what\n0,happy\n", "header time,emotion"),
        ("time,emotion,intensity\n", "no events"),
        ('[{"time": 0, "emotion": "happy", "colour": 1}]', "unknown field"),
        ('{"time": 0}', "list of"),
        ("[{", "not valid JSON"),
    ],
)
def test_timeline_errors(tmp_path, content: str, message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / ("t.json" if content.lstrip()[:1] in "[{" else "t.csv")
    path.write_text(content)
    with pytest.raises((BehaviourError, InvalidChoiceError), match=message):
        load_emotion_timeline(path)
    with pytest.raises(BehaviourError, match="cannot read"):
        load_emotion_timeline(tmp_path / "missing.csv")


def test_timeline_type_checks_order() -> None:
    with pytest.raises(BehaviourError, match="sorted"):
        EmotionTimeline((EmotionEvent(1.0, "happy", 1.0, 0.0), EmotionEvent(0.5, "sad", 1.0, 0.0)))


def test_blend_keeps_speech_closures_and_owns_the_upper_face() -> None:
    config = EmotionConfig()
    expression = np.clip(
        emotion_mix("disgusted", 1.0) @ _matrix() + emotion_mix("surprised", 1.0) @ _matrix(), 0, 1
    )
    closed = np.zeros(51)
    closed[C["jawOpen"]], closed[C["mouthClose"]] = 0.12, 0.12  # a /p/: jaw down, lips shut
    out = blend_emotion(closed, expression, 1.0, config, widest_opening=0.4)
    for name in SPEECH_CHANNELS:
        assert out[C[name]] == closed[C[name]], name
    assert lip_opening(out) == lip_opening(closed) == 0.0
    assert out[C["noseSneerLeft"]] == pytest.approx(0.7) and out[C["eyeWideLeft"]] > 0.5
    for name in BLENDSHAPE_NAMES:
        if region_of(name) in ("brow", "nose", "cheek") and expression[C[name]] > 0:
            assert out[C[name]] >= expression[C[name]] - 1e-12
    vowel = closed.copy()
    vowel[C["mouthClose"]] = 0.0
    vowel[C["jawOpen"]] = 0.45
    opened = blend_emotion(vowel, expression, 1.0, config, widest_opening=0.45)
    assert opened[C["mouthUpperUpLeft"]] > 0.3 and opened[C["jawOpen"]] == 0.45
    silent = blend_emotion(np.zeros(51), expression, 0.0, config)
    assert silent[C["jawOpen"]] == pytest.approx(0.25)  # surprise may drop the jaw in silence


def test_the_rest_of_the_mouth_returns_once_no_closure_is_held() -> None:
    """While speaking, shut lips fade the smile (a closure must close); once the speech has
    been silent for longer than any stop's closure, the lips at rest hold no closure and the
    smile is full again although speech still owns the jaw (the hold between phrases)."""
    config = EmotionConfig()
    expression = np.clip(emotion_mix("happy", 1.0) @ _matrix(), 0, 1)
    rest = np.zeros(51)
    rest[C["jawOpen"]] = 0.02  # lips nearly shut, below the closed threshold
    speaking = blend_emotion(rest, expression, 1.0, config, widest_opening=0.5)
    early = blend_emotion(
        rest, expression, 1.0, config, widest_opening=0.5, silence_s=0.5 * config.closure_silence_s
    )
    later = blend_emotion(
        rest, expression, 1.0, config, widest_opening=0.5, silence_s=2 * config.closure_silence_s
    )
    smile = C["mouthSmileLeft"]
    assert expression[smile] > 0.4
    assert speaking[smile] == early[smile] < 0.5 * expression[smile]
    assert later[smile] == pytest.approx(expression[smile])
    assert later[C["jawOpen"]] == rest[C["jawOpen"]]  # speech still owns the jaw
    with pytest.raises(BehaviourError, match="closure_silence_s"):
        EmotionConfig(closure_silence_s=-1.0)


def _matrix() -> np.ndarray:
    from facekit.behaviour.emotion import EXPRESSION_MATRIX

    return EXPRESSION_MATRIX


@given(
    st.integers(0, 2**32 - 1),
    st.floats(0.0, 1.0),
    st.floats(0.0, 0.6),
)
def test_blend_is_the_channel_rule_on_every_channel(
    seed: int, speech: float, widest: float
) -> None:
    """The per-frame blend (floats, touched channels only) is the array rule: a soft maximum
    weighted by each channel's role (free, lip opener gated by the speech lips, speech-owned
    released in silence); untouched channels pass through."""
    from facekit.behaviour.emotion import LIP_OPENERS, MOUTH_BIAS

    rng = np.random.default_rng(seed)
    values = rng.uniform(-0.2, 1.2, 51)
    expression = np.where(rng.random(51) < 0.4, rng.uniform(0.0, 1.0, 51), 0.0)
    config = EmotionConfig()
    out = blend_emotion(values, expression, speech, config, widest)
    closed = max(config.lip_closed_below, config.closed_fraction * widest)
    opened = max(config.lip_open_above, config.open_fraction * widest)
    gate = min(1.0, max(0.0, (lip_opening(values) - closed) / (opened - closed)))
    opener = max(1.0 - speech, gate)
    bias = max(1.0 - speech, min(1.0, max(0.0, lip_opening(values) / closed)))
    owned = np.array([n in SPEECH_CHANNELS for n in BLENDSHAPE_NAMES])
    lips = np.array([n in LIP_OPENERS for n in BLENDSHAPE_NAMES])
    rest = np.array([n in MOUTH_BIAS for n in BLENDSHAPE_NAMES])
    role = np.where(owned, 1.0 - speech, np.where(lips, opener, np.where(rest, bias, 1.0)))
    added = expression * role
    clamped = np.clip(values, 0.0, 1.0)
    expected = np.where(
        expression > 0, np.where(added > 0, 1 - (1 - clamped) * (1 - added), clamped), values
    )
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-12)
