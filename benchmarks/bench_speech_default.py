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
   (median, 10th percentile) and pooled, English and other languages apart. Closures: for every
   bilabial (b, m, p; IPA spellings map to them) whether the mouth opening reaches within
   ``speech.evaluation.CLOSURE_TOLERANCE`` (3 %) of the rig's own lip travel at ``jawOpen`` = 1
   above the neutral face's lip gap (1.37 mm on FLAME; the rule every closure check uses)
   somewhere in the phone's span widened by :data:`WINDOW_S` each side (the articulator's lip lead, and as much after): the closure
   recall, and the median narrowest gap; open vowels (openness >= 0.7 in ``visemes.py``): the
   median widest opening above the neutral gap. Printed for the default (as ``facekit animate``
   runs it), for the articulator on the exact phones through the 7 Hz smoothing (the reference
   of the r columns) and for the same with the exact closures (``coarticulation.
   closure_fraction``) blended in before and after the smoothing, as the default does
   (``default_model.close_lips``): the ceilings.
3. Speed of ``python -m facekit.cli animate`` as a user runs it (start-up included): a 5-minute
   file (x real time), a 10-second clip (wall), and start-up (a 0.2 s clip).

    python benchmarks/bench_speech_default.py [--data ../shared/data] [--tts DIR [DIR ...]]
        [--tts-minutes 6] [--net WEIGHTS.npz | --latency default|low] [--no-cues] [--previous]
        [--no-speed]

Section 1 also prints the network alone (without the acoustic opening cues of
``speech.opening_cues``); ``--no-cues`` scores the network alone in section 2.

``--tts DIR`` reads held-out corpora already written; otherwise one is synthesised into a
temporary folder when eSpeak NG (and, for their voices, Festival and Flite) is installed.
``--net`` scores a candidate network (``scripts/train_speech_default.py -o``) instead of the
shipped one; ``--latency low`` the shipped low-latency network (``facekit animate --latency
low``, also in section 3).
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import soundfile
from reference import add_data_argument
from speech_heldout import held_out_recordings, reference_params, smoothed

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from facekit.arkit import BLENDSHAPE_NAMES  # noqa: E402
from facekit.coefficients import read_coefficients  # noqa: E402
from facekit.coefficients.smoothing import smooth_offline  # noqa: E402
from facekit.rig.loading import load_rig  # noqa: E402
from facekit.speech.articulation_net import (  # noqa: E402
    LATENCIES,
    load_net,
    shipped_net,
)
from facekit.speech.audio import load_audio  # noqa: E402
from facekit.speech.coarticulation import (  # noqa: E402
    closure_fraction,
)
from facekit.speech.default_model import (  # noqa: E402
    DefaultArticulator,
    PhoneArticulator,
    close_lips,
)
from facekit.speech.evaluation import (  # noqa: E402
    CLOSURE_TOLERANCE,
    best_lag_correlation,
    mouth_opening,
    pearson,
)
from facekit.speech.frontends.base import FEATURE_RATE_HZ  # noqa: E402
from facekit.speech.inference import animate_file  # noqa: E402
from facekit.speech.visemes import OPENNESS  # noqa: E402

#: A phone's span is widened by this each side when looking for its closure or opening [s].
WINDOW_S = 0.04

#: Vowels at least this open (``visemes.OPENNESS``) are the open vowels.
OPEN_VOWEL = 0.7


def phone_extremes(
    opening_mm: np.ndarray, phones: list, closed_mm: float
) -> tuple[list[float], list[float]]:
    """Narrowest gap above ``closed_mm`` per bilabial, widest opening per open vowel [mm].

    Args:
        opening_mm: (T,) mouth opening at 25 Hz [mm].
        phones: the timed phones (``PhonemeSegment``) of the recording.
        closed_mm: the neutral face's lip gap [mm].
    """
    closures, vowels = [], []
    for p in phones:
        lo = max(0, int(np.floor((p.start - WINDOW_S) * 25)))
        hi = min(len(opening_mm), int(np.ceil((p.end + WINDOW_S) * 25)) + 1)
        if hi <= lo:
            continue
        if p.phoneme in ("B", "M", "P"):
            closures.append(float(opening_mm[lo:hi].min() - closed_mm))
        elif OPENNESS.get(p.phoneme, 0.0) >= OPEN_VOWEL:
            vowels.append(float(opening_mm[lo:hi].max() - closed_mm))
    return closures, vowels


def loudness_envelope(samples: np.ndarray, frames: int, db: bool = False) -> np.ndarray:
    """RMS over the 40 ms around each frame time (or its dB), 7 Hz zero-phase smoothed."""
    padded = np.pad(samples.astype(np.float64), (320, 320 + 640 * frames))
    rms = np.sqrt(np.mean(padded[: 640 * frames].reshape(frames, 640) ** 2, axis=1) + 1e-12)
    level = np.maximum(20 * np.log10(rms), 20 * np.log10(rms.max()) - 50) if db else rms
    return smooth_offline(level[:, None], FEATURE_RATE_HZ)[:, 0]


