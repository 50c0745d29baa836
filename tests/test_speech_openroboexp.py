"""The paper's released model: the reference pair, the release layout, the XLSR path."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile
import torch
from speech_release import release_network as _release_network
from speech_release import release_state as _release_state
from speech_release import save_release as _save_release
from speech_release import tiny_wav2vec2 as _tiny_wav2vec2

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.cli import main
from facekit.coefficients import read_coefficients
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.frontends import build_frontend
from facekit.speech.inference import NetworkAnimator, animate_file, load_animator
from facekit.speech.openroboexp import (
    RELEASE_OUTPUT_NAMES,
    RELEASE_STYLES,
    convert_state_dict,
    load_openroboexp,
    release_lowpass,
    release_style,
    run_release,
    smooth,
)

#: Column of each ARKit name in the release's output order.
RELEASE_COLUMNS = [RELEASE_OUTPUT_NAMES.index(n) for n in BLENDSHAPE_NAMES]


@pytest.fixture(scope="module")
def release_dir(shared_data: Path) -> Path:
    folder = shared_data / "openroboexp"
    if not (folder / "best.pth").is_file() or not (folder / "reference_io.npz").is_file():
        pytest.skip(f"the OpenRoboExp release files are not at {folder}")
    return folder


class _Payload:
    """A pickled Python object, which weights_only=True refuses."""


def test_reference_pair_reproduced_for_every_style(release_dir: Path) -> None:
    reference = np.load(release_dir / "reference_io.npz")
    assert tuple(reference["subjects"]) == RELEASE_STYLES
    assert tuple(reference["output_names"]) == RELEASE_OUTPUT_NAMES
    checkpoint = load_openroboexp(release_dir / "best.pth")
    assert checkpoint.style_names == list(RELEASE_STYLES)
    assert checkpoint.training["release_epoch"] == 197
    for index, style in enumerate(RELEASE_STYLES):
        raw = run_release(checkpoint, reference["logits"], style)
        assert raw.shape == (120, 51)
        np.testing.assert_allclose(raw, reference["raw"][index][:, RELEASE_COLUMNS], atol=1e-5)
    filtered = release_lowpass(run_release(checkpoint, reference["logits"], 0))
    np.testing.assert_allclose(filtered, reference["filtered"][:, RELEASE_COLUMNS], atol=1e-5)
    assert filtered.min() < 0  # the causal filter overshoots, as the release's does


def test_reference_pair_through_the_chunked_animator(release_dir: Path) -> None:
    reference = np.load(release_dir / "reference_io.npz")
    animator = NetworkAnimator(load_openroboexp(release_dir / "best.pth"), _NoFrontend(), 4)
    chunks = [reference["logits"][i : i + 37] for i in range(0, 120, 37)]
    raw = np.concatenate(list(animator.raw_frames(chunks)))
    np.testing.assert_allclose(raw, reference["raw"][4][:, RELEASE_COLUMNS], atol=1e-5)


class _NoFrontend:
    name = "wav2vec2"
    dim = 392


def test_release_layout_is_mapped_to_arkit_order(tmp_path: Path) -> None:
    net = _release_network()
    path = _save_release(tmp_path / "best.pth", _release_state(net))
    checkpoint = load_openroboexp(path)
    logits = np.random.default_rng(0).standard_normal((60, 392)).astype(np.float32) * 3
    with torch.no_grad():
        theirs = net.forward_sequence(torch.from_numpy(logits), 7).numpy()
    ours = run_release(checkpoint, logits, "FaceTalk_170904_03276_TA")  # style 7
    np.testing.assert_allclose(ours, theirs[:, RELEASE_COLUMNS], atol=1e-6)
    jaw = BLENDSHAPE_NAMES.index("jawOpen")
    assert np.allclose(ours[:, jaw], theirs[:, RELEASE_OUTPUT_NAMES.index("jawOpen")])


def test_bad_release_checkpoints(tmp_path: Path) -> None:
    state = _release_state(_release_network())
    missing = dict(state)
    del missing["window_speech_encoder.fc_subj.0.bias"]
    with pytest.raises(SpeechError, match=r"missing key window_speech_encoder\.fc_subj\.0\.bias"):
        load_openroboexp(_save_release(tmp_path / "missing.pth", missing))
    window4 = _release_state(_release_network(window=4))
    with pytest.raises(SpeechError, match="window of 4 frames; the OpenRoboExp release has 3"):
        load_openroboexp(_save_release(tmp_path / "k4.pth", window4))
    wide = dict(state)
    wide["window_speech_encoder.fc_speech.0.weight"] = torch.zeros(64, 32)
    with pytest.raises(SpeechError, match=r"shape \(64, 32\), the release's is \(64, 392\)"):
        load_openroboexp(_save_release(tmp_path / "wide.pth", wide))
    nan = dict(state)
    nan["window_speech_encoder.fc1.0.bias"] = torch.full((128,), float("nan"))
    with pytest.raises(SpeechError, match="NaN or infinite"):
        load_openroboexp(_save_release(tmp_path / "nan.pth", nan))
    torch.save({"weights": state}, tmp_path / "other.pth")
    with pytest.raises(SpeechError, match="expected a dict with 'epoch' and 'state_dict'"):
        load_openroboexp(tmp_path / "other.pth")
    with pytest.raises(SpeechError, match="'state_dict' is a list"):
        convert_state_dict([1, 2])  # type: ignore[arg-type]
    with pytest.raises(SpeechError, match=r"OpenRoboExp release checkpoint .* does not exist"):
        load_openroboexp(tmp_path / "absent.pth")
    torch.save({"epoch": 1, "state_dict": _Payload()}, tmp_path / "pickle.pth")
    with pytest.raises(SpeechError, match="weights_only=True and never runs code") as caught:
        load_openroboexp(tmp_path / "pickle.pth")
    assert "weights_only=False" not in str(caught.value)
    assert "trusted source" not in str(caught.value)
    with pytest.raises(SpeechError, match="use --model openroboexp:PATH"):
        load_animator(str(_save_release(tmp_path / "release.pth", state)))


def test_style_names_and_smoothing_choices() -> None:
    assert release_style(None) == 0
    assert release_style("FaceTalk_170915_00223_TA") == 11 and release_style("3") == 3
    for bad in ("FaceTalk_nobody", 12, "-1"):
        with pytest.raises(SpeechError, match="the release has 12: 0=FaceTalk_170725_00137_TA"):
            release_style(bad)
    values = np.ones((40, 2))
    assert np.allclose(smooth(values, "none", 25.0), values)
    assert np.allclose(smooth(values, "zero-phase", 25.0), values)
    assert release_lowpass(values)[0, 0] < 0.1  # the release's filter starts from rest
    with pytest.raises(InvalidChoiceError, match="valid choices: release, zero-phase, none"):
        smooth(values, "causal", 25.0)
    with pytest.raises(SpeechError, match="frame rate above 13"):
        release_lowpass(values, 10.0)


def _wav(path: Path, seconds: float = 3.0, rate: int = 22050) -> Path:
    t = np.arange(int(seconds * rate)) / rate
    soundfile.write(path, 0.3 * np.sin(2 * np.pi * 180 * t) * (np.mod(t, 0.3) < 0.15), rate)
    return path


def test_animate_release_with_a_local_xlsr_model(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from facekit.speech.audio import load_audio

    w2v = _tiny_wav2vec2(tmp_path / "xlsr")
    release = _save_release(tmp_path / "best.pth", _release_state(_release_network()))
    wav = _wav(tmp_path / "speech.wav")
    out = tmp_path / "out.csv"
    style = "FaceTalk_170809_00138_TA"
    argv = ["animate", str(wav), "--model", f"openroboexp:{release}", "--wav2vec2-model",
            str(w2v), "--style", style, "--behaviour", "none", "-o", str(out)]  # fmt: skip
    assert main(argv) == 0
    assert "the OpenRoboExp release's causal 5th-order 6.5 Hz" in capsys.readouterr().out
    written = read_coefficients(out).values
    assert written.shape == (75, 51)
    # The same by hand: every second logit frame -> network -> causal filter -> [0, 1].
    frontend = build_frontend("wav2vec2", model=str(w2v), frames="every_second")
    values, _ = frontend.logits(load_audio(wav).samples)  # type: ignore[attr-defined]
    features = frontend.features(load_audio(wav))
    np.testing.assert_array_equal(features, values[::2][:75])
    expected = np.clip(
        release_lowpass(run_release(load_openroboexp(release), features, style)), 0, 1
    )
    np.testing.assert_allclose(written, expected, atol=1e-6)
    # facekit's zero-phase filter instead, stated.
    assert main([*argv[:-1], str(tmp_path / "zp.csv"), "--smoothing", "zero-phase"]) == 0
    # (--behaviour none: the network's own frames, without blinks, gaze and head motion)
    assert "zero-phase 5th-order 7 Hz" in capsys.readouterr().out
    animator = load_animator(f"openroboexp:{release}", style, wav2vec2_model=str(w2v))
    assert isinstance(animator, NetworkAnimator) and animator.style == 3
    zero_phase = animate_file(wav, animator=animator, smoothing="zero-phase").values
    np.testing.assert_allclose(read_coefficients(tmp_path / "zp.csv").values, zero_phase, atol=1e-9)


def test_release_refuses_wrong_xlsr_models_and_styles(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    release = _save_release(tmp_path / "best.pth", _release_state(_release_network()))
    model = f"openroboexp:{release}"
    small = _tiny_wav2vec2(tmp_path / "vocab12", vocab=12)
    with pytest.raises(SpeechError, match="CTC vocabulary of 12 symbols; 392 are needed"):
        load_animator(model, wav2vec2_model=str(small))
    headless = _tiny_wav2vec2(tmp_path / "headless", ctc=False)
    with pytest.raises(SpeechError, match=r"has no CTC head .*Wav2Vec2Model"):
        load_animator(model, wav2vec2_model=str(headless))
    (tmp_path / "empty").mkdir()
    with pytest.raises(SpeechError, match="cannot load wav2vec2 local folder"):
        load_animator(model, wav2vec2_model=str(tmp_path / "empty"))
    with pytest.raises(SpeechError, match="offline"):
        load_animator(model, wav2vec2_model="nobody/no-such-xlsr-model")
    with pytest.raises(SpeechError, match="unknown OpenRoboExp speaking style 'alice'"):
        load_animator(model, "alice", wav2vec2_model=str(small))
    with pytest.raises(SpeechError, match="give the release checkpoint's path"):
        load_animator("openroboexp:")
    wav = _wav(tmp_path / "a.wav")
    argv = ["animate", str(wav), "-o", str(tmp_path / "o.csv"), "--model", model]
    assert main([*argv, "--style", "bob"]) == 1
    err = capsys.readouterr().err
    assert "error: unknown OpenRoboExp speaking style 'bob'" in err
    assert "11=FaceTalk_170915_00223_TA" in err
    assert main([*argv, "--stream", "--smoothing", "release"]) == 1
    assert "--smoothing applies to animating a speech file offline" in capsys.readouterr().err


def test_train_fine_tunes_the_release(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from facekit.coefficients import CoefficientSequence, write_coefficients
    from facekit.speech.checkpoint import load_checkpoint

    w2v = _tiny_wav2vec2(tmp_path / "xlsr")
    net = _release_network()
    release = _save_release(tmp_path / "best.pth", _release_state(net))
    data = tmp_path / "data"
    data.mkdir()
    _wav(data / "talk.wav", seconds=4.0)
    values = np.zeros((100, 51))
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = 0.5 + 0.5 * np.sin(np.arange(100) / 3)
    write_coefficients(data / "talk.take.csv", CoefficientSequence.from_rate(values, 25.0))
    run = tmp_path / "run"
    argv = ["train", str(data), "-o", str(run), "--init", f"openroboexp:{release}",
            "--wav2vec2-model", str(w2v), "--epochs", "1", "--lr", "1e-9"]  # fmt: skip
    assert main([*argv, "--style", "nobody"]) == 1
    assert "unknown speaking style 'nobody'; valid choices: FaceTalk_170725_00137_TA" in (
        capsys.readouterr().err
    )
    assert main([*argv, "--frontend", "mel"]) == 1
    assert "was trained on the wav2vec2 front-end" in capsys.readouterr().err
    assert main([*argv, "--style", "FaceTalk_170811_03275_TA"]) == 0
    out = capsys.readouterr().out
    assert "fine-tuning openroboexp:" in out and "validation: held-out time spans" in out
    tuned = load_checkpoint(run)
    assert tuned.style_names == list(RELEASE_STYLES)
    assert tuned.frontend == {"name": "wav2vec2", "model": str(w2v), "frames": "every_second",
                              "vocab_size": 392}  # fmt: skip
    start = load_openroboexp(release).network.state_dict()
    for key, value in tuned.network.state_dict().items():
        if key.endswith("weight") and value.dim() == 2:  # FC layers: lr 1e-9, barely moved
            assert torch.allclose(value, start[key], atol=1e-6), key
    assert main(["animate", str(data / "talk.wav"), "--model", str(run), "--style", "5",
                 "-o", str(tmp_path / "tuned.csv")]) == 0  # fmt: skip
    assert read_coefficients(tmp_path / "tuned.csv").values.shape == (100, 51)
