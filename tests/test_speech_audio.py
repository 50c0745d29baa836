"""Audio loading: any rate/channels -> 16 kHz mono, chunked, clear errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile
from file_damage import damage_file

from facekit.errors import SpeechError
from facekit.speech.audio import (
    SPEECH_RATE_HZ,
    as_audio,
    audio_info,
    iter_audio_blocks,
    load_audio,
)


def _tone(rate: int, seconds: float, freq: float = 440.0, channels: int = 1) -> np.ndarray:
    t = np.arange(int(rate * seconds)) / rate
    mono = 0.5 * np.sin(2 * np.pi * freq * t)
    return np.repeat(mono[:, None], channels, axis=1) if channels > 1 else mono


@pytest.mark.parametrize(("rate", "channels"), [(8000, 1), (16000, 1), (44100, 2), (48000, 2)])
def test_load_resamples_to_16k_mono(tmp_path: Path, rate: int, channels: int) -> None:
    path = tmp_path / "tone.wav"
    soundfile.write(path, _tone(rate, 1.5, channels=channels), rate)
    audio = load_audio(path)
    assert audio.rate_hz == SPEECH_RATE_HZ
    assert audio.samples.ndim == 1
    assert abs(len(audio.samples) - 1.5 * SPEECH_RATE_HZ) <= 2
    # A 440 Hz tone stays a 440 Hz tone of the same amplitude after resampling.
    spectrum = np.abs(np.fft.rfft(audio.samples[2000:18000]))
    peak_hz = np.argmax(spectrum) * SPEECH_RATE_HZ / 16000
    assert abs(peak_hz - 440.0) < 2.0
    assert abs(np.abs(audio.samples[2000:-2000]).max() - 0.5) < 0.02


def test_blocks_concatenate_to_whole_file(tmp_path: Path) -> None:
    path = tmp_path / "long.wav"
    soundfile.write(path, _tone(44100, 3.0, channels=2), 44100)
    blocks = list(iter_audio_blocks(path, block_s=0.7))
    assert len(blocks) >= 4
    whole = load_audio(path).samples
    assert np.allclose(np.concatenate(blocks), whole, atol=1e-6)


def test_empty_and_corrupt_files_raise(tmp_path: Path) -> None:
    empty = tmp_path / "empty.wav"
    soundfile.write(empty, np.zeros(0), 16000)
    with pytest.raises(SpeechError, match="no audio"):
        load_audio(empty)
    corrupt = tmp_path / "corrupt.wav"
    corrupt.write_bytes(b"RIFF\x00\x00\x00\x00WAVEjunkjunkjunk")
    with pytest.raises(SpeechError, match="not a readable audio file"):
        load_audio(corrupt)
    with pytest.raises(SpeechError, match="does not exist"):
        audio_info(tmp_path / "missing.wav")
    truncated = tmp_path / "truncated.wav"
    soundfile.write(truncated, _tone(16000, 1.0), 16000)
    data = truncated.read_bytes()
    truncated.write_bytes(data[:60])
    with pytest.raises(
        SpeechError,
        match=r"truncated\.wav (is truncated: its header declares|is 8 samples .* long; it must last)",
    ):
        load_audio(truncated)


def test_as_audio_from_memory() -> None:
    audio = as_audio(_tone(48000, 1.0, channels=2), 48000)
    assert audio.rate_hz == SPEECH_RATE_HZ and abs(len(audio.samples) - 16000) <= 2
    with pytest.raises(SpeechError, match="audio holds no samples"):
        as_audio(np.zeros(0), 16000)
    with pytest.raises(SpeechError, match="NaN"):
        as_audio(np.r_[np.zeros(1000), np.nan, np.zeros(1000)], 16000)


@pytest.mark.parametrize("rate", [1, 100, 4000, 7999, 400000])
def test_sample_rate_outside_speech_range_is_refused(tmp_path: Path, rate: int) -> None:
    path = tmp_path / "low.wav"
    soundfile.write(path, np.full(max(rate, 16), 0.1, np.float32), rate)
    with pytest.raises(
        SpeechError, match=rf"sample rate of {rate} Hz; speech needs 8000 to 384000"
    ):
        audio_info(path)
    with pytest.raises(SpeechError, match="speech needs 8000 to 384000 Hz"):
        load_audio(path)
    with pytest.raises(SpeechError, match="speech needs 8000 to 384000 Hz"):
        as_audio(np.full(max(rate, 16), 0.1), rate)


def test_lowest_and_highest_rates_are_accepted(tmp_path: Path) -> None:
    for rate in (8000, 384000):
        path = tmp_path / f"r{rate}.wav"
        soundfile.write(path, _tone(rate, 0.1), rate)
        assert audio_info(path).rate_hz == rate


@pytest.mark.parametrize("samples", [1, 5, 10, 11, 639])
def test_recording_shorter_than_one_frame_is_refused(tmp_path: Path, samples: int) -> None:
    path = tmp_path / "short.wav"
    soundfile.write(path, np.full(samples, 0.1, np.float32), 16000)
    with pytest.raises(SpeechError, match=rf"is {samples} samples .* at least 40 ms"):
        load_audio(path)
    with pytest.raises(SpeechError, match="at least 40 ms"):
        as_audio(np.full(samples, 0.1), 16000)
    # One frame's worth is the shortest recording accepted.
    soundfile.write(path, np.full(640, 0.1, np.float32), 16000)
    assert len(load_audio(path).samples) == 640


# --- properties (hypothesis): any damaged WAV is audio or a SpeechError ---------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from facekit.errors import FacekitError  # noqa: E402


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from([8000, 16000, 44100]),
    st.integers(0, 10**6),
    st.binary(min_size=1, max_size=8),
    st.sampled_from(["cut", "patch", "header"]),
)
def test_a_damaged_wav_loads_or_is_a_speech_error(
    rate: int, position: int, patch: bytes, how: str
) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "a.wav"
        soundfile.write(path, _tone(rate, 0.2), rate)
        damage_file(path, position, patch, cut=how == "cut", span=44 if how == "header" else None)
        try:
            audio = load_audio(path)
        except FacekitError as error:
            assert isinstance(error, SpeechError), error
        else:
            assert audio.samples.dtype == np.float32 and np.all(np.isfinite(audio.samples))


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=200))
def test_any_bytes_as_audio_are_audio_or_a_speech_error(data: bytes) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "a.wav"
        path.write_bytes(data)
        try:
            load_audio(path)
        except FacekitError as error:
            assert isinstance(error, SpeechError), error


def test_check_audio_file_reads_every_sample_before_any_work(tmp_path: Path) -> None:
    """The header check passed a float WAV with NaN samples (render, demo, play used it)."""
    from facekit.speech.audio import check_audio_file

    rate = 22050
    samples = (0.3 * np.sin(np.arange(3 * rate) / 10.0)).astype(np.float32)
    soundfile.write(tmp_path / "good.wav", samples, rate, subtype="FLOAT")
    info = check_audio_file(tmp_path / "good.wav")
    assert (info.rate_hz, info.frames) == (rate, 3 * rate)
    samples[-50:] = np.inf  # in the last block only
    soundfile.write(tmp_path / "inf.wav", samples, rate, subtype="FLOAT")
    with pytest.raises(SpeechError, match=r"inf\.wav has NaN or infinite samples"):
        check_audio_file(tmp_path / "inf.wav")
    with pytest.raises(SpeechError, match=r"audio file .*nonexist\.wav does not exist"):
        check_audio_file(tmp_path / "nonexist.wav")
