"""Checkpoints of trained speech models: weights plus everything needed to use them.

A checkpoint is a ``torch.save`` dict of tensors, numbers, strings and lists only, so it loads
with ``torch.load(weights_only=True)`` (no pickled code runs). It holds the network weights and
shape, the front-end config, the feature rate and window, the style names, the blendshape
order of the outputs and the feature normalisation; training checkpoints add the optimiser
state, epoch and seed for ``--resume``.
"""

from __future__ import annotations

import codecs
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ..arkit import BLENDSHAPE_NAMES, map_names
from ..atomic import atomic_path
from ..errors import InvalidChoiceError, OutputError, SpeechError
from .frontends.base import FEATURE_RATE_HZ
from .network import ArticulationNetwork, NetworkConfig

FORMAT = "facekit-speech-checkpoint"
VERSION = 1

#: What a speech model may be given as (``--model``, ``train --init``), for the messages.
MODEL_FORMS = (
    "a facekit speech checkpoint (.pt, written by 'facekit train'), the run folder "
    "'facekit train -o RUN' wrote, openroboexp:PATH/best.pth (the paper's released model) "
    "or, to animate, 'default' (the embedded model)"
)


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
        names = self.blendshape_names
        mapping = map_names(names)
        if mapping.unknown:
            raise SpeechError(
                f"checkpoint output {names[mapping.unknown[0]]!r} is no ARKit blendshape"
            )
        if mapping.undriven:
            raise SpeechError(
                f"checkpoint output {names[mapping.undriven[0]]!r} is not driven by facekit"
            )
        if mapping.repeated:
            raise SpeechError("checkpoint lists a blendshape twice in its output order")
        return np.asarray([BLENDSHAPE_NAMES.index(str(n)) for n in mapping.canonical])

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
    """Write atomically (:func:`facekit.atomic.atomic_path`: temporary file, fsync, rename)."""
    destination = Path(path)
    try:
        with atomic_path(destination) as partial:
            torch.save(checkpoint.to_dict(), partial)
    except OSError as error:
        raise OutputError(f"cannot write checkpoint {destination}: {error}") from error
    return destination


def _torch_reason(error: BaseException) -> str:
    """What torch's error says about a file, without its advice to load unsafely."""
    text = str(error)
    unsafe = re.search(r"WeightsUnpickler error:\s*(.+?)(?:\n\n|$)", text, re.S)
    if unsafe and "Unsupported global" in unsafe.group(1):
        return (
            f"it holds Python objects other than tensors, numbers and strings "
            f"({unsafe.group(1).strip()}); facekit reads checkpoints with weights_only=True and "
            "never runs code from a file"
        )
    if unsafe:
        return f"it is not a torch file of tensors and plain data ({unsafe.group(1).strip()})"
    sentences = re.split(r"(?<=[.!?])\s+", text.strip())
    kept = [x for x in sentences if "weights_only" not in x and "trusted source" not in x]
    return " ".join(kept[:2]) or type(error).__name__


def _not_torch(file: Path) -> str | None:
    """What a file is when it cannot be a torch file (e.g. "a text file (its first line:
    'time,jawOpen')"), or None when it may be one: a torch zip archive or a pickle."""
    with open(file, "rb") as handle:
        head = handle.read(512)
    if head.startswith(b"PK\x03\x04") or head[:1] == b"\x80":  # torch.save: zip, legacy pickle
        return None
    if not head:
        return "an empty file"
    try:  # an incremental decoder holds back a character cut at the end of the block
        text = codecs.getincrementaldecoder("utf-8")().decode(head)
    except UnicodeDecodeError:
        text = "\x00"
    if "\x00" in text:
        return f"a binary file (it starts with {head[:8]!r})"
    lines = text.strip().splitlines()
    first = lines[0].strip()[:60] if lines else ""
    return f"a text file (its first line: {first!r})"


def torch_load(path: str | Path, device: str | torch.device, what: str, expected: str = "") -> Any:
    """``torch.load(weights_only=True)`` of a file, every failure a :class:`SpeechError`.

    Args:
        path: the file.
        device: where to map its tensors.
        what: what the file should be, for the messages (e.g. "model checkpoint").
        expected: what may be given instead, for the message on a file that is not a torch
            file at all (e.g. :data:`MODEL_FORMS`).

    Raises:
        SpeechError: the file is missing, cannot be read (its reason, e.g. "Permission
            denied"), or is not a torch file of plain data.
    """
    file = Path(path)
    if not file.is_file():
        raise SpeechError(
            f"{what} {file} does not exist" + (" (it is a folder)" if file.is_dir() else "")
        )
    try:
        foreign = _not_torch(file)
    except OSError as error:  # unreadable: permissions, an I/O error
        raise SpeechError(f"cannot read the {what} {file}: {error.strerror or error}") from None
    if foreign is not None:
        give = f"; give {expected}" if expected else ""
        article = "an" if what[:1].lower() in "aeiou" else "a"
        raise SpeechError(
            f"{file} is {foreign}, not a torch file: it cannot be {article} {what}{give}"
        )
    try:
        return torch.load(file, map_location=device, weights_only=True)
    except OSError as error:  # a read that failed after the first block
        raise SpeechError(f"cannot read the {what} {file}: {error.strerror or error}") from None
    except Exception as error:  # torch raises many types for foreign/corrupt files
        raise SpeechError(f"{file} is not a loadable {what}: {_torch_reason(error)}") from error


