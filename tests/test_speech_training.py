"""Training on tiny synthetic data: pairs and VOCASET layouts, checkpoints, resume, errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile
import torch

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.errors import SpeechError
from facekit.speech.checkpoint import load_checkpoint
from facekit.speech.datasets import (
    Sequence,
    hold_out_spans,
    load_pairs,
    load_vocaset,
    resample_frames,
    split_groups,
)
from facekit.speech.frontends import build_frontend
from facekit.speech.inference import animate_file, load_animator
from facekit.speech.training import TrainConfig, no_debris_on_failure, resolve_device, train

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def _speechlike(seconds: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Buzz whose loudness follows a random envelope, and a jaw track equal to it (25 Hz)."""
    rng = np.random.default_rng(seed)
    frames = int(seconds * 25)
    envelope = np.clip(np.convolve(rng.random(frames), np.ones(4) / 4, "same"), 0, 1)
    t = np.arange(int(seconds * 16000)) / 16000
    buzz = sum(np.sin(2 * np.pi * 140 * k * t) / k for k in range(1, 12))
    gain = np.interp(t, np.arange(frames) / 25, envelope)
    return (0.3 * gain * buzz).astype(np.float32), envelope


def _pairs(folder: Path, count: int = 3) -> Path:
    folder.mkdir()
    for i in range(count):
        audio, envelope = _speechlike(3.0, i)
        soundfile.write(folder / f"clip{i}.wav", audio, 16000)
        values = np.zeros((len(envelope), 51))
        values[:, JAW] = envelope
        write_coefficients(
            folder / f"clip{i}.face.csv", CoefficientSequence.from_rate(values, 25.0)
        )
    return folder


def test_pairs_train_checkpoint_and_animate(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=16)
    sequences = load_pairs(_pairs(tmp_path / "data"), frontend, tmp_path / "cache")
    assert len(sequences) == 3 and sequences[0].features.shape == (75, 64)
    result = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=2, lr=1e-3),
                   progress=False)  # fmt: skip
    assert result.best.exists() and result.last.exists() and len(result.history) == 2
    raw = torch.load(result.last, weights_only=True)  # plain data only
    assert raw["frontend"] == {"name": "mel", "n_mels": 16}
    assert raw["blendshape_names"] == list(BLENDSHAPE_NAMES) and raw["window"] == 8
    checkpoint = load_checkpoint(result.best)
    assert checkpoint.style_names == ["default"]
    sequence = animate_file(
        tmp_path / "data" / "clip0.wav", animator=load_animator(str(result.best))
    )
    assert sequence.values.shape == (75, 51) and np.all(
        (sequence.values >= 0) & (sequence.values <= 1)
    )
    # Resume continues the epoch count from last.pt.
    resumed = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=3, lr=1e-3),
                    resume=True, progress=False)  # fmt: skip
    assert [h["epoch"] for h in resumed.history] == [1, 2, 3]


def test_seeded_training_is_reproducible(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=8)
    sequences = load_pairs(_pairs(tmp_path / "data", 2), frontend)
    a = train(sequences, frontend.config(), tmp_path / "a", TrainConfig(epochs=1), progress=False)
    b = train(sequences, frontend.config(), tmp_path / "b", TrainConfig(epochs=1), progress=False)
    assert a.history[0]["train"] == pytest.approx(b.history[0]["train"], rel=1e-6)


