"""Generate speech with exact phone timings: training and held-out material for the default model.

Three offline synthesisers (Debian packages, never needed by facekit itself):

* eSpeak NG (``apt-get install espeak-ng``) through its C library: phone events carry the exact
  sample at which each phone starts; 20+ languages, 100+ voice variants, random rate, pitch and
  pitch range.
* Festival (``apt-get install festival festvox-kallpc16k festvox-kdlpc16k festvox-us-slt-hts``):
  two diphone voices made of recorded human speech and one HTS voice; its segment relation gives
  each phone's end time.
* Flite 2.2 (``apt-get install flite``): its clustergen voices built from CMU ARCTIC recordings of
  real speakers (awb, Scottish English, and rms, American English, train; slt, American English,
  is held out, as is Festival's HTS voice of the same speaker); ``-psdur`` prints each phone's end
  time, the wave is made from exactly those durations. Human voices narrow the gap between
  synthetic and recorded speech.

Text comes from what the machine has: English and translated gettext catalogues
(``/usr/share/locale/*/LC_MESSAGES/*.mo``) and the docstrings of Python's standard library; no
download. Each utterance is written as ``<id>.wav`` (16 kHz mono) and ``<id>.phones.json`` (the
``--phonemes`` timings format, IPA or ARPAbet labels), and ``manifest.json`` lists them with
engine, voice, language and text.

    python scripts/speech_tts_corpus.py OUT --minutes 60 --seed 0 [--split train|heldout]
        [--english 0.6] [--festival 0.25] [--flite 0.0] [--languages cmn,yue,...]
        [--rate 120,230] [--stretch 0.8,1.3]

``--festival`` and ``--flite`` are the fractions of the English audio that those engines speak
(the rest is eSpeak NG's); ``--english 1 --festival 0 --flite 1`` gives a Flite-only corpus.

The ``heldout`` split uses voices, variants and texts that ``train`` never uses (listed below), so
a model trained on one is measured on speakers and sentences it has not heard.
"""

from __future__ import annotations

import argparse
import ctypes
import gettext
import json
import random
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import soundfile
import soxr

RATE = 16000

#: eSpeak NG languages and the gettext catalogue language that gives them text.
ESPEAK_LANGUAGES: dict[str, str] = {
    "en-us": "en", "en": "en", "en-gb-scotland": "en", "en-029": "en", "en-gb-x-rp": "en",
    "en-us-nyc": "en", "de": "de", "fr": "fr", "es": "es", "it": "it", "ru": "ru", "sv": "sv",
    "pt-br": "pt_BR", "nl": "nl", "pl": "pl", "cs": "cs", "fi": "fi", "tr": "tr", "cmn": "zh_CN",
    "ja": "ja", "ko": "ko", "vi": "vi", "el": "el", "uk": "uk", "da": "da", "hu": "hu",
}  # fmt: skip

#: More eSpeak NG languages, used only when ``--languages`` names them: tonal languages beside
#: Mandarin (Cantonese, Thai).
ESPEAK_EXTRA_LANGUAGES: dict[str, str] = {"yue": "zh_HK", "th": "th"}

#: Variants (``!v`` files) kept out of training: the held-out split's voices.
HELDOUT_VARIANTS = ("f4", "m3", "Andrea", "john", "steph2", "quincy", "Mario", "linda")
TRAIN_VARIANTS = (
    "f1", "f2", "f3", "f5", "m1", "m2", "m4", "m5", "m6", "m7", "m8", "Alex", "Alicia", "Andy",
    "Annie", "Denis", "Diogo", "Gene", "Henrique", "Hugo", "Jacky", "Lee", "Marco", "Michael",
    "Mike", "Storm", "adam", "anika", "antonio", "aunty", "belinda", "benjamin", "boris",
    "caleb", "david", "ed", "edward", "grandma", "grandpa", "gustave", "iven", "iven2",
    "klatt", "klatt2", "klatt3", "marcelo", "max", "michel", "miguel", "norbert", "pablo",
    "paul", "pedro", "rob", "robert", "sandro", "shelby", "steph", "travis", "victor", "zac",
)  # fmt: skip
#: Festival voices: the HTS voice (slt) is held out, the two diphone voices train.
FESTIVAL_TRAIN = ("voice_kal_diphone", "voice_ked_diphone")
FESTIVAL_HELDOUT = ("voice_cmu_us_slt_arctic_hts",)
#: Flite clustergen voices (CMU ARCTIC speakers): slt is held out, awb and rms train.
FLITE_TRAIN = ("awb", "rms")
FLITE_HELDOUT = ("slt",)

#: Festival's and Flite's (radio) phone names that are not ARPAbet as facekit spells it.
_RADIO_PHONES = {"pau": "SIL", "ax": "AH", "axr": "ER", "h#": "SIL"}

