"""Training of the articulation network (the paper's recipe by default).

Loss through the frozen human LBS decoder: sum over vertices of squared offset errors plus
``mouth_weight`` times the same sum over the mouth vertices (VOCASET, or pairs with a rig);
pairs without a rig train in coefficient space (sum of squared coefficient errors).
Adam (0.9, 0.99), lr 1e-4, weight decay 1e-4, dropout 0.1, 200 epochs; seeds; CPU or CUDA
automatically; data parallel through ``torchrun`` (DDP, DistributedSampler) when
``WORLD_SIZE`` is set. Checkpoints (``last.pt`` every epoch, ``best.pt`` on validation)
carry weights and the full config; ``resume`` continues from ``last.pt``.
"""

from __future__ import annotations

import json
import math
import os
import random
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from ..arkit import BLENDSHAPE_NAMES
from ..errors import SpeechError
from .checkpoint import SpeechCheckpoint, load_checkpoint, save_checkpoint
from .datasets import Sequence, split_groups
from .network import ArticulationNetwork, LBSDecoder, NetworkConfig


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
        if self.epochs < 1 or self.batch_size < 1 or not self.lr > 0:
            raise SpeechError(
                f"need epochs >= 1, batch_size >= 1, lr > 0; got {self.epochs}, {self.batch_size}, {self.lr}"
            )


@dataclass
class TrainResult:
    """What a run produced.

    Attributes:
        best: path of ``best.pt``.
        last: path of ``last.pt``.
        history: per-epoch ``{"epoch", "train", "val"}`` losses.
    """

    best: Path
    last: Path
    history: list[dict[str, float]] = field(default_factory=list)


