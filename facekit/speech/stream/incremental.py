"""Pocketsphinx allphone decoding fed chunk by chunk, utterance by utterance."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..audio import SPEECH_RATE_HZ
from ..frontends.phonemes import (
    PhonemeFrontend,
    PhonemeSegment,
    segments_from_decoder,
)
from .protocol import in_pause

#: A streaming utterance is closed at the first pause after this long [s] (closing costs a
#: backtrace over the utterance, so utterances are kept short) ...
MIN_UTTERANCE_S = 5.0
#: ... and in any case after this long [s], bounding memory and that cost.
MAX_UTTERANCE_S = 15.0


@dataclass
class IncrementalPhones:
    """Pocketsphinx allphone decoding, fed chunk by chunk.

    Utterances are closed at a pause after :data:`MIN_UTTERANCE_S` (at the latest after
    :data:`MAX_UTTERANCE_S`); their phones become final, the open utterance's are the
    decoder's current (partial) best path.

    Attributes:
        frontend: the recogniser settings.
    """

    frontend: PhonemeFrontend = field(default_factory=PhonemeFrontend)
    _decoder: Any = field(default=None, repr=False)
    _final: list[PhonemeSegment] = field(default_factory=list, repr=False)
    _utt_start: int = 0
    samples: int = 0

    def start(self) -> None:
        """Open an utterance (loads the decoder the first time)."""
        self._decoder = self.frontend._get_decoder()
        self._decoder.start_utt()
        self._utt_start = self.samples

    def _partial(self) -> list[PhonemeSegment]:
        offset = self._utt_start / SPEECH_RATE_HZ
        try:
            current = segments_from_decoder(self._decoder)
        except TypeError:  # no hypothesis yet
            current = []
        return [PhonemeSegment(s.phoneme, s.start + offset, s.end + offset) for s in current]

    def feed(self, data: NDArray[np.float32]) -> None:
        """Decode 16 kHz mono samples."""
        if self._decoder is None:
            self.start()
        pcm = (np.clip(data, -1.0, 1.0) * 32767.0).astype(np.int16)
        self._decoder.process_raw(pcm.tobytes(), False, False)
        self.samples += len(data)
        length = (self.samples - self._utt_start) / SPEECH_RATE_HZ
        if length > MIN_UTTERANCE_S and (length > MAX_UTTERANCE_S or in_pause(data)):
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self.start()

    def finish(self) -> None:
        """Close the open utterance; every phone is final."""
        if self._decoder is not None:
            self._decoder.end_utt()
            self._final.extend(self._partial())
            self._decoder = None

    @property
    def open(self) -> bool:
        """An utterance is being decoded."""
        return self._decoder is not None

    def segments(self) -> list[PhonemeSegment]:
        """Final phones, then the open utterance's current best path."""
        return self._final + (self._partial() if self._decoder is not None else [])

    def forget(self, before_s: float) -> None:
        """Drop final phones that end before ``before_s``."""
        self._final = [s for s in self._final if s.end > before_s]
