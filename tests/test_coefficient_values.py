"""The one coefficient value rule: NaN refused, overshoot clipped with a summary, the rest refused."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import check_values
from facekit.errors import RuntimeLayerError, SafetyError
from facekit.tolerances import COEFFICIENT_OVERSHOOT_BAND

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def frames(value: float, frame: int = 3, channel: int = JAW) -> np.ndarray:
    table = np.full((6, 51), 0.5)
    table[frame, channel] = value
    return table


def test_values_in_range_pass_unchanged() -> None:
    values = np.random.default_rng(0).uniform(0, 1, (20, 51))
    check = check_values(values)
    np.testing.assert_array_equal(check.values, values)
    assert check.clipped == 0 and check.summary() is None


def test_filter_overshoot_is_clipped_with_one_summary() -> None:
    values = frames(1.34)
    values[1, 0] = -0.03
    check = check_values(values, source="take.csv")
    assert check.values.max() == 1.0 and check.values.min() == 0.0
    assert check.clipped == 2 and check.worst == 1.34 and check.worst_frame == 3
    assert check.summary("take.csv") == (
        "take.csv: clipped 2 value(s) outside [0, 1]; the worst, jawOpen = 1.34 at frame 3"
    )


@pytest.mark.parametrize("value", [5.0, -0.5, COEFFICIENT_OVERSHOOT_BAND[1] + 0.01])
def test_beyond_the_band_is_refused_with_frame_and_channel(value: float) -> None:
    with pytest.raises(SafetyError, match=r"take.csv: jawOpen = .* at frame 3 .*--clip"):
        check_values(frames(value), source="take.csv")
    clipped = check_values(frames(value), clip=True)
    assert clipped.clipped == 1 and clipped.values[3, JAW] == float(np.clip(value, 0, 1))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_is_always_refused(value: float) -> None:
    for options in ({}, {"clip": True}, {"strict": True}):
        with pytest.raises(SafetyError, match=r"jawOpen = .* at frame 3 .*not finite"):
            check_values(frames(value), **options)


def test_strict_refuses_any_value_outside_the_unit_range() -> None:
    with pytest.raises(SafetyError, match=r"jawOpen = 1.01 at frame 3 .*strict"):
        check_values(frames(1.01), strict=True)
    # float rounding is not an excursion
    assert check_values(frames(1.0 + 1e-15), strict=True).clipped == 0


def test_one_frame_and_bad_shapes() -> None:
    one = np.full(51, 0.2)
    one[JAW] = 1.1
    check = check_values(one)
    assert check.values.shape == (51,) and check.worst_frame == 0
    with pytest.raises(RuntimeLayerError, match=r"\(51,\) or \(T, 51\)"):
        check_values(np.zeros((3, 50)))
    with pytest.raises(RuntimeLayerError, match="not both"):
        check_values(one, clip=True, strict=True)


def test_clip_tally_gives_one_summary_of_a_stream_checked_frame_by_frame() -> None:
    from facekit.coefficients import ClipTally

    values = np.full((6, 51), 0.5)
    values[1, 17], values[4, 3], values[5, 17] = 1.2, -0.07, 1.05
    tally = ClipTally()
    assert tally.summary() is None
    for k, row in enumerate(values):
        tally.add(check_values(row, first_frame=k))
    whole = check_values(values)
    assert tally.clipped == whole.clipped == 3
    assert tally.summary("stream") == whole.summary("stream")
    assert whole.summary("stream") == (
        "stream: clipped 3 value(s) outside [0, 1]; the worst, jawOpen = 1.2 at frame 1"
    )
    with pytest.raises(SafetyError, match="at frame 9 "):
        check_values(np.where(np.arange(51) == 2, 2.0, 0.5), first_frame=9)
