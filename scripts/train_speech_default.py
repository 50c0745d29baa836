"""Train the default model's articulation network on self-synthesised speech (no reference data).

Input: corpora written by ``scripts/speech_tts_corpus.py`` (eSpeak NG and Festival voices with
exact phone timings). Each utterance is augmented (``scripts/speech_augment.py``) into several
copies; the features are :func:`facekit.speech.acoustic.articulation_features` of the mel
front-end, exactly what the default model computes at run time; the target is what the
embedded articulator (:func:`facekit.speech.coarticulation.articulate`) makes of the exact
phones, so the network learns to hear the articulation the phones would drive, in any voice.
A 52nd output, trained with cross-entropy, gives the probability that the lips are closed for a
bilabial (:func:`facekit.speech.coarticulation.closure_fraction`); at run time it closes the lips through the smoothing
(:func:`facekit.speech.default_model.close_lips`). The weights are written as the ``.npz`` of
:mod:`facekit.speech.articulation_net`.

    python scripts/speech_tts_corpus.py /tmp/tts/train --minutes 45 --seed 1 --split train
    python scripts/speech_tts_corpus.py /tmp/tts/heldout --minutes 12 --seed 2 --split heldout
    python scripts/speech_tts_corpus.py /tmp/tts/flite --minutes 20 --seed 3 --split train \\
        --english 1 --festival 0 --flite 1
    python scripts/train_speech_default.py /tmp/tts/train /tmp/tts/flite \\
        --heldout /tmp/tts/heldout -o facekit/data/speech_articulation.npz

``--layout`` sets the temporal taps, which fix what the network hears of the future: the
default ``-3,-2,-1,0,1;-6,-4,-2,0,2`` reads 3 frames ahead (120 ms; 147.5 ms of look-ahead with
the mel window), the low-latency network of ``facekit animate --latency low``
(``facekit/data/speech_articulation_low.npz``) ``--layout="-3,-2,-1,0,1;-8,-6,-4,-2,0"``, one
frame (40 ms; 67.5 ms). Write it with ``=``: the value starts with a minus sign.

Needs torch (training only; the shipped network runs in numpy).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from speech_augment import Utterance, augment, load_corpus
from speech_teacher import (
    AMPLITUDES,
    TeacherTargets,
    build_teacher_targets,
    check_mix,
    load_teacher,
)

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.atomic import check_output
from facekit.errors import FacekitError, SpeechError
from facekit.speech.acoustic import articulation_features
from facekit.speech.articulation_net import ArticulationNet, ConvLayer, save_net
from facekit.speech.audio import Audio
from facekit.speech.coarticulation import CoarticulationParams, articulate, closure_fraction
from facekit.speech.default_model import mel_frontend
from facekit.speech.frontends.base import frame_count
from facekit.speech.openroboexp import is_openroboexp_model, release_path
from facekit.speech.visemes import REST_OPENNESS

#: Channels the loss weighs more: the opening and the lip closures the eye reads first.
HEAVY = {
    "jawOpen": 4.0, "mouthLowerDownLeft": 3.0, "mouthLowerDownRight": 3.0,
    "mouthUpperUpLeft": 2.0, "mouthUpperUpRight": 2.0, "mouthPressLeft": 2.0,
    "mouthPressRight": 2.0, "mouthPucker": 2.0, "mouthFunnel": 2.0,
}  # fmt: skip


def target_params(rest_openness: float) -> CoarticulationParams:
    """The articulator's timing for the training targets: without the pre-onset opening, which
    the default model adds to the network's frames itself (:mod:`facekit.speech.onsets`)."""
    return dataclasses.replace(CoarticulationParams(), rest_openness=rest_openness, pre_onset=None)


Example = tuple[np.ndarray, np.ndarray, np.ndarray]


