"""Time profiles of gestures and the mean-reverting noise of slow motion, as pure functions.

Profiles take the time since a gesture's onset [s] and return its weight in [0, 1]; they are
continuous in time and sampled at each control frame, so a gesture keeps its shape whatever
the frame phase.
"""

from __future__ import annotations

import math

import numpy as np


def clamp(value: np.ndarray, low: np.ndarray | float, high: np.ndarray | float) -> np.ndarray:
    """``value`` clipped to ``[low, high]`` elementwise (cheaper than np.clip on tiny arrays)."""
    return np.minimum(np.maximum(value, low), high)


def ramp(x: float) -> float:
    """Raised-cosine ease from 0 (x <= 0) to 1 (x >= 1); steepest slope pi/2 at x = 1/2."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    return 0.5 - 0.5 * math.cos(math.pi * x)


def minimum_jerk(x: float) -> float:
    """Minimum-jerk step from 0 (x <= 0) to 1 (x >= 1) (Flash & Hogan 1985)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x))


def blink_profile(t: float, close_s: float, closed_s: float, open_s: float) -> float:
    """Eyelid closure of a blink ``t`` seconds after its onset: close, stay closed, reopen.

    Args:
        t: time since onset [s].
        close_s: closing time [s].
        closed_s: time fully closed [s].
        open_s: reopening time [s].
    """
    return envelope(t, close_s, closed_s, open_s)


def envelope(t: float, attack_s: float, hold_s: float, release_s: float) -> float:
    """Attack-hold-release weight ``t`` seconds after onset (0 before and after)."""
    if t <= 0.0:
        return 0.0
    if t < attack_s:
        return ramp(t / attack_s)
    t -= attack_s
    if t <= hold_s:
        return 1.0
    return 1.0 - ramp((t - hold_s) / release_s) if release_s > 0 else 0.0


def _nod_shape(x: float) -> float:
    # down quickly, back up more slowly (the peak comes early)
    return math.sin(math.pi * x) * (1.0 - 0.35 * min(x, 0.8))


_NOD_PEAK = max(_nod_shape(i / 1000.0) for i in range(1001))


def nod_profile(t: float, duration_s: float) -> float:
    """A nod: down and back up over ``duration_s``, peak 1 (0 outside)."""
    if t <= 0.0 or t >= duration_s:
        return 0.0
    return _nod_shape(t / duration_s) / _NOD_PEAK


class OrnsteinUhlenbeck:
    """Mean-reverting noise sampled at a fixed step (exact discretisation): never drifts.

    The generator should be this process's own: its normal draws are taken in blocks.

    Args:
        std: (C,) stationary standard deviation per channel.
        time_s: correlation time [s].
        step_s: sampling step [s].
        rng: random generator.
    """

    #: Steps of noise drawn at once.
    BLOCK = 256

    def __init__(
        self, std: np.ndarray, time_s: float, step_s: float, rng: np.random.Generator
    ) -> None:
        self.std = [float(v) for v in np.asarray(std, dtype=np.float64)]
        self.decay = math.exp(-step_s / time_s)
        self.gain = math.sqrt(1.0 - self.decay * self.decay)
        self.rng = rng
        self._noise: list[list[float]] = []
        self.value = [s * n for s, n in zip(self.std, self._draw(), strict=True)]

    def _draw(self) -> list[float]:
        if not self._noise:
            self._noise = self.rng.standard_normal((self.BLOCK, len(self.std))).tolist()[::-1]
        return self._noise.pop()

    def step(self) -> list[float]:
        """The next sample, per channel."""
        decay, gain = self.decay, self.gain
        self.value = [
            decay * v + gain * s * n
            for v, s, n in zip(self.value, self.std, self._draw(), strict=True)
        ]
        return self.value
