"""The numpy articulation network: padding, receptive field, file format and its errors."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from facekit.arkit import NUM_BLENDSHAPES
from facekit.errors import InvalidChoiceError, SpeechError
from facekit.speech.articulation_net import (
    CLOSURE_OUTPUT,
    LATENCIES,
    LATENCY_WEIGHTS,
    ArticulationNet,
    ConvLayer,
    check_latency,
    default_net,
    load_net,
    save_net,
    shipped_net,
)


def _net(
    seed: int = 0, dim: int = 6, hidden: int = 5, outputs: int = NUM_BLENDSHAPES
) -> ArticulationNet:
    rng = np.random.default_rng(seed)

    def layer(k: int, a: int, b: int, offsets: list[int]) -> ConvLayer:
        return ConvLayer(
            rng.normal(0, 0.5, (k, a, b)).astype(np.float16).astype(np.float32),
            rng.normal(0, 0.1, b).astype(np.float32), np.array(offsets),
        )  # fmt: skip

    layers = (
        layer(1, dim, hidden, [0]), layer(3, hidden, hidden, [-2, -1, 1]),
        layer(2, hidden, hidden, [-3, 2]), layer(1, hidden, outputs, [0]),
    )  # fmt: skip
    return ArticulationNet(np.zeros(dim, np.float32), np.ones(dim, np.float32), layers, {"x": 1})


def test_receptive_field_and_padding() -> None:
    net = _net()
    assert (net.past_frames, net.future_frames) == (5, 3)
    x = np.random.default_rng(1).normal(size=(30, 6)).astype(np.float32)
    out = net.forward(x)
    assert out.shape == (30, NUM_BLENDSHAPES) and np.all((out > 0) & (out < 1))
    changed = x.copy()
    changed[20] += 5.0
    moved = np.flatnonzero(np.any(net.forward(changed) != out, axis=1))
    assert moved.min() == 20 - 3 and moved.max() == 20 + 5  # future 3 frames, past 5
    manual = np.concatenate([np.repeat(x[:1], 5, 0), x, np.repeat(x[-1:], 3, 0)])
    assert np.allclose(net.forward(manual, pad=False), out)


def test_save_load_roundtrip(tmp_path: Path) -> None:
    net = _net()
    save_net(tmp_path / "n.npz", net)
    back = load_net(tmp_path / "n.npz")
    x = np.random.default_rng(2).normal(size=(12, 6))
    assert np.allclose(back.forward(x), net.forward(x), atol=1e-6)
    assert back.meta == {"x": 1}


def test_closure_output_roundtrip_and_checks(tmp_path: Path) -> None:
    net = _net(outputs=NUM_BLENDSHAPES + 1)
    assert net.has_closure and net.output_names[-1] == CLOSURE_OUTPUT
    assert not _net().has_closure and len(_net().output_names) == NUM_BLENDSHAPES
    x = np.random.default_rng(3).normal(size=(9, 6))
    assert net.forward(x).shape == (9, NUM_BLENDSHAPES + 1)
    save_net(tmp_path / "c.npz", net)
    back = load_net(tmp_path / "c.npz")
    assert back.has_closure and np.allclose(back.forward(x), net.forward(x), atol=1e-6)
    with np.load(tmp_path / "c.npz") as data:
        arrays = {k: data[k] for k in data.files}
    # Names for 52 outputs on a 51-output layer, and the other way round.
    np.savez(tmp_path / "few.npz", **{**arrays, "w3": arrays["w3"][:, :, :NUM_BLENDSHAPES],
                                      "b3": arrays["b3"][:NUM_BLENDSHAPES]})  # fmt: skip
    with pytest.raises(SpeechError, match="names 52 outputs, its last layer gives 51"):
        load_net(tmp_path / "few.npz")
    np.savez(tmp_path / "other.npz", **{**arrays, "output_names": np.array(
        [*arrays["output_names"][:-1], "lipsShut"])})  # fmt: skip
    with pytest.raises(SpeechError, match="optionally followed by lipClosure"):
        load_net(tmp_path / "other.npz")
    with pytest.raises(SpeechError, match=r"51 outputs .* or 52"):
        _net(outputs=50)


def test_bad_files_are_refused(tmp_path: Path) -> None:
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(SpeechError, match="is not an articulation network file"):
        load_net(tmp_path / "junk.npz")
    net = _net()
    save_net(tmp_path / "n.npz", net)
    with np.load(tmp_path / "n.npz") as data:
        arrays = {k: data[k] for k in data.files}
    np.savez(tmp_path / "missing.npz", **{k: v for k, v in arrays.items() if k != "b2"})
    with pytest.raises(SpeechError, match="lacks the array 'b2'"):
        load_net(tmp_path / "missing.npz")
    np.savez(tmp_path / "names.npz", **{**arrays, "output_names": arrays["output_names"][::-1]})
    with pytest.raises(SpeechError, match="not the 51 ARKit blendshapes"):
        load_net(tmp_path / "names.npz")
    np.savez(tmp_path / "shape.npz", **{**arrays, "w1": arrays["w1"][:, :3]})
    with pytest.raises(SpeechError, match="layer 1 takes 3 inputs"):
        load_net(tmp_path / "shape.npz")


def test_layer_and_input_validation() -> None:
    with pytest.raises(SpeechError, match="increasing frame offsets"):
        ConvLayer(np.zeros((2, 3, 3), np.float32), np.zeros(3, np.float32), np.array([1, 0]))
    with pytest.raises(SpeechError, match="features must be"):
        _net().forward(np.zeros((4, 7)))


def test_shipped_network_loads() -> None:
    net = default_net()
    assert net.input_dim == 164 and net.future_frames <= 3 and net.has_closure
    assert net.meta["trained_by"] == "scripts/train_speech_default.py"


def test_low_latency_network_loads_and_sees_one_frame_ahead() -> None:
    from facekit.speech.default_model import DefaultArticulator
    from facekit.speech.stream.articulator import StreamingArticulator

    assert LATENCIES == ("default", "low") and default_net() is shipped_net("default")
    low = shipped_net("low")
    assert low is shipped_net("low")  # loaded once
    assert low.input_dim == 164 and low.has_closure
    assert low.future_frames == 1 < default_net().future_frames == 3
    assert low.meta["trained_by"] == "scripts/train_speech_default.py"
    assert max(offsets[-1] for offsets in low.meta["layout"]) <= 1  # type: ignore[attr-defined]
    # One frame (40 ms) of the future and the mel window's 27.5 ms: 67.5 ms, stream and file.
    assert StreamingArticulator(DefaultArticulator(low)).lookahead_s == pytest.approx(0.0675)
    assert DefaultArticulator(low).lookahead_s == pytest.approx(0.0675)
    assert StreamingArticulator().lookahead_s == pytest.approx(0.1475)
    # Shipped small, in float16, like the default network.
    for name in LATENCY_WEIGHTS.values():
        with resources.as_file(resources.files("facekit") / "data" / name) as path:
            assert path.stat().st_size < 300 * 1024
            with np.load(path) as data:
                assert {data[k].dtype for k in data.files if k[0] == "w"} == {np.dtype("float16")}


def test_an_unknown_latency_is_refused_with_the_valid_ones() -> None:
    with pytest.raises(
        InvalidChoiceError, match=r"unknown latency 'fast'; valid choices: default, low"
    ):
        shipped_net("fast")
    assert check_latency("low") == "low"
    assert shipped_net() is shipped_net("default") is shipped_net(latency="default"), "loaded once"


@given(st.sampled_from(LATENCIES) | st.text(max_size=12))
def test_latency_parses_only_the_shipped_names(value: str) -> None:
    if value in LATENCIES:
        assert check_latency(value) == value
    else:
        with pytest.raises(InvalidChoiceError, match="valid choices: default, low"):
            check_latency(value)
