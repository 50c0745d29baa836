"""Speech front-ends: shapes, 25 Hz timing, chunking, caching, model loading errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile

from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.audio import Audio, iter_audio_blocks, load_audio
from facekit.speech.frontends import (
    build_frontend,
    features_chunked,
    frame_count,
    frontend_from_config,
    frontend_options,
)
from facekit.speech.frontends.cache import cached_features
from facekit.speech.frontends.phonemes import (
    PHONE_CLASSES,
    PhonemeSegment,
    decoder_word,
    is_filler,
    occupancy,
)


def _bursts(seconds: float = 3.0, rate: int = 16000) -> np.ndarray:
    """Vowel-like 150 Hz buzz bursts every 0.5 s, silence between."""
    t = np.arange(int(seconds * rate)) / rate
    buzz = sum(np.sin(2 * np.pi * 150 * k * t) / k for k in range(1, 20))
    gate = (np.mod(t, 0.5) < 0.25).astype(float)
    return (0.3 * buzz * gate).astype(np.float32)


def test_frame_count_is_rounded_duration() -> None:
    assert frame_count(16000) == 25
    assert frame_count(640 * 10 + 319) == 10
    assert frame_count(10) == 1


def test_mel_shape_and_timing() -> None:
    mel = build_frontend("mel", n_mels=40)
    samples = _bursts()
    feats = mel.features(Audio(samples, 16000))
    assert feats.shape == (75, 160) and feats.dtype == np.float32
    loudness = feats.mean(axis=1)
    # Bursts occupy [0, 0.25) of every 0.5 s: frames 0..5 loud, 7..11 quiet (k / 25 s).
    assert loudness[2] - loudness[9] > 5.0
    assert loudness[14] - loudness[21] > 5.0


def test_chunked_equals_whole_for_mel() -> None:
    mel = build_frontend("mel")
    samples = _bursts(7.3)
    whole = mel.features(Audio(samples, 16000))
    blocks = [samples[i : i + 5000] for i in range(0, len(samples), 5000)]
    chunked = np.concatenate(list(features_chunked(mel, blocks, chunk_s=1.0)))
    assert chunked.shape == whole.shape
    assert np.allclose(chunked, whole, atol=1e-3)


def test_occupancy_integrates_segments() -> None:
    segs = [PhonemeSegment("AA", 0.0, 0.1), PhonemeSegment("M", 0.1, 0.2)]
    occ = occupancy(segs, 6)
    aa, m, sil = PHONE_CLASSES.index("AA"), PHONE_CLASSES.index("M"), 0
    assert np.allclose(occ.sum(axis=1), 1.0)
    # Frame k integrates [k/25 - 20 ms, k/25 + 20 ms); before t = 0 counts as silence.
    assert occ[0, aa] == pytest.approx(0.5) and occ[0, sil] == pytest.approx(0.5)
    assert occ[1, aa] == pytest.approx(1.0) and occ[2, aa] == pytest.approx(1.0)
    assert occ[3, m] == pytest.approx(1.0)
    assert occ[5, m] == pytest.approx(0.5) and occ[5, sil] == pytest.approx(0.5)


def test_phonemes_frontend_decodes_speechlike_audio() -> None:
    frontend = build_frontend("phonemes")
    audio = Audio(_bursts(), 16000)
    segments = frontend.segments(audio)  # type: ignore[attr-defined]
    assert segments and all(s.end > s.start for s in segments)
    assert all(s.phoneme in PHONE_CLASSES for s in segments)
    feats = frontend.features(audio)
    assert feats.shape == (75, len(PHONE_CLASSES))
    assert np.allclose(feats.sum(axis=1), 1.0, atol=1e-5)
    silence = frontend.features(Audio(np.zeros(16000, np.float32), 16000))
    assert silence.shape == (25, len(PHONE_CLASSES))


@pytest.mark.parametrize("samples", [1, 10, 11, 200])
def test_phonemes_of_a_few_samples_are_empty_not_a_crash(samples: int) -> None:
    # The decoder finds no path in a few samples (its seg() is None): no phones, no TypeError.
    frontend = build_frontend("phonemes")
    audio = Audio(np.full(samples, 0.1, np.float32), 16000)
    assert frontend.segments(audio) == []  # type: ignore[attr-defined]
    assert frontend.features(audio).shape == (frame_count(samples), len(PHONE_CLASSES))


def test_real_speech_phonemes(speech_dir: Path) -> None:
    frontend = build_frontend("phonemes")
    audio = load_audio(speech_dir / "song_1.wav")  # 44.1 kHz stereo
    feats = frontend.features(audio)
    assert feats.shape == (158, len(PHONE_CLASSES))
    speech_share = 1.0 - feats[:, 0].mean()
    assert speech_share > 0.3


def _tiny_wav2vec2(folder: Path, vocab: int = 12) -> Path:
    from transformers import Wav2Vec2Config, Wav2Vec2ForCTC

    config = Wav2Vec2Config(
        vocab_size=vocab, hidden_size=16, num_hidden_layers=1, num_attention_heads=2,
        intermediate_size=32, conv_dim=(8,) * 7, num_conv_pos_embeddings=16,
        num_conv_pos_embedding_groups=2, do_stable_layer_norm=True, feat_extract_norm="layer",
    )  # fmt: skip
    Wav2Vec2ForCTC(config).save_pretrained(folder)
    return folder


def test_wav2vec2_tiny_local_model(tmp_path: Path) -> None:
    folder = _tiny_wav2vec2(tmp_path / "w2v")
    frontend = build_frontend("wav2vec2", model=str(folder))
    assert frontend.dim == 12
    feats = frontend.features(Audio(_bursts(2.0), 16000))
    assert feats.shape == (50, 12) and np.all(np.isfinite(feats))
    rebuilt = frontend_from_config(frontend.config())
    assert np.allclose(rebuilt.features(Audio(_bursts(2.0), 16000)), feats, atol=1e-5)
    # Logit frames (49 Hz) are interpolated, not dropped: a feature frame lies between the
    # two logit frames around its time.
    values, times = frontend.logits(_bursts(2.0))  # type: ignore[attr-defined]
    k = 20
    j = np.searchsorted(times, k / 25) - 1
    lo = np.minimum(values[j], values[j + 1]) - 1e-5
    hi = np.maximum(values[j], values[j + 1]) + 1e-5
    assert np.all((feats[k] >= lo) & (feats[k] <= hi))


def test_wav2vec2_unknown_id_offline_is_clear() -> None:
    with pytest.raises(SpeechError, match="offline"):
        build_frontend("wav2vec2", model="nobody/no-such-model-xyz")


def test_unknown_frontend_and_options() -> None:
    with pytest.raises(InvalidChoiceError, match="'mfcc'; valid choices: wav2vec2, phonemes"):
        build_frontend("mfcc")
    with pytest.raises(SpeechError, match=r"n_mels must be an integer in 8\.\.128, got 3"):
        build_frontend("mel", n_mels=3)
    with pytest.raises(SpeechError, match="no option 'bogus'; valid: n_mels, log_floor"):
        build_frontend("mel", bogus=1)
    with pytest.raises(SpeechError, match=r"log_floor must lie in \(0, 1e-3\]"):
        build_frontend("mel", log_floor=0.0)
    with pytest.raises(SpeechError, match="valid: beam, language_weight, frame_step"):
        build_frontend("phonemes", n_mels=8)
    assert frontend_options("mel") == ("n_mels", "log_floor")
    with pytest.raises(InvalidChoiceError):
        frontend_options("mfcc")


def test_a_type_error_inside_a_constructor_is_not_a_user_error(monkeypatch) -> None:
    # a bug in a front-end's constructor must surface as itself, not as "bad options"
    from facekit.speech.frontends import mel

    def broken(self, n_mels: int = 40) -> None:
        raise TypeError("a bug")

    monkeypatch.setattr(mel.MelFrontend, "__init__", broken)
    with pytest.raises(TypeError, match="a bug"):
        build_frontend("mel", n_mels=8)


def test_mel_log_floor_is_kept_in_the_config() -> None:
    assert build_frontend("mel").config() == {"name": "mel", "n_mels": 40}
    low = build_frontend("mel", log_floor=1e-12)
    assert frontend_from_config(low.config()).config() == low.config()
    quiet = Audio(np.full(1600, 1e-6, np.float32), 16000)
    assert low.features(quiet).min() < build_frontend("mel").features(quiet).min() - 5


def test_feature_cache_roundtrip(tmp_path: Path) -> None:
    path = tmp_path / "a.wav"
    soundfile.write(path, _bursts(2.0), 16000)
    mel = build_frontend("mel")
    first = cached_features(path, mel, tmp_path / "cache")
    assert len(list((tmp_path / "cache").glob("mel-*.npy"))) == 1
    second = cached_features(path, mel, tmp_path / "cache")
    assert np.array_equal(first, second)
    direct = np.concatenate(list(features_chunked(mel, iter_audio_blocks(path))))
    assert np.allclose(first, direct)


def test_phonemes_config_roundtrip_and_validation() -> None:
    frontend = build_frontend("phonemes", frame_step=2)
    assert frontend_from_config(frontend.config()).config() == frontend.config()
    with pytest.raises(SpeechError, match="frame_step must be 1, 2 or 3"):
        build_frontend("phonemes", frame_step=5)
    with pytest.raises(SpeechError, match=r"beam must lie in \(0, 1\)"):
        build_frontend("phonemes", beam=2.0)


def test_decoder_fillers_and_alternative_pronunciations() -> None:
    for filler in ("<sil>", "<s>", "</s>", "[NOISE]", "+breath+", "+um+(2)", " <sil> "):
        assert is_filler(filler), filler
    for word in ("read", "read(2)", "c++", "a+b", "(2)", ""):
        assert not is_filler(word), word
    assert decoder_word("read(2)") == "read" and decoder_word("read") == "read"
    assert decoder_word("(12)") == "" and decoder_word("x(2)y") == "x(2)y"
