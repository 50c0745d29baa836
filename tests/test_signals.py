"""Stop signals handled like Ctrl-C (facekit.runtime.signals)."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

from facekit.runtime.signals import StopSignals, Terminated


def test_sigterm_raises_terminated_and_the_handlers_come_back() -> None:
    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(Terminated, match="stopped by SIGTERM") as info, StopSignals() as stop:
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)  # interrupted at once
    assert isinstance(info.value, KeyboardInterrupt), "whatever eases on Ctrl-C eases"
    assert info.value.signum == signal.SIGTERM
    assert stop.received == signal.SIGTERM and stop.exit_status == 143
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_second_signal_does_not_cut_the_ease_short() -> None:
    eased = False
    with StopSignals((signal.SIGHUP,)) as stop:
        try:
            os.kill(os.getpid(), signal.SIGHUP)
            time.sleep(5)
        except Terminated:
            os.kill(os.getpid(), signal.SIGHUP)  # arrives while "easing"
            time.sleep(0.05)
            eased = True
    assert eased and stop.exit_status == 128 + signal.SIGHUP


def test_nothing_happens_without_a_signal_or_outside_the_main_thread() -> None:
    with StopSignals() as stop:
        pass
    assert stop.received is None and stop.exit_status is None
    seen: list[object] = []

    def worker() -> None:
        with StopSignals() as inner:
            seen.append(signal.getsignal(signal.SIGTERM))
        seen.append(inner.received)

    before = signal.getsignal(signal.SIGTERM)
    thread = threading.Thread(target=worker)
    thread.start()
    thread.join()
    assert seen == [before, None], "no handler installed from another thread"
