"""Training of the articulation network (the paper's recipe by default).

Loss through the frozen human blendshape decoder: sum over vertices of squared offset errors plus
``mouth_weight`` times the same sum over the mouth vertices (VOCASET, or pairs with a rig);
pairs without a rig train in coefficient space (sum of squared coefficient errors).
Adam (0.9, 0.99), lr 1e-4, weight decay 1e-4, dropout 0.1, 200 epochs; seeds; CPU or CUDA
automatically; data parallel through ``torchrun`` (DDP, DistributedSampler) when
``WORLD_SIZE`` is set. Checkpoints (``last.pt`` every epoch, ``best.pt`` on validation)
carry weights and the full config; ``resume`` continues from ``last.pt``.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import random
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from ..arkit import BLENDSHAPE_NAMES
from ..atomic import atomic_write
from ..errors import MAX_SEED, SpeechError, check_seed
from .checkpoint import SpeechCheckpoint, load_checkpoint, save_checkpoint
from .datasets import Sequence, hold_out_spans, split_groups
from .network import ArticulationNetwork, BlendshapeDecoder, NetworkConfig


@dataclass(frozen=True)
class TrainConfig:
    """Optimiser and schedule (paper defaults).

    Attributes:
        epochs: passes over the training frames.
        batch_size: windows per step.
        lr: Adam learning rate.
        betas: Adam betas.
        weight_decay: Adam weight decay.
        dropout: dropout rate of the network.
        mouth_weight: w_m, weight of the mouth-vertex term.
        seed: seed of python, numpy and torch.
        window: K, frames per window.
        hidden: H.
    """

    epochs: int = 200
    batch_size: int = 64
    lr: float = 1e-4
    betas: tuple[float, float] = (0.9, 0.99)
    weight_decay: float = 1e-4
    dropout: float = 0.1
    mouth_weight: float = 1.0
    seed: int = 0
    window: int = 8
    hidden: int = 64

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "window", "hidden"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise SpeechError(f"{name} must be an integer >= 1, got {value!r}")
        _check_number("lr", self.lr, "a finite number > 0", lambda x: x > 0)
        _check_number("weight_decay", self.weight_decay, "a finite number >= 0", lambda x: x >= 0)
        _check_number("mouth_weight", self.mouth_weight, "a finite number >= 0", lambda x: x >= 0)
        _check_number("dropout", self.dropout, "in [0, 1)", lambda x: 0 <= x < 1)
        if not (isinstance(self.betas, (tuple, list)) and len(self.betas) == 2):
            raise SpeechError(f"betas must be two numbers in [0, 1), got {self.betas!r}")
        for beta in self.betas:
            _check_number("betas", beta, "two numbers in [0, 1)", lambda x: 0 <= x < 1)
        check_seed(self.seed, SpeechError)


def _check_number(name: str, value: object, valid: str, rule: Callable[[float], bool]) -> None:
    """Refuse a setting that is not a finite real number obeying ``rule``."""
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or not rule(float(value))
    ):
        raise SpeechError(f"{name} must be {valid}, got {value!r}")


@dataclass
class TrainResult:
    """What a run produced.

    Attributes:
        best: path of ``best.pt``.
        last: path of ``last.pt``.
        history: per-epoch ``{"epoch", "train", "val"}`` losses (no ``"val"`` without a
            validation set).
        validation: what the validation loss was measured on, in words (or that there is
            no validation set).
    """

    best: Path
    last: Path
    history: list[dict[str, float]] = field(default_factory=list)
    validation: str = ""


#: Share of each sequence held out for validation when there are too few sequences to hold
#: out whole ones (see :func:`facekit.speech.datasets.hold_out_spans`).
VALIDATION_SPAN_FRACTION = 0.1


def resolve_device(device: str, local_rank: int = 0) -> torch.device:
    """The torch device for ``"auto"``, ``"cpu"``, ``"cuda"`` or ``"cuda:N"``.

    Raises:
        SpeechError: an unknown device string, or CUDA where this machine has none; the
            message lists the devices valid here.
    """
    count = torch.cuda.device_count() if torch.cuda.is_available() else 0
    valid = ["auto", "cpu"] + (["cuda"] + [f"cuda:{i}" for i in range(count)] if count else [])
    if device == "auto":
        return torch.device(f"cuda:{local_rank}" if count else "cpu")
    try:
        dev = torch.device(device)
    except (RuntimeError, ValueError, TypeError):
        raise SpeechError(
            f"unknown training device {device!r}; valid on this machine: {', '.join(valid)}"
        ) from None
    if dev.type == "cuda" and (not count or (dev.index is not None and dev.index >= count)):
        raise SpeechError(
            f"training device {device!r} is not on this machine ({count} CUDA devices); "
            f"valid: {', '.join(valid)}"
        )
    if dev.type not in ("cpu", "cuda"):
        raise SpeechError(
            f"training device {device!r} is not supported; valid on this machine: {', '.join(valid)}"
        )
    return dev


class _Frames(torch.utils.data.Dataset[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]):
    """Every frame of every sequence as (window (K, D), style one-hot (S,), target)."""

    def __init__(
        self,
        sequences: list[Sequence],
        styles: list[str],
        window: int,
        mean: NDArray[np.float32],
        std: NDArray[np.float32],
        unknown_style: int | None = None,
    ) -> None:
        half = window // 2
        self.window = window
        self.features = [
            torch.from_numpy(
                np.pad((s.features - mean) / std, ((half, half), (0, 0))).astype(np.float32)
            )
            for s in sequences
        ]
        self.targets = [
            torch.from_numpy(np.ascontiguousarray(s.targets, np.float32)) for s in sequences
        ]
        self.styles = [
            styles.index(s.style) if s.style in styles else _fallback(s, styles, unknown_style)
            for s in sequences
        ]
        self.index = [(i, t) for i, s in enumerate(sequences) for t in range(len(s.targets))]
        self.num_styles = len(styles)

    def __len__(self) -> int:
        return len(self.index)

    def __getitem__(self, item: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        i, t = self.index[item]
        # Padded row t + half is frame t, so its window starts at padded row t.
        window = self.features[i][t : t + self.window]
        style = torch.zeros(self.num_styles)
        style[self.styles[i]] = 1.0
        return window, style, self.targets[i][t]


def _fallback(sequence: Sequence, styles: list[str], unknown_style: int | None) -> int:
    if unknown_style is None:
        raise SpeechError(f"{sequence.name}: style {sequence.style!r} is not one of {styles}")
    return unknown_style


class _Loss(nn.Module):
    """Squared error summed over a frame (vertices through the decoder, or coefficients).

    For coefficient targets seen through a rig the vertex error is a quadratic form,
    ``|D (c - c*)|^2 + w_m |D_m (c - c*)|^2 = e^T G e`` with the 51 x 51 Gram matrix
    ``G = D^T D + w_m D_m^T D_m``: exactly the decoder loss at a fraction of the cost.
    """

    def __init__(
        self,
        decoder: BlendshapeDecoder | None,
        mouth: torch.Tensor | None,
        mouth_weight: float,
        vertex_targets: bool,
    ) -> None:
        super().__init__()
        self.decoder = decoder
        self.vertex_targets = vertex_targets
        self.mouth_weight = mouth_weight
        self.register_buffer(
            "mouth", mouth if mouth is not None else torch.zeros(0, dtype=torch.long)
        )
        gram = None
        if decoder is not None and not vertex_targets:
            weight = decoder.fc.weight.detach().reshape(decoder.num_vertices, 3, -1)  # (U, 3, 51)
            flat = weight.reshape(-1, weight.shape[2])
            gram = flat.T @ flat
            if mouth is not None and len(mouth):
                mouth_flat = weight[mouth].reshape(-1, weight.shape[2])
                gram = gram + mouth_weight * mouth_flat.T @ mouth_flat
        self.register_buffer("gram", gram if gram is not None else torch.zeros(0))

    def forward(self, coefficients: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
        gram = torch.as_tensor(self.gram)
        if gram.numel():
            error = coefficients - targets
            return ((error @ gram) * error).sum(dim=1).mean()
        if self.decoder is None:
            return ((coefficients - targets) ** 2).sum(dim=1).mean()
        error = ((self.decoder(coefficients) - targets) ** 2).sum(dim=2)  # (B, U)
        loss = error.sum(dim=1)
        mouth = torch.as_tensor(self.mouth)
        if mouth.numel():
            loss = loss + self.mouth_weight * error[:, mouth].sum(dim=1)
        return loss.mean()


def _seed(seed: int) -> None:
    """Seed python, numpy and torch (``seed`` wraps into ``[0, MAX_SEED]``: the rank's
    offset under DDP may pass it)."""
    seed %= MAX_SEED + 1
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def _distributed() -> tuple[int, int, int]:
    """(rank, world size, local rank); initialises torch.distributed under torchrun."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return 0, 1, 0
    import torch.distributed as dist

    if not dist.is_initialized():
        dist.init_process_group("nccl" if torch.cuda.is_available() else "gloo")
    return dist.get_rank(), world, int(os.environ.get("LOCAL_RANK", "0"))


