"""scripts/speech_teacher.py: the paper model's output as the default network's training targets."""

from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import soundfile
from speech_release import release_network, release_state, save_release, tiny_wav2vec2

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import train_speech_default
from speech_augment import load_corpus
from speech_teacher import (
    PAD_S,
    TeacherTargets,
    build_teacher_targets,
    fit_amplitude,
    load_teacher,
    mix_targets,
    shifted,
    teacher_frames,
    time_map,
    warp,
)

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.cli import main as facekit_main
from facekit.coefficients import read_coefficients
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.articulation_net import load_net
from facekit.speech.coarticulation import articulate, closure_fraction
from facekit.speech.frontends.phonemes import PhonemeSegment
from facekit.speech.inference import NetworkAnimator

STYLE = "FaceTalk_170809_00138_TA"
JAW = BLENDSHAPE_NAMES.index("jawOpen")

#: Three short utterances (ARPAbet phones, seconds), each with a bilabial closure.
UTTERANCES = (
    [("M", 0.0, 0.12), ("AA", 0.12, 0.4), ("P", 0.4, 0.5), ("IY", 0.5, 0.8)],
    [("B", 0.0, 0.1), ("OW", 0.1, 0.45), ("T", 0.45, 0.55), ("AE", 0.55, 0.9), ("M", 0.9, 1.0)],
    [("S", 0.0, 0.15), ("AH", 0.15, 0.4), ("B", 0.4, 0.5), ("ER", 0.5, 0.75)],
)


