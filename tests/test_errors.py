"""The exception hierarchy and the invalid-choice helper."""

from __future__ import annotations

import pytest

from facekit import errors
from facekit.errors import (
    CoefficientFileError,
    DesignError,
    FacekitError,
    InvalidChoiceError,
    LayoutError,
    OutputError,
    RigError,
    RuntimeLayerError,
    SafetyError,
    ServoIOError,
    SpecError,
    SpeechError,
    require_choice,
)

LAYER_ERRORS = (
    RigError, LayoutError, DesignError, SpecError, CoefficientFileError, RuntimeLayerError,
    SpeechError, OutputError,
)  # fmt: skip


@pytest.mark.parametrize("error_type", LAYER_ERRORS)
def test_layer_errors_derive_from_the_root_only(error_type: type[FacekitError]) -> None:
    assert issubclass(error_type, FacekitError)
    assert error_type.__bases__ == (FacekitError,)
    with pytest.raises(FacekitError, match="what went wrong"):
        raise error_type("what went wrong")


def test_runtime_subclasses() -> None:
    assert issubclass(SafetyError, RuntimeLayerError)
    assert issubclass(ServoIOError, RuntimeLayerError)
    assert not issubclass(SafetyError, ServoIOError)
    with pytest.raises(RuntimeLayerError, match=r"^too fast$"):
        raise SafetyError("too fast")


def test_every_public_exception_is_a_facekit_error() -> None:
    exception_types = [
        value for value in vars(errors).values()
        if isinstance(value, type) and issubclass(value, BaseException)
    ]  # fmt: skip
    assert len(exception_types) >= 12
    assert all(issubclass(t, FacekitError) for t in exception_types)
    assert issubclass(FacekitError, Exception)


def test_invalid_choice_error_message_and_fields() -> None:
    error = InvalidChoiceError("solver", "gurobi", ["CLARABEL", "OSQP"])
    assert str(error) == "unknown solver 'gurobi'; valid choices: CLARABEL, OSQP"
    assert error.what == "solver"
    assert error.value == "gurobi"
    assert error.valid == ("CLARABEL", "OSQP")
    assert isinstance(error, FacekitError) and isinstance(error, ValueError)


def test_invalid_choice_error_accepts_any_iterable_once() -> None:
    error = InvalidChoiceError("axis", 3, (name for name in "xyz"))
    assert error.valid == ("x", "y", "z")
    assert str(error).endswith("valid choices: x, y, z")
    assert "3" in str(error)


def test_require_choice_returns_a_valid_value() -> None:
    assert require_choice("backend", "sim", ("sim", "serial")) == "sim"
    assert require_choice("backend", "serial", iter(["sim", "serial"])) == "serial"


def test_require_choice_rejects_and_lists_valid() -> None:
    with pytest.raises(InvalidChoiceError, match="unknown backend 'Sim'") as info:
        require_choice("backend", "Sim", ("sim", "serial", "livelink"))
    assert info.value.valid == ("sim", "serial", "livelink")
    assert "unknown backend 'Sim'" in str(info.value)
    assert "sim, serial, livelink" in str(info.value)
    with pytest.raises(InvalidChoiceError, match=r"valid choices: $"):
        require_choice("backend", "sim", ())


def test_check_seed_is_the_one_seed_rule() -> None:
    assert errors.check_seed(0, errors.SpeechError) == 0
    assert errors.check_seed(errors.MAX_SEED, errors.SpeechError) == 2**32 - 1
    for bad in (-1, 2**32, 1.0, True, "3", None):
        with pytest.raises(errors.BehaviourError, match=r"--seed must be an integer >= 0 and "):
            errors.check_seed(bad, errors.BehaviourError, "--seed")


def test_check_seed_takes_each_callers_bound() -> None:
    """The behaviour layer (numpy SeedSequence) takes any integer >= 0: 2**32 worked there
    before the one seed rule refused it for the training generators' reason."""
    assert errors.check_seed(2**64, errors.BehaviourError, most=None) == 2**64
    for bad in (-1, 1.5, True):
        with pytest.raises(errors.BehaviourError, match=r"^--seed must be an integer >= 0, got "):
            errors.check_seed(bad, errors.BehaviourError, "--seed", most=None)
    with pytest.raises(
        errors.SpeechError, match=r"^seed must be an integer >= 0 and <= 9, got 10$"
    ):
        errors.check_seed(10, errors.SpeechError, most=9)
