"""``facekit train``: train the paper's articulation network on VOCASET or audio+coefficient pairs."""

from __future__ import annotations

import argparse

HELP = "train a speech-to-coefficients model"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "data", help="VOCASET folder, or a folder of <stem>.wav + <stem>.*.csv|txt pairs"
    )
    parser.add_argument("-o", "--output", required=True, help="run folder (runs/NAME)")
    parser.add_argument(
        "--frontend",
        default=None,
        choices=("wav2vec2", "phonemes", "mel"),
        help="speech features (default phonemes; with --init, the checkpoint's own)",
    )
    parser.add_argument(
        "--init",
        default=None,
        help="fine-tune a checkpoint: a facekit checkpoint file or run folder, or "
        "openroboexp:PATH/best.pth (the paper's released model)",
    )
    parser.add_argument(
        "--style",
        default=None,
        help="--init: the checkpoint's speaking style the training data is (default: its first)",
    )
    parser.add_argument(
        "--wav2vec2-model", default=None, help="hub id or local folder for --frontend wav2vec2"
    )
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--batch-size", type=int, default=64)
    parser.add_argument("--lr", type=float, default=1e-4)
    parser.add_argument(
        "--seed", type=int, default=0, help="seed of python, numpy and torch, 0 to 2**32 - 1"
    )
    parser.add_argument(
        "--rig",
        default=None,
        help="ARKit face rig for the blendshape decoder (required for VOCASET; optional for pairs)",
    )
    parser.add_argument("--mouth-vertices", default=None, help="JSON list of mouth vertex indices")
    parser.add_argument("--mouth-weight", type=float, default=1.0)
    parser.add_argument("--resume", action="store_true", help="continue from OUTPUT/last.pt")
    parser.add_argument(
        "--device", default="auto", help="auto (CUDA when available), cpu, cuda[:N]"
    )
    parser.add_argument(
        "--cache", default=None, help="feature cache folder (default OUTPUT/features)"
    )
    parser.add_argument(
        "--max-sentences", type=int, default=None, help="VOCASET: sentences per subject"
    )


def run(args: argparse.Namespace) -> int:
    import json
    from pathlib import Path

    from ..atomic import check_output
    from ..errors import SpeechError
    from ..speech.datasets import is_vocaset, load_pairs, load_vocaset
    from ..speech.frontends import build_frontend, frontend_from_config
    from ..speech.training import TrainConfig, no_debris_on_failure, resolve_device, train

    # a bad --device or setting fails before any feature is computed
    resolve_device(args.device)
    config = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr,
                         seed=args.seed, mouth_weight=args.mouth_weight)  # fmt: skip
    check_output(Path(args.output) / "last.pt", [args.data], what="run folder")
    if args.style is not None and not args.init:
        raise SpeechError("--style chooses the style of an --init checkpoint to fine-tune")
    init = None
    if args.init:
        from ..speech.checkpoint import load_checkpoint
        from ..speech.openroboexp import is_openroboexp_model, load_openroboexp, release_path

        init = (
            load_openroboexp(release_path(args.init))
            if is_openroboexp_model(args.init)
            else load_checkpoint(args.init)
        )
        init.style_index(args.style)  # an unknown style fails now
        if args.frontend and args.frontend != init.frontend.get("name"):
            raise SpeechError(
                f"--init {args.init} was trained on the {init.frontend.get('name')} front-end; "
                f"--frontend {args.frontend} would give it other features"
            )
        overrides = {"model": args.wav2vec2_model} if args.wav2vec2_model else {}
        frontend = frontend_from_config(init.frontend, **overrides)
    else:
        name = args.frontend or "phonemes"
        options = (
            {"model": args.wav2vec2_model} if name == "wav2vec2" and args.wav2vec2_model else {}
        )
        frontend = build_frontend(name, **options)
    cache = Path(args.cache) if args.cache else Path(args.output) / "features"
    with no_debris_on_failure(args.output, None if args.cache else cache):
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
            if displacements is not None and (
                min(mouth) < 0 or max(mouth) >= displacements.shape[1]
            ):
                raise SpeechError(
                    f"mouth vertices outside the rig's 0..{displacements.shape[1] - 1}"
                )
        frames = sum(len(s.targets) for s in sequences)
        print(
            f"{len(sequences)} sequences, {frames} frames at 25 Hz, front-end {frontend.name} "
            f"(D={frontend.dim})" + (f", fine-tuning {args.init}" if init is not None else "")
        )
        result = train(sequences, frontend.config(), args.output, config, displacements, mouth,
                       resume=args.resume, device=args.device, init=init,
                       init_style=args.style)  # fmt: skip
    final = result.history[-1] if result.history else {}
    print(f"validation: {result.validation}")
    print(f"done: best {result.best}, last {result.last}; final losses {final}")
    return 0
