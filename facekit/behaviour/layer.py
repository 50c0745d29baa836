"""The behaviour layer: one object that adds life to a coefficient stream, frame by frame.

:class:`Behaviour` sits between the coefficients (from speech, a file or Live Link) and the
runtime. :meth:`Behaviour.step` takes one control frame (51 coefficients and an optional head
pose) and its prosody, and returns the frame with blinks, gaze, brow raises, head motion,
breathing and the current emotion added; it is causal (no look-ahead) and seeded (one numpy
generator per gesture, spawned from the configuration's seed, so switching one gesture off
leaves the others' timing as it was). :meth:`Behaviour.apply` runs the same steps over a whole
sequence, so offline and streaming give identical frames.

What the layer writes:

* ``eyeBlinkLeft/Right`` (and a slight ``eyeSquint``), combined with the input by maximum, so
  a blink already in the input is kept;
* ``eyeLook*``: the input's eye angles plus the layer's gaze (in degrees, through the robot's
  own eye reach per unit), and the eye rotation (``eye_pose``, radians);
* ``browInnerUp``/``browOuterUp*``, ``noseSneer*`` (breathing): soft maximum with the input;
* the head pose (yaw, pitch, roll [rad]): input plus the layer's motion, inside the neck's range;
* the emotion (:func:`facekit.behaviour.emotion.blend_emotion`).

Every other channel passes through unchanged, bit for bit; with every gesture off (and no
emotion) the layer returns its input.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, NUM_BLENDSHAPES
from ..errors import BehaviourError
from ..spec.model import RobotSpec
from ..tolerances import TIME_SLACK_S
from .blinks import BlinkGenerator, blink_timing
from .brows import BrowGenerator
from .config import BehaviourConfig
from .emotion import (
    EMOTIONS,
    EXPRESSION_MATRIX,
    EmotionState,
    EmotionTimeline,
    ExpressionBlend,
    check_ramp,
    emotion_mix,
    lip_opening,
    mix_valence_arousal,
    valence_arousal_mix,
)
from .gaze import EyeLook, GazeGenerator, target_angles
from .head import HeadMotion
from .idle import Breathing
from .prosody import (
    LEVEL_WINDOW_S,
    MouthActivityTracker,
    ProsodyFrame,
    SlidingExtremes,
    silent_frame,
)
from .robot import RobotCapabilities, robot_capabilities

FloatArray = NDArray[np.float64]

#: Gesture amplitude and blink rate per unit of arousal (arousal in [-1, 1]) [-].
AROUSAL_GAIN = 0.3

#: How far a sad face lowers its gaze and head at full intensity [deg].
SAD_GAZE_DOWN_DEG = 6.0
SAD_HEAD_DOWN_DEG = 3.0

_C = {n: i for i, n in enumerate(BLENDSHAPE_NAMES)}
_BLINK = (_C["eyeBlinkLeft"], _C["eyeBlinkRight"])
_SQUINT = (_C["eyeSquintLeft"], _C["eyeSquintRight"])
_BROWS = (_C["browInnerUp"], _C["browOuterUpLeft"], _C["browOuterUpRight"])
_BROW_SHARE = (1.0, 0.8, 0.8)
_NOSE = (_C["noseSneerLeft"], _C["noseSneerRight"])
_SAD = EMOTIONS.index("sad")


def _soft(value: float, limit: float) -> float:
    """``limit * tanh(value / limit)``: a soft saturation that never reaches the limit."""
    return limit * math.tanh(value / limit) if limit > 0.0 else 0.0


class BehaviourFrame(NamedTuple):
    """One control frame with behaviour added.

    Attributes:
        values: (51,) coefficients in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
        head_pose: (3,) head yaw, pitch, roll [rad] (pitch positive down).
        eye_pose: (6,) left then right eye yaw, pitch, roll [rad] (the eye-in-head rotation
            the eyeLook coefficients show), or None when the layer leaves the eyes alone.
    """

    values: FloatArray
    head_pose: FloatArray
    eye_pose: FloatArray | None


class BehaviourTrack(NamedTuple):
    """A whole sequence with behaviour added.

    Attributes:
        values: (T, 51) coefficients.
        head_pose: (T, 3) [rad].
        eye_pose: (T, 6) [rad], or None.
    """

    values: FloatArray
    head_pose: FloatArray
    eye_pose: FloatArray | None


def _frame_arrays(
    values: object, head_pose: object, eye_pose: object
) -> tuple[FloatArray, list[float], list[float], FloatArray | None]:
    """A frame's inputs checked: (51,) coefficients as an array and as floats, the head pose
    as 3 floats, the eye pose (6,) or None."""
    if (
        type(values) is np.ndarray
        and values.dtype == np.float64
        and values.shape == (NUM_BLENDSHAPES,)
    ):
        coefficients = values  # read only: the output is a copy
    else:
        try:
            coefficients = np.array(values, dtype=np.float64)
        except (TypeError, ValueError):
            raise BehaviourError(
                f"a frame's coefficients must be {NUM_BLENDSHAPES} numbers"
            ) from None
    listed: list[float] = coefficients.tolist() if coefficients.ndim == 1 else []
    # a finite sum means every value is finite (a NaN or infinity makes it non-finite; an
    # overflow of huge finite values falls to the full test)
    if coefficients.shape != (NUM_BLENDSHAPES,) or not (
        math.isfinite(sum(listed)) or all(map(math.isfinite, listed))
    ):
        raise BehaviourError(
            f"a frame is ({NUM_BLENDSHAPES},) finite coefficients in facekit.arkit.BLENDSHAPE_NAMES "
            f"order, got shape {coefficients.shape}"
            + ("" if coefficients.shape != (NUM_BLENDSHAPES,) else " with NaN or infinite values")
        )
    if head_pose is None:
        head = [0.0, 0.0, 0.0]
    else:
        array = np.array(head_pose, dtype=np.float64)
        head = array.tolist() if array.shape == (3,) else []
        if not (len(head) == 3 and all(map(math.isfinite, head))):
            raise BehaviourError(
                f"head_pose must be 3 finite angles (yaw, pitch, roll) [rad], got {head_pose!r}"
            )
    eyes = None if eye_pose is None else np.array(eye_pose, dtype=np.float64)
    if eyes is not None and (eyes.shape != (6,) or not np.all(np.isfinite(eyes))):
        raise BehaviourError(f"eye_pose must be 6 finite angles [rad], got {eye_pose!r}")
    return coefficients, listed, head, eyes


class Behaviour:
    """Blinks, gaze, brows, head motion, breathing and emotion for one run.

    Args:
        spec: the robot (its eyelid and eyeball servo speeds, neck range); None for a free
            face.
        config: what to do (default :class:`BehaviourConfig`).
        emotion: the run's emotion, ``(name, intensity)``; default neutral.
        timeline: emotion changes in time (applied on top of ``emotion`` as they come).
        rate_hz: control rate [Hz]; default the spec's (25 Hz without one).
        on_notice: called once per degradation notice (e.g. a robot without neck servos).

    Raises:
        BehaviourError, InvalidChoiceError: bad emotion, intensity or rate.
    """

    def __init__(
        self,
        spec: RobotSpec | None = None,
        config: BehaviourConfig | None = None,
        *,
        emotion: tuple[str, float] | None = None,
        timeline: EmotionTimeline | None = None,
        rate_hz: float | None = None,
        on_notice: Callable[[str], None] | None = None,
    ) -> None:
        self.config = config if config is not None else BehaviourConfig()
        if not isinstance(self.config, BehaviourConfig):
            raise BehaviourError(f"config must be a BehaviourConfig, got {type(config).__name__}")
        robot = robot_capabilities(spec)
        if rate_hz is not None:
            if not (
                isinstance(rate_hz, int | float) and math.isfinite(rate_hz) and 1 <= rate_hz <= 1000
            ):
                raise BehaviourError(f"rate_hz must be in [1, 1000] Hz, got {rate_hz!r}")
            robot = replace(robot, rate_hz=float(rate_hz))
        self.robot: RobotCapabilities = robot
        self.spec = spec
        self.rate_hz = robot.rate_hz
        self._initial_emotion = (
            emotion_mix(*emotion) if emotion is not None else np.zeros(len(EMOTIONS))
        )
        if timeline is not None and not isinstance(timeline, EmotionTimeline):
            raise BehaviourError("timeline must be an EmotionTimeline (see load_emotion_timeline)")
        self.timeline = timeline
        notices = list(robot.notices)
        if self.config.blinks.enabled:
            timing = blink_timing(self.config.blinks, robot)
            if timing.stretched:
                notices.append(
                    f"the eyelid servos need {timing.close_s * 1000:.0f} ms to close: blinks close "
                    f"in {timing.close_s * 1000:.0f} ms instead of {self.config.blinks.close_s * 1000:.0f} ms"
                )
        self.notices: tuple[str, ...] = tuple(notices)
        if on_notice is not None:
            for line in self.notices:
                on_notice(line)
        fraction = self.config.head.range_fraction
        range_rad = robot.head_range_rad
        self._pending_emotion: tuple[FloatArray, float] | None = None
        self._pending_target: tuple[FloatArray | None] | None = None
        self._target: FloatArray | None = None
        self._head_limit_deg = np.degrees(fraction * np.minimum(-range_rad[:, 0], range_rad[:, 1]))
        self._head_limits = [float(v) for v in self._head_limit_deg]
        self._neck_axes = [bool(v) for v in robot.neck_axes]
        self._head_step = [float(v) for v in robot.head_step_rad]
        self._head_bounds = [(float(a), float(b)) for a, b in robot.head_range_rad]
        self._no_bias = np.zeros(2)
        self._lacking = [int(i) for i in np.nonzero(~robot.channels)[0]]
        self._look = EyeLook(robot)
        self._has_neck = robot.has_neck
        self.reset()

    # ------------------------------------------------------------------ control

    def reset(self) -> None:
        """Back to the first frame: the same seed gives the same run again.

        The constructor's emotion and timeline start over; the gaze target stays set (a
        change requested but not yet applied by a frame is kept for the next one).
        """
        config = self.config
        streams = np.random.SeedSequence(config.seed).spawn(6)
        rng = [np.random.default_rng(s) for s in streams]
        step_s = 1.0 / self.rate_hz
        self._blinks = BlinkGenerator(config.blinks, self.robot, rng[0])
        follow = np.stack([self._head_limit_deg[:2] * -1.0, self._head_limit_deg[:2]], axis=1)
        self._gaze = GazeGenerator(config.gaze, self.robot, rng[1], follow)
        if self._target is not None:
            self._gaze.set_target(self._target)
        self._brows = BrowGenerator(config.brows, rng[2])
        self._head = HeadMotion(config.head, step_s, rng[3], rng[5])
        self._breathing = Breathing(config.idle, step_s, rng[4])
        self._mouth = MouthActivityTracker(self.rate_hz)
        self._emotion = EmotionState()
        self._emotion.set(0.0, self._initial_emotion, 0.0)
        self._events = list(self.timeline.events) if self.timeline is not None else []
        self._speech = 0.0
        self._widest = SlidingExtremes(max(1, round(LEVEL_WINDOW_S * self.rate_hz)))
        self._silence_s = math.inf
        self._added = [0.0, 0.0, 0.0]
        self._cached: tuple[FloatArray, ExpressionBlend, float, float] | None = None
        self._cached_ramping = False
        self._frame = 0

    @property
    def time_s(self) -> float:
        """Time of the next frame [s]."""
        return self._frame / self.rate_hz

    @property
    def blink_count(self) -> int:
        """Blinks started so far."""
        return self._blinks.count

    @property
    def saccade_count(self) -> int:
        """Saccades (micro-saccades included) started so far."""
        return self._gaze.saccades

    def set_emotion(self, name: str, intensity: float = 1.0, ramp_s: float | None = None) -> None:
        """Change the emotion from the next frame on (thread-safe between frames).

        Raises:
            InvalidChoiceError: an unknown emotion (lists the valid ones).
            BehaviourError: intensity outside [0, 1], a bad ramp.
        """
        mix = emotion_mix(name, intensity)
        ramp = self.config.emotion.ramp_s if ramp_s is None else check_ramp(ramp_s)
        self._pending_emotion = (mix, ramp)

    def set_valence_arousal(
        self, valence: float, arousal: float, ramp_s: float | None = None
    ) -> None:
        """Change the emotion to a point of the valence/arousal circumplex."""
        mix = valence_arousal_mix(valence, arousal)
        ramp = self.config.emotion.ramp_s if ramp_s is None else check_ramp(ramp_s)
        self._pending_emotion = (mix, ramp)

    def set_gaze_target(self, point: object | None) -> None:
        """Look at a point of the head's neutral frame (metres: x left, y up, z forward).

        None returns to the listener straight ahead. The eyes move first, the head follows.

        Raises:
            BehaviourError: a target behind the head or not 3 finite numbers.
        """
        angles = None if point is None else target_angles(point, self.robot)
        self._pending_target = (angles,)
        self._target = angles

    @property
    def emotion_mix(self) -> dict[str, float]:
        """The emotion shown at the last frame, per name (0 for the absent ones)."""
        mix = self._emotion.mix(max(0.0, (self._frame - 1) / self.rate_hz))
        return {n: float(w) for n, w in zip(EMOTIONS, mix, strict=True)}

    # ------------------------------------------------------------------ frames

    def step(
        self,
        frame: object,
        prosody: ProsodyFrame | None = None,
        *,
        head_pose: object | None = None,
        eye_pose: object | None = None,
    ) -> BehaviourFrame:
        """The next frame with behaviour added.

        Args:
            frame: (51,) coefficients, or a :class:`BehaviourFrame` (its head and eye pose
                are used).
            prosody: this frame's prosody (:class:`facekit.behaviour.prosody.ProsodyTracker`);
                None: speaking is inferred from the coefficients' mouth motion.
            head_pose: (3,) input head yaw, pitch, roll [rad] (default 0).
            eye_pose: (6,) input eye rotations [rad], informative (the eyeLook coefficients
                carry the eyes).

        Raises:
            BehaviourError: a frame that is not 51 finite numbers, bad poses.
        """
        if isinstance(frame, BehaviourFrame):
            values, vals, head_in, eyes_in = _frame_arrays(
                frame.values, frame.head_pose, frame.eye_pose
            )
        else:
            values, vals, head_in, eyes_in = _frame_arrays(frame, head_pose, eye_pose)
        if prosody is not None and not isinstance(prosody, ProsodyFrame):
            raise BehaviourError(
                f"prosody must be a ProsodyFrame or None, got {type(prosody).__name__}"
            )
        k = self._frame
        self._frame += 1
        t = k / self.rate_hz
        config = self.config
        if prosody is None:
            prosody = self._mouth.push(vals)
            mouth_moving = prosody.voice
        else:
            mouth_moving = self._mouth.moving(vals)
        requested, self._pending_emotion = self._pending_emotion, None
        if requested is not None:
            self._emotion.set(t, requested[0], requested[1])
            self._cached = None
        target, self._pending_target = self._pending_target, None
        if target is not None:
            self._gaze.set_target(target[0])
        while self._events and self._events[0].time_s <= t + TIME_SLACK_S:
            event = self._events.pop(0)
            self._emotion.set(t, emotion_mix(event.emotion, event.intensity), event.ramp_s)
            self._cached = None
        if self._cached is None or self._cached_ramping:
            self._cached_ramping = self._emotion.ramping(t)
            mix = self._emotion.mix(t) if config.emotion.enabled else np.zeros(len(EMOTIONS))
            blend = ExpressionBlend(np.minimum(mix @ EXPRESSION_MATRIX, 1.0))
            self._cached = (mix, blend, mix_valence_arousal(mix)[1], float(mix[_SAD]))
        mix, blend, arousal, sad = self._cached
        gain = 1.0 + AROUSAL_GAIN * arousal
        if prosody.speaking or mouth_moving:
            self._silence_s = 0.0
        else:
            self._silence_s += 1.0 / self.rate_hz
        emotion_config = config.emotion
        over = self._silence_s - emotion_config.speech_hold_s
        self._speech = (
            1.0 if over <= 0 else max(0.0, 1.0 - over / max(emotion_config.speech_release_s, 1e-3))
        )

        # the frame is read from ``vals`` (the input) and built in ``work`` (floats), which
        # becomes the one array this frame makes (``out``) at the end
        opening = lip_opening(vals)
        self._widest.push(opening)
        work = vals.copy()
        yaw = pitch = roll = 0.0  # the layer's own head motion [deg]
        if config.head.enabled:
            yaw, pitch, roll = self._head.step(t, prosody, gain)
        nostril = 0.0
        if config.idle.enabled:
            breath, nostril = self._breathing.step()
            pitch += breath
        pitch += SAD_HEAD_DOWN_DEG * sad
        limit = self._head_limits
        follow = (0.0, 0.0)
        eye_angles: list[list[float]] | None = None
        if config.gaze.enabled:
            eyes, follow = self._gaze.advance(
                t, prosody, _soft(yaw, limit[0]), _soft(pitch, limit[1]),
                0.0, 0.0 if sad == 0.0 else SAD_GAZE_DOWN_DEG * sad,
            )  # fmt: skip
            if self.robot.has_eyes:
                shown = self._look.angles(vals)
                eye_angles = [[shown[e][0] + eyes[e][0], shown[e][1] + eyes[e][1]] for e in (0, 1)]
                self._look.write(work, None, eye_angles)
        if config.blinks.enabled:
            shift = self._gaze.shift_deg if config.gaze.enabled else 0.0
            closure = self._blinks.step(t, prosody, gain, shift)
            squint = config.blinks.squint
            for eye in (0, 1):  # max(min(max(v, 0), 1), closing) as conditionals
                b, q = _BLINK[eye], _SQUINT[eye]
                closing = closure[eye]
                lid = vals[b]
                lid = 1.0 if lid > 1.0 else (0.0 if lid < 0.0 else lid)
                work[b] = closing if closing > lid else lid
                narrowed = vals[q]
                narrowed = 1.0 if narrowed > 1.0 else (0.0 if narrowed < 0.0 else narrowed)
                closing = squint * closing
                work[q] = closing if closing > narrowed else narrowed
        if config.brows.enabled:
            raised, narrowed = self._brows.step(t, prosody, gain)
            if raised > 0.0:
                for column, share in zip(_BROWS, _BROW_SHARE, strict=True):
                    base = work[column]
                    base = 1.0 if base > 1.0 else (0.0 if base < 0.0 else base)
                    work[column] = 1.0 - (1.0 - base) * (1.0 - share * raised)
            if narrowed > 0.0:
                for column in _SQUINT:
                    base = work[column]
                    base = 1.0 if base > 1.0 else (0.0 if base < 0.0 else base)
                    work[column] = narrowed if narrowed > base else base
        if nostril > 0.0:
            for column in _NOSE:
                base = work[column]
                base = 1.0 if base > 1.0 else (0.0 if base < 0.0 else base)
                work[column] = 1.0 - (1.0 - base) * (1.0 - nostril)
        if config.emotion.enabled and blend.columns:
            blend.apply(
                work,
                None,
                self._speech,
                emotion_config,
                self._widest.high,
                opening,
                self._silence_s,
            )
        head = head_in
        moving = config.head.enabled or config.idle.enabled or config.gaze.enabled or sad > 0
        if moving and self._has_neck:
            wanted = (yaw + follow[0], pitch + follow[1], roll)
            axes, step, bounds = self._neck_axes, self._head_step, self._head_bounds
            head = head_in.copy()
            for axis in (0, 1, 2):
                if not axes[axis]:
                    continue
                added = math.radians(_soft(wanted[axis], limit[axis]))
                previous = self._added[axis]
                # min(max(x, low), high) as conditionals (the same floats, any bounds)
                slowest = previous - step[axis]
                added = slowest if slowest > added else added
                fastest = previous + step[axis]
                added = fastest if fastest < added else added  # neck speed
                self._added[axis] = added
                low, high = bounds[axis]
                moved = head_in[axis] + added
                moved = low if low > moved else moved
                head[axis] = high if high < moved else moved
        out = np.array(work)  # the frame's one array
        if self._lacking:
            out[self._lacking] = values[self._lacking]  # shapes the robot does not have
        eye_out = eyes_in
        if eye_angles is not None:
            (left_yaw, left_pitch), (right_yaw, right_pitch) = eye_angles
            eye_out = np.array([
                math.radians(left_yaw), math.radians(left_pitch), 0.0,
                math.radians(right_yaw), math.radians(right_pitch), 0.0,
            ])  # fmt: skip
        return BehaviourFrame(out, np.array(head), eye_out)

    def apply(
        self,
        values: object,
        head_pose: object | None = None,
        prosody: Sequence[ProsodyFrame] | None = None,
        eye_pose: object | None = None,
    ) -> BehaviourTrack:
        """Behaviour over a whole sequence: exactly the frames :meth:`step` gives, in order.

        Starts from the first frame (:meth:`reset`).

        Args:
            values: (T, 51) coefficients at the control rate.
            head_pose: (T, 3) input head pose [rad], or None.
            prosody: per-frame prosody (:func:`facekit.behaviour.prosody.track_prosody`);
                frames past its end count as silence. None: inferred from the coefficients.
            eye_pose: (T, 6) input eye rotations [rad], or None.

        Raises:
            BehaviourError: shapes or non-finite values.
        """
        table = np.asarray(values, dtype=np.float64)
        if table.ndim != 2 or table.shape[1] != NUM_BLENDSHAPES:
            raise BehaviourError(
                f"values must be (T, {NUM_BLENDSHAPES}) coefficients, got shape {table.shape}"
            )
        count = len(table)
        heads = None if head_pose is None else np.asarray(head_pose, dtype=np.float64)
        if heads is not None and heads.shape != (count, 3):
            raise BehaviourError(f"head_pose must be (T, 3) = ({count}, 3), got {heads.shape}")
        eyes = None if eye_pose is None else np.asarray(eye_pose, dtype=np.float64)
        if eyes is not None and eyes.shape != (count, 6):
            raise BehaviourError(f"eye_pose must be (T, 6) = ({count}, 6), got {eyes.shape}")
        self.reset()
        out = np.empty_like(table)
        out_head = np.empty((count, 3))
        out_eyes: list[FloatArray | None] = []
        for k in range(count):
            frame_prosody = None
            if prosody is not None:
                frame_prosody = prosody[k] if k < len(prosody) else silent_frame(k / self.rate_hz)
            result = self.step(
                table[k],
                frame_prosody,
                head_pose=None if heads is None else heads[k],
                eye_pose=None if eyes is None else eyes[k],
            )
            out[k], out_head[k] = result.values, result.head_pose
            out_eyes.append(result.eye_pose)
        eye_table = None
        if count and all(e is not None for e in out_eyes):
            eye_table = np.stack(out_eyes)  # type: ignore[arg-type]
        return BehaviourTrack(out, out_head, eye_table)
