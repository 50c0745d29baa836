"""A release-shaped checkpoint and a tiny local wav2vec2 CTC model, built by the tests that need them."""

from __future__ import annotations

from pathlib import Path

import torch

from facekit.speech.network import ArticulationNetwork, NetworkConfig

TO_RELEASE = {"speech_fc.": "fc_speech.", "style_fc.": "fc_subj.", "encoder.0.": "fc1.0.",
               "encoder.3.": "fc2.0."}  # fmt: skip


def release_network(seed: int = 0, window: int = 8) -> ArticulationNetwork:
    """A random network of the release's shape, outputs in the release's order."""
    torch.manual_seed(seed)
    net = ArticulationNetwork(NetworkConfig(392, 12, window, 64))
    with torch.no_grad():
        for module in net.modules():
            if isinstance(module, torch.nn.BatchNorm1d):
                module.running_mean.uniform_(-0.5, 0.5)
                module.running_var.uniform_(0.5, 2.0)
                module.weight.uniform_(0.5, 1.5)
    return net.eval()


def release_state(net: ArticulationNetwork) -> dict[str, torch.Tensor]:
    """``net``'s weights laid out as the release's ``state_dict``."""
    state = {}
    for key, value in net.state_dict().items():
        for ours, theirs in TO_RELEASE.items():
            if key.startswith(ours):
                key = theirs + key[len(ours) :]
        state[f"window_speech_encoder.{key}"] = value[:, :, None, :] if value.dim() == 3 else value
    state["vert_offset_decoder.fc.weight"] = torch.zeros(3 * 5, 51)
    return state


def save_release(path: Path, state: dict[str, torch.Tensor]) -> Path:
    torch.save({"epoch": 197, "state_dict": state}, path)
    return path


def tiny_wav2vec2(folder: Path, vocab: int = 392, ctc: bool = True) -> Path:
    from transformers import Wav2Vec2Config, Wav2Vec2ForCTC, Wav2Vec2Model

    torch.manual_seed(0)
    config = Wav2Vec2Config(
        vocab_size=vocab, hidden_size=16, num_hidden_layers=1, num_attention_heads=2,
        intermediate_size=32, conv_dim=(8,) * 7, num_conv_pos_embeddings=16,
        num_conv_pos_embedding_groups=2, do_stable_layer_norm=True, feat_extract_norm="layer",
    )  # fmt: skip
    (Wav2Vec2ForCTC if ctc else Wav2Vec2Model)(config).save_pretrained(folder)
    return folder
