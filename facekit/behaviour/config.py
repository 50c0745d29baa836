"""The behaviour layer's settings: one frozen configuration with a section per gesture.

Every rate, duration and amplitude has a stated unit and a default from the literature on
conversational face and eye behaviour (cited per field). A gesture is switched off with its
section's ``enabled``; :meth:`BehaviourConfig.none` switches every gesture off (the layer then
returns its input unchanged), :func:`behaviour_preset` resolves the CLI's
``--behaviour default|none``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

from ..errors import BehaviourError, check_seed, require_choice

#: Names accepted by :func:`behaviour_preset` (``facekit ... --behaviour NAME``).
BEHAVIOUR_PRESETS: tuple[str, ...] = ("default", "none")


def _check_section(section: object) -> None:
    """Every float field finite and >= 0; probabilities and fractions in [0, 1]."""
    name = type(section).__name__
    for item in fields(section):  # type: ignore[arg-type]
        value = getattr(section, item.name)
        if isinstance(value, bool):
            continue
        if isinstance(value, int | float):
            if not (math.isfinite(value) and value >= 0.0):
                raise BehaviourError(
                    f"{name}.{item.name} must be a finite number >= 0, got {value!r}"
                )
            if item.name.endswith(("probability", "fraction")) and value > 1.0:
                raise BehaviourError(f"{name}.{item.name} must lie in [0, 1], got {value!r}")


@dataclass(frozen=True)
class BlinkConfig:
    """Spontaneous blinks.

    Rates: about 26/min in conversation, 17/min at rest and far fewer while attending to
    something (Bentivoglio et al. 1997, Mov. Disord. 12:1028); inter-blink intervals are
    right-skewed, close to log-normal (Ponder & Kennedy 1927; Doughty 2001). A blink closes in
    about 70-100 ms and opens 2-3 times slower (VanderWerf et al. 2003, J. Neurophysiol. 89).

    Attributes:
        enabled: write blinks at all.
        speaking_rate_per_min: mean spontaneous rate while speaking [1/min].
        silent_rate_per_min: mean rate in attentive silence [1/min].
        interval_sigma: log-normal shape (sigma of the log interval) [-]; 0.7 gives a
            coefficient of variation of about 0.8.
        min_interval_s: refractory time between two blink onsets (double blinks excepted) [s].
        close_s: nominal closing time [s] (stretched when the eyelid servo is slower).
        closed_s: nominal time fully closed [s] (at least one control tick, so a closed frame
            is always sampled).
        open_s: nominal opening time [s].
        double_probability: chance that a blink is followed at once by a second one.
        pause_pull_fraction: at a pause or phrase end, a blink due within this fraction of
            the mean interval is made now.
        accent_pull_fraction: the same after a stressed word (pitch accent).
        gaze_shift_deg: a saccade at least this large [deg] ...
        gaze_pull_fraction: ... brings a blink due within this fraction of the mean interval
            forward to it (gaze-evoked blinks, Evinger et al. 1994).
        max_hold_s: in mid-phrase, a due blink waits up to this long for a pause, a phrase
            end or a stressed word [s].
        jitter_s: left/right onset jitter, uniform in +-jitter_s [s].
        squint: eyeSquint that accompanies a full closure (lower lid rising) [-].
    """

    enabled: bool = True
    speaking_rate_per_min: float = 19.0
    silent_rate_per_min: float = 12.0
    interval_sigma: float = 0.7
    min_interval_s: float = 0.6
    close_s: float = 0.09
    closed_s: float = 0.04
    open_s: float = 0.2
    double_probability: float = 0.08
    pause_pull_fraction: float = 0.9
    accent_pull_fraction: float = 0.3
    gaze_shift_deg: float = 12.0
    gaze_pull_fraction: float = 0.5
    max_hold_s: float = 1.2
    jitter_s: float = 0.006
    squint: float = 0.15

    def __post_init__(self) -> None:
        _check_section(self)
        if self.speaking_rate_per_min <= 0 or self.silent_rate_per_min <= 0:
            raise BehaviourError("BlinkConfig rates must be > 0 blinks per minute")
        if self.close_s <= 0 or self.open_s <= 0:
            raise BehaviourError("BlinkConfig.close_s and open_s must be > 0 s")


@dataclass(frozen=True)
class GazeConfig:
    """Fixations, saccades, gaze aversion and micro-saccades; eye-head coordination.

    Conversational gaze: speakers look at the listener about 40 % of the time and listeners
    about 75 % (Argyle & Cook 1976); speakers look away at the start of an utterance and back
    at its end (Kendon 1967; Ho et al. 2015). Fixations last about 0.5-3 s in conversation
    (Lee, Badler & Badler 2002, "Eyes Alive"); saccade amplitudes are mostly below 15 deg
    (Bahill et al. 1975) with duration ``21 ms + 2.2 ms/deg x amplitude`` (the main sequence,
    Carpenter 1988). Micro-saccades of well under a degree recur about once or twice a
    second during a fixation (Martinez-Conde et al. 2004).

    Attributes:
        enabled: move the gaze at all.
        speaking_fixation_s: mean fixation while speaking [s].
        silent_fixation_s: mean fixation in silence [s].
        fixation_shape: gamma shape of fixation durations [-].
        min_fixation_s: shortest fixation [s].
        speaking_mutual_probability: chance a new fixation returns to the listener/target
            while speaking.
        silent_mutual_probability: the same in silence.
        amplitude_deg: mean distance of a glance from the listener/target [deg]
            (exponential).
        max_amplitude_deg: largest glance [deg].
        aversion_probability: chance of looking away at a phrase start.
        aversion_deg: size of that look-away [deg].
        return_probability: chance of looking back at a phrase end.
        microsaccade_interval_s: mean time between micro-saccades in a fixation [s].
        microsaccade_deg: their mean amplitude [deg].
        eye_comfort_deg: eye-in-head angle the eyes take alone; the head turns for the rest
            of a gaze shift [deg].
        head_fraction: share of the comfortable part that the head still takes [-].
        head_follow_s: time constant of the head following the gaze [s].
    """

    enabled: bool = True
    speaking_fixation_s: float = 1.3
    silent_fixation_s: float = 1.9
    fixation_shape: float = 4.0
    min_fixation_s: float = 0.3
    speaking_mutual_probability: float = 0.45
    silent_mutual_probability: float = 0.75
    amplitude_deg: float = 5.0
    max_amplitude_deg: float = 15.0
    aversion_probability: float = 0.7
    aversion_deg: float = 10.0
    return_probability: float = 0.85
    microsaccade_interval_s: float = 0.7
    microsaccade_deg: float = 0.4
    eye_comfort_deg: float = 15.0
    head_fraction: float = 0.25
    head_follow_s: float = 0.25

    def __post_init__(self) -> None:
        _check_section(self)
        for name in ("speaking_fixation_s", "silent_fixation_s", "fixation_shape", "head_follow_s"):
            if getattr(self, name) <= 0:
                raise BehaviourError(f"GazeConfig.{name} must be > 0")


@dataclass(frozen=True)
class BrowConfig:
    """Brow raises on pitch accents and questions, a slight squint on emphasis.

    Brow raises accompany pitch accents and mark questions (Ekman 1979; Cavé et al. 1996,
    Flecha-García 2010).

    Attributes:
        enabled: move the brows at all.
        accent_raise: browInnerUp/browOuterUp at a strong pitch accent [-].
        question_raise: the raise that marks a question (rising final F0) [-].
        emphasis_squint: eyeSquint on an emphasised (loud and accented) word [-].
        attack_s: rise time of a raise [s].
        hold_s: time held at its peak [s].
        release_s: fall time [s].
        accent_probability: chance an accent gets a raise.
    """

    enabled: bool = True
    accent_raise: float = 0.35
    question_raise: float = 0.55
    emphasis_squint: float = 0.15
    attack_s: float = 0.12
    hold_s: float = 0.15
    release_s: float = 0.4
    accent_probability: float = 0.6

    def __post_init__(self) -> None:
        _check_section(self)


@dataclass(frozen=True)
class HeadConfig:
    """Head nods and tilts from prosody, slow sway.

    Speakers nod on stressed syllables and move the head more while speaking (Hadar et al.
    1983; Graf et al. 2002 measured a few degrees); head roll follows the pitch contour
    (Munhall et al. 2004).

    Attributes:
        enabled: move the head at all.
        nod_deg: pitch of a nod on a strong accent [deg].
        nod_s: duration of a nod [s].
        nod_probability: chance an accent gets a nod.
        tilt_deg_per_std: head roll per standard deviation of F0 above the speaker's mean [deg].
        energy_pitch_deg: forward lean at full loudness [deg].
        sway_deg: (yaw, pitch, roll) standard deviation of the slow sway [deg].
        sway_time_s: correlation time of the sway (Ornstein-Uhlenbeck) [s].
        speaking_gain: sway amplitude factor while speaking (1 in silence) [-].
        range_fraction: the head's own motion stays inside this fraction of the neck's range.
    """

    enabled: bool = True
    nod_deg: float = 2.5
    nod_s: float = 0.5
    nod_probability: float = 0.5
    tilt_deg_per_std: float = 1.0
    energy_pitch_deg: float = 0.8
    sway_deg: tuple[float, float, float] = (1.6, 0.7, 0.8)
    sway_time_s: float = 1.5
    speaking_gain: float = 1.5
    range_fraction: float = 0.5

    def __post_init__(self) -> None:
        _check_section(self)
        sway = tuple(float(v) for v in self.sway_deg)
        if len(sway) != 3 or not all(math.isfinite(v) and v >= 0 for v in sway):
            raise BehaviourError(
                f"HeadConfig.sway_deg must be 3 finite numbers >= 0 (yaw, pitch, roll), got {self.sway_deg!r}"
            )
        if self.sway_time_s <= 0 or self.nod_s <= 0:
            raise BehaviourError("HeadConfig.sway_time_s and nod_s must be > 0 s")
        object.__setattr__(self, "sway_deg", sway)


@dataclass(frozen=True)
class IdleConfig:
    """Breathing, always on (also in silence).

    Resting breathing is 12-20 breaths per minute with cycle-to-cycle variability.

    Attributes:
        enabled: breathe at all.
        breaths_per_min: mean breathing rate [1/min].
        variability: relative standard deviation of a cycle's length [-].
        head_pitch_deg: head pitch swing over a breath [deg].
        nostril: noseSneer at full inhalation [-].
    """

    enabled: bool = True
    breaths_per_min: float = 15.0
    variability: float = 0.15
    head_pitch_deg: float = 0.35
    nostril: float = 0.04

    def __post_init__(self) -> None:
        _check_section(self)
        if self.breaths_per_min <= 0:
            raise BehaviourError("IdleConfig.breaths_per_min must be > 0")


@dataclass(frozen=True)
class EmotionConfig:
    """Emotion blending.

    Attributes:
        enabled: show emotions at all.
        ramp_s: default ramp time of an emotion change [s].
        lip_closed_below: speech lip opening (coefficient units) at or below which the lips
            always count as closed: emotion adds nothing that parts them [-].
        lip_open_above: opening above which emotion may bias the lips fully [-].
        closed_fraction: the lips also count as closed below this fraction of the speech's
            own recent widest opening (so the threshold follows the speaker and the model).
        open_fraction: and as fully open above this fraction of it.
        speech_hold_s: silence after speech during which speech still owns the jaw and the
            closures (pauses between phrases stay speech's) [s].
        speech_release_s: then the hand-over to the emotion takes this long [s].
        closure_silence_s: silence after which the speech lips hold no closure, so the rest of
            the mouth (smile, frown, ...) is biased fully again however shut the lips are (a
            stop's closure is shorter; without this a face that stops speaking with its lips
            at rest would not smile until the hand-over) [s].
    """

    enabled: bool = True
    ramp_s: float = 0.5
    lip_closed_below: float = 0.03
    lip_open_above: float = 0.12
    closed_fraction: float = 0.4
    open_fraction: float = 0.75
    speech_hold_s: float = 1.0
    speech_release_s: float = 0.5
    closure_silence_s: float = 0.2

    def __post_init__(self) -> None:
        _check_section(self)
        if (
            self.lip_open_above <= self.lip_closed_below
            or self.open_fraction <= self.closed_fraction
        ):
            raise BehaviourError(
                "EmotionConfig.lip_open_above must exceed lip_closed_below and open_fraction "
                f"must exceed closed_fraction, got lip_closed_below={self.lip_closed_below!r}, "
                f"lip_open_above={self.lip_open_above!r}, closed_fraction="
                f"{self.closed_fraction!r}, open_fraction={self.open_fraction!r}"
            )


@dataclass(frozen=True)
class BehaviourConfig:
    """Everything the behaviour layer does, in one object.

    Attributes:
        seed: seed of the layer's random generator, any integer >= 0 (numpy's
            ``SeedSequence``); the same seed and input give the same output, frame for frame.
        blinks, gaze, brows, head, idle, emotion: one section per gesture.
    """

    seed: int = 0
    blinks: BlinkConfig = field(default_factory=BlinkConfig)
    gaze: GazeConfig = field(default_factory=GazeConfig)
    brows: BrowConfig = field(default_factory=BrowConfig)
    head: HeadConfig = field(default_factory=HeadConfig)
    idle: IdleConfig = field(default_factory=IdleConfig)
    emotion: EmotionConfig = field(default_factory=EmotionConfig)

    def __post_init__(self) -> None:
        check_seed(self.seed, BehaviourError, most=None)  # SeedSequence: any integer >= 0
        for name, kind in (
            ("blinks", BlinkConfig), ("gaze", GazeConfig), ("brows", BrowConfig),
            ("head", HeadConfig), ("idle", IdleConfig), ("emotion", EmotionConfig),
        ):  # fmt: skip
            if not isinstance(getattr(self, name), kind):
                raise BehaviourError(f"BehaviourConfig.{name} must be a {kind.__name__}")

    @classmethod
    def none(cls, seed: int = 0) -> BehaviourConfig:
        """Every gesture off: the layer returns its input unchanged."""
        return cls(
            seed=seed,
            blinks=BlinkConfig(enabled=False),
            gaze=GazeConfig(enabled=False),
            brows=BrowConfig(enabled=False),
            head=HeadConfig(enabled=False),
            idle=IdleConfig(enabled=False),
            emotion=EmotionConfig(enabled=False),
        )

    @property
    def active(self) -> bool:
        """True if any gesture is on."""
        return any(
            getattr(self, name).enabled
            for name in ("blinks", "gaze", "brows", "head", "idle", "emotion")
        )

    def with_seed(self, seed: int) -> BehaviourConfig:
        """The same configuration with another seed."""
        return replace(self, seed=seed)


def behaviour_preset(name: str, seed: int = 0) -> BehaviourConfig:
    """The configuration named by ``--behaviour``: ``default`` or ``none``.

    Raises:
        InvalidChoiceError: another name (the message lists the valid ones).
    """
    require_choice("behaviour preset", name, BEHAVIOUR_PRESETS)
    return BehaviourConfig(seed=seed) if name == "default" else BehaviourConfig.none(seed)
