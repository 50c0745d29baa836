"""``facekit simulate``: drive a simulated robot with a coefficient file, write an npz.

The npz holds ``time`` (T,) s, ``commands`` (T, A) the IK's actuator commands,
``servo_commands`` (T, A) where the simulated servos actually were and, unless ``--no-skin``,
``vertices`` (T, U, 3) float32 metres. Vertices are streamed into the archive chunk by chunk
(never all frames in memory), into a temporary file that is renamed when complete, so an
interrupted run leaves no partial output.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import zipfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray

HELP = "drive a simulated robot with a coefficient file"

#: Frames per IK chunk and per skin chunk (bound memory for long files: a skin chunk of the
#: FLAME rig's 5023 vertices holds ~100 MB of temporaries).
CHUNK_FRAMES = 2048
SKIN_CHUNK_FRAMES = 256


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``simulate`` arguments."""
    parser.add_argument("robot", type=Path, help="design folder (robot.yaml + robot.npz)")
    parser.add_argument(
        "coefficients",
        type=Path,
        help="coefficient file: facekit CSV, Live Link Face CSV or OpenRoboExp (any frame rate)",
    )
    parser.add_argument("-o", "--output", type=Path, required=True, help="output .npz")
    parser.add_argument(
        "--dynamics",
        action="store_true",
        help="simulate servo speed, lag and delay from the spec's servo model (default: ideal)",
    )
    parser.add_argument("--no-skin", action="store_true", help="do not write vertices")
    parser.add_argument(
        "--clip",
        action="store_true",
        help="clip coefficients outside [0, 1] (a model's overshoot) instead of refusing them",
    )
    parser.add_argument(
        "--smooth",
        action="store_true",
        help="zero-phase 5th-order 7 Hz Butterworth low-pass on the coefficients before IK",
    )


class NpzStreamWriter:
    """An ``.npz`` written member by member, large members chunk by chunk.

    Written to a temporary file beside ``path`` and renamed onto it by :meth:`close`; on
    :meth:`abort` (or an exception inside ``with``) the temporary file is removed.
    """

    def __init__(self, path: Path) -> None:
        from ..errors import OutputError

        self.path = Path(path)
        folder = self.path.parent if str(self.path.parent) else Path(".")
        if not folder.is_dir():
            raise OutputError(f"{self.path}: folder {folder} does not exist")
        try:
            handle, name = tempfile.mkstemp(
                prefix=f".{self.path.name}.", suffix=".part", dir=folder
            )
        except OSError as error:
            raise OutputError(f"{self.path}: cannot write in {folder} ({error.strerror})") from None
        os.close(handle)
        self._temporary = Path(name)
        self._zip = zipfile.ZipFile(self._temporary, "w", zipfile.ZIP_STORED, allowZip64=True)

    def __enter__(self) -> NpzStreamWriter:
        return self

    def __exit__(self, kind: object, value: object, traceback: object) -> None:
        if kind is None:
            self.close()
        else:
            self.abort()

    def write(self, name: str, array: NDArray[Any]) -> None:
        """Write a whole array as member ``name``."""
        import numpy as np

        with self._zip.open(f"{name}.npy", "w", force_zip64=True) as stream:
            np.lib.format.write_array(stream, np.asarray(array), allow_pickle=False)

    def stream(self, name: str, shape: tuple[int, ...], dtype: np.dtype[Any]) -> _MemberStream:
        """Open member ``name`` of the given shape; write its rows in order with ``.write``."""
        return _MemberStream(self._zip, name, shape, dtype)

    def close(self) -> Path:
        """Finish the archive and move it onto :attr:`path`."""
        from ..errors import OutputError

        self._zip.close()
        try:
            with open(self._temporary, "rb+") as handle:
                os.fsync(handle.fileno())
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(self._temporary, 0o666 & ~umask)  # as a plain open() would have made it
            os.replace(self._temporary, self.path)
        except OSError as error:
            self._temporary.unlink(missing_ok=True)
            raise OutputError(f"{self.path}: cannot be written ({error.strerror})") from None
        return self.path

    def abort(self) -> None:
        """Drop the partial archive."""
        self._zip.close()
        self._temporary.unlink(missing_ok=True)


