"""facekit beside the offline lip-sync peers, scored against the paper model on the shared clips.

For every clip ``<stem>.wav`` in ../shared/data/speech with the paper model's output
``<stem>.openroboexp.txt``, each system animates the audio and is scored with
:func:`facekit.speech.evaluation.compare_lip_sync` through the FLAME rig of
../shared/data/flame-arkit (mouth opening = distance of the lip-centre vertices 3546 and
3504): mouth-opening Pearson r at zero lag and at the best lag within +-200 ms (positive:
late), jawOpen r, median and 95th percentile mouth opening [mm] beside the paper model's,
and seconds of compute per second of audio.

Systems (each as its user runs it, in this process, after one warm-up run of every system on
2 s of synthetic audio, so the time includes loading its model for the file but not Python's
start-up, imports or numba's first-call compilation):

* ``facekit``: ``facekit animate speech.wav -o out.csv`` (the embedded default model);
* ``facekit --text``: ``facekit animate --text-file`` where a transcript is given
  (``--transcript STEM=FILE``, repeatable; else ``<stem>.txt`` in ``--transcripts DIR``,
  default: the transcripts committed beside this script, written from public knowledge);
* ``facekit release``: ``facekit animate --model openroboexp:best.pth`` where
  ``--wav2vec2-model`` names a local (or cached) XLSR CTC model;
* ``openfacefx``: openfacefx 0.24 ``energy --retarget arkit`` (its loudness envelope), and
  ``naive --text --retarget arkit`` where a transcript is given;
* ``pylipsync``: pylipsync 0.2.1 (uLipSync's MFCC vowel templates A/E/I/O/U at 25 fps),
  its vowel weights mapped to ARKit by openfacefx's published ``arkit`` viseme table
  (aa/E/I/O/U), so that no facekit choice enters a peer.

The peers are the ``bench`` extra; a missing one is skipped. pylipsync pulls librosa and
numba, which need numpy < 2.4, so keep them out of the project's environment: a venv of the
peers that sees the project's other packages, e.g.

    python -m venv /work/benchvenv && /work/benchvenv/bin/pip install openfacefx==0.24.0 \
        pylipsync==0.2.1
    echo "$VIRTUAL_ENV/lib/python3.11/site-packages" \
        > /work/benchvenv/lib/python3.11/site-packages/zz-project.pth   # torch, soxr, ...
    PYTHONPATH=. /work/benchvenv/bin/python benchmarks/bench_speech_peers.py \
        [--data ../shared/data] [--transcript STEM=FILE] [--transcripts DIR]
        [--wav2vec2-model PATH_OR_ID] [--clips ...]
"""

from __future__ import annotations

import argparse
import contextlib
import importlib.util
import io
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np
from reference import add_data_argument, speech_clips

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import read_coefficients, to_rate
from facekit.rig.loading import load_rig
from facekit.speech.audio import load_audio
from facekit.speech.evaluation import LipSyncScore, compare_lip_sync

RATE_HZ = 25.0

#: pylipsync's phonemes -> openfacefx's Oculus viseme names (its templates are A, E, I, O, U).
PYLIPSYNC_TO_VISEME = {"aa": "aa", "ee": "E", "ih": "I", "oh": "O", "ou": "U"}


def _coefficients_file(path: Path) -> np.ndarray:
    """(T, 51) ARKit coefficients at 25 Hz of a coefficient file any peer wrote."""
    return np.asarray(to_rate(read_coefficients(path), RATE_HZ).values)


def _quiet(run: Callable[[], object]) -> None:
    """Run a CLI entry point, its chatter swallowed (errors still raise)."""
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        code = run()
    if code not in (0, None):
        raise RuntimeError(f"exited {code}")


def facekit_cli(wav: Path, out: Path, *extra: str) -> np.ndarray:
    from facekit.cli import main

    _quiet(lambda: main(["animate", str(wav), "-o", str(out), *extra]))
    return _coefficients_file(out)


def openfacefx_cli(wav: Path, out: Path, transcript: str | None) -> np.ndarray:
    from openfacefx.cli import main

    livelink = out.with_suffix(".livelink.csv")
    common = ["--retarget", "arkit", "--fps", "25", "--livelink-fps", "25", "-o", str(livelink)]
    if transcript is None:
        _quiet(lambda: main(["energy", "--wav", str(wav), *common]))
    else:
        _quiet(lambda: main(["naive", "--text", transcript, "--wav", str(wav), *common]))
    return _coefficients_file(livelink)


def pylipsync_arkit(wav: Path, frames: int) -> np.ndarray:
    """(frames, 51) ARKit coefficients from pylipsync's vowel weights at 25 fps."""
    from openfacefx.retarget import PRESETS
    from pylipsync import PhonemeAnalyzer

    table = PRESETS["arkit"]
    segments = PhonemeAnalyzer().extract_phoneme_segments(str(wav), fps=int(RATE_HZ))
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    for k, segment in enumerate(segments[:frames]):
        for phoneme in segment.phonemes:
            viseme = PYLIPSYNC_TO_VISEME.get(phoneme.name)
            for target, scale in table.get(viseme, ()) if viseme else ():
                if target in BLENDSHAPE_NAMES:
                    values[k, BLENDSHAPE_NAMES.index(target)] += scale * phoneme.target
    return np.clip(values, 0.0, 1.0)


