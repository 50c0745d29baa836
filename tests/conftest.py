"""Shared test fixtures: the reference data beside the checkout, skipped cleanly when absent."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """``../shared/data`` (see its README); skips the test where it is absent."""
    if not (SHARED_DATA / "README.md").exists():
        pytest.skip(f"reference data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def flame_rig_dir(shared_data: Path) -> Path:
    """The FLAME-topology ARKit rig folder (ABase.obj + 51 blendshape OBJs)."""
    path = shared_data / "flame-arkit"
    if not (path / "ABase.obj").exists():
        pytest.skip(f"FLAME ARKit rig not found at {path}")
    return path


@pytest.fixture(scope="session")
def speech_dir(shared_data: Path) -> Path:
    """Real speech clips with the paper model's coefficient output for each."""
    path = shared_data / "speech"
    if not path.is_dir():
        pytest.skip(f"speech clips not found at {path}")
    return path


def build_tiny_spec():  # type: ignore[no-untyped-def]
    """A small but complete robot spec: a 10x10 skin grid, one skin handle, one jaw joint.

    Three blendshapes (jawOpen, mouthSmileLeft, browInnerUp) reached by forward kinematics of
    their commands, three actuators (two face, one jaw) plus one neck actuator.
    """
    import numpy as np

    from facekit.kinematics import skin_displacements
    from facekit.spec import Actuator, ControlPoint, RobotSpec, ServoChannel

    xs, ys = np.meshgrid(np.linspace(-0.05, 0.05, 10), np.linspace(-0.05, 0.05, 10))
    neutral = np.column_stack([xs.ravel(), ys.ravel(), np.zeros(100)])
    faces = []
    for r in range(9):
        for c in range(9):
            i = r * 10 + c
            faces += [[i, i + 1, i + 10], [i + 1, i + 11, i + 10]]
    handle = ControlPoint(
        "mouth_corner_left", "mouth", "skin", neutral[55], np.eye(3),
        [[-5, 5], [-5, 5], [-3, 3]], [[-10, 10], [-10, 10], [-10, 10]], vertex=55,
    )  # fmt: skip
    jaw = ControlPoint(
        "jaw", "jaw", "joint", np.array([0.0, 0.0, -0.08]), np.eye(3),
        [[-2, 2], [-2, 2], [-2, 2]], [[-5, 25], [-5, 5], [-5, 5]],
    )  # fmt: skip
    points = (handle, jaw)
    weights = np.zeros((100, 2))
    distance = np.linalg.norm(neutral - neutral[55], axis=1)
    weights[:, 0] = np.clip(1.0 - distance / 0.03, 0.0, 1.0) * 0.9
    weights[neutral[:, 1] < -0.02, 1] = 1.0 - weights[neutral[:, 1] < -0.02, 0]
    actuators = (
        Actuator("mouth_corner_left.a0", "face", "mouth_corner_left",
                 np.array([0, 0, 0, 0.004, 0.003, 0.0]), -1.0, 1.0, "pulley", 14.0, 10.0,
                 ServoChannel(0, 0)),
        Actuator("mouth_corner_left.a1", "face", "mouth_corner_left",
                 np.array([0, 0, 0, 0.0, 0.0, 0.002]), 0.0, 1.0, "rocker", 12.0, 10.0,
                 ServoChannel(0, 1)),
        Actuator("jaw.a0", "jaw", "jaw", np.array([np.radians(20.0), 0, 0, 0, 0, 0]),
                 0.0, 1.0, "linkage", 20.0, 10.0, ServoChannel(0, 2)),
        Actuator("neck.yaw", "neck", "", np.array([0, np.radians(30.0), 0, 0, 0, 0]),
                 -1.0, 1.0, "linkage", 20.0, 30.0, ServoChannel(1, 0)),
    )  # fmt: skip
    names = ("jawOpen", "mouthSmileLeft", "browInnerUp")
    commands = np.array([[0.0, 0.0, 0.8, 0.0], [0.9, 0.3, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0]])
    matrix = np.zeros((12, 4))
    for a, act in enumerate(actuators[:3]):
        j = 0 if act.control_point == "mouth_corner_left" else 1
        matrix[6 * j : 6 * j + 6, a] = act.pose_per_unit
    poses = (commands @ matrix.T).reshape(3, 2, 6)
    pivots = np.stack([p.pivot for p in points])
    frames = np.stack([p.frame for p in points])
    reached = skin_displacements(neutral, weights, pivots, frames, poses)
    regions = np.where(neutral[:, 1] < -0.02, "jaw", "mouth")
    return RobotSpec(
        name="tiny", control_points=points, actuators=actuators, neutral=neutral,
        faces=np.array(faces), blendshape_names=names, blendshapes=reached,
        target_blendshapes=reached * 1.05, blendshape_commands=commands, weights=weights,
        vertex_regions=regions,
    )  # fmt: skip


