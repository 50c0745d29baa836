"""Articulation network throughput on CPU, batch inference (target >= 20 000 frames/s on
2 cores; the paper reports > 4000 fps on an RTX 4090).

Prints frames/s for the paper's wav2vec2 feature size (D = 392) and the phoneme/mel sizes,
windowing included, for a 1000 s sequence at 25 Hz, with 2 and 1 torch threads.
"""

from __future__ import annotations

import argparse
import time

import torch

from facekit.speech.network import ArticulationNetwork, NetworkConfig


def frames_per_second(feature_dim: int, frames: int, threads: int, repeats: int = 3) -> float:
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    network = ArticulationNetwork(NetworkConfig(feature_dim=feature_dim, num_styles=8)).eval()
    features = torch.randn(frames, feature_dim)
    best = float("inf")
    with torch.inference_mode():
        network.forward_sequence(features[:1000], 0)  # warm-up
        for _ in range(repeats):
            start = time.perf_counter()
            out = network.forward_sequence(features, 3)
            best = min(best, time.perf_counter() - start)
    assert out.shape == (frames, 51)
    return frames / best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=25000)
    args = parser.parse_args()
    print(f"articulation network, batch of {args.frames} frames (windowing included)")
    for threads in (2, 1):
        for dim, label in ((392, "wav2vec2 logits"), (41, "phonemes"), (160, "mel")):
            fps = frames_per_second(dim, args.frames, threads)
            print(
                f"  threads={threads}  D={dim:3d} ({label:15s})  {fps:10.0f} frames/s"
                f"  = {fps / 20000:.1f}x the 20 000 target, {fps / 4000:.1f}x paper's GPU"
            )


if __name__ == "__main__":
    main()