@pytest.fixture(scope="module")
def models(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(release-shaped checkpoint, tiny local wav2vec2 CTC model with the release's 392 logits)."""
    folder = tmp_path_factory.mktemp("teacher")
    release = save_release(folder / "best.pth", release_state(release_network()))
    return release, tiny_wav2vec2(folder / "xlsr")


def _corpus(folder: Path) -> Path:
    """A corpus folder as ``speech_tts_corpus.py`` writes it: voiced bursts per vowel."""
    folder.mkdir()
    manifest = []
    rng = np.random.default_rng(0)
    for i, phones in enumerate(UTTERANCES):
        name = f"u{i}"
        t = np.arange(int(phones[-1][2] * 16000)) / 16000
        voiced = np.zeros_like(t)
        for label, start, end in phones:
            if label in ("AA", "IY", "OW", "AE", "AH", "ER"):
                voiced[(t >= start) & (t < end)] = 1.0
        x = 0.3 * voiced * np.sin(2 * np.pi * (140 + 20 * i) * t) + 0.01 * rng.normal(size=len(t))
        soundfile.write(folder / f"{name}.wav", x.astype(np.float32), 16000, subtype="FLOAT")
        items = [{"phoneme": p, "start": s, "end": e} for p, s, e in phones]
        (folder / f"{name}.phones.json").write_text(json.dumps(items))
        manifest.append({"id": name, "language": "en", "voice": "test"})
    (folder / "manifest.json").write_text(json.dumps(manifest))
    return folder


def test_teacher_frames_are_facekit_animate_of_the_padded_utterance(
    tmp_path: Path, models: tuple[Path, Path]
) -> None:
    release, w2v = models
    teacher = load_teacher(f"openroboexp:{release}", str(w2v), STYLE)
    assert isinstance(teacher.animator, NetworkAnimator) and teacher.animator.style == 3
    assert teacher.smoothing == "release"
    utterance = load_corpus(_corpus(tmp_path / "corpus"))[0]
    frames = teacher_frames(teacher, utterance.samples)
    # The same audio through the command a user runs.
    pad = np.zeros(round(PAD_S * 16000), np.float32)
    wav = tmp_path / "padded.wav"
    soundfile.write(wav, np.concatenate([pad, utterance.samples, pad]), 16000, subtype="FLOAT")
    out = tmp_path / "teacher.csv"
    argv = ["animate", str(wav), "--model", f"openroboexp:{release}", "--wav2vec2-model",
            str(w2v), "--style", STYLE, "--behaviour", "none", "-o", str(out)]  # fmt: skip
    assert facekit_main(argv) == 0
    np.testing.assert_allclose(frames, read_coefficients(out).values, atol=2e-6)
    assert frames.shape == (round(2 * PAD_S * 25 + 0.8 * 25), 51)
    # Another style is another teacher (another cache key).
    other = load_teacher(f"openroboexp:{release}", str(w2v), 0)
    assert other.key != teacher.key


def test_copy_targets_are_the_teacher_moved_and_closures_stay_exact(
    tmp_path: Path, models: tuple[Path, Path]
) -> None:
    release, w2v = models
    teacher = load_teacher(f"openroboexp:{release}", str(w2v), STYLE)
    corpus = load_corpus(_corpus(tmp_path / "corpus"))
    params = train_speech_default.target_params(0.35)
    clean = [(u.samples, u.phones) for u in corpus]
    own = build_teacher_targets(teacher, clean, params, 1.0, "teacher", tmp_path / "cache")
    utterance = corpus[1]
    frames = teacher_frames(teacher, utterance.samples, tmp_path / "cache")
    # A copy 0.4 s later (padding only).
    moved = shifted(utterance.phones, 0.4)
    n = 50
    exact = articulate(moved, n, params)
    closure = closure_fraction(moved, n, params)
    assert (closure == 1).any() and (closure == 0).any()
    targets = own.targets(utterance.samples, utterance.phones, moved, exact, closure)
    # Copy frame j is clean time j / 25 - 0.4 s, teacher frame j + (PAD_S - 0.4) x 25 = j + 27.5:
    # halfway between two teacher frames.
    expected = 0.5 * (frames[27:77] + frames[28:78])
    open_frames = closure == 0
    np.testing.assert_allclose(targets[open_frames], expected[open_frames], atol=1e-6)
    closed = closure == 1
    np.testing.assert_allclose(targets[closed], exact[closed], atol=1e-6)
    # Half the teacher: the open frames are the mean, the closed ones still the exact phones.
    half = dataclasses.replace(own, mix=0.5).targets(
        utterance.samples, utterance.phones, moved, exact, closure
    )
    np.testing.assert_allclose(half[open_frames], 0.5 * (expected + exact)[open_frames], atol=1e-6)
    np.testing.assert_allclose(half[closed], exact[closed], atol=1e-6)
    # A copy at speed 0.8 (slower: times x 1.25) 0.2 s later: frame j at clean (j/25 - 0.2) x 0.8.
    slow = [
        PhonemeSegment(p.phoneme, p.start / 0.8 + 0.2, p.end / 0.8 + 0.2) for p in utterance.phones
    ]
    speed, shift = time_map(utterance.phones, slow)
    assert speed == pytest.approx(0.8) and shift == pytest.approx(0.2)
    warped = warp(frames, 60, speed, shift)
    j = 30  # clean time 0.8 s: teacher frame (0.8 + PAD_S) x 25 = 57.5
    np.testing.assert_allclose(warped[j], 0.5 * (frames[57] + frames[58]), atol=1e-6)


@pytest.fixture
def heard(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """The frame counts of every time the teacher's network hears something, in order."""
    counts: list[int] = []
    animate = NetworkAnimator.animate

    def counted(self: NetworkAnimator, blocks: list[np.ndarray], smoothing: str) -> np.ndarray:
        counts.append(sum(len(b) for b in blocks))
        return animate(self, blocks, smoothing)

    monkeypatch.setattr(NetworkAnimator, "animate", counted)
    return counts


@pytest.fixture
def hearing(tmp_path: Path, models: tuple[Path, Path]) -> tuple[Any, list[Any], Any]:
    """A teacher on the tiny release, a small corpus and the articulator's target parameters."""
    release, w2v = models
    teacher = load_teacher(f"openroboexp:{release}", str(w2v), STYLE)
    corpus = load_corpus(_corpus(tmp_path / "corpus"))
    return teacher, corpus, train_speech_default.target_params(0.35)


def test_the_teacher_hears_each_utterance_once(
    hearing: tuple[Any, list[Any], Any], heard: list[int]
) -> None:
    teacher, corpus, params = hearing
    # No disk cache: the amplitude fit and every copy still share one hearing per utterance.
    own = build_teacher_targets(teacher, [(u.samples, u.phones) for u in corpus], params, 1.0,
                                "exact", None)  # fmt: skip
    assert len(heard) == len(corpus)
    for utterance in corpus:
        for delay in (0.1, 0.3):
            moved = shifted(utterance.phones, delay)
            exact = articulate(moved, 40, params)
            own.targets(utterance.samples, utterance.phones, moved, exact, np.zeros(40))
    assert len(heard) == len(corpus)
    assert teacher.smoothing == teacher.animator.smoothing == "release"  # derived, not stored


def test_with_a_cache_the_teachers_frames_are_not_kept_in_memory(
    tmp_path: Path, hearing: tuple[Any, list[Any], Any], heard: list[int]
) -> None:
    teacher, corpus, params = hearing
    clean = [(u.samples, u.phones) for u in corpus]
    own = build_teacher_targets(teacher, clean, params, 1.0, "exact", tmp_path / "cache")
    for utterance in corpus:
        moved = shifted(utterance.phones, 0.2)
        own.targets(utterance.samples, utterance.phones, moved, articulate(moved, 40, params),
                    np.zeros(40))  # fmt: skip
    assert own.memo is None  # the frames live on disk only
    assert len(heard) == len(corpus)  # ... and are still heard once each
    assert len(list((tmp_path / "cache").rglob("*.npy"))) == len(corpus)
    # Without a cache they are kept in memory (the one store), one entry per utterance.
    assert TeacherTargets(teacher, None, 1.0, own.amplitude).memo == {}


def test_amplitude_takes_the_exact_targets_spread() -> None:
    rng = np.random.default_rng(1)
    exact = [rng.uniform(0, 0.8, (40, 51)) for _ in range(3)]
    for e in exact:
        e[:, 0] = 0.0  # a channel the articulator never moves (an eye)
    teacher = [0.1 + 0.2 * e + rng.normal(0, 0.01, e.shape) for e in exact]
    for t in teacher:
        t[:, 0] = rng.uniform(0, 0.3, len(t))
        t[:, 1] = 0.25  # a channel the teacher never moves
    mapped = fit_amplitude(teacher, exact, "exact").apply(np.concatenate(teacher))
    stacked = np.concatenate(exact)
    moving = slice(2, 51)
    np.testing.assert_allclose(mapped[:, moving].mean(0), stacked[:, moving].mean(0), atol=0.02)
    np.testing.assert_allclose(mapped[:, moving].std(0), stacked[:, moving].std(0), rtol=0.1)
    assert np.all(mapped[:, 0] == 0.0)
    np.testing.assert_allclose(mapped[:, 1], stacked[:, 1].mean(), atol=1e-6)
    identity = fit_amplitude(teacher, exact, "teacher").apply(teacher[0])
    np.testing.assert_allclose(identity, np.clip(teacher[0], 0, 1), atol=1e-6)
    with pytest.raises(InvalidChoiceError, match="teacher amplitude"):
        fit_amplitude(teacher, exact, "loud")
    identity_map = fit_amplitude(teacher, exact, "teacher")
    mixed = mix_targets(exact[0], teacher[0], np.zeros(40), 0.25)
    np.testing.assert_allclose(mixed, 0.25 * teacher[0] + 0.75 * exact[0], atol=1e-6)
    with pytest.raises(SpeechError, match=r"teacher mix must be in \[0, 1\].*got 1.5"):
        TeacherTargets(None, None, 1.5, identity_map)  # type: ignore[arg-type]


def test_training_with_the_teacher_end_to_end_and_its_cache(
    tmp_path: Path,
    models: tuple[Path, Path],
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    release, w2v = models
    corpus = _corpus(tmp_path / "corpus")
    out = tmp_path / "net.npz"
    argv = [str(corpus), "-o", str(out), "--teacher", f"openroboexp:{release}",
            "--wav2vec2-model", str(w2v), "--teacher-style", STYLE, "--teacher-mix", "0.8",
            "--copies", "2", "--steps", "3", "--batch", "2", "--crop", "20", "--hidden", "8",
            "--layout=-1,0,1", "--threads", "1"]  # fmt: skip
    assert train_speech_default.main(argv) == 0
    printed = capsys.readouterr().out
    assert "mix 0.8, amplitude exact" in printed
    cache = out.with_name("net.npz.cache")
    frames = sorted((cache / "teacher").rglob("*.npy"))
    assert len(frames) == 3
    meta = load_net(out).meta
    assert meta["teacher_mix"] == 0.8 and meta["teacher_style"] == STYLE
    # The examples differ from the exact-phone ones where the lips are open, not where closed.
    (examples,) = cache.glob("train_*.npz")
    plain = tmp_path / "plain.npz"
    assert train_speech_default.main(
        [str(corpus), "-o", str(plain), "--copies", "2", "--steps", "1", "--batch", "2",
         "--crop", "20", "--hidden", "8", "--layout=-1,0,1", "--threads", "1",
         "--cache", str(tmp_path / "plain_cache")]
    ) == 0  # fmt: skip
    (plain_examples,) = (tmp_path / "plain_cache").glob("train_*.npz")
    with np.load(examples) as taught, np.load(plain_examples) as exact:
        for i in range(6):
            closure = exact[f"c{i}"]
            np.testing.assert_array_equal(taught[f"f{i}"], exact[f"f{i}"])
            np.testing.assert_array_equal(taught[f"c{i}"], closure)
            closed = closure == 1
            assert closed.any()
            np.testing.assert_allclose(taught[f"t{i}"][closed], exact[f"t{i}"][closed], atol=1e-6)
            assert not np.allclose(taught[f"t{i}"][~closed], exact[f"t{i}"][~closed], atol=1e-3)
    # A rerun reads the teacher's frames from the cache: the teacher is never run again.
    examples.unlink()

    def refuse(*_: object, **__: object) -> None:
        raise AssertionError("the teacher ran although its frames are cached")

    monkeypatch.setattr(NetworkAnimator, "animate", refuse)
    assert train_speech_default.main(argv) == 0
    assert sorted((cache / "teacher").rglob("*.npy")) == frames
    # Another mix is other examples, from the same cached frames.
    assert train_speech_default.main([*argv, "--teacher-mix", "0.3"]) == 0
    assert len(list(cache.glob("train_*.npz"))) == 2


def test_bad_teachers_are_refused(
    tmp_path: Path, models: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    release, w2v = models
    model = f"openroboexp:{release}"
    with pytest.raises(SpeechError, match="does not exist"):
        load_teacher(f"openroboexp:{tmp_path / 'missing.pth'}", str(w2v))
    state = release_state(release_network())
    del state["window_speech_encoder.fc1.0.weight"]
    broken = save_release(tmp_path / "broken.pth", state)
    with pytest.raises(SpeechError, match=r"missing key window_speech_encoder\.fc1\.0\.weight"):
        load_teacher(f"openroboexp:{broken}", str(w2v))
    small = tiny_wav2vec2(tmp_path / "vocab12", vocab=12)
    with pytest.raises(SpeechError, match="CTC vocabulary of 12 symbols; 392 are needed"):
        load_teacher(model, str(small))
    headless = tiny_wav2vec2(tmp_path / "headless", ctc=False)
    with pytest.raises(SpeechError, match=r"has no CTC head .*Wav2Vec2Model"):
        load_teacher(model, str(headless))
    with pytest.raises(SpeechError, match=r"unknown OpenRoboExp speaking style 'alice'.*11=Face"):
        load_teacher(model, str(w2v), "alice")
    with pytest.raises(SpeechError, match="the teacher must be a trained model"):
        load_teacher("default")
    with pytest.raises(SpeechError, match="cannot recover the copy's speed"):
        time_map([PhonemeSegment("AA", 0.1, 0.1)], [PhonemeSegment("AA", 0.2, 0.2)])
    with pytest.raises(SpeechError, match="2 moved phones for 1 original"):
        time_map([PhonemeSegment("AA", 0, 1)], [PhonemeSegment("AA", 0, 1)] * 2)
    corpus = _corpus(tmp_path / "corpus")
    out = str(tmp_path / "net.npz")
    run = train_speech_default.main
    assert run([str(corpus), "-o", out, "--teacher", model, "--wav2vec2-model", str(w2v),
                "--teacher-style", "bob"]) == 1  # fmt: skip
    assert "error: unknown OpenRoboExp speaking style 'bob'" in capsys.readouterr().err
    assert run([str(corpus), "-o", out, "--teacher", model, "--teacher-mix", "-0.1"]) == 1
    assert "teacher mix must be in [0, 1]" in capsys.readouterr().err
    assert run([str(corpus), "-o", out, "--wav2vec2-model", str(w2v)]) == 1
    assert "--wav2vec2-model and --teacher-style apply to --teacher" in capsys.readouterr().err
    assert run([str(corpus), "-o", str(corpus / "net.npz"), "--teacher", model]) == 1
    assert "error:" in capsys.readouterr().err
    assert not (tmp_path / "net.npz").exists() and not (corpus / "net.npz").exists()


@pytest.mark.parametrize(
    ("teacher", "output", "message"),
    [("run", "run/net.npz", "inside the input folder"),  # a `facekit train` run folder
     ("openroboexp:run/best.pth", "run/best.pth", "also an input")],  # a release checkpoint
)  # fmt: skip
def test_the_teachers_checkpoint_is_never_the_output(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], teacher: str, output: str, message: str
) -> None:
    # The teacher named by --teacher is an input: weights that would overwrite it are
    # refused before anything is trained.
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "best.pth").write_bytes(b"")
    (tmp_path / "corpus").mkdir()
    teacher = teacher.replace("run", str(tmp_path / "run"))
    argv = [str(tmp_path / "corpus"), "--teacher", teacher, "-o", str(tmp_path / output)]
    assert train_speech_default.main(argv) != 0
    assert message in capsys.readouterr().err
    assert (tmp_path / "run" / "best.pth").read_bytes() == b""
