"""Stop requests from the system (SIGTERM, SIGHUP) handled like Ctrl-C.

A robot must end at neutral however it is stopped. Ctrl-C raises :class:`KeyboardInterrupt`,
which :class:`facekit.runtime.playback.Player` catches to ease to neutral. ``kill``, a service
manager (systemd sends SIGTERM) or a closed terminal (SIGHUP) would otherwise end the process
at once, leaving the servos wherever they were until the board's watchdog notices.
:class:`StopSignals` turns those signals into :class:`Terminated`, a ``KeyboardInterrupt``, for
the duration of a ``with`` block, and remembers which one came.
"""

from __future__ import annotations

import signal
import threading
from types import FrameType
from typing import Any

#: Signals handled like Ctrl-C by default.
STOP_SIGNALS: tuple[signal.Signals, ...] = (signal.SIGTERM, signal.SIGHUP)


class Terminated(KeyboardInterrupt):
    """A stop signal arrived (a ``KeyboardInterrupt``, so whatever eases on Ctrl-C eases)."""

    def __init__(self, signum: int) -> None:
        self.signum = int(signum)
        super().__init__(f"stopped by {signal.Signals(signum).name}")


class StopSignals:
    """Within the block, a stop signal raises :class:`Terminated` in the main thread.

    Outside the main thread (where Python cannot install handlers) it does nothing. The
    previous handlers are restored on exit. :attr:`received` is the signal that came, if any,
    and :attr:`exit_status` the conventional status for it (128 + number, e.g. 143 for
    SIGTERM), so a command can report how it was stopped.

    Args:
        signals: the signals to handle (default :data:`STOP_SIGNALS`).
    """

    def __init__(self, signals: tuple[signal.Signals, ...] = STOP_SIGNALS) -> None:
        self.signals = signals
        self.received: int | None = None
        self._saved: dict[int, Any] = {}

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        first = self.received is None
        self.received = signum
        if first:  # a second one while easing to neutral must not cut the ease short
            raise Terminated(signum)

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for number in self.signals:
                self._saved[number] = signal.signal(number, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for number, handler in self._saved.items():
            signal.signal(number, handler)
        self._saved.clear()

    @property
    def exit_status(self) -> int | None:
        """128 + the signal's number, or None if none came."""
        return None if self.received is None else 128 + self.received
