"""Teacher targets for the default network: a speech model's own output on each corpus utterance.

The exact-phone targets of ``scripts/train_speech_default.py`` (what the embedded articulator
makes of the synthesiser's phones) move unlike a face: the paper's released model (or any
checkpoint ``facekit animate --model`` runs) is a teacher whose timing is learnt from people.
For each utterance the teacher hears the clean audio with :data:`PAD_S` of silence either side,
through exactly the pipeline of ``facekit animate --model TEACHER`` (its front-end, its
smoothing -- the release's causal 6.5 Hz filter for ``openroboexp:`` -- and the clip to [0, 1]);
its (T, 51) frames are kept per utterance in a cache folder, so a rerun does not recompute them.
Each augmented copy's targets are the clean teacher frames moved by the copy's exact time map
(speed and padding, recovered from its phones), so the network learns to hear, in noise, what
the teacher says of the clean speech.

Three corrections make the teacher a target for the default (``build_targets``):

* amplitude (``amplitude="exact"``): the paper model, trained with a squared loss, opens less
  than people do; each channel is mapped affinely so that its mean and standard deviation over
  the clean corpus are those of the exact-phone targets (timing from the teacher, amplitude from
  the articulator; a channel the articulator never moves, e.g. the eyes, becomes its constant);
* mix: ``mix`` x teacher + (1 - ``mix``) x exact phones;
* closures: the paper model rarely closes the lips, so wherever the exact phones hold a b, m or
  p closure (:func:`facekit.speech.coarticulation.closure_fraction`, c in [0, 1]) the target is
  c x exact + (1 - c) x the mix: closed frames keep the exact closure.
"""

from __future__ import annotations

import hashlib
import io
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from facekit.atomic import atomic_write
from facekit.errors import SpeechError, require_choice
from facekit.speech.coarticulation import CoarticulationParams, articulate
from facekit.speech.frontends.base import FEATURE_RATE_HZ
from facekit.speech.frontends.phonemes import PhonemeSegment
from facekit.speech.inference import NetworkAnimator, load_animator

#: Silence the teacher hears before and after each clean utterance [s]: covers the augmented
#: copies' padding (at most 1 s, ``speech_augment.augment``) at their slowest speed, and lets the
#: release's causal filter settle from its zero state before the speech starts.
PAD_S = 1.5

#: How the teacher's amplitude enters the targets.
AMPLITUDES: tuple[str, ...] = ("exact", "teacher")


def check_mix(mix: float) -> None:
    """Raise :class:`SpeechError` unless the teacher's weight ``mix`` is in [0, 1]."""
    if not 0.0 <= mix <= 1.0:
        raise SpeechError(f"the teacher mix must be in [0, 1] (its weight against the "
                          f"exact-phone targets), got {mix}")  # fmt: skip


class Teacher(NamedTuple):
    """A loaded teacher.

    Attributes:
        animator: the checkpoint with its front-end and style.
        key: hex digest naming its weights, front-end, style and smoothing (the cache key).
    """

    animator: NetworkAnimator
    key: str

    @property
    def smoothing(self) -> str:
        """The smoothing ``facekit animate`` applies to it by default (its animator's)."""
        return self.animator.smoothing


def _folder_digest(path: Path) -> str:
    """Names, sizes and modification times of a local model folder's files (not their bytes)."""
    entries = sorted(
        f"{p.relative_to(path)}:{p.stat().st_size}:{p.stat().st_mtime_ns}"
        for p in path.rglob("*")
        if p.is_file()
    )
    return hashlib.sha256("\n".join(entries).encode()).hexdigest()


def load_teacher(
    model: str,
    wav2vec2_model: str | None = None,
    style: str | int | None = None,
    device: str = "auto",
) -> Teacher:
    """The teacher ``model`` as ``facekit animate --model MODEL`` would run it.

    Args:
        model: ``openroboexp:PATH/best.pth`` (the paper's released model) or a checkpoint / run
            folder of ``facekit train``; not ``default`` (the network being trained).
        wav2vec2_model: local folder or hub id of the XLSR CTC model (``--wav2vec2-model``).
        style: speaking style by name or index (the release's 12).
        device: torch device of the front-end.

    Raises:
        SpeechError: ``default``, a missing or invalid checkpoint, a wav2vec2 model that is not
            a CTC model or has another vocabulary size, an unknown style (the messages of
            :func:`facekit.speech.inference.load_animator`).
    """
    from facekit.speech.openroboexp import is_openroboexp_model, release_path

    animator = load_animator(model, style, device=device, wav2vec2_model=wav2vec2_model)
    if not isinstance(animator, NetworkAnimator):
        raise SpeechError(
            "the teacher must be a trained model (openroboexp:PATH/best.pth or a checkpoint of "
            "'facekit train'), not the default network it teaches"
        )
    weights = release_path(model) if is_openroboexp_model(model) else Path(model)
    files = sorted(weights.rglob("*")) if weights.is_dir() else [weights]
    digest = hashlib.sha256()
    for file in (f for f in files if f.is_file()):
        digest.update(file.read_bytes())
    frontend = dict(animator.checkpoint.frontend)
    if wav2vec2_model:
        local = Path(wav2vec2_model)
        frontend["model"] = _folder_digest(local) if local.is_dir() else wav2vec2_model
    digest.update(repr(sorted(frontend.items())).encode())
    digest.update(f"style={animator.style} smoothing={animator.smoothing} pad={PAD_S}".encode())
    return Teacher(animator, digest.hexdigest())


