"""wav2vec2 front-end: the CTC logits of a ``transformers`` ``Wav2Vec2ForCTC`` model.

The paper's model is ``facebook/wav2vec2-xlsr-53-espeak-cv-ft`` (XLSR-53 fine-tuned on
espeak phonemes, 392 logits every 20 ms). Any hub id or local folder with a
``Wav2Vec2ForCTC`` works; nothing is downloaded unless ``local_files_only=False``.

Two ways onto the 25 Hz frames (``frames``): ``"interpolate"`` (default) interpolates the
~50 Hz logits by time; ``"every_second"`` keeps logit frames 0, 2, 4, ... as the paper's
release does (frame ``k`` is then logit frame ``2k``, centred 12.5 ms after ``k / 25`` s).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError, require_choice
from ..audio import SPEECH_RATE_HZ, Audio
from .base import Frontend, frame_count, interpolate_frames

DEFAULT_MODEL_ID = "facebook/wav2vec2-xlsr-53-espeak-cv-ft"

#: Ways of putting the ~50 Hz logit frames onto the 25 Hz feature frames.
FRAME_MODES: tuple[str, ...] = ("interpolate", "every_second")

#: Longest piece fed to the model at once [s]; longer audio goes in overlapping pieces.
MAX_PIECE_S = 20.0


class Wav2Vec2Frontend(Frontend):
    """CTC logits of a wav2vec2 model, D = its vocabulary size (392 for the paper's).

    Args:
        model: hub id or local folder of a ``Wav2Vec2ForCTC``.
        local_files_only: never touch the network (default); an id not in the local cache
            raises :class:`SpeechError`.
        device: torch device string, ``"auto"`` for CUDA when available.
        frames: ``"interpolate"`` or ``"every_second"`` (see the module docstring).
        vocab_size: the CTC vocabulary the caller needs (e.g. 392 for the paper's network);
            a model with another raises :class:`SpeechError`. None accepts any.

    Raises:
        SpeechError: the model cannot be loaded offline, is not a ``Wav2Vec2ForCTC`` (no CTC
            head), or has another vocabulary size than ``vocab_size``.
    """

    name: ClassVar[str] = "wav2vec2"
    context_s: ClassVar[float] = 1.0

    def __init__(
        self,
        model: str = DEFAULT_MODEL_ID,
        local_files_only: bool = True,
        device: str = "auto",
        frames: str = "interpolate",
        vocab_size: int | None = None,
    ) -> None:
        import torch

        self.frames = require_choice("wav2vec2 frame mode", frames, FRAME_MODES)

        try:
            from transformers import Wav2Vec2ForCTC
        except ImportError as error:  # pragma: no cover - a declared dependency
            raise SpeechError("the wav2vec2 front-end needs transformers") from error
        self.model_id = str(model)
        if device == "auto":
            device = "cuda" if torch.cuda.is_available() else "cpu"
        self.device = torch.device(device)
        from transformers.utils import logging as hf_logging

        verbosity = hf_logging.get_verbosity()
        hf_logging.set_verbosity_error()  # its load report is checked below, not printed
        try:
            loaded: Any = Wav2Vec2ForCTC.from_pretrained(
                self.model_id, local_files_only=local_files_only, output_loading_info=True
            )
            network, info = loaded
        except (OSError, ValueError, KeyError, TypeError) as error:
            where = "local folder" if Path(self.model_id).exists() else "model id"
            offline = local_files_only and where == "model id"
            detail = str(error).strip().splitlines()[0] if str(error).strip() else ""
            raise SpeechError(
                f"cannot load wav2vec2 {where} {self.model_id!r}"
                + (
                    " offline: it is not a model folder here nor in the local Hugging Face "
                    "cache; give the folder of a saved Wav2Vec2ForCTC (--wav2vec2-model), or "
                    "put the model in the cache once"
                    if offline
                    else ""
                )
                + (f" ({detail})" if detail and not offline else "")
            ) from error
        finally:
            hf_logging.set_verbosity(verbosity)
        config = network.config
        if getattr(config, "model_type", None) != "wav2vec2":
            raise SpeechError(
                f"{self.model_id!r} is a {getattr(config, 'model_type', 'unknown')!r} model, not "
                f"a wav2vec2 CTC model (e.g. {DEFAULT_MODEL_ID})"
            )
        missing = [k for k in info.get("missing_keys", []) if k.startswith("lm_head")]
        if missing:
            raise SpeechError(
                f"wav2vec2 model {self.model_id!r} has no CTC head ({', '.join(missing)} missing: "
                f"it was saved as {', '.join(config.architectures or ['an unknown class'])}); "
                f"the front-end needs a Wav2Vec2ForCTC such as {DEFAULT_MODEL_ID}"
            )
        if config.vocab_size is None:
            raise SpeechError(f"wav2vec2 model {self.model_id!r} has no CTC vocabulary size")
        if vocab_size is not None and int(config.vocab_size) != vocab_size:
            raise SpeechError(
                f"wav2vec2 model {self.model_id!r} has a CTC vocabulary of {config.vocab_size} "
                f"symbols; {vocab_size} are needed (e.g. {DEFAULT_MODEL_ID}'s espeak phonemes)"
            )
        self._required_vocab = vocab_size
        self._network = network.eval().to(self.device)
        self._vocab = int(config.vocab_size)
        self._stride = int(np.prod(config.conv_stride))
        self._receptive = _receptive_field(list(config.conv_kernel), list(config.conv_stride))
        self._normalise = True
        try:
            from transformers import Wav2Vec2FeatureExtractor

            extractor = Wav2Vec2FeatureExtractor.from_pretrained(
                self.model_id, local_files_only=True
            )
            self._normalise = bool(extractor.do_normalize)
        except (OSError, ValueError):
            pass  # folders saved without a preprocessor config: normalise, as XLSR models expect

    @property
    def dim(self) -> int:
        return self._vocab

    def config(self) -> dict[str, Any]:
        config: dict[str, Any] = {"name": self.name, "model": self.model_id}
        if self.frames != "interpolate":
            config["frames"] = self.frames
        if self._required_vocab is not None:
            config["vocab_size"] = self._required_vocab
        return config

    def to_frames(
        self, values: NDArray[np.float32], times: NDArray[np.float64], num_frames: int
    ) -> NDArray[np.float32]:
        """(N, V) logits at their ``times`` [s] -> (num_frames, V) features at 25 Hz."""
        if self.frames == "interpolate":
            return interpolate_frames(values, times, num_frames)
        kept = np.asarray(values[::2], np.float32)
        if len(kept) == 0:
            raise SpeechError("front-end produced no frames for this audio")
        if len(kept) < num_frames:  # the last frame's logit falls past the audio: hold it
            kept = np.concatenate([kept, np.repeat(kept[-1:], num_frames - len(kept), axis=0)])
        return kept[:num_frames]

    def logits(
        self, samples: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], NDArray[np.float64]]:
        """Raw logits (N, V) and the centre time (N,) [s] of each logit frame."""
        import torch

        data = samples
        if self._normalise:
            data = (data - data.mean()) / np.sqrt(data.var() + 1e-7)
        if len(data) < self._receptive:
            data = np.pad(data, (0, self._receptive - len(data)))
        with torch.inference_mode():
            tensor = torch.from_numpy(np.ascontiguousarray(data, dtype=np.float32))[None].to(
                self.device
            )
            out = self._network(tensor).logits[0].float().cpu().numpy()
        times = (np.arange(len(out)) * self._stride + self._receptive / 2) / SPEECH_RATE_HZ
        return out, times

    def features(self, audio: Audio) -> NDArray[np.float32]:
        samples = self._check(audio)
        piece = int(MAX_PIECE_S * SPEECH_RATE_HZ)
        if len(samples) <= piece:
            values, times = self.logits(samples)
            return self.to_frames(values, times, frame_count(len(samples)))
        from .base import features_chunked

        blocks = (samples[i : i + piece] for i in range(0, len(samples), piece))
        return np.concatenate(list(features_chunked(_Whole(self), blocks, MAX_PIECE_S - 2)))


class _Whole(Frontend):
    """The wrapped front-end's single-piece path, for chunking inside :meth:`features`."""

    name: ClassVar[str] = "wav2vec2"

    def __init__(self, inner: Wav2Vec2Frontend) -> None:
        self.inner = inner

    @property
    def dim(self) -> int:
        return self.inner.dim

    def config(self) -> dict[str, Any]:
        return self.inner.config()

    def features(self, audio: Audio) -> NDArray[np.float32]:
        values, times = self.inner.logits(audio.samples)
        return self.inner.to_frames(values, times, frame_count(len(audio.samples)))


def _receptive_field(kernels: list[int], strides: list[int]) -> int:
    field, jump = 1, 1
    for kernel, stride in zip(kernels, strides, strict=True):
        field += (kernel - 1) * jump
        jump *= stride
    return field
