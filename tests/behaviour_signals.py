"""Synthetic signals for the behaviour tests: speech-like audio and mouth motion with known
phrases, pauses, pitch accents and a question, at any level and noise floor."""

from __future__ import annotations

import numpy as np

RATE = 16000


def speechlike(
    phrases: list[tuple[float, float]],
    *,
    f0_hz: float = 140.0,
    gain: float = 0.1,
    noise: float = 1e-4,
    accents: list[float] | None = None,
    question_end: bool = False,
    seed: int = 0,
    total_s: float | None = None,
) -> np.ndarray:
    """Voiced phrases (harmonic complex, 4 Hz syllables) between silences with noise.

    Args:
        phrases: (start, end) seconds of each phrase.
        f0_hz: the speaker's F0 [Hz].
        gain: peak amplitude.
        noise: background noise standard deviation.
        accents: times [s] of F0 peaks (+5 semitones, 150 ms wide).
        question_end: the last phrase rises by an octave over its last 400 ms.
    """
    rng = np.random.default_rng(seed)
    end = total_s if total_s is not None else max(b for _, b in phrases) + 0.5
    t = np.arange(int(end * RATE)) / RATE
    semitones = np.zeros_like(t)
    for a in accents or []:
        semitones += 5.0 * np.exp(-0.5 * ((t - a) / 0.06) ** 2)
    if question_end:
        last = phrases[-1][1]
        rise = np.clip((t - (last - 0.4)) / 0.4, 0.0, 1.0)
        semitones += 12.0 * rise * (t <= last)
    f0 = f0_hz * 2.0 ** (semitones / 12.0)
    phase = 2 * np.pi * np.cumsum(f0) / RATE
    voice = sum(np.sin(h * phase) / h for h in range(1, 8))
    envelope = np.zeros_like(t)
    for a, b in phrases:
        inside = (t >= a) & (t < b)
        syllables = 0.55 + 0.45 * np.sin(2 * np.pi * 4.0 * (t - a)) ** 2
        envelope[inside] = syllables[inside]
    samples = gain * envelope * voice / 2.0 + noise * rng.standard_normal(len(t))
    return samples.astype(np.float32)


def mouth_motion(
    phrases: list[tuple[float, float]], total_s: float, rate: float = 25.0
) -> np.ndarray:
    """(T, 51) coefficients: jawOpen moving at 4 Hz inside the phrases, still outside."""
    from facekit.arkit import BLENDSHAPE_NAMES

    t = np.arange(int(total_s * rate)) / rate
    values = np.zeros((len(t), len(BLENDSHAPE_NAMES)))
    jaw = np.zeros_like(t)
    for a, b in phrases:
        inside = (t >= a) & (t < b)
        jaw[inside] = 0.3 * np.sin(np.pi * 4.0 * (t[inside] - a)) ** 2
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = jaw
    return values
