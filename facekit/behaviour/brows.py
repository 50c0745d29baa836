"""Brows and upper face: raises on pitch accents and questions, a slight squint on emphasis.

Each accent (a confirmed F0 peak, :class:`facekit.behaviour.prosody.ProsodyFrame.accent`) may
raise the brows by an amount that grows with how far the peak stands above the speaker's F0;
a phrase that ends on a rising F0 (a question) raises them further and holds the raise through
the pause; an emphasised accent (also loud) narrows the eyes slightly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import BrowConfig
from .prosody import ProsodyFrame
from .shapes import envelope

#: An accent this many speaker standard deviations high gets the full raise.
FULL_ACCENT_Z = 2.0

#: A question's raise is held this many times longer than an accent's.
QUESTION_HOLD_FACTOR = 3.0


@dataclass
class _Gesture:
    onset_s: float
    amplitude: float
    hold_s: float


class BrowGenerator:
    """Brow raises and emphasis squints for one run, frame by frame.

    Args:
        config: brow settings.
        rng: this generator's own random stream.
    """

    def __init__(self, config: BrowConfig, rng: np.random.Generator) -> None:
        self.config = config
        self.rng = rng
        self._raises: list[_Gesture] = []
        self._squints: list[_Gesture] = []
        self.raises = 0

    def step(self, t: float, prosody: ProsodyFrame, gain: float = 1.0) -> tuple[float, float]:
        """(brow raise, eye squint) in [0, 1] at time ``t``; ``gain`` scales both (arousal)."""
        config = self.config
        if prosody.accent > 0:
            strength = min(1.0, max(0.4, prosody.accent / FULL_ACCENT_Z))
            if self.rng.random() < config.accent_probability:
                self._raises.append(_Gesture(t, config.accent_raise * strength, config.hold_s))
                self.raises += 1
            if prosody.emphasis:
                self._squints.append(_Gesture(t, config.emphasis_squint, config.hold_s))
        if prosody.question:
            hold = QUESTION_HOLD_FACTOR * config.hold_s
            self._raises.append(_Gesture(t, config.question_raise, hold))
            self.raises += 1
        if not self._raises and not self._squints:
            return 0.0, 0.0
        values = []
        for gestures in (self._raises, self._squints):
            value = 0.0
            for g in gestures:
                weight = envelope(t - g.onset_s, config.attack_s, g.hold_s, config.release_s)
                value = max(value, g.amplitude * weight)
            values.append(min(1.0, value * gain))
        span = config.attack_s + config.release_s
        self._raises = [g for g in self._raises if t - g.onset_s < span + g.hold_s]
        self._squints = [g for g in self._squints if t - g.onset_s < span + g.hold_s]
        return values[0], values[1]
