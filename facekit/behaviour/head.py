"""Head motion from prosody: nods on accents, roll with the pitch contour, slow sway.

Angles are degrees ``(yaw, pitch, roll)``, pitch positive down (a nod), yaw toward the
subject's left, roll about the forward axis. The sway is Ornstein-Uhlenbeck noise (mean
reverting, so it never drifts), larger while speaking; nods follow accents; roll follows the
speaker's F0 relative to its own mean (Munhall et al. 2004); loudness leans the head forward.
The sum is squashed softly into the configured fraction of the neck's range, so the head
never sits at a limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .config import HeadConfig
from .prosody import ProsodyFrame
from .shapes import OrnsteinUhlenbeck, nod_profile

FloatArray = NDArray[np.float64]

#: An accent this many speaker standard deviations high gets the full nod.
FULL_ACCENT_Z = 2.0

#: Time constant of the prosody-driven roll and lean [s].
PROSODY_SMOOTHING_S = 0.3


@dataclass
class _Nod:
    onset_s: float
    amplitude_deg: float


def soft_limit(value: FloatArray, limit: FloatArray) -> FloatArray:
    """``limit * tanh(value / limit)`` per channel (0 where the limit is 0)."""
    return np.array(
        [m * math.tanh(float(v) / m) if m > 0 else 0.0 for v, m in zip(value, limit, strict=True)]
    )


class HeadMotion:
    """Prosody-driven head motion for one run, frame by frame.

    Args:
        config: head settings.
        step_s: control period [s].
        rng: this generator's own random stream (nod decisions).
        sway_rng: the sway's own stream (default: one spawned from ``rng``).
    """

    def __init__(
        self,
        config: HeadConfig,
        step_s: float,
        rng: np.random.Generator,
        sway_rng: np.random.Generator | None = None,
    ) -> None:
        self.config = config
        self.step_s = float(step_s)
        self.rng = rng
        sway = sway_rng if sway_rng is not None else np.random.default_rng(rng.integers(2**63))
        self._sway = OrnsteinUhlenbeck(np.array(config.sway_deg), config.sway_time_s, step_s, sway)
        self._nods: list[_Nod] = []
        self._roll = 0.0
        self._lean = 0.0
        self._gain = 1.0
        self._alpha = 1.0 - math.exp(-step_s / PROSODY_SMOOTHING_S)
        self.nods = 0

    def step(
        self, t: float, prosody: ProsodyFrame, gain: float = 1.0
    ) -> tuple[float, float, float]:
        """(yaw, pitch, roll) [deg] at time ``t``; ``gain`` scales the amplitude (arousal)."""
        config = self.config
        if prosody.accent > 0 and self.rng.random() < config.nod_probability:
            strength = min(1.0, max(0.4, prosody.accent / FULL_ACCENT_Z))
            self._nods.append(_Nod(t, config.nod_deg * strength))
            self.nods += 1
        alpha = self._alpha
        target_gain = config.speaking_gain if prosody.speaking else 1.0
        self._gain += alpha * (target_gain - self._gain)
        self._roll += alpha * (config.tilt_deg_per_std * prosody.f0_z - self._roll)
        lean = config.energy_pitch_deg * prosody.level if prosody.speaking else 0.0
        self._lean += alpha * (lean - self._lean)
        sway = self._sway.step()
        sway_yaw, sway_pitch, sway_roll = (
            self._gain * sway[0],
            self._gain * sway[1],
            self._gain * sway[2],
        )
        nod = 0.0
        if self._nods:
            nod = sum(
                n.amplitude_deg * nod_profile(t - n.onset_s, config.nod_s) for n in self._nods
            )
            self._nods = [n for n in self._nods if t - n.onset_s < config.nod_s]
        return (
            gain * sway_yaw,
            gain * (sway_pitch + nod + self._lean),
            gain * (sway_roll + self._roll),
        )
