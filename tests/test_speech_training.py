"""Training on tiny synthetic data: pairs and VOCASET layouts, checkpoints, resume, errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile
import torch

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.errors import SpeechError
from facekit.speech.checkpoint import load_checkpoint
from facekit.speech.datasets import load_pairs, load_vocaset, resample_frames, split_groups
from facekit.speech.frontends import build_frontend
from facekit.speech.inference import animate_file, load_animator
from facekit.speech.training import TrainConfig, train

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def _speechlike(seconds: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Buzz whose loudness follows a random envelope, and a jaw track equal to it (25 Hz)."""
    rng = np.random.default_rng(seed)
    frames = int(seconds * 25)
    envelope = np.clip(np.convolve(rng.random(frames), np.ones(4) / 4, "same"), 0, 1)
    t = np.arange(int(seconds * 16000)) / 16000
    buzz = sum(np.sin(2 * np.pi * 140 * k * t) / k for k in range(1, 12))
    gain = np.interp(t, np.arange(frames) / 25, envelope)
    return (0.3 * gain * buzz).astype(np.float32), envelope


def _pairs(folder: Path, count: int = 3) -> Path:
    folder.mkdir()
    for i in range(count):
        audio, envelope = _speechlike(3.0, i)
        soundfile.write(folder / f"clip{i}.wav", audio, 16000)
        values = np.zeros((len(envelope), 51))
        values[:, JAW] = envelope
        write_coefficients(
            folder / f"clip{i}.face.csv", CoefficientSequence.from_rate(values, 25.0)
        )
    return folder


def test_pairs_train_checkpoint_and_animate(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=16)
    sequences = load_pairs(_pairs(tmp_path / "data"), frontend, tmp_path / "cache")
    assert len(sequences) == 3 and sequences[0].features.shape == (75, 64)
    result = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=2, lr=1e-3),
                   progress=False)  # fmt: skip
    assert result.best.exists() and result.last.exists() and len(result.history) == 2
    raw = torch.load(result.last, weights_only=True)  # plain data only
    assert raw["frontend"] == {"name": "mel", "n_mels": 16}
    assert raw["blendshape_names"] == list(BLENDSHAPE_NAMES) and raw["window"] == 8
    checkpoint = load_checkpoint(result.best)
    assert checkpoint.style_names == ["default"]
    sequence = animate_file(
        tmp_path / "data" / "clip0.wav", animator=load_animator(str(result.best))
    )
    assert sequence.values.shape == (75, 51) and np.all(
        (sequence.values >= 0) & (sequence.values <= 1)
    )
    # Resume continues the epoch count from last.pt.
    resumed = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=3, lr=1e-3),
                    resume=True, progress=False)  # fmt: skip
    assert [h["epoch"] for h in resumed.history] == [1, 2, 3]


def test_seeded_training_is_reproducible(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=8)
    sequences = load_pairs(_pairs(tmp_path / "data", 2), frontend)
    a = train(sequences, frontend.config(), tmp_path / "a", TrainConfig(epochs=1), progress=False)
    b = train(sequences, frontend.config(), tmp_path / "b", TrainConfig(epochs=1), progress=False)
    assert a.history[0]["train"] == pytest.approx(b.history[0]["train"], rel=1e-6)


def test_vocaset_layout_through_lbs_decoder(tmp_path: Path) -> None:
    import trimesh

    root = tmp_path / "voca"
    neutral = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]) * 0.05
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    disp = np.zeros((51, 4, 3))
    disp[JAW, 1, 1] = -0.02
    for subject in ("S1", "S2"):
        audio, envelope = _speechlike(2.0, hash(subject) % 100)
        (root / "audio" / subject).mkdir(parents=True)
        soundfile.write(root / "audio" / subject / "sentence01.wav", audio, 16000)
        frames = root / "unposedcleaneddata" / subject / "sentence01"
        frames.mkdir(parents=True)
        curve = np.interp(np.arange(120) / 60, np.arange(len(envelope)) / 25, envelope)
        for k, value in enumerate(curve):
            mesh = trimesh.Trimesh(neutral + value * disp[JAW], faces, process=False)
            mesh.export(frames / f"sentence01.{k:06d}.ply")
    frontend = build_frontend("mel", n_mels=8)
    sequences = load_vocaset(root, frontend)
    assert len(sequences) == 2 and sequences[0].targets.shape == (50, 4, 3)
    assert {s.style for s in sequences} == {"S1", "S2"}
    result = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=1),
                   decoder_displacements=disp, mouth_vertices=[1], progress=False)  # fmt: skip
    assert np.isfinite(result.history[-1]["train"])
    with pytest.raises(SpeechError, match="rig"):
        train(
            sequences, frontend.config(), tmp_path / "run2", TrainConfig(epochs=1), progress=False
        )


def test_resample_frames_and_split() -> None:
    frames = np.arange(7.0)[:, None]  # 60 fps, 0.1 s
    out = resample_frames(frames, 60, 25)
    assert np.allclose(out[:, 0], [0, 2.4, 4.8])
    train_g, val_g, test_g = split_groups([f"s{i}" for i in range(12)])
    assert (len(train_g), len(val_g), len(test_g)) == (10, 1, 1)
    assert not (train_g & val_g) and not (train_g & test_g)
    assert split_groups(["a", "b"])[0] == {"a", "b"}


def test_bad_data_folders(tmp_path: Path) -> None:
    frontend = build_frontend("mel")
    with pytest.raises(SpeechError, match="does not exist"):
        load_pairs(tmp_path / "missing", frontend)
    (tmp_path / "empty").mkdir()
    with pytest.raises(SpeechError, match="no training pairs"):
        load_pairs(tmp_path / "empty", frontend)
    with pytest.raises(SpeechError, match="VOCASET"):
        load_vocaset(tmp_path / "empty", frontend)