def train(
    sequences: list[Sequence],
    frontend_config: dict[str, Any],
    output: str | Path,
    config: TrainConfig | None = None,
    decoder_displacements: NDArray[np.floating] | None = None,
    mouth_vertices: list[int] | None = None,
    resume: bool = False,
    device: str = "auto",
    progress: bool = True,
    cpu_threads: int | None = 1,
    init: SpeechCheckpoint | None = None,
    init_style: str | int | None = None,
) -> TrainResult:
    """Train an articulation network and write checkpoints under ``output``.

    Args:
        sequences: training data (all coefficients or all vertex offsets).
        frontend_config: the front-end's ``config()``, stored in the checkpoints.
        output: run folder (``last.pt``, ``best.pt``, ``config.json``).
        config: optimiser settings; paper defaults when None.
        decoder_displacements: (51, U, 3) metres, the human blendshape decoder (required for vertex
            targets; optional for coefficient targets, then the loss is taken through it).
        mouth_vertices: indices of the mouth region for the weighted term.
        resume: continue from ``output/last.pt``.
        device: ``"auto"`` (CUDA when available), ``"cpu"`` or ``"cuda[:n]"``.
        progress: show a tqdm bar.
        cpu_threads: torch intra-op threads when training on the CPU. The network is small, so
            one thread per process is fastest (several threads on a busy machine were 40x
            slower per step here); None leaves torch's setting.
        init: a checkpoint to fine-tune (e.g. the OpenRoboExp release, see
            :func:`facekit.speech.openroboexp.load_openroboexp`): its network shape, weights,
            styles and feature normalisation are the starting point.
        init_style: with ``init``: the style (name or index) that sequences whose style is
            not one of ``init``'s train as (default: the first).

    Validation: whole groups (files, subjects) held out 80/10/10 when there are enough; with
    too few groups for a validation group, the last 10 % of every sequence (a time span,
    8 frames apart from its training part); with sequences too short for that, none, and
    ``TrainResult.validation`` says so (``best.pt`` is then the last epoch's).
    """
    from tqdm import tqdm

    cfg = config or TrainConfig()
    if not sequences:
        raise SpeechError("no training sequences")
    kinds = {s.kind for s in sequences}
    if len(kinds) != 1:
        raise SpeechError(f"mixed target kinds {sorted(kinds)}; train on one data set at a time")
    vertex_targets = kinds == {"vertices"}
    if vertex_targets and decoder_displacements is None:
        raise SpeechError("vertex targets (VOCASET) need a rig for the blendshape decoder (--rig)")
    dims = {s.features.shape[1] for s in sequences}
    if len(dims) != 1:
        raise SpeechError(f"features of different sizes {sorted(dims)}")
    if init is not None and resume:
        raise SpeechError(
            "give --resume (continue OUTPUT/last.pt) or --init (start from a checkpoint), not both"
        )
    rank, world, local_rank = _distributed()
    dev = resolve_device(device, local_rank)
    if dev.type == "cpu" and cpu_threads is not None:
        torch.set_num_threads(cpu_threads)
    _seed(cfg.seed + rank)
    out_dir = Path(output)
    train_groups, val_groups, test_groups = split_groups(
        [s.group for s in sequences], seed=cfg.seed
    )
    train_set = [s for s in sequences if s.group in train_groups]
    val_set = [s for s in sequences if s.group in val_groups]
    window = cfg.window if init is None else init.network.config.window
    if val_set:
        validation = (
            f"held-out groups {sorted(val_groups)} ({sum(len(s.targets) for s in val_set)} frames)"
        )
    else:
        spans = hold_out_spans(train_set, VALIDATION_SPAN_FRACTION, gap_frames=window)
        train_set, val_set = spans.train, spans.validation
        validation = (
            f"held-out time spans: the last {VALIDATION_SPAN_FRACTION:.0%} of {len(val_set)} "
            f"of {len(train_set)} sequences ({sum(len(s.targets) for s in val_set)} frames, "
            f"{spans.gap_frames} frames apart from training; too few sequences, "
            f"{len(set(train_groups))}, to hold out whole ones)"
            if val_set
            else f"none: {len(set(train_groups))} sequence(s), too few and too short to hold "
            "any out; the loss reported is the training loss only"
        )
    unknown_style: int | None = None
    dim = dims.pop()
    if init is None:
        styles = sorted({s.style for s in train_set})
        stacked = np.concatenate([s.features for s in train_set])
        mean = stacked.mean(axis=0).astype(np.float32)
        std = (stacked.std(axis=0) + 1e-3).astype(np.float32)
        net_config = NetworkConfig(
            feature_dim=dim, num_styles=len(styles), window=cfg.window,
            hidden=cfg.hidden, dropout=cfg.dropout,
        )  # fmt: skip
        # held-out subjects (VOCASET) are validated in the first training subject's style
        unknown_style = 0
    else:
        net_config = init.network.config
        if net_config.feature_dim != dim:
            raise SpeechError(
                f"the checkpoint to fine-tune takes {net_config.feature_dim}-d features, the "
                f"training data's front-end gives {dim}-d: use the checkpoint's front-end "
                f"({init.frontend})"
            )
        if net_config.num_blendshapes != len(BLENDSHAPE_NAMES) or list(
            init.blendshape_names
        ) != list(BLENDSHAPE_NAMES):
            raise SpeechError("fine-tuning needs a checkpoint whose outputs are ARKit-ordered")
        styles = list(init.style_names)
        unknown_style = init.style_index(init_style)
        mean = (
            np.zeros(dim, np.float32)
            if init.feature_mean is None
            else init.feature_mean.cpu().numpy().astype(np.float32)
        )
        std = (
            np.ones(dim, np.float32)
            if init.feature_std is None
            else init.feature_std.cpu().numpy().astype(np.float32)
        )
    network = ArticulationNetwork(net_config).to(dev)
    if init is not None:
        network.load_state_dict(init.network.state_dict())
    decoder = None
    if decoder_displacements is not None:
        disp = torch.as_tensor(np.asarray(decoder_displacements), dtype=torch.float32)
        if disp.shape[0] != len(BLENDSHAPE_NAMES):
            raise SpeechError(f"decoder displacements must be (51, U, 3), got {tuple(disp.shape)}")
        if vertex_targets and disp.shape[1] != sequences[0].targets.shape[1]:
            raise SpeechError(
                f"rig has {disp.shape[1]} vertices, the meshes {sequences[0].targets.shape[1]}"
            )
        decoder = BlendshapeDecoder(disp).to(dev)
    mouth = None if mouth_vertices is None else torch.as_tensor(mouth_vertices, dtype=torch.long)
    loss_fn = _Loss(decoder, mouth, cfg.mouth_weight, vertex_targets).to(dev)
    optimiser = torch.optim.Adam(
        network.parameters(), lr=cfg.lr, betas=cfg.betas, weight_decay=cfg.weight_decay
    )
    start_epoch, best_val = 0, math.inf
    history: list[dict[str, float]] = []
    last_path, best_path = out_dir / "last.pt", out_dir / "best.pt"
    if resume:
        if not last_path.exists():
            raise SpeechError(f"nothing to resume: {last_path} does not exist")
        previous = load_checkpoint(last_path)
        if previous.network.config != net_config or previous.style_names != styles:
            raise SpeechError(
                f"{last_path} was trained with another network shape or styles; cannot resume"
            )
        network.load_state_dict(previous.network.state_dict())
        optimiser.load_state_dict(previous.training["optimiser"])
        broken = _non_finite(network, optimiser)
        if broken:
            raise SpeechError(
                f"cannot resume: in {last_path} {broken} not finite (a diverged run); train "
                "again with a lower --lr"
            )
        start_epoch = int(previous.training["epoch"])
        best_val = float(previous.training.get("best_val", math.inf))
        history = list(previous.training.get("history", []))
    model: nn.Module = network
    if world > 1:
        model = nn.parallel.DistributedDataParallel(
            network, device_ids=[dev.index] if dev.type == "cuda" else None
        )
    frames = _Frames(train_set, styles, window, mean, std, unknown_style)
    sampler: torch.utils.data.DistributedSampler[int] | None = (
        torch.utils.data.DistributedSampler(frames, world, rank, shuffle=True, seed=cfg.seed)
        if world > 1
        else None
    )
    generator = torch.Generator().manual_seed(cfg.seed)
    loader = torch.utils.data.DataLoader(
        frames, batch_size=cfg.batch_size, shuffle=sampler is None, sampler=sampler,
        generator=generator if sampler is None else None, drop_last=False,
    )  # fmt: skip
    val_frames = _Frames(val_set, styles, window, mean, std, unknown_style) if val_set else None
    val_loader = (
        None if val_frames is None else torch.utils.data.DataLoader(val_frames, batch_size=512)
    )
    # without validation the weights an epoch ends with are checked on the (few) training
    # frames, in order; its own generator, so torch's global one (dropout) is not drawn from
    check_loader = (
        torch.utils.data.DataLoader(frames, batch_size=512, generator=torch.Generator())
        if val_loader is None
        else None
    )
    saved_epoch = start_epoch if resume else None  # the epoch whose weights last.pt holds
    if rank == 0:
        with atomic_write(out_dir / "config.json") as stream:
            stream.write(json.dumps({
                "train": asdict(cfg), "network": net_config.to_dict(), "frontend": frontend_config,
                "styles": styles, "train_groups": sorted(train_groups),
                "val_groups": sorted(val_groups), "test_groups": sorted(test_groups),
                "validation": validation,
                "targets": "vertices" if vertex_targets else "coefficients",
                "init": None if init is None else init.training.get("source", "checkpoint"),
            }, indent=2))  # fmt: skip
    bar = tqdm(range(start_epoch, cfg.epochs), disable=not progress or rank != 0, desc="epochs",
               initial=start_epoch, total=cfg.epochs)  # fmt: skip
    for epoch in bar:
        if sampler is not None:
            sampler.set_epoch(epoch)
        model.train()
        total, count = 0.0, 0
        for windows, style, target in loader:
            windows, style, target = windows.to(dev), style.to(dev), target.to(dev)
            loss = loss_fn(model(windows, style), target)
            value = float(loss.detach())
            if not math.isfinite(value):  # no checkpoint of a diverged network is written
                raise SpeechError(_diverged(f"loss {value} at epoch {epoch + 1}", cfg.lr,
                                            last_path, saved_epoch))  # fmt: skip
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            total += value * len(target)
            count += len(target)
        train_loss = total / max(count, 1)
        entry = {"epoch": epoch + 1, "train": train_loss}
        # the batch losses were taken before each step: the epoch's last step is checked
        # here, on the weights the checkpoint would hold (a step can overflow them)
        broken = _non_finite(network, optimiser)
        if broken:
            raise SpeechError(_diverged(f"{broken} not finite after epoch {epoch + 1}",
                                        cfg.lr, last_path, saved_epoch))  # fmt: skip
        if val_loader is not None:
            val_loss = _evaluate(network, loss_fn, val_loader, dev)
            if not math.isfinite(val_loss):
                raise SpeechError(_diverged(f"validation loss {val_loss} at epoch {epoch + 1}",
                                            cfg.lr, last_path, saved_epoch))  # fmt: skip
            entry["val"] = val_loss
            bar.set_postfix(train=f"{train_loss:.3g}", val=f"{val_loss:.3g}")
        else:
            assert check_loader is not None
            end_loss = _evaluate(network, loss_fn, check_loader, dev)
            if not math.isfinite(end_loss):
                raise SpeechError(_diverged(
                    f"the weights after epoch {epoch + 1} give a training loss of {end_loss}",
                    cfg.lr, last_path, saved_epoch,
                ))  # fmt: skip
            val_loss = math.inf  # no validation: best.pt is the last epoch's (below)
            bar.set_postfix(train=f"{train_loss:.3g}", val="none")
        history.append(entry)
        saved_epoch = epoch + 1
        if rank == 0:
            checkpoint = SpeechCheckpoint(
                network, frontend_config, styles, list(BLENDSHAPE_NAMES),
                torch.from_numpy(mean), torch.from_numpy(std),
                training={"epoch": epoch + 1, "optimiser": optimiser.state_dict(), "seed": cfg.seed,
                          "best_val": min(best_val, val_loss), "history": history,
                          "validation": validation},
            )  # fmt: skip
            save_checkpoint(last_path, checkpoint)
            if val_loader is None or val_loss <= best_val:
                best_val = val_loss
                save_checkpoint(best_path, checkpoint)
    if world > 1:
        import torch.distributed as dist

        dist.barrier()
        dist.destroy_process_group()
    if not best_path.exists() and rank == 0 and last_path.exists():
        with atomic_write(best_path, "wb") as stream:
            stream.write(last_path.read_bytes())
    return TrainResult(best_path, last_path, history, validation)