_WORD = re.compile(r"^[^\W\d_][^\W\d_'’-]*[.,;:!?]?$")


def catalogue_texts(language: str, english: bool) -> list[str]:
    """Translated (or, ``english``, source) strings of every gettext catalogue of a language."""
    out: set[str] = set()
    for mo in Path("/usr/share/locale").glob(f"{language}/LC_MESSAGES/*.mo"):
        try:
            with open(mo, "rb") as handle:
                catalogue = gettext.GNUTranslations(handle)._catalog  # type: ignore[attr-defined]
        except Exception:
            continue
        for key, value in catalogue.items():
            text = key if english else value
            if not isinstance(text, str) or not text or (isinstance(key, str) and not key):
                continue
            out.update(_sentences(text))
    return sorted(out)


def docstring_texts() -> list[str]:
    """Sentences of the standard library's docstrings (English prose)."""
    import warnings

    warnings.simplefilter("ignore")
    out: set[str] = set()
    names = sorted(sys.stdlib_module_names)
    for name in names:
        if name.startswith("_") or name in ("antigravity", "this", "idlelib", "turtledemo"):
            continue
        try:
            module = __import__(name)
        except Exception:
            continue
        for obj in [module, *vars(module).values()]:
            doc = getattr(obj, "__doc__", None)
            if isinstance(doc, str):
                out.update(_sentences(doc))
    return sorted(out)


def _sentences(text: str) -> list[str]:
    text = re.sub(r"%[-#0-9.]*[a-zA-Z]|\{[^}]*\}|<[^>]*>|_|&", " ", text)
    out = []
    for piece in re.split(r"(?<=[.!?。！？])\s+|\n\s*\n", text):
        piece = " ".join(piece.split())
        words = piece.split()
        if len(words) >= 3 and all(_WORD.match(w) for w in words):
            out.append(piece)
        elif len(piece) >= 6 and re.fullmatch(r"[\u3000-\u9fff\uff00-\uffef，。？！]+", piece):
            out.append(piece)  # CJK: no spaces between words
    return out


class Espeak:
    """eSpeak NG's C library, synchronous, with phone events (IPA)."""

    class _Id(ctypes.Union):
        _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p),
                    ("string", ctypes.c_char * 8)]  # fmt: skip

    class _Event(ctypes.Structure):
        pass

    _Event._fields_ = [  # noqa: RUF012 - ctypes reads the layout from this class attribute
        ("type", ctypes.c_int), ("unique_identifier", ctypes.c_uint),
        ("text_position", ctypes.c_int), ("length", ctypes.c_int),
        ("audio_position", ctypes.c_int), ("sample", ctypes.c_int),
        ("user_data", ctypes.c_void_p), ("id", _Id),
    ]  # fmt: skip

    def __init__(self) -> None:
        self.lib = ctypes.CDLL("libespeak-ng.so.1")
        # AUDIO_OUTPUT_SYNCHRONOUS, phoneme events in IPA.
        self.rate = self.lib.espeak_Initialize(2, 0, None, 0x0001 | 0x0002)
        if self.rate <= 0:
            raise RuntimeError("espeak_Initialize failed")
        callback_type = ctypes.CFUNCTYPE(
            ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int,
            ctypes.POINTER(self._Event),
        )  # fmt: skip
        self._chunks: list[np.ndarray] = []
        self._events: list[tuple[int, str]] = []

        def on_audio(wav, count, events):
            if count > 0:
                self._chunks.append(np.ctypeslib.as_array(wav, (count,)).copy())
            i = 0
            while events[i].type != 0:
                if events[i].type == 7:  # espeakEVENT_PHONEME
                    label = events[i].id.string.decode("utf-8", "replace")
                    self._events.append((events[i].sample, label))
                i += 1
            return 0

        self._callback = callback_type(on_audio)
        self.lib.espeak_SetSynthCallback(self._callback)

    def say(
        self, text: str, voice: str, rate_wpm: int, pitch: int, pitch_range: int
    ) -> tuple[np.ndarray, list[dict[str, object]]]:
        """(N,) float32 at 16 kHz and the timed phones of ``text``."""
        if self.lib.espeak_SetVoiceByName(voice.encode()) != 0:
            raise RuntimeError(f"espeak has no voice {voice}")
        for parameter, value in ((1, rate_wpm), (3, pitch), (4, pitch_range)):
            self.lib.espeak_SetParameter(parameter, value, 0)
        self._chunks, self._events = [], []
        data = text.encode("utf-8")
        self.lib.espeak_Synth(data, len(data) + 1, 0, 1, 0, 0, None, None)
        self.lib.espeak_Synchronize()
        if not self._chunks:
            return np.zeros(0, np.float32), []
        wav = np.concatenate(self._chunks).astype(np.float32) / 32768.0
        total = len(wav)
        phones: list[dict[str, object]] = []
        # "(en)"-style events mark a language switch, not a phone.
        events = [(s, p) for s, p in self._events if 0 <= s <= total and not p.startswith("(")]
        for (start, label), (stop, _) in zip(events, [*events[1:], (total, "")], strict=True):
            if stop > start:
                phones.append({"phoneme": label or "SIL", "start": start / self.rate,
                               "end": stop / self.rate})  # fmt: skip
        return np.asarray(soxr.resample(wav, self.rate, RATE), np.float32), _merge(phones)


