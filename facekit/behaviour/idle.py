"""Idle motion that never stops: breathing.

A phase oscillator whose every cycle has its own length (normal around the mean rate, the
config's variability); inhalation lifts the head slightly and flares the nostrils. Blinks and
gaze (their own modules) go on in silence too, so a face with no input never freezes; every
idle signal is periodic or mean-reverting, so none drifts towards a limit.
"""

from __future__ import annotations

import math

import numpy as np

from .config import IdleConfig


class Breathing:
    """Breathing for one run, frame by frame.

    Args:
        config: idle settings.
        step_s: control period [s].
        rng: this generator's own random stream.
    """

    def __init__(self, config: IdleConfig, step_s: float, rng: np.random.Generator) -> None:
        self.config = config
        self.step_s = float(step_s)
        self.rng = rng
        self._phase = float(rng.uniform(0.0, 1.0))
        self._period = self._draw()

    def _draw(self) -> float:
        mean = 60.0 / self.config.breaths_per_min
        spread = self.config.variability * mean
        return float(np.clip(self.rng.normal(mean, spread), 0.5 * mean, 1.5 * mean))

    def step(self) -> tuple[float, float]:
        """(head pitch [deg], nostril flare [0, 1]) for the next frame."""
        self._phase += self.step_s / self._period
        if self._phase >= 1.0:
            self._phase -= 1.0
            self._period = self._draw()
        # inhale over the first 40 % of the cycle, exhale over the rest
        x = self._phase
        breath = (
            0.5 - 0.5 * math.cos(math.pi * x / 0.4)
            if x < 0.4
            else (0.5 + 0.5 * math.cos(math.pi * (x - 0.4) / 0.6))
        )
        # inhalation lifts the head: negative pitch is up
        return -self.config.head_pitch_deg * (breath - 0.5), self.config.nostril * breath
