"""Checkpoint loading: every malformed field a SpeechError naming it; run folders."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import torch
from file_damage import damage_file

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import SpeechError
from facekit.speech.checkpoint import (
    SpeechCheckpoint,
    load_checkpoint,
    resolve_checkpoint_path,
    save_checkpoint,
    torch_load,
)
from facekit.speech.network import ArticulationNetwork, NetworkConfig


def _data() -> dict[str, Any]:
    torch.manual_seed(0)
    net = ArticulationNetwork(NetworkConfig(feature_dim=6, num_styles=2))
    checkpoint = SpeechCheckpoint(
        net.eval(), {"name": "mel", "n_mels": 6}, ["a", "b"], list(BLENDSHAPE_NAMES),
        torch.zeros(6), torch.ones(6),
    )  # fmt: skip
    return checkpoint.to_dict()


def _save(tmp_path: Path, name: str, **changes: Any) -> Path:
    data = _data()
    for key, value in changes.items():
        if value is KeyError:
            del data[key]
        else:
            data[key] = value
    torch.save(data, tmp_path / name)
    return tmp_path / name


def test_a_good_checkpoint_loads(tmp_path: Path) -> None:
    checkpoint = load_checkpoint(_save(tmp_path, "good.pt"))
    assert checkpoint.style_names == ["a", "b"] and checkpoint.rate_hz == 25.0
    assert checkpoint.feature_mean is not None and tuple(checkpoint.feature_mean.shape) == (6,)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"frontend": "mel"}, r"'frontend' must be a dict with the front-end's 'name'"),
        ({"frontend": {"n_mels": 6}}, r"'frontend' must be a dict with the front-end's 'name'"),
        ({"feature_mean": torch.zeros(5)}, r"'feature_mean' has shape \(5,\).*must be \(6,\)"),
        ({"feature_std": torch.zeros(6)}, r"'feature_std' holds NaN, infinite or .*non-positive"),
        ({"feature_mean": [0.0] * 6}, r"'feature_mean' must be a float tensor of shape \(6,\)"),
        ({"blendshape_names": 51}, r"'blendshape_names' must be a list of 51 names, got 51"),
        ({"blendshape_names": KeyError}, r"'blendshape_names' is missing"),
        ({"blendshape_names": "jawOpen"}, r"'blendshape_names' must be a list of 51 names"),
        ({"blendshape_names": [1] * 51}, r"'blendshape_names' must hold names"),
        ({"blendshape_names": ["jawOpen"]}, r"1 blendshape names in 'blendshape_names' for 51"),
        ({"style_names": ["a"]}, r"1 style names in 'style_names' for 2 network style names"),
        ({"rate_hz": "25"}, r"'rate_hz' must be a number, got '25'"),
        ({"rate_hz": KeyError}, r"'rate_hz' must be a number, got None"),
        ({"rate_hz": 30.0}, r"trained at 30.0 Hz; facekit front-ends run at 25.0 Hz"),
        ({"version": "1"}, r"'version' must be a number, got '1'"),
        ({"version": 1.5}, r"'version' must be a whole number, got 1.5"),
        ({"version": 9}, r"checkpoint version 9; this facekit reads <= 1"),
        ({"window": 4}, r"'window' 4 differs from the network's 8"),
        ({"network": "big"}, r"'network' must be a dict of the network's shape"),
        ({"network": {"feature_dim": 7, "num_styles": 2}}, r"network weights do not match"),
        ({"training": [1]}, r"'training' must be a dict, got list"),
        ({"format": "other"}, r"not a facekit speech checkpoint \(format tag missing\)"),
    ],
)
def test_malformed_fields_are_speech_errors(
    tmp_path: Path, changes: dict[str, Any], message: str
) -> None:
    with pytest.raises(SpeechError, match=message):
        load_checkpoint(_save(tmp_path, "bad.pt", **changes))


class _Code:
    """A pickled object that weights_only=True refuses to build."""


def test_unsafe_and_corrupt_files_never_pass_on_torchs_advice(tmp_path: Path) -> None:
    torch.save({"format": "facekit-speech-checkpoint", "payload": _Code()}, tmp_path / "code.pt")
    with pytest.raises(SpeechError, match="holds Python objects other than tensors") as caught:
        load_checkpoint(tmp_path / "code.pt")
    assert "weights_only=False" not in str(caught.value) and "will likely succeed" not in str(
        caught.value
    )
    (tmp_path / "junk.pt").write_bytes(b"\x80\x02 not a torch file at all")
    with pytest.raises(SpeechError, match="not a torch file of tensors and plain data") as junk:
        load_checkpoint(tmp_path / "junk.pt")
    assert "weights_only=False" not in str(junk.value)
    good = _save(tmp_path, "good.pt").read_bytes()
    (tmp_path / "cut.pt").write_bytes(good[: len(good) // 2])
    with pytest.raises(SpeechError, match="not a loadable") as cut:
        load_checkpoint(tmp_path / "cut.pt")
    assert "weights_only=False" not in str(cut.value)
    with pytest.raises(SpeechError, match=r"model file .*missing\.pt does not exist"):
        torch_load(tmp_path / "missing.pt", "cpu", "model file")


def test_a_run_folder_means_its_best_checkpoint(tmp_path: Path) -> None:
    run = tmp_path / "run"
    torch.manual_seed(0)
    net = ArticulationNetwork(NetworkConfig(feature_dim=6))
    checkpoint = SpeechCheckpoint(net.eval(), {"name": "mel", "n_mels": 6}, ["default"])
    save_checkpoint(run / "last.pt", checkpoint)
    assert resolve_checkpoint_path(run) == run / "last.pt"  # an interrupted run: its last
    save_checkpoint(run / "best.pt", checkpoint)
    assert resolve_checkpoint_path(run) == run / "best.pt"
    assert load_checkpoint(run).style_names == ["default"]
    (tmp_path / "empty").mkdir()
    with pytest.raises(SpeechError, match=r"is a folder without best\.pt or last\.pt"):
        load_checkpoint(tmp_path / "empty")
    with pytest.raises(SpeechError, match=r"model checkpoint .*nothing\.pt does not exist"):
        load_checkpoint(tmp_path / "nothing.pt")


# --- properties (hypothesis): any damage is a checkpoint or a SpeechError ------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from facekit.errors import FacekitError  # noqa: E402

_PROPERTY_VALUES = st.none() | st.booleans() | st.integers(-(10**20), 10**20) | st.floats() | st.text(max_size=12) | st.lists(st.integers(-3, 3), max_size=4)  # fmt: skip


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**7), st.binary(min_size=1, max_size=8), st.booleans())
def test_a_damaged_checkpoint_file_loads_or_is_a_speech_error(
    position: int, patch: bytes, cut: bool
) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "model.pt"
        torch.save(_data(), path)
        damage_file(path, position, patch, cut=cut)
        try:
            load_checkpoint(path)
        except FacekitError as error:
            assert isinstance(error, SpeechError), error
            assert "weights_only=False" not in str(error), "torch's unsafe advice not passed on"


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data(), _PROPERTY_VALUES)
def test_any_checkpoint_field_replaced_loads_or_is_a_speech_error(
    data: st.DataObject, value: object
) -> None:
    import tempfile

    content = _data()
    key = data.draw(st.sampled_from(sorted(content)))
    if data.draw(st.booleans()):
        del content[key]
    else:
        content[key] = value
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "model.pt"
        torch.save(content, path)
        try:
            load_checkpoint(path)
        except FacekitError as error:
            assert isinstance(error, SpeechError), error


def test_a_file_that_is_not_a_torch_file_says_what_it_is_and_what_is_expected(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--model hello.csv`` said 'not a loadable facekit speech checkpoint: pop from empty
    list' (the unpickler's words); now it says what the file is and what the option takes."""
    from facekit.cli import main
    from facekit.speech.openroboexp import load_openroboexp

    csv = tmp_path / "hello.csv"
    csv.write_text("time,jawOpen\n0.0,0.5\n")
    expected = (
        r"give a facekit speech checkpoint \(\.pt, written by 'facekit train'\), the run folder "
        r"'facekit train -o RUN' wrote, openroboexp:PATH/best\.pth .* or, to animate, 'default'"
    )
    text = r"hello\.csv is a text file \(its first line: 'time,jawOpen'\), not a torch file: "
    with pytest.raises(
        SpeechError, match=text + "it cannot be a facekit speech checkpoint; " + expected
    ):
        load_checkpoint(csv)
    with pytest.raises(SpeechError, match=text + "it cannot be an OpenRoboExp release checkpoint"):
        load_openroboexp(csv)
    (tmp_path / "empty.pt").write_bytes(b"")
    with pytest.raises(SpeechError, match=r"empty\.pt is an empty file, not a torch file"):
        load_checkpoint(tmp_path / "empty.pt")
    (tmp_path / "elf.pt").write_bytes(b"\x7fELF\x02\x01\x01\x00\x00\xff\xfe")
    with pytest.raises(SpeechError, match=r"elf\.pt is a binary file \(it starts with b'\\x7fELF"):
        load_checkpoint(tmp_path / "elf.pt")
    # animate --model and train --init say the same, with no traceback
    wav = tmp_path / "a.wav"
    import numpy as np
    import soundfile

    soundfile.write(wav, np.zeros(1600, np.float32), 16000)
    assert main(["animate", str(wav), "-o", str(tmp_path / "o.csv"), "--model", str(csv)]) == 1
    data = tmp_path / "data"
    data.mkdir()
    assert main(["train", str(data), "-o", str(tmp_path / "run"), "--init", str(csv)]) == 1
    err = capsys.readouterr().err
    assert err.count("is a text file (its first line: 'time,jawOpen'), not a torch file") == 2
    assert "pop from empty list" not in err and "Traceback" not in err


