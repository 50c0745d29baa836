"""The embedded default model: lip timing on real and held-out synthetic speech, and speed.

1. Shared clips (../shared/data/speech, skipped without them): mouth opening (FLAME lips
   3546/3504 of flame-arkit driven by the coefficients) of ``facekit animate``'s default against
   the paper model's output: r at zero lag, r and lag at the best lag (+-200 ms), and the same for
   a loudness envelope (RMS over 40 ms, 7 Hz zero-phase; and its dB form) with the margin.
   None of these clips trained or tuned the default.
2. Held-out synthetic speech (voices, variants and sentences the network never heard:
   ``scripts/speech_tts_corpus.py --split heldout``), clean and augmented (noise, rooms,
   telephone, level, speed): the reference is the articulator driven by the synthesiser's exact
   phone timings, the best any phone-based animation of that speech can do; r per utterance
   (median, 10th percentile) and pooled, English and other languages apart.
3. Speed of ``python -m facekit.cli animate`` as a user runs it (start-up included): a 5-minute
   file (x real time), a 10-second clip (wall), and start-up (a 0.2 s clip).

    python benchmarks/bench_speech_default.py [--data ../shared/data] [--tts DIR]
        [--tts-minutes 6] [--previous] [--no-speed]

``--tts DIR`` reads a held-out corpus already written; otherwise one is synthesised into a
temporary folder when eSpeak NG (and, for its voices, Festival) is installed.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile
from reference import add_data_argument

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from facekit.coefficients import read_coefficients  # noqa: E402
from facekit.coefficients.smoothing import smooth_offline  # noqa: E402
from facekit.rig.loading import load_rig  # noqa: E402
from facekit.speech.audio import load_audio  # noqa: E402
from facekit.speech.coarticulation import CoarticulationParams, articulate  # noqa: E402
from facekit.speech.default_model import DefaultArticulator, PhoneArticulator  # noqa: E402
from facekit.speech.evaluation import best_lag_correlation, mouth_opening, pearson  # noqa: E402
from facekit.speech.frontends.base import frame_count  # noqa: E402
from facekit.speech.inference import animate_file  # noqa: E402


def loudness_envelope(samples: np.ndarray, frames: int, db: bool = False) -> np.ndarray:
    """RMS over the 40 ms around each frame time (or its dB), 7 Hz zero-phase smoothed."""
    padded = np.pad(samples.astype(np.float64), (320, 320 + 640 * frames))
    rms = np.sqrt(np.mean(padded[: 640 * frames].reshape(frames, 640) ** 2, axis=1) + 1e-12)
    level = np.maximum(20 * np.log10(rms), 20 * np.log10(rms.max()) - 50) if db else rms
    return smooth_offline(level[:, None], 25.0)[:, 0]


def smoothed(raw: np.ndarray) -> np.ndarray:
    return np.clip(smooth_offline(raw, 25.0), 0.0, 1.0)


def shared_clips(data: Path, rig: object, previous: bool) -> None:
    speech = data / "speech"
    clips = sorted(p.name.split(".")[0] for p in speech.glob("*.openroboexp.txt"))
    print("\n1. shared clips vs the paper model (mouth opening r at lag 0; best r @ lag ms)")
    header = f"{'clip':15s} {'default':>8s} {'best@lag':>13s} {'RMS env':>8s} {'best@lag':>13s}"
    header += f" {'dB env':>7s} {'margin':>7s}" + (f" {'previous':>8s}" if previous else "")
    print(header)
    for clip in clips:
        paper = read_coefficients(speech / f"{clip}.openroboexp.txt")
        reference = mouth_opening(paper.values, rig)  # type: ignore[arg-type]
        ours_seq = animate_file(speech / f"{clip}.wav")
        n = min(len(reference), ours_seq.num_frames)
        ours = mouth_opening(ours_seq.values[:n], rig)  # type: ignore[arg-type]
        samples = load_audio(speech / f"{clip}.wav").samples
        rms = loudness_envelope(samples, n)
        db = loudness_envelope(samples, n, db=True)
        r, b = pearson(ours, reference[:n]), best_lag_correlation(ours, reference[:n])
        e, eb = pearson(rms, reference[:n]), best_lag_correlation(rms, reference[:n])
        d = pearson(db, reference[:n])
        line = (
            f"{clip:15s} {r:8.3f} {b.correlation:7.3f}@{b.lag_s * 1000:+4.0f} {e:8.3f} "
            f"{eb.correlation:7.3f}@{eb.lag_s * 1000:+4.0f} {d:7.3f} {r - max(e, d):+7.3f}"
        )
        if previous:
            old = smoothed(PhoneArticulator().coefficients([samples]))[:n]
            line += f" {pearson(mouth_opening(old, rig), reference[:n]):8.3f}"  # type: ignore[arg-type]
        print(line)


def tts_corpus(folder: Path | None, minutes: float, work: Path) -> Path | None:
    if folder is not None:
        return folder
    if shutil.which("espeak-ng") is None:
        print("\n2. held-out synthetic speech: skipped (eSpeak NG not installed; or pass --tts)")
        return None
    out = work / "heldout"
    subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "speech_tts_corpus.py"), str(out), "--minutes",
         str(minutes), "--seed", "7", "--split", "heldout",
         "--festival", "0.25" if shutil.which("festival") else "0"],
        check=True, capture_output=True,
    )  # fmt: skip
    return out


def held_out(folder: Path, rig: object) -> list[tuple[str, float]]:
    from speech_augment import augment, load_corpus

    corpus = load_corpus(folder)
    model = DefaultArticulator()
    rest = float(model.net.meta.get("rest_openness", CoarticulationParams().rest_openness))  # type: ignore[arg-type]
    params = CoarticulationParams(rest_openness=rest)
    rng = np.random.default_rng(11)
    print(f"\n2. held-out synthetic speech ({len(corpus)} utterances, "
          f"{sum(len(u.samples) for u in corpus) / 16000 / 60:.1f} min; voices, variants and "
          "sentences not in training)")  # fmt: skip
    print("   reference: the articulator on the synthesiser's exact phones; r of mouth opening")
    print(f"   {'set':26s} {'n':>4s} {'median r':>8s} {'p10 r':>6s} {'pooled':>7s} "
          f"{'lag ms':>6s} {'env med':>7s} {'env pooled':>10s}")  # fmt: skip
    summary = []
    for condition, strength in (("clean", 0.0), ("augmented", 1.0)):
        rows: dict[str, list[tuple[float, float, int, np.ndarray, np.ndarray, np.ndarray]]] = {}
        for utterance in corpus:
            samples, phones = augment(utterance, rng, babble=corpus, strength=strength)
            frames = frame_count(len(samples))
            reference = mouth_opening(smoothed(articulate(phones, frames, params)), rig)  # type: ignore[arg-type]
            ours = mouth_opening(smoothed(model.coefficients([samples]))[:frames], rig)  # type: ignore[arg-type]
            env = loudness_envelope(samples, frames)
            if np.std(reference) == 0:
                continue
            lag = best_lag_correlation(ours, reference).lag_frames
            group = "English" if utterance.language.startswith("en") else "other languages"
            rows.setdefault(group, []).append(
                (pearson(ours, reference), pearson(env, reference), lag, ours, reference, env)
            )
        for group, items in sorted(rows.items()):
            r = np.array([i[0] for i in items])
            e = np.array([i[1] for i in items])
            lags = np.array([i[2] for i in items]) * 40
            pooled = pearson(np.concatenate([i[3] for i in items]),
                             np.concatenate([i[4] for i in items]))  # fmt: skip
            env_pooled = pearson(np.concatenate([i[5] for i in items]),
                                 np.concatenate([i[4] for i in items]))  # fmt: skip
            name = f"{condition}, {group}"
            print(f"   {name:26s} {len(items):4d} {np.median(r):8.3f} {np.percentile(r, 10):6.3f} "
                  f"{pooled:7.3f} {np.median(lags):+6.0f} {np.median(e):7.3f} {env_pooled:10.3f}")  # fmt: skip
            summary.append((name, float(np.median(r))))
    return summary


def speed(work: Path, source: Path) -> None:
    audio = load_audio(source).samples
    print(
        "\n3. speed of `python -m facekit.cli animate FILE -o OUT.csv` (start-up included; "
        f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)"
    )
    for label, seconds in (("start-up (0.2 s clip)", 0.2), ("10 s clip", 10.0),
                           ("5 min file", 300.0)):  # fmt: skip
        clip = np.resize(audio, int(seconds * 16000))
        wav = work / f"speed_{seconds:g}.wav"
        soundfile.write(wav, clip, 16000)
        best, cpu = np.inf, np.inf
        for _ in range(2 if seconds < 60 else 1):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "facekit.cli", "animate", str(wav), "-o",
                 str(work / "out.csv")], check=True, capture_output=True, cwd=ROOT,
            )  # fmt: skip
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            best = min(best, time.perf_counter() - start)
            used = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            cpu = min(cpu, used)
        print(
            f"   {label:22s} {best:6.2f} s wall ({seconds / best:6.1f}x real time), "
            f"{cpu:6.2f} s CPU ({seconds / cpu:6.1f}x)"
        )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_data_argument(parser)
    parser.add_argument("--tts", type=Path, default=None, help="a held-out corpus folder")
    parser.add_argument("--tts-minutes", type=float, default=6.0)
    parser.add_argument("--previous", action="store_true",
                        help="also score the previous default (pocketsphinx phones)")  # fmt: skip
    parser.add_argument("--no-speed", action="store_true")
    args = parser.parse_args()
    if not (args.data / "flame-arkit").is_dir():
        print(f"skipped: no FLAME rig at {args.data / 'flame-arkit'} to measure mouth opening")
        return 0
    rig = load_rig(args.data / "flame-arkit")
    net = DefaultArticulator().net
    print(f"default model: {json.dumps(net.meta)}")
    print(f"look-ahead {DefaultArticulator().lookahead_s * 1000:.1f} ms")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        if (args.data / "speech").is_dir():
            shared_clips(args.data, rig, args.previous)
        folder = tts_corpus(args.tts, args.tts_minutes, work)
        if folder is not None:
            held_out(folder, rig)
        if not args.no_speed:
            source = args.data / "speech" / "jobs_speech_1.wav"
            if not source.is_file() and folder is not None:
                source = next(folder.glob("*.wav"))
            if source.is_file():
                speed(work, source)
    return 0


if __name__ == "__main__":
    sys.exit(main())