def closed_limit_mm(rig: object) -> float:
    """Largest gap above the neutral one that counts as closed: :data:`CLOSURE_TOLERANCE` of
    the rig's lip travel at ``jawOpen`` = 1 (as ``speech.evaluation.check_closures``) [mm]."""
    probe = np.zeros((2, 51))
    probe[1, BLENDSHAPE_NAMES.index("jawOpen")] = 1.0
    neutral, wide = mouth_opening(probe, rig)  # type: ignore[arg-type]
    return float(CLOSURE_TOLERANCE * abs(wide - neutral) * 1000)


def shared_clips(data: Path, rig: object, previous: bool, model: DefaultArticulator) -> None:
    speech = data / "speech"
    clips = sorted(p.name.split(".")[0] for p in speech.glob("*.openroboexp.txt"))
    print(
        "\n1. shared clips vs the paper model (mouth opening r at lag 0; best r @ lag ms; "
        "median opening above the neutral lip gap, ours and the paper model's)"
    )
    closed = float(mouth_opening(np.zeros((1, 51)), rig)[0])  # type: ignore[arg-type]
    header = f"{'clip':15s} {'default':>8s} {'best@lag':>13s} {'RMS env':>8s} {'best@lag':>13s}"
    header += f" {'dB env':>7s} {'margin':>7s} {'median mm':>9s} {'paper mm':>8s}"
    header += f" {'net alone':>9s} {'best@lag':>13s}"
    header += f" {'previous':>8s}" if previous else ""
    print(header)
    for clip in clips:
        paper = read_coefficients(speech / f"{clip}.openroboexp.txt")
        reference = mouth_opening(paper.values, rig)  # type: ignore[arg-type]
        ours_seq = animate_file(speech / f"{clip}.wav", animator=model)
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
            f"{eb.correlation:7.3f}@{eb.lag_s * 1000:+4.0f} {d:7.3f} {r - max(e, d):+7.3f} "
            f"{(np.median(ours) - closed) * 1000:9.2f} {(np.median(reference) - closed) * 1000:8.2f}"
        )
        alone_seq = animate_file(speech / f"{clip}.wav", animator=replace(model, cues=None))
        alone = mouth_opening(alone_seq.values[:n], rig)  # type: ignore[arg-type]
        ab = best_lag_correlation(alone, reference[:n])
        line += (
            f" {pearson(alone, reference[:n]):9.3f} {ab.correlation:7.3f}@{ab.lag_s * 1000:+4.0f}"
        )
        if previous:
            old = smoothed(PhoneArticulator().coefficients([samples]))[:n]
            line += f" {pearson(mouth_opening(old, rig), reference[:n]):8.3f}"  # type: ignore[arg-type]
        print(line)


def tts_corpus(folders: list[Path] | None, minutes: float, work: Path) -> list[Path]:
    if folders:
        return folders
    if shutil.which("espeak-ng") is None:
        print("\n2. held-out synthetic speech: skipped (eSpeak NG not installed; or pass --tts)")
        return []
    out = work / "heldout"
    subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "speech_tts_corpus.py"), str(out), "--minutes",
         str(minutes), "--seed", "7", "--split", "heldout",
         "--festival", "0.25" if shutil.which("festival") else "0",
         "--flite", "0.25" if shutil.which("flite") else "0"],
        check=True, capture_output=True,
    )  # fmt: skip
    return [out]


