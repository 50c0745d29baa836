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
  emotion against without (target r >= 0.95), how many bilabial closures of the speech-only
  output (lips within 1 mm of rest while speaking) still close, and how much the emotion
  widens the narrowest 10 % of speaking frames (where b, m, p are, for a model that never
  closes fully);
* the layer's cost per streamed frame (target <= 0.2 ms), with the machine's load.

    python benchmarks/bench_behaviour.py [--seconds 60] [--emotion happy=0.6] [--speech paper]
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
from facekit.behaviour import EMOTIONS, Behaviour, BehaviourConfig, parse_emotion, track_prosody
from facekit.behaviour.prosody import ProsodyTracker
from facekit.behaviour.robot import EYE_LOOK_NAMES
from facekit.runtime import build_ik
from facekit.runtime.skin_model import SkinModel
from facekit.spec import load_spec
from facekit.spec.transmissions import Transmissions
from facekit.speech.audio import load_audio
from facekit.speech.inference import animate_file

RATE = 25.0
#: Lips within this of their rest pose count as closed (b, m, p) [mm].
CLOSED_MM = 1.0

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


def lip_vertices(spec) -> tuple[int, int]:  # type: ignore[no-untyped-def]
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    add_data_argument(parser)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--emotion", default="happy=0.6")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--speech", choices=("facekit", "paper"), default="facekit",
        help="coefficients from facekit's default speech model, or the paper model's output "
        "shipped beside the clips (*.openroboexp.txt; its demo's random blinks removed)",
    )  # fmt: skip
    args = parser.parse_args()
    clips = speech_clips(args.data)
    if clips is None:
        return 0
    paths = [clips / "jobs_speech_1.wav", clips / "mawanglang.wav"]
    paths = [p for p in paths if p.exists()] or sorted(clips.glob("*.wav"))
    audio = np.concatenate([load_audio(p).samples for p in paths])[: int(args.seconds * 16000)]
    seconds = len(audio) / 16000
    if args.speech == "paper":
        from facekit.coefficients import read_coefficients, to_rate

        takes = [to_rate(read_coefficients(p.with_suffix(".openroboexp.txt")), RATE) for p in paths]
        lengths = [len(load_audio(p).samples) / 16000 for p in paths]
        parts = []
        for take, length in zip(takes, lengths, strict=True):  # each take padded to its audio
            frames = round(length * RATE)
            values = np.zeros((frames, 51))
            values[: min(frames, take.num_frames)] = np.clip(take.values[:frames], 0.0, 1.0)
            parts.append(values)
        speech = np.concatenate(parts)[: int(seconds * RATE)]
        for name in BLENDSHAPE_NAMES:
            if name.startswith("eyeBlink"):
                speech[:, BLENDSHAPE_NAMES.index(name)] = 0.0
    else:
        with tempfile.TemporaryDirectory() as tmp:
            wav = Path(tmp) / "speech.wav"
            soundfile.write(wav, audio, 16000, subtype="FLOAT")
            speech = animate_file(wav).values
    prosody = track_prosody(audio, RATE)
    count = min(len(speech), len(prosody))
    speech, prosody = speech[:count], prosody[:count]
    spec = load_spec(DESIGN)
    config = BehaviourConfig(seed=args.seed)
    layer = Behaviour(spec, config)
    plain = layer.apply(speech, prosody=prosody)
    print(f"speech: {seconds:.1f} s ({', '.join(p.name for p in paths)}), {count} frames at {RATE:g} Hz "
          f"from the {args.speech} model; "
          f"design {DESIGN.name}; seed {args.seed}")  # fmt: skip
    for line in layer.notices:
        print(f"notice: {line}")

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
    runs = onsets(blink, 0.5)
    durations = []
    for k in runs:
        end = k
        while end < count and blink[end] >= 0.5:
            end += 1
        durations.append((end - k) / RATE)
    print(f"blink timing: close {timing.close_s * 1000:.0f} ms, closed {timing.closed_s * 1000:.0f} ms, "
          f"open {timing.open_s * 1000:.0f} ms; eyelid servo needs >= {servo * 1000:.0f} ms to close "
          f"(stretched: {timing.stretched}); shortest blink above half closure "
          f"{min(durations, default=0) * 1000:.0f} ms; {int(closed.sum())} fully closed frames")  # fmt: skip

    # ---- IK
    ik = build_ik(spec)
    commands = ik.solve_batch(plain.values, plain.head_pose)
    speech_commands = build_ik(spec).solve_batch(speech)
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
    inside = bool(
        np.all(commands >= limits[:, 0] - 1e-12) and np.all(commands <= limits[:, 1] + 1e-12)
    )
    low, high = transmissions.rate_bounds(np.vstack([np.zeros(len(names)), commands[:-1]]))
    rated = bool(np.all(commands >= low - 1e-9) and np.all(commands <= high + 1e-9))
    head_deg = np.degrees(plain.head_pose)
    print(f"commands inside limits: {inside}; within one tick of servo travel: {rated}; head "
          f"yaw/pitch/roll std {', '.join(f'{v:.2f}' for v in head_deg.std(0))} deg, max |.| "
          f"{', '.join(f'{v:.1f}' for v in np.abs(head_deg).max(0))} deg")  # fmt: skip

    # ---- emotion and the mouth
    skin = SkinModel.from_spec(spec)
    upper, lower = lip_vertices(spec)
    gap_plain = lip_gap_mm(skin, commands, upper, lower)
    gap_speech = lip_gap_mm(skin, speech_commands, upper, lower)
    speaking = np.array([p.speaking for p in prosody])
    # closures: speaking frames whose lips are within CLOSED_MM of the rest pose; a model
    # that never closes has none, so the narrowest 10 % of speaking frames are checked too
    closed_speech = (gap_speech <= CLOSED_MM) & speaking
    closures = onsets(closed_speech.astype(float), 0.5)
    narrow = speaking & (gap_speech <= np.percentile(gap_speech[speaking], 10))
    print(f"speech-only lip gap while speaking: min {gap_speech[speaking].min():.2f} mm, median "
          f"{np.median(gap_speech[speaking]):.2f} mm; {len(closures)} closures (gap <= "
          f"{CLOSED_MM} mm from rest), {int(narrow.sum())} narrowest frames (10 %)")  # fmt: skip
    settings = [parse_emotion(args.emotion)] + [
        (name, 1.0) for name in EMOTIONS if name != "neutral"
    ]
    for name, intensity in dict.fromkeys(settings):
        table = Behaviour(spec, config, emotion=(name, intensity)).apply(speech, prosody=prosody)
        emo_commands = build_ik(spec).solve_batch(table.values, table.head_pose)
        gap_emotion = lip_gap_mm(skin, emo_commands, upper, lower)
        r = float(np.corrcoef(gap_plain, gap_emotion)[0, 1])
        kept = 0
        for k in closures:
            end = k
            while end < count and closed_speech[end]:
                end += 1
            kept += int(np.min(gap_emotion[k:end]) <= CLOSED_MM)
        widened = gap_emotion[narrow] - gap_speech[narrow]
        print(f"{name}={intensity:g}: mouth opening (robot lip gap, FK of the IK commands) r = "
              f"{r:.3f} vs no emotion (target >= 0.95); closures kept {kept} of {len(closures)}; "
              f"narrowest frames widened by at most {widened.max():+.2f} mm (median "
              f"{np.median(widened):+.2f} mm)")  # fmt: skip

    # ---- cost
    layer = Behaviour(spec, BehaviourConfig(seed=args.seed), emotion=parse_emotion(args.emotion))
    tracker = ProsodyTracker(RATE)
    step_times, step_cpu, prosody_times, prosody_cpu = [], [], [], []
    hop = 640
    produced: list = []
    for k in range(count):
        start, cpu = time.perf_counter(), time.thread_time()
        produced += tracker.push(audio[k * hop : (k + 1) * hop])
        prosody_times.append(time.perf_counter() - start)
        prosody_cpu.append(time.thread_time() - cpu)
        frame = produced[k] if k < len(produced) else None
        start, cpu = time.perf_counter(), time.thread_time()
        layer.step(speech[k], frame)
        step_times.append(time.perf_counter() - start)
        step_cpu.append(time.thread_time() - cpu)
    reference = time.perf_counter()
    probe = np.zeros(3)
    for _ in range(10000):
        np.minimum(np.maximum(probe, 0.0), 1.0)
    probe_us = (time.perf_counter() - reference) / 10000 * 1e6
    step_ms = np.array(step_times) * 1000
    cpu_ms = np.array(step_cpu) * 1000
    print(f"cost per streamed frame: behaviour CPU time mean {cpu_ms.mean():.3f} ms, median "
          f"{np.median(cpu_ms):.3f} ms (target <= 0.2 ms); wall time mean {step_ms.mean():.3f} ms, "
          f"median {np.median(step_ms):.3f} ms, p99 {np.percentile(step_ms, 99):.3f} ms; "
          f"prosody tracker CPU {np.mean(prosody_cpu) * 1000:.3f} ms (wall {np.mean(prosody_times) * 1000:.3f} ms) "
          f"per 40 ms of audio; machine "
          f"load {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs (a 3-element numpy clamp takes "
          f"{probe_us:.2f} us here)")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
