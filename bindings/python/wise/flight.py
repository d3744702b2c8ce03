"""Trim, linear models and modes, schedules, the pilot, runs, scenarios and time histories."""
import ctypes
import math

from . import _lib as L
from .core import WiseError, check, record_items, _raise_with_model_error

LINEAR_STATE = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x", "y", "z")
LINEAR_INPUT = ("elevator", "aileron", "rudder", "power")


def trim(craft, kind="level", speed=40.0, height=1.7, turn_rate=0.0, bank=0.0, mass=0.0, state=None):
    """Trims the craft (kind 'level', 'turn' or 'rest'; SI and rad). Returns a dict of the results;
    fills state (a wise.State) when given. Raises WiseError when there is no trim, with the best
    residual in its 'result' attribute."""
    q = L.lib.wise_trim_request_default()
    q.kind = {"level": 0, "turn": 1, "rest": 2}[kind]
    q.airspeed, q.height, q.turn_rate, q.bank, q.mass = speed, height, turn_rate, bank, mass
    r = L.lib.wise_trim_result_default()
    st = L.lib.wise_trim(craft._h, ctypes.byref(q), ctypes.byref(r), state._h if state else None)
    out = {"alpha": r.alpha, "beta": r.beta, "theta": r.theta, "phi": r.phi, "turn_rate": r.turn_rate,
           "height": r.height, "elevator": r.controls.elevator, "aileron": r.controls.aileron,
           "rudder": r.controls.rudder, "power": r.controls.power, "thrust": r.thrust,
           "residual": r.residual, "iterations": r.iterations}
    if st != 0:
        e = WiseError(st, "trim")
        e.result = out
        raise e
    return out


def linearize(craft, state):
    """(A, B) as lists of rows, in the order LINEAR_STATE and LINEAR_INPUT."""
    a = (ctypes.c_double * 144)()
    b = (ctypes.c_double * 48)()
    check(L.lib.wise_linearize(craft._h, state._h, a, b), "linearize")
    return [list(a[i * 12:(i + 1) * 12]) for i in range(12)], [list(b[i * 4:(i + 1) * 4]) for i in range(12)]


def eigenvalues(matrix):
    """The eigenvalues (complex numbers) of a square matrix given as a list of rows."""
    n = len(matrix)
    a = (ctypes.c_double * (n * n))(*[float(x) for row in matrix for x in row])
    re = (ctypes.c_double * n)()
    im = (ctypes.c_double * n)()
    check(L.lib.wise_eigenvalues(a, n, re, im), "eigenvalues")
    return [complex(re[i], im[i]) for i in range(n)]


def modes(craft, state):
    """The classic modes about a state: a list of dicts (name, eigenvalue, omega_n, zeta, period,
    time_to_half, time_to_double)."""
    m = (L.Mode * 12)()
    n = ctypes.c_size_t()
    check(L.lib.wise_modes(craft._h, state._h, m, ctypes.byref(n)), "modes")
    return [{"name": L.lib.wise_mode_name(x.kind).decode(), "eigenvalue": complex(x.re, x.im),
             "omega_n": x.omega_n, "zeta": x.zeta, "period": x.period, "time_to_half": x.time_to_half,
             "time_to_double": x.time_to_double} for x in m[:n.value]]


