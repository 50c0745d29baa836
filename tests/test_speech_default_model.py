"""The embedded default model on real and synthetic audio: rest, syllables, closures, chunking."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients.smoothing import CausalSmoother, smooth_offline
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.audio import Audio, iter_audio_blocks, load_audio
from facekit.speech.default_model import (
    DefaultArticulator,
    NetFrames,
    PhoneArticulator,
    close_lips,
    closure_posture,
    closure_weight,
    finish,
    log_mel_frames,
    mel_frontend,
    split_outputs,
)
from facekit.speech.evaluation import best_lag_correlation
from facekit.speech.onsets import PreOnsetParams
from facekit.speech.opening_cues import OpeningCueParams
from facekit.speech.stream.articulator import StreamingArticulator

JAW = BLENDSHAPE_NAMES.index("jawOpen")
OPENING = [
    BLENDSHAPE_NAMES.index(n) for n in ("jawOpen", "mouthLowerDownLeft", "mouthLowerDownRight")
]
PRESS = [BLENDSHAPE_NAMES.index(n) for n in ("mouthPressLeft", "mouthPressRight")]

#: eSpeak NG 1.51's own phone events for facekit/data/speech_hello.wav (en-us, 150 wpm; the
#: synthesiser reproduces that file sample for sample): bilabial closures and open vowels [s].
HELLO_BILABIALS = [(0.873, 0.931), (1.169, 1.233), (2.301, 2.379), (2.684, 2.771),
                   (2.853, 2.943), (3.498, 3.535)]  # fmt: skip
HELLO_OPEN_VOWELS = [(0.25, 0.522), (0.716, 0.806), (1.233, 1.388), (1.538, 1.796),
                     (2.379, 2.472), (3.318, 3.402)]  # fmt: skip


def _hello() -> np.ndarray:
    with resources.as_file(resources.files("facekit") / "data" / "speech_hello.wav") as path:
        return load_audio(path).samples


def _opening(coefficients: np.ndarray) -> np.ndarray:
    return coefficients[:, OPENING].mean(axis=1)


def test_silence_gives_a_still_rest_face() -> None:
    out = DefaultArticulator().coefficients([np.zeros(32000, np.float32)])
    assert out.shape == (50, 51)
    assert np.ptp(out, axis=0).max() < 1e-6
    assert _opening(out).max() < 0.25  # lips at rest, not mid-vowel


def test_every_syllable_opens_and_every_bilabial_closes() -> None:
    out = DefaultArticulator().animate([_hello()], "zero-phase")
    opening = _opening(out)

    def at(span: tuple[float, float]) -> float:
        lo, hi = (round(t * 25) for t in span)
        return float(opening[lo : max(hi, lo + 1)].mean())

    vowels = [max(opening[round(a * 25) : round(b * 25) + 1]) for a, b in HELLO_OPEN_VOWELS]
    closures = [min(opening[round(a * 25) - 1 : round(b * 25) + 2]) for a, b in HELLO_BILABIALS]
    # Each open vowel opens the mouth well beyond each closure; the quietest vowel beats the
    # most open closure.
    assert min(vowels) > max(closures) + 0.03, (vowels, closures)
    press = out[:, PRESS].mean(axis=1)
    assert np.mean([press[round((a + b) * 12.5)] for a, b in HELLO_BILABIALS]) > 2 * np.mean(
        [press[round((a + b) * 12.5)] for a, b in HELLO_OPEN_VOWELS]
    )
    assert at((0.52, 0.70)) < np.mean(vowels)  # the pause after "hello" rests
    # Through the 7 Hz smoothing, most closures shut the jaw and lips completely (the closure
    # posture), and no open vowel is pulled shut.
    assert sum(c < 0.01 for c in closures) >= 4, closures
    weight = DefaultArticulator().articulation([_hello()]).closure
    assert max(weight[round(a * 25) : round(b * 25) + 1].max() for a, b in HELLO_OPEN_VOWELS) < 0.5


def test_chunking_and_block_sizes_do_not_change_the_result() -> None:
    samples = _hello()
    model = DefaultArticulator()
    whole = model.coefficients([samples])
    pieces = model.coefficients(np.array_split(samples, [1000, 1500, 20000, 21111]))
    assert np.allclose(whole, pieces, atol=1e-6)
    # Network frames pushed a few at a time equal the whole sequence.
    log_mel = mel_frontend().features(Audio(samples, 16000))
    frames = NetFrames(DefaultArticulator(model.net, OpeningCueParams(), PreOnsetParams()))
    parts = [frames.push(log_mel[a:b]) for a, b in ((0, 1), (1, 3), (3, 50), (50, len(log_mel)))]
    joined = split_outputs(model.net, np.concatenate([*parts, frames.finish()]))
    assert np.allclose(joined.values, whole, atol=1e-6)
    # Without the acoustic cues the network's own frames come out, also chunk by chunk.
    alone = DefaultArticulator(cues=None, pre_onset=None).coefficients([samples])
    frames = NetFrames(DefaultArticulator(model.net, cues=None, pre_onset=None))
    parts = [frames.push(log_mel[a:b]) for a, b in ((0, 7), (7, len(log_mel)))]
    assert np.allclose(split_outputs(model.net, np.concatenate([*parts, frames.finish()])).values,
                       alone, atol=1e-6)  # fmt: skip
    assert not np.allclose(alone, whole, atol=1e-3)
    # The recording ends once: a second finish adds nothing, and a push after it is refused.
    assert len(frames.finish()) == 0
    with pytest.raises(SpeechError, match="push after finish"):
        frames.push(log_mel[:2])
    # One mel analysis serves several configurations: the same frames as from the audio.
    blocks = np.array_split(samples, [1000, 20000])
    analysed = list(log_mel_frames(blocks))
    assert np.allclose(np.concatenate(analysed), log_mel, atol=1e-6)
    for config in (model, DefaultArticulator(cues=None, pre_onset=None)):
        via_mel, via_audio = config.mel_articulation(analysed), config.articulation(blocks)
        assert np.array_equal(via_mel.values, via_audio.values)
        assert np.array_equal(via_mel.closure, via_audio.closure)


def test_long_recording_in_blocks_matches_whole(speech_dir: Path) -> None:
    model = DefaultArticulator()
    path = speech_dir / "jobs_speech_1.wav"
    whole = model.coefficients([load_audio(path).samples])
    chunked = model.coefficients(iter_audio_blocks(path, block_s=7.0))
    assert chunked.shape == whole.shape
    # Mel frames at 30 s chunk borders see 0.1 s of context: identical to rounding.
    assert np.allclose(chunked, whole, atol=1e-4)


def test_stream_gives_the_offline_frames_causally_smoothed() -> None:
    samples = _hello()
    model = StreamingArticulator()
    assert 0.1 < model.lookahead_s <= 0.2
    model.prepare()
    frames = []
    for chunk in np.array_split(samples, np.arange(640, len(samples), 640)):
        frames += model.feed(chunk)
    frames += model.finish()
    raw, closure = DefaultArticulator().articulation([samples])
    expected = np.clip(close_lips(CausalSmoother(51, 25.0).process(raw), closure), 0, 1)
    assert np.allclose([t for t, _ in frames], np.arange(len(raw)) / 25)
    assert np.allclose(np.stack([c for _, c in frames]), expected, atol=1e-6)


def test_close_lips_blends_the_bilabial_posture() -> None:
    posture = closure_posture()
    assert posture[JAW] == 0 and posture[PRESS].min() > 0  # jaw shut, lips pressed
    values = np.random.default_rng(0).uniform(size=(3, 51))
    out = close_lips(values, np.array([0.0, 0.5, 1.0]))
    assert np.allclose(out[0], values[0]) and np.allclose(out[2], posture)
    assert np.allclose(out[1], (values[1] + posture) / 2)
    # Small probabilities (noise) leave the lips alone; confident ones close them fully.
    assert np.allclose(closure_weight(np.array([0.0, 0.2, 0.4, 0.6, 0.9])), [0, 0, 0.5, 1, 1])


def test_closures_survive_the_smoothing() -> None:
    model = DefaultArticulator()
    assert model.net.has_closure
    raw, closure = model.articulation([_hello()])
    assert np.allclose(model.animate([_hello()], "none"), np.clip(raw, 0, 1))
    smoothed = model.animate([_hello()], "zero-phase")
    # After the filter the closure posture is blended in again, by the same probability.
    expected = np.clip(close_lips(smooth_offline(raw, 25.0), closure), 0, 1)
    assert np.allclose(smoothed, expected)
    with pytest.raises(InvalidChoiceError, match="smoothing"):
        model.animate([_hello()], "gaussian")


def test_stream_refuses_bad_chunks() -> None:
    with pytest.raises(SpeechError, match="finite mono"):
        StreamingArticulator().feed(np.zeros((10, 2), np.float32))
    with pytest.raises(SpeechError, match="finite mono"):
        StreamingArticulator().feed(np.full(10, np.nan, np.float32))


def test_real_speech_moves_the_whole_face(speech_dir: Path) -> None:
    out = DefaultArticulator().coefficients(iter_audio_blocks(speech_dir / "song_1.wav"))
    assert out.shape == (158, 51)
    moving = {BLENDSHAPE_NAMES[i] for i in range(51) if np.ptp(out[:, i]) > 0.05}
    assert {"jawOpen", "mouthLowerDownLeft"} <= moving


# --- the previous default: pocketsphinx phones -----------------------------------------------


def test_phone_articulator_chunking_does_not_change_the_result(speech_dir: Path) -> None:
    from facekit.speech.default_model import segments_chunked
    from facekit.speech.frontends.phonemes import PhonemeFrontend

    # Every 10 ms frame searched, so the comparison isolates the chunking.
    model = PhoneArticulator(frontend=PhonemeFrontend(frame_step=1))
    whole = model.coefficients(iter_audio_blocks(speech_dir / "song_1.wav"))
    blocks = list(iter_audio_blocks(speech_dir / "song_1.wav"))
    segments = list(segments_chunked(model.frontend, blocks, chunk_s=3.0))
    chunked = model.coefficients_from_segments(segments, len(whole))
    r = best_lag_correlation(chunked[:, JAW], whole[:, JAW], max_lag=1)
    # Chunk borders change the decoding a little (30 s chunks in use; 3 s here).
    assert r.correlation > 0.7 and r.lag_frames == 0


def test_parallel_decoding_matches_sequential(speech_dir: Path) -> None:
    from facekit.speech.default_model import segments_chunked

    model = PhoneArticulator()
    blocks = list(iter_audio_blocks(speech_dir / "song_1.wav"))
    one = list(segments_chunked(model.frontend, blocks, chunk_s=2.0, workers=1))
    two = list(segments_chunked(model.frontend, blocks, chunk_s=2.0, workers=2))
    assert one == two and len(one) > 10


def test_finish_smooths_then_closes_the_lips_again() -> None:
    """The one ending of the default model's frames (with or without a transcript): the
    filter would open a short closure halfway; blending the closure posture in after it
    shuts it again. ``animate`` gives, computed here from the raw articulation without
    ``finish``: the filtered frames moved to the closure posture by the closure weight, in
    [0, 1]; with no smoothing, the raw frames clipped."""
    from facekit.speech.openroboexp import release_lowpass

    raw = DefaultArticulator().articulation([_hello()])
    assert raw.closure.max() > 0.9 and raw.closure.min() == 0.0  # closures to keep, and open frames
    w = raw.closure[:, None]
    posture = closure_posture()
    filters = {
        "zero-phase": smooth_offline(raw.values, 25.0),
        "release": release_lowpass(raw.values, 25.0),
    }
    for smoothing, filtered in filters.items():
        out = DefaultArticulator().animate([_hello()], smoothing)
        expected = np.clip((1.0 - w) * filtered + w * posture, 0.0, 1.0)
        np.testing.assert_allclose(out, expected, rtol=0, atol=1e-12)
        closed, open_ = raw.closure == 1.0, raw.closure == 0.0
        assert np.abs(out[closed] - posture).max() < 1e-12  # shut, whatever the filter did
        assert np.abs(filtered[closed] - posture).max() > 0.01  # which had opened them
        np.testing.assert_allclose(out[open_], np.clip(filtered[open_], 0, 1), atol=1e-12)
    out = DefaultArticulator().animate([_hello()], "none")
    np.testing.assert_allclose(out, np.clip(raw.values, 0.0, 1.0), rtol=0, atol=1e-12)
    # finish itself, on frames whose closure the filter halves: a lone closed frame.
    values = np.full((20, 51), 0.5)
    weight = np.zeros(20)
    values[10], weight[10] = posture, 1.0
    halved = smooth_offline(values, 25.0)[10]
    assert np.abs(halved - posture).max() > 0.05
    np.testing.assert_allclose(finish(values, weight, "zero-phase")[10], posture, atol=1e-12)


def test_finish_refuses_mismatched_weights_and_unknown_smoothing() -> None:
    values = np.zeros((10, 51))
    with pytest.raises(SpeechError, match=r"\(T,\) closure weights"):
        finish(values, np.zeros(9), "zero-phase")
    with pytest.raises(SpeechError, match=r"\(T, 51\) frames"):
        finish(values[0], np.zeros(10), "zero-phase")
    with pytest.raises(InvalidChoiceError, match="smoothing"):
        finish(values, np.zeros(10), "gaussian")
