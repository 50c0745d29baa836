"""Causal prosody: voice activity, energy, F0, pauses, phrases, accents and questions.

Two sources, one output (:class:`ProsodyFrame`, one per control frame):

* :class:`ProsodyTracker`: 16 kHz mono float audio, pushed in chunks of any size. Frame ``k``
  (time ``k / rate``): its energy from a frame-long window of the 16 kHz audio centred on
  it; its F0 by YIN (de Cheveigne & Kawahara 2002) on two half-frame windows of the audio
  low-passed and decimated to 8 kHz as it arrives (speech F0 is under 500 Hz), so a frame is
  final once about 38 ms of audio past it have arrived. The output does not depend on how the
  audio was chunked, and :func:`track_prosody` (offline) is the same tracker over the whole
  signal.
* :class:`MouthActivityTracker`: when there is no audio, speaking is inferred from the jaw and
  mouth coefficients themselves (their motion), with the same phrase logic.

Every threshold is derived from the signal: the noise floor is the lowest frame energy of the
last few seconds, the speech level the highest; voice activity needs the energy to stand a
fraction of that dynamic range above the floor (and at least a few dB). F0 accents are peaks
that stand out from the speaker's own running F0 mean and spread (in semitones); a question is
a final F0 rise large against the speaker's own spread. Pauses are silences of at least
:data:`MIN_PAUSE_S` (the usual perceptual threshold, e.g. Goldman-Eisler 1968; Campione &
Veronis 2002); being causal, a pause is known only once it has lasted that long, and the
``phrase_end`` event fires on that frame.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES
from ..errors import BehaviourError
from ..filters import RunningStats, halfband_taps
from ..tolerances import CONTROL_RATE_HZ, WHOLE_NUMBER_SLACK

FloatArray = NDArray[np.float64]

#: Audio rate the tracker reads [Hz] (facekit's speech rate).
AUDIO_RATE_HZ = 16000

#: F0 search range [Hz]: low adult male voices to high female and child voices.
F0_RANGE_HZ = (60.0, 450.0)

#: YIN's aperiodicity threshold: a sub-frame is voiced when the cumulative-mean-normalised
#: difference dips below it (de Cheveigne & Kawahara use 0.1 to pick the dip; periodic speech
#: stays well under 0.3).
YIN_THRESHOLD = 0.25

#: F0 windows per control frame (20 ms each at 25 Hz, tiling the frame).
F0_WINDOWS = 2

#: Shortest silence that counts as a pause [s].
MIN_PAUSE_S = 0.2

#: Voice must last this long to start a phrase [s] (rejects clicks and breaths).
MIN_ONSET_S = 0.08

#: Window over which the noise floor (lowest frame energy) is taken [s] ...
FLOOR_WINDOW_S = 3.0
#: ... and the speech level (highest frame energy) [s].
LEVEL_WINDOW_S = 6.0

#: Voice activity: the energy must exceed the floor by this fraction of the floor-to-level
#: range, and by at least :data:`MIN_SNR_DB`.
ACTIVITY_FRACTION = 0.3
MIN_SNR_DB = 6.0

#: Time constant of the speaker's running F0 and energy statistics [s].
STATS_TIME_S = 8.0

#: Voiced frames needed before F0 accents and questions are judged.
MIN_STATS_FRAMES = 10

#: An F0 peak is an accent when it lies this many speaker standard deviations above the
#: speaker's mean F0 ...
ACCENT_Z = 0.8
#: ... and at least this many above the lowest F0 of the preceding :data:`ACCENT_WINDOW_S`.
ACCENT_PROMINENCE_Z = 0.6
ACCENT_WINDOW_S = 0.35
#: Two accents are at least this far apart [s].
ACCENT_GAP_S = 0.3

#: A phrase is a question when its F0 over the final :data:`QUESTION_WINDOW_S` of voicing
#: rises by this many speaker standard deviations.
QUESTION_RISE_Z = 1.0
QUESTION_WINDOW_S = 0.35

#: Floor of the speaker's F0 spread in accent and question z-scores [semitones]: pitch
#: movements under about a semitone are not heard as prominence ('t Hart 1981), so a monotone
#: voice's tiny wobble never counts as an accent or a question.
MIN_PITCH_SPREAD_ST = 1.0

#: Energy z-score (against the speaker's own voiced frames) of an emphasised accent.
EMPHASIS_Z = 1.0


class ProsodyFrame(NamedTuple):
    """Prosody of one control frame.

    Attributes:
        time_s: the frame's time [s].
        energy_db: frame energy [dB re full scale]; NaN without audio.
        level: loudness between the noise floor (0) and the recent speech level (1) [-].
        voice: raw voice activity of this frame.
        voiced: periodic (F0 found).
        f0_hz: fundamental frequency [Hz], NaN when unvoiced.
        speaking: inside a phrase (from its start until its pause is confirmed).
        phrase_start: event: a phrase starts on this frame.
        phrase_end: event: the phrase's pause is confirmed on this frame.
        question: with ``phrase_end``: the phrase ended on a rising F0.
        accent: event strength: > 0 on the frame an F0 peak (a stressed word) is confirmed,
            its height in speaker standard deviations; 0 otherwise.
        emphasis: with ``accent``: the accented word is also loud.
        f0_z: F0 in speaker standard deviations from the speaker's mean; 0 when unvoiced.
    """

    time_s: float
    energy_db: float
    level: float
    voice: bool
    voiced: bool
    f0_hz: float
    speaking: bool
    phrase_start: bool
    phrase_end: bool
    question: bool
    accent: float
    emphasis: bool
    f0_z: float


def silent_frame(time_s: float) -> ProsodyFrame:
    """A frame with nothing said (for frames past the end of the audio)."""
    return ProsodyFrame(
        time_s, math.nan, 0.0, False, False, math.nan, False, False, False, False, 0.0,
        False, 0.0,
    )  # fmt: skip


class SlidingExtremes:
    """Minimum and maximum over the last N values (amortised O(1), monotone deques)."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.index = 0
        self._low: deque[tuple[int, float]] = deque()
        self._high: deque[tuple[int, float]] = deque()

    def push(self, value: float) -> None:
        i = self.index
        self.index = i + 1
        low, high, entry = self._low, self._high, (i, value)
        while low and low[-1][1] >= value:
            low.pop()
        low.append(entry)
        while high and high[-1][1] <= value:
            high.pop()
        high.append(entry)
        # every kept index is > i - 1 - size after the previous push: at most the front expires
        old = i - self.size
        if low[0][0] <= old:
            low.popleft()
        if high[0][0] <= old:
            high.popleft()

    @property
    def low(self) -> float:
        return self._low[0][1]

    @property
    def high(self) -> float:
        return self._high[0][1]


