"""The compiled Dormand-Prince stepper of a run: batches of samples and peaks, and the state to go back to.

:func:`taxi_sim.dynamics.simulation.simulate` drives it (in a thread beside the writing, see
:mod:`taxi_sim.dynamics.ahead`); the stepping itself is :mod:`taxi_sim.kernels.dopri`.
"""

from __future__ import annotations

import time

import numpy as np

from ..errors import SimulationError

#: Longest wall time [s] between two calls of ``progress`` while the integrator runs.
PROGRESS_INTERVAL = 0.25

class CompiledStepper:
    """The compiled Dormand-Prince stepper on the fused right-hand side (taxi_sim.kernels).

    ``batches()`` yields (sample times, states, (acc, wheel rows, strut rows), trace chunk)
    after each chunk of steps; chunks are bounded by samples, steps and
    (through the step count, adapted to the measured speed) by wall time.
    """

    NAME = "compiled"
    CHUNK_SAMPLES = 2000
    CHUNK_STEPS = 200
    TRACE_ROWS = 8192
    #: Leave steps that cannot hold a new extreme unsearched (kernels.dopri.PEAK_SKIP_SAFETY); False searches all.
    SKIP_STEPS = True
    #: End steps where a strut's stroke rate enters the stick window (kernels.window); False leaves the
    #: friction's switches to the error control, as 0.1 did (the bench-mark reference tests reproduce its steps).
    WINDOW_EVENTS = True

    def __init__(self, model, tr, y0, scenario, max_step, rate, n_samples, duration, criterion_g=None):
        from . import compiled
        from ..kernels import dopri
        from ..analysis.peaks import CRITERION_G, judged_indices, quantity_tolerances
        from ..kernels import plain
        from ..kernels.airframe import q_offsets, quantities

        self.c, self.d = compiled, dopri
        self.model, self.scenario, self.max_step = model, scenario, max_step
        self.rate, self.n_samples, self.duration = float(rate), float(n_samples), float(duration)
        self.P = compiled.pack(model, duration)
        # the stepper's own copy holds each strut's side of the stick window for a step (kernels.window)
        self.Pw = self.P._replace(gear=self.P.gear._replace(window=np.zeros(model.n_struts, dtype=np.int64))) \
            if self.WINDOW_EVENTS else self.P
        self.wst = np.zeros((2, model.n_struts), dtype=np.int64)
        self.wst[1] = -1
        self.y = y0.copy()
        self.f = np.empty_like(y0)
        self.wbuf = np.empty((compiled.N_WHEEL_ROWS, model.n_wheels))
        self.sbuf = np.empty((compiled.N_STRUT_ROWS, model.n_struts))
        self.K = np.empty((7, len(y0)))
        self.counts = np.zeros(dopri.N_COUNTS, dtype=np.int64)
        self.t = 0.0
        _, nq = q_offsets(len(model.station_names), model.n_struts, model.n_wheels)
        self.V = np.zeros((dopri.V_ROWS, nq))
        self.y_prev, self.K_prev, self.h_prev = np.zeros(len(y0)), np.zeros((7, len(y0))), np.zeros(1)
        self.pk_val = np.full((2, nq), -np.inf)
        self.pk_t = np.zeros((2, nq))
        self.pk_aux = np.zeros((2, nq))
        self.qtol = quantity_tolerances(model)
        self.judge = np.array(judged_indices(model), dtype=np.int64)
        # a step is searched inside whenever a judged station may cross the exceedance criterion in it
        self.qcap = np.full(nq, np.inf)
        self.qcap[self.judge] = CRITERION_G if criterion_g is None else float(criterion_g)
        if not self.SKIP_STEPS:
            self.qcap[:] = -np.inf
        self.trace = np.empty((self.TRACE_ROWS, 1 + len(self.judge)))
        # called once per run, at t = 0: loading their machine code would cost more than running them
        self._quantities, self._record = plain(quantities), plain(dopri.record)

    def _start(self):
        """State derivative, starting step, and the peaks and trace at t = 0."""
        c, d = self.c, self.d
        # dy/dt at t = 0 through the output evaluation's entry point (the same forces as the right-hand
        # side's): one compiled function fewer to load at start-up
        nd = self.model.n
        acc, w, s = c.evaluate(self.P, np.zeros(1), self.y[None])
        self._forces0 = (acc, w.copy(), s.copy())  # the first output sample's forces: the same state and time
        self.f[:nd] = self.y[nd:]
        self.f[nd:] = acc[0]
        self.wbuf[:] = w[0]
        self.sbuf[:] = s[0]
        self.counts[d.C_TIRE_CALLS] += self.model.n_wheels
        self.counts[d.C_EVALS] += 1
        Q = np.empty(self.V.shape[1])
        R = np.empty(len(self.model.station_names))
        self._quantities(self.P, self.f[self.model.n:], self.wbuf, self.sbuf, Q, R)
        self.V[0] = Q
        n = self._record(0.0, Q, R, self.pk_val, self.pk_t, self.pk_aux, self.judge, self.trace, 0)
        # the first call of dopri5 takes the starting step (h <= 0)
        return 0.0, self.trace[:n].copy()

    def batches(self):
        d, sc, m = self.d, self.scenario, self.model
        h, trace0 = self._start()
        t0 = np.zeros(1)
        Y0 = self.y[None, :].copy()
        yield t0, Y0, self._forces0, trace0
        per_step = int(np.ceil(self.max_step * self.rate)) + 2
        Y = np.empty((self.CHUNK_SAMPLES + per_step, len(self.y)))
        T = np.empty(len(Y))
        k, status, t = 1.0, d.MORE, 0.0
        steps = 20
        while status == d.MORE:
            state = self._state(t, h, k)  # kept with the batch: replay_to starts from it
            w0 = time.perf_counter()
            t, h, k, written, n_trace, status = d.dopri5(
                t, self.y, self.f, h, self.duration, sc.rtol, sc.atol, self.max_step, self.Pw, self.rate, k,
                self.n_samples, Y, T, self.CHUNK_SAMPLES, steps, self.counts, self.wbuf, self.sbuf, self.K,
                d.DP_A, d.DP_B, d.DP_C, d.DP_E, d.DP_P, self.V, self.pk_val, self.pk_t, self.pk_aux, self.qtol,
                self.qcap, self.judge, self.trace, self.y_prev, self.K_prev, self.h_prev, self.wst)
            took = time.perf_counter() - w0
            # aim at chunks of a tenth of the progress interval
            steps = int(min(max(steps * (0.1 * PROGRESS_INTERVAL) / max(took, 1e-6), 1), self.CHUNK_STEPS * 50))
            self.t = t
            ts = T[:written].copy()
            Ys = Y[:written].copy()
            yield (ts, Ys, self.c.evaluate(self.P, ts, Ys) if written else None, self.trace[:n_trace].copy(), state)
            if status == d.STEP_TOO_SMALL:
                raise SimulationError("the step size fell below the smallest step the time can resolve", time=t)
            if status == d.COLLAPSED:
                raise SimulationError(
                    f"the step size collapsed: {d.COLLAPSED_STEPS} steps in a row below "
                    f"{d.COLLAPSED_STEP_FRACTION:g} of the step bound ({h:.3g} s at the end); the equations are "
                    "too stiff to integrate (a unit slip in the aircraft file, e.g. a tiny orifice_area?)", time=t)
            if status == d.NON_FINITE:
                raise SimulationError("the state became non-finite (diverging)", time=t,
                                      component=_bad_component(m, np.where(np.isfinite(self.y), self.y, np.nan)))

    _STATE = ("y", "f", "counts", "V", "pk_val", "pk_t", "pk_aux", "y_prev", "K_prev", "h_prev", "wst")

    def _state(self, t, h, k) -> dict:
        """A copy of everything a chunk of steps changes (a few kB), taken before the chunk."""
        return {"t": t, "h": h, "k": k, **{name: getattr(self, name).copy() for name in self._STATE}}

    def restore(self, state) -> None:
        """Go back to ``state`` (taken before a chunk by :meth:`batches`): peaks, counts and ``t`` as they were."""
        for name in self._STATE:
            getattr(self, name)[...] = state[name]
        self.t = state["t"]

    def replay_to(self, state, t_end: float):
        """Go back to ``state`` (from before a chunk) and integrate again up to ``t_end`` (the fault time).

        The peaks, counts and ``t`` then cover exactly the run up to ``t_end``;
        returns the trace of the judged stations over that stretch.  Called
        after the integrator thread has stopped.
        """
        d, sc = self.d, self.scenario
        self.restore(state)
        t, h, k = state["t"], state["h"], state["k"]
        per_step = int(np.ceil(self.max_step * self.rate)) + 2
        Y = np.empty((self.CHUNK_SAMPLES + per_step, len(self.y)))
        T = np.empty(len(Y))
        traces, status = [], d.MORE
        while status == d.MORE and t < t_end:
            t, h, k, _, n_trace, status = d.dopri5(
                t, self.y, self.f, h, t_end, sc.rtol, sc.atol, self.max_step, self.Pw, self.rate, k,
                self.n_samples, Y, T, self.CHUNK_SAMPLES, self.CHUNK_STEPS * 50, self.counts, self.wbuf, self.sbuf,
                self.K, d.DP_A, d.DP_B, d.DP_C, d.DP_E, d.DP_P, self.V, self.pk_val, self.pk_t, self.pk_aux,
                self.qtol, self.qcap, self.judge, self.trace, self.y_prev, self.K_prev, self.h_prev, self.wst)
            traces.append(self.trace[:n_trace].copy())
        self.t = min(t, t_end)
        return np.vstack(traces) if traces else self.trace[:0].copy()

    def counts_(self):
        d = self.d
        return int(self.counts[d.C_STEPS]), int(self.counts[d.C_EVALS]), int(self.counts[d.C_TIRE_CALLS])



