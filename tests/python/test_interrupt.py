# SPDX-License-Identifier: Apache-2.0
# Long solves: the GIL is released, Ctrl-C stops them, a progress callback can stop them.
import signal
import threading
import time

import numpy as np
import pytest

import ghpf

# A CG solve to a tolerance it never reaches and an iteration limit it never hits: it runs
# until stopped (ctest's timeout fails the test if the stop does not work) or until CG breaks
# down at rounding level, which on 60 x 60 cells comes after about 4000 iterations (0.1 s on
# one core): too soon for a timer, so the endless solves run on 300 x 300 (tens of seconds).
FOREVER = dict(solver="cg", tol=1e-300, max_iter=2**31 - 1)
OPEN = np.ones((60, 60))
LARGE = np.ones((300, 300))
ENDS = ((0.5, 0.5), (299.5, 299.5))


class Stop(Exception):
    pass


def test_ctrl_c_raises_keyboard_interrupt():
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, lambda: signal.raise_signal(signal.SIGINT))
    finished = False
    try:
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            ghpf.solve(LARGE, *ENDS, **FOREVER)
            finished = True
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, old)
    assert not finished


def test_signal_handler_exception_propagates():
    def handler(signum, frame):
        raise Stop("from the handler")

    old = signal.signal(signal.SIGINT, handler)
    timer = threading.Timer(0.2, lambda: signal.raise_signal(signal.SIGINT))
    try:
        timer.start()
        with pytest.raises(Stop, match="from the handler"):
            ghpf.plan(LARGE, *ENDS, **FOREVER)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, old)


def test_progress_callback_can_stop_a_solve():
    calls = []

    def progress(iteration, residual):
        calls.append(iteration)
        if iteration == 5:
            raise Stop(f"stopped at {iteration}")

    with pytest.raises(Stop, match="stopped at 5"):
        ghpf.solve(LARGE, *ENDS, progress=progress, **FOREVER)
    assert calls[-1] == 5  # the solver stopped at once


def test_the_gil_is_released_during_a_solve():
    # A solve in a worker thread; while it runs, this thread must keep running Python.
    started, done = threading.Event(), threading.Event()
    errors = []

    def work():
        started.set()
        try:
            ghpf.solve(OPEN, (0.5, 0.5), (59.5, 59.5), solver="cg", tol=1e-300, max_iter=4000)
        except ghpf.NotConvergedError as e:
            errors.append(e)
        finally:
            done.set()

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    time.sleep(0.01)
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert len(errors) == 1 and "did not converge" in str(errors[0])
    assert ticks >= 5