def resolve_checkpoint_path(path: str | Path) -> Path:
    """A checkpoint file, or the run folder of ``facekit train -o RUN`` (its ``best.pt``).

    Raises:
        SpeechError: neither an existing file nor a run folder with ``best.pt``/``last.pt``.
    """
    file = Path(path)
    if file.is_dir():
        for name in ("best.pt", "last.pt"):
            if (file / name).is_file():
                return file / name
        raise SpeechError(
            f"{file} is a folder without best.pt or last.pt: give a checkpoint file or the run "
            "folder that 'facekit train -o RUN' wrote"
        )
    if not file.is_file():
        raise SpeechError(
            f"model checkpoint {file} does not exist (use --model default for the embedded one, "
            "a run folder of 'facekit train', a checkpoint file, or openroboexp:PATH/best.pth)"
        )
    return file


def _number(data: dict[str, Any], key: str, file: Path, integer: bool = False) -> float:
    value = data.get(key)
    if isinstance(value, torch.Tensor) and value.numel() == 1:
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise SpeechError(f"{file}: '{key}' must be a number, got {value!r}")
    if integer and value != int(value):
        raise SpeechError(f"{file}: '{key}' must be a whole number, got {value!r}")
    return float(value)


def _names(data: dict[str, Any], key: str, count: int, what: str, file: Path) -> list[str]:
    value = data.get(key)
    if value is None:
        raise SpeechError(f"{file}: '{key}' is missing (the {count} {what}, in output order)")
    if isinstance(value, str) or not isinstance(value, (list, tuple)):
        raise SpeechError(f"{file}: '{key}' must be a list of {count} names, got {value!r}")
    if not all(isinstance(n, str) for n in value):
        raise SpeechError(f"{file}: '{key}' must hold names (strings), got {list(value)!r}")
    if len(value) != count:
        raise SpeechError(f"{file}: {len(value)} {what} in '{key}' for {count} network {what}")
    return list(value)


def _normaliser(data: dict[str, Any], key: str, dim: int, file: Path) -> torch.Tensor | None:
    value = data.get(key)
    if value is None:
        return None
    if not isinstance(value, torch.Tensor) or not value.is_floating_point():
        raise SpeechError(
            f"{file}: '{key}' must be a float tensor of shape ({dim},), got {value!r}"
        )
    if tuple(value.shape) != (dim,):
        raise SpeechError(
            f"{file}: '{key}' has shape {tuple(value.shape)}; the network takes {dim}-d features, "
            f"so it must be ({dim},)"
        )
    if not bool(torch.isfinite(value).all()) or (key == "feature_std" and bool((value <= 0).any())):
        raise SpeechError(
            f"{file}: '{key}' holds NaN, infinite or (for the std) non-positive values"
        )
    return value.float()


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> SpeechCheckpoint:
    """Read a checkpoint with ``torch.load(weights_only=True)``.

    Args:
        path: a checkpoint file, or the run folder ``facekit train -o RUN`` wrote (its
            ``best.pt``).
        device: where to map the tensors.

    Raises:
        SpeechError: missing, not a facekit speech checkpoint, or inconsistent (every field
            is checked: type, shape, and agreement with the network).
    """
    file = resolve_checkpoint_path(path)
    data = torch_load(file, device, "facekit speech checkpoint", MODEL_FORMS)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        hint = (
            " (it looks like the OpenRoboExp release: use --model openroboexp:PATH)"
            if isinstance(data, dict) and "state_dict" in data and "format" not in data
            else ""
        )
        raise SpeechError(f"{file} is not a facekit speech checkpoint (format tag missing){hint}")
    version = _number(data, "version", file, integer=True)
    if version > VERSION:
        raise SpeechError(
            f"{file} has checkpoint version {int(version)}; this facekit reads <= {VERSION}"
        )
    if not isinstance(data.get("network"), dict):
        raise SpeechError(
            f"{file}: 'network' must be a dict of the network's shape, got {data.get('network')!r}"
        )
    try:
        config = NetworkConfig(**data["network"])
        network = ArticulationNetwork(config)
        network.load_state_dict(data["state_dict"])
    except (KeyError, TypeError, ValueError, RuntimeError, AttributeError) as error:
        raise SpeechError(
            f"{file}: network weights do not match its stored shape ({error})"
        ) from error
    frontend = data.get("frontend")
    if not isinstance(frontend, dict) or not isinstance(frontend.get("name"), str):
        raise SpeechError(
            f"{file}: 'frontend' must be a dict with the front-end's 'name' and options "
            f"(e.g. {{'name': 'phonemes'}}), got {frontend!r}"
        )
    names = _names(data, "blendshape_names", config.num_blendshapes, "blendshape names", file)
    styles = _names(data, "style_names", config.num_styles, "style names", file)
    rate_hz = _number(data, "rate_hz", file)
    if rate_hz != FEATURE_RATE_HZ:
        raise SpeechError(
            f"{file}: trained at {rate_hz} Hz; facekit front-ends run at {FEATURE_RATE_HZ} Hz"
        )
    if "window" in data and _number(data, "window", file, integer=True) != config.window:
        raise SpeechError(
            f"{file}: 'window' {data['window']} differs from the network's {config.window}"
        )
    training = data.get("training") or {}
    if not isinstance(training, dict):
        raise SpeechError(f"{file}: 'training' must be a dict, got {type(training).__name__}")
    checkpoint = SpeechCheckpoint(
        network.eval(), dict(frontend), styles, names,
        _normaliser(data, "feature_mean", config.feature_dim, file),
        _normaliser(data, "feature_std", config.feature_dim, file), rate_hz, dict(training),
    )  # fmt: skip
    checkpoint.output_columns()
    return checkpoint
