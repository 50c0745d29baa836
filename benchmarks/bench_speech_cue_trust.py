"""When does the loudness cue help? Per recording, r at several loudness weights and what the
input says about the envelope's trust.

The default model adds a standardised loudness envelope to the network's opening with a fixed
weight (``speech.opening_cues.OpeningCueParams.loudness_weight``, 0.25). A per-recording
estimate of how far the envelope can be trusted as an articulation cue would set that weight
from the input. This benchmark measures, without changing the model, whether candidate
estimates predict when a larger weight helps:

* for each recording, mouth-opening r (FLAME lips 3546/3504, as ``bench_speech_default.py``)
  of ``facekit animate``'s default at each loudness weight of ``--weights`` (the formant cue,
  the SNR weight, the confidence, the closures and the pre-onset opening as shipped);
* per recording, from the input alone (whole recording, over its non-silent frames):
  ``agreement``, Pearson r of the loudness cue (``OpeningCues``' band amplitude above the noise
  floor) with the network's own openness (network alone, no cues, no pre-onset opening: a clean
  close-mic recording should agree, a hall smears the envelope); ``modulation``, the fraction of
  the log envelope's variance above 0.5 Hz that lies at syllable rates (2-8 Hz, zero-phase
  Butterworth), which reverberation and noise flatten; ``modulation dB``, the standard deviation
  of that 2-8 Hz part [dB]; ``smear``, the lag-1 autocorrelation of the standardised envelope;
  and, needing the target, ``envelope r``, the RMS envelope's r (the oracle);
* Spearman's rank correlation of each statistic with the gain of weight 0.25 over 0 and of 1
  over 0.25, and the mean gain over weight 0 by quintile of ``agreement``, ``smear`` and
  ``envelope r``.

Material: held-out synthetic speech (``--tts``, clean and augmented with the same seed as
``bench_speech_default.py``; reference: the articulator on the exact phones) and recordings with
the paper model's output (the shared clips, and ``--clips DIR`` with ``NAME.wav`` beside
``NAME.openroboexp.txt``: the layout of ``../shared/data/speech``), which are only printed,
never fitted.

    python benchmarks/bench_speech_cue_trust.py [--data ../shared/data] [--tts DIR [DIR ...]]
        [--clips DIR] [--weights 0,0.25,0.5,1,2]
"""

from __future__ import annotations

import argparse
import itertools
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from reference import add_data_argument

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from bench_speech_default import loudness_envelope  # noqa: E402
from speech_heldout import held_out_recordings, reference_params  # noqa: E402

from facekit.coefficients import read_coefficients  # noqa: E402
from facekit.rig.loading import load_rig  # noqa: E402
from facekit.speech.audio import load_audio  # noqa: E402
from facekit.speech.default_model import DefaultArticulator, finish, log_mel_frames  # noqa: E402
from facekit.speech.evaluation import mouth_opening, pearson  # noqa: E402
from facekit.speech.frontends.base import FEATURE_RATE_HZ  # noqa: E402
from facekit.speech.opening_cues import (  # noqa: E402
    OpeningCueParams,
    OpeningCues,
    opening_direction,
)

#: The per-recording statistics, in print order; the last needs the target.
STATISTICS = ("agreement", "modulation", "modulation dB", "smear", "envelope r")


@dataclass(frozen=True)
class Recording:
    """One recording's r at each loudness weight and its statistics.

    Attributes:
        label: the set it belongs to (or the clip's name).
        r: mouth-opening r per loudness weight.
        stats: the :data:`STATISTICS` by name.
    """

    label: str
    r: dict[float, float]
    stats: dict[str, float]


