"""``facekit animate``: speech audio (or TTS phoneme timings) -> ARKit coefficients."""

from __future__ import annotations

import argparse
import sys
import time

from .behaviour_options import add_behaviour_arguments, behaviour_from_args

HELP = "speech audio -> ARKit coefficients"

FORMATS = ("csv", "livelink")

#: What each --smoothing does, as printed.
SMOOTHING_TEXT = {
    "release": "the OpenRoboExp release's causal 5th-order 6.5 Hz Butterworth (lfilter)",
    "zero-phase": "facekit's zero-phase 5th-order 7 Hz Butterworth",
    "none": "none (the network's raw frames)",
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "audio", nargs="?", help="speech file (WAV/FLAC/OGG, any rate and channels)"
    )
    parser.add_argument(
        "-o", "--output", help="coefficient file to write (facekit CSV or Live Link)"
    )
    parser.add_argument(
        "--model",
        default="default",
        help="'default' (embedded, offline), a checkpoint file or run folder of 'facekit train', "
        "or openroboexp:PATH/best.pth (the paper's released model)",
    )
    parser.add_argument(
        "--style",
        default=None,
        help="speaking style index or name (checkpoints; the release's 12 VOCASET subjects)",
    )
    parser.add_argument(
        "--smoothing",
        default=None,
        choices=("release", "zero-phase", "none"),
        help="output low-pass: 'release' (the OpenRoboExp release's causal 6.5 Hz Butterworth, "
        "the default for openroboexp:), 'zero-phase' (facekit's 7 Hz, the default otherwise) "
        "or 'none'",
    )
    parser.add_argument("--format", default="csv", choices=FORMATS, help="output format")
    parser.add_argument(
        "--phonemes",
        help="JSON phoneme timings [{phoneme, start, end}] instead of audio analysis (with a "
        "speech file too, e.g. the TTS audio, the behaviour's prosody follows that file)",
    )
    parser.add_argument(
        "--text",
        help="transcript of the speech file (English): forced alignment; where the "
        "words do not fit the audio the default model animates, and the command says so",
    )
    parser.add_argument("--text-file", help="the transcript as a UTF-8 text file")
    parser.add_argument("--pronounce", action="append", default=[], metavar='WORD="PH ON ES"',
                        help="--text: ARPAbet pronunciation of a word, instead of the "
                        "dictionary's or the guess for a word it lacks (repeatable)")  # fmt: skip
    parser.add_argument(
        "--stream", action="store_true", help="causal streaming, paced in real time"
    )
    parser.add_argument("--input", default=None, help="stream source: 'mic' or an audio file")
    parser.add_argument(
        "--robot", default=None, help="robot design folder to drive while streaming"
    )
    parser.add_argument(
        "--backend", default="sim", choices=("sim", "serial"), help="--robot: servo backend"
    )
    parser.add_argument("--port", default=None, help="--robot --backend serial: e.g. /dev/ttyUSB0")
    parser.add_argument(
        "--lookahead-ms",
        type=float,
        default=None,
        help="streaming look-ahead budget in ms (default model: what its network needs, 147.5 "
        "ms, 67.5 with --latency low; less is refused; a checkpoint: the whole window's, exact "
        "network windows)",
    )
    parser.add_argument(
        "--latency",
        default=None,
        help="the default model's network: 'default' (120 ms of the future, 147.5 ms "
        "look-ahead streaming) or 'low' (40 ms, 67.5 ms look-ahead, for live use); offline "
        "gives the raw frames its stream gives (then zero-phase filtered; the stream's "
        "filter is causal)",
    )
    parser.add_argument(
        "--no-pacing", action="store_true", help="stream a file as fast as possible"
    )
    parser.add_argument("--wav2vec2-model", default=None,
                        help="hub id or local folder replacing a wav2vec2 checkpoint's front-end model")  # fmt: skip
    add_behaviour_arguments(parser)


