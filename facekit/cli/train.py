"""``facekit train``: train the paper's articulation network on VOCASET or audio+coefficient pairs."""

from __future__ import annotations

import argparse

HELP = "train a speech-to-coefficients model"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "data", help="VOCASET folder, or a folder of <stem>.wav + <stem>.*.csv|txt pairs"
    )
    parser.add_argument("-o", "--output", required=True, help="run folder (runs/NAME)")
    parser.add_argument("--frontend", default="phonemes", choices=("wav2vec2", "phonemes", "mel"))
    parser.add_argument(
        "--wav2vec2-model", default=None, help="hub id or local folder for --frontend wav2vec2"
    )
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--batch-size", type=int, default=64)
    parser.add_argument("--lr", type=float, default=1e-4)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--rig",
        default=None,
        help="ARKit face rig for the LBS decoder (required for VOCASET; optional for pairs)",
    )
    parser.add_argument("--mouth-vertices", default=None, help="JSON list of mouth vertex indices")
    parser.add_argument("--mouth-weight", type=float, default=1.0)
    parser.add_argument("--resume", action="store_true", help="continue from OUTPUT/last.pt")
    parser.add_argument("--device", default="auto")
    parser.add_argument(
        "--cache", default=None, help="feature cache folder (default OUTPUT/features)"
    )
    parser.add_argument(
        "--max-sentences", type=int, default=None, help="VOCASET: sentences per subject"
    )


def run(args: argparse.Namespace) -> int:
    import json
    from pathlib import Path

    from ..errors import SpeechError
    from ..speech.datasets import is_vocaset, load_pairs, load_vocaset
    from ..speech.frontends import build_frontend
    from ..speech.training import TrainConfig, train

    options = (
        {"model": args.wav2vec2_model}
        if args.frontend == "wav2vec2" and args.wav2vec2_model
        else {}
    )
    frontend = build_frontend(args.frontend, **options)
    cache = Path(args.cache) if args.cache else Path(args.output) / "features"
    if is_vocaset(args.data):
        sequences = load_vocaset(args.data, frontend, cache, args.max_sentences)
    else:
        sequences = load_pairs(args.data, frontend, cache)
    displacements = mouth = None
    if args.rig:
        from ..rig.loading import load_rig

        displacements = load_rig(args.rig).full_displacements()
    if args.mouth_vertices:
        try:
            mouth = [int(i) for i in json.loads(Path(args.mouth_vertices).read_text())]
        except (OSError, ValueError, TypeError) as error:
            raise SpeechError(
                f"{args.mouth_vertices} is not a JSON list of vertex indices ({error})"
            ) from error
        if displacements is not None and (min(mouth) < 0 or max(mouth) >= displacements.shape[1]):
            raise SpeechError(f"mouth vertices outside the rig's 0..{displacements.shape[1] - 1}")
    config = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr,
                         seed=args.seed, mouth_weight=args.mouth_weight)  # fmt: skip
    frames = sum(len(s.targets) for s in sequences)
    print(
        f"{len(sequences)} sequences, {frames} frames at 25 Hz, front-end {frontend.name} (D={frontend.dim})"
    )
    result = train(sequences, frontend.config(), args.output, config, displacements, mouth,
                   resume=args.resume, device=args.device)  # fmt: skip
    final = result.history[-1] if result.history else {}
    print(f"done: best {result.best}, last {result.last}; final losses {final}")
    return 0
