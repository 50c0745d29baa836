"""Brows, head motion, breathing and the profiles they are made of."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.behaviour.brows import BrowGenerator
from facekit.behaviour.config import BrowConfig, HeadConfig, IdleConfig
from facekit.behaviour.head import HeadMotion, soft_limit
from facekit.behaviour.idle import Breathing
from facekit.behaviour.prosody import silent_frame
from facekit.behaviour.shapes import blink_profile, envelope, minimum_jerk, nod_profile, ramp

RATE = 25.0


def test_profiles_are_continuous_and_bounded() -> None:
    t = np.linspace(-0.1, 1.5, 4001)
    for profile in (
        lambda x: ramp(x), lambda x: minimum_jerk(x), lambda x: blink_profile(x, 0.1, 0.04, 0.2),
        lambda x: envelope(x, 0.1, 0.2, 0.4), lambda x: nod_profile(x, 0.5),
    ):  # fmt: skip
        values = np.array([profile(x) for x in t])
        assert values.min() >= 0.0 and values.max() <= 1.0 + 1e-12
        assert np.abs(np.diff(values)).max() < 0.01  # no jumps
        assert values[0] == 0.0
    assert ramp(1.0) == minimum_jerk(1.0) == 1.0 and blink_profile(0.12, 0.1, 0.04, 0.2) == 1.0


def test_brows_rise_on_accents_and_questions() -> None:
    config = BrowConfig(accent_probability=1.0)
    brows = BrowGenerator(config, np.random.default_rng(0))
    out = []
    for k in range(75):
        t = k / RATE
        frame = silent_frame(t)._replace(accent=2.0 * (k == 5), emphasis=k == 5, question=k == 40)
        out.append(brows.step(t, frame))
    raises = np.array([r for r, _ in out])
    squints = np.array([s for _, s in out])
    assert raises[4] == 0.0 and raises[5:20].max() == pytest.approx(config.accent_raise)
    assert squints[5:20].max() == pytest.approx(config.emphasis_squint) and squints[30] == 0.0
    assert raises[30] == 0.0 and raises[40:70].max() == pytest.approx(config.question_raise)
    assert np.sum(raises[40:] > 0.5 * config.question_raise) > np.sum(
        raises[5:30] > 0.5 * config.accent_raise
    )


def test_head_sways_within_its_statistics_and_nods_on_accents() -> None:
    config = HeadConfig(nod_probability=1.0)
    head = HeadMotion(config, 1 / RATE, np.random.default_rng(1))
    silent = np.array([head.step(k / RATE, silent_frame(k / RATE)) for k in range(int(600 * RATE))])
    np.testing.assert_allclose(silent.std(axis=0), config.sway_deg, rtol=0.3)
    assert np.all(np.abs(silent.mean(axis=0)) < 0.5 * np.array(config.sway_deg))
    quiet = HeadMotion(
        HeadConfig(sway_deg=(0.0, 0.0, 0.0), nod_probability=1.0),
        1 / RATE,
        np.random.default_rng(0),
    )
    pitch = [
        quiet.step(k / RATE, silent_frame(k / RATE)._replace(accent=2.0 * (k == 3)))[1]
        for k in range(25)
    ]
    assert (
        max(pitch) == pytest.approx(config.nod_deg, rel=0.15)
        and pitch[2] == 0.0
        and abs(pitch[-1]) < 1e-9
    )
    np.testing.assert_allclose(
        soft_limit(np.array([100.0, -100.0, 1.0]), np.array([5.0, 5.0, 0.0])), [5, -5, 0], atol=1e-9
    )


def test_breathing_keeps_its_rate_and_stays_bounded() -> None:
    config = IdleConfig()
    breathing = Breathing(config, 1 / RATE, np.random.default_rng(0))
    pitch = np.array([breathing.step()[0] for _ in range(int(300 * RATE))])
    assert np.abs(pitch).max() <= 0.5 * config.head_pitch_deg + 1e-12
    crossings = np.sum((pitch[1:] < 0) & (pitch[:-1] >= 0)) / 5.0
    assert crossings == pytest.approx(config.breaths_per_min, rel=0.15)
