"""A fake servo board on a pseudo-terminal, running the firmware's own protocol core.

:class:`FakeDevice` opens a pty and runs ``firmware/host/fk_device.c`` (the real
``firmware/esp32/protocol_core.c`` behind stdin/stdout, compiled here with gcc) on its master
side. The host opens the slave side through pyserial, exactly as it would open
``/dev/ttyUSB0``, so tests exercise the real serial path. The port is a stable symlink, so a
device that vanishes (:meth:`FakeDevice.vanish`) and comes back (:meth:`FakeDevice.start`)
appears under the same name, like a USB adapter that is unplugged and plugged in again.

Behaviours: ``"firmware"`` (the C core), ``"garbage"`` (answers every write with random
bytes, some of them sync bytes) and ``"silent"`` (reads, never answers).

The device logs what it received and what it emitted (see :func:`read_device_log`), so a test
can check that nothing beyond the limits was ever sent.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import select
import shutil
import signal
import struct
import subprocess
import termios
import threading
import time
import tty
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import ServoIOError, require_choice
from ..spec.servo import MAX_CHANNELS

#: The repository's firmware folder (sources are not installed with the package).
FIRMWARE_DIR = Path(__file__).resolve().parents[2] / "firmware"
CORE_SOURCES = (FIRMWARE_DIR / "esp32" / "protocol_core.c",)
DEVICE_SOURCE = FIRMWARE_DIR / "host" / "fk_device.c"

BEHAVIOURS: tuple[str, ...] = ("firmware", "garbage", "silent")

#: Compiler flags for host builds of the core: strict, so warnings fail the build.
CFLAGS: tuple[str, ...] = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic")


def find_compiler() -> str:
    """Path of gcc (or ``$CC``); raises ServoIOError if there is none."""
    compiler = os.environ.get("CC") or shutil.which("gcc")
    if not compiler:
        raise ServoIOError("no C compiler: install gcc (or set CC) to build the fake device")
    return compiler


def compile_c(
    sources: tuple[Path, ...], output: Path, *, shared: bool = False, flags: tuple[str, ...] = ()
) -> Path:
    """Compile C sources with the firmware's include path; reuse ``output`` if it is current.

    Args:
        sources: C files.
        output: the executable (or shared library with ``shared``) to write.
        shared: build a shared library (for ctypes).
        flags: extra compiler flags.

    Raises:
        ServoIOError: no compiler, a source is missing, or the build failed (with its output).
    """
    for source in sources:
        if not source.exists():
            raise ServoIOError(f"firmware source {source} not found (a source checkout is needed)")
    digest = hashlib.sha256()
    for source in sources:
        digest.update(source.read_bytes())
    digest.update(repr((shared, flags, CFLAGS)).encode())
    stamp = output.with_name(output.name + ".sha256")
    if output.exists() and stamp.exists() and stamp.read_text() == digest.hexdigest():
        return output
    output.parent.mkdir(parents=True, exist_ok=True)
    command = [find_compiler(), *CFLAGS, *flags, f"-I{FIRMWARE_DIR / 'esp32'}"]
    if shared:
        command += ["-shared", "-fPIC"]
    command += [str(s) for s in sources] + ["-o", str(output)]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise ServoIOError(f"compiling {output.name} failed:\n{result.stderr.strip()}")
    stamp.write_text(digest.hexdigest())
    return output


def build_fake_device(folder: Path) -> Path:
    """Compile the fake-device executable into ``folder`` (cached by source hash)."""
    return compile_c((*CORE_SOURCES, DEVICE_SOURCE), Path(folder) / "fk_device")


class DeviceLog(NamedTuple):
    """What a fake device recorded.

    Attributes:
        received: (N, 64) pulse values received per SET_PULSES frame [us]; -1 where a frame
            did not address a channel, 0 where it said "unchanged".
        outputs: (M, 64) the pulses it emitted after each change [us, 0 = off].
        output_times_ms: (M,) device clock at those changes [ms].
        flags: status flags after each change.
    """

    received: NDArray[np.int64]
    outputs: NDArray[np.int64]
    output_times_ms: NDArray[np.int64]
    flags: tuple[int, ...]


def read_device_log(path: Path) -> DeviceLog:
    """Parse a fake device's log file (see ``firmware/host/fk_device.c``)."""
    received: list[list[int]] = []
    outputs: list[list[int]] = []
    times: list[int] = []
    flags: list[int] = []
    text = path.read_text() if path.exists() else ""
    for line in text.split("\n")[:-1]:  # the last piece may be a line still being written
        parts = line.split()
        if parts[0] == "R" and len(parts) >= 3:
            row = [-1] * MAX_CHANNELS
            first = int(parts[2])
            for offset, value in enumerate(parts[3:]):
                row[first + offset] = int(value)
            received.append(row)
        elif parts[0] == "O" and len(parts) == 2 + MAX_CHANNELS:
            times.append(int(parts[1]))
            outputs.append([int(v) for v in parts[2:]])
        elif parts[0] == "S" and len(parts) == 3:
            flags.append(int(parts[2]))
    return DeviceLog(
        np.array(received, dtype=np.int64).reshape(-1, MAX_CHANNELS),
        np.array(outputs, dtype=np.int64).reshape(-1, MAX_CHANNELS),
        np.array(times, dtype=np.int64),
        tuple(flags),
    )


