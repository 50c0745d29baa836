"""Pre-phonation opening: where it applies, how far it opens, closures, stream == offline."""

from __future__ import annotations

import dataclasses
from importlib import resources

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients.smoothing import CausalSmoother
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.rig.face_rig import FaceRig
from facekit.speech.acoustic import FEATURE_DIM, LOG_FLOOR, NUM_BANDS, LiveNormaliser, voiced
from facekit.speech.articulation_net import ArticulationNet, ConvLayer, default_net, shipped_net
from facekit.speech.audio import Audio, load_audio
from facekit.speech.coarticulation import CoarticulationParams, articulate
from facekit.speech.default_model import NETWORK_LEAD, DefaultArticulator, NetFrames, close_lips
from facekit.speech.evaluation import check_closures
from facekit.speech.frontends.mel import MelFrontend
from facekit.speech.frontends.phonemes import PhonemeSegment as Seg
from facekit.speech.onsets import (
    BREATH_OPENNESS,
    PreOnsetParams,
    breath_segments,
    open_to_breath,
    pre_onset_frames,
)
from facekit.speech.opening_cues import opening_direction
from facekit.speech.phoneme_timings import finished_values
from facekit.speech.stream.articulator import StreamingArticulator
from facekit.speech.visemes import OPENNESS, REST_OPENNESS, phone_target

JAW = BLENDSHAPE_NAMES.index("jawOpen")
BROW = BLENDSHAPE_NAMES.index("browInnerUp")
PUCKER = BLENDSHAPE_NAMES.index("mouthPucker")
OFF = CoarticulationParams(pre_onset=None)


def _openness(values: np.ndarray) -> np.ndarray:
    d = opening_direction()
    return values @ d / (d @ d)


def test_params_are_whole_frames_and_pauses_hold_the_lead() -> None:
    p = PreOnsetParams()
    assert (p.lead_frames, p.pause_frames) == (3, 5)
    assert PreOnsetParams(lead_s=0.08, pause_s=0.21).pause_frames == 6
    with pytest.raises(SpeechError, match=r"lead_s must be a whole number \(>= 1\) of 40 ms"):
        PreOnsetParams(lead_s=0.1)
    with pytest.raises(SpeechError, match="lead_s must be a whole number"):
        PreOnsetParams(lead_s=0.0)
    with pytest.raises(SpeechError, match=r"pause_s must be a finite number >= lead_s \(0.12 s\)"):
        PreOnsetParams(pause_s=0.08)
    with pytest.raises(SpeechError, match="pause_s must be a finite number"):
        PreOnsetParams(pause_s=float("nan"))


def test_frames_before_onsets_after_pauses_are_marked() -> None:
    p = PreOnsetParams()  # lead 3 frames, pause >= 5 frames
    active = np.array([0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1], bool)
    marked = pre_onset_frames(active, p)
    # 6 silent frames then speech: frames 3-5; a 2-frame gap: nothing; 5 silent frames: 14-16.
    assert np.flatnonzero(marked).tolist() == [3, 4, 5, 14, 15, 16]
    # Speech from the first frame, or after a silence shorter than the pause: nothing to mark.
    assert not pre_onset_frames(np.array([1, 1, 0, 0, 0, 0, 1], bool), p).any()
    assert not pre_onset_frames(np.zeros(10, bool), p).any()
    assert pre_onset_frames(np.zeros(0, bool), p).shape == (0,)
    with pytest.raises(SpeechError, match=r"activity must be \(T,\), got shape \(2, 3\)"):
        pre_onset_frames(np.zeros((2, 3), bool), p)


def test_marks_depend_only_on_the_lead_ahead_and_the_pause_behind() -> None:
    p = PreOnsetParams()
    rng = np.random.default_rng(3)
    active = rng.uniform(size=400) < 0.3
    whole = pre_onset_frames(active, p)
    for t in range(0, 390):  # the frames a stream knows when it emits frame t
        window = active[max(0, t - p.pause_frames) : t + p.lead_frames + 1]
        assert pre_onset_frames(window, p)[min(t, p.pause_frames)] == whole[t]