@pytest.fixture()
def tiny_spec():  # type: ignore[no-untyped-def]
    """A small complete :class:`facekit.spec.RobotSpec` (see :func:`build_tiny_spec`)."""
    return build_tiny_spec()


# --- the default face, designed once per run ------------------------------------------------


@pytest.fixture(scope="module")
def face():  # type: ignore[no-untyped-def]
    """The default face rig, loaded afresh for each test module (a module may change its
    arrays; :func:`default_face` is the one shared by the whole run)."""
    from facekit.rig import load_default_face

    return load_default_face()


@pytest.fixture(scope="session")
def default_face():  # type: ignore[no-untyped-def]
    """The default face rig (:func:`facekit.rig.load_default_face`), loaded once per run."""
    from facekit.rig import load_default_face

    return load_default_face()


@pytest.fixture(scope="session")
def default_draft_design(default_face):  # type: ignore[no-untyped-def]
    """The default face designed with :meth:`DesignOptions.draft`, once per run (~30 s).

    Tests that only read the result share it; it must not be modified (the arrays are
    read-only and the dataclasses frozen).
    """
    from facekit.design.optimise import DesignOptions, design_robot

    return design_robot(default_face, DesignOptions.draft(), name="default_face")


def _same_draft_design(rig, options, layout, default_face) -> bool:  # type: ignore[no-untyped-def]
    import dataclasses

    import numpy as np

    from facekit.design.optimise import REGION_EMPHASIS, DesignOptions

    if layout is not None or not isinstance(options, DesignOptions):
        return False
    emphasis = options.region_emphasis if options.region_emphasis is not None else REGION_EMPHASIS
    if dataclasses.replace(options, region_emphasis=dict(emphasis)) != dataclasses.replace(
        DesignOptions.draft(), region_emphasis=dict(REGION_EMPHASIS)
    ):
        return False
    return (
        rig.blendshape_names == default_face.blendshape_names
        and np.array_equal(rig.neutral, default_face.neutral)
        and np.array_equal(rig.faces, default_face.faces)
        and np.array_equal(rig.displacements, default_face.displacements)
        and np.array_equal(rig.vertex_regions, default_face.vertex_regions)
    )


@pytest.fixture()
def reuse_default_design(monkeypatch, default_face, default_draft_design):  # type: ignore[no-untyped-def]
    """Let commands that design the default face with the draft settings reuse the session's
    design instead of optimising again (about 15-30 s each).

    The design is deterministic (``test_optimise.py::test_deterministic``), so the command
    sees exactly what it would have computed; any other rig, option or layout is designed for
    real. Returns the list of design names served from the cache.
    """
    import dataclasses

    from facekit.design import optimise

    real = optimise.design_robot
    served: list[str | None] = []

    def design_robot(rig, options=None, layout=None, name=None, progress=None):  # type: ignore[no-untyped-def]
        if not _same_draft_design(rig, options, layout, default_face):
            return real(rig, options, layout, name=name, progress=progress)
        served.append(name)
        spec = dataclasses.replace(default_draft_design.spec, name=name or "robot")
        return dataclasses.replace(default_draft_design, spec=spec)

    monkeypatch.setattr(optimise, "design_robot", design_robot)
    return served


# --- processes a test starts: always ended, even when the test fails ------------------------