#: Tire models whose compiled functions this process has run once (:func:`_load_compiled`).
_LOADED: set = set()


def _load_compiled(model, scenario) -> None:
    """Run every compiled function once on this model (a few steps from the parked state).

    Loads numba's cached machine code, or compiles it on the first run after an
    install, before the clocks of trim and simulation start, so that the
    summary reports that cost as "loading the compiled code" and not as physics.
    Once per process and tire model: the packed structures' types are the same
    for every model, so a later run (a sweep's next case) has nothing to load.
    """
    if model.tire_model in _LOADED:
        model.counters.output_evaluations = 0
        return
    n = model.n
    y0 = np.concatenate([model.parked_position, np.zeros(n)])
    warm = CompiledStepper(model, None, y0, scenario, 1e-3, 1000.0, 3.0, 2e-3)
    try:
        for _ in warm.batches():
            pass
    except SimulationError:  # the parked state is only a warm-up: the run itself reports any fault
        pass
    model.counters.output_evaluations = 0
    _LOADED.add(model.tire_model)



def _bad_component(model, y):
    bad = np.flatnonzero(~np.isfinite(y)) % model.n
    names = ["heave", "pitch", "roll"] + [f"mode {m}" for m in model.mode_names] + \
        [f"strut {s} unsprung mass" for s in model.strut_names]
    return names[int(bad[0])] if bad.size else None