@dataclass
class _PhraseState:
    speaking: bool = False
    voice_run: int = 0
    silence_run: int = 0


class PhraseTracker:
    """Frame-level voice activity -> phrases, pauses, accents and questions (causal).

    Shared by the audio and the coefficient trackers. One :meth:`push` per control frame.

    Args:
        rate_hz: control rate [Hz].
    """

    def __init__(self, rate_hz: float = CONTROL_RATE_HZ) -> None:
        self.rate_hz = float(rate_hz)
        self._pause_frames = max(1, math.ceil(MIN_PAUSE_S * rate_hz - WHOLE_NUMBER_SLACK))
        self._onset_frames = max(1, math.ceil(MIN_ONSET_S * rate_hz - WHOLE_NUMBER_SLACK))
        self._state = _PhraseState()
        self._pitch = RunningStats(STATS_TIME_S * rate_hz)
        self._loudness = RunningStats(STATS_TIME_S * rate_hz)
        self._recent: deque[tuple[int, float]] = deque()  # (frame, semitones) of voiced frames
        self._window = max(2, round(max(ACCENT_WINDOW_S, QUESTION_WINDOW_S) * rate_hz))
        self._previous: tuple[float, float] | None = None  # (semitones, energy) of frame k-1
        self._rising = False
        self._last_accent = -(10**9)
        self._frame = 0

    def push(
        self,
        time_s: float,
        voice: bool,
        f0_hz: float,
        energy: float,
        level: float,
        energy_db: float,
    ) -> ProsodyFrame:
        """The prosody of the next frame.

        Args:
            time_s: frame time [s].
            voice: raw voice activity.
            f0_hz: F0 [Hz] or NaN when unvoiced.
            energy: loudness on any monotone scale (dB, or mouth activity) for emphasis.
            level: loudness in [0, 1] for the output.
            energy_db: reported as is.
        """
        k = self._frame
        self._frame += 1
        state = self._state
        voiced = bool(voice and math.isfinite(f0_hz))
        phrase_start = phrase_end = question = False
        if voice:
            state.voice_run += 1
            state.silence_run = 0
            if not state.speaking and state.voice_run >= self._onset_frames:
                state.speaking = phrase_start = True
        else:
            state.voice_run = 0
            state.silence_run += 1
            if state.speaking and state.silence_run >= self._pause_frames:
                state.speaking = False
                phrase_end = True
                question = self._question(k)
        semitones = 12.0 * math.log2(f0_hz / 100.0) if voiced else math.nan
        accent, emphasis = self._accent(k, semitones, energy, voice)
        if voiced:
            self._pitch.push(semitones)
            self._recent.append((k, semitones))
        if voice:
            self._loudness.push(energy)
        while self._recent and self._recent[0][0] <= k - self._window:
            self._recent.popleft()
        f0_z = 0.0
        if voiced and self._pitch.count >= MIN_STATS_FRAMES:
            f0_z = (semitones - self._pitch.mean) / self._pitch.spread(MIN_PITCH_SPREAD_ST)
        return ProsodyFrame(
            float(time_s), float(energy_db), float(level), bool(voice), voiced,
            float(f0_hz) if voiced else math.nan, state.speaking, phrase_start, phrase_end,
            question, accent, emphasis, float(f0_z),
        )  # fmt: skip

    def _accent(self, k: int, semitones: float, energy: float, voice: bool) -> tuple[float, bool]:
        """An accent is confirmed on the frame after an F0 peak (F0 falls or voicing stops)."""
        previous, self._previous = self._previous, (semitones, energy)
        if previous is None or not math.isfinite(previous[0]):
            self._rising = True
            return 0.0, False
        peak, peak_energy = previous
        falling = not math.isfinite(semitones) or semitones < peak
        was_rising = self._rising
        self._rising = not falling
        stats = self._pitch
        if not (falling and was_rising) or stats.count < MIN_STATS_FRAMES:
            return 0.0, False
        if k - 1 - self._last_accent < ACCENT_GAP_S * self.rate_hz:
            return 0.0, False
        spread = stats.spread(MIN_PITCH_SPREAD_ST)
        z = (peak - stats.mean) / spread
        window = [s for i, s in self._recent if i >= k - 1 - ACCENT_WINDOW_S * self.rate_hz]
        floor = min(window) if window else peak
        if z < ACCENT_Z or (peak - floor) / spread < ACCENT_PROMINENCE_Z:
            return 0.0, False
        self._last_accent = k - 1
        loud = self._loudness
        emphasis = bool(
            loud.count >= MIN_STATS_FRAMES
            and loud.std > 0
            and (peak_energy - loud.mean) / loud.std >= EMPHASIS_Z
        )
        return float(z), emphasis

    def _question(self, k: int) -> bool:
        """Whether the phrase that just ended rose in F0 over its final voiced stretch."""
        if not self._recent or self._pitch.count < MIN_STATS_FRAMES:
            return False
        last = self._recent[-1][0]
        span = QUESTION_WINDOW_S * self.rate_hz
        tail = [(i, s) for i, s in self._recent if i > last - span]
        if len(tail) < 4:
            return False
        frames = np.array([i for i, _ in tail], dtype=np.float64)
        values = np.array([s for _, s in tail])
        slope = float(np.polyfit(frames, values, 1)[0])
        rise = slope * (frames[-1] - frames[0])
        return bool(rise / self._pitch.spread(MIN_PITCH_SPREAD_ST) >= QUESTION_RISE_Z)