class Schedule:
    """Control schedules: schedule.set('elevator', [(0, 0), (25, -0.21)], 'step'); rad and
    power fraction."""

    CHANNELS = ("elevator", "aileron", "rudder", "power")

    def __init__(self):
        self._h = ctypes.c_void_p()
        check(L.lib.wise_schedule_create(ctypes.byref(self._h)), "schedule")

    def __del__(self):
        if getattr(self, "_h", None):
            L.lib.wise_schedule_destroy(self._h)
            self._h = None

    def set(self, channel, points, interp="step"):
        n = len(points)
        t = (ctypes.c_double * max(n, 1))(*[p[0] for p in points])
        v = (ctypes.c_double * max(n, 1))(*[p[1] for p in points])
        check(L.lib.wise_schedule_set(self._h, self.CHANNELS.index(channel), t, v, n,
                                      {"step": 0, "linear": 1}[interp]), "schedule " + channel)
        return self

    def controls(self, t, base=None):
        """The controls at time t (s): scheduled channels from the schedule, the others from base
        (a dict; missing channels 0)."""
        base = dict(base or {})
        b = L.Controls(*[base.get(c, 0.0) for c in self.CHANNELS])
        out = L.Controls()
        check(L.lib.wise_schedule_eval(self._h, t, ctypes.byref(b), ctypes.byref(out)), "schedule")
        return {c: getattr(out, c) for c in self.CHANNELS}


class Pilot:
    """The built-in pilot: Pilot(bank=0.26, sideslip=0.0, height=2.0, airspeed=40.0), each hold a
    target or (target, t_start, t_end); SI and rad."""

    def __init__(self, craft=None, **holds):
        d = L.lib.wise_pilot_def_default()
        for name, spec in holds.items():
            if name not in ("bank", "sideslip", "height", "airspeed", "heading"):
                raise ValueError("unknown hold '%s'" % name)
            target, t0, t1 = (spec, -1e9, 1e9) if not isinstance(spec, (tuple, list)) else tuple(spec)
            setattr(d, name, L.Hold(1, target, t0, t1))
        self._law = L.ControlLaw()
        lim = craft.definition.limits if craft is not None else None
        check(L.lib.wise_pilot_create(ctypes.byref(d), ctypes.byref(lim) if lim is not None else None,
                                      ctypes.byref(self._law)), "pilot")

    def __del__(self):
        if getattr(self, "_law", None) is not None:
            L.lib.wise_control_law_release(ctypes.byref(self._law))
            self._law = None


class History:
    """A recorded time history: a dict of columns (lists); to_numpy() gives arrays when numpy is
    installed."""

    FIELDS = tuple(name for name, _ in record_items(L.Record()))

    def __init__(self):
        self.columns = {f: [] for f in self.FIELDS}

    def _add(self, r):
        c = self.columns
        for k, v in record_items(r):
            c[k].append(v)

    def __len__(self):
        return len(self.columns["time"])

    def __getitem__(self, name):
        return self.columns[name]

    def to_numpy(self):
        import numpy  # optional: the binding works without it
        return {k: numpy.asarray(v) for k, v in self.columns.items()}


def _history_sink(history, also=None):
    """A sink filling history, handing each record on to the library sink also (when given)."""
    def write(ctx, rec):
        try:
            history._add(rec.contents)
        except Exception:
            return -10
        return also.write(also.ctx, rec) if also is not None else 0
    cb = L.WRITE_FN(write)
    s = L.Sink()
    s.size = ctypes.sizeof(L.Sink)
    s.write = cb
    return s, cb


def _replay(path, overwrite):
    """The library's X3D replay sink for path, or None."""
    if path is None:
        return None
    s = L.sized(L.Sink)
    check(L.lib.wise_sink_x3d(path.encode(), 1 if overwrite else 0, ctypes.byref(s)), "3-D replay " + path)
    return s


