"""Servo calibration, one channel at a time: move it, record min/max/neutral, save the spec.

:class:`Calibrator` is the state machine behind ``facekit calibrate``: it takes one text
command at a time (so a session can be scripted) and answers with one line. Motion goes
through a :class:`CalibrationLink`: :class:`SerialLink` (the real board, via
:class:`facekit.io.backends.serial.SerialBackend`) or :class:`RecordingLink` (no hardware).

While calibrating, every channel may move inside an *envelope*: its current calibrated
pulse range widened by ``widen_us`` (the firmware is given the envelope as its limits, so it
clamps too), never outside :data:`facekit.spec.servo.PULSE_FLOOR_US` ..
:data:`facekit.spec.servo.PULSE_CEILING_US`. A move is at most ``max_step_us`` at a time and
the firmware slews at ``slew_us_per_s``, so a typo cannot slam a servo into its end stop.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Callable
from typing import NamedTuple, Protocol

from ..errors import FacekitError, ServoIOError
from ..spec import RobotSpec, save_spec
from ..spec.actuators import Actuator
from ..spec.servo import PULSE_CEILING_US, PULSE_FLOOR_US, ServoCalibration
from .backends.serial import SerialBackend
from .protocol import ChannelLimits

#: Default widening of a channel's calibrated range while calibrating it [us].
WIDEN_US = 200
#: Default size of one ``+``/``-`` step [us].
STEP_US = 10
#: Largest single move [us].
MAX_STEP_US = 100
#: Firmware slew rate while calibrating [us/s] (slow on purpose).
CALIBRATION_SLEW_US_PER_S = 400

HELP_TEXT = """commands (one per line):
  + / - [US]        move the channel by US microseconds (default: the step); '+++' = 3 steps
  goto US           move to a pulse [us] (at most {max_step} us per command)
  min | max | neutral   record the current pulse as the channel's min / max / neutral
  reverse           flip the direction between servo angle and pulse
  range DEG         servo rotation between min and max [deg]
  channel N|NAME    select a channel (global number or actuator name); next, prev
  show              this channel's recorded calibration
  list              every channel
  save              write the calibration into the spec (robot.yaml + robot.npz)
  quit              leave (every servo returns to neutral; unsaved changes are dropped)"""


#: Single keys of the interactive mode and the command each one runs (':' types a command).
KEYS: dict[str, str] = {
    "+": "+", "=": "+", "-": "-", "_": "-", "]": "+ 50", "[": "- 50",
    "m": "min", "M": "max", "0": "neutral", "r": "reverse",
    "n": "next", "p": "prev", "i": "show", "l": "list", "s": "save", "q": "quit", "?": "help",
}  # fmt: skip

KEY_HELP = (
    "keys: + / - step, ] / [ 50 us, m min, M max, 0 neutral, r reverse, n / p channel, "
    "i show, l list, s save, q quit, : type a command (e.g. ':goto 1500', ':range 90')"
)


class CalibrationLink(Protocol):
    """How the calibrator moves servos."""

    def set_limits(self, limits: dict[int, ChannelLimits]) -> None:
        """Give the hardware the envelope of each channel."""

    def move(self, pulses: dict[int, int]) -> None:
        """Send pulses by channel [us]."""

    def close(self) -> None:
        """Release the hardware."""


class RecordingLink:
    """No hardware: remembers the limits and every move."""

    def __init__(self) -> None:
        self.limits: dict[int, ChannelLimits] = {}
        self.moves: list[dict[int, int]] = []
        self.closed = False

    def set_limits(self, limits: dict[int, ChannelLimits]) -> None:
        self.limits.update(limits)

    def move(self, pulses: dict[int, int]) -> None:
        for channel, pulse in pulses.items():
            record = self.limits.get(channel)
            if record is None or not record.min_us <= pulse <= record.max_us:
                raise ServoIOError(f"channel {channel}: pulse {pulse} us outside its envelope")
        self.moves.append(dict(pulses))

    def close(self) -> None:
        self.closed = True


class SerialLink:
    """The real board through a :class:`~facekit.io.backends.serial.SerialBackend`."""

    def __init__(self, backend: SerialBackend) -> None:
        if not isinstance(backend, SerialBackend):
            raise ServoIOError(
                f"SerialLink needs a facekit.io.backends.SerialBackend, got {type(backend).__name__}"
            )
        self.backend = backend
        backend.open()

    def set_limits(self, limits: dict[int, ChannelLimits]) -> None:
        self.backend.set_device_limits(limits)

    def move(self, pulses: dict[int, int]) -> None:
        self.backend.send_pulses(pulses)

    def close(self) -> None:
        self.backend.close()


class ChannelCalibration(NamedTuple):
    """The calibration being edited for one actuator."""

    min_pulse_us: float
    max_pulse_us: float
    neutral_pulse_us: float
    direction: int
    angle_range_deg: float

    @classmethod
    def of(cls, actuator: Actuator) -> ChannelCalibration:
        c = actuator.calibration
        return cls(
            c.min_pulse_us, c.max_pulse_us, c.neutral_pulse_us, c.direction, c.angle_range_deg
        )


def envelope(calibration: ServoCalibration, widen_us: float) -> ChannelLimits:
    """The pulses a channel may visit while it is calibrated (see the module docstring)."""
    low = max(PULSE_FLOOR_US, int(calibration.min_pulse_us - widen_us))
    high = min(PULSE_CEILING_US, int(calibration.max_pulse_us + widen_us))
    neutral = min(max(round(calibration.neutral_pulse_us), low), high)
    return ChannelLimits(low, high, neutral, CALIBRATION_SLEW_US_PER_S)


class Calibrator:
    """Edit the servo calibration of a spec one channel at a time.

    Args:
        spec: the robot.
        link: how servos are moved.
        directory: where :meth:`handle` ``save`` writes the spec (its folder).
        channel: global channel number to start with (default: the first actuator's).
        step_us: default ``+``/``-`` step [us].
        widen_us: envelope widening [us].
        save: writes a spec to a folder (default :func:`facekit.spec.save_spec`).
    """

    def __init__(
        self,
        spec: RobotSpec,
        link: CalibrationLink,
        directory: str | os.PathLike[str],
        *,
        channel: int | None = None,
        step_us: int = STEP_US,
        widen_us: float = WIDEN_US,
        save: Callable[[RobotSpec, str | os.PathLike[str]], object] = save_spec,
    ) -> None:
        if not 1 <= step_us <= MAX_STEP_US:
            raise ServoIOError(f"step must be 1..{MAX_STEP_US} us, got {step_us}")
        self.spec = spec
        self.link = link
        self.directory = directory
        if not (
            isinstance(widen_us, (int, float))
            and math.isfinite(widen_us)
            and 0 <= widen_us <= PULSE_CEILING_US - PULSE_FLOOR_US
        ):
            raise ServoIOError(
                f"widen must be a number of us in 0..{PULSE_CEILING_US - PULSE_FLOOR_US}, "
                f"got {widen_us!r}"
            )
        self.step_us = int(step_us)
        self.widen_us = float(widen_us)
        self._save = save
        self.channels = [a.channel.index for a in spec.actuators]
        self.edits = {a.channel.index: ChannelCalibration.of(a) for a in spec.actuators}
        self.envelopes = {
            a.channel.index: envelope(a.calibration, self.widen_us) for a in spec.actuators
        }
        self.positions = {c: e.neutral_us for c, e in self.envelopes.items()}
        self.unsaved = False
        self.finished = False
        start = self.channels[0] if channel is None else channel
        if start not in self.channels:
            raise ServoIOError(self._unknown_channel(str(channel)))
        self.current = start
        link.set_limits(dict(self.envelopes))
        link.move(dict(self.positions))

    # ------------------------------------------------------------------ helpers

    def _actuator(self, channel: int) -> Actuator:
        return self.spec.actuators[self.channels.index(channel)]

    def _unknown_channel(self, text: str) -> str:
        choices = ", ".join(f"{c} ({self._actuator(c).name})" for c in self.channels)
        return f"no channel {text!r}; channels: {choices}"

    def _describe(self, channel: int) -> str:
        edit = self.edits[channel]
        env = self.envelopes[channel]
        return (
            f"channel {channel} ({self._actuator(channel).name}): at {self.positions[channel]} us; "
            f"min {edit.min_pulse_us:g}, neutral {edit.neutral_pulse_us:g}, max "
            f"{edit.max_pulse_us:g} us, direction {edit.direction:+d}, range "
            f"{edit.angle_range_deg:g} deg; envelope {env.min_us}..{env.max_us} us"
        )

    def _move_to(self, pulse: int) -> str:
        env = self.envelopes[self.current]
        here = self.positions[self.current]
        if abs(pulse - here) > MAX_STEP_US:
            return f"refused: {pulse} us is {abs(pulse - here)} us away; move at most {MAX_STEP_US} us at once"
        target = min(max(pulse, env.min_us), env.max_us)
        self.positions[self.current] = target
        self.link.move({self.current: target})
        note = " (envelope limit)" if target != pulse else ""
        return f"channel {self.current}: {target} us{note}"

    def _record(self, which: str) -> str:
        pulse = float(self.positions[self.current])
        edit = self.edits[self.current]
        if which == "min":
            edit = edit._replace(min_pulse_us=pulse)
        elif which == "max":
            edit = edit._replace(max_pulse_us=pulse)
        else:
            edit = edit._replace(neutral_pulse_us=pulse)
        self.edits[self.current] = edit
        self.unsaved = True
        return f"channel {self.current}: {which} = {pulse:g} us"

    def _select(self, channel: int) -> str:
        self.current = channel
        return self._describe(channel)

    # ------------------------------------------------------------------ commands

    def handle(self, line: str) -> str:
        """Carry out one command; returns the answer (one line, or the help text)."""
        words = line.strip().split()
        if not words:
            return ""
        verb, rest = words[0].lower(), words[1:]
        try:
            return self._dispatch(verb, rest)
        except (ValueError, IndexError, OverflowError):
            return f"cannot understand {line.strip()!r}; type 'help'"

    def _dispatch(self, verb: str, rest: list[str]) -> str:
        if set(verb) == {"+"} or set(verb) == {"-"}:
            sign = 1 if verb[0] == "+" else -1
            amount = int(rest[0]) if rest else self.step_us * len(verb)
            return self._move_to(self.positions[self.current] + sign * amount)
        if verb[0] in "+-" and verb[1:].isdigit():
            return self._move_to(self.positions[self.current] + int(verb))
        if verb == "goto":
            pulse = float(rest[0])
            if not math.isfinite(pulse):
                return f"goto needs a pulse in microseconds, e.g. 'goto 1500', not {rest[0]!r}"
            return self._move_to(round(pulse))
        if verb in ("min", "max", "neutral"):
            return self._record(verb)
        if verb == "reverse":
            edit = self.edits[self.current]
            self.edits[self.current] = edit._replace(direction=-edit.direction)
            self.unsaved = True
            return f"channel {self.current}: direction {-edit.direction:+d}"
        if verb == "range":
            degrees = float(rest[0])
            if not 0 < degrees <= 360:
                return "range must be in (0, 360] degrees"
            self.edits[self.current] = self.edits[self.current]._replace(angle_range_deg=degrees)
            self.unsaved = True
            return f"channel {self.current}: range {degrees:g} deg"
        if verb == "channel":
            target = rest[0]
            names = {self._actuator(c).name: c for c in self.channels}
            if target in names:
                return self._select(names[target])
            if target.isdigit() and int(target) in self.channels:
                return self._select(int(target))
            return self._unknown_channel(target)
        if verb in ("next", "prev"):
            index = self.channels.index(self.current) + (1 if verb == "next" else -1)
            return self._select(self.channels[index % len(self.channels)])
        if verb == "show":
            return self._describe(self.current)
        if verb == "list":
            return "\n".join(self._describe(c) for c in self.channels)
        if verb == "save":
            return self.save()
        if verb in ("quit", "exit", "q"):
            self.finish()
            return "unsaved changes dropped; bye" if self.unsaved else "bye"
        if verb in ("help", "?"):
            return HELP_TEXT.format(max_step=MAX_STEP_US)
        return f"unknown command {verb!r}; type 'help'"

    def calibrated_spec(self) -> RobotSpec:
        """The spec with the edited calibrations (validated).

        Raises:
            SpecError: an edit makes a calibration or an actuator invalid (the message says
                which rule, e.g. a command limit that now needs a pulse beyond min/max).
        """
        actuators = []
        for actuator in self.spec.actuators:
            edit = self.edits[actuator.channel.index]
            calibration = ServoCalibration(*edit)
            actuators.append(dataclasses.replace(actuator, calibration=calibration))
        return dataclasses.replace(self.spec, actuators=tuple(actuators))

    def save(self) -> str:
        """Write the edited calibration into the spec folder; returns what happened."""
        try:
            spec = self.calibrated_spec()
        except FacekitError as error:
            return f"not saved: {error}"
        self._save(spec, self.directory)
        self.spec = spec
        self.unsaved = False
        return f"saved the calibration of {len(self.channels)} channels to {self.directory}"

    def finish(self) -> None:
        """Every servo back to its (recorded) neutral, then release the link."""
        if self.finished:
            return
        self.finished = True
        neutral = {}
        for channel, edit in self.edits.items():
            env = self.envelopes[channel]
            neutral[channel] = min(max(round(edit.neutral_pulse_us), env.min_us), env.max_us)
        try:
            self.link.move(neutral)
        finally:
            self.link.close()
