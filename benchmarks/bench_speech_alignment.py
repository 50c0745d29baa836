"""Lip timing of transcript-aligned phones against the paper's model on the shared clips.

For each clip a transcript is made without listening: pocketsphinx's own large-vocabulary
recogniser (bundled en-us model, ``en-us.lm.bin``) decodes the audio once and its word
hypothesis is taken as the transcript (``--transcript FILE`` uses a real one instead). That
text is force-aligned to the audio (:mod:`facekit.speech.alignment`); the aligned phones go
through the phoneme-timings articulator, the 7 Hz zero-phase filter, and the FLAME rig's mouth
opening (lip vertices 3546/3504), correlated with the paper model's mouth opening at the best
lag within +-200 ms. The default model (allphone recognition, no transcript) is measured on
the same clip in the same run.

    python benchmarks/bench_speech_alignment.py [--data ../shared/data] [--clips jobs_speech_1]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
from reference import add_data_argument, speech_clips

from facekit.coefficients import read_coefficients
from facekit.coefficients.smoothing import smooth_offline
from facekit.rig.loading import load_rig
from facekit.speech.alignment import ForcedAligner, alignment_coefficients
from facekit.speech.audio import Audio, load_audio
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.evaluation import best_lag_correlation, mouth_opening


def recognise(audio: Audio) -> str:
    """Pocketsphinx's large-vocabulary word hypothesis of a 16 kHz recording."""
    import pocketsphinx

    root = pocketsphinx.get_model_path()
    decoder = pocketsphinx.Decoder(
        hmm=os.path.join(root, "en-us", "en-us"),
        lm=os.path.join(root, "en-us", "en-us.lm.bin"),
        dict=os.path.join(root, "en-us", "cmudict-en-us.dict"),
        loglevel="FATAL",
    )
    pcm = (np.clip(audio.samples, -1, 1) * 32767).astype(np.int16).tobytes()
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()
    hyp = decoder.hyp()
    return hyp.hypstr if hyp is not None else ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--clips", nargs="+", default=["jobs_speech_1"])
    parser.add_argument("--transcript", type=Path, help="a transcript for the (single) clip")
    args = parser.parse_args()
    speech = speech_clips(args.data)
    if speech is None:
        return 0
    rig = load_rig(args.data / "flame-arkit")
    aligner = ForcedAligner()
    print("aligned transcript vs the paper's model (mouth opening, best lag within +-200 ms)")
    print(f"{'clip':16s} {'words':>5s} {'recog s':>7s} {'align s':>7s} {'aligned r':>9s} "
          f"{'lag ms':>6s} {'default r':>9s} {'lag ms':>6s}")  # fmt: skip
    for clip in args.clips:
        audio = load_audio(speech / f"{clip}.wav")
        paper = read_coefficients(speech / f"{clip}.openroboexp.txt")
        reference = mouth_opening(paper.values, rig)
        start = time.perf_counter()
        text = args.transcript.read_text() if args.transcript else recognise(audio)
        recognised = time.perf_counter() - start
        start = time.perf_counter()
        alignment = aligner.align(audio, text)
        aligned_s = time.perf_counter() - start
        raw = alignment_coefficients(alignment)
        ours = mouth_opening(np.clip(smooth_offline(raw, 25.0), 0, 1), rig)
        default_raw = DefaultArticulator().coefficients([audio.samples])
        default = mouth_opening(np.clip(smooth_offline(default_raw, 25.0), 0, 1), rig)
        r = best_lag_correlation(ours, reference)
        d = best_lag_correlation(default, reference)
        speech_s = sum(w.end - w.start for w in alignment.words)
        print(f"{clip:16s} {len(alignment.words):5d} {recognised:7.1f} {aligned_s:7.1f} "
              f"{r.correlation:9.3f} {r.lag_s * 1000:6.0f} {d.correlation:9.3f} "
              f"{d.lag_s * 1000:6.0f}")  # fmt: skip
        print(f"  {len(alignment.phones)} phones, words cover {speech_s:.1f} of "
              f"{alignment.duration_s:.1f} s; transcript: {text[:90]}...")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
