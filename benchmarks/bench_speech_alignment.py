"""The transcript path (``facekit animate X.wav --text-file T``): alignment, lips, robustness.

1. Shared clips with a transcript (``benchmarks/<stem>.txt``, written from public knowledge;
   ``--transcript STEM=FILE`` gives another): mouth opening through the FLAME rig of
   ../shared/data/flame-arkit (lip centres 3546/3504) against the paper model's output,
   r at lag 0, best r and lag within +-200 ms (+ = late), jawOpen r, median / p95 opening
   beside the paper model's [mm], the alignment's confidence, closure recall (b, m, p that
   reach the rig's neutral lip gap + 3 % of its jaw range) and compute seconds per second
   of audio. Rows: the default model (no transcript), ``--text`` as the CLI runs it (aligned
   articulation, the default model where words do not fit), the aligned articulation alone,
   and ``--text`` with damaged transcripts: every 4th word replaced, every 5th word dropped,
   the words in reverse order.
2. Held-out synthetic English (``--tts DIR`` from ``scripts/speech_tts_corpus.py --split
   heldout``: 8 eSpeak NG variants and Festival's HTS voice that nothing here was tuned on;
   or synthesised when eSpeak NG is installed): how many utterances align, at which analysis
   rate; phone boundary error (|onset| of each aligned phone matched to the synthesiser's
   exact phone by an edit-distance alignment of the two phone strings, same broad class)
   median / p90 / share within 20 and 40 ms; mouth-opening r of ``--text``'s output against
   the articulator driven by the exact phones (the ceiling any alignment can reach), closure
   recall of the exact b/m/p in both; word confidence of correct transcripts and of
   transcripts with 30 % of words substituted.
3. Guessed pronunciations (:mod:`facekit.speech.pronunciation`): phone error rate on 2000
   dictionary words each hidden from the lookup while it is guessed.

    python benchmarks/bench_speech_alignment.py [--data ../shared/data]
        [--transcript jobs_speech_1=FILE] [--tts DIR] [--no-shared] [--no-tts]
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from reference import add_data_argument, speech_clips

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import read_coefficients
from facekit.errors import SpeechError
from facekit.rig.face_rig import FaceRig
from facekit.rig.loading import load_rig
from facekit.speech.alignment import (
    ForcedAligner,
    TranscriptAlignment,
    TranscriptAnimation,
    alignment_coefficients,
    animate_transcript,
)
from facekit.speech.audio import Audio, load_audio
from facekit.speech.coarticulation import CoarticulationParams, articulate
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.evaluation import check_closures, compare_lip_sync, mouth_opening, pearson
from facekit.speech.frontends.base import frame_count
from facekit.speech.frontends.phonemes import PhonemeSegment
from facekit.speech.phoneme_timings import finished_values, load_timings
from facekit.speech.visemes import OPENNESS

HERE = Path(__file__).resolve().parent
VOWELS = {p for p, o in OPENNESS.items() if p[0] in "AEIOU"}

#: Replacement words for the damaged transcripts (common English words, fixed order).
OTHER_WORDS = [
    "table",
    "river",
    "seven",
    "morning",
    "garden",
    "yellow",
    "window",
    "paper",
    "music",
    "country",
]


def _header() -> str:
    return (
        f"  {'system':24s} {'r':>6s} {'best@lag':>12s} {'jaw r':>6s} {'med':>5s} {'p95':>5s} "
        f"{'paper':>5s} {'p95':>5s} {'conf':>5s} {'closed':>7s} {'s/s':>6s}"
    )


def _row(
    name: str,
    values: np.ndarray,
    paper: np.ndarray,
    rig: FaceRig,
    seconds: float,
    duration: float,
    alignment: TranscriptAlignment | None,
) -> str:
    s = compare_lip_sync(values, paper, rig)
    conf = f"{alignment.confidence:5.2f}" if alignment else f"{'-':>5s}"
    if alignment:
        c = check_closures(values, alignment.phones, rig)
        closed = f"{c.closed:3d}/{c.closures:<3d}"
    else:
        closed = f"{'-':>7s}"
    return (
        f"  {name:24s} {s.opening_r:6.3f} {s.best.correlation:6.3f}@{s.best.lag_s * 1e3:+4.0f}ms "
        f"{s.jaw_open_r:6.3f} {s.median_mm:5.1f} {s.p95_mm:5.1f} {s.reference_median_mm:5.1f} "
        f"{s.reference_p95_mm:5.1f} {conf} {closed} {seconds / duration:6.3f}"
    )


def _damaged(text: str) -> dict[str, str]:
    words = text.split()
    replaced = [OTHER_WORDS[i % len(OTHER_WORDS)] if i % 4 == 3 else w for i, w in enumerate(words)]
    dropped = [w for i, w in enumerate(words) if i % 5 != 4]
    return {
        "every 4th word replaced": " ".join(replaced),
        "every 5th word dropped": " ".join(dropped),
        "words reversed": " ".join(reversed(words)),
    }


def _timed_text(audio: Audio, text: str) -> tuple[TranscriptAnimation, float]:
    start = time.perf_counter()
    out = animate_transcript(audio, text)
    return out, time.perf_counter() - start


def shared(data: Path, transcripts: dict[str, Path]) -> None:
    speech = speech_clips(data)
    if speech is None:
        return
    rig = load_rig(data / "flame-arkit")
    print("\n1. shared clips with a transcript, vs the paper model (mouth opening through FLAME)")
    for wav in sorted(speech.glob("*.wav")):
        stem = wav.stem
        text_file = transcripts.get(stem, HERE / f"{stem}.txt")
        reference = speech / f"{stem}.openroboexp.txt"
        if not (text_file.is_file() and reference.is_file()):
            continue
        text = text_file.read_text(encoding="utf-8")
        audio = load_audio(wav)
        paper = read_coefficients(reference).values
        duration = audio.duration_s
        print(f"{stem} ({duration:.1f} s, transcript {text_file.name}, {len(text.split())} words)")
        print(_header())
        start = time.perf_counter()
        default = finished_values(DefaultArticulator().coefficients([audio.samples]))
        seconds = time.perf_counter() - start
        print(_row("default (no transcript)", default, paper, rig, seconds, duration, None))
        result, seconds = _timed_text(audio, text)
        alignment = result.alignment
        print(_row("--text", result.values, paper, rig, seconds, duration, alignment))
        if alignment is not None:
            aligned = finished_values(alignment_coefficients(alignment))
            print(_row("  aligned only", aligned, paper, rig, seconds, duration, alignment))
            print(f"    aligned at {alignment.frame_rate_hz:.0f} Hz; guessed: "
                  f"{', '.join(alignment.guessed) or 'none'}")  # fmt: skip
        for name, damaged in _damaged(text).items():
            result, seconds = _timed_text(audio, damaged)
            print(_row(f"--text, {name}", result.values, paper, rig, seconds, duration,
                       result.alignment))  # fmt: skip


def _broad(phone: str) -> str:
    return "S" if phone == "SIL" else ("V" if phone in VOWELS else "C")


def matched_onsets(exact: list[PhonemeSegment], aligned: list[PhonemeSegment]) -> list[float]:
    """|onset error| [s] of aligned phones matched to exact ones (edit distance, same class)."""
    ref = [p for p in exact if p.phoneme != "SIL"]
    hyp = [p for p in aligned if p.phoneme != "SIL"]
    n, m = len(ref), len(hyp)
    cost = np.zeros((n + 1, m + 1))
    cost[:, 0], cost[0, :] = np.arange(n + 1), np.arange(m + 1)
    step = np.zeros((n + 1, m + 1), int)
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            a, b = ref[i - 1].phoneme, hyp[j - 1].phoneme
            sub = 0.0 if a == b else (0.5 if _broad(a) == _broad(b) else 1.5)
            options = (cost[i - 1, j - 1] + sub, cost[i - 1, j] + 1, cost[i, j - 1] + 1)
            step[i, j] = int(np.argmin(options))
            cost[i, j] = options[step[i, j]]
    i, j, errors = n, m, []
    while i > 0 and j > 0:
        if step[i, j] == 0:
            if _broad(ref[i - 1].phoneme) == _broad(hyp[j - 1].phoneme):
                errors.append(abs(ref[i - 1].start - hyp[j - 1].start))
            i, j = i - 1, j - 1
        elif step[i, j] == 1:
            i -= 1
        else:
            j -= 1
    return errors


def held_out(folder: Path, data: Path) -> None:
    manifest = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    english = [e for e in manifest if str(e["language"]).startswith("en")]
    flame = data / "flame-arkit"
    rig = load_rig(flame) if flame.is_dir() else None
    print(f"\n2. held-out synthetic English ({len(english)} utterances of {folder}), "
          f"--text vs the articulator on the exact phones")  # fmt: skip
    aligner = ForcedAligner()
    rng = random.Random(3)
    vocabulary = " ".join(str(e["text"]) for e in english).split()
    errors: list[float] = []
    rs: list[float] = []
    rates: dict[float, int] = {}
    closed = [0, 0, 0]  # exact articulation, --text output, bilabials
    confidences: dict[str, list[float]] = {"correct": [], "30% substituted": []}
    failed: list[str] = []
    audio_s = compute_s = 0.0
    for entry in english:
        audio = load_audio(folder / f"{entry['id']}.wav")
        exact = load_timings(folder / f"{entry['id']}.phones.json")
        audio_s += audio.duration_s
        start = time.perf_counter()
        try:
            result = animate_transcript(audio, str(entry["text"]), aligner)
        except SpeechError as error:
            failed.append(f"{entry['id']}: {error}")
            continue
        compute_s += time.perf_counter() - start
        if result.alignment is None:
            failed.append(f"{entry['id']}: {result.message}")
            continue
        alignment = result.alignment
        rates[alignment.frame_rate_hz] = rates.get(alignment.frame_rate_hz, 0) + 1
        errors.extend(matched_onsets(exact, alignment.phones))
        n = frame_count(len(audio.samples))
        # The exact phones without the pre-onset opening (synthetic voices take no breath).
        truth = finished_values(articulate(exact, n, CoarticulationParams(pre_onset=None)))
        ours = result.values[:n]
        if rig is not None:
            rs.append(pearson(mouth_opening(ours, rig), mouth_opening(truth, rig)))
            for k, values in enumerate((truth, ours)):
                check = check_closures(values, exact, rig)
                closed[k] += check.closed
            closed[2] += check.closures
        else:
            jaw = BLENDSHAPE_NAMES.index("jawOpen")
            rs.append(pearson(ours[:, jaw], truth[:, jaw]))
        confidences["correct"].extend(w.confidence for w in alignment.words)
        words = str(entry["text"]).split()
        swapped = [rng.choice(vocabulary) if rng.random() < 0.3 else w for w in words]
        try:
            damaged = aligner.align(audio, " ".join(swapped))
        except SpeechError:
            confidences["30% substituted"].append(0.0)
        else:
            confidences["30% substituted"].extend(w.confidence for w in damaged.words)
    e = np.asarray(errors) * 1e3
    print(f"  aligned {len(english) - len(failed)} of {len(english)} "
          f"(analysis rate: {', '.join(f'{r:.0f} Hz x{c}' for r, c in sorted(rates.items()))}); "
          f"{compute_s / max(audio_s, 1e-9):.3f} s per s of audio")  # fmt: skip
    for line in failed:
        print(f"    failed: {line[:120]}")
    if len(e):
        print(f"  phone onset error: median {np.median(e):.1f} ms, p90 {np.percentile(e, 90):.1f} "
              f"ms, within 20 ms {np.mean(e < 20):.0%}, within 40 ms {np.mean(e < 40):.0%} "
              f"({len(e)} matched phones)")  # fmt: skip
    if rs:
        what = "mouth-opening" if rig is not None else "jawOpen"
        print(f"  {what} r vs the exact-phone articulation: median {np.median(rs):.3f}, "
              f"10th pct {np.percentile(rs, 10):.3f}, mean {np.mean(rs):.3f}")  # fmt: skip
    if closed[2]:
        print(
            f"  closure recall of the exact b/m/p: exact-phone articulation "
            f"{closed[0] / closed[2]:.2f}, --text {closed[1] / closed[2]:.2f} ({closed[2]})"
        )
    for name, scores in confidences.items():
        v = np.asarray(scores)
        print(f"  word confidence, {name} transcripts: median {np.median(v):.2f}, "
              f"share < 0.5: {np.mean(v < 0.5):.0%} ({len(v)} words)")  # fmt: skip


def pronunciation_error(words: int = 2000) -> None:
    import os

    import pocketsphinx

    from facekit.speech.pronunciation import guess_pronunciation

    path = os.path.join(pocketsphinx.get_model_path(), "en-us", "cmudict-en-us.dict")
    dictionary: dict[str, str] = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        word, *phones = line.split()
        if "(" not in word:
            dictionary[word] = " ".join(phones)
    sample = random.Random(0).sample([w for w in dictionary if w.isalpha()], words)
    edits = total = exact = 0
    for word in sample:
        guess = guess_pronunciation(word, _without(dictionary, word))
        truth = dictionary[word].split()
        distance = _edit_distance(guess.split(), truth)
        edits += distance
        total += len(truth)
        exact += distance == 0
    print(
        f"\n3. guessed pronunciations of {words} dictionary words hidden from the lookup: "
        f"phone error rate {edits / total:.1%}, words exactly right {exact / words:.0%}"
    )


def _without(dictionary: dict[str, str], hidden: str) -> Callable[[str], str | None]:
    """The dictionary's lookup with one word hidden."""
    return lambda w: None if w == hidden else dictionary.get(w)