def input_statistics(log_mel: list[np.ndarray]) -> dict[str, float]:
    """The statistics of :data:`STATISTICS` that need only the input (no target).

    Args:
        log_mel: the recording's log-mel frames in their chunks
            (``default_model.log_mel_frames``).
    """
    from scipy.signal import butter, sosfiltfilt

    cues = OpeningCues(OpeningCueParams())
    cues.push(np.concatenate(log_mel))
    loudness, active = cues.queued.loudness, cues.queued.active
    alone = DefaultArticulator(cues=None, pre_onset=None).mel_articulation(log_mel).values
    direction = opening_direction()
    openness = alone @ direction / float(direction @ direction)
    n = min(len(loudness), len(openness))
    loudness, active, openness = loudness[:n], active[:n], openness[:n]
    level = np.log(loudness + 1e-3 * max(float(loudness.max()), 1e-12))
    syllables = sosfiltfilt(
        butter(2, (2.0, 8.0), "bandpass", fs=FEATURE_RATE_HZ, output="sos"), level
    )
    moving = sosfiltfilt(butter(2, 0.5, "highpass", fs=FEATURE_RATE_HZ, output="sos"), level)
    held = loudness[active]
    z = (held - held.mean()) / max(float(held.std()), 1e-12)
    return {
        "agreement": pearson(held, openness[active]),
        "modulation": float(syllables[active].var() / max(float(moving[active].var()), 1e-12)),
        "modulation dB": float(np.std(syllables[active]) * 10.0 / np.log(10.0)),
        "smear": float(np.mean(z[1:] * z[:-1])) if len(z) > 1 else 0.0,
    }


def score(
    samples: np.ndarray, reference: np.ndarray, rig: object, models: dict[float, DefaultArticulator]
) -> tuple[dict[float, float], dict[str, float]]:
    """Mouth-opening r of each model (``animate(..., "zero-phase")``) and the statistics.

    The mel analysis runs once per recording: every model, and the statistics, read the same
    log-mel frames (``default_model.log_mel_frames``).

    Args:
        samples: (N,) 16 kHz audio.
        reference: (T,) the reference mouth opening [m].
        rig: the rig whose lips give the opening.
        models: the default model at each loudness weight.

    Returns:
        r per weight, and the :data:`STATISTICS` by name.
    """
    log_mel = list(log_mel_frames([samples]))
    n = len(reference)
    r = {}
    for weight, model in models.items():
        values = finish(*model.mel_articulation(log_mel), "zero-phase")
        m = min(n, len(values))
        r[weight] = pearson(mouth_opening(values[:m], rig), reference[:m])  # type: ignore[arg-type]
    stats = input_statistics(log_mel)
    stats["envelope r"] = pearson(loudness_envelope(samples, n), reference)
    return r, stats


def held_out(folder: Path, rig: object, models: dict[float, DefaultArticulator]) -> list[Recording]:
    """The held-out recordings of ``bench_speech_default.py`` (the same copies and reference:
    ``speech_heldout.held_out_recordings``), scored; those with a still reference are left out.
    """
    from speech_augment import load_corpus

    params = reference_params(next(iter(models.values())).net)
    out = []
    for x in held_out_recordings(load_corpus(folder), rig, params, other="other"):  # type: ignore[arg-type]
        if np.std(x.reference) == 0:
            continue
        r, stats = score(x.samples, x.reference, rig, models)
        out.append(Recording(f"{folder.name} {x.condition} {x.group}", r, stats))
    return out


def clips(folder: Path, rig: object, models: dict[float, DefaultArticulator]) -> list[Recording]:
    out = []
    for paper_file in sorted(folder.glob("*.openroboexp.txt")):
        name = paper_file.name.split(".")[0]
        wav = folder / f"{name}.wav"
        if not wav.is_file():
            continue
        reference = mouth_opening(read_coefficients(paper_file).values, rig)  # type: ignore[arg-type]
        r, stats = score(load_audio(wav).samples, reference, rig, models)
        out.append(Recording(name, r, stats))
    return out


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    from scipy.stats import spearmanr

    return float(spearmanr(a, b)[0])


