"""Acoustic cues of mouth opening, weighted by their reliability, added to the network's opening.

The default network (:mod:`.default_model`) follows the voices it was trained on closely and
others less; two acoustic cues follow the jaw in any voice, language or song, and carry
information the network does not (their errors differ from its errors):

* **loudness**: the amplitude of the 250-2500 Hz mel bands above the noise floor (vowels are
  loud there, and louder the wider the mouth);
* **first formant**: the power-weighted mean frequency of the 250-1100 Hz mel bands above the
  noise floor: F1 rises as the jaw opens, whatever the loudness.

Each is made robust and weighted by what the input says about its reliability, causally, so
that a stream and a whole file give the same frames:

* a **noise floor** per band (the minimum over the last :attr:`OpeningCueParams.noise_window_s`
  of the band power, smoothed over two frames: minimum statistics) is subtracted from the
  power before either cue is computed, so steady noise and a room's hum do not read as speech;
* the formant cue of each frame is weighted by its band's signal-to-noise ratio, ``snr / (1 +
  snr)``: a formant in a pause or under noise is noise;
* each cue is standardised by its running mean and spread over the recording's non-silent
  frames (cumulative at first, then exponential over :attr:`OpeningCueParams.time_s`);
* the **recording's SNR**: the formant band's peak signal-to-noise ratio (following the best
  recent frame, falling 3 dB/s) scales the whole term, from nothing at
  ``snr_range_db[0]`` to fully at ``snr_range_db[1]``: in a noisy recording both cues are
  mostly noise, and the network, trained on noisy speech, is the better judge;
* the **network's confidence**: how much its openness moves from frame to frame (running mean
  of the absolute change, over the same time) relative to how much it moves on speech it follows
  (:attr:`OpeningCueParams.confident_motion`, measured on held-out synthetic speech); where it
  moves less (a voice, language or song it does not follow) the acoustic cues count more: their
  term is divided by the confidence (at least :attr:`OpeningCueParams.min_confidence`).

The sum ``loudness_weight * z_loudness + formant_weight * snr_weight * z_formant``, divided by
the confidence and scaled by the network's own running openness spread, is added along the
articulator's opening direction (:data:`.visemes.OPENING`: jaw, lower and upper lip), before the
closures (:func:`.default_model.close_lips`) are blended in, so that b, m, p still close.
The weights were chosen on held-out synthetic speech (``benchmarks/bench_speech_default.py``),
never on the reference clips.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import SpeechError
from ..filters import RunningStats
from .acoustic import NUM_BANDS, PEAK_FALL_DB_PER_S, SILENCE_LEVEL, subframe_levels
from .audio import SPEECH_RATE_HZ
from .frontends.base import FEATURE_RATE_HZ
from .frontends.mel import FFT_SIZE, mel_filter_bank
from .visemes import OPENING

#: Frames of the two-frame power smoothing before the noise floor's minimum (weight of the new
#: frame: an exponential average over about 40-80 ms).
_SMOOTHING = 0.5


@dataclass(frozen=True)
class OpeningCueParams:
    """How the acoustic cues are computed and weighted.

    Attributes:
        loudness_weight: weight of the standardised loudness cue against the network's
            standardised openness (1).
        formant_weight: weight of the standardised first-formant cue.
        loudness_band_hz: (low, high) band of the loudness cue [Hz].
        formant_band_hz: (low, high) band of the first-formant cue [Hz].
        time_s: time constant of the running statistics (cues, network openness and motion) [s].
        noise_window_s: the noise floor is the band power's minimum over this long [s].
        confident_motion: the network's mean frame-to-frame openness change on speech it
            follows: the median over clean held-out synthetic utterances (eSpeak NG and
            Festival 0.120, Flite slt 0.118; in noise and rooms 0.067-0.080, jobs_speech_1
            0.078, mawanglang 0.078, song_1 0.051; measured once while choosing it, not
            printed by a benchmark) [openness / frame].
        min_confidence: lower bound of the confidence (the acoustic term grows by at most its
            inverse).
        snr_range_db: (none, full) recording SNR [dB] over which the cues' term rises from
            nothing to its full weight (chosen on held-out augmented speech: the 10th
            percentile of r in noise, 0.21 without it, 0.26 with it, as
            ``benchmarks/bench_speech_default.py`` prints it; the 20 and 40 dB ends were set
            by hand, not swept).
    """

    loudness_weight: float = 0.25
    formant_weight: float = 0.5
    loudness_band_hz: tuple[float, float] = (250.0, 2500.0)
    formant_band_hz: tuple[float, float] = (250.0, 1100.0)
    time_s: float = 10.0
    noise_window_s: float = 2.0
    confident_motion: float = 0.12
    min_confidence: float = 0.4
    snr_range_db: tuple[float, float] = (20.0, 40.0)

    def __post_init__(self) -> None:
        for name in ("loudness_weight", "formant_weight"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise SpeechError(f"{name} must be a finite number >= 0, got {value}")
        nyquist = SPEECH_RATE_HZ / 2
        for name in ("loudness_band_hz", "formant_band_hz"):
            band = getattr(self, name)
            if len(band) != 2 or not (0 <= band[0] < band[1] <= nyquist):
                raise SpeechError(
                    f"{name} must be (low, high) with 0 <= low < high <= {nyquist:g} Hz, got {band}"
                )
            if not np.any(_band_mask(band)):
                raise SpeechError(f"{name} {band} holds no mel band centre")
        for name in ("time_s", "noise_window_s", "confident_motion"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise SpeechError(f"{name} must be a finite number > 0, got {value}")
        low, high = self.snr_range_db
        if not (np.isfinite(low) and np.isfinite(high) and low < high):
            raise SpeechError(
                f"snr_range_db must be (none, full) dB with none < full, got {self.snr_range_db}"
            )
        if not 0 < self.min_confidence <= 1:
            raise SpeechError(f"min_confidence must lie in (0, 1], got {self.min_confidence}")


def band_centres_hz() -> NDArray[np.float64]:
    """(40,) centre of mass of each mel band of the default model's front-end [Hz]."""
    bank = mel_filter_bank(NUM_BANDS)
    bins = np.linspace(0.0, SPEECH_RATE_HZ / 2, FFT_SIZE // 2 + 1)
    return np.asarray((bank * bins).sum(axis=1) / bank.sum(axis=1))


def _band_mask(band: tuple[float, float]) -> NDArray[np.bool_]:
    centres = band_centres_hz()
    return (centres >= band[0]) & (centres <= band[1])


@functools.cache
def opening_direction() -> NDArray[np.float64]:
    """(51,) the articulator's opening direction (:data:`.visemes.OPENING`), read-only (built
    once: the stream's pre-onset opening reads it every chunk)."""
    direction = np.zeros(NUM_BLENDSHAPES)
    for name, gain in OPENING.items():
        direction[BLENDSHAPE_NAMES.index(name)] = gain
    direction.setflags(write=False)
    return direction


class CueFrames:
    """The raw cues of each frame (:meth:`OpeningCues.push`), before standardisation.

    Attributes:
        loudness: (n,) amplitude above the noise floor in the loudness band.
        formant: (n,) first-formant cue [Hz]; NaN where the band holds nothing above the floor.
        snr: (n,) power above the noise floor over the floor, in the formant band.
        active: (n,) the frame is not digital silence or padding.
    """

    def __init__(self) -> None:
        self.loudness = np.zeros(0)
        self.formant = np.zeros(0)
        self.snr = np.zeros(0)
        self.active = np.zeros(0, bool)

    def extend(self, loudness: NDArray, formant: NDArray, snr: NDArray, active: NDArray) -> None:
        self.loudness = np.concatenate([self.loudness, loudness])
        self.formant = np.concatenate([self.formant, formant])
        self.snr = np.concatenate([self.snr, snr])
        self.active = np.concatenate([self.active, active])

    def take(self, n: int) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        out = (self.loudness[:n], self.formant[:n], self.snr[:n], self.active[:n])
        self.loudness, self.formant = self.loudness[n:], self.formant[n:]
        self.snr, self.active = self.snr[n:], self.active[n:]
        return out

    def __len__(self) -> int:
        return len(self.loudness)


@dataclass
class OpeningCues:
    """Causal, chunked: log-mel frames in (:meth:`push`), the network's frames opened by the
    acoustic cues out (:meth:`apply`), frame by frame in order.

    Attributes:
        params: the cues' bands, weights and time constants.
        queued: the raw cues of the frames pushed and not yet applied (set up on creation).
    """

    params: OpeningCueParams = field(default_factory=OpeningCueParams)

    def __post_init__(self) -> None:
        p = self.params
        self._loud_band = _band_mask(p.loudness_band_hz)
        self._formant_band = _band_mask(p.formant_band_hz)
        self._formant_hz = band_centres_hz()[self._formant_band]
        self._window = max(1, round(p.noise_window_s * FEATURE_RATE_HZ))
        self._history = np.zeros((0, NUM_BANDS))  # smoothed power of the last window - 1 frames
        self._smoothed: NDArray[np.float64] | None = None
        self.queued = CueFrames()
        frames = p.time_s * FEATURE_RATE_HZ
        self._loudness = RunningStats(frames)
        self._formant = RunningStats(frames)
        self._openness = RunningStats(frames)
        self._motion = RunningStats(frames)
        self._last_openness: float | None = None
        self._peak_snr_db: float | None = None
        self._direction = opening_direction()
        self._direction_norm = float(self._direction @ self._direction)

    @property
    def pending(self) -> int:
        """Frames pushed and not yet applied."""
        return len(self.queued)

    def push(self, log_mel: NDArray[np.floating]) -> None:
        """Take (n, 160) stacked log-mel frames (4 sub-frames x 40 bands, natural-log power).

        Raises:
            SpeechError: frames of another shape.
        """
        sub, levels = subframe_levels(log_mel, "n")
        if len(sub) == 0:
            return
        level = levels.max(axis=1)
        power = np.exp(sub).mean(axis=1)  # (n, 40)
        smoothed = np.empty_like(power)
        acc = power[0].copy() if self._smoothed is None else self._smoothed
        for t in range(len(power)):
            acc = _SMOOTHING * acc + (1.0 - _SMOOTHING) * power[t]
            smoothed[t] = acc
        self._smoothed = acc
        stacked = np.concatenate([self._history, smoothed])
        windows = np.lib.stride_tricks.sliding_window_view(
            np.pad(stacked, ((self._window - 1 - len(self._history), 0), (0, 0)), mode="edge"),
            self._window,
            axis=0,
        )
        floor = windows[-len(power) :].min(axis=2)  # (n, 40)
        self._history = stacked[-(self._window - 1) :] if self._window > 1 else stacked[:0]
        above = np.maximum(power - floor, 0.0)
        loudness = np.sqrt(above[:, self._loud_band].sum(axis=1))
        formant_power = above[:, self._formant_band]
        total = formant_power.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            formant = np.where(total > 0, formant_power @ self._formant_hz / total, np.nan)
            snr = total / floor[:, self._formant_band].sum(axis=1)
        self.queued.extend(loudness, formant, np.nan_to_num(snr), level >= SILENCE_LEVEL)

    def apply(self, values: NDArray[np.floating]) -> NDArray[np.float64]:
        """(n, 51) the network's next n frames, opened by the acoustic cues (in [0, 1]).

        Raises:
            SpeechError: values of another shape, or more frames than were pushed.
        """
        v = np.array(values, np.float64)
        if v.ndim != 2 or v.shape[1] != NUM_BLENDSHAPES:
            raise SpeechError(f"values must be (n, {NUM_BLENDSHAPES}), got {v.shape}")
        if len(v) > len(self.queued):
            raise SpeechError(
                f"{len(v)} frames to open but only {len(self.queued)} frames of audio pushed"
            )
        loudness, formant, snr, active = self.queued.take(len(v))
        openness = v @ self._direction / self._direction_norm
        p = self.params
        term = np.zeros(len(v))
        for t in range(len(v)):
            if active[t]:
                self._loudness.push(float(loudness[t]))
                self._openness.push(float(openness[t]))
                if self._last_openness is not None:
                    self._motion.push(abs(float(openness[t]) - self._last_openness))
                if np.isfinite(formant[t]):
                    self._formant.push(float(formant[t]))
                snr_db = 10.0 * float(np.log10(max(float(snr[t]), 1e-10)))
                previous = self._peak_snr_db
                fall = PEAK_FALL_DB_PER_S / FEATURE_RATE_HZ  # as the live normaliser's peak
                self._peak_snr_db = snr_db if previous is None else max(snr_db, previous - fall)
            self._last_openness = float(openness[t])
            cue = p.loudness_weight * self._loudness.z(float(loudness[t]))
            if active[t] and np.isfinite(formant[t]):
                reliability = snr[t] / (1.0 + snr[t])
                cue += p.formant_weight * reliability * self._formant.z(float(formant[t]))
            motion = self._motion.mean if self._motion.count else None
            confidence = 1.0 if motion is None else motion / p.confident_motion
            confidence = min(1.0, max(p.min_confidence, confidence))
            low, high = p.snr_range_db
            clean = 0.0 if self._peak_snr_db is None else (self._peak_snr_db - low) / (high - low)
            term[t] = (
                float(np.sqrt(self._openness.var)) * cue / confidence * min(1.0, max(0.0, clean))
            )
        return np.clip(v + term[:, None] * self._direction[None, :], 0.0, 1.0)
