"""wav2vec2 front-end: the CTC logits of a ``transformers`` ``Wav2Vec2ForCTC`` model.

The paper's model is ``facebook/wav2vec2-xlsr-53-espeak-cv-ft`` (XLSR-53 fine-tuned on
espeak phonemes, 392 logits every 20 ms). Any hub id or local folder with a
``Wav2Vec2ForCTC`` works; nothing is downloaded unless ``local_files_only=False``.
The 49 Hz logits are interpolated by time onto the 25 Hz frames.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from ...errors import SpeechError
from ..audio import SPEECH_RATE_HZ, Audio
from .base import Frontend, frame_count, interpolate_frames

DEFAULT_MODEL_ID = "facebook/wav2vec2-xlsr-53-espeak-cv-ft"

#: Longest piece fed to the model at once [s]; longer audio goes in overlapping pieces.
MAX_PIECE_S = 20.0


class Wav2Vec2Frontend(Frontend):
    """CTC logits of a wav2vec2 model, D = its vocabulary size (392 for the paper's).

    Args:
        model: hub id or local folder of a ``Wav2Vec2ForCTC``.
        local_files_only: never touch the network (default); an id not in the local cache
            raises :class:`SpeechError`.
        device: torch device string, ``"auto"`` for CUDA when available.
    """

    name: ClassVar[str] = "wav2vec2"
    context_s: ClassVar[float] = 1.0

    def __init__(
        self, model: str = DEFAULT_MODEL_ID, local_files_only: bool = True, device: str = "auto"
    ) -> None:
        import torch

        try:
            from transformers import Wav2Vec2ForCTC
        except ImportError as error:  # pragma: no cover - a declared dependency
            raise SpeechError("the wav2vec2 front-end needs transformers") from error
        self.model_id = str(model)
        if device == "auto":
            device = "cuda" if torch.cuda.is_available() else "cpu"
        self.device = torch.device(device)
        try:
            network = Wav2Vec2ForCTC.from_pretrained(
                self.model_id, local_files_only=local_files_only
            )
        except (OSError, ValueError) as error:
            where = "local folder" if Path(self.model_id).exists() else "model id"
            raise SpeechError(
                f"cannot load wav2vec2 {where} {self.model_id!r}"
                + (
                    " offline (not in the local Hugging Face cache; download it once with "
                    "local_files_only=False or pass a local folder)"
                    if local_files_only
                    else ""
                )
                + f": {error}"
            ) from error
        self._network = network.eval().to(self.device)
        config = network.config
        if config.vocab_size is None:
            raise SpeechError(f"wav2vec2 model {self.model_id!r} has no CTC vocabulary size")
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
        return {"name": self.name, "model": self.model_id}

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
            return interpolate_frames(values, times, frame_count(len(samples)))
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
        return interpolate_frames(values, times, frame_count(len(audio.samples)))


def _receptive_field(kernels: list[int], strides: list[int]) -> int:
    field, jump = 1, 1
    for kernel, stride in zip(kernels, strides, strict=True):
        field += (kernel - 1) * jump
        jump *= stride
    return field
