"""The behaviour layer on 60 s of real speech, through the default robot's IK.

Speech: the shared clips (``../shared/data/speech``) concatenated and cut to ``--seconds``;
coefficients from facekit's default speech model; prosody from
:class:`facekit.behaviour.prosody.ProsodyTracker`. Prints, against the targets of issue 13:

* blinks per minute (target 15-25) and the share of blinks starting within 300 ms of a pause
  (target > 1/2). Pauses here are found independently of the layer's own tracker: offline,
  with global thresholds over the whole clip (frame energy below the 10th percentile plus a
  third of the 10th-95th percentile range, for at least 200 ms);
* the shortest blink closing time against what the eyelid servos can follow, and the eyelid
  command each blink reaches after the IK's rate limit (a twitch would reach less);
* saccade intervals (target 0.5-3 s), saccades being gaze (eye in head plus head) moves faster
  than 50 deg/s;
* neck (and eyeball) servo command standard deviation through the runtime IK of
  ``designs/default``, against a floor of 1 % of each servo's command range (the stillness
  criterion of the issue), and whether every command stays inside its limits and rate;
* mouth opening (the robot's lip gap from the IK commands, forward kinematics) with each
  emotion against without (target r >= 0.95); bilabial closures of the speech-only output and
  how many still close with each emotion. A closure is a run of speaking frames whose lip gap
  (change from the rig's neutral, closed lips) is within :data:`CLOSED_FRACTION` of the
  rig's own jawOpen lip travel (a rule from the rig, the same for any face and any speech
  model); also how much each emotion widens the narrowest 10 % of speaking frames;
* the per-frame cost in streaming (target <= 0.2 ms): the layer's step, the prosody tracker
  and both together (CPU and wall time: mean, median, p99), the idle path (no input), with
  the load average and a fixed calibration workload timed in the same run;
* streaming latency (target <= 200 ms, no frame late) of the default speech model paced in
  real time, behaviour off and on in the same run.

Speech sources (``--speech``, several with commas): ``facekit`` (the default model on 60 s of
the shared clips), ``text`` (the articulator driven by a transcript, forced-aligned to
``jobs_speech_1.wav``; the transcript is read from ``--transcript PATH``, not shipped) and
``paper`` (the paper model's output shipped beside the clips, its demo's random blinks
removed).

    python benchmarks/bench_behaviour.py [--seconds 60] [--emotion happy=0.6]
        [--speech facekit,text,paper --transcript jobs.txt] [--latency-seconds 60]
        [--reference-tracker OLD_PROSODY.py]

``--reference-tracker`` compares the prosody tracker with another version of its module
(``git show REV:facekit/behaviour/prosody.py > old.py``) on every shared clip: voicing
agreement, event counts and times, F0 difference.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile
from reference import add_data_argument, speech_clips

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.behaviour import (
    EMOTIONS,
    Behaviour,
    BehaviourConfig,
    BehaviourStream,
    parse_emotion,
    track_prosody,
)
from facekit.behaviour.robot import EYE_LOOK_NAMES
from facekit.runtime import build_ik
from facekit.runtime.skin_model import SkinModel
from facekit.spec import load_spec
from facekit.spec.transmissions import Transmissions
from facekit.speech.audio import load_audio
from facekit.speech.evaluation import CLOSURE_TOLERANCE
from facekit.speech.inference import animate_file

RATE = 25.0
#: Lips count as closed (b, m, p) within this fraction of the rig's jawOpen lip travel of
#: their neutral (closed) gap [-] (1 mm on a mouth whose jaw opens the lips by 33 mm): the
#: speech evaluation's one closure rule.
CLOSED_FRACTION = CLOSURE_TOLERANCE

#: Streaming latency budget [ms] and the chunk the audio arrives in [s].
LATENCY_BUDGET_MS = 200.0
CHUNK_S = 0.04

#: A gaze (eye + head) change faster than this per frame is a saccade (50 deg/s) [deg].
SACCADE_DEG_PER_FRAME = 2.0
DESIGN = Path(__file__).resolve().parents[1] / "designs" / "default"


def independent_pauses(samples: np.ndarray, min_s: float = 0.2) -> list[tuple[float, float]]:
    """Silent stretches [s] from global, offline thresholds (not the layer's tracker)."""
    hop = 160
    frames = len(samples) // hop
    energy = 10 * np.log10(
        np.mean(samples[: frames * hop].reshape(frames, hop) ** 2, axis=1) + 1e-12
    )
    low, high = np.percentile(energy, [10, 95])
    silent = energy < low + (high - low) / 3
    pauses, start = [], None
    for k, quiet in enumerate(np.append(silent, False)):
        if quiet and start is None:
            start = k
        elif not quiet and start is not None:
            if (k - start) * hop / 16000 >= min_s:
                pauses.append((start * hop / 16000, k * hop / 16000))
            start = None
    return pauses


def onsets(signal: np.ndarray, threshold: float) -> np.ndarray:
    """Frames where ``signal`` rises through ``threshold``."""
    above = signal >= threshold
    return np.nonzero(above[1:] & ~above[:-1])[0] + 1


def lip_vertices(spec) -> tuple[int, int]:
    """(upper, lower) lip vertices of a spec: the mouth vertex jawOpen lowers most, and the
    nearest vertex above it that jawOpen hardly moves."""
    jaw = spec.blendshapes[spec.blendshape_names.index("jawOpen")]
    mouth = np.nonzero(spec.vertex_regions == "mouth")[0]
    lower = int(mouth[np.argmin(jaw[mouth, 1])])
    drop = -jaw[lower, 1]
    neutral = spec.neutral
    candidates = [
        v for v in mouth
        if neutral[v, 1] >= neutral[lower, 1] and abs(neutral[v, 0] - neutral[lower, 0]) < 0.004
        and -jaw[v, 1] < 0.3 * drop
    ]  # fmt: skip
    upper = min(candidates, key=lambda v: np.linalg.norm(neutral[v] - neutral[lower]))
    return int(upper), lower


def lip_gap_mm(skin: SkinModel, commands: np.ndarray, upper: int, lower: int) -> np.ndarray:
    rows = [3 * upper + 1, 3 * lower + 1]
    flat = commands @ skin.linear[rows].T
    if skin.num_rotating:
        flat += skin.remainder(commands) @ skin.rotation_basis[rows].T
    return (flat[:, 0] - flat[:, 1]) * 1000.0


def load_source(name: str, clips: Path, seconds: float, transcript: Path | None):
    """(label, audio (n,) 16 kHz, speech-only coefficients (T, 51)) of one speech source."""
    paths = [clips / "jobs_speech_1.wav", clips / "mawanglang.wav"]
    paths = [p for p in paths if p.exists()] or sorted(clips.glob("*.wav"))
    if name == "text":
        from facekit.coefficients.smoothing import smooth_offline
        from facekit.speech.alignment import (
            ForcedAligner,
            alignment_coefficients,
            load_transcript,
        )

        if transcript is None:
            print("text: skipped (give --transcript, the text of jobs_speech_1.wav)")
            return None
        clip = load_audio(clips / "jobs_speech_1.wav")
        alignment = ForcedAligner().align(clip, load_transcript(transcript))
        raw = np.asarray(alignment_coefficients(alignment))
        speech = np.clip(smooth_offline(raw, RATE), 0.0, 1.0)  # as `facekit animate --text`
        label = (f"the transcript-driven articulator ({len(alignment.words)} words of "
                 f"{transcript.name} aligned to jobs_speech_1.wav)")  # fmt: skip
        return label, clip.samples[: int(seconds * 16000)], speech[: int(seconds * RATE)]
    audio = np.concatenate([load_audio(p).samples for p in paths])[: int(seconds * 16000)]
    names = ", ".join(p.name for p in paths)
    if name == "paper":
        from facekit.coefficients import read_coefficients, to_rate

        takes = [to_rate(read_coefficients(p.with_suffix(".openroboexp.txt")), RATE) for p in paths]
        lengths = [len(load_audio(p).samples) / 16000 for p in paths]
        parts = []
        for take, length in zip(takes, lengths, strict=True):  # each take padded to its audio
            frames = round(length * RATE)
            values = np.zeros((frames, 51))
            values[: min(frames, take.num_frames)] = np.clip(take.values[:frames], 0.0, 1.0)
            parts.append(values)
        speech = np.concatenate(parts)[: int(len(audio) / 16000 * RATE)]
        for shape in BLENDSHAPE_NAMES:
            if shape.startswith("eyeBlink"):
                speech[:, BLENDSHAPE_NAMES.index(shape)] = 0.0
        return f"the paper model's output ({names})", audio, speech
    with tempfile.TemporaryDirectory() as tmp:
        wav = Path(tmp) / "speech.wav"
        soundfile.write(wav, audio, 16000, subtype="FLOAT")
        speech = animate_file(wav).values
    return f"facekit's default speech model ({names})", audio, speech


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, end) frame ranges where ``mask`` is True."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(
        zip(np.nonzero(edges == 1)[0].tolist(), np.nonzero(edges == -1)[0].tolist(), strict=True)
    )


