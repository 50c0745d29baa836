"""A tiny held-out corpus (the layout of ``scripts/speech_tts_corpus.py``) and a rig with FLAME's
lip vertices, for the tests of the speech benchmarks' held-out section."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import soundfile

from facekit.rig.face_rig import FaceRig
from facekit.speech.evaluation import FLAME_LOWER_LIP, FLAME_UPPER_LIP

#: (id, language) of the utterances: two English, one other language.
UTTERANCES = (("u0", "en-us"), ("u1", "de"), ("u2", "en-gb"))


def write_corpus(folder: Path) -> Path:
    """Three 1.6 s utterances: a buzz on each vowel of ``AA M AA``, silence around, exact phones."""
    folder.mkdir(parents=True, exist_ok=True)
    t = np.arange(int(1.6 * 16000)) / 16000
    manifest = []
    for k, (name, language) in enumerate(UTTERANCES):
        f0 = 110.0 + 30 * k
        buzz = sum(np.sin(2 * np.pi * f0 * h * t) / h for h in range(1, 12))
        phones = [("AA", 0.3, 0.6), ("M", 0.6, 0.7), ("AA", 0.7, 1.1)]
        voiced = np.zeros(len(t), bool)
        for phone, start, end in phones:
            if phone == "AA":
                voiced |= (t >= start) & (t < end)
        noise = 1e-3 * np.random.default_rng(k).standard_normal(len(t))
        soundfile.write(
            folder / f"{name}.wav", (0.3 * buzz * voiced + noise).astype(np.float32), 16000
        )
        (folder / f"{name}.phones.json").write_text(
            json.dumps([{"phoneme": p, "start": a, "end": b} for p, a, b in phones])
        )
        manifest.append({"id": name, "language": language, "voice": f"v{k}"})
    (folder / "manifest.json").write_text(json.dumps(manifest))
    return folder


def flame_lip_rig() -> FaceRig:
    """A rig with FLAME's vertex count at the lips: the opening blendshapes part 3546 and 3504."""
    neutral = np.zeros((FLAME_UPPER_LIP + 1, 3))
    neutral[:, 0] = np.arange(len(neutral)) * 1e-4
    neutral[[FLAME_UPPER_LIP, FLAME_LOWER_LIP]] = [[0.0, 0.001, 0.0], [0.0, -0.001, 0.0]]
    moves = {"jawOpen": (FLAME_LOWER_LIP, -0.04), "mouthLowerDownLeft": (FLAME_LOWER_LIP, -0.005),
             "mouthUpperUpLeft": (FLAME_UPPER_LIP, 0.003)}  # fmt: skip
    disp = np.zeros((len(moves), len(neutral), 3))
    for i, (vertex, dy) in enumerate(moves.values()):
        disp[i, vertex, 1] = dy
    return FaceRig(neutral, np.array([[0, 1, 2]]), tuple(moves), disp)
