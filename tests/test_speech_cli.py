"""facekit animate / facekit train end to end on small inputs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import soundfile

from facekit.cli import main
from facekit.coefficients import read_coefficients


def _wav(path: Path, seconds: float = 2.0, rate: int = 8000, channels: int = 1) -> Path:
    t = np.arange(int(seconds * rate)) / rate
    buzz = 0.3 * np.sin(2 * np.pi * 150 * t) * (np.mod(t, 0.4) < 0.2)
    data = np.repeat(buzz[:, None], channels, axis=1) if channels > 1 else buzz
    soundfile.write(path, data, rate)
    return path


def test_animate_default_csv_and_livelink(tmp_path: Path) -> None:
    wav = _wav(tmp_path / "phone.wav")  # 8 kHz telephone audio
    assert main(["animate", str(wav), "-o", str(tmp_path / "out.csv")]) == 0
    seq = read_coefficients(tmp_path / "out.csv")
    assert seq.values.shape == (50, 51)
    stereo = _wav(tmp_path / "stereo.wav", rate=48000, channels=2)
    assert (
        main(["animate", str(stereo), "-o", str(tmp_path / "ll.csv"), "--format", "livelink"]) == 0
    )
    assert read_coefficients(tmp_path / "ll.csv").values.shape[1] == 51


def test_animate_clipping_and_silence(tmp_path: Path) -> None:
    t = np.arange(16000) / 16000
    soundfile.write(tmp_path / "clip.wav", np.clip(5 * np.sin(2 * np.pi * 200 * t), -1, 1), 16000)
    soundfile.write(tmp_path / "silence.wav", np.zeros(16000), 16000)
    for name in ("clip", "silence"):
        assert (
            main(["animate", str(tmp_path / f"{name}.wav"), "-o", str(tmp_path / f"{name}.csv")])
            == 0
        )
        values = read_coefficients(tmp_path / f"{name}.csv").values
        assert np.all(np.isfinite(values)) and np.all((values >= 0) & (values <= 1))


def test_animate_errors_are_clean(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "empty.wav").write_bytes(b"")
    assert main(["animate", str(tmp_path / "empty.wav"), "-o", str(tmp_path / "o.csv")]) == 1
    assert "error" in capsys.readouterr().err
    wav = _wav(tmp_path / "a.wav")
    assert main(["animate", str(wav), "-o", str(tmp_path / "o.csv"), "--model", "missing.pt"]) == 1
    assert main(["animate", str(wav)]) == 1
    (tmp_path / "taken").mkdir()
    assert main(["animate", str(wav), "-o", str(tmp_path / "taken")]) == 1  # a folder
    # a missing folder is made (facekit.atomic's rule)
    assert main(["animate", str(wav), "-o", str(tmp_path / "nodir" / "o.csv")]) == 0
    before = wav.read_bytes()
    capsys.readouterr()
    assert main(["animate", str(wav), "-o", str(wav)]) == 1  # the output would be the input
    assert "is also an input" in capsys.readouterr().err and wav.read_bytes() == before


def test_animate_phoneme_timings(tmp_path: Path) -> None:
    timings = tmp_path / "t.json"
    timings.write_text(json.dumps([{"phoneme": "AA", "start": 0.0, "end": 0.3},
                                   {"phoneme": "M", "start": 0.3, "end": 0.4}]))  # fmt: skip
    assert main(["animate", "--phonemes", str(timings), "-o", str(tmp_path / "t.csv")]) == 0
    assert read_coefficients(tmp_path / "t.csv").num_frames >= 10


def test_stream_file_unpaced(tmp_path: Path) -> None:
    wav = _wav(tmp_path / "s.wav", rate=16000)
    out = tmp_path / "s.csv"
    assert main(["animate", "--stream", "--input", str(wav), "--no-pacing", "-o", str(out)]) == 0
    assert read_coefficients(out).num_frames == 50


def test_train_cli_pairs(tmp_path: Path) -> None:
    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.coefficients import CoefficientSequence, write_coefficients

    data = tmp_path / "data"
    data.mkdir()
    for i in range(2):
        _wav(data / f"c{i}.wav", rate=16000)
        values = np.zeros((50, 51))
        values[:, BLENDSHAPE_NAMES.index("jawOpen")] = np.linspace(0, 1, 50)
        write_coefficients(data / f"c{i}.take.csv", CoefficientSequence.from_rate(values, 25.0))
    run = tmp_path / "runs" / "x"
    assert main(["train", str(data), "-o", str(run), "--frontend", "mel", "--epochs", "1"]) == 0
    assert (run / "best.pt").exists() and (run / "config.json").exists()
    assert (
        main(
            [
                "animate",
                str(data / "c0.wav"),
                "-o",
                str(tmp_path / "c.csv"),
                "--model",
                str(run / "best.pt"),
            ]
        )
        == 0
    )


def test_stream_to_missing_robot_is_a_clean_error(tmp_path: Path) -> None:
    wav = _wav(tmp_path / "s.wav", rate=16000)
    code = main(["animate", "--stream", "--input", str(wav), "--robot", str(tmp_path / "nope")])
    assert code == 1


def test_stream_drives_the_default_robot_in_simulation(tmp_path: Path) -> None:
    design = Path(__file__).resolve().parents[1] / "designs" / "default"
    if not (design / "robot.yaml").exists():
        pytest.skip("designs/default not present")
    wav = _wav(tmp_path / "s.wav", seconds=1.0, rate=16000)
    out = tmp_path / "robot.csv"
    assert (
        main(["animate", "--stream", "--input", str(wav), "--robot", str(design), "-o", str(out)])
        == 0
    )
    assert read_coefficients(out).num_frames == 25


def test_animate_latency_low_offline_equals_its_stream(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from facekit.coefficients.smoothing import CausalSmoother
    from facekit.speech.articulation_net import shipped_net
    from facekit.speech.default_model import DefaultArticulator, close_lips

    wav = _wav(tmp_path / "s.wav", seconds=3.0, rate=16000)
    samples = soundfile.read(wav, dtype="float32")[0]
    model = DefaultArticulator(shipped_net("low"))
    off, stream = tmp_path / "off.csv", tmp_path / "stream.csv"
    assert main(["animate", str(wav), "-o", str(off), "--latency", "low", "--smoothing", "none",
                 "--behaviour", "none"]) == 0  # fmt: skip
    assert np.allclose(read_coefficients(off).values, model.animate([samples], "none"), atol=1e-5)
    capsys.readouterr()
    assert main(["animate", "--stream", "--input", str(wav), "--no-pacing", "--latency", "low",
                 "-o", str(stream), "--behaviour", "none"]) == 0  # fmt: skip
    assert "(look-ahead 68 ms)" in capsys.readouterr().out
    raw, closure = model.articulation([samples])
    expected = np.clip(close_lips(CausalSmoother(51, 25.0).process(raw), closure), 0, 1)
    assert np.allclose(read_coefficients(stream).values, expected, atol=1e-5)
    # The default network's offline frames differ: the option chose the network.
    default = tmp_path / "default.csv"
    assert main(["animate", str(wav), "-o", str(default), "--smoothing", "none",
                 "--behaviour", "none"]) == 0  # fmt: skip
    assert not np.allclose(read_coefficients(default).values, read_coefficients(off).values)


def test_animate_latency_errors_list_the_valid_ones(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = _wav(tmp_path / "s.wav", rate=16000)
    out = str(tmp_path / "o.csv")
    for command in (["animate", str(wav), "-o", out, "--latency", "fast"],
                    ["animate", "--stream", "--input", str(wav), "--no-pacing", "--latency", ""]):  # fmt: skip
        assert main(command) == 1
        assert "unknown latency" in (err := capsys.readouterr().err)
        assert "valid choices: default, low" in err
    assert main(["animate", str(wav), "-o", out, "--latency", "low", "--model", "x.pt"]) == 1
    assert "chooses the default model's network" in capsys.readouterr().err
    assert main(["animate", "--stream", "--input", str(wav), "--no-pacing", "--latency", "low",
                 "--lookahead-ms", "50"]) == 1  # fmt: skip
    assert "needs 67.5 ms of look-ahead" in capsys.readouterr().err
    assert main(["animate", str(wav), "-o", out, "--latency", "low", "--text", "hi"]) == 1
    assert "--latency apply to audio analysis without a transcript" in capsys.readouterr().err
    timings = tmp_path / "t.json"
    timings.write_text(json.dumps([{"phoneme": "AA", "start": 0.0, "end": 0.3}]))
    assert main(["animate", "--phonemes", str(timings), "-o", out, "--latency", "low"]) == 1
    assert "--phonemes drives the articulator" in capsys.readouterr().err
    assert not Path(out).exists()


def test_animate_text_alignment_errors_are_clean(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = _wav(tmp_path / "a.wav", rate=16000)
    out = str(tmp_path / "o.csv")
    assert main(["animate", str(wav), "--text", "  ", "-o", out]) == 1
    assert "no words" in capsys.readouterr().err
    silence = tmp_path / "silence.wav"
    soundfile.write(silence, np.zeros(16000), 16000)
    assert main(["animate", str(silence), "--text", "hello world", "-o", out]) == 1
    assert "silent" in capsys.readouterr().err
    text = tmp_path / "t.txt"
    text.write_text("hello")
    for extra in (["--text", "hello", "--text-file", str(text)], ["--text", "hi", "--stream"],
                  ["--text-file", str(tmp_path / "missing.txt")], ["--pronounce", "a=AH"],
                  ["--text", "hi", "--model", "x.pt"]):  # fmt: skip
        assert main(["animate", str(wav), "-o", out, *extra]) == 1
    assert main(["animate", "--text", "hello", "-o", out]) == 1
    assert not Path(out).exists()


def test_animate_text_that_cannot_be_aligned_falls_back_and_says_so(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # White noise holds none of the transcript's words: the output is the acoustic default
    # model's, with a warning, not an error and not word salad.
    noise = tmp_path / "noise.wav"
    soundfile.write(noise, np.random.default_rng(0).standard_normal(16000) * 0.1, 16000)
    out = tmp_path / "o.csv"
    text = ["--text", "hello zorblax world this is a long sentence", "-o", str(out)]
    assert main(["animate", str(noise), *text, "--behaviour", "none"]) == 0
    printed = capsys.readouterr().out
    assert "could not align" in printed and "acoustic default model instead" in printed
    assert read_coefficients(out).num_frames == 25


def test_animate_text_file_on_real_speech(tmp_path: Path, speech_dir: Path) -> None:
    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.speech.audio import load_audio

    clip = tmp_path / "clip.wav"
    soundfile.write(clip, load_audio(speech_dir / "jobs_speech_1.wav").samples[: 16000 * 7], 16000)
    text = tmp_path / "clip.txt"
    text.write_text(
        "I'm convinced that the only thing that kept me going was that I loved what I did. "
        "You've got to find what you love."
    )
    out = tmp_path / "aligned.csv"
    # --behaviour none: the articulator's own output (the behaviour layer hears the audio on
    # one path and only the coefficients on the other, so its blinks differ)
    plain = ["--behaviour", "none"]
    assert main(["animate", str(clip), "--text-file", str(text), "-o", str(out), *plain]) == 0
    values = read_coefficients(out).values
    assert values.shape == (175, 51)
    jaw = values[:, BLENDSHAPE_NAMES.index("jawOpen")]
    assert jaw[:10].max() < jaw.max() - 0.1  # the leading pause is still, the speech moves
    # One path: the CLI writes what the library's --text pipeline gives ...
    from facekit.speech.alignment import alignment_coefficients, animate_transcript
    from facekit.speech.phoneme_timings import finished_values, timings_coefficients

    result = animate_transcript(load_audio(clip), text.read_text())
    assert result.alignment is not None
    assert np.allclose(result.values, values, atol=1e-6)
    # ... and the aligned phones written as TTS timings go through --phonemes' articulator:
    # the same raw frames (that output runs 0.3 s past the last phone).
    alignment = result.alignment
    timings = tmp_path / "aligned.json"
    timings.write_text(json.dumps([p._asdict() for p in alignment.phones]))
    assert main(["animate", "--phonemes", str(timings), "-o", str(tmp_path / "p.csv"), *plain]) == 0
    via_timings = read_coefficients(tmp_path / "p.csv").values
    raw = timings_coefficients(alignment.phones)
    assert np.allclose(via_timings, finished_values(raw), atol=1e-6)
    assert np.allclose(raw[:175], alignment_coefficients(alignment), atol=1e-12)


def test_stream_a_checkpoint(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import torch

    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.speech.checkpoint import SpeechCheckpoint, save_checkpoint
    from facekit.speech.frontends import build_frontend
    from facekit.speech.network import ArticulationNetwork, NetworkConfig

    torch.manual_seed(0)
    mel = build_frontend("mel", n_mels=8)
    network = ArticulationNetwork(NetworkConfig(feature_dim=mel.dim)).eval()
    ckpt = save_checkpoint(
        tmp_path / "m.pt", SpeechCheckpoint(network, mel.config(), ["x"], list(BLENDSHAPE_NAMES))
    )
    wav = _wav(tmp_path / "s.wav", rate=16000)
    out = tmp_path / "s.csv"
    base = ["animate", "--stream", "--input", str(wav), "--no-pacing", "--model", str(ckpt)]
    assert main([*base, "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "look-ahead 147.5 ms, the whole network window" in printed
    values = read_coefficients(out).values
    assert values.shape == (50, 51) and np.all((values >= 0) & (values <= 1))
    assert main([*base, "--lookahead-ms", "110"]) == 0
    assert "look-ahead 107.5 ms, network window cut short" in capsys.readouterr().out
    assert main([*base, "--lookahead-ms", "10"]) == 1
    assert "27.5 ms" in capsys.readouterr().err
    assert main([*base, "--style", "3"]) == 1


def _pair_folder(folder: Path, frames: tuple[int, ...] = (50, 50)) -> Path:
    from facekit.arkit import BLENDSHAPE_NAMES
    from facekit.coefficients import CoefficientSequence, write_coefficients

    folder.mkdir()
    for i, count in enumerate(frames):
        _wav(folder / f"c{i}.wav", rate=16000)  # 2 s: 50 frames
        values = np.zeros((count, 51))
        values[:, BLENDSHAPE_NAMES.index("jawOpen")] = np.linspace(0, 1, count)
        write_coefficients(folder / f"c{i}.take.csv", CoefficientSequence.from_rate(values, 25.0))
    return folder


def test_train_run_folder_validation_and_animate_the_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = _pair_folder(tmp_path / "data")
    run = tmp_path / "runs" / "x"
    assert main(["train", str(data), "-o", str(run), "--frontend", "mel", "--epochs", "1"]) == 0
    out = capsys.readouterr().out
    assert "validation: held-out time spans: the last 10% of 2 of 2 sequences" in out
    assert "'val'" in out
    # The run folder itself is a model: its best checkpoint.
    assert main(["animate", str(data / "c0.wav"), "-o", str(tmp_path / "c.csv"), "--model",
                 str(run)]) == 0  # fmt: skip
    assert read_coefficients(tmp_path / "c.csv").values.shape == (50, 51)


def test_train_bad_device_output_and_data_leave_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = _pair_folder(tmp_path / "data")
    run = tmp_path / "run"
    argv = ["train", str(data), "-o", str(run), "--frontend", "mel", "--epochs", "1"]
    assert main([*argv, "--device", "bogus"]) == 1
    err = capsys.readouterr().err
    assert "unknown training device 'bogus'; valid on this machine: auto, cpu" in err
    assert "Traceback" not in err and not run.exists()
    assert main(["train", str(data), "-o", str(data / "run"), "--frontend", "mel"]) == 1
    assert "is inside the input folder" in capsys.readouterr().err
    # The second pair's motion is 5 s for 2 s of audio: the run fails after caching c0's
    # features, and leaves no run folder and no features/*.npy behind.
    bad = _pair_folder(tmp_path / "bad", frames=(50, 125))
    assert main(["train", str(bad), "-o", str(run), "--frontend", "mel", "--epochs", "1"]) == 1
    assert "they do not cover the same time" in capsys.readouterr().err
    assert not run.exists()
    assert main([*argv, "--style", "x"]) == 1
    assert "--style chooses the style of an --init checkpoint" in capsys.readouterr().err


def test_animate_stream_options_need_stream(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = _wav(tmp_path / "s.wav", rate=16000)
    out = tmp_path / "o.csv"
    offline = ["animate", str(wav), "-o", str(out)]
    for extra in (["--lookahead-ms", "50"], ["--no-pacing"], ["--input", str(wav)]):
        assert main([*offline, *extra]) == 1
        assert f"{extra[0]} applies to streaming: it needs --stream" in capsys.readouterr().err
    timings = tmp_path / "t.json"
    timings.write_text(json.dumps([{"phoneme": "AA", "start": 0.0, "end": 0.3}]))
    stream = ["animate", "--stream", "--input", str(wav), "--no-pacing", "-o", str(out)]
    assert main([*stream, "--phonemes", str(timings)]) == 1
    assert "--phonemes drives the articulator from timed phones offline" in capsys.readouterr().err
    for budget in ("nan", "inf", "0", "-5"):
        assert main([*stream, "--lookahead-ms", budget]) == 1
        assert "look-ahead budget must be a finite number of ms > 0" in capsys.readouterr().err
    assert main(["animate", "--stream", "--input", "mic", "--no-pacing"]) == 1
    assert "--no-pacing streams a file" in capsys.readouterr().err
    assert not out.exists()


def test_stream_without_pacing_measures_no_latency(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = _wav(tmp_path / "s.wav", rate=16000)
    assert main(["animate", "--stream", "--input", str(wav), "--no-pacing"]) == 0
    printed = capsys.readouterr().out
    assert "streamed 50 frames; latency not measured without pacing (look-ahead 148 ms)" in printed
    assert "median" not in printed


def test_animate_phonemes_with_audio_uses_it_for_the_prosody(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``animate AUDIO --phonemes P`` ignored AUDIO silently: the file is now the behaviour's
    prosody (as with --text), checked first, and refused where nothing would use it."""
    timings = tmp_path / "t.json"
    timings.write_text(json.dumps([{"phoneme": "AA", "start": 0.1, "end": 0.5}]))
    wav = _wav(tmp_path / "s.wav", rate=16000)
    out = tmp_path / "t.csv"
    assert main(["animate", str(wav), "--phonemes", str(timings), "-o", str(out)]) == 0
    assert f"the behaviour's prosody follows {wav}" in capsys.readouterr().out
    assert read_coefficients(out).head_pose is not None
    out.unlink()
    command = ["animate", str(wav), "--phonemes", str(timings), "-o", str(out)]
    assert main([*command, "--behaviour", "none"]) == 1
    err = capsys.readouterr().err
    assert f"with --behaviour none nothing uses the speech file {wav}; drop it" in err
    assert main(["animate", str(tmp_path / "gone.wav"), "--phonemes", str(timings), "-o",
                 str(out)]) == 1  # fmt: skip
    assert "gone.wav does not exist" in capsys.readouterr().err and not out.exists()


