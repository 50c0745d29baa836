"""numpy Butterworth filters against scipy.signal, to 1e-12; their errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.behaviour.prosody import HALFBAND_HALF_TAPS, HALFBAND_KAISER_BETA
from facekit.errors import FilterError
from facekit.filters import (
    RunningStats,
    butterworth_lowpass_sos,
    default_padlen,
    halfband_taps,
    sosfilt,
    sosfilt_zi,
    sosfiltfilt,
)

signal = pytest.importorskip("scipy.signal")


@pytest.mark.parametrize(
    ("order", "cutoff", "rate"), [(1, 3.0, 25.0), (2, 7.0, 25.0), (5, 7.0, 25.0), (5, 6.5, 25.0),
                                  (4, 1000.0, 16000.0), (7, 12.0, 25.0), (3, 0.1, 100.0)],
)  # fmt: skip
def test_filters_match_scipy(order: int, cutoff: float, rate: float) -> None:
    ours = butterworth_lowpass_sos(order, cutoff, rate)
    theirs = signal.butter(order, cutoff, fs=rate, output="sos")
    assert ours.shape == theirs.shape
    # Same transfer function: identical impulse responses.
    impulse = np.zeros(200)
    impulse[0] = 1.0
    assert np.allclose(sosfilt(ours, impulse)[0], signal.sosfilt(theirs, impulse), atol=1e-12)
    x = np.random.default_rng(order).normal(size=(300, 3))
    zi = sosfilt_zi(ours)[:, :, None] * x[0]
    y, state = sosfilt(ours, x, zi)
    y_ref, state_ref = signal.sosfilt(
        theirs, x, axis=0, zi=signal.sosfilt_zi(theirs)[:, :, None] * x[0]
    )
    assert np.allclose(y, y_ref, atol=1e-12)
    # Carried state: two halves give the whole.
    first, mid = sosfilt(ours, x[:120], zi)
    second, _ = sosfilt(ours, x[120:], mid)
    assert np.allclose(np.concatenate([first, second]), y, atol=1e-12)
    assert default_padlen(ours) == 3 * (2 * len(theirs) + 1 - min((theirs[:, 2] == 0).sum(),
                                                                   (theirs[:, 5] == 0).sum()))  # fmt: skip
    assert np.allclose(sosfiltfilt(ours, x), signal.sosfiltfilt(theirs, x, axis=0), atol=1e-12)
    for pad in (0, 5, 299):
        assert np.allclose(
            sosfiltfilt(ours, x, padlen=pad), signal.sosfiltfilt(theirs, x, axis=0, padlen=pad),
            atol=1e-12,
        )  # fmt: skip
    assert state.shape == state_ref.shape


def test_constant_input_stays_constant() -> None:
    sos = butterworth_lowpass_sos(5, 7.0, 25.0)
    x = np.full(50, 0.3)
    assert np.allclose(sosfilt(sos, x, sosfilt_zi(sos) * 0.3)[0], 0.3, atol=1e-12)
    assert np.allclose(sosfiltfilt(sos, x), 0.3, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(
    order=st.integers(1, 8), frac=st.floats(0.01, 0.49), length=st.integers(30, 120),
    seed=st.integers(0, 2**16),
)  # fmt: skip
def test_any_design_matches_scipy(order: int, frac: float, length: int, seed: int) -> None:
    sos = butterworth_lowpass_sos(order, frac * 100.0, 100.0)
    ref = signal.butter(order, frac * 100.0, fs=100.0, output="sos")
    x = np.random.default_rng(seed).normal(size=length)
    pad = min(default_padlen(sos), length - 1)
    ours = sosfiltfilt(sos, x, padlen=pad)
    assert np.allclose(
        ours, signal.sosfiltfilt(ref, x, padlen=pad), atol=1e-9 * max(1, np.abs(ours).max())
    )


def test_bad_designs_and_inputs_are_refused() -> None:
    with pytest.raises(FilterError, match="positive number of Hz"):
        butterworth_lowpass_sos(5, 7.0, 0.0)
    with pytest.raises(FilterError, match=r"must lie in \(0, 12.5\) Hz"):
        butterworth_lowpass_sos(5, 12.5, 25.0)
    with pytest.raises(FilterError, match="positive integer"):
        butterworth_lowpass_sos(0, 7.0, 25.0)
    with pytest.raises(FilterError, match="positive integer"):
        butterworth_lowpass_sos(2.5, 7.0, 25.0)  # type: ignore[arg-type]
    sos = butterworth_lowpass_sos(5, 7.0, 25.0)
    with pytest.raises(FilterError, match=r"sos must be \(sections, 6\)"):
        sosfilt(np.zeros((2, 5)), np.zeros(4))
    with pytest.raises(FilterError, match="zi must have shape"):
        sosfilt(sos, np.zeros((4, 2)), np.zeros((3, 2)))
    with pytest.raises(FilterError, match=r"padlen must lie in \[0, 9\]"):
        sosfiltfilt(sos, np.zeros(10), padlen=10)
    with pytest.raises(FilterError, match="padlen must lie"):
        sosfiltfilt(sos, np.zeros(10))  # the default padlen (15) needs more samples


def test_halfband_low_pass() -> None:
    taps = halfband_taps(HALFBAND_HALF_TAPS, HALFBAND_KAISER_BETA)
    assert len(taps) == HALFBAND_HALF_TAPS + 1
    np.testing.assert_allclose(taps, taps[::-1], rtol=0, atol=1e-15)  # symmetric: linear phase
    kernel = np.zeros(2 * HALFBAND_HALF_TAPS + 1)  # the whole filter: 0 at even offsets but 0
    kernel[::2] = taps
    kernel[HALFBAND_HALF_TAPS] = 0.5
    freqs = np.fft.rfftfreq(8192, 1 / 16000)
    gain = np.abs(np.fft.rfft(kernel, 8192))
    assert abs(gain[0] - 1.0) < 1e-12
    assert np.all(np.abs(gain[freqs <= 2500] - 1.0) < 0.01)  # flat over any F0's harmonics
    assert 20 * np.log10(gain[freqs >= 5000].max()) < -55  # what would fold under 3 kHz
    with pytest.raises(FilterError, match="odd half-length"):
        halfband_taps(4, HALFBAND_KAISER_BETA)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=1, max_size=40),
    st.floats(1.0, 100.0),
)
def test_running_stats_are_plain_averages_until_the_window_fills(
    values: list[float], frames: float
) -> None:
    stats = RunningStats(frames)
    for k, value in enumerate(values, 1):
        stats.push(value)
        if k <= frames:  # cumulative: the exact mean and (population) variance so far
            assert stats.mean == pytest.approx(np.mean(values[:k]), abs=1e-9)
            assert stats.var == pytest.approx(np.var(values[:k]), rel=1e-9, abs=1e-6)
    assert stats.count == len(values) and stats.std >= 0


def test_running_stats_follow_a_drifting_stream_exponentially() -> None:
    stats = RunningStats(10.0)
    for _ in range(200):
        stats.push(0.0)
    for _ in range(10):  # one time constant after a step to 1: 1 - (1 - 1/10)^10 of the way
        stats.push(1.0)
    assert stats.mean == pytest.approx(1 - 0.9**10)
    assert stats.z(stats.mean) == 0.0 and stats.z(2.0) > 0
    assert stats.spread(10.0) == 10.0 and stats.spread(0.0) == stats.std


def test_running_stats_without_spread_standardise_to_zero() -> None:
    stats = RunningStats(5.0)
    assert stats.z(3.0) == 0.0  # no value yet
    stats.push(2.0)
    assert stats.mean == 2.0 and stats.z(3.0) == 0.0  # one value: no spread
    fast = RunningStats(0.5)  # below one value: each value replaces the last
    fast.push(1.0)
    fast.push(4.0)
    assert fast.mean == 4.0 and fast.var == 0.0


@pytest.mark.parametrize("frames", [0.0, -1.0, float("nan"), float("inf")])
def test_running_stats_need_a_positive_finite_time_constant(frames: float) -> None:
    with pytest.raises(FilterError, match="positive finite time constant"):
        RunningStats(frames)
