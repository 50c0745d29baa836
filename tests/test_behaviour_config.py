"""The behaviour configuration: validation, presets, everything-off."""

from __future__ import annotations

import pytest

from facekit.behaviour.config import (
    BEHAVIOUR_PRESETS,
    BehaviourConfig,
    BlinkConfig,
    EmotionConfig,
    GazeConfig,
    HeadConfig,
    behaviour_preset,
)
from facekit.errors import BehaviourError, InvalidChoiceError


def test_presets() -> None:
    assert BEHAVIOUR_PRESETS == ("default", "none")
    assert behaviour_preset("default", seed=4) == BehaviourConfig(seed=4)
    off = behaviour_preset("none")
    assert not off.active and BehaviourConfig().active
    assert off.with_seed(3).seed == 3 and not off.with_seed(3).active
    with pytest.raises(InvalidChoiceError, match=r"behaviour preset 'lively'.*default, none"):
        behaviour_preset("lively")


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: BlinkConfig(speaking_rate_per_min=-1.0), "speaking_rate_per_min"),
        (lambda: BlinkConfig(silent_rate_per_min=0.0), "rates must be > 0"),
        (lambda: BlinkConfig(double_probability=1.5), r"double_probability must lie in \[0, 1\]"),
        (lambda: BlinkConfig(close_s=float("nan")), "close_s"),
        (lambda: GazeConfig(fixation_shape=0.0), "fixation_shape must be > 0"),
        (lambda: HeadConfig(sway_deg=(1.0, 2.0)), "sway_deg must be 3"),
        (lambda: HeadConfig(range_fraction=2.0), r"range_fraction must lie in \[0, 1\]"),
        (
            lambda: EmotionConfig(lip_closed_below=0.5, lip_open_above=0.1),
            r"lip_open_above must exceed lip_closed_below.*lip_closed_below=0\.5",
        ),
        (
            lambda: EmotionConfig(closed_fraction=0.8, open_fraction=0.5),
            r"open_fraction must exceed closed_fraction.*open_fraction=0\.5",
        ),
        (lambda: BehaviourConfig(seed=-1), "seed must be an integer >= 0"),
        (lambda: BehaviourConfig(seed=1.5), "seed"),  # type: ignore[arg-type]
        (lambda: BehaviourConfig(blinks=GazeConfig()), "blinks must be a BlinkConfig"),  # type: ignore[arg-type]
    ],
)
def test_bad_settings_are_refused(build, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(BehaviourError, match=message):
        build()


def test_a_seed_past_2_to_the_32_is_taken() -> None:
    """The layer seeds numpy's SeedSequence (any integer >= 0): the training generators'
    2**32 - 1 bound refused seeds that worked."""
    assert BehaviourConfig(seed=2**32).seed == 2**32
    assert behaviour_preset("default", seed=2**70).seed == 2**70