def _behaviour(args: argparse.Namespace) -> object:
    """The behaviour layer the options ask for (robot-aware with ``--robot``), or None."""
    from ..spec import load_spec

    return behaviour_from_args(args, load_spec(args.robot) if args.robot else None)


def _write(args: argparse.Namespace, sequence: object, layer: object, audio: object = None) -> None:
    """Add the behaviour ``layer`` (:func:`_behaviour`'s; prosody from ``audio``, a speech
    file, when there is one), write."""
    from ..behaviour import Behaviour
    from ..behaviour.sequence import behave_sequence
    from ..coefficients import CoefficientSequence, write_coefficients

    assert isinstance(sequence, CoefficientSequence)
    if isinstance(layer, Behaviour):
        from ..speech.audio import load_audio

        samples = None if audio is None else load_audio(str(audio)).samples
        sequence = behave_sequence(layer, sequence, samples)
    written = write_coefficients(
        args.output, sequence, format="facekit" if args.format == "csv" else "livelink"
    )
    print(f"wrote {sequence.num_frames} frames ({sequence.duration_s:.1f} s at 25 Hz) to {written}")


def _robot_player(args: argparse.Namespace) -> object:
    """A runtime Player for ``--robot`` (spec folder) on the chosen backend."""
    from ..errors import ServoIOError
    from ..io.backends import create_backend
    from ..runtime.playback import Player
    from ..spec import load_spec

    spec = load_spec(args.robot)
    options: dict[str, object] = {}
    if args.backend == "serial":
        if not args.port:
            raise ServoIOError("--backend serial needs --port (e.g. /dev/ttyUSB0)")
        options.update(port=args.port)
    return Player(spec, create_backend(args.backend, spec, **options))


def _write_timed_phones(
    args: argparse.Namespace, values: object, layer: object, audio: object = None
) -> None:
    """Coefficients of timed phones -> the output file (the one path of ``--phonemes`` and
    ``--text``; both give final, filtered values)."""
    import numpy as np

    from ..coefficients import CoefficientSequence
    from ..speech.frontends.base import FEATURE_RATE_HZ

    _write(args, CoefficientSequence.from_rate(np.asarray(values), FEATURE_RATE_HZ), layer, audio)


def _run_aligned(args: argparse.Namespace) -> int:
    from ..errors import SpeechError
    from ..speech.alignment import (
        ForcedAligner,
        animate_transcript,
        load_transcript,
        parse_pronunciation,
    )
    from ..speech.audio import load_audio

    if args.text is not None and args.text_file:
        raise SpeechError("give the transcript once: --text or --text-file, not both")
    if args.phonemes or args.stream:
        raise SpeechError("--text aligns a speech file offline; it does not combine with "
                          "--phonemes or --stream")  # fmt: skip
    if args.model != "default" or args.latency is not None:
        raise SpeechError("--text drives the embedded articulator from the aligned phones; "
                          "--model and --latency apply to audio analysis without a "
                          "transcript")  # fmt: skip
    if not args.audio:
        raise SpeechError("--text needs the speech file it transcribes")
    if not args.output:
        raise SpeechError("give -o/--output for the coefficient file")
    text = load_transcript(args.text_file) if args.text_file else args.text
    aligner = ForcedAligner(dict(parse_pronunciation(p) for p in args.pronounce))
    result = animate_transcript(load_audio(args.audio), text, aligner)
    print(result.message)
    _write_timed_phones(args, result.values, _behaviour(args), args.audio)
    return 0


def _inputs(args: argparse.Namespace) -> list[str]:
    """Every file or folder the command reads (an output must be none of them)."""
    model = args.model.removeprefix("openroboexp:") if args.model else None
    named = (args.audio, args.input, args.phonemes, args.text_file, args.robot, model)
    return [str(p) for p in named if p and p not in ("mic", "default")]


