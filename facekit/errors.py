"""Exception types raised by facekit.

Every error that facekit raises on purpose derives from :class:`FacekitError`, so a caller can
catch one type. Subclasses name the layer that refused the input; their messages say what was
wrong and what would be valid.
"""

from __future__ import annotations

from collections.abc import Iterable


class FacekitError(Exception):
    """Root of every error facekit raises on purpose."""


class InvalidChoiceError(FacekitError, ValueError):
    """A string argument is not one of the accepted values."""

    def __init__(self, what: str, value: object, valid: Iterable[str]) -> None:
        self.what = what
        self.value = value
        self.valid = tuple(valid)
        super().__init__(f"unknown {what} {value!r}; valid choices: {', '.join(self.valid)}")


class RigError(FacekitError):
    """A face rig could not be loaded or is malformed (topology, names, units, values)."""


class LayoutError(FacekitError):
    """A control-point layout is malformed or infeasible."""


class DesignError(FacekitError):
    """The design optimisation could not run or could not produce a valid robot."""


class SpecError(FacekitError):
    """A robot spec (robot.yaml + robot.npz) is malformed or inconsistent."""


class CoefficientFileError(FacekitError):
    """A blendshape-coefficient file is malformed, truncated or uses unknown names."""


class RuntimeLayerError(FacekitError):
    """The runtime (decoder, IK, simulator, servo I/O) refused its input."""


class SafetyError(RuntimeLayerError):
    """A command was refused because it would violate a hardware-safety rule."""


class ServoIOError(RuntimeLayerError):
    """A servo backend failed (port lost, device answered garbage, protocol mismatch)."""


class SpeechError(FacekitError):
    """Audio, a speech front-end or a speech model could not be used."""


class AlignmentError(SpeechError):
    """A transcript could not be aligned to its recording (the words do not fit the sound)."""


class BehaviourError(FacekitError):
    """The behaviour layer (blinks, gaze, gestures, emotion) refused its input or settings."""


class StreamError(FacekitError):
    """A network stream (Live Link Face over UDP) cannot be opened or sent a malformed packet."""


class OutputError(FacekitError):
    """An output location cannot be written."""


class ViewerError(FacekitError):
    """The 3-D viewer cannot be shown (no web browser, no notebook display)."""


def require_choice(what: str, value: str, valid: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``valid``, else raise :class:`InvalidChoiceError`."""
    choices = tuple(valid)
    if value not in choices:
        raise InvalidChoiceError(what, value, choices)
    return value


#: The largest seed of python's, numpy's global and torch's generators together:
#: ``2**32 - 1`` (``np.random.seed`` takes no more). Training seeds all three.
MAX_SEED = 2**32 - 1


def check_seed(
    seed: object, error: type[FacekitError], what: str = "seed", most: int | None = MAX_SEED
) -> int:
    """Return ``seed`` if it is an integer in ``[0, most]``, else raise ``error``.

    The one seed rule of every command and configuration that takes a seed. Each says the
    largest seed its generators take: training (python, numpy's global, torch) the default
    :data:`MAX_SEED`; the behaviour layer (numpy ``SeedSequence``, any integer >= 0) none.

    Args:
        seed: the value given.
        error: the layer's error type to raise (e.g. :class:`SpeechError`).
        what: the option's name for the message (``"--seed"``, ``"seed"``).
        most: the largest seed taken; None for no upper bound.

    Raises:
        error: ``seed`` is not an integer (a bool is not one), is negative or is above ``most``.
    """
    if (
        isinstance(seed, bool)
        or not isinstance(seed, int)
        or seed < 0
        or (most is not None and seed > most)
    ):
        if most is None:
            rule = "an integer >= 0"
        elif most == MAX_SEED:
            rule = f"an integer >= 0 and <= 2**32 - 1 ({MAX_SEED})"
        else:
            rule = f"an integer >= 0 and <= {most}"
        raise error(f"{what} must be {rule}, got {seed!r}")
    return seed


class FilterError(FacekitError, ValueError):
    """A digital filter's design or input is out of range (cutoff, order, rate, padding)."""
