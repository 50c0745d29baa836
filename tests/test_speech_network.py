"""Articulation network: the paper's shapes, windowing, fused eval path, blendshape decoder."""

from __future__ import annotations

import pytest
import torch

from facekit.errors import SpeechError
from facekit.speech.network import (
    ArticulationNetwork,
    BlendshapeDecoder,
    NetworkConfig,
    window_features,
)


def test_window_is_centred_and_zero_padded() -> None:
    feats = torch.arange(10, dtype=torch.float32)[:, None] + 1
    windows = window_features(feats, 8)
    assert windows.shape == (10, 8, 1)
    assert windows[5, :, 0].tolist() == [2, 3, 4, 5, 6, 7, 8, 9]  # frames 1..8
    assert windows[0, :4, 0].tolist() == [0, 0, 0, 0]
    assert windows[9, 5:, 0].tolist() == [0, 0, 0]


@pytest.mark.parametrize(("dim", "styles", "window"), [(392, 8, 8), (41, 1, 8), (7, 3, 4)])
def test_output_shape_and_range(dim: int, styles: int, window: int) -> None:
    torch.manual_seed(0)
    net = ArticulationNetwork(NetworkConfig(feature_dim=dim, num_styles=styles, window=window))
    out = net(torch.randn(5, window, dim) * 10, torch.eye(styles)[[0] * 5])
    assert out.shape == (5, 51)
    assert torch.all((out >= 0) & (out <= 1))
    # log2(K) residual blocks, H = 64 filters, FC 2H encoder.
    assert len(net.temporal_fusion.blocks) == {8: 3, 4: 2}[window]
    assert net.encoder[0].out_features == 128


def test_sequence_path_matches_window_path() -> None:
    torch.manual_seed(1)
    net = ArticulationNetwork(NetworkConfig(feature_dim=12, num_styles=3)).eval()
    feats = torch.randn(30, 12)
    with torch.no_grad():
        fast = net.forward_sequence(feats, 2)
        slow = net(window_features(feats, 8), torch.eye(3)[[2] * 30])
    assert torch.allclose(fast, slow, atol=1e-5)
    # The style changes the output.
    with torch.no_grad():
        other = net.forward_sequence(feats, 0)
    assert not torch.allclose(fast, other)


def test_bad_shapes_and_config() -> None:
    net = ArticulationNetwork(NetworkConfig(feature_dim=4, num_styles=2))
    with pytest.raises(SpeechError, match="windows"):
        net(torch.zeros(2, 8, 5), torch.zeros(2, 2))
    with pytest.raises(SpeechError, match="style"):
        net.forward_sequence(torch.zeros(3, 4), 2)
    with pytest.raises(SpeechError, match="window must be a power of two >= 2, got 6"):
        NetworkConfig(feature_dim=4, window=6)
    with pytest.raises(SpeechError, match="feature_dim, num_styles and hidden must be >= 1"):
        NetworkConfig(feature_dim=0)


def test_blendshape_decoder_is_frozen_linear_blendshapes() -> None:
    disp = torch.randn(51, 6, 3)
    decoder = BlendshapeDecoder(disp)
    coef = torch.rand(2, 51)
    out = decoder(coef)
    assert out.shape == (2, 6, 3)
    assert torch.allclose(out, torch.einsum("tb,bvk->tvk", coef, disp), atol=1e-5)
    assert not any(p.requires_grad for p in decoder.parameters())
    assert decoder.fc.bias is None