#: F0 is measured on the audio decimated by 2 (16 -> 8 kHz, :func:`facekit.filters.halfband_taps`): speech F0
#: stays under 500 Hz and its periodicity shows in the harmonics under 3 kHz, so YIN loses
#: nothing there, and each frame's lag search costs a quarter of the full-rate one.
F0_AUDIO_RATE_HZ = AUDIO_RATE_HZ // 2

#: Half-length M of the anti-alias low-pass before decimating (2 M + 1 taps, M odd)
#: [16 kHz samples], and its Kaiser window's beta: flat to about 3 kHz, about 60 dB down
#: from 5 kHz (what folds into 3-4 kHz is above any F0 and its strong harmonics).
HALFBAND_HALF_TAPS = 15
HALFBAND_KAISER_BETA = 6.0


def _normalised(diff: FloatArray, cumulative: FloatArray, lag: int) -> float:
    """YIN's cumulative-mean-normalised difference at ``lag`` (1 where nothing accumulated)."""
    total = cumulative.item(lag - 1)
    return float(diff.item(lag)) * lag / total if total > 0 else 1.0


class ProsodyTracker:
    """Causal prosody from 16 kHz mono audio, one :class:`ProsodyFrame` per control frame.

    Each pushed chunk is low-passed and decimated to 8 kHz once (:func:`facekit.filters.halfband_taps`); a
    frame's energy comes from the 16 kHz audio (a frame-long window centred on it), its F0 from
    YIN on :data:`F0_WINDOWS` 20 ms windows of the 8 kHz audio (median over the voiced ones).
    Every value a frame reads depends only on the audio, never on how it was chunked.

    Args:
        rate_hz: control rate [Hz]; 16000 / rate_hz must be a whole number of samples.

    Raises:
        BehaviourError: a rate that does not divide the audio rate.
    """

    def __init__(self, rate_hz: float = CONTROL_RATE_HZ) -> None:
        hop = AUDIO_RATE_HZ / float(rate_hz)
        if not (math.isfinite(hop) and hop >= 64 and abs(hop - round(hop)) < WHOLE_NUMBER_SLACK):
            raise BehaviourError(
                f"prosody needs a control rate that divides {AUDIO_RATE_HZ} Hz into whole "
                f"frames of >= 64 samples, got {rate_hz!r} Hz"
            )
        self.rate_hz = float(rate_hz)
        self.hop = round(hop)
        low_rate = F0_AUDIO_RATE_HZ
        self.window = round(0.02 * low_rate)  # YIN integration window (20 ms) [8 kHz samples]
        self.min_lag = math.floor(low_rate / F0_RANGE_HZ[1])
        self.max_lag = math.ceil(low_rate / F0_RANGE_HZ[0])
        # the F0 windows tile the frame, evenly spaced by a whole number of samples
        gap = round(self.hop / 2 / F0_WINDOWS)  # [8 kHz samples]
        starts = np.arange(F0_WINDOWS) * gap - ((F0_WINDOWS - 1) * gap + self.window) // 2
        self._first = int(starts.min())  # a frame's F0 span, from its centre [8 kHz samples]
        self._reach_low = int(starts.max()) + self.window + self.max_lag
        self._span = self._reach_low - self._first
        self._starts = (starts - self._first).tolist()  # the windows in the span
        # work arrays, made once (a frame's F0 allocates nothing but the correlations)
        lags, count = self.max_lag + 1, len(self._starts)
        self._squares = np.empty(self._span)
        self._sums = np.zeros(self._span + 1)  # running sum of squares over a span, [0] = 0
        # each window's running sum of squares at each lag: strided views, made once
        item = self._sums.itemsize
        self._sums_low = np.ndarray((count, lags), np.float64, self._sums, 0, (gap * item, item))
        self._sums_high = np.ndarray(
            (count, lags), np.float64, self._sums, self.window * item, (gap * item, item)
        )
        self._energies = np.empty((count, lags))
        self._diff = np.empty((count, lags))
        self._cumulative = np.empty((count, lags - 1))
        # d(t) t / threshold < sum(d(1..t)): YIN's test without a division
        self._scaled = np.empty((count, lags - self.min_lag))
        self._below = np.empty((count, lags - self.min_lag), dtype=bool)
        self._lag_weights = np.arange(self.min_lag, lags, dtype=np.float64) / YIN_THRESHOLD
        # the views a frame's F0 reads, made once: each work array's tested lags and its rows
        self._sums_tail = self._sums[1:]
        self._energy_zero = self._energies[:, :1]
        self._diff_lags = self._diff[:, 1:]
        self._diff_tested = self._diff[:, self.min_lag :]
        self._cumulative_tested = self._cumulative[:, self.min_lag - 1 :]
        self._rows = list(zip(self._diff, self._cumulative, self._below, strict=True))
        self._taps = halfband_taps(HALFBAND_HALF_TAPS, HALFBAND_KAISER_BETA)
        self._half = HALFBAND_HALF_TAPS
        # 16 kHz audio: from the next frame's energy window or the next decimated sample's
        # filter input, whichever is earlier; starts with the silence before 0
        lead = max(self.hop // 2, self._half)
        self._buffer = np.zeros(lead, dtype=np.float64)
        self._offset = -lead  # absolute sample index of _buffer[0]
        self._received = 0
        # 8 kHz audio, from the next frame's F0 span (silence before 0)
        self._low = np.zeros(-min(self._first, 0), dtype=np.float64)
        self._low_offset = -len(self._low)  # absolute 8 kHz index of _low[0]
        self._low_end = 0  # next 8 kHz sample to make
        self._frame = 0
        self._phrases = PhraseTracker(rate_hz)
        self._floor = SlidingExtremes(max(1, round(FLOOR_WINDOW_S * rate_hz)))
        self._level = SlidingExtremes(max(1, round(LEVEL_WINDOW_S * rate_hz)))
        self._voice = False
        self._finished = False

    @property
    def _reach(self) -> int:
        """16 kHz samples past a frame's time it reads (energy window, F0 span + filter)."""
        return max(self.hop - self.hop // 2, 2 * (self._reach_low - 1) + self._half + 1)

    @property
    def latency_s(self) -> float:
        """Audio past a frame's time needed before it is emitted [s]."""
        return self._reach / AUDIO_RATE_HZ

    def push(self, samples: NDArray[np.floating]) -> list[ProsodyFrame]:
        """Add audio; returns the frames that became final.

        Raises:
            BehaviourError: not 1-D, or NaN/infinite samples, or after :meth:`finish`.
        """
        if self._finished:
            raise BehaviourError("the prosody tracker has finished; make a new one")
        data = np.asarray(samples, dtype=np.float64)
        if data.ndim != 1:
            raise BehaviourError(
                f"audio must be (n,) mono samples at 16 kHz, got shape {data.shape}"
            )
        # one reduction: a NaN or infinity makes it non-finite (an overflow of huge finite
        # samples is told apart by the full test)
        if not math.isfinite(float(np.dot(data, data))) and not np.isfinite(data).all():
            raise BehaviourError("audio holds NaN or infinite samples")
        self._buffer = np.concatenate([self._buffer, data])
        self._received += len(data)
        self._decimate(self._received)
        return self._emit(self._received)

    def finish(self) -> list[ProsodyFrame]:
        """End of audio: the remaining frames (one per started control frame)."""
        if self._finished:
            return []
        self._finished = True
        frames = math.ceil(self._received / self.hop)
        pad = max(0, frames * self.hop + self._reach - self._received)
        self._buffer = np.concatenate([self._buffer, np.zeros(pad)])
        self._decimate(self._received + pad)
        return self._emit(self._received + pad, limit=frames)

    def _decimate(self, available: int) -> None:
        """Low-pass and decimate the new audio: every 8 kHz sample whose filter input
        (16 kHz samples ``2 j - M .. 2 j + M``) has arrived, in one pass over the new samples."""
        half = self._half
        start, end = self._low_end, (available - 1 - half) // 2 + 1
        if end <= start:
            return
        buffer, offset = self._buffer, self._offset
        odd = buffer[2 * start - half - offset : 2 * end - 1 + half - offset : 2]
        low = np.correlate(odd, self._taps, "valid")  # the taps at odd offsets (symmetric)
        low += 0.5 * buffer[2 * start - offset : 2 * end - offset : 2]  # the centre tap
        self._low = np.concatenate([self._low, low])
        self._low_end = end

    def _emit(self, available: int, limit: int | None = None) -> list[ProsodyFrame]:
        hop = self.hop
        out: list[ProsodyFrame] = []
        k = self._frame
        while limit is None or k < limit:
            centre = k * hop // 2  # the frame's time [8 kHz samples]
            if available < k * hop + hop - hop // 2 or self._low_end < centre + self._reach_low:
                break  # its audio has not all arrived
            start = k * hop - hop // 2 - self._offset  # a frame-long window centred on it
            window = self._buffer[start : start + hop]
            power = float(np.dot(window, window)) / hop
            energy_db = 10.0 * math.log10(power) if power > 1e-20 else -200.0
            voice, level = self._activity(energy_db)
            # F0 only where there is voice (the phrase logic reads it nowhere else)
            f0 = self._f0(centre) if voice else math.nan
            out.append(self._phrases.push(k / self.rate_hz, voice, f0, energy_db, level, energy_db))
            k += 1
        self._frame = k
        keep = min(k * hop - hop // 2, 2 * self._low_end - self._half)
        if keep > self._offset:
            self._buffer = self._buffer[keep - self._offset :]
            self._offset = keep
        keep_low = k * hop // 2 + self._first
        if keep_low > self._low_offset:
            self._low = self._low[keep_low - self._low_offset :]
            self._low_offset = keep_low
        return out

    def _f0(self, centre: int) -> float:
        """F0 [Hz, NaN unvoiced] of the frame at 8 kHz sample ``centre``: the median over its
        YIN windows, voiced over at least half of them.

        YIN (de Cheveigne & Kawahara 2002) on each window: the difference function from the
        window's energy at each lag (a running sum of squares) and its direct autocorrelation
        (``np.correlate``: the band of lags is short); the first lag whose
        cumulative-mean-normalised difference is under :data:`YIN_THRESHOLD` (tested as
        ``d(t) t < threshold * sum(d(1..t))``, no division), then down to the bottom of that
        dip and a parabola through its neighbours.
        """
        begin = centre + self._first - self._low_offset
        span = self._low[begin : begin + self._span]
        energies, diff = self._energies, self._diff
        np.multiply(span, span, out=self._squares)
        np.add.accumulate(self._squares, out=self._sums_tail)  # cumsum without its wrappers
        np.subtract(self._sums_high, self._sums_low, out=energies)  # energy at each lag
        window, max_lag, min_lag = self.window, self.max_lag, self.min_lag
        for row, first in enumerate(self._starts):  # each window against each of its lags
            diff[row] = np.correlate(
                span[first : first + window + max_lag], span[first : first + window], "valid"
            )
        diff *= -2.0
        diff += energies
        diff += self._energy_zero
        np.maximum(diff, 0.0, out=diff)
        # [:, t - 1]: the sum of d(1..t)
        np.add.accumulate(self._diff_lags, axis=1, out=self._cumulative)
        below = self._below
        np.multiply(self._diff_tested, self._lag_weights, out=self._scaled)
        np.less(self._scaled, self._cumulative_tested, out=below)
        dips = below.argmax(axis=1).tolist()
        pitches = []
        for (d, c, flags), index in zip(self._rows, dips, strict=True):
            if not flags.item(index):  # never under the threshold: unvoiced
                continue
            lag = min_lag + index
            value = _normalised(d, c, lag)
            if index == 0 and _normalised(d, c, lag - 1) < value:
                # the dip's bottom lies below the range (an F0 above it): the next dip
                rise = int(flags.argmin())  # the first lag back over the threshold
                if not flags.item(rise):
                    index = rise + int(flags[rise:].argmax())
                if not flags.item(rise) and flags.item(index):
                    lag = min_lag + index
                    value = _normalised(d, c, lag)
                else:  # no dip inside the range
                    continue
            while lag < max_lag:  # down to the bottom of the dip
                after = _normalised(d, c, lag + 1)
                if after >= value:
                    break
                lag, value = lag + 1, after
            shift = 0.0
            if lag < max_lag:  # a parabola through the bottom and its neighbours
                left, right = _normalised(d, c, lag - 1), _normalised(d, c, lag + 1)
                denominator = left - 2.0 * value + right
                if denominator > 0:
                    shift = min(max(0.5 * (left - right) / denominator, -1.0), 1.0)
            pitches.append(F0_AUDIO_RATE_HZ / (lag + shift))
        if len(pitches) < (F0_WINDOWS + 1) // 2:
            return math.nan
        pitches.sort()
        middle = len(pitches) // 2
        return (
            pitches[middle] if len(pitches) % 2 else 0.5 * (pitches[middle - 1] + pitches[middle])
        )

    def _activity(self, energy_db: float) -> tuple[bool, float]:
        """Voice activity (with hysteresis) and loudness in [0, 1] of the next frame."""
        self._floor.push(energy_db)
        self._level.push(energy_db)
        floor, top = self._floor.low, self._level.high
        span = max(top - floor, 0.0)
        on = floor + max(MIN_SNR_DB, ACTIVITY_FRACTION * span)
        off = floor + 0.7 * (on - floor)  # hysteresis: once speaking, a dip must go deeper
        self._voice = energy_db > (off if self._voice else on)
        level = 0.0 if span <= 0 else min(1.0, max(0.0, (energy_db - floor) / span))
        return self._voice, level


def track_prosody(
    samples: NDArray[np.floating], rate_hz: float = CONTROL_RATE_HZ
) -> list[ProsodyFrame]:
    """Prosody of a whole recording (the streaming tracker run over it in one chunk).

    Args:
        samples: (n,) 16 kHz mono audio.
        rate_hz: control rate [Hz].

    Returns:
        ``ceil(n / (16000 / rate_hz))`` frames, frame ``k`` at ``k / rate_hz`` seconds.
    """
    tracker = ProsodyTracker(rate_hz)
    frames = tracker.push(samples)
    return frames + tracker.finish()


#: Channels whose motion shows speech when there is no audio, with their weights.
MOUTH_ACTIVITY_WEIGHTS: dict[str, float] = {
    "jawOpen": 1.0, "mouthClose": 0.5, "mouthFunnel": 0.5, "mouthPucker": 0.5,
    "mouthLowerDownLeft": 0.25, "mouthLowerDownRight": 0.25, "mouthUpperUpLeft": 0.25,
    "mouthUpperUpRight": 0.25, "mouthPressLeft": 0.25, "mouthPressRight": 0.25,
    "mouthRollLower": 0.25, "mouthRollUpper": 0.25,
}  # fmt: skip

#: Mouth motion (weighted coefficient change per second) below which the mouth is still,
#: whatever the recent peak: coefficients move by far more than this in speech [1/s].
STILL_MOTION_PER_S = 0.1

#: Mouth motion is averaged over this window [s] (a syllable).
MOTION_WINDOW_S = 0.2


class MouthActivityTracker:
    """Speaking inferred from the jaw and mouth coefficients (no audio), causal.

    The motion of a weighted mouth-opening signal (its mean absolute change over a syllable)
    is speech when it exceeds :data:`ACTIVITY_FRACTION` of its recent peak and an absolute
    stillness floor. No F0: accents come from peaks of the opening itself (loud syllables open
    wide), questions are never detected.

    Args:
        rate_hz: control rate [Hz].
    """

    def __init__(self, rate_hz: float = CONTROL_RATE_HZ) -> None:
        self.rate_hz = float(rate_hz)
        self._columns = np.array([BLENDSHAPE_NAMES.index(n) for n in MOUTH_ACTIVITY_WEIGHTS])
        self._weights = np.array(list(MOUTH_ACTIVITY_WEIGHTS.values()))
        self._pairs = [
            (int(c), float(w)) for c, w in zip(self._columns, self._weights, strict=True)
        ]
        self._motion: deque[float] = deque(maxlen=max(1, round(MOTION_WINDOW_S * rate_hz)))
        self._peak = SlidingExtremes(max(1, round(LEVEL_WINDOW_S * rate_hz)))
        self._previous: float | None = None
        self._phrases = PhraseTracker(rate_hz)
        self._frame = 0
        self._voice = False
        self._opening = 0.0

    def moving(self, coefficients: FloatArray | list[float]) -> bool:
        """Advance the motion detector by one frame; True while the mouth moves like speech.

        (Use either this alone, where another source gives the prosody, or :meth:`push`.)
        """
        values = (
            coefficients if isinstance(coefficients, list) else np.asarray(coefficients).tolist()
        )
        opening = 0.0
        for column, weight in self._pairs:
            value = values[column]
            opening += (1.0 if value > 1.0 else (0.0 if value < 0.0 else value)) * weight
        change = 0.0 if self._previous is None else abs(opening - self._previous)
        self._previous = opening
        self._opening = opening
        self._motion.append(change * self.rate_hz)
        motion = sum(self._motion) / len(self._motion)
        self._peak.push(motion)
        threshold = max(STILL_MOTION_PER_S, ACTIVITY_FRACTION * self._peak.high)
        self._voice = motion > (0.7 * threshold if self._voice else threshold)
        return self._voice

    def push(self, coefficients: FloatArray | list[float]) -> ProsodyFrame:
        """The prosody of the next frame from its (51,) coefficients (array or list)."""
        voice = self.moving(coefficients)
        opening = self._opening
        level = min(1.0, max(0.0, opening))
        # a wide opening stands for a loud syllable: its peaks stand in for F0 accents
        pseudo_f0 = 100.0 * 2.0 ** (opening * 2.0) if voice else math.nan
        k = self._frame
        self._frame += 1
        frame = self._phrases.push(k / self.rate_hz, voice, pseudo_f0, opening, level, math.nan)
        f = frame  # without F0: no voicing, no questions, no F0 z-score
        return ProsodyFrame(
            f.time_s, f.energy_db, f.level, f.voice, False, math.nan, f.speaking,
            f.phrase_start, f.phrase_end, False, f.accent, f.emphasis, 0.0,
        )  # fmt: skip