def make_examples(
    corpus: list[Utterance], copies: int, seed: int, params: CoarticulationParams,
    strength: float = 1.0, cache: Path | None = None, teacher: TeacherTargets | None = None,
) -> list[Example]:  # fmt: skip
    """(features (T, D), target (T, 51), closure (T,)) per augmented copy of every utterance.

    With ``cache``, the examples are kept in (and read back from) that ``.npz``. With
    ``teacher``, the targets are the teacher's on the clean utterance, moved to the copy's time
    and mixed with the exact phones (:meth:`speech_teacher.TeacherTargets.targets`); the
    closure output stays the exact phones'.
    """
    if cache is not None and cache.is_file():
        with np.load(cache) as data:
            n = len([k for k in data.files if k.startswith("f")])
            return [(data[f"f{i}"], data[f"t{i}"], data[f"c{i}"]) for i in range(n)]
    rng = np.random.default_rng(seed)
    frontend = mel_frontend()
    out = []
    for utterance in corpus:
        for copy in range(copies):
            samples, phones = augment(
                utterance, rng, babble=corpus, strength=0.0 if copy == 0 else strength
            )
            frames = frame_count(len(samples))
            feats = articulation_features(frontend.features(Audio(samples, 16000)))
            target: np.ndarray = articulate(phones, frames, params)
            closure = closure_fraction(phones, frames, params)
            if teacher is not None:
                target = teacher.targets(
                    utterance.samples, utterance.phones, phones, target, closure
                )
            out.append((feats, target.astype(np.float32), closure.astype(np.float32)))
    if cache is not None:
        arrays = {f"f{i}": f for i, (f, _, _) in enumerate(out)}
        arrays.update({f"t{i}": t for i, (_, t, _) in enumerate(out)})
        arrays.update({f"c{i}": c for i, (_, _, c) in enumerate(out)})
        np.savez(cache, **arrays)  # type: ignore[arg-type]
    return out