def test_open_to_breath_only_opens_and_keeps_the_lip_shape() -> None:
    rest, vowel = phone_target("SIL"), phone_target("AA")
    rounded = phone_target("UW")  # openness 0.3, lips rounded
    values = np.stack([rest, rest, vowel, rounded])
    out = open_to_breath(values, np.array([0, 1, 1, 1], bool), opening_direction(), 0.5)
    assert np.allclose(out[0], rest)  # not marked
    assert _openness(out[1:2])[0] == pytest.approx(OPENNESS["HH"])
    assert np.allclose(out[2], vowel)  # already more open: left alone
    assert _openness(out[3:4])[0] == pytest.approx(0.5) and out[3, PUCKER] == rounded[PUCKER]
    with pytest.raises(SpeechError, match=r"need \(T, C\) values, \(T,\) marks and a \(C,\)"):
        open_to_breath(values, np.ones(3, bool), opening_direction(), 0.5)
    # The articulator and the default model open the same way: the defaults are the
    # articulator's opening direction and /h/'s openness.
    assert BREATH_OPENNESS == OPENNESS["HH"] == 0.5
    marks = np.array([0, 1, 1, 1], bool)
    assert np.array_equal(open_to_breath(values, marks), out)
    wider = open_to_breath(values, marks, breath_openness=0.8)
    assert _openness(wider[1:2])[0] == pytest.approx(0.8)
    jaw_only = np.zeros(51)
    jaw_only[JAW] = 1.0
    assert not np.allclose(open_to_breath(values, marks, jaw_only), out)


def test_breath_segments_before_onsets_after_pauses() -> None:
    p = PreOnsetParams()
    segs = [Seg("SIL", 0.0, 1.0), Seg("HH", 1.0, 1.1), Seg("AA", 1.1, 1.3),
            Seg("SIL", 1.3, 1.4), Seg("T", 1.4, 1.5), Seg("AA", 1.9, 2.0),
            Seg("NOISE", 2.0, 2.05)]  # fmt: skip
    breaths = breath_segments(segs, p)
    # 1.0 s of silence before "HH", 0.4 s of gap before the second "AA"; the 0.1 s pause: none.
    assert [(b.phoneme, round(b.start, 3), round(b.end, 3)) for b in breaths] == [
        ("HH", 0.88, 1.0), ("HH", 1.78, 1.9)]  # fmt: skip
    assert [b.start for b in breath_segments([Seg("AA", 0.05, 0.2)], p)] == []  # too soon
    assert [b.start for b in breath_segments([Seg("AA", 0.25, 0.4)], p)] == [pytest.approx(0.13)]


def test_articulator_opens_before_speech_and_rests_in_long_pauses() -> None:
    segs = [Seg("SIL", 0.0, 2.0), Seg("AA", 2.0, 2.3), Seg("SIL", 2.3, 4.0)]
    on = _openness(articulate(segs, 100))
    off = _openness(articulate(segs, 100, OFF))
    # 0.12 s before the onset (moved 40 ms earlier, as every phone) the mouth is at the breath
    # posture, more open than at rest.
    assert on[47] == pytest.approx(OPENNESS["HH"], abs=0.02) and off[47] == pytest.approx(
        REST_OPENNESS, abs=0.02
    )
    # Earlier in the pause and after the speech, silence is silence: nothing changes; the
    # vowel opens no later.
    assert np.allclose(on[:43], off[:43], atol=1e-3) and np.allclose(on[52:], off[52:])
    assert np.all(on[43:52] >= off[43:52] - 1e-9)
    assert np.allclose(on[:40], REST_OPENNESS, atol=1e-3)
    # The breath is not a stressed vowel: the brows do not rise for it.
    quiet = [Seg("SIL", 0.0, 2.0), Seg("T", 2.0, 2.05), Seg("SIL", 2.05, 3.0)]
    assert articulate(quiet, 75)[:, BROW].max() == pytest.approx(
        articulate(quiet, 75, OFF)[:, BROW].max()
    )


def _lip_rig() -> FaceRig:
    neutral = np.array([[0, 0.001, 0], [0, -0.001, 0], [1, 0, 0], [0, 0, 1.0]])
    moves = {"jawOpen": (1, -0.04), "mouthLowerDownLeft": (1, -0.005),
             "mouthLowerDownRight": (1, -0.005), "mouthUpperUpLeft": (0, 0.003),
             "mouthUpperUpRight": (0, 0.003)}  # fmt: skip
    disp = np.zeros((len(moves), 4, 3))
    for i, (vertex, dy) in enumerate(moves.values()):
        disp[i, vertex, 1] = dy
    return FaceRig(neutral, np.array([[0, 1, 2], [0, 2, 3]]), tuple(moves), disp)


@pytest.mark.parametrize("phone", ["B", "M", "P"])
def test_a_closure_that_starts_the_utterance_still_closes(phone: str) -> None:
    rig = _lip_rig()
    for closure_s in (0.03, 0.06, 0.1):
        segs = [Seg("SIL", 0.0, 1.0), Seg(phone, 1.0, 1.0 + closure_s),
                Seg("AA", 1.0 + closure_s, 1.3), Seg("SIL", 1.3, 2.0)]  # fmt: skip
        values = finished_values(articulate(segs, 51))
        check = check_closures(values, segs, rig, upper=0, lower=1)
        assert check.recall == 1.0, (phone, closure_s, check.excess_mm, check.limit_mm)
        # ... and the breath before it did open the mouth
        assert _openness(values[20:24]).max() > _openness(finished_values(articulate(segs, 51, OFF))[20:24]).max() + 0.03  # fmt: skip


