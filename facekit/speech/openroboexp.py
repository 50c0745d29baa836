"""The paper's released articulation network (OpenRoboExp ``best.pth``), run exactly.

The release (Li, Li, Liu, "Driving Animatronic Robot Facial Expression From Speech", BSD-3)
ships a checkpoint ``{"epoch", "state_dict"}`` of tensors only. Its network,
``window_speech_encoder``, is :class:`facekit.speech.network.ArticulationNetwork` with
D = 392, S = 12, K = 8, H = 64; this module reads the release's state dict into it,
validating every key and shape, and states the release's pipeline around it:

1. features: the CTC logits of ``facebook/wav2vec2-xlsr-53-espeak-cv-ft`` (392 espeak
   phoneme classes at 50 frames/s), every second logit frame kept (25 frames/s), not
   normalised (the wav2vec2 front-end with ``frames="every_second"``);
2. windows of K = 8 frames, zero-padded with K/2 frames at both ends: output frame j sees
   frames j - 4 .. j + 3;
3. ``fc_speech`` -> 3 residual blocks -> + ``fc_subj(one-hot style)`` -> ``fc1`` ReLU ->
   ``fc2`` sigmoid, dropout off, BatchNorm in eval mode;
4. the 51 outputs in the release's own order (:data:`RELEASE_OUTPUT_NAMES`, not Apple's),
   re-ordered here into :data:`facekit.arkit.BLENDSHAPE_NAMES` by permuting ``fc2``'s rows
   (exact: the sigmoid is element-wise);
5. low-pass: ``scipy.signal.butter(5, 6.5, fs=25)`` applied causally with ``lfilter`` from a
   zero state (:func:`release_lowpass`; delays the output a few frames and may overshoot
   [0, 1]), or facekit's zero-phase 7 Hz filter (``smoothing="zero-phase"``).

The release's ``vert_offset_decoder`` (its frozen FLAME blendshape basis, used only in
training) is checked for shape but not used.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError, require_choice
from .frontends.base import FEATURE_RATE_HZ

if TYPE_CHECKING:  # torch is imported only when the release is loaded
    from .checkpoint import SpeechCheckpoint

#: Prefix of ``--model`` values naming a release checkpoint: ``openroboexp:PATH/best.pth``.
MODEL_PREFIX = "openroboexp:"

#: The release's speaking styles (VOCASET training subjects), in one-hot index order.
RELEASE_STYLES: tuple[str, ...] = (
    "FaceTalk_170725_00137_TA", "FaceTalk_170728_03272_TA", "FaceTalk_170731_00024_TA",
    "FaceTalk_170809_00138_TA", "FaceTalk_170811_03274_TA", "FaceTalk_170811_03275_TA",
    "FaceTalk_170904_00128_TA", "FaceTalk_170904_03276_TA", "FaceTalk_170908_03277_TA",
    "FaceTalk_170912_03278_TA", "FaceTalk_170913_03279_TA", "FaceTalk_170915_00223_TA",
)  # fmt: skip

#: The release network's output order (ARKit names; not Apple's order).
RELEASE_OUTPUT_NAMES: tuple[str, ...] = (
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft",
    "eyeSquintLeft", "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight",
    "eyeLookOutRight", "eyeLookUpRight", "eyeSquintRight", "eyeWideRight", "jawForward",
    "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft",
    "mouthSmileLeft", "mouthFrownLeft", "mouthDimpleLeft", "mouthStretchLeft", "mouthRight",
    "mouthSmileRight", "mouthFrownRight", "mouthDimpleRight", "mouthStretchRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper", "mouthPressLeft",
    "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
    "mouthUpperUpRight", "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft",
    "browOuterUpRight", "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft",
    "noseSneerRight",
)  # fmt: skip

#: D, the release's feature size (the XLSR espeak CTC vocabulary).
RELEASE_FEATURE_DIM = 392
#: K, frames per window.
RELEASE_WINDOW = 8
#: H, hidden units.
RELEASE_HIDDEN = 64
#: Dropout of the release's training (off at inference; kept for fine-tuning).
RELEASE_DROPOUT = 0.1
#: The wav2vec2 model whose logits the release was trained on.
RELEASE_WAV2VEC2_MODEL = "facebook/wav2vec2-xlsr-53-espeak-cv-ft"
#: The release's low-pass: Butterworth order and cut-off [Hz], applied causally at 25 Hz.
RELEASE_FILTER_ORDER = 5
RELEASE_CUTOFF_HZ = 6.5

#: Output smoothing of ``facekit animate``: the release's causal filter, facekit's zero-phase
#: 7 Hz filter, or none.
SMOOTHING: tuple[str, ...] = ("release", "zero-phase", "none")

_PREFIX = "window_speech_encoder."
_DECODER_KEY = "vert_offset_decoder.fc.weight"


def _expected_shapes() -> dict[str, tuple[int, ...]]:
    """Release key (without the prefix) -> shape."""
    d, s, h, b = RELEASE_FEATURE_DIM, len(RELEASE_STYLES), RELEASE_HIDDEN, NUM_BLENDSHAPES
    shapes: dict[str, tuple[int, ...]] = {
        "fc_speech.0.weight": (h, d), "fc_speech.0.bias": (h,),
        "fc_subj.0.weight": (h, s), "fc_subj.0.bias": (h,),
        "fc1.0.weight": (2 * h, h), "fc1.0.bias": (2 * h,),
        "fc2.0.weight": (b, 2 * h), "fc2.0.bias": (b,),
        "temporal_fusion.downsample.0.weight": (h, h, 1, 1),
    }  # fmt: skip
    norms = [f"temporal_fusion.blocks.{i}.{j}" for i in range(_num_blocks()) for j in (1, 4)]
    for norm in [*norms, "temporal_fusion.downsample.1"]:
        for name in ("weight", "bias", "running_mean", "running_var"):
            shapes[f"{norm}.{name}"] = (h,)
        shapes[f"{norm}.num_batches_tracked"] = ()
    for i in range(_num_blocks()):
        for j in (0, 3):
            shapes[f"temporal_fusion.blocks.{i}.{j}.weight"] = (h, h, 1, 3)
            shapes[f"temporal_fusion.blocks.{i}.{j}.bias"] = (h,)
    return shapes


def _num_blocks() -> int:
    return int(np.log2(RELEASE_WINDOW))


def _facekit_key(key: str) -> str:
    """The :class:`ArticulationNetwork` parameter of a release key (without the prefix)."""
    for old, new in (
        ("fc_speech.", "speech_fc."),
        ("fc_subj.", "style_fc."),
        ("fc1.0.", "encoder.0."),
        ("fc2.0.", "encoder.3."),
    ):
        if key.startswith(old):
            return new + key[len(old) :]
    return key


def is_openroboexp_model(model: str) -> bool:
    """True for a ``--model`` value ``openroboexp:PATH``."""
    return str(model).startswith(MODEL_PREFIX)


def release_path(model: str) -> Path:
    """The checkpoint path of ``openroboexp:PATH``."""
    if not is_openroboexp_model(model):
        raise SpeechError(f"{model!r} does not name a release checkpoint ({MODEL_PREFIX}PATH)")
    path = str(model)[len(MODEL_PREFIX) :]
    if not path:
        raise SpeechError(f"give the release checkpoint's path: {MODEL_PREFIX}PATH/best.pth")
    return Path(path)


def convert_state_dict(state: Mapping[str, Any], source: str = "checkpoint") -> dict[str, Any]:
    """The release's ``state_dict`` -> an :class:`ArticulationNetwork` state dict (ARKit order).

    Args:
        state: the release's ``state_dict`` (``window_speech_encoder.*`` tensors).
        source: what to call it in error messages (the file).

    Raises:
        SpeechError: a missing or unexpected key, a tensor of another shape, another number of
            temporal-fusion blocks (another window size).
    """
    import torch

    if not isinstance(state, Mapping):
        raise SpeechError(f"{source}: 'state_dict' is a {type(state).__name__}, not a dict")
    encoder = {k[len(_PREFIX) :]: v for k, v in state.items() if str(k).startswith(_PREFIX)}
    blocks = {int(k.split(".")[2]) for k in encoder if k.startswith("temporal_fusion.blocks.")}
    if blocks and len(blocks) != _num_blocks():
        raise SpeechError(
            f"{source} has {len(blocks)} temporal-fusion blocks, i.e. a window of "
            f"{2 ** len(blocks)} frames; the OpenRoboExp release has {_num_blocks()} "
            f"(a window of {RELEASE_WINDOW} frames)"
        )
    expected = _expected_shapes()
    missing = [k for k in expected if k not in encoder]
    if missing:
        raise SpeechError(
            f"{source} is not the OpenRoboExp release: missing key "
            f"{_PREFIX}{missing[0]}" + (f" and {len(missing) - 1} more" if len(missing) > 1 else "")
        )
    unexpected = sorted(k for k in encoder if k not in expected)
    if unexpected:
        raise SpeechError(
            f"{source}: unexpected key {_PREFIX}{unexpected[0]} in the release network"
        )
    ranks = {name: RELEASE_OUTPUT_NAMES.index(name) for name in BLENDSHAPE_NAMES}
    rows = torch.as_tensor([ranks[name] for name in BLENDSHAPE_NAMES])
    out: dict[str, Any] = {}
    for key, shape in expected.items():
        value = encoder[key]
        if not isinstance(value, torch.Tensor):
            raise SpeechError(f"{source}: {_PREFIX}{key} is a {type(value).__name__}, not a tensor")
        if tuple(value.shape) != shape:
            raise SpeechError(
                f"{source}: {_PREFIX}{key} has shape {tuple(value.shape)}, the release's is "
                f"{shape} (D={RELEASE_FEATURE_DIM} features, {len(RELEASE_STYLES)} styles, "
                f"H={RELEASE_HIDDEN}, K={RELEASE_WINDOW}, {NUM_BLENDSHAPES} outputs)"
            )
        if value.is_floating_point():
            if not bool(torch.isfinite(value).all()):
                raise SpeechError(f"{source}: {_PREFIX}{key} holds NaN or infinite values")
            value = value.float()
        if value.dim() == 4:  # the release's (1, k) Conv2d kernels are Conv1d kernels
            value = value[:, :, 0, :]
        if key.startswith("fc2.0."):
            value = value[rows]
        out[_facekit_key(key)] = value.contiguous()
    decoder = state.get(_DECODER_KEY)
    if decoder is not None and (
        not isinstance(decoder, torch.Tensor)
        or decoder.dim() != 2
        or decoder.shape[1] != NUM_BLENDSHAPES
        or decoder.shape[0] % 3
    ):
        raise SpeechError(
            f"{source}: {_DECODER_KEY} must be (3U, {NUM_BLENDSHAPES}), got "
            f"{tuple(getattr(decoder, 'shape', ()))}"
        )
    return out


def load_openroboexp(path: str | Path, device: str = "cpu") -> SpeechCheckpoint:
    """Read the release's ``best.pth`` (``torch.load(weights_only=True)``) as a checkpoint.

    The result is a :class:`~facekit.speech.checkpoint.SpeechCheckpoint` whose network
    outputs ARKit order, whose styles are :data:`RELEASE_STYLES` and whose front-end is the
    release's (wav2vec2 XLSR logits, every second frame, no normalisation); it animates and
    fine-tunes like a checkpoint of ``facekit train``.

    Args:
        path: the release checkpoint (``best.pth``).
        device: torch device to map the tensors to.

    Raises:
        SpeechError: missing or unreadable file, not the release's layout (see
            :func:`convert_state_dict`).
    """
    from .checkpoint import MODEL_FORMS, SpeechCheckpoint, torch_load
    from .network import ArticulationNetwork, NetworkConfig

    file = Path(path)
    data = torch_load(file, device, "OpenRoboExp release checkpoint (best.pth)", MODEL_FORMS)
    if not isinstance(data, Mapping) or "state_dict" not in data:
        keys = sorted(map(str, data)) if isinstance(data, Mapping) else type(data).__name__
        raise SpeechError(
            f"{file} is not the OpenRoboExp release checkpoint: expected a dict with "
            f"'epoch' and 'state_dict', got {keys}"
        )
    state = convert_state_dict(data["state_dict"], str(file))
    config = NetworkConfig(
        feature_dim=RELEASE_FEATURE_DIM, num_styles=len(RELEASE_STYLES), window=RELEASE_WINDOW,
        hidden=RELEASE_HIDDEN, dropout=RELEASE_DROPOUT, num_blendshapes=NUM_BLENDSHAPES,
    )  # fmt: skip
    network = ArticulationNetwork(config)
    network.load_state_dict(state)
    epoch = data.get("epoch")
    return SpeechCheckpoint(
        network=network.to(device).eval(),
        frontend=release_frontend_config(),
        style_names=list(RELEASE_STYLES),
        blendshape_names=list(BLENDSHAPE_NAMES),
        training={"source": f"openroboexp:{file}", "release_epoch": _epoch(epoch)},
    )


def _epoch(value: object) -> int:
    try:
        return int(value)  # type: ignore[call-overload]
    except (TypeError, ValueError, RuntimeError):
        return -1


def release_frontend_config(model: str | None = None) -> dict[str, Any]:
    """The release's front-end as a facekit front-end ``config()``.

    Args:
        model: hub id or local folder of the XLSR CTC model (default: the release's id).
    """
    return {
        "name": "wav2vec2",
        "model": model or RELEASE_WAV2VEC2_MODEL,
        "frames": "every_second",
        "vocab_size": RELEASE_FEATURE_DIM,
    }


def release_style(style: str | int | None) -> int:
    """One-hot index of a release speaking style by name or index (None: the first).

    Raises:
        SpeechError: an unknown name or an index outside 0..11 (the message lists the 12).
    """
    if style is None:
        return 0
    if isinstance(style, int) or str(style).isdigit():
        index = int(style)
        if 0 <= index < len(RELEASE_STYLES):
            return index
    elif str(style) in RELEASE_STYLES:
        return RELEASE_STYLES.index(str(style))
    raise SpeechError(
        f"unknown OpenRoboExp speaking style {style!r}; the release has "
        f"{len(RELEASE_STYLES)}: " + ", ".join(f"{i}={n}" for i, n in enumerate(RELEASE_STYLES))
    )


def run_release(
    checkpoint: SpeechCheckpoint, logits: NDArray[np.floating], style: str | int | None = None
) -> NDArray[np.float64]:
    """(T, 51) raw sigmoid outputs, ARKit order, of (T, 392) 25 Hz logits for one style."""
    import torch

    data = np.asarray(logits, np.float32)
    if data.ndim != 2 or data.shape[1] != RELEASE_FEATURE_DIM:
        raise SpeechError(f"logits must be (T, {RELEASE_FEATURE_DIM}), got {data.shape}")
    network = checkpoint.network.eval()
    with torch.inference_mode():
        out = network.forward_sequence(torch.from_numpy(data), release_style(style))
    return np.asarray(out.double().numpy())


def release_lowpass(
    values: NDArray[np.floating], rate_hz: float = FEATURE_RATE_HZ
) -> NDArray[np.float64]:
    """The release's causal low-pass: ``lfilter(*butter(5, 6.5, fs=rate_hz))`` along time.

    Args:
        values: (T, C) frames at ``rate_hz``.
        rate_hz: frame rate [Hz] (25 in the release).

    Returns:
        (T, C) filtered frames; zero initial state, so they rise from 0 and lag a few frames.
    """
    from scipy import signal

    data = np.asarray(values, np.float64)
    if data.ndim != 2:
        raise SpeechError(f"values must be (T, C), got {data.shape}")
    if not rate_hz > 2 * RELEASE_CUTOFF_HZ:
        raise SpeechError(
            f"the release's {RELEASE_CUTOFF_HZ} Hz low-pass needs a frame rate above "
            f"{2 * RELEASE_CUTOFF_HZ} Hz, got {rate_hz}"
        )
    b, a = signal.butter(RELEASE_FILTER_ORDER, RELEASE_CUTOFF_HZ, btype="low", fs=rate_hz)
    return np.asarray(signal.lfilter(b, a, data, axis=0))


def smooth(values: NDArray[np.floating], smoothing: str, rate_hz: float) -> NDArray[np.float64]:
    """(T, C) frames smoothed by one of :data:`SMOOTHING` (``"release"``, ``"zero-phase"``,
    ``"none"``)."""
    require_choice("smoothing", smoothing, SMOOTHING)
    data = np.asarray(values, np.float64)
    if smoothing == "release":
        return release_lowpass(data, rate_hz)
    if smoothing == "zero-phase":
        from ..coefficients.smoothing import smooth_offline

        return smooth_offline(data, rate_hz)
    return data
