"""Inference: default and checkpoints, chunked network path, bad checkpoints."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile
import torch

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.speech.checkpoint import SpeechCheckpoint, load_checkpoint, save_checkpoint
from facekit.speech.frontends import build_frontend, features_chunked
from facekit.speech.inference import NetworkAnimator, animate_file, load_animator
from facekit.speech.network import ArticulationNetwork, NetworkConfig


def _checkpoint(
    tmp_path: Path, names: list[str] | None = None, frontend: dict | None = None
) -> Path:
    torch.manual_seed(0)
    mel = build_frontend("mel", n_mels=8)
    net = ArticulationNetwork(NetworkConfig(feature_dim=mel.dim, num_styles=2))
    ckpt = SpeechCheckpoint(net.eval(), frontend or mel.config(), ["a", "b"],
                            names or list(BLENDSHAPE_NAMES))  # fmt: skip
    return save_checkpoint(tmp_path / "model.pt", ckpt)


def _wav(tmp_path: Path, seconds: float = 4.0, rate: int = 16000) -> Path:
    rng = np.random.default_rng(0)
    path = tmp_path / "speech.wav"
    soundfile.write(path, (0.1 * rng.standard_normal(int(seconds * rate))).astype(np.float32), rate)
    return path


def test_chunked_network_matches_whole_sequence(tmp_path: Path) -> None:
    animator = load_animator(str(_checkpoint(tmp_path)), style="b")
    assert isinstance(animator, NetworkAnimator) and animator.style == 1
    rng = np.random.default_rng(1)
    feats = rng.standard_normal((200, animator.frontend.dim)).astype(np.float32)
    chunks = [feats[i : i + 37] for i in range(0, 200, 37)]
    chunked = np.concatenate(list(animator.raw_frames(chunks)))
    whole = np.concatenate(list(animator.raw_frames([feats])))
    assert chunked.shape == (200, 51)
    assert np.allclose(chunked, whole, atol=1e-5)


def test_animate_file_with_checkpoint_and_default(tmp_path: Path) -> None:
    wav = _wav(tmp_path, rate=48000)
    out = animate_file(wav, model=str(_checkpoint(tmp_path)))
    assert out.values.shape == (100, 51) and out.rate_hz == 25.0
    default = animate_file(wav)
    assert default.values.shape == (100, 51)


def test_permuted_blendshape_order_is_mapped_by_name(tmp_path: Path) -> None:
    order = list(reversed(BLENDSHAPE_NAMES))
    path = _checkpoint(tmp_path, names=order)
    animator = load_animator(str(path))
    feats = np.zeros((10, animator.frontend.dim), np.float32)
    out = np.concatenate(list(animator.raw_frames([feats])))
    with torch.no_grad():
        direct = animator.checkpoint.network.forward_sequence(torch.from_numpy(feats)).numpy()
    assert np.allclose(out[:, BLENDSHAPE_NAMES.index(order[0])], direct[:, 0], atol=1e-6)


def test_bad_checkpoints(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="ARKit"):
        load_checkpoint(_checkpoint(tmp_path, names=["bogus", *BLENDSHAPE_NAMES[1:]]))
    # A checkpoint whose stored front-end gives features of another size.
    wrong = _checkpoint(tmp_path, frontend={"name": "mel", "n_mels": 40})
    with pytest.raises(SpeechError, match="features"):
        load_animator(str(wrong))
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(SpeechError, match="not a torch file: it cannot be a facekit speech"):
        load_checkpoint(junk)
    torch.save({"state_dict": {}}, tmp_path / "foreign.pt")
    with pytest.raises(SpeechError, match="not a facekit"):
        load_checkpoint(tmp_path / "foreign.pt")
    with pytest.raises(SpeechError, match="out of range"):
        load_animator(str(_checkpoint(tmp_path)), style=5)
    with pytest.raises(SpeechError, match="neither"):
        load_animator("no/such/model.pt")
    with pytest.raises(SpeechError, match="one speaking style"):
        load_animator("default", style=3)


def test_network_refuses_features_of_another_frontend(tmp_path: Path) -> None:
    animator = load_animator(str(_checkpoint(tmp_path)))
    assert isinstance(animator, NetworkAnimator)
    with pytest.raises(SpeechError, match="another front-end"):
        list(animator.raw_frames([np.zeros((5, 41), np.float32)]))
    feats = list(features_chunked(animator.frontend, [np.zeros(16000, np.float32)]))
    assert feats[0].shape == (25, animator.frontend.dim)