def report(label: str, audio: np.ndarray, speech: np.ndarray, spec, args, full: bool) -> None:
    """Every figure of the behaviour layer on one speech source (``full``: also blinks,
    gaze and servos; else the emotion and closure figures only)."""
    seconds = len(audio) / 16000
    prosody = track_prosody(audio, RATE)
    count = min(len(speech), len(prosody))
    speech, prosody = speech[:count], prosody[:count]
    config = BehaviourConfig(seed=args.seed)
    layer = Behaviour(spec, config)
    plain = layer.apply(speech, prosody=prosody)
    print(f"\n== speech: {seconds:.1f} s, {count} frames at {RATE:g} Hz from {label}; "
          f"design {DESIGN.name}; seed {args.seed}")  # fmt: skip
    ik = build_ik(spec)
    commands = ik.solve_batch(plain.values, plain.head_pose)
    speech_commands = build_ik(spec).solve_batch(speech)
    if full:
        for line in layer.notices:
            print(f"notice: {line}")
        figures(layer, plain, audio, commands, speech_commands, spec, count, seconds)

    # ---- emotion and the mouth
    skin = SkinModel.from_spec(spec)
    upper, lower = lip_vertices(spec)
    gap_plain = lip_gap_mm(skin, commands, upper, lower)
    gap_speech = lip_gap_mm(skin, speech_commands, upper, lower)
    jaw = np.zeros((1, 51))
    jaw[0, BLENDSHAPE_NAMES.index("jawOpen")] = 1.0
    travel = float(lip_gap_mm(skin, build_ik(spec).solve_batch(jaw), upper, lower)[0])
    closed_mm = CLOSED_FRACTION * travel
    speaking = np.array([p.speaking for p in prosody])
    closures = runs((gap_speech <= closed_mm) & speaking)
    narrow = speaking & (gap_speech <= np.percentile(gap_speech[speaking], 10))
    print(f"speech-only lip gap while speaking (change from the neutral, closed lips): min "
          f"{gap_speech[speaking].min():.2f} mm, median {np.median(gap_speech[speaking]):.2f} mm; "
          f"closure rule: gap <= {CLOSED_FRACTION * 100:.0f} % of the rig's jawOpen lip travel "
          f"({travel:.1f} mm) = {closed_mm:.2f} mm; {len(closures)} closures "
          f"({sum(b - a for a, b in closures)} frames) in the speech-only output; "
          f"{int(narrow.sum())} narrowest frames (10 %)")  # fmt: skip
    settings = [parse_emotion(args.emotion)] + [
        (name, 1.0) for name in EMOTIONS if name != "neutral"
    ]
    for name, intensity in dict.fromkeys(settings):
        table = Behaviour(spec, config, emotion=(name, intensity)).apply(speech, prosody=prosody)
        emo_commands = build_ik(spec).solve_batch(table.values, table.head_pose)
        gap_emotion = lip_gap_mm(skin, emo_commands, upper, lower)
        r = float(np.corrcoef(gap_plain, gap_emotion)[0, 1])
        lost = [(a, b) for a, b in closures if gap_emotion[a:b].min() > closed_mm]
        widened = gap_emotion[narrow] - gap_speech[narrow]
        worst = max((gap_emotion[a:b].min() for a, b in closures), default=float("nan"))
        print(f"{name}={intensity:g}: mouth opening (robot lip gap, FK of the IK commands) r = "
              f"{r:.3f} vs no emotion (target >= 0.95); closures kept {len(closures) - len(lost)} "
              f"of {len(closures)} (worst closure's narrowest gap {worst:.2f} mm"
              + (f"; lost at {', '.join(f'{a / RATE:.2f} s' for a, _ in lost[:5])}" if lost else "")
              + f"); narrowest frames widened by at most {widened.max():+.2f} mm (median "
              f"{np.median(widened):+.2f} mm)")  # fmt: skip


