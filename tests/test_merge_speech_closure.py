"""scripts/merge_speech_closure.py: one network's coefficients beside another's lip closure."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

from merge_speech_closure import merge

from facekit.arkit import NUM_BLENDSHAPES
from facekit.errors import SpeechError
from facekit.speech.articulation_net import ArticulationNet, ConvLayer


def _net(seed: int, outputs: int, offsets: tuple[int, ...] = (-2, 0, 1)) -> ArticulationNet:
    rng = np.random.default_rng(seed)

    def layer(a: int, b: int, offs: tuple[int, ...]) -> ConvLayer:
        w = rng.normal(0, 0.5, (len(offs), a, b)).astype(np.float32)
        return ConvLayer(w, rng.normal(0, 0.1, b).astype(np.float32), np.array(offs))

    layers = (layer(6, 4, (0,)), layer(4, 4, offsets), layer(4, outputs, (0,)))
    mean = rng.normal(size=6).astype(np.float32)
    std = rng.uniform(0.5, 2.0, 6).astype(np.float32)
    return ArticulationNet(mean, std, layers, {"seed": seed})


def test_merge_keeps_both_networks_outputs() -> None:
    coefficients, closure = _net(0, NUM_BLENDSHAPES), _net(1, NUM_BLENDSHAPES + 1)
    merged = merge(coefficients, closure)
    assert merged.has_closure and merged.past_frames == 2 and merged.future_frames == 1
    x = np.random.default_rng(2).normal(size=(30, 6))
    out = merged.forward(x)
    assert np.allclose(out[:, :NUM_BLENDSHAPES], coefficients.forward(x), atol=1e-5)
    # The closure network's own input normalisation is folded into its first layer.
    assert np.allclose(out[:, -1], closure.forward(x)[:, -1], atol=1e-5)
    assert merged.meta["coefficients"] == {"seed": 0} and merged.meta["closure"] == {"seed": 1}


def test_merge_refuses_mismatched_networks() -> None:
    with pytest.raises(SpeechError, match="no closure output"):
        merge(_net(0, NUM_BLENDSHAPES), _net(1, NUM_BLENDSHAPES))
    with pytest.raises(SpeechError, match="different frame offsets"):
        merge(_net(0, NUM_BLENDSHAPES), _net(1, NUM_BLENDSHAPES + 1, (-1, 0, 1)))