def test_vocaset_layout_through_blendshape_decoder(tmp_path: Path) -> None:
    import trimesh

    root = tmp_path / "voca"
    neutral = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]) * 0.05
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    disp = np.zeros((51, 4, 3))
    disp[JAW, 1, 1] = -0.02
    for subject in ("S1", "S2"):
        audio, envelope = _speechlike(2.0, hash(subject) % 100)
        (root / "audio" / subject).mkdir(parents=True)
        soundfile.write(root / "audio" / subject / "sentence01.wav", audio, 16000)
        frames = root / "unposedcleaneddata" / subject / "sentence01"
        frames.mkdir(parents=True)
        curve = np.interp(np.arange(120) / 60, np.arange(len(envelope)) / 25, envelope)
        for k, value in enumerate(curve):
            mesh = trimesh.Trimesh(neutral + value * disp[JAW], faces, process=False)
            mesh.export(frames / f"sentence01.{k:06d}.ply")
    frontend = build_frontend("mel", n_mels=8)
    sequences = load_vocaset(root, frontend)
    assert len(sequences) == 2 and sequences[0].targets.shape == (50, 4, 3)
    assert {s.style for s in sequences} == {"S1", "S2"}
    result = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=1),
                   decoder_displacements=disp, mouth_vertices=[1], progress=False)  # fmt: skip
    assert np.isfinite(result.history[-1]["train"])
    with pytest.raises(SpeechError, match="rig"):
        train(
            sequences, frontend.config(), tmp_path / "run2", TrainConfig(epochs=1), progress=False
        )


def test_a_vocaset_mesh_with_a_nan_vertex_is_named(tmp_path: Path) -> None:
    """One NaN vertex in one frame's mesh trained as 'training diverged; lower --lr'; the
    meshes (and the template) are checked when read, naming the file and the vertex."""
    import trimesh

    root = tmp_path / "voca"
    neutral = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]) * 0.05
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    audio, _ = _speechlike(1.0, 0)
    (root / "audio" / "S1").mkdir(parents=True)
    soundfile.write(root / "audio" / "S1" / "sentence01.wav", audio, 16000)
    frames = root / "unposedcleaneddata" / "S1" / "sentence01"
    frames.mkdir(parents=True)
    for k in range(60):
        vertices = neutral.copy()
        if k == 7:
            vertices[2, 1] = np.nan
        trimesh.Trimesh(vertices, faces, process=False).export(frames / f"s.{k:06d}.ply")
    frontend = build_frontend("mel", n_mels=8)
    bad = r"mesh .*s\.000007\.ply: vertex 2 is \[0\.0, nan, 0\.0\] \(1 vertices with a NaN or "
    with pytest.raises(SpeechError, match=bad + r"infinite coordinate\); every coordinate must"):
        load_vocaset(root, frontend)
    (root / "templates").mkdir()
    template = neutral.copy()
    template[0, 0] = np.inf
    trimesh.Trimesh(template, faces, process=False).export(root / "templates" / "S1.ply")
    with pytest.raises(SpeechError, match=r"mesh .*templates/S1\.ply: vertex 0 is \[inf, "):
        load_vocaset(root, frontend)


def test_resample_frames_and_split() -> None:
    frames = np.arange(7.0)[:, None]  # 60 fps, 0.1 s
    out = resample_frames(frames, 60, 25)
    assert np.allclose(out[:, 0], [0, 2.4, 4.8])
    train_g, val_g, test_g = split_groups([f"s{i}" for i in range(12)])
    assert (len(train_g), len(val_g), len(test_g)) == (10, 1, 1)
    assert not (train_g & val_g) and not (train_g & test_g)
    assert split_groups(["a", "b"])[0] == {"a", "b"}


def test_bad_data_folders(tmp_path: Path) -> None:
    frontend = build_frontend("mel")
    with pytest.raises(SpeechError, match="does not exist"):
        load_pairs(tmp_path / "missing", frontend)
    (tmp_path / "empty").mkdir()
    with pytest.raises(SpeechError, match="no training pairs"):
        load_pairs(tmp_path / "empty", frontend)
    with pytest.raises(SpeechError, match="VOCASET"):
        load_vocaset(tmp_path / "empty", frontend)