def teacher_frames(
    teacher: Teacher,
    samples: NDArray[np.float32],
    cache: Path | None = None,
    memo: dict[str, NDArray[np.float32]] | None = None,
) -> NDArray[np.float32]:
    """The teacher's coefficients of one clean utterance, :data:`PAD_S` of silence either side.

    Computed once per utterance where ``memo`` or ``cache`` is given: the one place the
    teacher runs (the amplitude fit and every augmented copy read the same frames).

    Args:
        teacher: see :func:`load_teacher`.
        samples: (N,) the utterance at 16 kHz.
        cache: folder keeping each utterance's frames (keyed by the teacher and the samples).
        memo: frames already computed in this process, by the same key; filled here.

    Returns:
        (T, 51) in [0, 1]; frame k is at ``k / 25 - PAD_S`` s of the utterance's own time.
    """
    audio = np.asarray(samples, np.float32)
    name = f"{teacher.key[:16]}/{hashlib.sha256(audio.tobytes()).hexdigest()[:20]}"
    if memo is not None and name in memo:
        return memo[name]
    file = None if cache is None else cache / f"{name}.npy"
    if file is not None and file.is_file():
        frames = np.load(file)
    else:
        pad = np.zeros(round(PAD_S * 16000), np.float32)
        values = teacher.animator.animate([np.concatenate([pad, audio, pad])], teacher.smoothing)
        frames = values.astype(np.float32)
        if file is not None:
            buffer = io.BytesIO()
            np.save(buffer, frames)
            with atomic_write(file, "wb") as handle:
                handle.write(buffer.getvalue())
    if memo is not None:
        memo[name] = frames
    return frames


def time_map(original: list[PhonemeSegment], moved: list[PhonemeSegment]) -> tuple[float, float]:
    """(speed, shift [s]) of an augmented copy: its time t is the clean ``(t - shift) * speed``.

    Augmentation only scales time (speed) and shifts it (padding), so the first and last phone
    give the map exactly.

    Raises:
        SpeechError: different phones, or no duration to measure the speed on.
    """
    if len(original) != len(moved) or not original:
        raise SpeechError(f"{len(moved)} moved phones for {len(original)} original ones")
    span, moved_span = original[-1].end - original[0].start, moved[-1].end - moved[0].start
    if not span > 0 or not moved_span > 0:
        raise SpeechError("the phones span no time: cannot recover the copy's speed")
    speed = span / moved_span
    return speed, moved[0].start - original[0].start / speed


def warp(
    frames: NDArray[np.floating], num_frames: int, speed: float, shift: float
) -> NDArray[np.float32]:
    """Teacher frames of the clean utterance (see :func:`teacher_frames`) at a copy's frames.

    Args:
        frames: (T, C) frames; frame k at ``k / 25 - PAD_S`` s of clean time.
        num_frames: frames of the copy (frame j at ``j / 25`` s).
        speed, shift: the copy's :func:`time_map`.

    Returns:
        (num_frames, C) linearly interpolated; beyond the teacher's frames, its first or last.
    """
    clean = (np.arange(num_frames) / FEATURE_RATE_HZ - shift) * speed
    position = (clean + PAD_S) * FEATURE_RATE_HZ
    grid = np.arange(len(frames))
    data = np.asarray(frames, np.float64)
    out = np.column_stack([np.interp(position, grid, data[:, c]) for c in range(data.shape[1])])
    return out.astype(np.float32)


class AmplitudeMap(NamedTuple):
    """Per channel ``offset + scale * teacher``, clipped to [0, 1]."""

    scale: NDArray[np.float64]
    offset: NDArray[np.float64]

    def apply(self, values: NDArray[np.floating]) -> NDArray[np.float32]:
        return np.clip(self.offset + self.scale * values, 0.0, 1.0).astype(np.float32)


def fit_amplitude(
    teacher: Sequence[NDArray[np.floating]], exact: Sequence[NDArray[np.floating]], amplitude: str
) -> AmplitudeMap:
    """The map giving the teacher's channels the exact targets' mean and spread.

    Args:
        teacher: (T_i, C) teacher frames of each clean copy.
        exact: (T_i, C) exact-phone targets of the same frames.
        amplitude: ``"exact"`` (match mean and standard deviation over all frames; a channel the
            teacher never moves becomes the exact targets' mean) or ``"teacher"`` (identity).
    """
    require_choice("teacher amplitude", amplitude, AMPLITUDES)
    channels = teacher[0].shape[1]
    if amplitude == "teacher":
        return AmplitudeMap(np.ones(channels), np.zeros(channels))
    t, e = np.concatenate(teacher).astype(np.float64), np.concatenate(exact).astype(np.float64)
    spread = t.std(axis=0)
    scale = np.where(spread > 1e-6, e.std(axis=0) / np.maximum(spread, 1e-6), 0.0)
    return AmplitudeMap(scale, e.mean(axis=0) - scale * t.mean(axis=0))