def test_an_unreadable_file_is_a_speech_error_naming_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """An unreadable --model/--init file was a raw PermissionError traceback (the file was
    opened outside any try). Simulated: tests may run as root, who reads anything."""
    import builtins
    import errno

    import facekit.speech.checkpoint as checkpoint
    from facekit.cli import main

    locked = _save(tmp_path, "locked.pt")
    real_open = builtins.open

    def refusing_open(file: Any, *args: Any, **kwargs: Any) -> Any:
        if Path(str(file)) == locked:
            raise PermissionError(errno.EACCES, "Permission denied", str(file))
        return real_open(file, *args, **kwargs)

    monkeypatch.setattr(checkpoint, "open", refusing_open, raising=False)
    denied = r"cannot read the facekit speech checkpoint .*locked\.pt: Permission denied$"
    with pytest.raises(SpeechError, match=denied):
        load_checkpoint(locked)
    wav = tmp_path / "a.wav"
    import numpy as np
    import soundfile

    soundfile.write(wav, np.zeros(1600, np.float32), 16000)
    assert main(["animate", str(wav), "-o", str(tmp_path / "o.csv"), "--model", str(locked)]) == 1
    err = capsys.readouterr().err
    assert "locked.pt: Permission denied" in err and "Traceback" not in err
    # a read that fails inside torch.load (after the first block) says the same
    monkeypatch.setattr(checkpoint, "open", real_open, raising=False)

    def failing_load(*args: Any, **kwargs: Any) -> Any:
        raise OSError(errno.EIO, "Input/output error", str(locked))

    monkeypatch.setattr(torch, "load", failing_load)
    with pytest.raises(SpeechError, match=r"cannot read the .*locked\.pt: Input/output error$"):
        load_checkpoint(locked)
