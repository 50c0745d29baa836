"""The embedded default model on real and synthetic audio; lip sync against the paper."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.speech.audio import iter_audio_blocks
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.evaluation import best_lag_correlation

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def test_silence_gives_a_still_rest_face() -> None:
    out = DefaultArticulator().coefficients([np.zeros(32000, np.float32)])
    assert out.shape == (50, 51)
    assert np.ptp(out[:, JAW]) < 0.05


def test_real_speech_moves_the_whole_face(speech_dir: Path) -> None:
    out = DefaultArticulator().coefficients(iter_audio_blocks(speech_dir / "song_1.wav"))
    assert out.shape == (158, 51)
    moving = {BLENDSHAPE_NAMES[i] for i in range(51) if np.ptp(out[:, i]) > 0.05}
    assert {"jawOpen", "mouthLowerDownLeft"} <= moving
    assert any(n.startswith("brow") for n in moving)
    assert any(n.startswith("cheek") for n in moving)


def test_chunking_does_not_change_the_result(speech_dir: Path) -> None:
    from facekit.speech.frontends.phonemes import PhonemeFrontend

    # Every 10 ms frame searched, so the comparison isolates the chunking.
    model = DefaultArticulator(frontend=PhonemeFrontend(frame_step=1))
    whole = model.coefficients(iter_audio_blocks(speech_dir / "song_1.wav"))
    from facekit.speech.default_model import segments_chunked

    blocks = list(iter_audio_blocks(speech_dir / "song_1.wav"))
    segments = list(segments_chunked(model.frontend, blocks, chunk_s=3.0))
    chunked = model.coefficients_from_segments(segments, len(whole))
    r = best_lag_correlation(chunked[:, JAW], whole[:, JAW], max_lag=1)
    # Chunk borders change the decoding a little (30 s chunks in use; 3 s here).
    assert r.correlation > 0.7 and r.lag_frames == 0


def test_parallel_decoding_matches_sequential(speech_dir: Path) -> None:
    from facekit.speech.default_model import segments_chunked

    model = DefaultArticulator()
    blocks = list(iter_audio_blocks(speech_dir / "song_1.wav"))
    one = list(segments_chunked(model.frontend, blocks, chunk_s=2.0, workers=1))
    two = list(segments_chunked(model.frontend, blocks, chunk_s=2.0, workers=2))
    assert one == two and len(one) > 10