def _merge(phones: list[dict[str, object]]) -> list[dict[str, object]]:
    """Consecutive silences joined; zero-length entries dropped."""
    out: list[dict[str, object]] = []
    for p in phones:
        if out and p["phoneme"] == "SIL" == out[-1]["phoneme"]:
            out[-1]["end"] = p["end"]
        else:
            out.append(dict(p))
    return out


def festival_batch(
    jobs: list[tuple[str, str, float]], folder: Path
) -> list[tuple[np.ndarray, list[dict[str, object]]]]:
    """Synthesise (voice, text, duration stretch) jobs in one Festival process."""
    lines = []
    for i, (voice, text, stretch) in enumerate(jobs):
        quoted = text.replace("\\", " ").replace('"', " ")
        lines += [
            f"({voice})", f"(Parameter.set 'Duration_Stretch {stretch:.3f})",
            f'(set! u (SynthText "{quoted}"))',
            f'(utt.save.wave u "{folder}/f{i}.wav" \'riff)',
            f'(utt.save.segs u "{folder}/f{i}.segs")',
        ]  # fmt: skip
    script = folder / "batch.scm"
    script.write_text("\n".join(lines) + "\n")
    subprocess.run(["festival", "--batch", str(script)], check=True, capture_output=True)
    out = []
    for i in range(len(jobs)):
        wav, rate = soundfile.read(folder / f"f{i}.wav", dtype="float32")
        phones: list[dict[str, object]] = []
        start = 0.0
        for line in (folder / f"f{i}.segs").read_text().splitlines():
            parts = line.split()
            if len(parts) != 3 or parts[0] == "#":
                continue
            end, label = float(parts[0]), parts[2]
            label = _RADIO_PHONES.get(label, label.upper())
            if end > start:
                phones.append({"phoneme": label, "start": start, "end": end})
            start = end
        audio = np.asarray(soxr.resample(wav, rate, RATE), np.float32)
        out.append((audio, _merge(phones)))
    return out