def run(args: argparse.Namespace) -> int:
    from ..atomic import check_output
    from ..errors import SpeechError

    if args.smoothing and (args.stream or args.phonemes or args.text is not None or args.text_file):
        raise SpeechError("--smoothing applies to animating a speech file offline with --model; "
                          "not to --stream, --phonemes or --text")  # fmt: skip
    if not args.stream:
        stream_only = (("--lookahead-ms", args.lookahead_ms is not None),
                       ("--no-pacing", args.no_pacing), ("--input", args.input is not None))  # fmt: skip
        for option, given in stream_only:
            if given:
                raise SpeechError(f"{option} applies to streaming: it needs --stream")
    elif args.phonemes:
        raise SpeechError("--phonemes drives the articulator from timed phones offline; "
                          "--stream animates audio (--input mic or a file)")  # fmt: skip
    if args.output:
        check_output(args.output, _inputs(args), what="coefficient file")
    if args.text is not None or args.text_file:
        return _run_aligned(args)
    if args.pronounce:
        raise SpeechError("--pronounce applies to --text/--text-file alignment")
    if args.stream:
        return _run_stream(args)
    if args.phonemes:
        from ..speech.phoneme_timings import finished_values, load_timings, timings_coefficients

        if not args.output:
            raise SpeechError("give -o/--output for the coefficient file")
        if args.latency is not None:
            raise SpeechError("--latency chooses the default model's network for audio; "
                              "--phonemes drives the articulator from timed phones")  # fmt: skip
        timings = load_timings(args.phonemes)
        layer = _behaviour(args)  # built once (with --robot: the spec read once)
        if args.audio:  # the TTS audio of the timings: the behaviour's prosody, as with --text
            from ..speech.audio import check_audio_file

            if layer is None:  # before the audio is decoded
                raise SpeechError(
                    f"--phonemes: the mouth follows the timings, and with --behaviour none "
                    f"nothing uses the speech file {args.audio}; drop it, or keep the "
                    "behaviour layer (its head motion and brows follow the speech's loudness)"
                )
            check_audio_file(args.audio)
            print(
                f"the mouth follows {args.phonemes}; the behaviour's prosody follows {args.audio}"
            )
        _write_timed_phones(args, finished_values(timings_coefficients(timings)), layer, args.audio)
        return 0
    if not args.audio:
        raise SpeechError("give a speech file (or --phonemes timings.json, or --stream)")
    if not args.output:
        raise SpeechError("give -o/--output for the coefficient file")
    from ..speech.inference import animate_file, load_animator

    animator = load_animator(
        args.model, args.style, wav2vec2_model=args.wav2vec2_model, latency=args.latency
    )
    smoothing = args.smoothing or getattr(animator, "smoothing", "zero-phase")
    sequence = animate_file(args.audio, animator=animator, smoothing=smoothing)
    print(f"smoothing: {SMOOTHING_TEXT[smoothing]}")
    _write(args, sequence, _behaviour(args), args.audio)
    return 0


