"""The behaviour layer: a face that looks alive while it speaks (and while it does not).

Between the coefficients (speech, a file, Live Link) and the runtime: blinks, gaze
(saccades, aversion, micro-saccades, targets with eyes first and head following), brow raises
on pitch accents and questions, head nods/tilts/sway from prosody, breathing, and emotions
blended so that speech stays readable. Causal, seeded and shaped to the robot's servos.

* :class:`Behaviour` (:mod:`.layer`): ``step`` per control frame, ``apply`` over a sequence,
  ``set_emotion``, ``set_valence_arousal``, ``set_gaze_target``.
* :class:`BehaviourConfig` (:mod:`.config`): rates, amplitudes, on/off per gesture, seed.
* :class:`ProsodyTracker`, :func:`track_prosody` (:mod:`.prosody`): voice activity, energy,
  F0, pauses, phrases, accents and questions from 16 kHz audio.
* :mod:`.emotion`: named expressions, valence/arousal, ``happy=0.6`` parsing, timelines.
* :func:`robot_capabilities` (:mod:`.robot`): what a spec lets the layer do.
* :class:`BehaviourStream` (:mod:`.stream`): prosody tapped from a live stream's audio.
"""

from __future__ import annotations

from .config import (
    BEHAVIOUR_PRESETS,
    BehaviourConfig,
    BlinkConfig,
    BrowConfig,
    EmotionConfig,
    GazeConfig,
    HeadConfig,
    IdleConfig,
    behaviour_preset,
)
from .emotion import (
    EMOTIONS,
    EXPRESSIONS,
    EmotionEvent,
    EmotionTimeline,
    load_emotion_timeline,
    parse_emotion,
)
from .layer import Behaviour, BehaviourFrame, BehaviourTrack
from .prosody import MouthActivityTracker, ProsodyFrame, ProsodyTracker, track_prosody
from .robot import RobotCapabilities, robot_capabilities
from .stream import BehaviourStream

__all__ = [
    "BEHAVIOUR_PRESETS",
    "EMOTIONS",
    "EXPRESSIONS",
    "Behaviour",
    "BehaviourConfig",
    "BehaviourFrame",
    "BehaviourStream",
    "BehaviourTrack",
    "BlinkConfig",
    "BrowConfig",
    "EmotionConfig",
    "EmotionEvent",
    "EmotionTimeline",
    "GazeConfig",
    "HeadConfig",
    "IdleConfig",
    "MouthActivityTracker",
    "ProsodyFrame",
    "ProsodyTracker",
    "RobotCapabilities",
    "behaviour_preset",
    "load_emotion_timeline",
    "parse_emotion",
    "robot_capabilities",
    "track_prosody",
]
