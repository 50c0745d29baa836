"""Causal prosody: voice activity, energy, F0, pauses, phrases, accents and questions.

Two sources, one output (:class:`ProsodyFrame`, one per control frame):

* :class:`ProsodyTracker`: 16 kHz mono float audio, pushed in chunks of any size. Frame ``k``
  (time ``k / rate``) is analysed from a 2-frame window centred on it; F0 by YIN
  (de Cheveigne & Kawahara 2002) on two half-frame windows, so a frame is final once about
  45 ms of audio past it have arrived. The output does not depend on how the audio was
  chunked, and :func:`track_prosody` (offline) is the same tracker over the whole signal.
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

#: Frames analysed together (vectorised) when several are ready at once.
_BLOCK_FRAMES = 64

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


class _RunningStats:
    """Exponentially weighted mean and variance (time constant in frames)."""

    def __init__(self, frames: float) -> None:
        self.alpha = 1.0 / max(frames, 1.0)
        self.count = 0
        self.mean = 0.0
        self.var = 0.0

    def push(self, value: float) -> None:
        self.count += 1
        if self.count == 1:
            self.mean, self.var = value, 0.0
            return
        alpha = max(self.alpha, 1.0 / self.count)  # plain averages until the window fills
        delta = value - self.mean
        self.mean += alpha * delta
        self.var = (1.0 - alpha) * (self.var + alpha * delta * delta)

    @property
    def std(self) -> float:
        return math.sqrt(max(self.var, 0.0))

    def spread(self, floor: float) -> float:
        """The standard deviation, at least ``floor``."""
        return max(self.std, floor)


class SlidingExtremes:
    """Minimum and maximum over the last N values (amortised O(1), monotone deques)."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.index = 0
        self._low: deque[tuple[int, float]] = deque()
        self._high: deque[tuple[int, float]] = deque()

    def push(self, value: float) -> None:
        i = self.index
        self.index += 1
        while self._low and self._low[-1][1] >= value:
            self._low.pop()
        self._low.append((i, value))
        while self._high and self._high[-1][1] <= value:
            self._high.pop()
        self._high.append((i, value))
        while self._low[0][0] <= i - self.size:
            self._low.popleft()
        while self._high[0][0] <= i - self.size:
            self._high.popleft()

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
        self._pitch = _RunningStats(STATS_TIME_S * rate_hz)
        self._loudness = _RunningStats(STATS_TIME_S * rate_hz)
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


_LAG_WEIGHTS: dict[tuple[int, int], FloatArray] = {}


def _lag_weights(low: int, high: int) -> FloatArray:
    """The lags ``low .. high`` as floats (cached: the same every frame)."""
    weights = _LAG_WEIGHTS.get((low, high))
    if weights is None:
        weights = _LAG_WEIGHTS[(low, high)] = np.arange(low, high + 1, dtype=np.float64)
    return weights


def _yin(segments: FloatArray, window: int, min_lag: int, max_lag: int) -> list[float]:
    """YIN on S segments of ``window + max_lag`` samples: S F0 values [Hz] (NaN unvoiced).

    The autocorrelation is direct (``np.correlate`` per segment: the band of lags is short,
    so this is cheaper than FFTs and does not depend on how segments are batched); the
    difference function and its cumulative-mean normalisation are vectorised over the
    segments; the dip search finds the first lag under :data:`YIN_THRESHOLD`, walks down to
    the bottom of that dip and fits a parabola through its neighbours.
    """
    count, length = segments.shape
    corr = np.empty((count, max_lag + 1))
    for row, segment in enumerate(segments):  # the window against each lag of its segment
        corr[row] = np.correlate(segment, segment[:window], "valid")
    squares = np.empty((count, length + 1))
    squares[:, 0] = 0.0
    np.cumsum(segments * segments, axis=1, out=squares[:, 1:])
    # the window's energy at each lag (slices of the running sum of squares)
    diff = squares[:, window : window + max_lag + 1] - squares[:, : max_lag + 1]
    diff += squares[:, window : window + 1]
    corr *= 2.0
    diff -= corr
    np.maximum(diff, 0.0, out=diff)
    cumulative = np.cumsum(diff[:, 1:], axis=1)
    # the cumulative-mean-normalised difference over the lags the dip search reads
    # (min_lag - 1 .. max_lag); 1 where nothing has accumulated yet
    low = min_lag - 1
    band = cumulative[:, low - 1 :]
    normalised = np.ones_like(band)
    np.divide(diff[:, low:] * _lag_weights(low, max_lag), band, out=normalised, where=band > 0)
    f0 = []
    first, last = min_lag - low, max_lag - low  # the search range, as indices of a row
    below = normalised[:, first:] < YIN_THRESHOLD
    dips = np.where(below.any(axis=1), below.argmax(axis=1) + first, -1).tolist()
    for i, row in zip(dips, normalised.tolist(), strict=True):  # row[i] is lag low + i
        if i < 0:  # never under the threshold: unvoiced
            f0.append(math.nan)
            continue
        while i < last and row[i + 1] < row[i]:  # down to the bottom of the dip
            i += 1
        shift = 0.0
        if i < last:  # a parabola through the bottom and its neighbours (lag >= min_lag - 1)
            left, centre, right = row[i - 1], row[i], row[i + 1]
            denominator = left - 2.0 * centre + right
            if denominator > 0:
                shift = min(max(0.5 * (left - right) / denominator, -1.0), 1.0)
        f0.append(AUDIO_RATE_HZ / (i + low + shift))
    return f0


