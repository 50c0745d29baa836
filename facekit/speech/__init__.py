"""Speech -> ARKit coefficients at 25 Hz (the paper's learning add-on, plus an offline default).

* :mod:`~facekit.speech.audio`: any audio file -> 16 kHz mono, in blocks.
* :mod:`~facekit.speech.frontends`: ``wav2vec2`` / ``phonemes`` / ``mel`` features at 25 Hz.
* :mod:`~facekit.speech.network`: the paper's articulation network and blendshape decoder.
* :mod:`~facekit.speech.openroboexp`: the paper's released checkpoint, run exactly.
* :mod:`~facekit.speech.default_model`: the embedded listening network (mel features ->
  coefficients and lip closures; the previous phones + coarticulation model beside it).
* :mod:`~facekit.speech.opening_cues`: acoustic cues of mouth opening (first formant,
  loudness above the noise floor), weighted by reliability, that the default model adds.
* :mod:`~facekit.speech.evaluation`: lip-sync scores (mouth opening through a rig).
* :mod:`~facekit.speech.inference`: files -> smoothed coefficients (default or checkpoint).
* :mod:`~facekit.speech.stream`: causal real-time streaming with a stated look-ahead (one module per concept).
* :mod:`~facekit.speech.phoneme_timings`: TTS phoneme timings -> coefficients.
* :mod:`~facekit.speech.alignment`: a transcript force-aligned to the audio -> timed phones.
* :mod:`~facekit.speech.datasets`, :mod:`~facekit.speech.training`,
  :mod:`~facekit.speech.checkpoint`: ``facekit train``.

Nothing here imports torch at package import; see docs/speech.md.
"""