def run(craft, state, t_end, schedule=None, pilot=None, events=(), integrator="rk4", dt=1e-3, rtol=1e-8,
        atol=1e-9, output_rate=20.0, x3d=None, overwrite=False):
    """Flies state forward to t_end; returns (History, run result dict). events: a list of
    (name, height, direction 'up'|'down'|'either', stop). x3d: a path for a 3-D replay of the
    run (an existing file is kept unless overwrite)."""
    d = L.lib.wise_run_def_default()
    d.t_end, d.integrator, d.dt, d.rtol, d.atol = t_end, {"rk4": 0, "rk45": 1}[integrator], dt, rtol, atol
    d.schedule = schedule._h if schedule else None
    if pilot is not None:
        d.law = ctypes.pointer(pilot._law)
    evs = (L.Event * max(1, len(events)))()
    names = []
    for i, (name, height, direction, stop) in enumerate(events):
        names.append(name.encode())
        evs[i] = L.Event(0, height, {"down": -1, "either": 0, "up": 1}[direction], 1 if stop else 0, None,
                         L.EVENT_FN(), names[-1])
    d.events = evs if events else None
    d.nevents = len(events)
    hist = History()
    replay = _replay(x3d, overwrite)
    sink, cb = _history_sink(hist, replay)
    d.sink = ctypes.pointer(sink)
    d.output_rate = output_rate
    r = L.lib.wise_run_result_default()
    st = L.lib.wise_run(craft._h, state._h, ctypes.byref(d), ctypes.byref(r))
    replay_st = L.lib.wise_sink_finish(ctypes.byref(replay)) if replay is not None else 0
    del cb
    if st != 0:
        _raise_with_model_error(craft, st, "run")
    check(replay_st, "3-D replay " + str(x3d))
    hits = [{"name": events[h.index][0], "time": h.time, "x": h.y[0]} for h in r.hits[:min(r.nhits, 32)]]
    return hist, {"t_end": r.t_end, "stopped": bool(r.stopped), "events": hits, "steps": r.steps,
                  "rejected": r.rejected, "records": r.records}


class Scenario:
    """A scenario: Scenario('takeoff') for a shipped one, Scenario(path='my.scn') for a file,
    Scenario(text='[run]...') for text (its format: the README's 'Scenario files')."""

    def __init__(self, name=None, path=None, text=None):
        self._h = ctypes.c_void_p()
        if path is not None or text is not None:
            err = L.sized(L.ErrorInfo)
            if path is not None:
                st = L.lib.wise_scenario_load(path.encode(), ctypes.byref(self._h), ctypes.byref(err))
            else:
                data = text.encode()
                st = L.lib.wise_scenario_parse(data, len(data), b"<text>", ctypes.byref(self._h), ctypes.byref(err))
            if st != 0:
                raise WiseError(st, "%s:%d: %s" % (err.source.decode(), err.line, err.message.decode()))
        else:
            check(L.lib.wise_scenario_builtin(name.encode(), ctypes.byref(self._h)), "scenario '%s'" % name)

    @staticmethod
    def builtin_names():
        names, i = [], 0
        while True:
            n = L.lib.wise_scenario_builtin_name(i)
            if not n:
                return names
            names.append(n.decode())
            i += 1

    def __del__(self):
        if getattr(self, "_h", None):
            L.lib.wise_scenario_destroy(self._h)
            self._h = None

    @property
    def name(self):
        return L.lib.wise_scenario_name(self._h).decode()

    @property
    def title(self):
        return L.lib.wise_scenario_title(self._h).decode()

    def run(self, csv=None, overwrite=False, x3d=None):
        """Flies it: (summary dict label -> (value, unit), History). csv, x3d: paths for the time
        history and a 3-D replay (existing files are kept unless overwrite)."""
        hist = History()
        replay = _replay(x3d, overwrite)
        sink, cb = _history_sink(hist, replay)
        s = L.sized(L.Summary)
        st = L.lib.wise_scenario_run(self._h, csv.encode() if csv else None, 1 if overwrite else 0,
                                     ctypes.byref(sink), ctypes.byref(s))
        replay_st = L.lib.wise_sink_finish(ctypes.byref(replay)) if replay is not None else 0
        del cb
        check(st, "scenario " + self.name)
        check(replay_st, "3-D replay " + str(x3d))
        summary = {s.line[i].label.decode(): (s.line[i].value, s.line[i].unit.decode()) for i in range(s.count)}
        if s.run_status != 0:
            summary["run status"] = (float(s.run_status), L.lib.wise_status_name(s.run_status).decode())
        return summary, hist