def _edit_distance(a: list[str], b: list[str]) -> int:
    row = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        previous, row[0] = row[:], i
        for j, y in enumerate(b, 1):
            row[j] = min(previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (x != y))
    return row[-1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_data_argument(parser)
    parser.add_argument("--transcript", action="append", default=[], metavar="STEM=FILE",
                        help="transcript of a shared clip (default benchmarks/STEM.txt)")  # fmt: skip
    parser.add_argument("--tts", type=Path, help="held-out corpus folder (manifest.json)")
    parser.add_argument("--tts-minutes", type=float, default=6.0)
    parser.add_argument("--no-shared", action="store_true")
    parser.add_argument("--no-tts", action="store_true")
    args = parser.parse_args()
    transcripts = {}
    for item in args.transcript:
        stem, _, file = item.partition("=")
        transcripts[stem] = Path(file)
    if not args.no_shared:
        shared(args.data, transcripts)
    if not args.no_tts:
        with tempfile.TemporaryDirectory() as scratch:
            from bench_speech_default import tts_corpus

            # tts_corpus gives back the folders it was given, or the one it made (none
            # without eSpeak NG)
            given = [args.tts] if args.tts is not None else None
            for folder in tts_corpus(given, args.tts_minutes, Path(scratch)):
                held_out(folder, args.data)
    pronunciation_error()
    return 0


if __name__ == "__main__":
    sys.exit(main())