def _run_stream(args: argparse.Namespace) -> int:
    from collections.abc import Iterator

    import numpy as np
    from numpy.typing import NDArray

    from ..coefficients import CoefficientSequence
    from ..errors import SpeechError
    from ..speech.audio import load_audio
    from ..speech.frontends.base import FEATURE_RATE_HZ
    from ..speech.stream import (
        StreamingNetwork,
        iter_stream,
        load_streaming_animator,
        microphone_blocks,
        paced_blocks,
    )
    from ..speech.stream.driver import FrameTiming

    source = args.input or args.audio
    if source is None:
        raise SpeechError("give --input mic or --input FILE for --stream")
    if source == "mic" and args.no_pacing:
        raise SpeechError("--no-pacing streams a file as fast as it is read; the microphone "
                          "comes in real time")  # fmt: skip
    budget = None if args.lookahead_ms is None else args.lookahead_ms / 1000.0
    animator = load_streaming_animator(
        args.model, args.style, budget, args.wav2vec2_model, args.latency
    )
    if isinstance(animator, StreamingNetwork):
        window = "the whole network window" if animator.exact else "network window cut short"
        print(f"streaming {args.model} ({animator.animator.frontend.name} front-end): look-ahead "
              f"{animator.lookahead_s * 1000:.1f} ms, {window}")  # fmt: skip
    blocks = (
        microphone_blocks()
        if source == "mic"
        else paced_blocks(load_audio(source).samples, realtime=not args.no_pacing)
    )
    from ..behaviour import Behaviour, BehaviourStream

    layer = _behaviour(args)
    live = BehaviourStream(layer) if isinstance(layer, Behaviour) else None
    heads: list[NDArray[np.float64]] = []
    frames: list[tuple[float, NDArray[np.float64]]] = []
    timings: list[FrameTiming] = []
    if live is not None:
        blocks = live.tap(blocks)  # the prosody tracker hears the audio the animator hears

    def behave(
        stream: Iterator[tuple[float, NDArray[np.float64]]],
    ) -> Iterator[tuple[float, NDArray[np.float64]]]:
        for time_s, values in stream:
            if live is not None:
                began = time.perf_counter()
                frame = live.frame(time_s, values)
                values = frame.values
                heads.append(frame.head_pose)
                if timings and timings[-1].time_s == time_s:  # the latency includes behaviour
                    spent = time.perf_counter() - began
                    timings[-1] = FrameTiming(time_s, timings[-1].latency_s + spent)
            yield time_s, values

    def with_heads(
        stream: Iterator[tuple[float, NDArray[np.float64]]],
    ) -> Iterator[tuple[float, NDArray[np.float64], NDArray[np.float64]]]:
        for time_s, values in stream:  # the behaviour's head pose goes to the neck
            yield time_s, values, heads[-1] if heads else np.zeros(3)

    if args.robot:
        from ..runtime.bridge import stream_to_robot
        from ..runtime.playback import Player

        player = _robot_player(args)
        assert isinstance(player, Player)

        def produced() -> Iterator[tuple[float, NDArray[np.float64]]]:
            for frame in behave(iter_stream(animator, blocks, timings)):
                frames.append(frame)
                yield frame

        bridge = stream_to_robot(player, with_heads(produced()) if live is not None else produced())
        print(f"robot: {bridge.playback.frames} ticks, {bridge.playback.late_ticks} late; "
              f"{bridge.delivered} speech frames delivered, {bridge.dropped} superseded")  # fmt: skip
    else:
        try:
            frames.extend(behave(iter_stream(animator, blocks, timings)))
        except KeyboardInterrupt:
            print("stream stopped", file=sys.stderr)
            return 130
    latency = np.array([t.latency_s for t in timings]) * 1000
    if args.no_pacing:  # the audio arrived before its time: no latency to measure
        print(f"streamed {len(frames)} frames; latency not measured without pacing "
              f"(look-ahead {animator.lookahead_s * 1000:.0f} ms)")  # fmt: skip
    elif latency.size:
        print(f"streamed {len(frames)} frames; latency median {np.median(latency):.0f} ms, "
              f"max {latency.max():.0f} ms (look-ahead {animator.lookahead_s * 1000:.0f} ms)")  # fmt: skip
    if args.output and frames:
        from ..coefficients import write_coefficients

        values = np.stack([c for _, c in frames])
        head = np.stack(heads) if len(heads) == len(frames) else None
        sequence = CoefficientSequence.from_rate(values, FEATURE_RATE_HZ, head_pose=head)
        written = write_coefficients(
            args.output, sequence, format="facekit" if args.format == "csv" else "livelink"
        )
        print(
            f"wrote {sequence.num_frames} frames ({sequence.duration_s:.1f} s at 25 Hz) to {written}"
        )
    return 0
