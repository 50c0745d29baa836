"""The paper's articulation network: windowed speech features + speaking style -> 51 ARKit
coefficients in [0, 1], and the frozen human blendshape decoder it is trained through.

Architecture (Li, Li, Liu, IROS 2024, Sec. V):

* a per-frame speech projection, FC D -> H + dropout;
* temporal fusion over the K-frame window: log2(K) stacked residual blocks of kernel-3,
  stride-2 convolutions with H filters (batch-normalised), halving the window each time
  down to one frame; the stride-2 1x1 shortcut is one module shared by every block, as in the
  released code;
* the one-hot speaking style through FC S -> H + dropout, late-fused by addition;
* the coefficient encoder (the paper's "LBS encoder", LBS there meaning linear blendshapes):
  FC H -> 2H + ReLU + dropout, then FC 2H -> 51 + sigmoid.

Frame ``t`` sees the window of features ``t - K/2 .. t + K/2 - 1`` (zero-padded at the ends),
i.e. K/2 frames (160 ms for K = 8) of look-ahead.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch import nn

from ..arkit import NUM_BLENDSHAPES
from ..errors import SpeechError


@dataclass(frozen=True)
class NetworkConfig:
    """Shape of an :class:`ArticulationNetwork`.

    Attributes:
        feature_dim: D, speech features per frame.
        num_styles: S, speaking styles (training subjects) of the one-hot style input.
        window: K, frames per window, a power of two >= 2.
        hidden: H, filters/units of the hidden layers.
        dropout: dropout rate after every FC but the output one.
        num_blendshapes: outputs (51 ARKit coefficients).
    """

    feature_dim: int
    num_styles: int = 1
    window: int = 8
    hidden: int = 64
    dropout: float = 0.1
    num_blendshapes: int = NUM_BLENDSHAPES

    def __post_init__(self) -> None:
        if self.feature_dim < 1 or self.num_styles < 1 or self.hidden < 1:
            raise SpeechError(
                f"feature_dim, num_styles and hidden must be >= 1, got "
                f"{self.feature_dim}, {self.num_styles}, {self.hidden}"
            )
        if self.window < 2 or self.window & (self.window - 1):
            raise SpeechError(f"window must be a power of two >= 2, got {self.window}")
        if not 0.0 <= self.dropout < 1.0:
            raise SpeechError(f"dropout must lie in [0, 1), got {self.dropout}")
        if self.num_blendshapes < 1:
            raise SpeechError(f"num_blendshapes must be >= 1, got {self.num_blendshapes}")

    @property
    def lookahead_frames(self) -> int:
        """Future frames each output needs (K / 2)."""
        return self.window // 2

    def to_dict(self) -> dict[str, Any]:
        """Plain dict for checkpoints."""
        return asdict(self)


class _TemporalFusion(nn.Module):
    """log2(K) residual blocks, each halving the window, (B, H, K) -> (B, H)."""

    def __init__(self, window: int, hidden: int) -> None:
        super().__init__()
        self.blocks = nn.ModuleList(
            nn.Sequential(
                nn.Conv1d(hidden, hidden, 3, stride=2, padding=1),
                nn.BatchNorm1d(hidden),
                nn.ReLU(inplace=True),
                nn.Conv1d(hidden, hidden, 3, stride=1, padding=1),
                nn.BatchNorm1d(hidden),
            )
            for _ in range(int(math.log2(window)))
        )
        self.downsample = nn.Sequential(
            nn.Conv1d(hidden, hidden, 1, stride=2, bias=False), nn.BatchNorm1d(hidden)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        for block in self.blocks:
            x = block(x) + self.downsample(x)
        return x[:, :, 0]


class ArticulationNetwork(nn.Module):
    """Windowed speech features + one-hot style -> coefficients in [0, 1]."""

    def __init__(self, config: NetworkConfig) -> None:
        super().__init__()
        self.config = config
        h = config.hidden
        self.speech_fc = nn.Sequential(nn.Linear(config.feature_dim, h), nn.Dropout(config.dropout))
        self.temporal_fusion = _TemporalFusion(config.window, h)
        self.style_fc = nn.Sequential(nn.Linear(config.num_styles, h), nn.Dropout(config.dropout))
        self.encoder = nn.Sequential(
            nn.Linear(h, 2 * h), nn.ReLU(), nn.Dropout(config.dropout),
            nn.Linear(2 * h, config.num_blendshapes), nn.Sigmoid(),
        )  # fmt: skip

    def forward(self, windows: torch.Tensor, style: torch.Tensor) -> torch.Tensor:
        """Coefficients of a batch of windows.

        Args:
            windows: (B, K, D) speech features.
            style: (B, S) one-hot (or mixed) speaking style.

        Returns:
            (B, num_blendshapes) coefficients in [0, 1].
        """
        cfg = self.config
        if windows.dim() != 3 or windows.shape[1:] != (cfg.window, cfg.feature_dim):
            raise SpeechError(
                f"windows must be (B, {cfg.window}, {cfg.feature_dim}), got {tuple(windows.shape)}"
            )
        if style.dim() != 2 or style.shape != (windows.shape[0], cfg.num_styles):
            raise SpeechError(
                f"style must be ({windows.shape[0]}, {cfg.num_styles}), got {tuple(style.shape)}"
            )
        speech = self.speech_fc(windows).transpose(1, 2)  # (B, H, K)
        fused = self.temporal_fusion(speech) + self.style_fc(style)
        return torch.as_tensor(self.encoder(fused))

    def forward_sequence(
        self, features: torch.Tensor, style: int | torch.Tensor = 0
    ) -> torch.Tensor:
        """Coefficients of every frame of a sequence (zero-padded windows, centred).

        Args:
            features: (T, D) speech features.
            style: a style index, or a (S,) style vector.

        Returns:
            (T, num_blendshapes) coefficients.
        """
        cfg = self.config
        if features.dim() != 2 or features.shape[1] != cfg.feature_dim:
            raise SpeechError(
                f"features must be (T, {cfg.feature_dim}), got {tuple(features.shape)}"
            )
        style_rows = self.style_vector(style, len(features), features)
        if self.training:
            return self.forward(window_features(features, cfg.window), style_rows)
        # The projection is per frame, so project once and window the projections: K times
        # less work than projecting every window, identical result without dropout.
        half = cfg.window // 2
        projected = self.speech_fc(torch.nn.functional.pad(features, (0, 0, half, half)))
        windows = projected.unfold(0, cfg.window, 1)[: len(features)]  # (T, H, K)
        fused = self.temporal_fusion(windows) + self.style_fc(style_rows)
        return torch.as_tensor(self.encoder(fused))

    def style_vector(
        self, style: int | torch.Tensor, batch: int, like: torch.Tensor
    ) -> torch.Tensor:
        """(batch, S) style rows from an index or an (S,) vector."""
        cfg = self.config
        if isinstance(style, int):
            if not 0 <= style < cfg.num_styles:
                raise SpeechError(
                    f"style {style} out of range; this model has styles 0..{cfg.num_styles - 1}"
                )
            row = torch.zeros(cfg.num_styles, dtype=like.dtype, device=like.device)
            row[style] = 1.0
        else:
            row = style.to(like)
            if row.shape != (cfg.num_styles,):
                raise SpeechError(
                    f"style vector must be ({cfg.num_styles},), got {tuple(row.shape)}"
                )
        return row.expand(batch, cfg.num_styles)


def window_features(features: torch.Tensor, window: int) -> torch.Tensor:
    """(T, D) -> (T, K, D): frame t gets features t - K/2 .. t + K/2 - 1, zeros off the ends."""
    if features.dim() != 2:
        raise SpeechError(f"features must be (T, D), got {tuple(features.shape)}")
    half = window // 2
    padded = torch.nn.functional.pad(features, (0, 0, half, half))
    return padded.unfold(0, window, 1)[: len(features)].transpose(1, 2)


class BlendshapeDecoder(nn.Module):
    """The frozen human blendshape decoder: coefficients (B, 51) -> vertex offsets (B, U, 3).

    An FC layer with zero bias whose weights are the rig's blendshape displacements (the
    paper's "LBS decoder": a linear blend of blendshapes, not linear blend skinning).

    Args:
        displacements: (51, U, 3) metres, in the coefficients' blendshape order.
    """

    def __init__(self, displacements: torch.Tensor) -> None:
        super().__init__()
        if displacements.dim() != 3 or displacements.shape[2] != 3:
            raise SpeechError(f"displacements must be (B, U, 3), got {tuple(displacements.shape)}")
        b, u, _ = displacements.shape
        self.num_vertices = u
        self.fc = nn.Linear(b, 3 * u, bias=False)
        with torch.no_grad():
            self.fc.weight.copy_(displacements.reshape(b, 3 * u).T)
        self.fc.weight.requires_grad_(False)

    def forward(self, coefficients: torch.Tensor) -> torch.Tensor:
        return torch.as_tensor(self.fc(coefficients)).reshape(-1, self.num_vertices, 3)