@pytest.fixture(scope="session")
def fk_device_executable(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The fake board's executable (``firmware/host/fk_device.c``), compiled once per run."""
    import shutil

    from facekit.io.fake_device import build_fake_device

    if shutil.which("gcc") is None:
        pytest.skip("gcc is not installed")
    return build_fake_device(tmp_path_factory.mktemp("fk_device"))


@pytest.fixture()
def fake_device(request: pytest.FixtureRequest):  # type: ignore[no-untyped-def]
    """Factory ``fake_device(folder, **options) -> FakeDevice`` (not started).

    Every device made is unplugged (:meth:`FakeDevice.vanish`: its process ended, its pty
    closed) when the test ends, passed or failed, so no ``fk_device`` process outlives it.
    Firmware devices use the session's compiled executable unless ``executable`` is given.
    """
    import shutil

    from facekit.io.fake_device import FakeDevice

    made: list[FakeDevice] = []

    def make(folder: Path, **options: object) -> FakeDevice:
        firmware = options.get("behaviour", "firmware") == "firmware"
        if "executable" not in options and (firmware or shutil.which("gcc")):
            # also for a device that may become() the firmware later
            options["executable"] = request.getfixturevalue("fk_device_executable")
        device = FakeDevice(folder, **options)  # type: ignore[arg-type]
        made.append(device)
        return device

    yield make
    for device in made:
        device.vanish()


class PtySession:
    """A command whose stdin, stdout and stderr are a pseudo-terminal.

    :meth:`expect` waits for a marker in the output and fails the test (with the output so
    far) if it does not come in time or the command exits first.
    """

    def __init__(self, argv: list[str], **popen: object) -> None:
        import os
        import subprocess

        master, slave = os.openpty()
        self.master = master
        self.process = subprocess.Popen(
            argv, stdin=slave, stdout=slave, stderr=slave, close_fds=True, **popen  # type: ignore[call-overload]
        )  # fmt: skip
        os.close(slave)
        self.output = b""

    def read(self, timeout: float = 0.05) -> bytes | None:
        """Read what the command wrote within ``timeout`` s (b"" if nothing); None once the
        pty has closed (the command ended)."""
        import os
        import select

        if not select.select([self.master], [], [], timeout)[0]:
            return b""
        try:
            data = os.read(self.master, 4096)
        except OSError:  # the command ended and the pty closed
            return None
        if not data:
            return None
        self.output += data
        return data

    def expect(self, marker: bytes, timeout: float = 60.0) -> None:
        """Wait until ``marker`` is in the output; fail the test after ``timeout`` s."""
        import time

        deadline = time.monotonic() + timeout
        while marker not in self.output:
            if time.monotonic() > deadline:
                pytest.fail(f"no {marker!r} within {timeout} s; output:\n{self.text}")
            if self.read() is None and marker not in self.output:
                pytest.fail(f"the command ended before {marker!r}; output:\n{self.text}")

    def send(self, data: bytes) -> None:
        import os

        os.write(self.master, data)

    def wait(self, timeout: float = 30.0) -> int:
        """Wait for the command's exit status, reading its output meanwhile."""
        import subprocess
        import time

        deadline = time.monotonic() + timeout
        while self.process.poll() is None:
            if time.monotonic() > deadline:
                raise subprocess.TimeoutExpired(self.process.args, timeout, self.output)
            self.read()
        while self.read(0.0):
            pass
        return self.process.returncode

    @property
    def text(self) -> str:
        return self.output.decode(errors="replace")

    def close(self) -> None:
        import contextlib
        import os

        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        with contextlib.suppress(OSError):
            os.close(self.master)


@pytest.fixture()
def pty_session():  # type: ignore[no-untyped-def]
    """Factory ``pty_session(argv) -> PtySession``; each is killed and closed at the end."""
    sessions: list[PtySession] = []

    def start(argv: list[str], **popen: object) -> PtySession:
        session = PtySession(argv, **popen)
        sessions.append(session)
        return session

    yield start
    for session in sessions:
        session.close()


#: Runs ``facekit`` in a fresh interpreter: ``[sys.executable, "-c", FACEKIT_CODE, *args]``.
FACEKIT_CODE = "import sys; from facekit.cli import main; sys.exit(main(sys.argv[1:]))"


@pytest.fixture()
def facekit_on_pty(pty_session):  # type: ignore[no-untyped-def]
    """Factory ``facekit_on_pty(args) -> PtySession``: ``facekit ARGS`` in a fresh interpreter
    on a terminal (killed and closed at the end of the test)."""
    import sys

    return lambda args: pty_session([sys.executable, "-c", FACEKIT_CODE, *map(str, args)])
