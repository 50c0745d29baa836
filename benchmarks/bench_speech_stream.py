"""Streaming latency of the default model: audio in -> coefficients out, per frame.

A minute of speech (the shared clips, looped) is paced in real time in 40 ms chunks through
the causal default model; for each frame, latency = wall time it leaves minus wall time its
audio sample arrived. Target: <= 200 ms (look-ahead included), none late for 25 Hz.

    python benchmarks/bench_speech_stream.py [--seconds 60] [--lookahead-ms 120]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from facekit.speech.audio import load_audio
from facekit.speech.streaming import StreamingDefault, paced_blocks, run_stream


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument(
        "--data", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared" / "data"
    )
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--lookahead-ms", type=float, default=120.0)
    parser.add_argument("--budget-ms", type=float, default=200.0)
    args = parser.parse_args()
    clips = sorted((args.data / "speech").glob("*.wav"))
    if clips:
        samples = np.concatenate([load_audio(p).samples for p in clips])
    else:  # no reference data: a buzz with syllable-rate bursts still exercises the decoder
        t = np.arange(int(args.seconds * 16000)) / 16000
        samples = (0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.25) < 0.15)).astype(np.float32)
    need = int(args.seconds * 16000)
    samples = np.tile(samples, need // len(samples) + 1)[:need]
    animator = StreamingDefault(lookahead_s=args.lookahead_ms / 1000)
    start = time.perf_counter()
    frames, timings = run_stream(animator, paced_blocks(samples, chunk_s=0.04, realtime=True))
    wall = time.perf_counter() - start
    latency = np.array([t.latency_s for t in timings]) * 1000
    late = int(np.sum(latency > args.budget_ms))
    print(
        f"streamed {args.seconds:.0f} s of speech in {wall:.1f} s wall, {len(frames)} frames, "
        f"look-ahead {args.lookahead_ms:.0f} ms, 40 ms input chunks"
    )
    print(f"latency per frame: median {np.median(latency):.0f} ms, p99 {np.percentile(latency, 99):.0f} ms, "
          f"max {latency.max():.0f} ms; frames over the {args.budget_ms:.0f} ms budget: {late}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