def _non_finite(network: nn.Module, optimiser: torch.optim.Optimizer) -> str:
    """What is NaN or infinite among the weights and the optimiser's state ("" if nothing)."""
    for name, parameter in network.named_parameters():
        if not bool(torch.isfinite(parameter.detach()).all()):
            return f"the weights ({name}) are"
    for state in optimiser.state.values():
        for key, value in state.items():
            if isinstance(value, torch.Tensor) and not bool(torch.isfinite(value).all()):
                return f"the optimiser's {key} is"
    return ""


def _diverged(what: str, lr: float, last: Path, saved_epoch: int | None) -> str:
    """What to say when training diverged (and what is left on disk).

    Args:
        what: what went NaN or infinite, and when (e.g. "loss nan at epoch 2").
        lr: the learning rate.
        last: the run's ``last.pt``.
        saved_epoch: the epoch whose weights ``last.pt`` holds (this run's or the resumed
            one's), None when this run wrote none.
    """
    if saved_epoch is not None:
        kept = (
            f"{last} holds the weights after epoch {saved_epoch} (checked finite, with a "
            "finite loss)"
        )
    elif last.exists():
        kept = f"this run wrote no checkpoint ({last} is an earlier run's)"
    else:
        kept = "no checkpoint was written"
    return f"training diverged ({what}); lower --lr (the learning rate, {lr:g}); {kept}"


