"""Lip timing of the embedded default model against the paper's model on the shared clips.

For every clip in ../shared/data/speech: mouth opening (FLAME lip vertices 3546/3504 of
flame-arkit, driven by the coefficients) of facekit's default model and of an audio-energy
envelope, each correlated with the paper model's mouth opening at the best lag (+-200 ms).
Target: r >= 0.8 with |lag| <= 40 ms on clips the default was not tuned on (jobs_speech_1).

    python benchmarks/bench_speech_lipsync.py [--data ../shared/data] [--grid]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time

import numpy as np
from reference import add_data_argument, speech_clips

from facekit.coefficients import read_coefficients
from facekit.coefficients.smoothing import smooth_offline
from facekit.rig.loading import load_rig
from facekit.speech.audio import iter_audio_blocks, load_audio
from facekit.speech.coarticulation import articulate
from facekit.speech.default_model import PhoneArticulator
from facekit.speech.evaluation import best_lag_correlation, mouth_opening

TUNED_ON = "jobs_speech_1"


def energy_envelope(samples: np.ndarray, frames: int) -> np.ndarray:
    """RMS over 40 ms around each frame time, 7 Hz zero-phase smoothed."""
    padded = np.pad(samples, (320, 320 + 640 * frames))
    rms = np.sqrt(np.mean(padded[: 640 * frames].reshape(frames, 640) ** 2, axis=1) + 1e-12)
    return smooth_offline(rms[:, None], 25.0)[:, 0]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--grid", action="store_true", help="also print a small timing grid")
    args = parser.parse_args()
    speech = speech_clips(args.data)
    if speech is None:
        return 0
    rig = load_rig(args.data / "flame-arkit")
    model = PhoneArticulator()
    clips = sorted(p.stem.split(".")[0] for p in speech.glob("*.openroboexp.txt"))
    print(
        f"previous default (pocketsphinx phones; bench_speech_default.py measures the default) vs the paper's model (mouth opening, best lag within +-200 ms); tuned on {TUNED_ON}"
    )
    print(
        f"{'clip':16s} {'default r':>9s} {'lag ms':>7s} {'energy r':>9s} {'lag ms':>7s} {'x RT':>6s}"
    )
    cache = {}
    for clip in clips:
        paper = read_coefficients(speech / f"{clip}.openroboexp.txt")
        reference = mouth_opening(paper.values, rig)
        start = time.perf_counter()
        segments = list(model.segments(iter_audio_blocks(speech / f"{clip}.wav")))
        raw = model.coefficients_from_segments(segments, paper.num_frames)
        ours = mouth_opening(smooth_offline(raw, 25.0), rig)
        elapsed = time.perf_counter() - start
        cache[clip] = (segments, reference)
        samples = load_audio(speech / f"{clip}.wav").samples
        energy = energy_envelope(samples, paper.num_frames)
        r = best_lag_correlation(ours, reference)
        e = best_lag_correlation(energy, reference)
        tag = " (tuned)" if clip == TUNED_ON else ""
        print(
            f"{clip:16s} {r.correlation:9.3f} {r.lag_s * 1000:7.0f} {e.correlation:9.3f} "
            f"{e.lag_s * 1000:7.0f} {len(samples) / 16000 / elapsed:6.1f}{tag}"
        )
    if args.grid:
        print("timing grid (decay_s, anticipation_s, rest_openness): r per clip")
        for decay in (0.02, 0.03, 0.05):
            for lead in (0.0, 0.04, 0.06):
                for rest in (0.15, 0.35):
                    params = dataclasses.replace(
                        model.params, decay_s=decay, anticipation_s=lead, rest_openness=rest
                    )
                    cells = []
                    for clip in clips:
                        segments, reference = cache[clip]
                        raw = articulate(segments, len(reference), params)
                        r = best_lag_correlation(
                            mouth_opening(smooth_offline(raw, 25.0), rig), reference
                        )
                        cells.append(f"{clip[:8]} {r.correlation:.3f}@{r.lag_s * 1000:+.0f}ms")
                    print(f"  {decay:.2f} {lead:.2f} {rest:.2f}  " + "  ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