class _MemberStream:
    def __init__(
        self, archive: zipfile.ZipFile, name: str, shape: tuple[int, ...], dtype: np.dtype[Any]
    ) -> None:
        import numpy as np

        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self._rows = 0
        self._stream = archive.open(f"{name}.npy", "w", force_zip64=True)
        header = {
            "descr": np.lib.format.dtype_to_descr(self.dtype),
            "fortran_order": False,
            "shape": self.shape,
        }
        np.lib.format.write_array_header_1_0(self._stream, header)

    def __enter__(self) -> _MemberStream:
        return self

    def __exit__(self, kind: object, value: object, traceback: object) -> None:
        self._stream.close()
        if kind is None and self._rows != self.shape[0]:
            from ..errors import OutputError

            raise OutputError(f"wrote {self._rows} of {self.shape[0]} rows of an npz member")

    def write(self, rows: NDArray[Any]) -> None:
        import numpy as np

        block = np.ascontiguousarray(rows, dtype=self.dtype)
        if block.shape[1:] != self.shape[1:] or self._rows + len(block) > self.shape[0]:
            from ..errors import OutputError

            raise OutputError(f"rows of shape {block.shape} do not fit a member of {self.shape}")
        self._stream.write(block.tobytes())
        self._rows += len(block)


def run(args: argparse.Namespace) -> int:
    """Run ``facekit simulate``."""
    import math

    import numpy as np

    from ..coefficients import read_coefficients, resample
    from ..runtime.ik import build_ik
    from ..runtime.safety import COEFFICIENT_TOLERANCE, check_coefficients
    from ..runtime.simulator import Simulator
    from ..spec import load_spec

    spec = load_spec(args.robot)
    sequence = read_coefficients(args.coefficients)
    rate = spec.control_rate_hz
    steps = np.diff(sequence.time)
    if abs(sequence.rate_hz - rate) > 1e-9 or (len(steps) and np.ptp(steps) > 1e-6 / rate):
        sequence = resample(sequence, rate)
    tolerance = math.inf if args.clip else COEFFICIENT_TOLERANCE
    values = check_coefficients(sequence.values, tolerance=tolerance)
    if args.smooth:
        from ..coefficients.smoothing import smooth_offline

        values = np.clip(smooth_offline(values, rate), 0.0, 1.0)
    count = len(values)
    ik = build_ik(spec)
    head = sequence.head_pose
    commands = np.empty((count, len(spec.actuators)))
    for start in range(0, count, CHUNK_FRAMES):
        part = slice(start, start + CHUNK_FRAMES)
        commands[part] = ik.solve_batch(values[part], None if head is None else head[part])
    simulator = Simulator(spec, dynamics=args.dynamics)
    servo = np.empty_like(commands)
    with NpzStreamWriter(args.output) as archive:
        archive.write("time", sequence.time)
        archive.write("commands", commands)
        if args.no_skin:
            servo[:] = simulator.run(commands, with_skin=False).servo_commands
        else:
            shape = (count, len(spec.neutral), 3)
            with archive.stream("vertices", shape, np.dtype(np.float32)) as vertices:
                for start in range(0, count, SKIN_CHUNK_FRAMES):
                    part = slice(start, start + SKIN_CHUNK_FRAMES)
                    state = simulator.run(commands[part], with_skin=True)
                    servo[part] = state.servo_commands
                    assert state.skin is not None
                    vertices.write((spec.neutral + state.skin).astype(np.float32))
        archive.write("servo_commands", servo)
    statistics = ik.statistics
    print(
        f"facekit simulate: {count} frames ({count / rate:.1f} s at {rate:g} Hz), "
        f"{len(spec.actuators)} actuators, {'servo dynamics' if args.dynamics else 'ideal servos'}"
        f"{'' if args.no_skin else f', {len(spec.neutral)} vertices'}; "
        f"{statistics.rate_limited_frames} frame(s) slowed by the servo speed limit -> {args.output}",
        file=sys.stdout,
    )
    return 0
