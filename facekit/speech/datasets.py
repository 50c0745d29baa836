"""Training data for the articulation network: VOCASET meshes or audio + coefficient pairs.

* :func:`load_vocaset`: the released VOCASET layout
  (``unposedcleaneddata/<subject>/<sentence>/*.ply``, ``audio/<subject>/<sentence>.wav``),
  60 fps meshes resampled by time to 25 fps and made subject-agnostic as in the paper: each
  frame minus the subject's zero pose (``templates/<subject>.ply|obj`` when present, else the
  subject's first frame), i.e. vertex offsets to be matched through a human blendshape decoder.
* :func:`load_pairs`: ``<stem>.wav`` with ``<stem>.*.csv|txt`` in any format
  :func:`facekit.coefficients.read_coefficients` reads (facekit CSV, Live Link Face,
  OpenRoboExp), resampled to 25 Hz.

Both return :class:`Sequence` items: features (T, D) and targets at 25 Hz, plus the
speaker/style and a group for splitting (held-out subjects for VOCASET).
"""

from __future__ import annotations

import random
from collections.abc import Sequence as Seq
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import CoefficientFileError, SpeechError
from ..tolerances import WHOLE_NUMBER_SLACK
from .frontends.base import FEATURE_RATE_HZ, Frontend
from .frontends.cache import cached_features

AUDIO_SUFFIXES = (".wav", ".flac", ".ogg")
VOCASET_FPS = 60.0


@dataclass(frozen=True)
class Sequence:
    """One training utterance.

    Attributes:
        name: identifier (subject/sentence or stem).
        features: (T, D) float32 front-end features at 25 Hz.
        targets: (T, 51) coefficients or (T, U, 3) vertex offsets [m], at 25 Hz.
        style: the style (subject) name.
        group: the split unit (subject for VOCASET, stem for pairs).
    """

    name: str
    features: NDArray[np.float32]
    targets: NDArray[np.float32]
    style: str
    group: str

    @property
    def kind(self) -> str:
        """``"coefficients"`` or ``"vertices"``."""
        return "coefficients" if self.targets.ndim == 2 else "vertices"


