"""Audio loading: any WAV/FLAC/OGG rate and channel count -> 16 kHz mono float32.

Files are read block by block and resampled with a streaming soxr resampler, so a long
recording never needs more than one block of the original in memory;
:func:`iter_audio_blocks` exposes that for callers that process in chunks.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..errors import SpeechError

#: Sample rate every speech front-end works at [Hz].
SPEECH_RATE_HZ = 16000

#: Default read block for chunked loading [s].
DEFAULT_BLOCK_S = 30.0

#: Lowest file sample rate accepted [Hz]: telephone band; below it the formants that carry the
#: articulation (F1 up to ~1 kHz, F2 up to ~3 kHz) are not in the signal.
MIN_RATE_HZ = 8000

#: Highest file sample rate accepted [Hz] (studio rates go to 384 kHz).
MAX_RATE_HZ = 384000

#: Shortest recording animated [s]: one 25 Hz coefficient frame.
MIN_DURATION_S = 0.04


def check_rate(rate_hz: float, source: str = "audio") -> None:
    """Refuse a sample rate outside [:data:`MIN_RATE_HZ`, :data:`MAX_RATE_HZ`].

    Raises:
        SpeechError: naming the rate and the valid range.
    """
    if not (np.isfinite(rate_hz) and MIN_RATE_HZ <= rate_hz <= MAX_RATE_HZ):
        raise SpeechError(
            f"{source} has a sample rate of {rate_hz:g} Hz; speech needs {MIN_RATE_HZ} to "
            f"{MAX_RATE_HZ} Hz (8 kHz is telephone quality, 16 kHz or more is best)"
        )


def check_duration(frames: int, rate_hz: float, source: str = "audio") -> None:
    """Refuse a recording shorter than :data:`MIN_DURATION_S` (one coefficient frame).

    Raises:
        SpeechError: naming its length and the minimum.
    """
    if frames < MIN_DURATION_S * rate_hz:
        raise SpeechError(
            f"{source} is {frames} samples ({frames / rate_hz * 1000:.2f} ms) long; it must "
            f"last at least {MIN_DURATION_S * 1000:.0f} ms (one 25 Hz frame, "
            f"{int(np.ceil(MIN_DURATION_S * rate_hz))} samples at {rate_hz:g} Hz)"
        )


@dataclass(frozen=True)
class AudioInfo:
    """What a file holds, before decoding it.

    Attributes:
        path: the file.
        rate_hz: its sample rate [Hz].
        channels: number of channels.
        frames: samples per channel.
    """

    path: Path
    rate_hz: int
    channels: int
    frames: int

    @property
    def duration_s(self) -> float:
        """Length of the recording [s]."""
        return self.frames / self.rate_hz


@dataclass(frozen=True)
class Audio:
    """A mono waveform.

    Attributes:
        samples: (N,) float32 in [-1, 1].
        rate_hz: sample rate [Hz].
    """

    samples: NDArray[np.float32]
    rate_hz: int

    def __post_init__(self) -> None:
        samples = np.asarray(self.samples, dtype=np.float32)
        if samples.ndim != 1:
            raise SpeechError(f"audio samples must be (N,), got shape {samples.shape}")
        if not (self.rate_hz > 0):
            raise SpeechError(f"sample rate must be positive, got {self.rate_hz}")
        if not np.all(np.isfinite(samples)):
            raise SpeechError("audio has NaN or infinite samples")
        object.__setattr__(self, "samples", samples)

    @property
    def duration_s(self) -> float:
        """Length [s]."""
        return len(self.samples) / self.rate_hz


def audio_info(path: str | Path) -> AudioInfo:
    """Header of an audio file.

    Raises:
        SpeechError: the file is missing, not audio, holds no samples, is shorter than one
            frame (:data:`MIN_DURATION_S`) or has a rate outside
            [:data:`MIN_RATE_HZ`, :data:`MAX_RATE_HZ`].
    """
    import soundfile

    file = Path(path)
    if not file.is_file():
        raise SpeechError(f"audio file {file} does not exist")
    try:
        info = soundfile.info(str(file))
    except (RuntimeError, soundfile.LibsndfileError) as error:
        raise SpeechError(f"{file} is not a readable audio file ({error})") from error
    if info.frames <= 0 or info.channels <= 0:
        raise SpeechError(f"{file} holds no audio samples")
    check_rate(info.samplerate, str(file))
    check_duration(info.frames, info.samplerate, str(file))
    _check_riff_length(file)
    return AudioInfo(file, int(info.samplerate), int(info.channels), int(info.frames))


def _check_riff_length(file: Path) -> None:
    """libsndfile silently reads a cut-off WAV; its RIFF header tells how long it should be."""
    with open(file, "rb") as handle:
        head = handle.read(12)
    if len(head) < 12 or head[:4] != b"RIFF" or head[8:12] != b"WAVE":
        return
    declared = int.from_bytes(head[4:8], "little") + 8
    actual = file.stat().st_size
    # 0 and 0xFFFFFFFF mark streamed WAVs whose writer never knew the length.
    if declared not in (8, 0xFFFFFFFF + 8) and actual < declared:
        raise SpeechError(
            f"{file} is truncated: its header declares {declared} bytes, the file has {actual}"
        )


def to_mono(samples: NDArray[np.floating]) -> NDArray[np.float32]:
    """(N,) or (N, channels) -> (N,) float32, the mean over channels."""
    data = np.asarray(samples, dtype=np.float32)
    if data.ndim == 2:
        return np.asarray(data.mean(axis=1), dtype=np.float32)
    if data.ndim != 1:
        raise SpeechError(f"samples must be (N,) or (N, channels), got shape {data.shape}")
    return data


def resample(samples: NDArray[np.floating], rate_in: float, rate_out: float) -> NDArray[np.float32]:
    """Band-limited resampling of a mono signal (soxr, high quality)."""
    import soxr

    data = to_mono(samples)
    if rate_in == rate_out or len(data) == 0:
        return data
    return np.asarray(soxr.resample(data, rate_in, rate_out, quality="HQ"), dtype=np.float32)


def iter_audio_blocks(
    path: str | Path, rate_hz: int = SPEECH_RATE_HZ, block_s: float = DEFAULT_BLOCK_S
) -> Iterator[NDArray[np.float32]]:
    """Read a file block by block as mono at ``rate_hz``.

    Args:
        path: an audio file soundfile can read (WAV, FLAC, OGG, ...), any rate and channels.
        rate_hz: output sample rate [Hz].
        block_s: block length in the file's own time [s].

    Yields:
        (n,) float32 blocks in [-1, 1]; concatenated they are the whole resampled recording.

    Raises:
        SpeechError: unreadable, empty or corrupt file.
    """
    import soundfile
    import soxr

    info = audio_info(path)
    block = max(1, int(block_s * info.rate_hz))
    stream = (
        None
        if info.rate_hz == rate_hz
        else soxr.ResampleStream(info.rate_hz, rate_hz, 1, dtype="float32", quality="HQ")
    )
    read = 0
    try:
        with soundfile.SoundFile(str(info.path)) as handle:
            while True:
                data = handle.read(block, dtype="float32", always_2d=True)
                if len(data) == 0:
                    break
                read += len(data)
                mono = to_mono(data)
                if not np.all(np.isfinite(mono)):
                    raise SpeechError(f"{info.path} has NaN or infinite samples")
                last = read >= info.frames
                if stream is None:
                    yield mono
                else:
                    out = stream.resample_chunk(mono, last=last)
                    if len(out):
                        yield np.asarray(out, dtype=np.float32)
                if last:
                    break
    except (RuntimeError, soundfile.LibsndfileError) as error:
        raise SpeechError(f"{info.path} is corrupt or truncated ({error})") from error
    if read == 0:
        raise SpeechError(f"{info.path} holds no audio samples")


def check_audio_file(path: str | Path) -> AudioInfo:
    """Refuse, before any work, a file :func:`load_audio` would refuse: its header
    (:func:`audio_info`) and every sample (decoded block by block at the file's own rate, no
    resampling: the NaN/inf check of :func:`iter_audio_blocks`).

    Returns:
        the file's :class:`AudioInfo`.

    Raises:
        SpeechError: missing, unreadable, empty, too short, a rate out of range, truncated,
            corrupt, or NaN or infinite samples.
    """
    info = audio_info(path)
    for _ in iter_audio_blocks(info.path, info.rate_hz):
        pass
    return info


def load_audio(path: str | Path, rate_hz: int = SPEECH_RATE_HZ) -> Audio:
    """Load a whole file as mono float32 at ``rate_hz`` (16 kHz by default).

    Raises:
        SpeechError: unreadable, empty or corrupt file.
    """
    blocks = list(iter_audio_blocks(path, rate_hz))
    samples = np.concatenate(blocks) if blocks else np.zeros(0, np.float32)
    if len(samples) == 0:
        raise SpeechError(f"{path} holds no audio samples")
    return Audio(samples, rate_hz)


def as_audio(samples: NDArray[np.floating], rate_hz: float) -> Audio:
    """Any in-memory waveform ((N,) or (N, channels) at any rate) -> 16 kHz mono :class:`Audio`."""
    data = np.asarray(samples, dtype=np.float32)
    if data.size == 0:
        raise SpeechError("audio holds no samples")
    check_rate(rate_hz)
    check_duration(len(data), rate_hz)
    return Audio(resample(data, rate_hz, SPEECH_RATE_HZ), SPEECH_RATE_HZ)