def test_animate_phonemes_with_audio_builds_the_behaviour_once(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The behaviour layer (and with --robot its spec) was built twice, and --behaviour none
    was refused only after the audio had been decoded and checked."""
    import facekit.cli.animate as animate
    import facekit.speech.audio as audio_module

    timings = tmp_path / "t.json"
    timings.write_text(json.dumps([{"phoneme": "AA", "start": 0.1, "end": 0.5}]))
    wav = _wav(tmp_path / "s.wav", rate=16000)
    built, checked = [], []
    build, check = animate.behaviour_from_args, audio_module.check_audio_file

    def counting_build(*args: object, **kwargs: object) -> object:
        built.append(1)
        return build(*args, **kwargs)  # type: ignore[arg-type]

    def counting_check(*args: object, **kwargs: object) -> object:
        checked.append(1)
        return check(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(animate, "behaviour_from_args", counting_build)
    monkeypatch.setattr(audio_module, "check_audio_file", counting_check)
    out = tmp_path / "t.csv"
    command = ["animate", str(wav), "--phonemes", str(timings), "-o", str(out)]
    assert main(command) == 0 and len(built) == 1 and len(checked) == 1
    assert read_coefficients(out).head_pose is not None
    out.unlink()
    built.clear()
    checked.clear()
    assert main([*command, "--behaviour", "none"]) == 1
    assert "nothing uses the speech file" in capsys.readouterr().err
    assert checked == [] and len(built) == 1 and not out.exists()