def test_too_few_sequences_validate_on_held_out_time_spans(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=8)
    sequences = load_pairs(_pairs(tmp_path / "data"), frontend)  # 3 files of 75 frames
    result = train(sequences, frontend.config(), tmp_path / "run", TrainConfig(epochs=2, lr=1e-3),
                   progress=False)  # fmt: skip
    assert result.validation.startswith("held-out time spans: the last 10% of 3 of 3 sequences")
    assert "(24 frames, 8 frames apart from training" in result.validation
    assert all(h["val"] != h["train"] for h in result.history)
    assert load_checkpoint(result.last).training["validation"] == result.validation


def test_sequences_too_short_to_validate_say_so(tmp_path: Path) -> None:
    frontend = build_frontend("mel", n_mels=8)
    short = [
        Sequence(f"s{i}", np.random.default_rng(i).random((20, 8), np.float32),
                 np.zeros((20, 51), np.float32), "default", f"s{i}")
        for i in range(2)
    ]  # fmt: skip
    result = train(short, frontend.config(), tmp_path / "run", TrainConfig(epochs=2),
                   progress=False)  # fmt: skip
    assert result.validation.startswith("none: 2 sequence(s), too few and too short")
    assert all("val" not in h for h in result.history)
    assert result.best.exists()


def test_hold_out_spans_keeps_training_and_validation_apart() -> None:
    rng = np.random.default_rng(0)
    seqs = [
        Sequence("long", rng.random((200, 3), np.float32), rng.random((200, 51), np.float32),
                 "a", "long"),
        Sequence("short", rng.random((20, 3), np.float32), rng.random((20, 51), np.float32),
                 "a", "short"),
    ]  # fmt: skip
    split = hold_out_spans(seqs, 0.1, gap_frames=8)
    assert [s.name for s in split.validation] == ["long[180:200]"]
    assert len(split.train[0].targets) == 172 and len(split.train[1].targets) == 20
    assert np.array_equal(split.validation[0].features, seqs[0].features[180:])
    with pytest.raises(SpeechError, match=r"fraction must lie in \(0, 0.5\]"):
        hold_out_spans(seqs, 0.7)


def test_devices_are_checked_with_the_valid_ones_listed() -> None:
    assert resolve_device("cpu") == torch.device("cpu")
    assert resolve_device("auto").type in ("cpu", "cuda")
    with pytest.raises(
        SpeechError, match="unknown training device 'bogus'; valid on this machine: auto, cpu"
    ):
        resolve_device("bogus")
    with pytest.raises(SpeechError, match="'cuda:99' is not on this machine"):
        resolve_device("cuda:99")
    with pytest.raises(
        SpeechError, match="'meta' is not supported; valid on this machine: auto, cpu"
    ):
        resolve_device("meta")


def test_a_failed_run_leaves_no_debris(tmp_path: Path) -> None:
    run, cache = tmp_path / "run", tmp_path / "cache"
    with pytest.raises(SpeechError, match="boom"), no_debris_on_failure(run, cache):
        (run / "features").mkdir(parents=True)
        (run / "features" / "mel-x.npy").write_bytes(b"1")
        cache.mkdir()
        (cache / "mel-y.npy").write_bytes(b"2")
        raise SpeechError("boom")
    assert not run.exists() and not cache.exists()
    # Earlier entries and a checkpoint this run wrote are kept.
    cache.mkdir()
    (cache / "old.npy").write_bytes(b"0")
    with pytest.raises(KeyboardInterrupt), no_debris_on_failure(run, cache):
        (cache / "new.npy").write_bytes(b"1")
        raise KeyboardInterrupt
    assert sorted(p.name for p in cache.iterdir()) == ["old.npy"]
    with pytest.raises(SpeechError), no_debris_on_failure(run):
        run.mkdir()
        (run / "last.pt").write_bytes(b"checkpoint")
        raise SpeechError("interrupted after an epoch")
    assert (run / "last.pt").exists()


