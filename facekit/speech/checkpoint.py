"""Checkpoints of trained speech models: weights plus everything needed to use them.

A checkpoint is a ``torch.save`` dict of tensors, numbers, strings and lists only, so it loads
with ``torch.load(weights_only=True)`` (no pickled code runs). It holds the network weights and
shape, the front-end config, the feature rate and window, the style names, the blendshape
order of the outputs and the feature normalisation; training checkpoints add the optimiser
state, epoch and seed for ``--resume``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ..arkit import BLENDSHAPE_NAMES, canonical_name
from ..errors import InvalidChoiceError, OutputError, SpeechError
from .frontends.base import FEATURE_RATE_HZ
from .network import ArticulationNetwork, NetworkConfig

FORMAT = "facekit-speech-checkpoint"
VERSION = 1


@dataclass
class SpeechCheckpoint:
    """A trained articulation model and its context.

    Attributes:
        network: the network (eval mode after loading).
        frontend: the front-end's ``config()``.
        style_names: names of the one-hot styles, in order.
        blendshape_names: names of the network's outputs, in order.
        feature_mean: (D,) mean subtracted from features before the network.
        feature_std: (D,) scale the features are divided by.
        rate_hz: feature/output frame rate [Hz].
        training: optimiser state, epoch, seed, history (empty for inference-only files).
    """

    network: ArticulationNetwork
    frontend: dict[str, Any]
    style_names: list[str]
    blendshape_names: list[str] = field(default_factory=lambda: list(BLENDSHAPE_NAMES))
    feature_mean: torch.Tensor | None = None
    feature_std: torch.Tensor | None = None
    rate_hz: float = FEATURE_RATE_HZ
    training: dict[str, Any] = field(default_factory=dict)

    def normalise(self, features: torch.Tensor) -> torch.Tensor:
        """Apply the stored feature normalisation to (T, D) features."""
        if self.feature_mean is None or self.feature_std is None:
            return features
        return (features - self.feature_mean.to(features)) / self.feature_std.to(features)

    def style_index(self, style: str | int | None) -> int:
        """Index of a style given by name or number (None: the first)."""
        if style is None:
            return 0
        if isinstance(style, int) or (isinstance(style, str) and style.isdigit()):
            index = int(style)
            if not 0 <= index < len(self.style_names):
                raise SpeechError(
                    f"style {index} out of range; this model has {len(self.style_names)} styles: "
                    + ", ".join(f"{i}={n}" for i, n in enumerate(self.style_names))
                )
            return index
        if style not in self.style_names:
            raise InvalidChoiceError("speaking style", style, self.style_names)
        return self.style_names.index(style)

    def output_columns(self) -> np.ndarray:
        """(len(blendshape_names),) column of each output in :data:`BLENDSHAPE_NAMES`."""
        columns = []
        for name in self.blendshape_names:
            try:
                canonical = canonical_name(name)
            except InvalidChoiceError as error:
                raise SpeechError(f"checkpoint output {name!r} is no ARKit blendshape") from error
            if canonical not in BLENDSHAPE_NAMES:
                raise SpeechError(f"checkpoint output {name!r} is not driven by facekit")
            columns.append(BLENDSHAPE_NAMES.index(canonical))
        if len(set(columns)) != len(columns):
            raise SpeechError("checkpoint lists a blendshape twice in its output order")
        return np.asarray(columns)

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "state_dict": self.network.state_dict(),
            "network": self.network.config.to_dict(),
            "frontend": self.frontend,
            "rate_hz": float(self.rate_hz),
            "window": self.network.config.window,
            "style_names": list(self.style_names),
            "blendshape_names": list(self.blendshape_names),
            "feature_mean": self.feature_mean,
            "feature_std": self.feature_std,
            "training": self.training,
        }


def save_checkpoint(path: str | Path, checkpoint: SpeechCheckpoint) -> Path:
    """Write atomically (temporary file, then rename)."""
    destination = Path(path)
    try:
        destination.parent.mkdir(parents=True, exist_ok=True)
        partial = destination.with_name(f".{destination.name}.partial")
        torch.save(checkpoint.to_dict(), partial)
        partial.replace(destination)
    except OSError as error:
        raise OutputError(f"cannot write checkpoint {destination}: {error}") from error
    return destination


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> SpeechCheckpoint:
    """Read a checkpoint with ``torch.load(weights_only=True)``.

    Raises:
        SpeechError: missing, not a facekit speech checkpoint, or inconsistent.
    """
    file = Path(path)
    if not file.is_file():
        raise SpeechError(
            f"model checkpoint {file} does not exist (use --model default for the embedded one)"
        )
    try:
        data = torch.load(file, map_location=device, weights_only=True)
    except Exception as error:  # torch raises many types for foreign/corrupt files
        raise SpeechError(f"{file} is not a loadable torch checkpoint ({error})") from error
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise SpeechError(f"{file} is not a facekit speech checkpoint (format tag missing)")
    if int(data.get("version", 0)) > VERSION:
        raise SpeechError(
            f"{file} has checkpoint version {data['version']}; this facekit reads <= {VERSION}"
        )
    try:
        config = NetworkConfig(**data["network"])
        network = ArticulationNetwork(config)
        network.load_state_dict(data["state_dict"])
    except (KeyError, TypeError, RuntimeError) as error:
        raise SpeechError(
            f"{file}: network weights do not match its stored shape ({error})"
        ) from error
    names = [str(n) for n in data["blendshape_names"]]
    if len(names) != config.num_blendshapes:
        raise SpeechError(
            f"{file}: {len(names)} blendshape names for {config.num_blendshapes} network outputs"
        )
    styles = [str(s) for s in data["style_names"]]
    if len(styles) != config.num_styles:
        raise SpeechError(f"{file}: {len(styles)} style names for {config.num_styles} styles")
    if float(data["rate_hz"]) != FEATURE_RATE_HZ:
        raise SpeechError(
            f"{file}: trained at {data['rate_hz']} Hz; facekit front-ends run at {FEATURE_RATE_HZ} Hz"
        )
    checkpoint = SpeechCheckpoint(
        network.eval(), dict(data["frontend"]), styles, names,
        data.get("feature_mean"), data.get("feature_std"), float(data["rate_hz"]),
        dict(data.get("training") or {}),
    )  # fmt: skip
    checkpoint.output_columns()
    return checkpoint