class ProsodyTracker:
    """Causal prosody from 16 kHz mono audio, one :class:`ProsodyFrame` per control frame.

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
        self.sub = self.hop // F0_WINDOWS  # the F0 windows tile the frame
        self.window = round(0.02 * AUDIO_RATE_HZ)  # YIN integration window (20 ms)
        self.min_lag = math.floor(AUDIO_RATE_HZ / F0_RANGE_HZ[1])
        self.max_lag = math.ceil(AUDIO_RATE_HZ / F0_RANGE_HZ[0])
        offsets = (np.arange(F0_WINDOWS) - (F0_WINDOWS - 1) / 2) * self.sub  # their centres
        self._starts = np.round(offsets - self.window / 2).astype(np.int64)
        self._reach = int(self._starts.max()) + self.window + self.max_lag
        # the audio a frame reads before its time; the buffer starts with that much silence
        self._lead = max(self.hop // 2, -int(self._starts.min()))
        self._buffer = np.zeros(self._lead, dtype=np.float64)
        self._offset = -self._lead  # absolute sample index of _buffer[0]
        self._received = 0
        self._frame = 0
        self._phrases = PhraseTracker(rate_hz)
        self._floor = SlidingExtremes(max(1, round(FLOOR_WINDOW_S * rate_hz)))
        self._level = SlidingExtremes(max(1, round(LEVEL_WINDOW_S * rate_hz)))
        self._voice = False
        self._finished = False

    @property
    def latency_s(self) -> float:
        """Audio past a frame's time needed before it is emitted [s]."""
        return max(self._reach, self.hop) / AUDIO_RATE_HZ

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
        if not np.all(np.isfinite(data)):
            raise BehaviourError("audio holds NaN or infinite samples")
        self._buffer = np.concatenate([self._buffer, data])
        self._received += len(data)
        return self._emit(self._received)

    def finish(self) -> list[ProsodyFrame]:
        """End of audio: the remaining frames (one per started control frame)."""
        if self._finished:
            return []
        self._finished = True
        frames = math.ceil(self._received / self.hop)
        pad = max(0, frames * self.hop + max(self._reach, self.hop) - self._received)
        self._buffer = np.concatenate([self._buffer, np.zeros(pad)])
        return self._emit(self._received + pad, limit=frames)

    def _emit(self, available: int, limit: int | None = None) -> list[ProsodyFrame]:
        reach = max(self._reach, self.hop)
        last = (available - reach) // self.hop  # the last frame whose audio has all arrived
        if limit is not None:
            last = min(last, limit - 1)
        out: list[ProsodyFrame] = []
        first = self._frame
        for block in range(first, last + 1, _BLOCK_FRAMES):
            frames = range(block, min(block + _BLOCK_FRAMES, last + 1))
            energies = self._energy(block, len(frames))
            states = [self._activity(e) for e in energies]
            # F0 only where there is voice (the phrase logic reads it nowhere else)
            voiced = [k for k, (voice, _) in zip(frames, states, strict=True) if voice]
            pitch = dict(zip(voiced, self._f0(voiced), strict=True))
            for k, energy_db, (voice, level) in zip(frames, energies, states, strict=True):
                f0 = pitch[k] if voice else math.nan
                out.append(
                    self._phrases.push(k / self.rate_hz, voice, f0, energy_db, level, energy_db)
                )
        self._frame = max(first, last + 1)
        drop = self._frame * self.hop - self._lead - self._offset
        if drop > 0:
            self._buffer = self._buffer[drop:]
            self._offset += drop
        return out

    def _energy(self, first: int, count: int) -> list[float]:
        """Energy [dB] of ``count`` frames from ``first`` (a frame-long window centred on
        each: consecutive windows tile the buffer)."""
        start = first * self.hop - self.hop // 2 - self._offset
        windows = self._buffer[start : start + count * self.hop].reshape(count, self.hop)
        rms = np.sqrt(np.mean(windows * windows, axis=1))
        energy: list[float] = (20.0 * np.log10(np.maximum(rms, 1e-10))).tolist()
        return energy

    def _f0(self, frames: list[int]) -> list[float]:
        """F0 [Hz, NaN unvoiced] of frames: the median over the frame's YIN windows."""
        if not frames:
            return []
        length = self.window + self.max_lag
        buffer = self._buffer  # contiguous: every window of it, as a read-only view
        step = buffer.itemsize
        every = np.ndarray(
            (len(buffer) - length + 1, length), buffer.dtype, buffer, 0, (step, step)
        )
        every.flags.writeable = False
        starts = [k * self.hop + s - self._offset for k in frames for s in self._starts.tolist()]
        pitches = _yin(every[starts], self.window, self.min_lag, self.max_lag)
        windows = len(self._starts)
        needed = (F0_WINDOWS + 1) // 2  # voiced over at least half the frame
        f0 = []
        for row in range(len(frames)):
            found = sorted(v for v in pitches[row * windows : (row + 1) * windows] if v == v)
            middle = len(found) // 2
            if len(found) < needed:
                f0.append(math.nan)
            else:
                f0.append(
                    found[middle] if len(found) % 2 else 0.5 * (found[middle - 1] + found[middle])
                )
        return f0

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
            opening += min(max(values[column], 0.0), 1.0) * weight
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