class FakeDevice:
    """A fake servo board behind a pty whose slave is reachable at :attr:`port`.

    Args:
        folder: where the port symlink, the log and (by default) the executable live.
        behaviour: one of :data:`BEHAVIOURS`.
        executable: a prebuilt fake-device executable (default: built into ``folder``).
        seed: random seed of the garbage behaviour.
        channels: how many channels the firmware drives (16 per board; the sketch: 32).
    """

    def __init__(
        self,
        folder: str | os.PathLike[str],
        *,
        behaviour: str = "firmware",
        executable: Path | None = None,
        seed: int = 0,
        channels: int = 32,
    ) -> None:
        if not 1 <= channels <= MAX_CHANNELS:
            raise ServoIOError(f"channels must be in 1..{MAX_CHANNELS}, got {channels}")
        self.channels = int(channels)
        self.behaviour = require_choice("fake device behaviour", behaviour, BEHAVIOURS)
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.port = str(self.folder / "ttyFACEKIT")
        self.log_path = self.folder / "device.log"
        self._executable = executable
        self._process: subprocess.Popen[bytes] | None = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._master: int | None = None
        self._slave: int | None = None
        self._rng = np.random.default_rng(seed)
        self.starts = 0

    @property
    def running(self) -> bool:
        """True between :meth:`start` and :meth:`vanish`."""
        return self._slave is not None

    def start(self) -> str:
        """Plug the device in (again); returns the port name."""
        if self.running:
            return self.port
        master, slave = os.openpty()
        tty.setraw(slave)
        link = Path(self.port)
        temporary = link.with_name(link.name + ".new")
        temporary.unlink(missing_ok=True)
        temporary.symlink_to(os.ttyname(slave))
        os.replace(temporary, link)
        self._master = master
        self._run_behaviour()
        # holding the slave open keeps the master readable until the host opens the port
        self._slave = slave
        self.starts += 1
        return self.port

    def _run_behaviour(self) -> None:
        """Start the current behaviour on the open master side."""
        assert self._master is not None
        if self.behaviour == "firmware":
            executable = self._executable or build_fake_device(self.folder)
            self._process = subprocess.Popen(
                [str(executable), "--log", str(self.log_path), "--channels", str(self.channels)],
                stdin=self._master,
                stdout=self._master,
                close_fds=True,
            )
        else:
            self._stop.clear()
            self._thread = threading.Thread(target=self._misbehave, daemon=True)
            self._thread.start()

    def _drain(self, timeout_s: float = 1.0) -> None:
        """Wait (briefly) until the device has read what the host wrote: a test that stops the
        device right after the host's last frame must still find that frame in the log."""
        if self._master is None or self._process is None:
            return
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and self._process.poll() is None:
            waiting = struct.unpack("i", fcntl.ioctl(self._master, termios.FIONREAD, b"\0" * 4))[0]
            if waiting == 0:
                time.sleep(0.01)  # and let it finish the frame it is on
                return
            time.sleep(0.002)

    def _end_behaviour(self) -> None:
        self._drain()
        if self._process is not None:
            self._process.send_signal(signal.SIGTERM)
            try:
                self._process.wait(timeout=2.0)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
            self._process = None
        if self._thread is not None:
            self._stop.set()
            self._thread.join(timeout=2.0)
            self._thread = None

    def become(self, behaviour: str) -> None:
        """Change behaviour without unplugging: the port stays open (a crashed or confused
        board behind a USB adapter that is still connected)."""
        require_choice("fake device behaviour", behaviour, BEHAVIOURS)
        if not self.running:
            self.behaviour = behaviour
            return
        self._end_behaviour()
        self.behaviour = behaviour
        self._run_behaviour()

    def _misbehave(self) -> None:
        master = self._master
        assert master is not None
        while not self._stop.is_set():
            ready, _, _ = select.select([master], [], [], 0.02)
            if not ready:
                continue
            try:
                data = os.read(master, 4096)
            except OSError:
                continue
            if self.behaviour == "garbage" and data:
                noise = self._rng.integers(0, 256, 3 * len(data) + 16).astype(np.uint8)
                # sprinkle sync pairs so the host's parser has to reject bogus frames too
                noise[::7] = 0xFA
                noise[1::7] = 0xCE
                try:
                    os.write(master, noise.tobytes())
                except OSError:
                    continue

    def vanish(self) -> None:
        """Unplug: the device process ends, the pty closes and the port name disappears."""
        Path(self.port).unlink(missing_ok=True)
        self._end_behaviour()
        for attribute in ("_master", "_slave"):
            fd = getattr(self, attribute)
            if fd is not None:
                os.close(fd)
                setattr(self, attribute, None)

    def log(self) -> DeviceLog:
        """What the device has recorded so far (firmware behaviour only)."""
        return read_device_log(self.log_path)

    def __enter__(self) -> FakeDevice:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.vanish()
