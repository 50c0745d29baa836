"""Join two articulation networks side by side: one's coefficients, the other's lip closure.

Training the closure output jointly with the coefficients (``scripts/train_speech_default.py
--closure-weight``) gives a good closure detector, but the shared hidden layers then serve the
coefficients less well on noisy and natural voices (docs/speech.md). This script keeps both:
the result is one :class:`~facekit.speech.articulation_net.ArticulationNet` whose hidden layers
are the two networks' side by side (block-diagonal, each residual as before), whose first 51
outputs are exactly ``COEFFICIENTS``' and whose :data:`CLOSURE_OUTPUT` is ``CLOSURE``'s (its input
normalisation folded into its first, pointwise, layer). Both must have the same layer offsets.

    python scripts/merge_speech_closure.py COEFFICIENTS.npz CLOSURE.npz -o OUT.npz
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from facekit.arkit import NUM_BLENDSHAPES
from facekit.errors import SpeechError
from facekit.speech.articulation_net import ArticulationNet, ConvLayer, load_net, save_net


def merge(coefficients: ArticulationNet, closure: ArticulationNet) -> ArticulationNet:
    """One network: ``coefficients``' 51 outputs and ``closure``'s closure output.

    Raises:
        SpeechError: ``closure`` has no closure output, or the two differ in layer offsets or
            features.
    """
    if not closure.has_closure:
        raise SpeechError("the closure network has no closure output")
    a, b = coefficients.layers, closure.layers
    if len(a) != len(b) or any(
        x.offsets.tolist() != y.offsets.tolist() for x, y in zip(a, b, strict=True)
    ):
        raise SpeechError("the two networks' layers have different frame offsets")
    if coefficients.input_dim != closure.input_dim or a[0].offsets.tolist() != [0]:
        raise SpeechError("the two networks must take the same features through a pointwise layer")
    # The closure network's input normalisation folded into its first (pointwise) layer.
    scale = (coefficients.input_std / closure.input_std).astype(np.float64)
    shift = ((coefficients.input_mean - closure.input_mean) / closure.input_std).astype(np.float64)
    first_w = b[0].weight[0].astype(np.float64)
    b = (
        ConvLayer(
            (first_w * scale[:, None])[None].astype(np.float32),
            (b[0].bias + shift @ first_w).astype(np.float32),
            b[0].offsets,
        ),
        *b[1:],
    )
    layers = []
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        k, ia, oa = x.weight.shape
        _, ib, ob = y.weight.shape
        last = i == len(a) - 1
        first = i == 0
        width_in = ia if first else ia + ib
        width_out = NUM_BLENDSHAPES + 1 if last else oa + ob
        w = np.zeros((k, width_in, width_out), np.float32)
        rows_b = slice(0, ib) if first else slice(ia, ia + ib)
        if last:
            w[:, :ia, :NUM_BLENDSHAPES] = x.weight[:, :, :NUM_BLENDSHAPES]
            w[:, rows_b, NUM_BLENDSHAPES] = y.weight[:, :, NUM_BLENDSHAPES]
            bias = np.concatenate([x.bias[:NUM_BLENDSHAPES], y.bias[NUM_BLENDSHAPES:]])
        else:
            w[:, :ia, :oa] = x.weight
            w[:, rows_b, oa:] = y.weight
            bias = np.concatenate([x.bias, y.bias])
        layers.append(ConvLayer(w, bias.astype(np.float32), x.offsets.copy()))
    meta: dict[str, object] = {"coefficients": coefficients.meta, "closure": closure.meta,
            "merged_by": "scripts/merge_speech_closure.py"}  # fmt: skip
    for key in ("trained_by", "rest_openness"):
        if key in coefficients.meta:
            meta[key] = coefficients.meta[key]
    return ArticulationNet(coefficients.input_mean, coefficients.input_std, tuple(layers), meta)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("coefficients", type=Path)
    parser.add_argument("closure", type=Path)
    parser.add_argument("-o", "--output", type=Path, required=True)
    args = parser.parse_args()
    net = merge(load_net(args.coefficients), load_net(args.closure))
    save_net(args.output, net)
    x = np.random.default_rng(0).normal(size=(200, net.input_dim)).astype(np.float32)
    check = load_net(args.output).forward(x)
    print(
        f"wrote {args.output} ({args.output.stat().st_size / 1024:.0f} KiB); coefficients "
        f"differ from {args.coefficients} by at most "
        f"{np.abs(check[:, :NUM_BLENDSHAPES] - load_net(args.coefficients).forward(x)).max():.1e}, "
        f"closure from {args.closure} by "
        f"{np.abs(check[:, -1] - load_net(args.closure).forward(x)[:, -1]).max():.1e}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
