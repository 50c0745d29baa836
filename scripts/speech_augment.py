"""Augmentation of synthesised speech with exact phone timings (training and held-out tests).

Every transform keeps the phone timings exact: speed changes scale them, padding shifts them,
the rest (level, spectral tilt, room reverberation, telephone band, noise, babble) leaves time
alone. Used by ``scripts/train_speech_default.py`` and ``benchmarks/bench_speech_default.py``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import NamedTuple

import numpy as np
import soundfile
import soxr

from facekit.errors import SpeechError
from facekit.speech.frontends.phonemes import PhonemeSegment
from facekit.speech.visemes import arpabet

RATE = 16000


class Utterance(NamedTuple):
    """One synthesised utterance.

    Attributes:
        name: its id in the corpus.
        samples: (N,) float32 at 16 kHz.
        phones: timed phones (PHONE_CLASSES labels), times in seconds.
        language: the synthesiser's language code.
        voice: the synthesiser's voice.
    """

    name: str
    samples: np.ndarray
    phones: list[PhonemeSegment]
    language: str
    voice: str


def load_phones(path: Path) -> list[PhonemeSegment]:
    """A ``.phones.json`` as segments; a mark-only label (``ʲ``) lengthens the phone before it."""
    out: list[PhonemeSegment] = []
    for item in json.loads(path.read_text(encoding="utf-8")):
        start, end = float(item["start"]), float(item["end"])
        try:
            label = arpabet(str(item["phoneme"]))
        except SpeechError:
            if out:
                out[-1] = PhonemeSegment(out[-1].phoneme, out[-1].start, end)
            continue
        if end > start:
            out.append(PhonemeSegment(label, start, end))
    return out


def load_corpus(folder: Path, limit: int | None = None) -> list[Utterance]:
    """The utterances of a folder written by ``scripts/speech_tts_corpus.py``."""
    manifest = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    out = []
    for entry in manifest[:limit]:
        samples, rate = soundfile.read(folder / f"{entry['id']}.wav", dtype="float32")
        if rate != RATE:
            samples = soxr.resample(samples, rate, RATE).astype(np.float32)
        phones = load_phones(folder / f"{entry['id']}.phones.json")
        if phones:
            out.append(Utterance(entry["id"], samples, phones, entry["language"], entry["voice"]))
    return out


def _fft_convolve(x: np.ndarray, h: np.ndarray) -> np.ndarray:
    n = len(x) + len(h) - 1
    size = 1 << (n - 1).bit_length()
    return np.fft.irfft(np.fft.rfft(x, size) * np.fft.rfft(h, size), size)[: len(x)]


def _coloured_noise(n: int, exponent: float, rng: np.random.Generator) -> np.ndarray:
    spectrum = np.fft.rfft(rng.standard_normal(n))
    freqs = np.maximum(np.fft.rfftfreq(n, 1 / RATE), 20.0)
    noise = np.fft.irfft(spectrum / freqs ** (exponent / 2), n)
    return noise / (np.std(noise) + 1e-12)


def augment(
    utterance: Utterance,
    rng: np.random.Generator,
    babble: list[Utterance] | None = None,
    strength: float = 1.0,
) -> tuple[np.ndarray, list[PhonemeSegment]]:
    """A randomly altered copy of an utterance and its (exactly moved) phones.

    Args:
        utterance: the clean utterance.
        rng: random source.
        babble: other utterances to mix in as background talkers.
        strength: 0 gives the clean utterance (with silence padding only); 1 the full range.
    """
    x = utterance.samples.astype(np.float64)
    phones = utterance.phones
    # Speed and pitch together (resampling): times scale exactly.
    speed = float(np.exp(rng.uniform(-0.12, 0.12) * strength))
    if abs(speed - 1) > 1e-3:
        x = soxr.resample(x, RATE * speed, RATE)
        phones = [PhonemeSegment(p.phoneme, p.start / speed, p.end / speed) for p in phones]
    # Silence before and after: the rest pose is learnt too.
    lead, tail = (int(rng.uniform(0.05, 1.0) * RATE) for _ in range(2))
    x = np.concatenate([np.zeros(lead), x, np.zeros(tail)])
    shift = lead / RATE
    phones = [PhonemeSegment(p.phoneme, p.start + shift, p.end + shift) for p in phones]
    if strength > 0:
        # The talker's level drifts (emphasis, head turns, distance to the microphone): a smooth
        # random gain of up to +-12 dB, so that loudness alone is not taken for articulation.
        t = np.arange(len(x)) / RATE
        drift = sum(
            rng.uniform(0, 4) * np.sin(2 * np.pi * rng.uniform(0.2, 2.5) * t + rng.uniform(0, 6.3))
            for _ in range(3)
        )
        x = x * 10 ** (strength * drift / 20)
        # Spectral tilt: a first-order pre- or de-emphasis.
        tilt = rng.uniform(-0.8, 0.8) * strength
        x = x - tilt * np.concatenate([[0.0], x[:-1]])
        if rng.random() < 0.5 * strength:  # a room: exponentially decaying noise tail
            rt60 = rng.uniform(0.15, 1.0)
            length = int(rt60 * RATE)
            t = np.arange(length) / RATE
            ir = rng.standard_normal(length) * np.exp(-6.9 * t / rt60)
            ir[0] = 1.0 / rng.uniform(0.3, 1.5)  # direct path against the tail
            x = _fft_convolve(x, ir / np.sqrt(np.sum(ir**2)))
        if rng.random() < 0.2 * strength:  # telephone: 300-3400 Hz, 8 kHz
            spec = np.fft.rfft(x)
            freqs = np.fft.rfftfreq(len(x), 1 / RATE)
            spec[(freqs < 300) | (freqs > 3400)] = 0
            x = soxr.resample(soxr.resample(np.fft.irfft(spec, len(x)), RATE, 8000), 8000, RATE)
        level = np.sqrt(np.mean(x**2)) + 1e-12
        if rng.random() < 0.8 * strength:
            snr_db = rng.uniform(0.0, 35.0)
            if babble and rng.random() < 0.3:
                noise = np.zeros(len(x))
                for other in rng.choice(len(babble), size=3):
                    piece = np.resize(babble[other].samples.astype(np.float64), len(x))
                    noise += np.roll(piece, rng.integers(len(x)))
                noise /= np.std(noise) + 1e-12
            else:
                noise = _coloured_noise(len(x), rng.choice([0.0, 1.0, 2.0]), rng)
            x = x + noise * level / 10 ** (snr_db / 20)
        x = x / (np.max(np.abs(x)) + 1e-9) * 10 ** (rng.uniform(-35, -1) / 20)
    return x.astype(np.float32), phones
