"""Causal streaming of the default model: frames, timing, agreement with offline."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.audio import Audio, load_audio
from facekit.speech.default_model import PhoneArticulator
from facekit.speech.evaluation import best_lag_correlation
from facekit.speech.inference import NetworkAnimator
from facekit.speech.stream import StreamingDefault, paced_blocks, run_stream

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def test_stream_emits_every_frame_once_in_order(speech_dir: Path) -> None:
    audio = load_audio(speech_dir / "song_1.wav")
    seen: list[float] = []
    frames, timings = run_stream(
        StreamingDefault(lookahead_s=0.12), paced_blocks(audio.samples, realtime=False),
        lambda t, c: seen.append(t),
    )  # fmt: skip
    times = [t for t, _ in frames]
    assert np.allclose(times, np.arange(158) / 25)
    assert seen == times
    assert all(c.shape == (51,) and np.all((c >= 0) & (c <= 1)) for _, c in frames)
    assert len(timings) >= 150


def test_stream_follows_offline(speech_dir: Path) -> None:
    samples = load_audio(speech_dir / "jobs_speech_1.wav").samples[: 16000 * 8]
    frames, _ = run_stream(StreamingDefault(), paced_blocks(samples, realtime=False))
    streamed = np.stack([c for _, c in frames])[:, JAW]
    offline = PhoneArticulator().coefficients([samples])[:, JAW]
    # Partial phone hypotheses are revised later offline and the causal filter delays, so
    # the agreement is loose, but the stream must track the same syllables, a little late.
    r = best_lag_correlation(streamed, offline, max_lag=4)
    assert r.correlation > 0.2 and 0 <= r.lag_frames <= 3


def test_lookahead_is_validated() -> None:
    with pytest.raises(SpeechError, match=r"look-ahead must lie in \[0, 1\] s, got 2.0"):
        StreamingDefault(lookahead_s=2.0)
    with pytest.raises(SpeechError, match=r"must be \(n,\) mono at 16 kHz, got \(10, 2\)"):
        StreamingDefault().feed(np.zeros((10, 2), np.float32))


# --- trained checkpoints -------------------------------------------------------------------


def _checkpoint(tmp_path: Path, frontend: str = "mel", **options: object) -> Path:
    """A network with random weights and a feature normalisation, saved as a checkpoint."""
    import torch

    from facekit.speech.checkpoint import SpeechCheckpoint, save_checkpoint
    from facekit.speech.frontends import build_frontend
    from facekit.speech.network import ArticulationNetwork, NetworkConfig

    torch.manual_seed(0)
    fe = build_frontend(frontend, **options)
    network = ArticulationNetwork(NetworkConfig(feature_dim=fe.dim, num_styles=2)).eval()
    # Shuffled output order: the stream must map outputs by name as offline does.
    names = list(BLENDSHAPE_NAMES)[::-1]
    mean, std = torch.randn(fe.dim), torch.rand(fe.dim) + 0.5
    ckpt = SpeechCheckpoint(network, fe.config(), ["calm", "lively"], names, mean, std)
    return save_checkpoint(tmp_path / f"{frontend}.pt", ckpt)


def _animator(tmp_path: Path, frontend: str = "mel", **options: object) -> NetworkAnimator:
    from facekit.speech.inference import load_animator

    animator = load_animator(str(_checkpoint(tmp_path, frontend, **options)), style="lively")
    assert isinstance(animator, NetworkAnimator)
    return animator


def _speechlike(seconds: float = 3.3) -> np.ndarray:
    t = np.arange(int(seconds * 16000)) / 16000
    buzz = sum(np.sin(2 * np.pi * 140 * k * t) / k for k in range(1, 15))
    noise = 0.01 * np.random.default_rng(0).standard_normal(len(t))
    return (0.3 * buzz * (np.mod(t, 0.37) < 0.2) + noise).astype(np.float32)


def _stream(animator: object, samples: np.ndarray, chunk_s: float = 0.04) -> np.ndarray:
    frames, _ = run_stream(animator, paced_blocks(samples, chunk_s, realtime=False))  # type: ignore[arg-type]
    assert np.allclose([t for t, _ in frames], np.arange(len(frames)) / 25)
    return np.stack([c for _, c in frames])


def test_mel_checkpoint_streams_exactly_the_offline_network(tmp_path: Path) -> None:
    from facekit.coefficients.smoothing import CausalSmoother
    from facekit.speech.stream import StreamingNetwork

    animator = _animator(tmp_path, n_mels=8)
    samples = _speechlike()
    offline = animator.coefficients([samples])  # raw network output, zero-padded at the ends
    assert offline.shape == (82, 51)
    for chunk_s in (0.04, 0.1, 0.013):
        raw = _stream(StreamingNetwork(animator, smooth=False), samples, chunk_s)
        assert np.allclose(raw, offline, atol=1e-5)
    # With the filter: the offline sequence through the same causal filter, not the
    # zero-phase one the offline path uses.
    streamed = _stream(StreamingNetwork(animator), samples)
    causal = np.clip(CausalSmoother(51, 25.0).process(offline), 0, 1)
    assert np.allclose(streamed, causal, atol=1e-5)
    stream = StreamingNetwork(animator)
    assert stream.exact and abs(stream.lookahead_s - (0.0275 + 3 * 0.04)) < 1e-9


def test_shorter_lookahead_drops_future_frames_independent_of_chunking(tmp_path: Path) -> None:
    from facekit.speech.stream import StreamingNetwork

    animator = _animator(tmp_path, n_mels=8)
    stream = StreamingNetwork(animator, max_lookahead_s=0.09, smooth=False)
    assert stream.future_frames == 1 and not stream.exact
    assert abs(stream.lookahead_s - 0.0675) < 1e-9
    samples = _speechlike()
    a = _stream(stream, samples, 0.04)
    b = _stream(StreamingNetwork(animator, max_lookahead_s=0.09, smooth=False), samples, 0.15)
    assert np.allclose(a, b, atol=1e-5)
    offline = animator.coefficients([samples])
    assert a.shape == offline.shape and not np.allclose(a, offline, atol=1e-4)
    with pytest.raises(SpeechError, match=r"27\.5 ms"):
        StreamingNetwork(animator, max_lookahead_s=0.02)


def test_phonemes_checkpoint_streams_every_frame(tmp_path: Path) -> None:
    from facekit.speech.stream import StreamingNetwork

    animator = _animator(tmp_path, "phonemes")
    stream = StreamingNetwork(animator)
    assert abs(stream.lookahead_s - 0.16) < 1e-9
    values = _stream(stream, _speechlike(2.0))
    assert values.shape == (50, 51) and np.all((values >= 0) & (values <= 1))


def test_phonemes_checkpoint_stream_tracks_offline(tmp_path: Path, speech_dir: Path) -> None:
    from facekit.speech.stream import StreamingNetwork

    animator = _animator(tmp_path, "phonemes")
    samples = load_audio(speech_dir / "jobs_speech_1.wav").samples[: 16000 * 8]
    offline = animator.coefficients([samples])
    streamed = _stream(StreamingNetwork(animator, smooth=False), samples)
    # Live cepstral normalisation and partial phone paths make the stream's phones differ
    # from the whole-utterance decoding offline (docs/speech.md), so only tracking is asked.
    r = [np.corrcoef(streamed[:, c], offline[:, c])[0, 1] for c in range(51)]
    assert streamed.shape == offline.shape and np.median(r) > 0.25


def test_wav2vec2_checkpoint_streams(tmp_path: Path) -> None:
    import torch
    from transformers import Wav2Vec2Config, Wav2Vec2ForCTC

    from facekit.speech.stream import StreamingNetwork

    torch.manual_seed(0)
    config = Wav2Vec2Config(
        vocab_size=12, hidden_size=16, num_hidden_layers=1, num_attention_heads=2,
        intermediate_size=32, conv_dim=(8,) * 7, num_conv_pos_embeddings=16,
        num_conv_pos_embedding_groups=2, do_stable_layer_norm=True, feat_extract_norm="layer",
    )  # fmt: skip
    Wav2Vec2ForCTC(config).save_pretrained(tmp_path / "w2v")
    animator = _animator(tmp_path, "wav2vec2", model=str(tmp_path / "w2v"))
    samples = _speechlike(3.0)
    stream = StreamingNetwork(animator, smooth=False)
    assert abs(stream.lookahead_s - 0.16) < 1e-9
    streamed = _stream(stream, samples)
    offline = animator.coefficients([samples])
    # Each chunk re-analyses the last second: features differ near the analysis edge only.
    r = [np.corrcoef(streamed[:, c], offline[:, c])[0, 1] for c in range(51)]
    assert streamed.shape == offline.shape and np.median(r) > 0.8


def test_streaming_errors(tmp_path: Path) -> None:
    from facekit.speech.stream import StreamingNetwork, feature_stream, load_streaming_animator

    path = str(_checkpoint(tmp_path, n_mels=8))
    with pytest.raises(SpeechError, match="style"):
        load_streaming_animator("default", style=1)
    with pytest.raises(InvalidChoiceError, match="calm, lively"):
        load_streaming_animator(path, style="shouty")
    with pytest.raises(SpeechError, match="neither"):
        load_streaming_animator(str(tmp_path / "missing.pt"))
    animator = _animator(tmp_path, n_mels=8)
    stream = StreamingNetwork(animator)
    with pytest.raises(SpeechError, match="mono"):
        stream.feed(np.zeros((10, 2), np.float32))
    with pytest.raises(SpeechError, match="NaN"):
        stream.feed(np.full(640, np.nan, np.float32))
    with pytest.raises(SpeechError, match="no audio"):
        StreamingNetwork(animator).finish()
    with pytest.raises(SpeechError, match="torch_threads must be >= 1 or None, got 0"):
        StreamingNetwork(animator, torch_threads=0)

    from facekit.speech.frontends.base import Frontend

    class Energy(Frontend):
        name = "energy"

        @property
        def dim(self) -> int:
            return 1

        def config(self) -> dict[str, object]:
            return {"name": self.name}

        def features(self, audio: Audio) -> np.ndarray:
            return np.zeros((1, 1), np.float32)

    with pytest.raises(SpeechError, match="mel, phonemes, wav2vec2"):
        feature_stream(Energy())


def test_one_look_ahead_budget_rule_for_every_model(tmp_path: Path) -> None:
    from facekit.speech.stream import StreamingNetwork, load_streaming_animator

    path = str(_checkpoint(tmp_path, n_mels=8))
    animator = _animator(tmp_path, n_mels=8)
    makers = (
        lambda budget: load_streaming_animator("default", lookahead_s=budget),
        lambda budget: load_streaming_animator(path, lookahead_s=budget),
        lambda budget: StreamingNetwork(animator, max_lookahead_s=budget),
    )
    for budget, shown in ((0.0, "0"), (-0.005, "-5"), (float("nan"), "nan"), (np.inf, "inf")):
        for make in makers:
            with pytest.raises(
                SpeechError,
                match=rf"^the look-ahead budget must be a finite number of ms > 0, got {shown}$",
            ):
                make(budget)
    for bad in ("soon", [0.1]):
        for make in makers:
            with pytest.raises(
                SpeechError, match=rf"finite number of ms > 0, got {re.escape(repr(bad))}$"
            ):
                make(bad)  # type: ignore[arg-type]
    # A budget below the front-end's delay is said in the unit given, not rounded to 0 ms.
    with pytest.raises(SpeechError, match=r"^a look-ahead of 0.4 ms is below the"):
        makers[2](0.0004)
    # A budget is a ceiling: more than a model needs gives it what it needs, whatever the model.
    whole = StreamingNetwork(animator)
    for budget in (0.5, 1.5, 1e308):
        wide = makers[1](budget)
        assert isinstance(wide, StreamingNetwork) and wide.exact
        assert wide.lookahead_s == whole.lookahead_s
        assert makers[0](budget).lookahead_s == pytest.approx(0.1475)
    assert makers[1](0.09).future_frames == 1  # within the window: future frames dropped


def test_default_model_streams_the_listening_network() -> None:
    from facekit.speech.stream import load_streaming_animator
    from facekit.speech.stream.articulator import StreamingArticulator

    animator = load_streaming_animator("default")
    assert isinstance(animator, StreamingArticulator)
    assert isinstance(load_streaming_animator("default", lookahead_s=0.5), StreamingArticulator)
    with pytest.raises(SpeechError, match=r"needs 147.5 ms of look-ahead .* got 100 ms"):
        load_streaming_animator("default", lookahead_s=0.1)
