"""``facekit train`` on two shared clips, tested on the third (target r >= 0.8, <= 10 min).

For each held-out clip: a temporary pairs folder links the two other clips' ``<stem>.wav``
and ``<stem>.openroboexp.txt``; the network trains on them (paper optimiser, coefficient loss
through the FLAME ARKit rig with the mouth term), then animates the held-out clip; its mouth
opening is correlated with the paper model's at the best lag.

    python benchmarks/bench_speech_train.py [--frontend mel|phonemes] [--epochs 200] [--holdout CLIP]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from reference import add_data_argument, speech_clips

from facekit.coefficients import read_coefficients
from facekit.rig.loading import load_rig
from facekit.speech.datasets import load_pairs
from facekit.speech.evaluation import best_lag_correlation, mouth_opening
from facekit.speech.frontends import build_frontend
from facekit.speech.inference import animate_file, load_animator
from facekit.speech.training import TrainConfig, train


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--frontend", default="mel", choices=("mel", "phonemes"))
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--holdout", action="append", default=None)
    args = parser.parse_args()
    speech = speech_clips(args.data)
    if speech is None:
        return 0
    rig = load_rig(args.data / "flame-arkit")
    mouth = json.loads((args.data / "flame-arkit" / "mouth_vertices.json").read_text())
    clips = sorted(p.name.split(".")[0] for p in speech.glob("*.openroboexp.txt"))
    for holdout in args.holdout or clips:
        with tempfile.TemporaryDirectory() as tmp:
            pairs = Path(tmp) / "pairs"
            pairs.mkdir()
            for clip in clips:
                if clip != holdout:
                    for name in (f"{clip}.wav", f"{clip}.openroboexp.txt"):
                        (pairs / name).symlink_to(speech / name)
            frontend = build_frontend(args.frontend)
            start = time.perf_counter()
            sequences = load_pairs(pairs, frontend, Path(tmp) / "cache")
            result = train(sequences, frontend.config(), Path(tmp) / "run",
                           TrainConfig(epochs=args.epochs), rig.full_displacements(), mouth,
                           progress=False)  # fmt: skip
            minutes = (time.perf_counter() - start) / 60
            ours = animate_file(speech / f"{holdout}.wav", animator=load_animator(str(result.best)))
            paper = read_coefficients(speech / f"{holdout}.openroboexp.txt")
            r = best_lag_correlation(
                mouth_opening(ours.values, rig), mouth_opening(paper.values, rig)
            )
            frames = sum(len(s.targets) for s in sequences)
            print(f"{args.frontend:8s} train on {'+'.join(c for c in clips if c != holdout):26s} "
                  f"({frames} frames, {args.epochs} epochs, {minutes:.1f} min)  test {holdout:14s} "
                  f"r={r.correlation:.3f} lag={r.lag_s * 1000:+.0f} ms")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
