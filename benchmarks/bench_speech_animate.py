"""``facekit animate`` of a 5-minute file with the default model, start-up included.

Target: >= 20x faster than real time. The file is the shared speech clips looped to 5 minutes
(44.1 kHz stereo, so loading and resampling are exercised too); the command runs in a fresh
process, so the time includes interpreter start-up and imports. Peak memory (max RSS) of that
process is printed as well.

    python benchmarks/bench_speech_animate.py [--minutes 5]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile
from reference import add_data_argument

from facekit.speech.audio import load_audio


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--minutes", type=float, default=5.0)
    parser.add_argument("--rate", type=int, default=44100, help="sample rate of the test file [Hz]")
    parser.add_argument("--channels", type=int, default=2)
    args = parser.parse_args()
    clips = sorted((args.data / "speech").glob("*.wav"))
    seconds = args.minutes * 60
    if clips:
        speech = np.concatenate([load_audio(p).samples for p in clips])
    else:
        t = np.arange(16000 * 10) / 16000
        speech = (0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.25) < 0.15)).astype(np.float32)
    with tempfile.TemporaryDirectory() as tmp:
        wav = Path(tmp) / "long.wav"
        rate = args.rate
        from facekit.speech.audio import resample

        looped = np.tile(speech, int(seconds * 16000) // len(speech) + 1)[: int(seconds * 16000)]
        wave = np.repeat(resample(looped, 16000, rate)[:, None], args.channels, axis=1)
        soundfile.write(wav, wave, rate, subtype="PCM_16")
        del wave, looped
        out = Path(tmp) / "long.csv"
        load = os.getloadavg()[0]
        start = time.perf_counter()
        subprocess.run([str(Path(sys.executable).parent / "facekit"), "animate", str(wav), "-o", str(out)],
                       check=True, stdout=subprocess.DEVNULL)  # fmt: skip
        wall = time.perf_counter() - start
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        peak_mb = usage.ru_maxrss / 1024
        cpu_s = usage.ru_utime + usage.ru_stime
    print(f"facekit animate, default model, {args.minutes:.0f} min {rate / 1000:g} kHz {args.channels}-channel file: {wall:.1f} s wall "
          f"= {seconds / wall:.1f}x real time (target 20x); CPU time {cpu_s:.1f} s over all processes; "
          f"peak RSS {peak_mb:.0f} MB; load average before {load:.1f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
