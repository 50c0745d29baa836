"""The held-out synthetic speech the speech benchmarks score, and its reference.

One home for the recordings of ``bench_speech_default.py`` section 2 and
``bench_speech_cue_trust.py`` section 2: every utterance of a held-out corpus
(``scripts/speech_tts_corpus.py --split heldout``), clean and then augmented
(``scripts/speech_augment.py``; one random source seeded :data:`SEED`, so both benchmarks
score the same copies), with the articulator driven by the synthesiser's exact phones as the
reference: the best any phone-based animation of that speech can do.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from facekit.coefficients.smoothing import smooth_offline
from facekit.speech.coarticulation import CoarticulationParams, articulate
from facekit.speech.evaluation import BlendshapeRig, mouth_opening
from facekit.speech.frontends.base import FEATURE_RATE_HZ, frame_count
from facekit.speech.frontends.phonemes import PhonemeSegment

if TYPE_CHECKING:
    from speech_augment import Utterance

    from facekit.speech.articulation_net import ArticulationNet

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"
if str(SCRIPTS) not in sys.path:
    sys.path.insert(0, str(SCRIPTS))

#: The augmentation strength of each condition, in the order the recordings come.
CONDITIONS = (("clean", 0.0), ("augmented", 1.0))

#: The augmentation's random seed: the same copies in every benchmark that scores them.
SEED = 11


class HeldOut(NamedTuple):
    """One held-out recording and its reference.

    Attributes:
        condition: ``"clean"`` or ``"augmented"`` (:data:`CONDITIONS`).
        group: ``"English"`` for an ``en*`` language, else the ``other`` label given.
        samples: (N,) float32 audio at 16 kHz.
        phones: its exact timed phones.
        raw_reference: (T, 51) the articulator's raw coefficients on those phones.
        reference: (T,) mouth opening of the smoothed reference [m].
    """

    condition: str
    group: str
    samples: np.ndarray
    phones: list[PhonemeSegment]
    raw_reference: np.ndarray
    reference: np.ndarray


def smoothed(raw: np.ndarray) -> np.ndarray:
    """(T, 51) coefficients through the 7 Hz zero-phase smoothing, clipped to [0, 1]."""
    return np.clip(smooth_offline(raw, FEATURE_RATE_HZ), 0.0, 1.0)


def reference_params(net: ArticulationNet) -> CoarticulationParams:
    """The held-out reference's articulator: as ``net`` was trained on it.

    Args:
        net: the articulation network (its ``meta["rest_openness"]``, the articulator's
            default where it has none).

    Returns:
        The coarticulation parameters of the reference: the network's rest openness and no
        pre-onset opening (synthetic voices take no breath), so figures stay comparable with
        and without the model's opening.
    """
    rest = float(net.meta.get("rest_openness", CoarticulationParams().rest_openness))  # type: ignore[arg-type]
    return CoarticulationParams(rest_openness=rest, pre_onset=None)


def held_out_recordings(
    corpus: Sequence[Utterance],
    rig: BlendshapeRig,
    params: CoarticulationParams,
    other: str = "other languages",
) -> Iterator[HeldOut]:
    """Every utterance of ``corpus`` clean, then every one augmented, with its reference.

    Args:
        corpus: the held-out utterances (``speech_augment.load_corpus``); also the babble.
        rig: the rig whose lips (FLAME 3546/3504) give the mouth opening.
        params: the reference articulator (:func:`reference_params`).
        other: the group label of languages other than English.

    Yields:
        One :class:`HeldOut` a recording: ``2 * len(corpus)``, in :data:`CONDITIONS` order,
        the augmented copies drawn from one generator seeded :data:`SEED`.
    """
    from speech_augment import augment

    rng = np.random.default_rng(SEED)
    babble = list(corpus)
    for condition, strength in CONDITIONS:
        for utterance in corpus:
            samples, phones = augment(utterance, rng, babble=babble, strength=strength)
            raw = articulate(phones, frame_count(len(samples)), params)
            group = "English" if utterance.language.startswith("en") else other
            reference = mouth_opening(smoothed(raw), rig)
            yield HeldOut(condition, group, samples, phones, raw, reference)