def test_a_seed_outside_what_the_generators_take_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--seed -1`` was numpy's ValueError traceback from ``np.random.seed``; the one seed
    rule (errors.check_seed, the behaviour layer's) refuses it before any feature is made."""
    from facekit.cli import main
    from facekit.errors import MAX_SEED

    for seed in (-1, MAX_SEED + 1, 1.5, True):
        with pytest.raises(SpeechError, match=r"seed must be an integer >= 0 and <= 2\*\*32 - 1"):
            TrainConfig(seed=seed)  # type: ignore[arg-type]
    assert TrainConfig(seed=MAX_SEED).seed == MAX_SEED
    data = _pairs(tmp_path / "data", count=1)
    run = tmp_path / "run"
    assert main(["train", str(data), "-o", str(run), "--epochs", "1", "--seed", "-1"]) == 1
    assert "seed must be an integer >= 0 and <= 2**32 - 1 (4294967295), got -1" in (
        capsys.readouterr().err
    )
    assert not run.exists() and sorted(p.name for p in data.iterdir()) == [
        "clip0.face.csv", "clip0.wav"
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"lr": float("inf")}, r"lr must be a finite number > 0, got inf"),
        ({"lr": float("nan")}, r"lr must be a finite number > 0, got nan"),
        ({"lr": 0.0}, r"lr must be a finite number > 0, got 0.0"),
        ({"mouth_weight": float("nan")}, r"mouth_weight must be a finite number >= 0, got nan"),
        ({"mouth_weight": -1.0}, r"mouth_weight must be a finite number >= 0, got -1.0"),
        ({"weight_decay": float("inf")}, r"weight_decay must be a finite number >= 0, got inf"),
        ({"dropout": 1.0}, r"dropout must be in \[0, 1\), got 1.0"),
        ({"betas": (0.9, 1.0)}, r"betas must be two numbers in \[0, 1\), got 1.0"),
        ({"betas": (0.9,)}, r"betas must be two numbers in \[0, 1\), got \(0.9,\)"),
        ({"epochs": 0}, r"epochs must be an integer >= 1, got 0"),
        ({"batch_size": 2.5}, r"batch_size must be an integer >= 1, got 2.5"),
        ({"window": 0}, r"window must be an integer >= 1, got 0"),
    ],
)
def test_training_settings_are_checked(settings: dict[str, object], message: str) -> None:
    with pytest.raises(SpeechError, match=message):
        TrainConfig(**settings)  # type: ignore[arg-type]


