"""A small temporal convolution network, acoustic features -> ARKit coefficients, in numpy.

The embedded default's learnt part (:mod:`facekit.speech.default_model`): trained by
``scripts/train_speech_default.py`` on speech the project synthesises itself (eSpeak NG and
Festival voices, exact phone timings, augmented), never on the reference data. The weights
ship as ``facekit/data/speech_articulation.npz`` (and, reading one frame of the future for
live use, ``speech_articulation_low.npz``: :func:`shipped_net`) and run without torch:

* input standardisation (``input_mean``, ``input_std``, (D,));
* layers ``w0 .. w{L-1}`` of shape (K, H_in, H_out) with biases ``b{i}`` and integer frame
  ``offsets{i}`` (K,): output frame t is ``sum_k x[t + offsets[k]] @ w[k] + b``; every layer
  but the last is followed by a ReLU, and a hidden layer whose input and output sizes match
  adds its input (residual);
* a sigmoid on the last layer's output: the 51 coefficients in ARKit order (``output_names``),
  optionally followed by :data:`CLOSURE_OUTPUT`, the probability that the lips are closed for a
  bilabial (b, m, p) in that frame, which the default model uses to close them
  (:func:`facekit.speech.default_model.close_lips`).

The sequence is padded by repeating its first and last frames, so output frame t depends on
input frames ``t - past .. t + future`` only (:attr:`ArticulationNet.past_frames`,
:attr:`~ArticulationNet.future_frames`): a stream that holds ``future`` frames back gives the
same frames as the whole file.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError, require_choice

#: The shipped weights, in facekit's package data.
DEFAULT_WEIGHTS = "speech_articulation.npz"

#: The shipped low-latency weights: the same recipe, one frame (40 ms) of the future.
LOW_LATENCY_WEIGHTS = "speech_articulation_low.npz"

#: The shipped networks by latency (``--latency``): ``"default"`` sees 3 frames (120 ms) of the
#: future, ``"low"`` one frame (40 ms), for live use.
LATENCY_WEIGHTS = {"default": DEFAULT_WEIGHTS, "low": LOW_LATENCY_WEIGHTS}

#: The latencies a shipped network is chosen by, the default first.
LATENCIES = tuple(LATENCY_WEIGHTS)

#: Name of the optional output after the 51 coefficients: P(lips closed for a bilabial).
CLOSURE_OUTPUT = "lipClosure"


@dataclass(frozen=True)
class ConvLayer:
    """One temporal layer.

    Attributes:
        weight: (K, H_in, H_out).
        bias: (H_out,).
        offsets: (K,) int, the input frame of each tap relative to the output frame.
    """

    weight: NDArray[np.float32]
    bias: NDArray[np.float32]
    offsets: NDArray[np.int64]

    def __post_init__(self) -> None:
        if self.weight.ndim != 3 or self.bias.shape != (self.weight.shape[2],):
            raise SpeechError(
                f"layer weight must be (K, H_in, H_out) with a (H_out,) bias, got "
                f"{self.weight.shape} and {self.bias.shape}"
            )
        if self.offsets.shape != (self.weight.shape[0],) or np.any(np.diff(self.offsets) <= 0):
            raise SpeechError(
                f"layer offsets must be K = {self.weight.shape[0]} increasing frame offsets, "
                f"got {self.offsets.tolist()}"
            )

    @property
    def past(self) -> int:
        """Frames before the output frame that the layer reads."""
        return max(0, -int(self.offsets[0]))

    @property
    def future(self) -> int:
        """Frames after the output frame that the layer reads."""
        return max(0, int(self.offsets[-1]))


@dataclass(frozen=True)
class ArticulationNet:
    """The network's weights (see the module docstring).

    Attributes:
        input_mean: (D,) feature mean.
        input_std: (D,) feature standard deviation, > 0.
        layers: the temporal layers, the last one giving the 51 outputs.
        meta: how it was trained (free-form, from the weights file).
    """

    input_mean: NDArray[np.float32]
    input_std: NDArray[np.float32]
    layers: tuple[ConvLayer, ...]
    meta: dict[str, object]

    def __post_init__(self) -> None:
        if not self.layers:
            raise SpeechError("an articulation network needs at least one layer")
        dim = self.input_mean.shape
        if self.input_std.shape != dim or np.any(~(self.input_std > 0)):
            raise SpeechError("input_std must match input_mean's shape and be positive")
        sizes = [dim[0]] + [layer.weight.shape[2] for layer in self.layers]
        for i, layer in enumerate(self.layers):
            if layer.weight.shape[1] != sizes[i]:
                raise SpeechError(
                    f"layer {i} takes {layer.weight.shape[1]} inputs, the one before gives "
                    f"{sizes[i]}"
                )
        if sizes[-1] not in (NUM_BLENDSHAPES, NUM_BLENDSHAPES + 1):
            raise SpeechError(
                f"the last layer must give {NUM_BLENDSHAPES} outputs (the coefficients) or "
                f"{NUM_BLENDSHAPES + 1} (and {CLOSURE_OUTPUT}), not {sizes[-1]}"
            )

    @property
    def output_names(self) -> tuple[str, ...]:
        """The outputs in order: the ARKit coefficients, then :data:`CLOSURE_OUTPUT` if given."""
        extra = (CLOSURE_OUTPUT,) if self.has_closure else ()
        return (*BLENDSHAPE_NAMES, *extra)

    @property
    def has_closure(self) -> bool:
        """Whether the network gives the lip-closure probability after the coefficients."""
        return int(self.layers[-1].weight.shape[2]) == NUM_BLENDSHAPES + 1

    @property
    def input_dim(self) -> int:
        """D, the feature size the network takes."""
        return int(self.input_mean.shape[0])

    @property
    def past_frames(self) -> int:
        """Input frames before an output frame that it depends on."""
        return sum(layer.past for layer in self.layers)

    @property
    def future_frames(self) -> int:
        """Input frames after an output frame that it depends on."""
        return sum(layer.future for layer in self.layers)

    def forward(self, features: NDArray[np.floating], pad: bool = True) -> NDArray[np.float64]:
        """(T, outputs) in (0, 1) for (T, D) features: the 51 coefficients, then the closure
        probability if the network has it (:attr:`output_names`).

        Args:
            features: (T, D) frames.
            pad: repeat the first and last frames for the context beyond the sequence; without
                it the input must already hold that context and the output has
                ``T - past_frames - future_frames`` rows.
        """
        x = np.asarray(features, np.float32)
        if x.ndim != 2 or x.shape[1] != self.input_dim:
            raise SpeechError(f"features must be (T, {self.input_dim}), got shape {tuple(x.shape)}")
        x = (x - self.input_mean) / self.input_std
        if pad:
            x = np.concatenate(
                [np.repeat(x[:1], self.past_frames, 0), x, np.repeat(x[-1:], self.future_frames, 0)]
            )
        for i, layer in enumerate(self.layers):
            n = len(x) - layer.past - layer.future
            if n <= 0:
                return np.zeros((0, len(self.output_names)))
            y = np.broadcast_to(layer.bias, (n, len(layer.bias))).copy()
            for k, offset in enumerate(layer.offsets):
                start = layer.past + int(offset)
                y += x[start : start + n] @ layer.weight[k]
            if i < len(self.layers) - 1:
                np.maximum(y, 0.0, out=y)
                if layer.weight.shape[1] == layer.weight.shape[2]:
                    y += x[layer.past : layer.past + n]
            x = y
        return np.asarray(1.0 / (1.0 + np.exp(-x.astype(np.float64))))


def save_net(path: str | Path, net: ArticulationNet) -> None:
    """Write an :class:`ArticulationNet` as the ``.npz`` :func:`load_net` reads (atomically)."""
    from ..atomic import atomic_path

    arrays: dict[str, NDArray[np.generic]] = {
        "input_mean": net.input_mean, "input_std": net.input_std,
        "output_names": np.array(net.output_names),
        "meta": np.array(json.dumps(net.meta)),
    }  # fmt: skip
    for i, layer in enumerate(net.layers):
        arrays[f"w{i}"] = layer.weight.astype(np.float16)
        arrays[f"b{i}"] = layer.bias.astype(np.float32)
        arrays[f"offsets{i}"] = layer.offsets.astype(np.int64)
    with atomic_path(path) as tmp, open(tmp, "wb") as handle:
        np.savez_compressed(handle, **arrays)  # type: ignore[arg-type]


def load_net(path: str | Path) -> ArticulationNet:
    """Read an articulation network's ``.npz``.

    Raises:
        SpeechError: unreadable file, missing arrays, wrong shapes or output names.
    """
    import zipfile

    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise SpeechError(f"{path} is not an articulation network file ({error})") from error
    try:
        names = [str(n) for n in arrays["output_names"]]
        if names not in (list(BLENDSHAPE_NAMES), [*BLENDSHAPE_NAMES, CLOSURE_OUTPUT]):
            raise SpeechError(
                f"{path}: outputs are not the 51 ARKit blendshapes in order (optionally followed "
                f"by {CLOSURE_OUTPUT})"
            )
        count = sum(1 for key in arrays if key.startswith("w") and key[1:].isdigit())
        layers = tuple(
            ConvLayer(
                arrays[f"w{i}"].astype(np.float32),
                arrays[f"b{i}"].astype(np.float32),
                arrays[f"offsets{i}"].astype(np.int64),
            )
            for i in range(count)
        )
        meta = json.loads(str(arrays["meta"])) if "meta" in arrays else {}
        net = ArticulationNet(
            arrays["input_mean"].astype(np.float32), arrays["input_std"].astype(np.float32),
            layers, meta if isinstance(meta, dict) else {},
        )  # fmt: skip
    except KeyError as error:
        raise SpeechError(f"{path} lacks the array {error}") from error
    if list(net.output_names) != names:
        raise SpeechError(f"{path}: names {len(names)} outputs, its last layer gives "
                          f"{len(net.output_names)}")  # fmt: skip
    return net


def check_latency(latency: str) -> str:
    """``latency`` if it names a shipped network (:data:`LATENCIES`).

    Args:
        latency: the name to check (``"default"``: 147.5 ms of look-ahead, ``"low"``: 67.5 ms).

    Returns:
        ``latency`` unchanged.

    Raises:
        InvalidChoiceError: any other value (the message lists the valid ones).
    """
    return require_choice("latency", latency, LATENCIES)


def shipped_net(latency: str = "default") -> ArticulationNet:
    """A shipped network (:data:`LATENCY_WEIGHTS`), loaded once.

    Args:
        latency: one of :data:`LATENCIES`.

    Raises:
        InvalidChoiceError: an unknown latency.
        SpeechError: the weights are missing from the package data.
    """
    return _load_shipped(LATENCY_WEIGHTS[check_latency(latency)])


@cache
def _load_shipped(name: str) -> ArticulationNet:
    """The shipped weights file ``name``, loaded once whatever form the call took."""
    with resources.as_file(resources.files("facekit") / "data" / name) as path:
        if not path.is_file():
            raise SpeechError(
                f"the default model's weights {name} are missing from facekit's "
                "package data; reinstall facekit or run scripts/train_speech_default.py"
            )
        return load_net(path)


def default_net() -> ArticulationNet:
    """The shipped network of the default latency (:data:`DEFAULT_WEIGHTS`), loaded once."""
    return shipped_net(LATENCIES[0])