class _Frames(torch.utils.data.Dataset[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]):
    """Every frame of every sequence as (window (K, D), style one-hot (S,), target)."""

    def __init__(
        self,
        sequences: list[Sequence],
        styles: list[str],
        window: int,
        mean: NDArray[np.float32],
        std: NDArray[np.float32],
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
        self.styles = [styles.index(s.style) for s in sequences]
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


class _Loss(nn.Module):
    """Squared error summed over a frame (vertices through the decoder, or coefficients).

    For coefficient targets seen through a rig the vertex error is a quadratic form,
    ``|D (c - c*)|^2 + w_m |D_m (c - c*)|^2 = e^T G e`` with the 51 x 51 Gram matrix
    ``G = D^T D + w_m D_m^T D_m``: exactly the decoder loss at a fraction of the cost.
    """

    def __init__(
        self,
        decoder: LBSDecoder | None,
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
) -> TrainResult:
    """Train an articulation network and write checkpoints under ``output``.

    Args:
        sequences: training data (all coefficients or all vertex offsets).
        frontend_config: the front-end's ``config()``, stored in the checkpoints.
        output: run folder (``last.pt``, ``best.pt``, ``config.json``).
        config: optimiser settings; paper defaults when None.
        decoder_displacements: (51, U, 3) metres, the human LBS decoder (required for vertex
            targets; optional for coefficient targets, then the loss is taken through it).
        mouth_vertices: indices of the mouth region for the weighted term.
        resume: continue from ``output/last.pt``.
        device: ``"auto"`` (CUDA when available), ``"cpu"`` or ``"cuda[:n]"``.
        progress: show a tqdm bar.
        cpu_threads: torch intra-op threads when training on the CPU. The network is small, so
            one thread per process is fastest (several threads on a busy machine were 40x
            slower per step here); None leaves torch's setting.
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
        raise SpeechError("vertex targets (VOCASET) need a rig for the LBS decoder (--rig)")
    dims = {s.features.shape[1] for s in sequences}
    if len(dims) != 1:
        raise SpeechError(f"features of different sizes {sorted(dims)}")
    rank, world, local_rank = _distributed()
    if device == "auto":
        device = f"cuda:{local_rank}" if torch.cuda.is_available() else "cpu"
    dev = torch.device(device)
    if dev.type == "cpu" and cpu_threads is not None:
        torch.set_num_threads(cpu_threads)
    _seed(cfg.seed + rank)
    out_dir = Path(output)
    train_groups, val_groups, test_groups = split_groups(
        [s.group for s in sequences], seed=cfg.seed
    )
    train_set = [s for s in sequences if s.group in train_groups]
    val_set = [s for s in sequences if s.group in val_groups]
    styles = sorted({s.style for s in train_set})
    val_set = [s for s in val_set if s.style in styles] or []
    stacked = np.concatenate([s.features for s in train_set])
    mean = stacked.mean(axis=0).astype(np.float32)
    std = (stacked.std(axis=0) + 1e-3).astype(np.float32)
    net_config = NetworkConfig(
        feature_dim=dims.pop(), num_styles=len(styles), window=cfg.window,
        hidden=cfg.hidden, dropout=cfg.dropout,
    )  # fmt: skip
    network = ArticulationNetwork(net_config).to(dev)
    decoder = None
    if decoder_displacements is not None:
        disp = torch.as_tensor(np.asarray(decoder_displacements), dtype=torch.float32)
        if disp.shape[0] != len(BLENDSHAPE_NAMES):
            raise SpeechError(f"decoder displacements must be (51, U, 3), got {tuple(disp.shape)}")
        if vertex_targets and disp.shape[1] != sequences[0].targets.shape[1]:
            raise SpeechError(
                f"rig has {disp.shape[1]} vertices, the meshes {sequences[0].targets.shape[1]}"
            )
        decoder = LBSDecoder(disp).to(dev)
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
        start_epoch = int(previous.training["epoch"])
        best_val = float(previous.training.get("best_val", math.inf))
        history = list(previous.training.get("history", []))
    model: nn.Module = network
    if world > 1:
        model = nn.parallel.DistributedDataParallel(
            network, device_ids=[dev.index] if dev.type == "cuda" else None
        )
    frames = _Frames(train_set, styles, cfg.window, mean, std)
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
    val_frames = _Frames(val_set, styles, cfg.window, mean, std) if val_set else None
    val_loader = (
        None if val_frames is None else torch.utils.data.DataLoader(val_frames, batch_size=512)
    )
    out_dir.mkdir(parents=True, exist_ok=True)
    if rank == 0:
        (out_dir / "config.json").write_text(json.dumps({
            "train": asdict(cfg), "network": net_config.to_dict(), "frontend": frontend_config,
            "styles": styles, "train_groups": sorted(train_groups), "val_groups": sorted(val_groups),
            "test_groups": sorted(test_groups), "targets": "vertices" if vertex_targets else "coefficients",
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
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            total += float(loss.detach()) * len(target)
            count += len(target)
        train_loss = total / max(count, 1)
        val_loss = (
            _evaluate(network, loss_fn, val_loader, dev) if val_loader is not None else train_loss
        )
        history.append({"epoch": epoch + 1, "train": train_loss, "val": val_loss})
        bar.set_postfix(train=f"{train_loss:.3g}", val=f"{val_loss:.3g}")
        if rank == 0:
            checkpoint = SpeechCheckpoint(
                network, frontend_config, styles, list(BLENDSHAPE_NAMES),
                torch.from_numpy(mean), torch.from_numpy(std),
                training={"epoch": epoch + 1, "optimiser": optimiser.state_dict(), "seed": cfg.seed,
                          "best_val": min(best_val, val_loss), "history": history},
            )  # fmt: skip
            save_checkpoint(last_path, checkpoint)
            if val_loss <= best_val:
                best_val = val_loss
                save_checkpoint(best_path, checkpoint)
    if world > 1:
        import torch.distributed as dist

        dist.barrier()
        dist.destroy_process_group()
    if not best_path.exists() and rank == 0 and last_path.exists():
        best_path.write_bytes(last_path.read_bytes())
    return TrainResult(best_path, last_path, history)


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