def test_a_diverged_run_writes_no_checkpoint(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A NaN loss (here: a learning rate that overflows the weights) stops the run with a
    SpeechError; no best.pt/last.pt of the NaN network is written (was: exit 0, NaN weights)."""
    frontend = build_frontend("mel", n_mels=16)
    sequences = load_pairs(_pairs(tmp_path / "data", count=1), frontend, tmp_path / "cache")
    run = tmp_path / "run"
    diverged = (
        r"training diverged \((validation loss (nan|inf) at epoch 1|the weights \(.*\) are not "
        r"finite after epoch 1)\); lower --lr"
    )
    with pytest.raises(SpeechError, match=diverged + r" \(the learning rate, 1e\+30\); no chec"):
        train(sequences, frontend.config(), run, TrainConfig(epochs=2, lr=1e30), progress=False)
    assert not (run / "last.pt").exists() and not (run / "best.pt").exists()
    # the command refuses --lr inf / --mouth-weight nan before any work and leaves nothing
    data = tmp_path / "data"
    for option in (["--lr", "inf"], ["--mouth-weight", "nan"], ["--mouth-weight", "-1"]):
        from facekit.cli import main

        command = ["train", str(data), "-o", str(tmp_path / "cli"), "--epochs", "1", *option]
        assert main(command) == 1
        assert "must be a finite number" in capsys.readouterr().err
        assert not (tmp_path / "cli").exists()


def _short(count: int = 1) -> list[Sequence]:
    """Sequences too short to hold any validation out (20 frames each)."""
    return [
        Sequence(f"s{i}", np.random.default_rng(i).random((20, 8), np.float32),
                 np.random.default_rng(9).random((20, 51)).astype(np.float32), "default", f"s{i}")
        for i in range(count)
    ]  # fmt: skip


def test_without_validation_the_step_that_overflows_is_not_saved(tmp_path: Path) -> None:
    """The loss is taken before each step, so with no validation the epoch's last step (lr
    1e10: weights ~1e10, a NaN loss) was saved as last.pt/best.pt with exit 0."""
    run = tmp_path / "run"
    overflow = (
        r"training diverged \(the weights after epoch 1 give a training loss of nan\); lower "
        r"--lr \(the learning rate, 1e\+10\); no checkpoint was written"
    )
    with pytest.raises(SpeechError, match=overflow):
        train(_short(), {"name": "mel"}, run, TrainConfig(epochs=1, lr=1e10), progress=False)
    assert not (run / "last.pt").exists() and not (run / "best.pt").exists()


def test_last_pt_holds_what_the_message_says(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A step of epoch 2 overflows the weights (finite, 1e30: the network's output is not):
    last.pt keeps epoch 1's weights, and the message says which epoch and that they were
    checked (it said 'the last good epoch's weights' of the overflowed ones it had saved)."""
    step, calls = torch.optim.Adam.step, []

    def overflowing_step(self: torch.optim.Adam, *args: object, **kwargs: object) -> object:
        result = step(self, *args, **kwargs)
        calls.append(1)
        if len(calls) == 2:  # the one batch of epoch 2
            with torch.no_grad():
                for group in self.param_groups:
                    for parameter in group["params"]:
                        parameter.fill_(1e30)
        return result

    monkeypatch.setattr(torch.optim.Adam, "step", overflowing_step)
    run = tmp_path / "run"
    kept = (
        r"training diverged \(the weights after epoch 2 give a training loss of (nan|inf)\); "
        r"lower --lr \(the learning rate, 0\.001\); .*last\.pt holds the weights after epoch 1 "
        r"\(checked finite, with a finite loss\)"
    )
    with pytest.raises(SpeechError, match=kept):
        train(_short(), {"name": "mel"}, run, TrainConfig(epochs=3, lr=1e-3), progress=False)
    for name in ("last.pt", "best.pt"):
        saved = load_checkpoint(run / name)
        assert saved.training["epoch"] == 1
        assert all(bool(torch.isfinite(p).all()) for p in saved.network.parameters())
    # a NaN weight itself is named, with the epoch it appeared in
    calls.clear()
    nan_run = tmp_path / "nan"

    def nan_step(self: torch.optim.Adam, *args: object, **kwargs: object) -> object:
        result = step(self, *args, **kwargs)
        with torch.no_grad():
            self.param_groups[0]["params"][0].view(-1)[0] = float("nan")
        return result

    monkeypatch.setattr(torch.optim.Adam, "step", nan_step)
    with pytest.raises(SpeechError, match=r"\(the weights \(.+\) are not finite after epoch 1\)"):
        train(_short(), {"name": "mel"}, nan_run, TrainConfig(epochs=1), progress=False)


def test_a_diverged_last_pt_is_not_resumed(tmp_path: Path) -> None:
    from facekit.speech.checkpoint import save_checkpoint

    run = tmp_path / "run"
    train(_short(), {"name": "mel"}, run, TrainConfig(epochs=1), progress=False)
    saved = load_checkpoint(run / "last.pt")
    with torch.no_grad():
        next(saved.network.parameters()).view(-1)[0] = float("inf")
    save_checkpoint(run / "last.pt", saved)
    with pytest.raises(
        SpeechError, match=r"cannot resume: in .*last\.pt the weights \(.+\) are not"
    ):
        train(_short(), {"name": "mel"}, run, TrainConfig(epochs=2), resume=True, progress=False)