def mix_targets(
    exact: NDArray[np.floating],
    teacher: NDArray[np.floating],
    closure: NDArray[np.floating],
    mix: float,
) -> NDArray[np.float32]:
    """(T, C) ``mix`` x teacher + (1 - mix) x exact, and the exact targets where the lips close.

    Args:
        exact: (T, C) exact-phone targets.
        teacher: (T, C) teacher targets (amplitude already mapped).
        closure: (T,) fraction of each frame the exact phones hold the lips closed, in [0, 1].
        mix: the teacher's weight in [0, 1] (checked once where it is given:
            :class:`TeacherTargets`).
    """
    mixed = mix * np.asarray(teacher, np.float64) + (1.0 - mix) * np.asarray(exact, np.float64)
    c = np.clip(np.asarray(closure, np.float64), 0.0, 1.0)[:, None]
    return (c * exact + (1.0 - c) * mixed).astype(np.float32)


@dataclass(frozen=True)
class TeacherTargets:
    """Everything that turns a teacher's frames into training targets.

    Attributes:
        teacher: see :func:`load_teacher`.
        cache: folder of the per-utterance teacher frames (None: kept in memory only).
        mix: the teacher's weight against the exact-phone targets, in [0, 1] (checked here).
        amplitude: the teacher's amplitude map (:func:`fit_amplitude`).
        memo: the teacher's frames computed so far, by utterance (:func:`teacher_frames`), so
            that each utterance is heard once however many copies it has; used only without
            a ``cache`` (a new one by default), where the frames are kept in memory for the
            whole run. With a cache the frames are read back from disk and nothing is kept in
            memory (a memo given then is dropped).

    Raises:
        SpeechError: ``mix`` outside [0, 1].
    """

    teacher: Teacher
    cache: Path | None
    mix: float
    amplitude: AmplitudeMap
    memo: dict[str, NDArray[np.float32]] | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_mix(self.mix)
        # The in-memory store only for a cacheless run (with a cache the frames live on disk).
        if self.cache is not None:
            object.__setattr__(self, "memo", None)
        elif self.memo is None:
            object.__setattr__(self, "memo", {})

    def targets(
        self,
        samples: NDArray[np.float32],
        original: list[PhonemeSegment],
        moved: list[PhonemeSegment],
        exact: NDArray[np.floating],
        closure: NDArray[np.floating],
    ) -> NDArray[np.float32]:
        """(T, 51) targets of one copy of an utterance.

        Args:
            samples: (N,) the clean utterance at 16 kHz (what the teacher hears).
            original: its phones; ``moved``: the copy's phones (give the time map).
            exact: (T, 51) the copy's exact-phone targets; closure: (T,) its closure fraction.
        """
        frames = teacher_frames(self.teacher, samples, self.cache, self.memo)
        speed, shift = time_map(original, moved)
        warped = self.amplitude.apply(warp(frames, len(exact), speed, shift))
        return mix_targets(exact, warped, closure, self.mix)


def shifted(phones: list[PhonemeSegment], seconds: float) -> list[PhonemeSegment]:
    """The phones ``seconds`` later."""
    return [PhonemeSegment(p.phoneme, p.start + seconds, p.end + seconds) for p in phones]


def build_teacher_targets(
    teacher: Teacher,
    corpus: Sequence[tuple[NDArray[np.float32], list[PhonemeSegment]]],
    params: CoarticulationParams,
    mix: float,
    amplitude: str,
    cache: Path | None,
) -> TeacherTargets:
    """Teacher targets with the amplitude map fitted on a corpus's clean utterances.

    Args:
        teacher: see :func:`load_teacher`.
        corpus: (samples (N,) 16 kHz, phones) of each clean utterance.
        params: the articulator's timing (the exact-phone targets).
        mix: the teacher's weight in [0, 1].
        amplitude: one of :data:`AMPLITUDES`.
        cache: folder of the per-utterance teacher frames.

    Raises:
        SpeechError: ``mix`` outside [0, 1], an empty corpus.
        InvalidChoiceError: an unknown ``amplitude``.
    """
    check_mix(mix)  # before the teacher runs
    require_choice("teacher amplitude", amplitude, AMPLITUDES)
    if not corpus:
        raise SpeechError("no utterances to fit the teacher's amplitude on")
    memo: dict[str, NDArray[np.float32]] | None = {} if cache is None else None  # disk, not RAM
    frames = [teacher_frames(teacher, samples, cache, memo) for samples, _ in corpus]
    exact = [
        articulate(shifted(phones, PAD_S), len(f), params)
        for (_, phones), f in zip(corpus, frames, strict=True)
    ]
    amplitude_map = fit_amplitude(frames, exact, amplitude)
    return TeacherTargets(teacher, cache, mix, amplitude_map, memo)
