"""Render 60 s of speech-driven playback at 25 fps to MP4 (target: <= 60 s wall time).

Usage::

    python benchmarks/bench_render.py --spec DIR [--seconds 60] [--size 512] [--side-by-side]

``DIR`` is a design folder (e.g. ``facekit design meshes/default_face --out DIR``). The example
utterance ``examples/speech_hello.wav`` is animated with the default speech model, its
coefficients and audio tiled to the requested length, then :func:`facekit.viz.render.render_video`
runs end to end (IK, servo simulation, rasterising, H.264 + AAC). Prints the wall time of each
stage, the frames per second and the ratio to real time, next to the time a fixed numpy
workload takes now (a baseline for how loaded the machine is).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def numpy_baseline_s() -> float:
    """Wall time of a fixed numpy workload (100 x 1M-element multiply-add)."""
    values = np.random.default_rng(0).random(1_000_000)
    started = time.perf_counter()
    for _ in range(100):
        values = values * 0.999 + 0.001
    return time.perf_counter() - started


def main() -> int:
    import soundfile

    from facekit.coefficients import CoefficientSequence
    from facekit.spec import load_spec
    from facekit.speech.inference import animate_file
    from facekit.viz.render import render_video

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, required=True, help="design folder")
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--side-by-side", action="store_true")
    args = parser.parse_args()
    spec = load_spec(args.spec)
    wav = ROOT / "examples" / "speech_hello.wav"
    utterance = animate_file(wav)
    repeats = int(np.ceil(args.seconds * utterance.rate_hz / utterance.num_frames))
    values = np.tile(utterance.values, (repeats, 1))[: int(args.seconds * utterance.rate_hz)]
    sequence = CoefficientSequence.from_rate(values, utterance.rate_hz)
    samples, rate = soundfile.read(str(wav), dtype="float32")
    audio = np.tile(samples, int(np.ceil(args.seconds * rate / len(samples))))
    baseline = numpy_baseline_s()
    with tempfile.TemporaryDirectory() as folder:
        audio_path = Path(folder) / "speech.wav"
        soundfile.write(str(audio_path), audio[: int(args.seconds * rate)], rate)
        started = time.perf_counter()
        report = render_video(
            spec, sequence, Path(folder) / "speech.mp4", audio=audio_path, size=args.size,
            side_by_side=args.side_by_side, progress=False,
        )  # fmt: skip
        total = time.perf_counter() - started
        megabytes = report.path.stat().st_size / 1e6
    print(f"spec {spec.name}: {len(spec.neutral)} vertices, {len(spec.faces)} triangles")
    print(f"video: {report.frames} frames ({args.seconds:g} s at {report.fps:g} fps), "
          f"{report.width}x{report.height}, {megabytes:.1f} MB")  # fmt: skip
    print(f"simulate (IK + servo dynamics): {report.seconds_simulate:.1f} s")
    print(f"rasterise + encode:             {report.seconds_render:.1f} s "
          f"({report.frames / report.seconds_render:.1f} frames/s)")  # fmt: skip
    print(f"total: {total:.1f} s = {total / args.seconds:.2f} x real time "
          f"(target <= 1.00: {'PASS' if total <= args.seconds else 'FAIL'})")  # fmt: skip
    print(f"machine load baseline (fixed numpy workload): {baseline:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