def held_out(folder: Path, rig: object, model: DefaultArticulator) -> list[tuple[str, float]]:
    from speech_augment import load_corpus

    corpus = load_corpus(folder)
    params = reference_params(model.net)
    closed_mm = float(mouth_opening(np.zeros((1, 51)), rig)[0]) * 1000  # type: ignore[arg-type]
    limit_mm = closed_limit_mm(rig)
    print(f"\n2. held-out synthetic speech {folder} ({len(corpus)} utterances, "
          f"{sum(len(u.samples) for u in corpus) / 16000 / 60:.1f} min; voices, variants and "
          "sentences not in training)")  # fmt: skip
    print("   reference: the articulator on the synthesiser's exact phones; r of mouth opening")
    print(f"   {'set':26s} {'n':>4s} {'median r':>8s} {'p10 r':>6s} {'pooled':>7s} "
          f"{'lag ms':>6s} {'env med':>7s} {'env pooled':>10s}")  # fmt: skip
    summary = []
    closure_rows = []
    recordings = held_out_recordings(corpus, rig, params)  # type: ignore[arg-type]
    for condition, copies in itertools.groupby(recordings, key=lambda x: x.condition):
        rows: dict[str, list[tuple[float, float, int, np.ndarray, np.ndarray, np.ndarray]]] = {}
        extremes: dict[str, dict[str, tuple[list[float], list[float]]]] = {}
        for x in copies:
            samples, phones, reference, group = x.samples, x.phones, x.reference, x.group
            frames = len(reference)
            closure = closure_fraction(phones, frames, params)
            closed = np.clip(
                close_lips(
                    smooth_offline(close_lips(x.raw_reference, closure), FEATURE_RATE_HZ), closure
                ),
                0,
                1,
            )
            ours = mouth_opening(model.animate([samples], "zero-phase")[:frames], rig)  # type: ignore[arg-type]
            env = loudness_envelope(samples, frames)
            sets = extremes.setdefault(group, {})
            for label, opening in (("default", ours), ("exact phones", reference),
                                   ("exact phones + closures",
                                    mouth_opening(closed, rig))):  # type: ignore[arg-type]  # fmt: skip
                c, v = phone_extremes(opening * 1000, phones, closed_mm)
                kept = sets.setdefault(label, ([], []))
                kept[0].extend(c)
                kept[1].extend(v)
            if np.std(reference) == 0:
                continue
            lag = best_lag_correlation(ours, reference).lag_frames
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
        for group, sets in sorted(extremes.items()):
            for label, (c, v) in sets.items():
                gaps = np.array(c)
                closure_rows.append(
                    f"   {condition + ', ' + group:26s} {label:24s} {len(gaps):5d} "
                    f"{np.mean(gaps <= limit_mm):8.1%} {np.median(gaps):10.2f} "
                    f"{len(v):5d} {np.median(v):10.2f}"
                )
    print(
        f"\n   closures: bilabials whose lips come within {limit_mm:.2f} mm "
        f"({CLOSURE_TOLERANCE:.0%} of the rig's jawOpen lip travel) of the neutral gap "
        f"({closed_mm:.2f} mm); open vowels' widest opening above it"
    )
    print(f"   {'set':26s} {'animation':24s} {'b/m/p':>5s} {'recall':>8s} {'median mm':>10s} "
          f"{'vowels':>5s} {'median mm':>10s}")  # fmt: skip
    for line in closure_rows:
        print(line)
    return summary


def speed(work: Path, source: Path, latency: str) -> None:
    audio = load_audio(source).samples
    print(
        f"\n3. speed of `python -m facekit.cli animate FILE -o OUT.csv --latency {latency}` "
        "(start-up included; "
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
                 str(work / "out.csv"), "--latency", latency], check=True, capture_output=True,
                cwd=ROOT,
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
    parser.add_argument("--tts", type=Path, nargs="+", default=None,
                        help="held-out corpus folders")  # fmt: skip
    network = parser.add_mutually_exclusive_group()
    network.add_argument("--net", type=Path, default=None,
                         help="score these network weights instead of the shipped ones "
                              "(sections 1 and 2; the speed section is skipped)")  # fmt: skip
    network.add_argument("--latency", default=LATENCIES[0], choices=LATENCIES,
                         help="the shipped network of this latency")  # fmt: skip
    parser.add_argument("--no-cues", action="store_true",
                        help="score the network alone, without the acoustic opening cues")  # fmt: skip
    parser.add_argument("--tts-minutes", type=float, default=6.0)
    parser.add_argument("--previous", action="store_true",
                        help="also score the previous default (pocketsphinx phones)")  # fmt: skip
    parser.add_argument("--no-speed", action="store_true")
    args = parser.parse_args()
    if not (args.data / "flame-arkit").is_dir():
        print(f"skipped: no FLAME rig at {args.data / 'flame-arkit'} to measure mouth opening")
        return 0
    rig = load_rig(args.data / "flame-arkit")
    net = shipped_net(args.latency) if args.net is None else load_net(args.net)
    model = DefaultArticulator(net)
    if args.no_cues:
        model = replace(model, cues=None)
    print(f"default model: {json.dumps(model.net.meta)}; acoustic opening cues: {model.cues}")
    print(f"look-ahead {model.lookahead_s * 1000:.1f} ms")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        if (args.data / "speech").is_dir():
            shared_clips(args.data, rig, args.previous, model)
        folders = tts_corpus(args.tts, args.tts_minutes, work)
        for folder in folders:
            held_out(folder, rig, model)
        if not args.no_speed and args.net is not None:
            print("\n3. speed: skipped (it times the CLI, which runs the shipped networks only)")
        elif not args.no_speed:
            source = args.data / "speech" / "jobs_speech_1.wav"
            if not source.is_file() and folders:
                source = next(folders[0].glob("*.wav"))
            if source.is_file():
                speed(work, source, args.latency)
    return 0


if __name__ == "__main__":
    sys.exit(main())