def flite_say(voice: str, text: str, stretch: float) -> tuple[np.ndarray, list[dict[str, object]]]:
    """(N,) float32 at 16 kHz and the timed phones of ``text`` in a Flite voice."""
    with tempfile.TemporaryDirectory() as tmp:
        wav = Path(tmp) / "f.wav"
        run = subprocess.run(
            ["flite", "-voice", voice, "--setf", f"duration_stretch={stretch:.3f}", "-psdur",
             "-o", str(wav), "-t", text], check=True, capture_output=True, text=True,
        )  # fmt: skip
        samples, rate = soundfile.read(wav, dtype="float32")
    phones: list[dict[str, object]] = []
    start = 0.0
    for item in run.stdout.split():
        label, _, end_text = item.rpartition(":")
        end = float(end_text)
        if label and end > start:
            phones.append({"phoneme": _RADIO_PHONES.get(label, label.upper()), "start": start,
                           "end": min(end, len(samples) / rate)})  # fmt: skip
            start = end
    phones = [p for p in phones if float(p["end"]) > float(p["start"])]  # type: ignore[arg-type]
    return np.asarray(soxr.resample(samples, rate, RATE), np.float32), _merge(phones)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--minutes", type=float, default=60.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--split", choices=("train", "heldout"), default="train")
    parser.add_argument("--english", type=float, default=0.6,
                        help="fraction of the audio in English")  # fmt: skip
    parser.add_argument("--festival", type=float, default=0.25,
                        help="fraction of the English audio from Festival")  # fmt: skip
    parser.add_argument("--flite", type=float, default=0.0,
                        help="fraction of the English audio from Flite")  # fmt: skip
    parser.add_argument("--languages", default=None,
                        help="comma-separated eSpeak NG languages (default: every one of "
                             "ESPEAK_LANGUAGES; ESPEAK_EXTRA_LANGUAGES only when named)")  # fmt: skip
    parser.add_argument("--rate", default="120,230",
                        help="eSpeak NG speaking rate range, words per minute")  # fmt: skip
    parser.add_argument("--stretch", default="0.8,1.3",
                        help="Festival and Flite duration stretch range")  # fmt: skip
    args = parser.parse_args()
    known = {**ESPEAK_LANGUAGES, **ESPEAK_EXTRA_LANGUAGES}
    names = args.languages.split(",") if args.languages else list(ESPEAK_LANGUAGES)
    unknown = [n for n in names if n not in known]
    if unknown:
        parser.error(f"unknown eSpeak NG languages {unknown}; known: {', '.join(known)}")
    languages = {n: known[n] for n in names}
    rate_lo, rate_hi = (int(v) for v in args.rate.split(","))
    stretch_lo, stretch_hi = (float(v) for v in args.stretch.split(","))
    rng = random.Random(args.seed)
    args.out.mkdir(parents=True, exist_ok=True)
    english = catalogue_texts("de", english=True) + docstring_texts()
    # Texts alternate by hash between the splits so that no sentence is in both.
    held = args.split == "heldout"

    def split_of(texts: list[str]) -> list[str]:
        return [t for t in texts if (hash_text(t) % 5 == 0) == held]

    english = split_of(sorted(set(english)))
    foreign = {lang: split_of(catalogue_texts(lang, english=False))
               for lang in set(languages.values()) if lang != "en"}  # fmt: skip
    variants = HELDOUT_VARIANTS if held else TRAIN_VARIANTS
    festival_voices = FESTIVAL_HELDOUT if held else FESTIVAL_TRAIN
    flite_voices = FLITE_HELDOUT if held else FLITE_TRAIN
    espeak = Espeak()
    manifest: list[dict[str, object]] = []
    total_s = 0.0
    target_s = args.minutes * 60
    festival_jobs: list[tuple[str, str, float]] = []
    index = 0

    def text_for(pool: list[str]) -> str:
        return " ".join(rng.choice(pool) for _ in range(rng.randint(1, 3)))

    def save(audio: np.ndarray, phones: list[dict[str, object]], meta: dict[str, object]) -> None:
        nonlocal total_s, index
        if len(audio) < RATE // 2 or not phones:
            return
        name = f"{args.split}_{index:05d}"
        index += 1
        soundfile.write(args.out / f"{name}.wav", audio, RATE, subtype="PCM_16")
        (args.out / f"{name}.phones.json").write_text(json.dumps(phones))
        manifest.append({"id": name, **meta, "duration_s": len(audio) / RATE})
        total_s += len(audio) / RATE

    while total_s < target_s:
        if rng.random() < args.english:
            engine = rng.random()
            if engine < args.flite:
                voice, stretch = rng.choice(flite_voices), rng.uniform(stretch_lo, stretch_hi)
                text = text_for(english)
                audio, phones = flite_say(voice, text, stretch)
                save(audio, phones, {"engine": "flite", "voice": voice, "language": "en-us",
                                     "stretch": stretch, "text": text})  # fmt: skip
                continue
            if engine < args.flite + args.festival:
                voice = rng.choice(festival_voices)
                festival_jobs.append(
                    (voice, text_for(english), rng.uniform(stretch_lo, stretch_hi))
                )
                total_s += 3.0  # estimate; corrected when the batch is written
                continue
            language = rng.choice([k for k, v in languages.items() if v == "en"])
            text = text_for(english)
        else:
            language = rng.choice([k for k, v in languages.items() if v != "en"])
            pool = foreign.get(languages[language]) or english
            text = text_for(pool)
        variant = rng.choice(variants)
        rate_wpm = rng.randint(rate_lo, rate_hi)
        pitch, pitch_range = rng.randint(20, 80), rng.randint(20, 90)
        try:
            audio, phones = espeak.say(text, f"{language}+{variant}", rate_wpm, pitch, pitch_range)
        except RuntimeError:  # a variant this eSpeak NG build cannot combine with the language
            continue
        save(audio, phones, {"engine": "espeak-ng", "voice": f"{language}+{variant}",
                             "language": language, "rate_wpm": rate_wpm, "pitch": pitch,
                             "text": text})  # fmt: skip
    if festival_jobs:
        total_s -= 3.0 * len(festival_jobs)
        with tempfile.TemporaryDirectory() as tmp:
            for first in range(0, len(festival_jobs), 50):
                batch = festival_jobs[first : first + 50]
                for (voice, text, stretch), (audio, phones) in zip(
                    batch, festival_batch(batch, Path(tmp)), strict=True
                ):
                    save(audio, phones, {"engine": "festival", "voice": voice, "language": "en-us",
                                         "stretch": stretch, "text": text})  # fmt: skip
    (args.out / "manifest.json").write_text(json.dumps(manifest, indent=1, ensure_ascii=False))
    print(f"wrote {len(manifest)} utterances, {total_s / 60:.1f} min, to {args.out}")
    return 0


def hash_text(text: str) -> int:
    """A hash stable across runs (Python's str hash is salted)."""
    import zlib

    return zlib.crc32(text.encode("utf-8"))


if __name__ == "__main__":
    sys.exit(main())