def figures(layer, plain, audio, commands, speech_commands, spec, count, seconds) -> None:
    """Blinks, gaze and servo figures of one run."""
    # ---- blinks
    blink = plain.values[:, BLENDSHAPE_NAMES.index("eyeBlinkLeft")]
    starts = onsets(blink, 0.05) / RATE
    rate = len(starts) / (seconds / 60)
    pauses = independent_pauses(audio)
    near = [min((max(a - s, 0.0, s - b) for a, b in pauses), default=np.inf) <= 0.3 for s in starts]
    print(f"blinks: {len(starts)} in {seconds:.0f} s = {rate:.1f}/min (target 15-25); "
          f"{np.mean(near) * 100:.0f} % within 300 ms of one of {len(pauses)} pauses "
          f"(target > 50 %)")  # fmt: skip
    timing = layer._blinks.timing
    servo = float(layer.robot.blink_close_min_s.max())
    closed = blink >= 0.95
    durations = [(b - a) / RATE for a, b in runs(blink >= 0.5)]
    print(f"blink timing: close {timing.close_s * 1000:.0f} ms, closed {timing.closed_s * 1000:.0f} ms, "
          f"open {timing.open_s * 1000:.0f} ms; eyelid servo needs >= {servo * 1000:.0f} ms to close "
          f"(stretched: {timing.stretched}); shortest blink above half closure "
          f"{min(durations, default=0) * 1000:.0f} ms; {int(closed.sum())} fully closed frames")  # fmt: skip
    names = [a.name for a in spec.actuators]
    blink_row = spec.blendshape_commands[spec.blendshape_names.index("eyeBlinkLeft")]
    lid = int(np.argmax(np.abs(blink_row)))
    reached = []
    for k in onsets(blink, 0.05):
        window = commands[k : k + int(timing.duration_s * RATE) + 2, lid]
        reached.append(float(np.max(np.abs(window))) / abs(blink_row[lid]))
    print(f"eyelid servo {names[lid]}: every blink reaches >= {min(reached, default=0) * 100:.0f} % "
          f"of the full-blink command after the IK's rate limit (median "
          f"{np.median(reached) * 100:.0f} %)")  # fmt: skip

    # ---- gaze
    looks = np.array([[BLENDSHAPE_NAMES.index(n) for n in eye] for eye in EYE_LOOK_NAMES])
    eye_deg = layer.robot.eye_deg
    vals = plain.values[:, looks[0]] * eye_deg[0]
    head = np.degrees(plain.head_pose)
    yaw = vals[:, 0] - vals[:, 1] + head[:, 0]  # gaze = eye in head + head
    pitch = vals[:, 3] - vals[:, 2] + head[:, 1]
    jumps = np.hypot(np.diff(yaw), np.diff(pitch))
    fast = jumps > SACCADE_DEG_PER_FRAME
    saccade_frames = np.nonzero(fast & ~np.append(False, fast[:-1]))[0]
    intervals = np.diff(saccade_frames) / RATE
    if len(intervals):
        inside = np.mean((intervals >= 0.5) & (intervals <= 3.0)) * 100
        print(f"saccades (gaze faster than {SACCADE_DEG_PER_FRAME * RATE:.0f} deg/s): {len(saccade_frames)}; interval median {np.median(intervals):.2f} s, "
              f"5-95 % {np.percentile(intervals, 5):.2f}-{np.percentile(intervals, 95):.2f} s, "
              f"{inside:.0f} % in 0.5-3 s (target: every 0.5-3 s); micro-saccades included in "
              f"{layer.saccade_count} gaze moves")  # fmt: skip

    # ---- servos
    limits = spec.command_limits
    span = limits[:, 1] - limits[:, 0]
    transmissions = Transmissions.from_spec(spec)
    for label, table in (("behaviour", commands), ("speech only", speech_commands)):
        std = table.std(axis=0) / span
        neck = spec.neck_actuator_indices
        eyes = [i for i, n in enumerate(names) if n.startswith("eyeball")]
        still = int(np.sum(std < 0.01))
        print(f"{label}: neck servo std {', '.join(f'{names[i]} {std[i] * 100:.1f} %' for i in neck)} "
              f"of range (floor 1 %); eyeball servos {', '.join(f'{std[i] * 100:.1f}' for i in eyes)} %; "
              f"{still} of {len(names)} servos below the floor")  # fmt: skip
    within = bool(
        np.all(commands >= limits[:, 0] - 1e-12) and np.all(commands <= limits[:, 1] + 1e-12)
    )
    low, high = transmissions.rate_bounds(np.vstack([np.zeros(len(names)), commands[:-1]]))
    rated = bool(np.all(commands >= low - 1e-9) and np.all(commands <= high + 1e-9))
    head_deg = np.degrees(plain.head_pose)
    print(f"commands inside limits: {within}; within one tick of servo travel: {rated}; head "
          f"yaw/pitch/roll std {', '.join(f'{v:.2f}' for v in head_deg.std(0))} deg, max |.| "
          f"{', '.join(f'{v:.1f}' for v in np.abs(head_deg).max(0))} deg")  # fmt: skip