def _align(
    name: str, features: NDArray[np.float32], targets: NDArray[np.float32]
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    n = min(len(features), len(targets))
    if n < 2:
        raise SpeechError(f"{name}: fewer than 2 frames of audio and motion overlap")
    if abs(len(features) - len(targets)) > max(3, 0.05 * n):
        raise SpeechError(
            f"{name}: audio gives {len(features)} frames but the motion {len(targets)} at 25 Hz; "
            "they do not cover the same time"
        )
    return features[:n], targets[:n]


def load_pairs(
    folder: str | Path, frontend: Frontend, cache_dir: str | Path | None = None
) -> list[Sequence]:
    """Audio + coefficient-file pairs of a folder (``<stem>.wav`` + ``<stem>.*.csv|txt``)."""
    from ..coefficients import read_coefficients, resample

    root = Path(folder)
    if not root.is_dir():
        raise SpeechError(f"training data folder {root} does not exist")
    out = []
    for audio in sorted(p for p in root.iterdir() if p.suffix.lower() in AUDIO_SUFFIXES):
        matches = sorted(
            p for p in root.glob(f"{audio.stem}.*")
            if p.suffix.lower() in (".csv", ".txt") and p.name != audio.name
        )  # fmt: skip
        if not matches:
            continue
        try:
            sequence = read_coefficients(matches[0])
        except CoefficientFileError as error:
            raise SpeechError(f"{matches[0]}: {error}") from error
        if abs(sequence.rate_hz - FEATURE_RATE_HZ) > 1e-6 or sequence.time[0] != 0:
            sequence = resample(sequence, FEATURE_RATE_HZ)
        targets = np.asarray(sequence.values, np.float32)
        features = cached_features(audio, frontend, cache_dir)
        features, targets = _align(audio.stem, features, targets)
        out.append(Sequence(audio.stem, features, targets, "default", audio.stem))
    if not out:
        raise SpeechError(
            f"no training pairs in {root}: need <stem>.wav with <stem>.<anything>.csv|txt "
            "coefficient files beside it"
        )
    return out


def _read_mesh_vertices(path: Path) -> NDArray[np.float64]:
    """(V, 3) vertices of a mesh file, every coordinate finite.

    Raises:
        SpeechError: the file cannot be read, or a vertex has a NaN or infinite coordinate
            (it would train as "training diverged").
    """
    import trimesh

    try:
        mesh = trimesh.load(path, process=False, force="mesh")
    except Exception as error:  # trimesh raises many types for bad files
        raise SpeechError(f"cannot read mesh {path} ({error})") from error
    vertices = np.asarray(getattr(mesh, "vertices"), np.float64)  # noqa: B009 (trimesh typing)
    bad = np.flatnonzero(~np.isfinite(vertices).all(axis=-1))
    if len(bad):
        raise SpeechError(
            f"mesh {path}: vertex {bad[0]} is {vertices[bad[0]].tolist()} ({len(bad)} vertices "
            "with a NaN or infinite coordinate); every coordinate must be a finite number"
        )
    return vertices


def resample_frames(
    frames: NDArray[np.floating], rate_in: float, rate_out: float
) -> NDArray[np.float64]:
    """(N, ...) frames at ``rate_in`` -> frames at ``rate_out`` by linear interpolation in time."""
    data = np.asarray(frames, np.float64)
    count = int(np.floor((len(data) - 1) * rate_out / rate_in + WHOLE_NUMBER_SLACK)) + 1
    t = np.arange(count) * rate_in / rate_out
    lo = np.minimum(np.floor(t).astype(int), len(data) - 1)
    hi = np.minimum(lo + 1, len(data) - 1)
    w = (t - lo).reshape(-1, *([1] * (data.ndim - 1)))
    return np.asarray((1 - w) * data[lo] + w * data[hi])


def load_vocaset(
    root: str | Path,
    frontend: Frontend,
    cache_dir: str | Path | None = None,
    max_sentences: int | None = None,
) -> list[Sequence]:
    """VOCASET in its released layout -> subject-agnostic vertex offsets at 25 fps."""
    base = Path(root)
    meshes_root, audio_root = base / "unposedcleaneddata", base / "audio"
    if not meshes_root.is_dir() or not audio_root.is_dir():
        raise SpeechError(f"{base} is not a VOCASET folder (needs unposedcleaneddata/ and audio/)")
    out = []
    for subject_dir in sorted(p for p in meshes_root.iterdir() if p.is_dir()):
        subject = subject_dir.name
        template = next(
            (
                p
                for p in (base / "templates" / f"{subject}.{e}" for e in ("ply", "obj"))
                if p.exists()
            ),
            None,
        )
        zero = None if template is None else _read_mesh_vertices(template)
        sentences = sorted(p for p in subject_dir.iterdir() if p.is_dir())[:max_sentences]
        for sentence_dir in sentences:
            audio = audio_root / subject / f"{sentence_dir.name}.wav"
            plys = sorted(sentence_dir.glob("*.ply"))
            if not audio.exists() or not plys:
                continue
            frames = np.stack([_read_mesh_vertices(p) for p in plys])
            if zero is None:
                zero = frames[0]
            if frames.shape[1:] != zero.shape:
                raise SpeechError(
                    f"{sentence_dir}: meshes of {frames.shape[1]} vertices, template {zero.shape[0]}"
                )
            offsets = resample_frames(frames - zero[None], VOCASET_FPS, FEATURE_RATE_HZ).astype(
                np.float32
            )
            features = cached_features(audio, frontend, cache_dir)
            features, offsets = _align(f"{subject}/{sentence_dir.name}", features, offsets)
            out.append(
                Sequence(f"{subject}/{sentence_dir.name}", features, offsets, subject, subject)
            )
    if not out:
        raise SpeechError(f"no VOCASET sentences with both meshes and audio under {base}")
    return out


def split_groups(
    groups: Seq[str], fractions: tuple[float, float, float] = (0.8, 0.1, 0.1), seed: int = 0
) -> tuple[set[str], set[str], set[str]]:
    """Train/validation/test sets of group names (held-out subjects or files).

    Validation and test get ``floor(fraction * n)`` groups each; training keeps the rest and at
    least one.
    """
    unique = sorted(set(groups))
    if not unique:
        raise SpeechError("no data to split")
    order = unique[:]
    random.Random(seed).shuffle(order)
    n = len(order)
    n_val = int(np.floor(fractions[1] * n + WHOLE_NUMBER_SLACK))
    n_test = int(np.floor(fractions[2] * n + WHOLE_NUMBER_SLACK))
    while n - n_val - n_test < 1:
        n_test, n_val = (
            (n_test - 1, n_val) if n_test >= n_val and n_test > 0 else (n_test, n_val - 1)
        )
    return set(order[n_val + n_test :]), set(order[:n_val]), set(order[n_val : n_val + n_test])


def is_vocaset(root: str | Path) -> bool:
    """True for a folder in VOCASET's layout."""
    base = Path(root)
    return (base / "unposedcleaneddata").is_dir() and (base / "audio").is_dir()


class SpanSplit(NamedTuple):
    """Sequences cut into a training part and a held-out validation span.

    Attributes:
        train: the sequences' training parts (and the sequences too short to cut, whole).
        validation: the held-out spans, one per cut sequence (named ``<name>[a:b]``).
        gap_frames: frames dropped between each training part and its span.
    """

    train: list[Sequence]
    validation: list[Sequence]
    gap_frames: int


def hold_out_spans(
    sequences: Seq[Sequence], fraction: float = 0.1, gap_frames: int = 8, min_frames: int = 8
) -> SpanSplit:
    """Hold out the last ``fraction`` of every sequence's frames for validation.

    For data with too few sequences (files or subjects) for a split by group: validation then
    measures frames the network has not trained on, of the same speakers. ``gap_frames``
    frames between the two parts are dropped so that no training window (K frames) overlaps
    the span and neighbouring, strongly correlated frames do not count as unseen.

    Args:
        sequences: the training sequences.
        fraction: share of each sequence's frames held out, in (0, 0.5].
        gap_frames: frames dropped between the training part and the span (the window K).
        min_frames: shortest span [frames]; sequences that cannot give one (with a training
            part at least as long) stay whole in training.

    Returns:
        The :class:`SpanSplit` (``validation`` empty when no sequence is long enough).
    """
    if not 0 < fraction <= 0.5:
        raise SpeechError(f"fraction must lie in (0, 0.5], got {fraction}")
    train: list[Sequence] = []
    validation: list[Sequence] = []
    for s in sequences:
        n = len(s.targets)
        span = max(min_frames, round(fraction * n))
        cut = n - span
        if cut - gap_frames < span:
            train.append(s)
            continue
        train.append(
            Sequence(s.name, s.features[: cut - gap_frames], s.targets[: cut - gap_frames],
                     s.style, s.group)
        )  # fmt: skip
        validation.append(
            Sequence(f"{s.name}[{cut}:{n}]", s.features[cut:], s.targets[cut:], s.style, s.group)
        )
    return SpanSplit(train, validation, gap_frames)
