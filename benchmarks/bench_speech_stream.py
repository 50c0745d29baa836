"""Streaming latency: audio in -> coefficients out, per frame, default model and checkpoints.

A minute of speech (the shared clips, looped) is paced in real time in 40 ms chunks through
each causal animator; for each frame, latency = wall time it leaves minus wall time its audio
sample arrived. Target: <= 200 ms (look-ahead included; the moonshot 100 ms), none late.

Animators: the default model with each shipped network (``--latency``: ``default``, 147.5 ms of
look-ahead, and ``low``, 67.5 ms; ``--net`` adds articulation networks written by
``scripts/train_speech_default.py``), the previous default (phones), then trained checkpoints: those given with ``--model``, or else
a network with random weights for each of the ``mel`` and ``phonemes`` front-ends (latency
does not depend on the weights; the paper's shape, K = 8, H = 64). For every checkpoint the
stream's raw (unfiltered) output is also compared with the offline inference of the same
audio: max |difference| (mel: exact up to float rounding) and the median per-channel
correlation (phonemes: the live decoder's phones differ from offline decoding).

    python benchmarks/bench_speech_stream.py [--seconds 60] [--lookahead-ms 120] [--model CKPT]
        [--latency default|low] [--net WEIGHTS.npz] [--chunk-ms 40] [--no-checkpoints]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from reference import add_data_argument

from facekit.speech.articulation_net import LATENCIES
from facekit.speech.audio import load_audio
from facekit.speech.stream import (
    StreamingAnimator,
    StreamingDefault,
    StreamingNetwork,
    paced_blocks,
    run_stream,
)


def random_checkpoint(folder: Path, frontend: str) -> Path:
    """A checkpoint of the paper's network shape with random weights."""
    import torch

    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.speech.checkpoint import SpeechCheckpoint, save_checkpoint
    from facekit.speech.frontends import build_frontend
    from facekit.speech.network import ArticulationNetwork, NetworkConfig

    torch.manual_seed(0)
    fe = build_frontend(frontend)
    network = ArticulationNetwork(NetworkConfig(feature_dim=fe.dim)).eval()
    ckpt = SpeechCheckpoint(network, fe.config(), ["speaker"], list(BLENDSHAPE_NAMES))
    return save_checkpoint(folder / f"random-{frontend}.pt", ckpt)


def measure(
    name: str,
    animator: StreamingAnimator,
    samples: np.ndarray,
    budgets_ms: list[float],
    chunk_s: float = 0.04,
) -> np.ndarray:
    start = time.perf_counter()
    frames, timings = run_stream(animator, paced_blocks(samples, chunk_s=chunk_s, realtime=True))
    wall = time.perf_counter() - start
    latency = np.array([t.latency_s for t in timings]) * 1000
    late = ", ".join(f"{int(np.sum(latency > b))} over {b:g} ms" for b in budgets_ms)
    print(f"{name}: {len(samples) / 16000:.0f} s in {wall:.1f} s wall, {len(frames)} frames, "
          f"look-ahead {animator.lookahead_s * 1000:.1f} ms")  # fmt: skip
    print(f"  latency per frame: median {np.median(latency):.0f} ms, p99 "
          f"{np.percentile(latency, 99):.0f} ms, max {latency.max():.0f} ms; late frames: "
          f"{late}")  # fmt: skip
    return np.stack([c for _, c in frames])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument(
        "--lookahead-ms", type=float, default=120.0, help="previous default (phones)"
    )
    parser.add_argument("--budget-ms", type=float, nargs="+", default=[200.0, 100.0],
                        help="latency budgets to count late frames against (the target 200 ms, "
                             "the moonshot 100 ms)")  # fmt: skip
    parser.add_argument("--model", action="append", default=[], help="checkpoint(s) to stream")
    parser.add_argument("--no-default", action="store_true", help="skip the default model")
    parser.add_argument("--latency", action="append", default=[], choices=LATENCIES,
                        help="the default model's shipped network(s) to stream (default: all)")  # fmt: skip
    parser.add_argument("--net", type=Path, action="append", default=[],
                        help="articulation network weights to stream as the default model")  # fmt: skip
    parser.add_argument("--chunk-ms", type=float, default=40.0,
                        help="input chunk of the default model's streams (a microphone's block; "
                             "the previous default and the checkpoints keep 40 ms)")  # fmt: skip
    parser.add_argument("--no-checkpoints", action="store_true",
                        help="skip the previous default and the checkpoints")  # fmt: skip
    args = parser.parse_args()
    if args.no_default and (args.latency or args.net):
        parser.error(
            "--latency and --net choose the default model's networks; not with --no-default"
        )
    clips = sorted((args.data / "speech").glob("*.wav"))
    if clips:
        samples = np.concatenate([load_audio(p).samples for p in clips])
    else:  # no reference data: a buzz with syllable-rate bursts still exercises the decoder
        t = np.arange(int(args.seconds * 16000)) / 16000
        samples = (0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.25) < 0.15)).astype(np.float32)
    need = int(args.seconds * 16000)
    samples = np.tile(samples, need // len(samples) + 1)[:need]
    print(
        f"{args.chunk_ms:g} ms input chunks for the default model (40 ms for the others), "
        "paced in real time"
    )
    if not args.no_default:
        from facekit.speech.articulation_net import load_net, shipped_net
        from facekit.speech.default_model import DefaultArticulator
        from facekit.speech.stream.articulator import StreamingArticulator

        nets = [(f"default model, --latency {name}", shipped_net(name))
                for name in args.latency or LATENCIES]  # fmt: skip
        nets += [(f"default model, {path.name}", load_net(path)) for path in args.net]
        for label, net in nets:
            measure(
                label,
                StreamingArticulator(DefaultArticulator(net)),
                samples,
                args.budget_ms,
                args.chunk_ms / 1000,
            )
    if args.no_checkpoints:
        return 0
    if not args.no_default:
        measure("previous default (phones)", StreamingDefault(args.lookahead_ms / 1000), samples,
                args.budget_ms)  # fmt: skip
    from facekit.speech.inference import NetworkAnimator, load_animator

    with tempfile.TemporaryDirectory() as tmp:
        models = args.model or [str(random_checkpoint(Path(tmp), f)) for f in ("mel", "phonemes")]
        for model in models:
            animator = load_animator(model)
            assert isinstance(animator, NetworkAnimator)
            label = f"{Path(model).name} ({animator.frontend.name})"
            measure(label, StreamingNetwork(animator), samples, args.budget_ms)
            # Agreement with offline, unfiltered, on the first 20 s (unpaced).
            piece = samples[: 16000 * 20]
            offline = animator.coefficients([piece])
            streamed_frames, _ = run_stream(
                StreamingNetwork(animator, smooth=False), paced_blocks(piece, realtime=False)
            )
            streamed = np.stack([c for _, c in streamed_frames])
            varying = [c for c in range(51) if np.std(offline[:, c]) > 1e-9]
            r = [np.corrcoef(streamed[:, c], offline[:, c])[0, 1] for c in varying]
            print(f"  vs offline (raw, 20 s): max |diff| {np.abs(streamed - offline).max():.2e}, "
                  f"median channel r {np.median(r):.3f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