def _available(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


def _row(name: str, score: LipSyncScore | None, seconds_per_s: float | None, note: str = "") -> str:
    if score is None:
        return f"  {name:18s} {note}"
    return (
        f"  {name:18s} {score.opening_r:7.3f} {score.best.correlation:7.3f} "
        f"{score.best.lag_s * 1000:+7.0f} {score.jaw_open_r:7.3f} {score.median_mm:7.1f} "
        f"{score.p95_mm:7.1f} {score.reference_median_mm:7.1f} {score.reference_p95_mm:7.1f} "
        f"{seconds_per_s:8.3f}{note}"
    )


class _Options(NamedTuple):
    release: Path
    wav2vec2_model: str | None
    openfacefx: bool
    pylipsync: bool


def _systems(
    wav: Path, transcript: Path | None, frames: int, work: Path, options: _Options
) -> list[tuple[str, Callable[[], np.ndarray] | None, str]]:
    """(name, run or None, why skipped) of every system for one clip."""
    text = transcript.read_text(encoding="utf-8").strip() if transcript else None
    missing = "not installed (pip install -e .[bench])"
    release = None
    if options.wav2vec2_model and options.release.is_file():
        model = ["--model", f"openroboexp:{options.release}", "--wav2vec2-model",
                 options.wav2vec2_model]  # fmt: skip
        release = lambda: facekit_cli(wav, work / "fkr.csv", *model)  # noqa: E731
    return [
        ("facekit", lambda: facekit_cli(wav, work / "fk.csv"), ""),
        (
            "facekit --text",
            (lambda: facekit_cli(wav, work / "fkt.csv", "--text-file", str(transcript)))
            if text
            else None,
            "no transcript",
        ),
        (
            "facekit release",
            release,
            "needs --wav2vec2-model (the XLSR model is not available offline)",
        ),
        (
            "openfacefx energy",
            (lambda: openfacefx_cli(wav, work / "ofx", None)) if options.openfacefx else None,
            missing,
        ),
        (
            "openfacefx text",
            (lambda: openfacefx_cli(wav, work / "ofxt", text))
            if options.openfacefx and text
            else None,
            "no transcript" if options.openfacefx else missing,
        ),
        (
            "pylipsync",
            (lambda: pylipsync_arkit(wav, frames)) if options.pylipsync else None,
            missing,
        ),
    ]


def _warm_up(work: Path, options: _Options) -> None:
    """Run every system once on 2 s of synthetic speech: JIT and first-call costs are paid."""
    import soundfile

    t = np.arange(32000) / 16000
    buzz = 0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.4) < 0.2)
    wav = work / "warm.wav"
    soundfile.write(wav, buzz, 16000, subtype="PCM_16")
    transcript = work / "warm.txt"
    transcript.write_text("hello world", encoding="utf-8")
    for _, run, _ in _systems(wav, transcript, 50, work, options):
        if run is not None:
            with contextlib.suppress(Exception):
                run()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_data_argument(parser)
    parser.add_argument(
        "--transcripts", type=Path, default=Path(__file__).resolve().parent,
        help="folder of <stem>.txt transcripts (default: benchmarks/, beside this script)",
    )  # fmt: skip
    parser.add_argument(
        "--transcript", action="append", default=[], metavar="STEM=FILE",
        help="the transcript of one clip (repeatable; before --transcripts)",
    )  # fmt: skip
    parser.add_argument(
        "--wav2vec2-model", default=None,
        help="local folder or cached hub id of the XLSR CTC model: adds facekit running the "
        "paper's released checkpoint (openroboexp/best.pth)",
    )  # fmt: skip
    parser.add_argument("--clips", nargs="*", default=None, help="clip stems (default: all)")
    args = parser.parse_args()
    speech = speech_clips(args.data)
    if speech is None:
        return 0
    rig = load_rig(args.data / "flame-arkit")
    named = {}
    for item in args.transcript:
        stem, sep, file = item.partition("=")
        if not sep or not stem or not file:
            parser.error(f"--transcript {item!r}: give STEM=FILE")
        named[stem] = Path(file)
    release = args.data / "openroboexp" / "best.pth"
    options = _Options(
        release, args.wav2vec2_model, _available("openfacefx"), _available("pylipsync")
    )
    clips = sorted(p.name.split(".")[0] for p in speech.glob("*.openroboexp.txt"))
    clips = [c for c in clips if args.clips is None or c in args.clips]
    print("mouth opening through FLAME lips 3546/3504 vs the paper model's output "
          "(r at lag 0, best r and its lag within +-200 ms, + = late); jawOpen r at lag 0; "
          "openings in mm; s/s = compute seconds per second of audio")  # fmt: skip
    header = (
        f"  {'system':18s} {'r':>7s} {'best r':>7s} {'lag ms':>7s} {'jaw r':>7s} "
        f"{'med mm':>7s} {'p95 mm':>7s} {'paper':>7s} {'p95':>7s} {'s/s':>8s}"
    )
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        _warm_up(work, options)  # imports, JIT and first calls are not the measure here
        for clip in clips:
            wav = speech / f"{clip}.wav"
            if not wav.is_file():
                continue
            paper = _coefficients_file(speech / f"{clip}.openroboexp.txt")
            text_file = named.get(clip, args.transcripts / f"{clip}.txt")
            text = text_file.read_text(encoding="utf-8").strip() if text_file.is_file() else None
            duration = len(load_audio(wav).samples) / 16000.0
            print(f"{clip} ({duration:.1f} s{', transcript given' if text else ', no transcript'})")
            print(header)
            runs = _systems(wav, text_file if text else None, len(paper), work, options)
            for name, run, why in runs:
                if run is None:
                    print(_row(name, None, None, f"skipped: {why}"))
                    continue
                start = time.perf_counter()
                try:
                    values = run()
                except Exception as error:  # a peer failing is a result, not a crash
                    print(_row(name, None, None, f"failed: {type(error).__name__}: {error}"))
                    continue
                elapsed = time.perf_counter() - start
                score = compare_lip_sync(values, paper, rig, RATE_HZ)
                print(_row(name, score, elapsed / duration))
    return 0


if __name__ == "__main__":
    sys.exit(main())
