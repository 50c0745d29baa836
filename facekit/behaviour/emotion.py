"""Emotions: named ARKit expressions, valence/arousal, timelines, and blending with speech.

The expressions follow the prototypes of the Facial Action Coding System (Ekman & Friesen
1978; action units mapped to the ARKit shapes that show them), e.g. happy = AU6 + AU12
(cheekSquint, mouthSmile), sad = AU1 + AU4 + AU15 (browInnerUp, browDown, mouthFrown),
surprised = AU1 + AU2 + AU5 + AU26, afraid = AU1 + AU2 + AU4 + AU5 + AU20 + AU26,
angry = AU4 + AU5 + AU7 + AU24, disgusted = AU9 + AU10 (+ AU4). Each also has a place on
Russell's (1980) circumplex, so an emotion can be set by valence and arousal too.

Blending keeps speech readable (:func:`blend_emotion`): emotion owns the upper face (eyes,
brows, cheeks, nose; combined with the input by a soft maximum), biases the rest of the mouth
(smile, frown, dimple, stretch, shrug), never touches the jaw and the lip closures while speech
owns them, and never parts lips that the speech holds closed (b, m, p): the lip openers act
only where the speech lips are apart, and the rest of the mouth fades out as they close.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, region_of
from ..errors import BehaviourError, InvalidChoiceError
from ..tolerances import TIME_SLACK_S
from .config import EmotionConfig

FloatArray = NDArray[np.float64]


def _both(name: str, weight: float) -> dict[str, float]:
    return {f"{name}Left": weight, f"{name}Right": weight}


#: ARKit weights of each named expression at intensity 1.
EXPRESSIONS: dict[str, dict[str, float]] = {
    "neutral": {},
    "happy": {
        **_both("mouthSmile", 0.7), **_both("cheekSquint", 0.5), **_both("eyeSquint", 0.3),
        **_both("mouthDimple", 0.15),
    },
    "sad": {
        "browInnerUp": 0.7, **_both("browDown", 0.25), **_both("mouthFrown", 0.55),
        "mouthShrugLower": 0.3, **_both("eyeSquint", 0.1),
    },
    "angry": {
        **_both("browDown", 0.8), **_both("eyeSquint", 0.35), **_both("eyeWide", 0.15),
        **_both("noseSneer", 0.25), **_both("mouthFrown", 0.3), **_both("mouthPress", 0.35),
    },
    "surprised": {
        "browInnerUp": 0.8, **_both("browOuterUp", 0.8), **_both("eyeWide", 0.7),
        "jawOpen": 0.25,
    },
    "afraid": {
        "browInnerUp": 0.85, **_both("browOuterUp", 0.45), **_both("browDown", 0.2),
        **_both("eyeWide", 0.7), **_both("mouthStretch", 0.5), "jawOpen": 0.12,
    },
    "disgusted": {
        **_both("noseSneer", 0.7), **_both("mouthUpperUp", 0.45), **_both("browDown", 0.45),
        **_both("eyeSquint", 0.3), **_both("cheekSquint", 0.35), "mouthShrugUpper": 0.2,
        **_both("mouthFrown", 0.2),
    },
}  # fmt: skip

#: The named emotions, in order.
EMOTIONS: tuple[str, ...] = tuple(EXPRESSIONS)

#: (valence, arousal) of each emotion in [-1, 1]^2 (Russell 1980's circumplex).
CIRCUMPLEX: dict[str, tuple[float, float]] = {
    "neutral": (0.0, 0.0),
    "happy": (0.85, 0.35),
    "surprised": (0.25, 0.9),
    "afraid": (-0.45, 0.8),
    "angry": (-0.7, 0.6),
    "disgusted": (-0.8, 0.25),
    "sad": (-0.7, -0.5),
}

#: (E, 51) expression matrix in :data:`EMOTIONS` order.
EXPRESSION_MATRIX: FloatArray = np.zeros((len(EMOTIONS), len(BLENDSHAPE_NAMES)))
for _e, _name in enumerate(EMOTIONS):
    for _shape, _weight in EXPRESSIONS[_name].items():
        EXPRESSION_MATRIX[_e, BLENDSHAPE_NAMES.index(_shape)] = _weight

#: Channels speech owns while it speaks: the jaw and every lip closure or rounding.
SPEECH_CHANNELS: tuple[str, ...] = (
    "jawOpen", "jawForward", "jawLeft", "jawRight", "mouthClose", "mouthFunnel", "mouthPucker",
    "mouthRollLower", "mouthRollUpper", "mouthPressLeft", "mouthPressRight", "mouthLeft",
    "mouthRight",
)  # fmt: skip

#: Channels that part the lips: emotion adds them only where the speech mouth is open.
LIP_OPENERS: tuple[str, ...] = (
    "mouthUpperUpLeft", "mouthUpperUpRight", "mouthLowerDownLeft", "mouthLowerDownRight",
    "mouthShrugUpper",
)  # fmt: skip

#: The rest of the mouth (smile, frown, dimple, stretch, lower shrug): emotion biases them
#: fully while the speech lips are apart and fades them out as the lips close (below the
#: closed threshold): on a real rig each of them parts the lips a little (angry's frown and
#: afraid's stretch left 1 mm gaps at 2 of 13 bilabials of a transcript-driven clip).
MOUTH_BIAS: tuple[str, ...] = tuple(
    n for n in BLENDSHAPE_NAMES
    if region_of(n) == "mouth" and n not in SPEECH_CHANNELS and n not in LIP_OPENERS
)  # fmt: skip

_SPEECH = np.array([n in SPEECH_CHANNELS for n in BLENDSHAPE_NAMES])
_OPENERS = np.array([n in LIP_OPENERS for n in BLENDSHAPE_NAMES])
_BIAS = np.array([n in MOUTH_BIAS for n in BLENDSHAPE_NAMES])
_FREE = ~(_SPEECH | _OPENERS | _BIAS)  # the upper face: a soft maximum
_FREE_WEIGHT = _FREE.astype(np.float64)
_BIAS_WEIGHT = _BIAS.astype(np.float64)
_OPENER_WEIGHT = _OPENERS.astype(np.float64)
_SPEECH_WEIGHT = _SPEECH.astype(np.float64)
_JAW = BLENDSHAPE_NAMES.index("jawOpen")
_CLOSE = BLENDSHAPE_NAMES.index("mouthClose")
_LIPS = [BLENDSHAPE_NAMES.index(n) for n in LIP_OPENERS]


def emotion_index(name: str) -> int:
    """Position of a named emotion in :data:`EMOTIONS`.

    Raises:
        InvalidChoiceError: an unknown name (the message lists the valid ones).
    """
    key = name.strip().lower()
    if key not in EXPRESSIONS:
        raise InvalidChoiceError("emotion", name, EMOTIONS)
    return EMOTIONS.index(key)


def _check_number(value: object, what: str, high: float, kind: str, span: str) -> float:
    """``value`` as a finite float in ``[0, high]``; ``kind`` and ``span`` word the errors."""
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise BehaviourError(f"{what} must be {kind}, got {value!r}") from None
    if not (math.isfinite(number) and 0.0 <= number <= high):
        raise BehaviourError(f"{what} must lie in {span}, got {value!r}")
    return number


def check_intensity(value: object, what: str = "emotion intensity") -> float:
    """``value`` as a float in [0, 1].

    Raises:
        BehaviourError: not a number, or outside [0, 1].
    """
    return _check_number(value, what, 1.0, "a number in [0, 1]", "[0, 1]")


def check_ramp(value: object, what: str = "emotion ramp") -> float:
    """``value`` as a float number of seconds in [0, 60].

    Raises:
        BehaviourError: not a number, or outside [0, 60] s.
    """
    return _check_number(value, what, 60.0, "a number of seconds", "[0, 60] s")


def emotion_mix(name: str, intensity: float = 1.0) -> FloatArray:
    """(E,) weights of one named emotion at an intensity."""
    mix = np.zeros(len(EMOTIONS))
    mix[emotion_index(name)] = check_intensity(intensity)
    return mix


def valence_arousal_mix(valence: float, arousal: float) -> FloatArray:
    """(E,) weights for a point of the circumplex: the two neighbouring emotions by angle.

    The intensity is the point's distance from the centre (at most 1).

    Raises:
        BehaviourError: valence or arousal not finite numbers in [-1, 1].
    """
    for what, value in (("valence", valence), ("arousal", arousal)):
        if not (isinstance(value, int | float) and math.isfinite(value) and -1 <= value <= 1):
            raise BehaviourError(f"{what} must be a number in [-1, 1], got {value!r}")
    radius = min(1.0, math.hypot(valence, arousal))
    mix = np.zeros(len(EMOTIONS))
    if radius == 0.0:
        return mix
    angle = math.atan2(arousal, valence)
    named = [
        (math.atan2(a, v), EMOTIONS.index(n)) for n, (v, a) in CIRCUMPLEX.items() if n != "neutral"
    ]
    named.sort()
    for k, (lower, i) in enumerate(named):
        upper, j = named[(k + 1) % len(named)]
        span = (upper - lower) % (2 * math.pi)
        offset = (angle - lower) % (2 * math.pi)
        if offset <= span:
            share = offset / span if span > 0 else 0.0
            mix[i] += radius * (1.0 - share)
            mix[j] += radius * share
            return mix
    raise AssertionError("the circumplex covers every angle")  # pragma: no cover


_CIRCUMPLEX = np.array([CIRCUMPLEX[n] for n in EMOTIONS])


def mix_valence_arousal(mix: FloatArray) -> tuple[float, float]:
    """(valence, arousal) of a mix of emotions (weighted sum, clipped to [-1, 1])."""
    v, a = (float(x) for x in mix @ _CIRCUMPLEX)
    return min(1.0, max(-1.0, v)), min(1.0, max(-1.0, a))


def parse_emotion(text: str) -> tuple[str, float]:
    """``"happy=0.6"`` (or ``"happy"``, intensity 1) -> ("happy", 0.6).

    Raises:
        InvalidChoiceError: an unknown emotion (lists the valid ones).
        BehaviourError: an intensity that is no number in [0, 1].
    """
    if not isinstance(text, str) or not text.strip():
        raise BehaviourError(
            f"an emotion is NAME or NAME=INTENSITY (e.g. happy=0.6), got {text!r}; "
            f"names: {', '.join(EMOTIONS)}"
        )
    name, sep, value = text.partition("=")
    index = emotion_index(name)
    intensity = check_intensity(value.strip(), f"intensity of {name.strip()!r}") if sep else 1.0
    return EMOTIONS[index], intensity


@dataclass(frozen=True)
class EmotionEvent:
    """One change of emotion on a timeline.

    Attributes:
        time_s: when the change starts [s].
        emotion: one of :data:`EMOTIONS`.
        intensity: in [0, 1].
        ramp_s: time to reach it from the previous emotion [s].
    """

    time_s: float
    emotion: str
    intensity: float
    ramp_s: float

    def __post_init__(self) -> None:
        if not (
            isinstance(self.time_s, int | float) and math.isfinite(self.time_s) and self.time_s >= 0
        ):
            raise BehaviourError(
                f"emotion event time must be a finite number of seconds >= 0, got {self.time_s!r}"
            )
        object.__setattr__(self, "time_s", float(self.time_s))
        object.__setattr__(self, "emotion", EMOTIONS[emotion_index(self.emotion)])
        object.__setattr__(self, "intensity", check_intensity(self.intensity))
        object.__setattr__(self, "ramp_s", check_ramp(self.ramp_s))


@dataclass(frozen=True)
class EmotionTimeline:
    """Emotion changes in time order, none starting before the previous one's ramp ends.

    Raises:
        BehaviourError: events out of order, or overlapping (a change starting while the
            previous one still ramps).
    """

    events: tuple[EmotionEvent, ...]

    def __post_init__(self) -> None:
        events = tuple(self.events)
        for k in range(1, len(events)):
            before, event = events[k - 1], events[k]
            if event.time_s <= before.time_s:
                raise BehaviourError(
                    f"emotion timeline is not sorted: event {k} at {event.time_s} s follows "
                    f"event {k - 1} at {before.time_s} s; events must be in strictly increasing time"
                )
            if event.time_s < before.time_s + before.ramp_s - TIME_SLACK_S:
                raise BehaviourError(
                    f"emotion timeline events overlap: event {k} ({event.emotion} at "
                    f"{event.time_s} s) starts before event {k - 1}'s ramp ends at "
                    f"{before.time_s + before.ramp_s} s"
                )
        object.__setattr__(self, "events", events)


def _event(row: dict[str, object], where: str, default_ramp_s: float) -> EmotionEvent:
    known = {"time", "emotion", "intensity", "ramp"}
    unknown = sorted(set(row) - known)
    if unknown:
        raise BehaviourError(
            f"{where}: unknown field(s) {unknown}; fields: time, emotion, intensity, ramp"
        )
    for field_name in ("time", "emotion"):
        if row.get(field_name) in (None, ""):
            raise BehaviourError(f"{where}: missing {field_name!r}")
    try:
        time_s = float(row["time"])  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise BehaviourError(
            f"{where}: time must be a number of seconds, got {row['time']!r}"
        ) from None
    intensity = row.get("intensity")
    ramp = row.get("ramp")
    try:
        return EmotionEvent(
            time_s,
            str(row["emotion"]),
            check_intensity(1.0 if intensity in (None, "") else intensity),
            check_ramp(default_ramp_s if ramp in (None, "") else ramp),
        )
    except BehaviourError as error:
        raise BehaviourError(f"{where}: {error}") from None


def load_emotion_timeline(path: str | Path, default_ramp_s: float = 0.5) -> EmotionTimeline:
    """An emotion timeline from JSON or CSV.

    JSON: a list (or ``{"events": [...]}``) of ``{"time": s, "emotion": name,
    "intensity": 0..1, "ramp": s}``; CSV: header ``time,emotion,intensity[,ramp]``.
    ``intensity`` defaults to 1 and ``ramp`` to ``default_ramp_s``.

    Raises:
        BehaviourError: unreadable file, malformed rows (named by number), unsorted or
            overlapping events.
        InvalidChoiceError: an unknown emotion.
    """
    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise BehaviourError(f"{file}: cannot read the emotion timeline ({error})") from None
    rows: list[dict[str, object]]
    if file.suffix.lower() == ".json" or text.lstrip().startswith(("[", "{")):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise BehaviourError(f"{file}: not valid JSON ({error})") from None
        if isinstance(data, dict):
            data = data.get("events")
        if not isinstance(data, list) or not all(isinstance(r, dict) for r in data):
            raise BehaviourError(
                f"{file}: a JSON timeline is a list of {{time, emotion, intensity, ramp}} objects "
                '(or {"events": [...]})'
            )
        rows = data
        where = [f"{file}: event {k}" for k in range(len(rows))]
    else:
        reader = csv.DictReader(text.splitlines())
        header = [h.strip().lower() for h in (reader.fieldnames or [])]
        if "time" not in header or "emotion" not in header:
            raise BehaviourError(
                f"{file}: a CSV timeline needs the header time,emotion,intensity[,ramp], got {header}"
            )
        rows = [
            {k.strip().lower(): (v.strip() if isinstance(v, str) else v) for k, v in r.items() if k}
            for r in reader
        ]
        where = [f"{file}: line {k + 2}" for k in range(len(rows))]
    if not rows:
        raise BehaviourError(f"{file}: the emotion timeline has no events")
    events = tuple(_event(r, w, default_ramp_s) for r, w in zip(rows, where, strict=True))
    try:
        return EmotionTimeline(events)
    except BehaviourError as error:
        raise BehaviourError(f"{file}: {error}") from None


class EmotionState:
    """The current mix of emotions, ramping between settings (smooth in time)."""

    def __init__(self) -> None:
        self._from = np.zeros(len(EMOTIONS))
        self._to = np.zeros(len(EMOTIONS))
        self._start = 0.0
        self._ramp = 0.0

    def ramping(self, t: float) -> bool:
        """Whether the mix still changes at time ``t``."""
        return self._ramp > 0.0 and t < self._start + self._ramp

    def mix(self, t: float) -> FloatArray:
        """(E,) weights at time ``t``."""
        if not self.ramping(t):
            return self._to.copy()
        x = max(0.0, (t - self._start) / self._ramp)
        share = 0.5 - 0.5 * math.cos(math.pi * x)
        return self._from + (self._to - self._from) * share

    def set(self, t: float, mix: FloatArray, ramp_s: float) -> None:
        """Ramp from the mix shown at ``t`` to ``mix`` over ``ramp_s`` seconds."""
        self._from = self.mix(t)
        self._to = np.asarray(mix, dtype=np.float64).copy()
        self._start, self._ramp = float(t), float(ramp_s)


def lip_opening(values: FloatArray | list[float]) -> float:
    """How far a frame's lips are apart, in coefficient units (0: closed).

    The jaw's opening less what ``mouthClose`` takes back, plus the lips' own parting.
    """
    jaw = float(values[_JAW]) - float(values[_CLOSE])
    jaw = jaw if jaw > 0.0 else 0.0  # max(0.0, jaw)
    a, b, c, d = _LIPS[:4]
    return jaw + 0.25 * (float(values[a]) + float(values[b]) + float(values[c]) + float(values[d]))


def _lip_gates(
    lips: float,
    speech_weight: float,
    config: EmotionConfig,
    widest_opening: float,
    silence_s: float = 0.0,
) -> tuple[float, float, float]:
    """(opener, bias, speech): how far lip openers may act (1 where the speech lips are
    apart, or speech has let go), how far the rest of the mouth may (1 unless the speech
    lips are closing: 0 when shut, rising to 1 at the closed threshold; 1 again after
    ``config.closure_silence_s`` of silence, when no closure is being held), and how much
    speech owns the mouth, all in [0, 1]."""
    # per-frame: CPython's max(a, b) is ``b if b > a else a`` and min(a, b) ``b if b < a
    # else a``, written out (the same floats, a fraction of the calls' cost)
    low, scaled = config.lip_closed_below, config.closed_fraction * widest_opening
    closed = scaled if scaled > low else low
    low, scaled = config.lip_open_above, config.open_fraction * widest_opening
    opened = scaled if scaled > low else low
    gate = (lips - closed) / (opened - closed)
    speech = float(speech_weight)
    speech = speech if speech > 0.0 else 0.0
    speech = speech if speech < 1.0 else 1.0  # min(1.0, max(0.0, speech_weight))
    release = 1.0 - speech
    bias = lips / closed
    bias = bias if bias > 0.0 else 0.0
    bias = bias if bias < 1.0 else 1.0
    bias = bias if bias > release else release  # max(release, min(1.0, max(0.0, .)))
    if silence_s > config.closure_silence_s:
        bias = 1.0
    gate = gate if gate > 0.0 else 0.0
    gate = gate if gate < 1.0 else 1.0
    opener = gate if gate > release else release
    return opener, bias, speech


class ExpressionBlend:
    """An expression prepared for blending frame after frame (:func:`blend_emotion`'s rule).

    Holds the channels the expression touches with their weight and role, so a frame costs a
    few float operations per touched channel and no array.

    Args:
        expression: (51,) the emotion's weights in [0, 1].
    """

    def __init__(self, expression: FloatArray) -> None:
        weights = np.asarray(expression, dtype=np.float64)
        columns = np.nonzero(weights > 0)[0]
        #: the touched channels, in order
        self.columns: tuple[int, ...] = tuple(int(c) for c in columns)
        self._rows = [
            (c, float(weights[c]), float(_FREE_WEIGHT[c]), float(_OPENER_WEIGHT[c]),
             float(_BIAS_WEIGHT[c]), float(_SPEECH_WEIGHT[c]))
            for c in self.columns
        ]  # fmt: skip

    def apply(
        self,
        values: list[float],
        out: FloatArray | None,
        speech_weight: float,
        config: EmotionConfig,
        widest_opening: float,
        opening: float,
        silence_s: float = 0.0,
    ) -> None:
        """Blend into one frame in place: ``values`` (51 floats, read and updated) and ``out``
        ((51,) array, updated), the touched channels clamped to [0, 1] first.

        Args:
            values: the frame as a list (speech and the other gestures).
            out: the same frame as an array, or None (only ``values`` is updated).
            speech_weight: 1 while speech owns the mouth, 0 in silence (ramps between).
            config: the lip-closure thresholds.
            widest_opening: the speech's recent widest :func:`lip_opening`.
            opening: the speech frame's own :func:`lip_opening`.
            silence_s: how long the speech has been silent (0 while speaking) [s].
        """
        opener, bias, speech = _lip_gates(opening, speech_weight, config, widest_opening, silence_s)
        release = 1.0 - speech
        for column, weight, free, openers, biased, owned in self._rows:
            value = values[column]
            value = 1.0 if value > 1.0 else (0.0 if value < 0.0 else value)  # min(max(, 0), 1)
            added = weight * (free + opener * openers + bias * biased + release * owned)
            if added > 0.0:
                value = 1.0 - (1.0 - value) * (1.0 - added)
            values[column] = value
            if out is not None:
                out[column] = value


def blend_emotion(
    values: FloatArray,
    expression: FloatArray,
    speech_weight: float,
    config: EmotionConfig,
    widest_opening: float = 0.0,
    *,
    opening: float | None = None,
    silence_s: float = 0.0,
) -> FloatArray:
    """Coefficients (51,) with an expression (51,) blended in, keeping speech readable.

    Args:
        values: the frame (speech and the other gestures), in [0, 1].
        expression: the emotion's weights (51,), in [0, 1].
        speech_weight: 1 while speech owns the mouth, 0 in silence (ramps between).
        config: the lip-closure thresholds.
        widest_opening: the speech's recent widest :func:`lip_opening`; the closure
            thresholds scale with it (``config.closed_fraction``, ``open_fraction``).
        opening: the speech frame's :func:`lip_opening` (default: that of ``values``).
        silence_s: how long the speech has been silent (0 while speaking); after
            ``config.closure_silence_s`` the rest of the mouth is biased fully [s].

    Returns:
        (51,) blended: a soft maximum ``1 - (1 - a)(1 - b)`` of input and emotion on the
        upper face and the rest of the mouth (:data:`MOUTH_BIAS`, fading out as the speech
        lips shut); the jaw and closures take the emotion only as far as speech does not own
        them; lip openers only where the speech lips are apart.
        The channels the expression touches come out clamped to [0, 1]; the others as they
        are.
    """
    out = np.array(values, dtype=np.float64)
    work = out.tolist()
    lips = lip_opening(work) if opening is None else opening
    ExpressionBlend(expression).apply(
        work, out, speech_weight, config, widest_opening, lips, silence_s
    )
    return out


def upper_face_channels() -> tuple[str, ...]:
    """The channels emotion owns (eyes, brows, cheeks, nose)."""
    return tuple(n for n in BLENDSHAPE_NAMES if region_of(n) in ("eye", "brow", "cheek", "nose"))