def load_tracker_module(path: Path):
    """Another version of ``facekit/behaviour/prosody.py`` (e.g. ``git show REV:...``),
    imported as a module of the package (its relative imports resolve)."""
    import importlib.util
    import sys

    name = "facekit.behaviour._reference_prosody"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise SystemExit(f"--reference-tracker: cannot import {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def compare_trackers(reference: Path, clips: Path) -> None:
    """This tracker against another version of it on every shared clip: per-frame voicing
    agreement, event counts and how many lie within one frame of the other's, and the F0
    difference on frames both call voiced [semitones]."""
    import math

    other = load_tracker_module(reference)
    print(f"\n== prosody tracker against {reference} (offline, every clip)")
    for clip in sorted(clips.glob("*.wav")):
        samples = load_audio(clip).samples
        old, new = other.track_prosody(samples, RATE), track_prosody(samples, RATE)
        parts = [f"{clip.name} ({len(new)} frames):"]
        for field in ("voice", "voiced", "speaking"):
            agree = np.mean([bool(getattr(a, field)) == bool(getattr(b, field))
                             for a, b in zip(old, new, strict=True)])  # fmt: skip
            parts.append(f"{field} agrees on {agree * 100:.1f} %;")
        for field in ("phrase_start", "phrase_end", "question", "accent", "emphasis"):
            a = np.array([round(f.time_s * RATE) for f in old if getattr(f, field)])
            b = np.array([round(f.time_s * RATE) for f in new if getattr(f, field)])
            near = sum(1 for t in a if len(b) and np.abs(b - t).min() <= 1)
            parts.append(f"{field} {len(a)} -> {len(b)} ({near} within a frame);")
        both = [12 * math.log2(b.f0_hz / a.f0_hz) for a, b in zip(old, new, strict=True)
                if a.voiced and b.voiced]  # fmt: skip
        st = np.abs(np.array(both))
        parts.append(f"F0 on {len(st)} frames voiced in both: median |difference| "
                     f"{np.median(st):.3f} semitones, 90th percentile {np.percentile(st, 90):.3f}, "
                     f"over 1 semitone {np.mean(st > 1) * 100:.1f} %")  # fmt: skip
        print(" ".join(parts))


def calibration_us() -> float:
    """CPU time of a fixed workload [us]: a (2, 1024) real FFT and a 51-float Python clamp
    loop, the two kinds of work a behaviour frame does (median of 200 repetitions)."""
    x = np.random.default_rng(0).standard_normal((2, 1024))
    values = x[0, :51].tolist()
    times = []
    for _ in range(200):
        start = time.thread_time()
        np.fft.rfft(x)
        _ = [min(max(v, 0.0), 1.0) for v in values]
        times.append(time.thread_time() - start)
    return float(np.median(times)) * 1e6


def stats(values_s: list[float]) -> str:
    ms = np.array(values_s) * 1000
    return (f"mean {ms.mean():.3f} ms, median {np.median(ms):.3f} ms, "
            f"p99 {np.percentile(ms, 99):.3f} ms")  # fmt: skip


def cost(spec, audio: np.ndarray, speech: np.ndarray, args) -> None:
    """Per-frame cost of the streaming path: BehaviourStream (prosody tracker + layer) fed
    40 ms chunks, and the idle path (no input: zero coefficients, no audio)."""
    load_before = os.getloadavg()
    calibration = [calibration_us()]
    stream = BehaviourStream(
        Behaviour(spec, BehaviourConfig(seed=args.seed), emotion=parse_emotion(args.emotion))
    )
    hop = round(16000 / RATE)
    count = min(len(speech), len(audio) // hop)
    track_cpu, track_wall, step_cpu, step_wall, total_cpu = [], [], [], [], []
    for k in range(count):
        wall, cpu = time.perf_counter(), time.thread_time()
        stream.push_audio(audio[k * hop : (k + 1) * hop])
        mid_wall, mid_cpu = time.perf_counter(), time.thread_time()
        stream.frame(k / RATE, speech[k])
        end_wall, end_cpu = time.perf_counter(), time.thread_time()
        track_cpu.append(mid_cpu - cpu)
        track_wall.append(mid_wall - wall)
        step_cpu.append(end_cpu - mid_cpu)
        step_wall.append(end_wall - mid_wall)
        total_cpu.append(end_cpu - cpu)
    calibration.append(calibration_us())
    idle = Behaviour(spec, BehaviourConfig(seed=args.seed))
    rest = np.zeros(51)
    idle_cpu, idle_wall = [], []
    for _ in range(count):
        wall, cpu = time.perf_counter(), time.thread_time()
        idle.step(rest)
        idle_cpu.append(time.thread_time() - cpu)
        idle_wall.append(time.perf_counter() - wall)
    calibration.append(calibration_us())
    load_after = os.getloadavg()
    print(
        f"\n== cost per streamed frame ({count} frames, emotion {args.emotion}; target <= 0.2 ms)"
    )
    print(f"layer step: CPU {stats(step_cpu)}; wall {stats(step_wall)}")
    print(f"prosody tracker (40 ms of audio): CPU {stats(track_cpu)}; wall {stats(track_wall)}")
    print(f"both (what behaviour adds to a streamed frame): CPU {stats(total_cpu)}")
    print(f"idle (no input, no audio): CPU {stats(idle_cpu)}; wall {stats(idle_wall)}")
    unit = float(np.median(calibration)) / 1000  # [ms]
    print(f"machine: load average {load_before[0]:.2f} before, {load_after[0]:.2f} after, on "
          f"{os.cpu_count()} CPUs; calibration workload (a (2, 1024) rfft + a 51-float clamp "
          f"loop) {', '.join(f'{c:.1f}' for c in calibration)} us CPU (before, between, after); "
          f"in calibration units: layer step {np.mean(step_cpu) * 1000 / unit:.1f}, tracker "
          f"{np.mean(track_cpu) * 1000 / unit:.1f}, both {np.mean(total_cpu) * 1000 / unit:.1f}, "
          f"idle {np.mean(idle_cpu) * 1000 / unit:.1f}")  # fmt: skip


def _stamped(source, start: list[float]):
    """Pass timed chunks through, noting in ``start[0]`` when the audio began [s]."""
    for arrival, chunk in source:
        if not start[0]:
            start[0] = arrival - len(chunk) / 16000
        yield arrival, chunk


def latency(spec, audio: np.ndarray, seconds: float, args) -> None:
    """Streaming latency of the default model paced in real time, behaviour off then on.

    A frame's latency: the wall time it leaves (after the behaviour layer, when on) minus
    the wall time its audio sample arrived.
    """
    from facekit.speech.stream import iter_stream, paced_blocks
    from facekit.speech.stream.articulator import StreamingArticulator

    samples = np.tile(audio, int(seconds * 16000) // len(audio) + 1)[: int(seconds * 16000)]
    print(
        f"\n== streaming latency: {seconds:.0f} s of speech in {CHUNK_S * 1000:.0f} ms chunks, "
        f"paced in real time, default model (target <= {LATENCY_BUDGET_MS:.0f} ms, none late)"
    )
    for on in (False, True):
        animator = StreamingArticulator()
        live = BehaviourStream(Behaviour(spec, BehaviourConfig(seed=args.seed),
                                         emotion=parse_emotion(args.emotion))) if on else None  # fmt: skip
        blocks = paced_blocks(samples, chunk_s=CHUNK_S, realtime=True)
        start = [0.0]
        blocks = _stamped(blocks, start)
        if live is not None:
            blocks = live.tap(blocks)
        delays = []
        for t, values in iter_stream(animator, blocks):
            if live is not None:
                live.frame(t, values)
            delays.append(time.perf_counter() - (start[0] + t))
        ms = np.array(delays[: int(seconds * RATE) - 10]) * 1000  # the flushed tail never "arrives"
        print(f"behaviour {'on ' if on else 'off'}: {len(ms)} frames, look-ahead "
              f"{animator.lookahead_s * 1000:.0f} ms; latency median {np.median(ms):.0f} ms, p99 "
              f"{np.percentile(ms, 99):.0f} ms, max {ms.max():.0f} ms; over {LATENCY_BUDGET_MS:.0f} ms: "
              f"{int(np.sum(ms > LATENCY_BUDGET_MS))}; load average {os.getloadavg()[0]:.2f}")  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--emotion", default="happy=0.6")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--speech", default="facekit",
        help="speech sources, comma-separated: facekit (the default model), text (the "
        "transcript-driven articulator; needs --transcript), paper (the paper model's output)",
    )  # fmt: skip
    parser.add_argument("--transcript", type=Path, help="text of jobs_speech_1.wav (for text)")
    parser.add_argument("--latency-seconds", type=float, default=60.0, help="0: skip")
    parser.add_argument("--no-cost", action="store_true", help="skip the per-frame cost")
    parser.add_argument(
        "--reference-tracker", type=Path,
        help="another version of facekit/behaviour/prosody.py to compare the tracker with",
    )  # fmt: skip
    args = parser.parse_args()
    sources = [s.strip() for s in args.speech.split(",") if s.strip()]
    unknown = [s for s in sources if s not in ("facekit", "text", "paper")]
    if unknown or not sources:
        parser.error(f"--speech takes facekit, text, paper (comma-separated), got {args.speech!r}")
    clips = speech_clips(args.data)
    if clips is None:
        return 0
    if args.reference_tracker is not None:
        compare_trackers(args.reference_tracker, clips)
    spec = load_spec(DESIGN)
    first = None
    for name in sources:
        loaded = load_source(name, clips, args.seconds, args.transcript)
        if loaded is None:
            continue
        label, audio, speech = loaded
        report(label, audio, speech, spec, args, full=first is None)
        first = first or (audio, speech)
    if first is None:
        return 0
    if not args.no_cost:
        cost(spec, *first, args)
    if args.latency_seconds > 0:
        latency(spec, first[0], args.latency_seconds, args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
