"""The demo: the whole story on the embedded defaults, offline, into one report folder.

Designs a robot for facekit's own default face, animates the shipped example utterance with the
default speech model, adds the behaviour layer (blinks, glances, head motion, and an emotion
change 40 % into the clip unless an emotion or a timeline is given), drives the simulated robot
(IK and servo dynamics, once) and writes the report: the spec, the motion-space validation
(table, JSON, violin plots), tracking in simulation (JSON, violin plot), the coefficient
timeline over the waveform, the actuator traces, a rendered MP4 with the audio and static
viewer pages. Nothing is downloaded. ``facekit demo`` parses its options into
:class:`DemoOptions` and calls :func:`run_demo`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

from .behaviour import Behaviour, BehaviourConfig, EmotionEvent, EmotionTimeline

#: The example utterance shipped as package data (a copy of ``examples/speech_hello.wav``).
EXAMPLE_AUDIO = Path(__file__).resolve().parent / "data" / "speech_hello.wav"

#: The coefficients the demo plots when the behaviour layer is on: speech, emotion, blinks,
#: glances, brows.
BEHAVIOUR_CHANNELS: tuple[str, ...] = (
    "jawOpen", "mouthFunnel", "mouthSmileLeft", "eyeBlinkLeft", "eyeLookOutLeft",
    "eyeLookInLeft", "eyeLookUpLeft", "browInnerUp",
)  # fmt: skip

#: Without an emotion or a timeline the demo changes emotion this far into the clip ...
EMOTION_CHANGE_AT = 0.4
#: ... to this one.
EMOTION_CHANGE = ("happy", 0.7, 0.6)  # emotion, intensity, ramp [s]


@dataclass(frozen=True)
class DemoOptions:
    """What the demo does.

    Attributes:
        out: the report folder.
        quick: the design optimiser's draft rounds (faster, a little less accurate).
        audio: another speech file instead of :data:`EXAMPLE_AUDIO`.
        progress: progress bars while rendering.
        behaviour: the behaviour layer's configuration; None leaves the speech as it is.
        emotion: the run's emotion ``(name, intensity)``, or None.
        timeline: emotion changes in time, or None (with neither, the demo's own change).
    """

    out: Path = Path("facekit-demo")
    quick: bool = False
    audio: Path | None = None
    progress: bool = True
    behaviour: BehaviourConfig | None = field(default_factory=BehaviourConfig)
    emotion: tuple[str, float] | None = None
    timeline: EmotionTimeline | None = None


class DemoReport(NamedTuple):
    """What the demo wrote.

    Attributes:
        out: the report folder.
        files: the files in it, relative, sorted.
    """

    out: Path
    files: tuple[str, ...]


class _Steps:
    """Says each step with its wall time."""

    def __init__(self, say: Callable[[str], None]) -> None:
        self.say = say
        self.started = time.perf_counter()
        self._last = self.started

    def done(self, message: str) -> None:
        now = time.perf_counter()
        self.say(f"[{now - self.started:6.1f} s] {message} ({now - self._last:.1f} s)")
        self._last = now


def run_demo(options: DemoOptions, say: Callable[[str], None] = print) -> DemoReport:
    """Run every step of the demo.

    The audio (header and samples) and the report folder are checked before any work; the
    report is written into a temporary folder and moved into ``options.out`` at the end
    (:func:`facekit.atomic.atomic_folder`: a new ``out`` appears whole; into an existing one,
    which may be a link to or a mount of another file system, the files are moved one by
    one from a temporary folder inside it, every move checked first), so a failure midway
    leaves no half-written report.

    Args:
        options: what to do.
        say: where progress lines go.

    Raises:
        OutputError: the report folder is a file, an input, or cannot be created.
        SpeechError: the audio cannot be read or has NaN or infinite samples.
    """
    from .atomic import atomic_folder, check_output
    from .errors import OutputError
    from .speech.audio import check_audio_file

    out = Path(options.out)
    # the header and every sample (NaN/inf), before the design starts
    audio = check_audio_file(options.audio or EXAMPLE_AUDIO).path
    if out.exists() and not out.is_dir():
        raise OutputError(f"--out {out} exists and is not a folder")
    check_output(out / "speech.csv", [audio], what="report")  # before the design starts
    # the report is written into a temporary folder and moved into --out at the end: a
    # failure midway leaves --out as it was
    with atomic_folder(out) as staging:
        files = _write_report(options, audio, staging, say)
    return DemoReport(out, files)


def _write_report(
    options: DemoOptions, audio: Path, out: Path, say: Callable[[str], None]
) -> tuple[str, ...]:
    """Every step of the demo, written into ``out``; returns the files written, relative."""
    from .atomic import atomic_write
    from .behaviour.sequence import behave_sequence
    from .coefficients import write_coefficients
    from .design.optimise import DesignOptions, design_robot
    from .rig import load_default_face
    from .runtime.pipeline import PipelineOptions, simulate_sequence
    from .runtime.tracking import tracking_from_results
    from .spec import save_spec
    from .speech.audio import load_audio
    from .speech.inference import animate_file
    from .viz.design_report import design_files
    from .viz.playback import playback_from_result
    from .viz.plots import (
        actuator_trace_plot,
        coefficient_timeline_plot,
        tracking_violin_plot,
    )
    from .viz.render import render_video
    from .viz.viewer import FaceViewer

    steps = _Steps(say)

    rig = load_default_face()
    design = DesignOptions()
    if options.quick:
        # The draft's rounds: about 9 s for the default face instead of 20 on an idle 2-core
        # machine (several times both on a loaded one).
        design = DesignOptions.draft()
        say(
            "design: fewer optimiser rounds than the standard optimiser (the draft's: "
            f"pose_rounds {design.pose_rounds}, command_rounds {design.command_rounds}, "
            f"gauss_newton_steps {design.gauss_newton_steps}); "
            "'facekit design meshes/default_face' runs the standard one"
        )
    result = design_robot(rig, design, name="default_face")
    spec, report = result.spec, result.report
    robot = out / "robot"
    writers = design_files(result)
    save_spec(spec, robot, extra_files={"report.json": writers.pop("report.json")})
    with atomic_write(out / "motion_space.txt") as stream:
        stream.write(report.table() + "\n")
    for name, write in writers.items():  # the violin plots, beside the spec folder
        write(out / name)
    steps.done(
        f"designed {len(spec.control_points)} control points, {len(spec.actuators)} actuators"
    )
    say(report.table())

    sequence = animate_file(audio)
    waveform = load_audio(audio)
    layer = None
    if options.behaviour is not None:
        timeline = options.timeline
        if timeline is None and options.emotion is None:
            emotion, intensity, ramp = EMOTION_CHANGE
            at = EMOTION_CHANGE_AT * sequence.duration_s
            timeline = EmotionTimeline((EmotionEvent(at, emotion, intensity, ramp),))
        layer = Behaviour(
            spec, options.behaviour, emotion=options.emotion, timeline=timeline,
            on_notice=lambda line: say(f"behaviour: {line}"),
        )  # fmt: skip
    title = f"{audio.name}: default speech model"
    if layer is not None:
        sequence = behave_sequence(layer, sequence, waveform.samples)
        title += f" + behaviour (seed {layer.config.seed})"
    write_coefficients(out / "speech.csv", sequence)
    coefficient_timeline_plot(
        sequence, out / "coefficients.png", waveform=(waveform.samples, waveform.rate_hz),
        names=BEHAVIOUR_CHANNELS if layer is not None else None, title=title,
    )  # fmt: skip
    behaviour = (
        "" if layer is None else f", {layer.blink_count} blinks, {layer.saccade_count} gaze moves"
    )
    steps.done(
        f"animated {audio.name}: {sequence.num_frames} frames at {sequence.rate_hz:g} Hz{behaviour}"
    )

    # IK and the simulator run once; the playback, the traces, the video and the tracking
    # report all read this one result
    simulated = simulate_sequence(spec, sequence, PipelineOptions(dynamics=True), source=audio.name)
    for note in simulated.notes(audio.name):
        say(f"note: {note}")
    playback = playback_from_result(spec, simulated)
    tracking = tracking_from_results(spec, {audio.stem: simulated})
    tracking.to_json(out / "tracking.json")
    tracking_violin_plot(tracking, out / "tracking_violin.png")
    actuator_trace_plot(
        playback.time, playback.commands, spec, out / "actuators.png",
        servo_commands=playback.servo_commands,
    )  # fmt: skip
    median = {r: s.median_mm for r, s in tracking.regions.items() if r != "static"}
    steps.done(
        "simulated the robot (IK + servo dynamics); tracking median [mm]: "
        + ", ".join(f"{r} {m:.2f}" for r, m in median.items())
    )

    render = render_video(
        spec, sequence, out / "speech.mp4", audio=audio, side_by_side=True,
        progress=options.progress, playback=playback,
    )  # fmt: skip
    steps.done(f"rendered {render.frames} frames {render.width}x{render.height} with audio")

    viewer = FaceViewer(spec)
    viewer.show_control_points()
    viewer.save_html(out / "design.html")
    viewer.attach_audio(audio)
    viewer.animate(sequence, playback=playback)
    viewer.save_html(out / "viewer.html")
    steps.done("wrote the static viewer pages")

    return tuple(sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()))
