"""Robot blendshape decoder: linear blend of the spec's reached blendshapes, mapped by name."""

from __future__ import annotations

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.errors import RuntimeLayerError
from facekit.runtime import RobotDecoder


def _coefficients(spec, rng, frames: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    for name in spec.blendshape_names:
        values[:, BLENDSHAPE_NAMES.index(name)] = rng.uniform(0, 1, frames)
    return values


def test_decode_blends_reached_blendshapes_by_name(tiny_spec) -> None:
    decoder = RobotDecoder(tiny_spec)
    values = _coefficients(tiny_spec, np.random.default_rng(0), 5)
    expected = np.einsum(
        "tb,bux->tux",
        values[:, [BLENDSHAPE_NAMES.index(n) for n in tiny_spec.blendshape_names]],
        tiny_spec.blendshapes,
    )
    np.testing.assert_allclose(decoder.decode(values), expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(decoder.decode(values[2]), expected[2], rtol=0, atol=1e-15)
    np.testing.assert_allclose(decoder.vertices(values[2]), tiny_spec.neutral + expected[2])
    assert decoder.decode(values, dtype=np.float32).dtype == np.float32


def test_single_blendshape_gives_its_reached_displacement(tiny_spec) -> None:
    decoder = RobotDecoder(tiny_spec)
    for b, name in enumerate(tiny_spec.blendshape_names):
        values = np.zeros(len(BLENDSHAPE_NAMES))
        values[BLENDSHAPE_NAMES.index(name)] = 1.0
        np.testing.assert_array_equal(decoder.decode(values), tiny_spec.blendshapes[b])


def test_blendshapes_the_spec_lacks_move_nothing(tiny_spec) -> None:
    decoder = RobotDecoder(tiny_spec)
    assert "eyeBlinkLeft" in decoder.missing_names
    assert len(decoder.missing_names) == len(BLENDSHAPE_NAMES) - len(tiny_spec.blendshape_names)
    values = np.zeros(len(BLENDSHAPE_NAMES))
    values[BLENDSHAPE_NAMES.index("eyeBlinkLeft")] = 1.0
    assert not np.any(decoder.decode(values))


@pytest.mark.parametrize("shape", [(50,), (3, 52), (2, 3, 51), ()])
def test_wrong_number_of_channels_is_a_clear_error(tiny_spec, shape) -> None:
    with pytest.raises(RuntimeLayerError, match="51"):
        RobotDecoder(tiny_spec).decode(np.zeros(shape))


def test_non_numbers_are_refused(tiny_spec) -> None:
    with pytest.raises(RuntimeLayerError, match="numbers"):
        RobotDecoder(tiny_spec).decode(["a"] * 51)
