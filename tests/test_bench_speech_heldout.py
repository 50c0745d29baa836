"""benchmarks/speech_heldout.py: the held-out recordings both speech benchmarks score."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from heldout_corpus import UTTERANCES, flame_lip_rig, write_corpus

from facekit.speech.articulation_net import default_net
from facekit.speech.coarticulation import articulate
from facekit.speech.default_model import DefaultArticulator
from facekit.speech.evaluation import mouth_opening
from facekit.speech.frontends.base import frame_count

ROOT = Path(__file__).resolve().parents[1]


def _module(name: str) -> ModuleType:
    for folder in ("benchmarks", "scripts"):
        if str(ROOT / folder) not in sys.path:
            sys.path.insert(0, str(ROOT / folder))
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def test_every_utterance_clean_then_augmented_with_its_reference(tmp_path: Path) -> None:
    heldout = _module("speech_heldout")
    from speech_augment import load_corpus

    corpus = load_corpus(write_corpus(tmp_path / "corpus"))
    rig = flame_lip_rig()
    params = heldout.reference_params(default_net())
    assert params.pre_onset is None and params.rest_openness == 0.35
    first = list(heldout.held_out_recordings(corpus, rig, params))
    assert [x.condition for x in first] == ["clean"] * 3 + ["augmented"] * 3
    groups = ["other languages" if language == "de" else "English" for _, language in UTTERANCES]
    assert [x.group for x in first] == groups * 2
    labelled = heldout.held_out_recordings(corpus, rig, params, other="other")
    assert [x.group for x in labelled][:3] == ["English", "other", "English"]
    for x, utterance in zip(first, corpus * 2, strict=True):
        frames = frame_count(len(x.samples))
        assert np.array_equal(x.raw_reference, articulate(x.phones, frames, params))
        opening = mouth_opening(heldout.smoothed(x.raw_reference), rig)
        assert np.array_equal(x.reference, opening) and np.std(x.reference) > 0
        if x.condition == "clean":  # the utterance itself, only padded with silence
            assert [p.phoneme for p in x.phones] == [p.phoneme for p in utterance.phones]
    clean, augmented = first[0], first[3]
    assert not np.allclose(
        clean.samples[: len(augmented.samples)], augmented.samples[: len(clean.samples)]
    )
    # Seeded: a second pass gives the same copies (both benchmarks score the same recordings).
    again = list(heldout.held_out_recordings(corpus, rig, params))
    assert all(np.array_equal(a.samples, b.samples) for a, b in zip(first, again, strict=True))


def test_the_default_benchmark_groups_the_recordings_by_condition(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bench = _module("bench_speech_default")
    summary = bench.held_out(
        write_corpus(tmp_path / "corpus"), flame_lip_rig(), DefaultArticulator()
    )
    names = [name for name, _ in summary]
    assert names == ["clean, English", "clean, other languages", "augmented, English",
                     "augmented, other languages"]  # fmt: skip
    printed = capsys.readouterr().out
    counts = {
        m[0]: int(m[1])
        for m in re.findall(r"^   (\w+, [\w ]+?)\s+(\d+)\s+-?\d\.\d{3}", printed, re.M)
    }
    assert counts == {"clean, English": 2, "clean, other languages": 1,
                      "augmented, English": 2, "augmented, other languages": 1}  # fmt: skip
    assert all(-1 <= r <= 1 for _, r in summary)