def _evaluate(
    network: ArticulationNetwork, loss_fn: _Loss, loader: Any, dev: torch.device
) -> float:
    network.eval()
    total, count = 0.0, 0
    with torch.no_grad():
        for windows, style, target in loader:
            windows, style, target = windows.to(dev), style.to(dev), target.to(dev)
            total += float(loss_fn(network(windows, style), target)) * len(target)
            count += len(target)
    return total / max(count, 1)


@contextlib.contextmanager
def no_debris_on_failure(output: str | Path, cache: str | Path | None = None) -> Iterator[None]:
    """Remove what a failed run created before it wrote a checkpoint.

    On an exception inside the block, if the run wrote no ``last.pt``: the files it created
    under ``output`` (``config.json``, the feature cache ``output/features``) and under
    ``cache`` (new ``*.npy`` entries and partial files), and the folders it created, are
    removed, so a ``facekit train`` that failed on its data or arguments leaves nothing
    behind. A run that got as far as a checkpoint keeps it and its cache, for ``--resume``.

    Args:
        output: the run folder.
        cache: a feature cache folder outside ``output`` that the run created entries in
            (its earlier entries are kept).
    """
    folders = [Path(output)] + ([Path(cache)] if cache is not None else [])
    existed = {folder: folder.exists() for folder in folders}
    before = {p for folder in folders if folder.is_dir() for p in folder.rglob("*")}
    last = Path(output) / "last.pt"
    last_before = last.stat().st_mtime_ns if last.exists() else None
    try:
        yield
    except BaseException:
        wrote_checkpoint = last.exists() and last.stat().st_mtime_ns != last_before
        if not wrote_checkpoint:
            for folder in folders:
                if not folder.is_dir():
                    continue
                created = sorted(
                    (p for p in folder.rglob("*") if p not in before),
                    key=lambda p: len(p.parts),
                    reverse=True,
                )
                for path in created:
                    with contextlib.suppress(OSError):
                        path.rmdir() if path.is_dir() else path.unlink()
                if not existed[folder]:
                    with contextlib.suppress(OSError):
                        folder.rmdir()
        raise
