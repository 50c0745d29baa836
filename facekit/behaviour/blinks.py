"""Spontaneous blinks placed at pauses, phrase ends and after stressed words, robot-paced.

A renewal process: each blink's successor is drawn from a log-normal inter-blink interval
(counted from the time the blink was due, so moving blinks does not change the rate) whose
mean follows the speaking state (:class:`facekit.behaviour.config.BlinkConfig`). Blinks
gravitate to the moments people blink at in conversation (pauses, phrase ends, after stressed
words; Ponder & Kennedy 1927, Nakano & Kitazawa 2010): a blink due soon is brought forward to
such a moment, and one due in mid-phrase waits for one (up to ``max_hold_s``). Some blinks are
doubled. Both eyes close together with a small left/right onset jitter.

Robot pacing: a blink never closes faster than the slower eyelid servo can follow at its rated
speed (:attr:`RobotCapabilities.blink_close_min_s`), and stays closed for at least one
control tick, so at the control rate every blink shows one fully closed frame instead of
being cut into a twitch by the servo's rate limit; its opening keeps the natural ratio to the
closing (slower).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .config import BlinkConfig
from .prosody import ProsodyFrame
from .robot import RobotCapabilities
from .shapes import blink_profile

FloatArray = NDArray[np.float64]

#: The opening lasts at least this many times the closing (eyelids open 2-3x slower).
OPEN_TO_CLOSE_RATIO = 1.8


@dataclass(frozen=True)
class BlinkTiming:
    """The shape every blink of a run gets.

    Attributes:
        close_s: closing time [s] (the config's, stretched to the eyelid servo).
        closed_s: time fully closed [s].
        open_s: opening time [s].
        stretched: True when the robot's eyelid servo forced a slower closing.
    """

    close_s: float
    closed_s: float
    open_s: float
    stretched: bool

    @property
    def duration_s(self) -> float:
        """Whole blink [s]."""
        return self.close_s + self.closed_s + self.open_s


def blink_timing(config: BlinkConfig, robot: RobotCapabilities) -> BlinkTiming:
    """Blink durations for a robot: the config's, stretched to what its eyelids can follow."""
    servo = float(np.max(robot.blink_close_min_s, initial=0.0))
    close = max(config.close_s, servo)
    closed = max(config.closed_s, 1.0 / robot.rate_hz)
    opening = max(config.open_s, OPEN_TO_CLOSE_RATIO * close)
    return BlinkTiming(close, closed, opening, servo > config.close_s)


@dataclass
class _Blink:
    onset_s: tuple[float, float]
    amplitude: tuple[float, float]


class BlinkGenerator:
    """Blinks for one run, frame by frame.

    Args:
        config: blink settings.
        robot: the robot's eyelid speed and control rate.
        rng: this generator's own random stream.
    """

    def __init__(
        self, config: BlinkConfig, robot: RobotCapabilities, rng: np.random.Generator
    ) -> None:
        self.config = config
        self.timing = blink_timing(config, robot)
        self.rng = rng
        self._active: list[_Blink] = []
        self._due: float | None = None
        self._mean: float | None = None
        self._last_onset = -math.inf
        self.count = 0

    def _interval(self, mean_s: float) -> float:
        sigma = self.config.interval_sigma
        mu = math.log(mean_s) - 0.5 * sigma * sigma
        return max(self.config.min_interval_s, float(self.rng.lognormal(mu, sigma)))

    def _start(self, t: float) -> None:
        jitter = float(self.rng.uniform(-self.config.jitter_s, self.config.jitter_s))
        onsets = (t + max(0.0, -jitter), t + max(0.0, jitter))
        amplitude = tuple(1.0 - float(a) for a in self.rng.uniform(0.0, 0.03, 2))
        self._active.append(_Blink(onsets, (amplitude[0], amplitude[1])))
        self.count += 1

    def step(
        self, t: float, prosody: ProsodyFrame, rate_scale: float = 1.0, gaze_shift_deg: float = 0.0
    ) -> tuple[float, float]:
        """Eyelid closure (left, right) in [0, 1] at time ``t``.

        Args:
            t: frame time [s].
            prosody: the frame's prosody (speaking, pauses, accents).
            rate_scale: factor on the blink rate (arousal raises it).
            gaze_shift_deg: size of a saccade starting on this frame [deg]; large gaze
                shifts bring a due blink forward (gaze-evoked blinks, Evinger et al. 1994).
        """
        config = self.config
        rate = config.speaking_rate_per_min if prosody.speaking else config.silent_rate_per_min
        mean = 60.0 / (rate * max(rate_scale, 1e-3))
        if self._due is None or self._mean is None:
            self._due = t + float(self.rng.uniform(0.2, 1.0)) * self._interval(mean)
        elif mean != self._mean:  # the rate changed: the remaining wait scales with it
            self._due = t + max(0.0, self._due - t) * mean / self._mean
        self._mean = mean
        busy = bool(self._active) and any(
            t < b.onset_s[0] + self.timing.duration_s for b in self._active
        )
        if not busy and t - self._last_onset >= config.min_interval_s:
            wait = self._due - t
            fire = (
                (prosody.phrase_end and wait <= config.pause_pull_fraction * mean)
                or (prosody.accent > 0 and wait <= config.accent_pull_fraction * mean)
                or (
                    gaze_shift_deg >= config.gaze_shift_deg
                    and wait <= config.gaze_pull_fraction * mean
                )
                or (wait <= 0 and (not prosody.speaking or -wait >= config.max_hold_s))
            )
            if fire:
                self._start(t)
                self._last_onset = t
                # the schedule renews from the due time, not the blink: pulling a blink to a
                # pause or holding it for one moves that blink, not the long-run rate
                self._due = max(self._due, t - config.max_hold_s) + self._interval(mean)
                if self.rng.random() < config.double_probability:
                    second = (
                        t + self.timing.close_s + self.timing.closed_s + 0.5 * self.timing.open_s
                    )
                    self._start(second)
        if not self._active:
            return (0.0, 0.0)
        timing = self.timing
        left = right = 0.0
        for blink in self._active:
            (onset_left, onset_right), (amp_left, amp_right) = blink.onset_s, blink.amplitude
            profile = (timing.close_s, timing.closed_s, timing.open_s)
            left = max(left, amp_left * blink_profile(t - onset_left, *profile))
            right = max(right, amp_right * blink_profile(t - onset_right, *profile))
        self._active = [b for b in self._active if t < max(b.onset_s) + timing.duration_s]
        return (left, right)