def build_torch(dim: int, hidden: int, layout: list[list[int]], outputs: int):
    """The torch twin of an ArticulationNet: pointwise in, temporal layers, pointwise out.

    Its forward gives the logits (the sigmoid's input)."""
    import torch

    class Net(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.offsets = [[0], *layout, [0]]
            sizes = [dim] + [hidden] * (len(layout) + 1) + [outputs]
            self.weights = torch.nn.ParameterList()
            self.biases = torch.nn.ParameterList()
            for i, offs in enumerate(self.offsets):
                w = torch.empty(len(offs), sizes[i], sizes[i + 1])
                torch.nn.init.normal_(w, 0.0, (2.0 / (len(offs) * sizes[i])) ** 0.5)
                self.weights.append(torch.nn.Parameter(w))
                self.biases.append(torch.nn.Parameter(torch.zeros(sizes[i + 1])))

        @property
        def past(self) -> int:
            return sum(max(0, -o[0]) for o in self.offsets)

        @property
        def future(self) -> int:
            return sum(max(0, o[-1]) for o in self.offsets)

        def forward(self, x: torch.Tensor) -> torch.Tensor:  # (B, T_in, D) -> (B, T, outputs)
            last = len(self.offsets) - 1
            for i, offs in enumerate(self.offsets):
                past, future = max(0, -offs[0]), max(0, offs[-1])
                n = x.shape[1] - past - future
                y = self.biases[i].expand(x.shape[0], n, -1)
                for k, o in enumerate(offs):
                    y = y + x[:, past + o : past + o + n] @ self.weights[i][k]
                if i < last:
                    y = torch.relu(y)
                    if self.weights[i].shape[1] == self.weights[i].shape[2]:
                        y = y + x[:, past : past + n]
                x = y
            return x

    return Net()


def to_numpy(net, mean: np.ndarray, std: np.ndarray, meta: dict) -> ArticulationNet:
    layers = tuple(
        ConvLayer(
            w.detach().numpy().astype(np.float32),
            b.detach().numpy().astype(np.float32),
            np.array(offs, np.int64),
        )
        for w, b, offs in zip(net.weights, net.biases, net.offsets, strict=True)
    )
    return ArticulationNet(mean.astype(np.float32), std.astype(np.float32), layers, meta)


def padded(feats: np.ndarray, past: int, future: int) -> np.ndarray:
    return np.concatenate([np.repeat(feats[:1], past, 0), feats, np.repeat(feats[-1:], future, 0)])


def main(argv: list[str] | None = None) -> int:
    try:
        return train(argv)
    except FacekitError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1


def train(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("train", type=Path, nargs="+", help="corpus folders")
    parser.add_argument("--heldout", type=Path, help="a held-out corpus folder for validation")
    parser.add_argument("-o", "--output", type=Path, required=True)
    parser.add_argument("--copies", type=int, default=3, help="augmented copies per utterance")
    parser.add_argument("--hidden", type=int, default=64)
    parser.add_argument("--layout", default="-3,-2,-1,0,1;-6,-4,-2,0,2",
                        help="temporal layers' frame offsets, ';' between layers; the largest "
                             "offsets add up to the future frames the network reads (the "
                             "default 3; --layout=-3,-2,-1,0,1;-8,-6,-4,-2,0 for --latency "
                             "low's 1)")  # fmt: skip
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--crop", type=int, default=150, help="frames per training crop")
    parser.add_argument("--lr", type=float, default=2e-3)
    parser.add_argument("--rest-openness", type=float, default=REST_OPENNESS,
                        help="openness of silence in the targets (the shipped networks: "
                             "the articulator's own, visemes.REST_OPENNESS)")  # fmt: skip
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--limit", type=int, default=None, help="utterances per corpus (tests)")
    parser.add_argument("--closure-weight", type=float, default=0.05,
                        help="weight of the lip-closure output's cross-entropy against the "
                             "coefficients' squared error; 0: no closure output")  # fmt: skip
    parser.add_argument("--cache", type=Path, default=None,
                        help="folder that keeps the augmented examples (and the teacher's "
                             "frames) between runs; with --teacher, default OUTPUT.cache")  # fmt: skip
    parser.add_argument("--teacher", default=None,
                        help="targets from this model's output on each utterance: "
                             "openroboexp:PATH/best.pth (the paper's released model) or a "
                             "checkpoint of 'facekit train' (see scripts/speech_teacher.py)")  # fmt: skip
    parser.add_argument("--wav2vec2-model", default=None,
                        help="the teacher's XLSR CTC model: local folder or cached hub id")  # fmt: skip
    parser.add_argument("--teacher-style", default=None,
                        help="the teacher's speaking style, name or index (default: its first)")  # fmt: skip
    parser.add_argument("--teacher-mix", type=float, default=1.0,
                        help="the teacher's weight against the exact-phone targets, in [0, 1]; "
                             "b/m/p closures always keep the exact phones' targets")  # fmt: skip
    parser.add_argument("--teacher-amplitude", default="exact", choices=AMPLITUDES,
                        help="'exact': each teacher channel given the exact targets' mean and "
                             "spread over the clean corpus (its timing, not its amplitude); "
                             "'teacher': its own values")  # fmt: skip
    args = parser.parse_args(argv)
    if args.teacher is None and (args.wav2vec2_model or args.teacher_style is not None):
        raise SpeechError("--wav2vec2-model and --teacher-style apply to --teacher")
    check_mix(args.teacher_mix)
    inputs = [*args.train, *([args.heldout] if args.heldout else [])]
    if args.teacher:
        # the teacher's checkpoint (a release file or a `facekit train` run) is an input too
        teacher = args.teacher
        inputs.append(str(release_path(teacher)) if is_openroboexp_model(teacher) else teacher)
        if args.cache is None:
            args.cache = args.output.with_name(args.output.name + ".cache")
    check_output(args.output, inputs, what="network weights")
    import torch

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    params = target_params(args.rest_openness)
    layout = [[int(v) for v in layer.split(",")] for layer in args.layout.split(";") if layer]
    start = time.perf_counter()
    corpus = [u for folder in args.train for u in load_corpus(folder, args.limit)]
    teacher = None
    if args.teacher:
        loaded = load_teacher(args.teacher, args.wav2vec2_model, args.teacher_style)
        frames_cache = args.cache / "teacher"
        teacher = build_teacher_targets(
            loaded, [(u.samples, u.phones) for u in corpus], params, args.teacher_mix,
            args.teacher_amplitude, frames_cache,
        )  # fmt: skip
        print(f"teacher {args.teacher} (key {loaded.key[:16]}, {loaded.smoothing} smoothing, "
              f"mix {args.teacher_mix}, amplitude {args.teacher_amplitude}): frames cached in "
              f"{frames_cache} ({time.perf_counter() - start:.0f} s)")  # fmt: skip

    def cache_file(tag: str, folders: list[Path]) -> Path | None:
        if args.cache is None:
            return None
        import zlib

        args.cache.mkdir(parents=True, exist_ok=True)
        import facekit.speech.coarticulation as coarticulation
        import facekit.speech.visemes as visemes

        # The targets depend on the articulator: its source is part of the key.
        sources = [Path(m.__file__).read_text() for m in (coarticulation, visemes)]  # type: ignore[arg-type]
        if teacher is not None:  # and on the teacher, its mix and its amplitude
            import speech_teacher

            sources += [Path(speech_teacher.__file__).read_text(), teacher.teacher.key,
                        f"{teacher.mix} {teacher.amplitude.scale} {teacher.amplitude.offset}"]  # fmt: skip
        key = zlib.crc32(" ".join([*(str(f.resolve()) for f in folders), *sources]).encode())
        return args.cache / (
            f"{tag}_{key:08x}_c{args.copies}_s{args.seed}_r{args.rest_openness}_n{args.limit}"
            "_closure.npz"
        )

    examples = make_examples(
        corpus, args.copies, args.seed, params, cache=cache_file("train", args.train),
        teacher=teacher,
    )  # fmt: skip
    frames = sum(len(f) for f, _, _ in examples)
    closure_frames = sum(float(c.sum()) for _, _, c in examples)
    print(f"{len(corpus)} utterances x {args.copies} copies: {frames} frames "
          f"({frames / 25 / 60:.1f} min, {closure_frames / frames:.1%} lip closure) in "
          f"{time.perf_counter() - start:.0f} s")  # fmt: skip
    heldout = []
    if args.heldout:
        held = load_corpus(args.heldout, args.limit)
        heldout = make_examples(
            held, 2, args.seed + 1, params, cache=cache_file("heldout", [args.heldout]),
            teacher=teacher,
        )  # fmt: skip
    stacked = np.concatenate([f for f, _, _ in examples])
    mean, std = stacked.mean(axis=0), stacked.std(axis=0) + 1e-3
    closure = args.closure_weight > 0
    net = build_torch(stacked.shape[1], args.hidden, layout, len(BLENDSHAPE_NAMES) + closure)
    past, future = net.past, net.future
    weights = np.ones(len(BLENDSHAPE_NAMES), np.float32)
    for name, w in HEAVY.items():
        weights[BLENDSHAPE_NAMES.index(name)] = w
    channel_w = torch.from_numpy(weights)
    data = [
        (padded((f - mean) / std, past, future).astype(np.float32), np.column_stack([t, c]))
        for f, t, c in examples
    ]
    lengths = np.array([len(t) for _, t in data])
    chance = lengths / lengths.sum()
    optimiser = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=1e-4)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimiser, args.lr, total_steps=args.steps)
    rng = np.random.default_rng(args.seed)

    def batch() -> tuple[torch.Tensor, torch.Tensor]:
        xs, ys = [], []
        for i in rng.choice(len(data), size=args.batch, p=chance):
            f, t = data[i]
            n = min(args.crop, len(t))
            s = int(rng.integers(0, len(t) - n + 1))
            x = f[s : s + n + past + future]
            y = t[s : s + n]
            if n < args.crop:  # short utterance: repeat its last frames (masked below)
                x = np.concatenate([x, np.repeat(x[-1:], args.crop - n, 0)])
                y = np.concatenate([y, np.full((args.crop - n, y.shape[1]), np.nan, np.float32)])
            xs.append(x)
            ys.append(y)
        return torch.from_numpy(np.stack(xs)), torch.from_numpy(np.stack(ys))

    def evaluate(sets: list[Example]) -> tuple[float, float, float]:
        """Held-out weighted squared error, median jawOpen r, closure cross-entropy."""
        net.eval()
        errors, rs, entropies = [], [], []
        jaw = BLENDSHAPE_NAMES.index("jawOpen")
        with torch.no_grad():
            for f, t, c in sets:
                x = torch.from_numpy(padded((f - mean) / std, past, future).astype(np.float32))
                logits = net(x[None])[0]
                y = torch.sigmoid(logits[:, : len(weights)]).numpy()
                errors.append(float(np.mean((y - t) ** 2 * weights)))
                if np.std(t[:, jaw]) > 0:
                    rs.append(float(np.corrcoef(y[:, jaw], t[:, jaw])[0, 1]))
                if closure:
                    entropies.append(float(torch.nn.functional.binary_cross_entropy_with_logits(
                        logits[:, -1], torch.from_numpy(c)
                    )))  # fmt: skip
        net.train()
        return float(np.mean(errors)), float(np.median(rs)), float(np.mean(entropies or [0.0]))

    coefficients = len(BLENDSHAPE_NAMES)
    for step in range(1, args.steps + 1):
        x, y = batch()
        logits = net(x)
        target = torch.nan_to_num(y)
        mask = ~torch.isnan(y[..., :coefficients])
        out = torch.sigmoid(logits[..., :coefficients])
        loss = (((out - target[..., :coefficients]) ** 2) * channel_w * mask).sum() / mask.sum()
        if closure:
            frame_mask = mask[..., 0].float()
            entropy = torch.nn.functional.binary_cross_entropy_with_logits(
                logits[..., -1], target[..., -1], reduction="none"
            )
            loss = loss + args.closure_weight * (entropy * frame_mask).sum() / frame_mask.sum()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        schedule.step()
        if step % 50 == 0 and step < 200:
            print(
                f"step {step}: train loss {loss.item():.5f} ({time.perf_counter() - start:.0f} s)",
                flush=True,
            )
        if step % 500 == 0 or step == args.steps:
            line = f"step {step}: train loss {loss.item():.5f}"
            if heldout:
                err, r, heldout_entropy = evaluate(heldout)
                line += f", held-out loss {err:.5f}, median jawOpen r {r:.3f}"
                if closure:
                    line += f", closure cross-entropy {heldout_entropy:.4f}"
            print(line, f"({time.perf_counter() - start:.0f} s)", flush=True)
    meta = {
        "trained_by": "scripts/train_speech_default.py", "corpora": [str(p) for p in args.train],
        "utterances": len(corpus), "copies": args.copies, "frames": int(frames),
        "hidden": args.hidden, "layout": layout, "steps": args.steps,
        "rest_openness": args.rest_openness, "seed": args.seed,
        "closure_weight": args.closure_weight,
    }  # fmt: skip
    if teacher is not None:
        meta.update(teacher=args.teacher, teacher_style=args.teacher_style,
                    teacher_mix=args.teacher_mix, teacher_amplitude=args.teacher_amplitude,
                    teacher_key=teacher.teacher.key)  # fmt: skip
    save_net(args.output, to_numpy(net, mean, std, meta))
    print(f"wrote {args.output} ({args.output.stat().st_size / 1024:.0f} KiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