def test_voiced_is_the_normalisers_active_rule() -> None:
    features = np.zeros((3, FEATURE_DIM), np.float32)
    relative = features.reshape(3, 4, 41)
    relative[0, :, 40] = -2.0  # every sub-frame far below the peak
    relative[1, :, 40] = -2.0
    relative[1, 2, 40] = -0.5  # one sub-frame within 30 dB of it
    assert voiced(features).tolist() == [False, True, True]
    with pytest.raises(SpeechError, match=r"features must be \(T, 164\), got \(3, 160\)"):
        voiced(np.zeros((3, 160)))


def _speech_after_a_pause() -> np.ndarray:
    with resources.as_file(resources.files("facekit") / "data" / "speech_hello.wav") as path:
        hello = load_audio(path).samples
    noise = np.random.default_rng(0).normal(0, 1e-4, 16000).astype(np.float32)  # 1 s, -80 dBFS
    return np.concatenate([noise, hello, noise, hello])


def test_default_model_opens_before_onsets_and_nowhere_else() -> None:
    samples = _speech_after_a_pause()
    on = DefaultArticulator().articulation([samples])
    off = DefaultArticulator(pre_onset=None).articulation([samples])
    moved = np.flatnonzero(np.abs(on.values - off.values).max(axis=1) > 1e-9)
    assert len(moved) > 0
    # Only frames in the lead of an onset after a pause change, and only by opening.
    log_mel = MelFrontend(NUM_BANDS, LOG_FLOOR).features(Audio(samples, 16000))
    marked = pre_onset_frames(voiced(LiveNormaliser()(log_mel)), PreOnsetParams())
    assert set(moved.tolist()) <= set(np.flatnonzero(marked).tolist())
    assert np.all(_openness(on.values[moved]) > _openness(off.values[moved]))
    assert np.allclose(on.closure, off.closure)
    # The second "hello" follows 1 s of quiet noise: the mouth opens before it.
    second = (len(samples) // 2 + 16000) // 640
    assert marked[second - 4 : second + 8].any()
    assert np.any((moved >= second - 4) & (moved < second + 8)), "the model opens there"


@pytest.mark.parametrize("latency", ["default", "low"])
def test_default_model_stream_equals_offline_with_the_opening(latency: str) -> None:
    samples = _speech_after_a_pause()
    net = shipped_net(latency)
    raw, closure = DefaultArticulator(net).articulation([samples])
    expected = np.clip(close_lips(CausalSmoother(51, 25.0).process(raw), closure), 0, 1)
    ragged = np.cumsum(np.random.default_rng(1).integers(1, 900, len(samples) // 400))
    for cuts in (640, 317, 4000, ragged[ragged < len(samples)]):
        model = StreamingArticulator(DefaultArticulator(net))
        model.prepare()
        frames = []
        edges = np.arange(cuts, len(samples), cuts) if isinstance(cuts, int) else cuts
        for chunk in np.array_split(samples, edges):  # ragged: 1 to 900 samples each
            frames += model.feed(chunk)
        frames += model.finish()
        assert np.allclose([t for t, _ in frames], np.arange(len(raw)) / 25)
        assert np.allclose(np.stack([c for _, c in frames]), expected, atol=1e-6)
    # ... with the opening in it
    plain = DefaultArticulator(net, pre_onset=None).articulation([samples]).values
    assert not np.allclose(raw, plain, atol=1e-3)


@pytest.mark.parametrize("latency", ["default", "low"])
def test_a_pause_longer_than_the_networks_past_streams_exactly(latency: str) -> None:
    # NetFrames keeps the features of a whole shortest pause before the next frame, so the
    # onsets it reads from them are the offline ones even when the pause reaches further back
    # than the network's own past frames.
    net = shipped_net(latency)
    slow = PreOnsetParams(lead_s=0.04, pause_s=0.8)
    assert slow.pause_frames == 20 > net.past_frames
    samples = _speech_after_a_pause()  # pauses of 1 s: onsets after 25 quiet frames
    model = DefaultArticulator(net, pre_onset=slow)
    raw, closure = model.articulation([samples])
    plain = DefaultArticulator(net, pre_onset=None).articulation([samples]).values
    assert not np.allclose(raw, plain, atol=1e-3)  # the long pause opens the mouth
    expected = np.clip(close_lips(CausalSmoother(51, 25.0).process(raw), closure), 0, 1)
    ragged = np.cumsum(np.random.default_rng(2).integers(1, 900, len(samples) // 400))
    for edges in (np.arange(640, len(samples), 640), ragged[ragged < len(samples)]):
        stream = StreamingArticulator(model)
        frames = []
        for chunk in np.array_split(samples, edges):
            frames += stream.feed(chunk)
        frames += stream.finish()
        assert np.allclose(np.stack([c for _, c in frames]), expected, atol=1e-6)


def test_within_cuts_the_lead_to_the_future_a_stream_sees() -> None:
    p = PreOnsetParams()
    assert p.within(3) is p and p.within(5) is p
    one = p.within(1)
    assert one is not None and one.lead_frames == 1 and one.pause_s == p.pause_s
    assert p.within(0) is None
    with pytest.raises(SpeechError, match="frames of look-ahead must be >= 0, got -1"):
        p.within(-1)


def _without_future(net: ArticulationNet) -> ArticulationNet:
    """``net`` with every tap moved back so that it reads no future frame."""
    layers = tuple(
        ConvLayer(layer.weight, layer.bias, layer.offsets - layer.future) for layer in net.layers
    )
    return ArticulationNet(net.input_mean, net.input_std, layers, net.meta)


def test_the_lead_is_what_the_networks_stream_sees() -> None:
    low = shipped_net("low")
    model = DefaultArticulator(low)
    used = model.pre_onset_params
    assert model.pre_onset == "network"  # the field stays as given
    assert isinstance(used, PreOnsetParams)
    assert used.lead_frames == low.future_frames == 1
    assert used.pause_s == PreOnsetParams().pause_s
    assert StreamingArticulator(model).model.pre_onset_params == used
    assert DefaultArticulator().pre_onset_params == PreOnsetParams()  # default network: 3 frames
    for explicit in (PreOnsetParams(), PreOnsetParams(lead_s=0.08)):
        with pytest.raises(SpeechError, match=r"lead of \d frames .* sees 1 \(lead_s <= 0.04 s\)"):
            DefaultArticulator(low, pre_onset=explicit)
    # The lead is named by the plain string "network" (the default, NETWORK_LEAD).
    assert NETWORK_LEAD == "network" and DefaultArticulator(low).pre_onset == NETWORK_LEAD
    assert DefaultArticulator(low, pre_onset="network").pre_onset_params == used
    with pytest.raises(
        InvalidChoiceError, match=r"^unknown pre-onset opening 'wide'; valid choices: network$"
    ):
        DefaultArticulator(low, pre_onset="wide")  # type: ignore[arg-type]
    # A network that sees no future frame cannot open before an onset it has not heard.
    causal = _without_future(low)
    assert causal.future_frames == 0
    assert DefaultArticulator(causal).pre_onset_params is None
    assert StreamingArticulator(DefaultArticulator(causal)).lookahead_s == pytest.approx(0.0275)


def test_replacing_the_network_gives_that_networks_lead() -> None:
    low, default = shipped_net("low"), default_net()
    # The lead is resolved for the network in use, not frozen at construction.
    to_low = dataclasses.replace(DefaultArticulator(), net=low)
    assert to_low.pre_onset_params == PreOnsetParams().within(1)
    to_default = dataclasses.replace(DefaultArticulator(low), net=default)
    assert to_default.pre_onset_params == PreOnsetParams()  # 120 ms, not the low one's 40 ms
    assert to_default.frames().pre_onset == PreOnsetParams()


def test_a_pre_onset_of_another_type_is_refused() -> None:
    for bad in (3.0, 3, PreOnsetParams):
        with pytest.raises(SpeechError, match=r"pre_onset must be PreOnsetParams, 'network'"):
            DefaultArticulator(pre_onset=bad)  # type: ignore[arg-type]
    with pytest.raises(SpeechError, match=r"takes a DefaultArticulator .* got ArticulationNet"):
        StreamingArticulator(default_net())  # type: ignore[arg-type]


def test_a_lead_beyond_the_networks_future_is_refused() -> None:
    # Refused when the model is configured, before any frame (NetFrames takes the model's
    # resolved configuration only).
    with pytest.raises(
        SpeechError,
        match=r"a pre-onset lead of 4 frames needs as many future frames; the network sees 3 "
        r"\(lead_s <= 0.12 s\)",
    ):
        DefaultArticulator(default_net(), pre_onset=PreOnsetParams(lead_s=0.16))


def test_net_frames_use_the_models_resolved_configuration() -> None:
    low = shipped_net("low")
    frames = NetFrames(DefaultArticulator(low))
    assert frames.net is low and frames.cues is not None
    assert frames.pre_onset == PreOnsetParams().within(1)  # "network", resolved for low
    plain = NetFrames(DefaultArticulator(low, cues=None, pre_onset=None))
    assert plain.cues is None and plain.pre_onset is None
    explicit = PreOnsetParams(lead_s=0.04, pause_s=0.5)
    assert NetFrames(DefaultArticulator(low, pre_onset=explicit)).pre_onset is explicit