def quintiles(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The quintile edges of (n,) values and the quintile of each, every value in exactly one.

    Args:
        values: (n,) statistics, n >= 1.

    Returns:
        (6,) edges (min, the four inner quantiles, max) and (n,) quintile indices in 0..4:
        quintile q holds ``edges[q] <= v < edges[q + 1]``, the last also its maximum (a value
        on an inner edge counts in the upper quintile only).
    """
    edges = np.quantile(values, np.linspace(0, 1, 6))
    return edges, np.digitize(values, edges[1:-1])


def report(recordings: list[Recording], weights: list[float]) -> None:
    print(f"\n   median r per set at loudness weight {', '.join(f'{w:g}' for w in weights)}")
    for label in sorted({x.label for x in recordings}):
        rows = [x for x in recordings if x.label == label]
        medians = " ".join(f"{np.median([x.r[w] for x in rows]):6.3f}" for w in weights)
        stats = " ".join(f"{k} {np.median([x.stats[k] for x in rows]):.3f}" for k in STATISTICS)
        print(f"   {label:32s} {len(rows):4d} {medians}   medians: {stats}")
    if 0.0 not in weights or 0.25 not in weights:
        return
    r = np.array([[x.r[w] for w in weights] for x in recordings])
    base = r[:, weights.index(0.0)]
    small = r[:, weights.index(0.25)] - base
    large = r[:, weights.index(1.0)] - r[:, weights.index(0.25)] if 1.0 in weights else None
    print(f"\n   Spearman with the gain (all {len(recordings)} recordings)")
    print(f"   {'statistic':14s} {'0.25 over 0':>11s} {'1 over 0.25':>11s}")
    for k in STATISTICS:
        v = np.array([x.stats[k] for x in recordings])
        over = "n/a" if large is None else f"{spearman(v, large):.3f}"  # 1.0 not in --weights
        print(f"   {k:14s} {spearman(v, small):11.3f} {over:>11s}")
    for k in ("agreement", "smear", "envelope r"):
        v = np.array([x.stats[k] for x in recordings])
        edges, fifth = quintiles(v)
        print(
            f"   mean gain over weight 0 by quintile of {k} (from .. below, the last to its max):"
        )
        for q, (lo, hi) in enumerate(itertools.pairwise(edges)):
            m = fifth == q
            if m.any():
                gains = " ".join(f"{g:+7.4f}" for g in (r[m] - base[m, None]).mean(axis=0))
            else:
                gains = "none (tied values: all in a higher quintile)"
            print(f"     {lo:6.2f} .. {hi:6.2f} ({m.sum():3d}): {gains}")
    best = r.max(axis=1).mean()
    print(f"   mean r: best weight per recording (oracle) {best:.4f}, weight 0 {base.mean():.4f}, "
          f"0.25 {r[:, weights.index(0.25)].mean():.4f}")  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_data_argument(parser)
    parser.add_argument("--tts", type=Path, nargs="+", default=[], help="held-out corpus folders")
    parser.add_argument("--clips", type=Path, default=None,
                        help="more recordings: NAME.wav beside NAME.openroboexp.txt")  # fmt: skip
    parser.add_argument("--weights", default="0,0.25,0.5,1,2")
    args = parser.parse_args()
    if not (args.data / "flame-arkit").is_dir():
        print(f"skipped: no FLAME rig at {args.data / 'flame-arkit'} to measure mouth opening")
        return 0
    weights = sorted({float(w) for w in args.weights.split(",")})
    rig = load_rig(args.data / "flame-arkit")
    models = {w: DefaultArticulator(cues=OpeningCueParams(loudness_weight=w)) for w in weights}
    for folder in [args.data / "speech", *([args.clips] if args.clips else [])]:
        if not folder.is_dir():
            continue
        print(f"\n1. recordings with the paper model's output ({folder}): r per loudness weight "
              f"{', '.join(f'{w:g}' for w in weights)}; statistics")  # fmt: skip
        for x in clips(folder, rig, models):
            rs = " ".join(f"{x.r[w]:6.3f}" for w in weights)
            stats = " ".join(f"{k} {v:.3f}" for k, v in x.stats.items())
            print(f"   {x.label:16s} {rs}   {stats}")
    recordings = []
    for folder in args.tts:
        recordings += held_out(folder, rig, models)
    if recordings:
        print("\n2. held-out synthetic speech (reference: the articulator on the exact phones)")
        report(recordings, weights)
    return 0


if __name__ == "__main__":
    sys.exit(main())
