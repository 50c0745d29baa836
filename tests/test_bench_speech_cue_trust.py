"""benchmarks/bench_speech_cue_trust.py's report: quintiles and the gain columns."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench() -> ModuleType:
    for folder in ("benchmarks", "scripts"):
        if str(ROOT / folder) not in sys.path:
            sys.path.insert(0, str(ROOT / folder))
    spec = importlib.util.spec_from_file_location(
        "bench_speech_cue_trust", ROOT / "benchmarks" / "bench_speech_cue_trust.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _recordings(bench: ModuleType, weights: list[float], n: int = 23) -> list[object]:
    rng = np.random.default_rng(3)
    out = []
    for i in range(n):
        # Few distinct statistic values: many lie on the quintile edges.
        stats = {k: float(rng.integers(0, 4)) + 0.01 * (k == "smear") * i for k in bench.STATISTICS}
        r = {w: float(rng.uniform(0.3, 0.8)) for w in weights}
        out.append(bench.Recording("set", r, stats))
    return out


def test_each_recording_counts_in_one_quintile(
    bench: ModuleType, capsys: pytest.CaptureFixture[str]
) -> None:
    bench.report(_recordings(bench, [0.0, 0.25, 1.0]), [0.0, 0.25, 1.0])
    printed = capsys.readouterr().out
    blocks = printed.split("by quintile of ")[1:]
    assert len(blocks) == 3
    for block in blocks:
        counts = [int(c) for c in re.findall(r"\(\s*(\d+)\):", block)]
        assert len(counts) == 5 and sum(counts) == 23, block
    edges, fifth = bench.quintiles(np.array([0.0, 1.0, 1.0, 1.0, 2.0, 3.0]))
    assert edges[0] == 0.0 and edges[-1] == 3.0 and fifth.shape == (6,)
    assert fifth[0] == 0 and fifth[-1] == 4 and np.all(np.diff(fifth) >= 0)
    assert len(set(fifth[1:4].tolist())) == 1  # equal values, one quintile


def test_the_one_over_quarter_column_is_na_without_weight_one(
    bench: ModuleType, capsys: pytest.CaptureFixture[str]
) -> None:
    weights = [0.0, 0.25, 0.5]
    bench.report(_recordings(bench, weights), weights)
    rows = capsys.readouterr().out.split("1 over 0.25")[1].split("mean gain")[0]
    lines = [line for line in rows.splitlines() if line.strip()]
    assert len(lines) == len(bench.STATISTICS)
    assert all(line.split()[-1] == "n/a" for line in lines)
    bench.report(_recordings(bench, [0.0, 0.25, 1.0]), [0.0, 0.25, 1.0])
    rows = capsys.readouterr().out.split("1 over 0.25")[1].split("mean gain")[0]
    assert "n/a" not in rows


def test_held_out_scores_each_recording_from_one_mel_analysis(
    bench: ModuleType, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from heldout_corpus import flame_lip_rig, write_corpus
    from speech_augment import load_corpus
    from speech_heldout import held_out_recordings, reference_params

    from facekit.speech import default_model
    from facekit.speech.default_model import DefaultArticulator
    from facekit.speech.evaluation import mouth_opening, pearson
    from facekit.speech.opening_cues import OpeningCueParams

    folder = write_corpus(tmp_path / "corpus")
    rig = flame_lip_rig()
    models = {w: DefaultArticulator(cues=OpeningCueParams(loudness_weight=w)) for w in (0.0, 1.0)}
    analyses = []
    analyse = default_model.features_chunked

    def counted(frontend: object, blocks: object) -> object:
        analyses.append(frontend)
        return analyse(frontend, blocks)  # type: ignore[arg-type]

    monkeypatch.setattr(default_model, "features_chunked", counted)
    recordings = bench.held_out(folder, rig, models)
    assert len(analyses) == len(recordings) == 6  # once per recording, not per weight
    labels = [x.label for x in recordings]
    assert labels[:3] == ["corpus clean English", "corpus clean other", "corpus clean English"]
    assert labels[3:] == [label.replace("clean", "augmented") for label in labels[:3]]
    # ... and the same r as each model animating the audio itself.
    params = reference_params(models[0.0].net)
    copies = held_out_recordings(load_corpus(folder), rig, params, other="other")
    for x, recording in zip(copies, recordings, strict=True):
        for weight, model in models.items():
            ours = mouth_opening(model.animate([x.samples], "zero-phase"), rig)
            n = min(len(ours), len(x.reference))
            assert recording.r[weight] == pearson(ours[:n], x.reference[:n])
    assert recordings[0].r[0.0] != recordings[0].r[1.0]  # the weights do differ
