"""The timed loop both sides of bench/python/peers.py share.

A contestant is one controller on one scenario. It offers three steps per
cycle, as bench/bench_controller.cc's contestants do:

  before(t)   untimed: the scenario's reference for time t;
  cycle(t)    timed: state in, solve, torque out (returns success);
  after(dt)   untimed: the simulation (or integration) of that command,
              and the bookkeeping of the tracking error.

The same loop runs in the driver (orca's Python cycle) and in the PlaCo
worker, so that both are timed by the same clock calls around the same
part of their cycle.
"""

import time

import numpy as np

DT = 0.001  # the control period of both scenarios (1 kHz)


class Runner:
    """Runs a contestant's cycles, numbered on from one call to the next.

    `back_to_back`: a diagnostic. The timed cycles of a run follow one another
    with nothing between them, at the state the run starts from (frozen: no
    before() or after()); then as many untimed cycles take the scenario on,
    so that the frozen states are those the other contestants' turns start
    from (a cycle's cost changes with the state, as constraints become
    active). In a real loop the Python work between the cycles (the
    reference, the simulation) takes the processor's caches from the
    controller; this shows what the cycle costs without that.
    """

    def __init__(self, contestant, back_to_back=False):
        self.contestant = contestant
        self.back_to_back = back_to_back
        self.cycles_run = 0
        self.failures = 0

    def run(self, count, timed):
        """`count` more cycles; their durations in microseconds if `timed`, else []."""
        if not (timed and self.back_to_back):
            return self._cycles(count, timed, between=True)
        times = self._cycles(count, True, between=False)
        self._cycles(count, False, between=True)
        return times

    def _cycles(self, count, timed, between):
        """`count` cycles, with the scenario's steps between them if `between`
        (else at one state and one time)."""
        contestant = self.contestant
        clock = time.perf_counter_ns
        times = []
        for _ in range(count):
            t = self.cycles_run * DT
            if between:
                contestant.before(t)
            begin = clock()
            ok = contestant.cycle(t)
            end = clock()
            if between:
                contestant.after(DT)
                self.cycles_run += 1
            if timed:
                times.append((end - begin) * 1e-3)
                self.failures += 0 if ok else 1
        return times


class TrackingError:
    """A point's distance to its reference over a run (every cycle, timed or
    not): the hand's on the Panda, the CoM's on Talos."""

    def __init__(self):
        self.errors = []

    def add(self, reference, actual):
        self.errors.append(float(np.linalg.norm(np.asarray(reference) - np.asarray(actual))))

    def summary(self, settled_after=2.0):
        """Mean and max over the run so far ('mean_mm', 'max_mm'), and past its
        first `settled_after` seconds, the start's transient ('settled_mean_mm',
        'settled_max_mm')."""
        errors = np.array(self.errors) * 1e3
        settled = errors[int(settled_after / DT):]
        if not settled.size:
            settled = np.array([np.nan])
        return {"mean_mm": float(errors.mean()), "max_mm": float(errors.max()),
                "settled_mean_mm": float(settled.mean()), "settled_max_mm": float(settled.max())}
