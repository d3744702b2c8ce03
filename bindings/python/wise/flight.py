"""Trim, linear models and modes, schedules, the pilot, runs, scenarios and time histories."""
import collections
import collections.abc
import ctypes
import math
import os

from . import _lib as L
from .core import (FlightError, WiseError, callback_status, check, error_from, record_items, reraise_pending,
                   _raise_with_model_error)

LINEAR_STATE = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x", "y", "z")
LINEAR_INPUT = ("elevator", "aileron", "rudder", "power")


def choice(what, value, choices):
    """choices[value], or ValueError naming the choices."""
    try:
        return choices[value]
    except (KeyError, TypeError):
        raise ValueError("%s must be one of %s, not %r" % (what, ", ".join(repr(c) for c in choices), value)) from None


_TRIM_KINDS = {"level": 0, "turn": 1, "rest": 2}


def trim(craft, kind=None, speed=None, height=None, turn_rate=0.0, bank=0.0, mass=0.0, state=None,
         alpha_range=None):
    """Trims the craft: level flight at speed and height (SI, rad; None: the craft's cruise,
    its [craft] cruise_speed and cruise_height), a coordinated turn when
    turn_rate or bank is given (or kind='turn'), or rest on the water (kind='rest', which takes
    neither a speed, a height, nor a turn). alpha_range: (min, max) rad searched for alpha.
    Returns a dict of the results; fills state (a wise.State) when given. Raises WiseError when
    there is no trim, with the best attempt in its 'result' attribute (its 'limit' names what
    held it), and ValueError for a request that does not make sense."""
    turning = bool(turn_rate) or bool(bank)
    if kind is None:
        kind = "turn" if turning else "level"
    q = L.lib.wise_trim_request_default()
    q.kind = choice("kind", kind, _TRIM_KINDS)
    if kind == "rest" and (turning or speed is not None or height is not None):
        raise ValueError("a trim at rest takes no speed, height, turn_rate or bank")
    if kind == "level" and turning:
        raise ValueError("kind='level' with a turn_rate or bank: leave kind out (or 'turn') to trim a turn")
    if kind == "turn" and not turning:
        raise ValueError("kind='turn' needs a turn_rate or a bank")
    if turn_rate and bank:
        raise ValueError("give a turn_rate or a bank, not both")
    if alpha_range is not None:
        q.alpha_min, q.alpha_max = alpha_range
    for name, v in (("speed", speed), ("height", height)):
        if v is not None and isinstance(v, float) and math.isnan(v):  # the library reads NaN as "the cruise"
            raise WiseError(L.WISE_E_NONFINITE, "trim", "%s = nan is not a finite number" % name, name, None)
    if kind != "rest" and (speed is None or height is None):
        d = craft.definition
        if not d.cruise_speed > 0.0:
            raise ValueError("the craft gives no cruise ([craft] cruise_speed and cruise_height): give speed and height")
        speed = d.cruise_speed if speed is None else speed
        height = d.cruise_height if height is None else height
    if kind == "rest":
        speed = height = 0.0
    q.airspeed, q.height, q.turn_rate, q.bank, q.mass = speed, height, turn_rate, bank, mass
    r = L.lib.wise_trim_result_default()
    st = L.lib.wise_trim(craft._h, ctypes.byref(q), ctypes.byref(r), state._h if state else None)
    if st in (L.WISE_E_RANGE, L.WISE_E_NONFINITE):
        refused = _trim_refused(st, kind, speed, height, turn_rate, bank, mass, q)
        if refused is not None:
            raise refused
    out = {"airspeed": r.airspeed, "alpha": r.alpha, "beta": r.beta, "theta": r.theta, "phi": r.phi, "turn_rate": r.turn_rate,
           "height": r.height, "elevator": r.controls.elevator, "aileron": r.controls.aileron,
           "rudder": r.controls.rudder, "power": r.controls.power, "thrust": r.thrust,
           "residual": r.residual, "iterations": r.iterations,
           "limit": L.lib.wise_trim_limit_name(r.limit).decode(), "limit_side": r.limit_side}
    if st != 0:
        hint = ""
        if kind == "turn" and abs(turn_rate) > 1.0:  # 57 deg/s: no craft turns so fast level
            hint = "turn_rate = %g rad/s (%.0f deg/s)%s" % (turn_rate, math.degrees(turn_rate),
                                                          _degrees_hint("turn_rate", turn_rate, "rad/s"))
        e = WiseError(st, "trim", (L.lib.wise_status_str(st).decode() + "; " + hint) if hint else None,
                      "turn_rate" if hint else None)
        e.result = out
        raise e
    return out


# The request's limits, as wise_trim applies them (trim.h; a test holds them to the library).
TRIM_BANK_MAX = 1.4  # rad: a turn trimmed by its bank


def _degrees_hint(name, value, unit="rad"):
    """A hint for an angle that looks like degrees given where radians are meant."""
    return "; %s is in %s: for %g deg%s give wise.deg(%g)" % (
        name, "radians" if unit == "rad" else unit, value, "/s" if unit == "rad/s" else "", value)


def _trim_refused(st, kind, speed, height, turn_rate, bank, mass, q):
    """The WiseError that names which input of a refused trim request broke which limit (None
    when none of the known limits explains the status)."""
    inputs = (("speed", speed), ("height", height), ("turn_rate", turn_rate), ("bank", bank), ("mass", mass),
              ("alpha_range", q.alpha_min), ("alpha_range", q.alpha_max))
    if st == L.WISE_E_NONFINITE:
        for name, v in inputs:
            if not math.isfinite(v):
                return WiseError(st, "trim", "%s = %r is not a finite number" % (name, v), name, None)
        return None
    if kind != "rest" and not speed > 0.0:
        return WiseError(st, "trim", "speed = %g m/s must be above 0 m/s" % speed, "speed", (0.0, None))
    if kind != "rest" and height < 0.0:
        return WiseError(st, "trim", "height = %g m must be 0 m or above (H, the height over the water "
                         "less the floating height)" % height, "height", (0.0, None))
    if kind == "turn" and not turn_rate and abs(bank) >= TRIM_BANK_MAX:
        why = "bank = %g is outside -%g to %g rad (-%.1f to %.1f deg)" % (
            bank, TRIM_BANK_MAX, TRIM_BANK_MAX, math.degrees(TRIM_BANK_MAX), math.degrees(TRIM_BANK_MAX))
        if abs(bank) <= 90:
            why += _degrees_hint("bank", bank)
        return WiseError(st, "trim", why, "bank", (-TRIM_BANK_MAX, TRIM_BANK_MAX))
    if mass < 0.0:
        return WiseError(st, "trim", "mass = %g kg must be 0 (the craft's own) or above" % mass, "mass", (0.0, None))
    if not q.alpha_min < q.alpha_max:
        return WiseError(st, "trim", "alpha_range = (%g, %g) rad must have its low end below its high end" % (
            q.alpha_min, q.alpha_max), "alpha_range", None)
    return None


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

    MAX_POINTS = 4096
    DEFLECTION_MAX = math.pi / 2  # rad: what a schedule takes (run.h); the craft's limits apply in flight

    def set(self, channel, points, interp="step"):
        """Sets a channel to points [(t, value), ...]: times in s, strictly increasing; values in
        rad, power a fraction 0..1. On an error the channel is as it was and the message names the
        point and the limit it broke."""
        points = [tuple(p) for p in points]
        n = len(points)
        t = (ctypes.c_double * max(n, 1))(*[p[0] for p in points])
        v = (ctypes.c_double * max(n, 1))(*[p[1] for p in points])
        ch = choice("channel", channel, {c: i for i, c in enumerate(self.CHANNELS)})
        st = L.lib.wise_schedule_set(self._h, ch, t, v, n, choice("interp", interp, {"step": 0, "linear": 1}))
        if st != 0:
            raise self._refused(st, channel, points)
        return self

    def _refused(self, st, channel, points):
        """The WiseError that says which point broke which rule of wise_schedule_set."""
        what = "schedule '%s'" % channel
        if len(points) > self.MAX_POINTS:
            return WiseError(st, what, "%d points, more than %d" % (len(points), self.MAX_POINTS), "points",
                             (None, self.MAX_POINTS))
        for i, (t, v) in enumerate(points):
            if not (math.isfinite(t) and math.isfinite(v)):
                return WiseError(st, what, "point %d (%r, %r) is not finite" % (i + 1, t, v), "points", None)
        for i in range(1, len(points)):
            if not points[i][0] > points[i - 1][0]:
                return WiseError(st, what, "the times must increase: point %d at t = %g s comes after t = %g s" % (
                    i + 1, points[i][0], points[i - 1][0]), "times", None)
        for i, (t, v) in enumerate(points):
            if channel == "power" and not 0.0 <= v <= 1.0:
                return WiseError(st, what, "point %d (t = %g s): power %g is outside 0 to 1 (a fraction of the "
                                 "power available)" % (i + 1, t, v), "power", (0.0, 1.0))
            if channel != "power" and abs(v) > self.DEFLECTION_MAX:
                why = "point %d (t = %g s): %g rad is beyond -%.4g to %.4g rad (-90 to 90 deg)" % (
                    i + 1, t, v, self.DEFLECTION_MAX, self.DEFLECTION_MAX)
                if abs(v) <= 90:
                    why += _degrees_hint(channel, v)
                return WiseError(st, what, why, channel, (-self.DEFLECTION_MAX, self.DEFLECTION_MAX))
        return WiseError(st, what)

    def controls(self, t, base=None):
        """The controls at time t (s): scheduled channels from the schedule, the others from base
        (a dict; missing channels 0)."""
        base = dict(base or {})
        b = L.Controls(*[base.get(c, 0.0) for c in self.CHANNELS])
        out = L.Controls()
        check(L.lib.wise_schedule_eval(self._h, t, ctypes.byref(b), ctypes.byref(out)), "schedule")
        return {c: getattr(out, c) for c in self.CHANNELS}


class Pilot:
    """The built-in pilot: Pilot(craft, bank=0.26, sideslip=0.0, height=2.0, airspeed=40.0), each
    hold a target or (target, t_start, t_end); SI and rad. The gains are the craft's
    (craft.pilot_def(): its craft file's [pilot]), or the library's defaults without a craft;
    gains={name: value} changes some of them."""

    def __init__(self, craft=None, gains=None, **holds):
        if craft is not None:
            d = L.sized(L.PilotDef)
            check(L.lib.wise_craft_pilot_def(craft._h, ctypes.byref(d)), "pilot")
        else:
            d = L.lib.wise_pilot_def_default()
        names = [n for n, t in L.PilotDef._fields_ if t is ctypes.c_double]
        for name, v in (gains or {}).items():
            if name not in names:
                raise ValueError("unknown pilot gain %r: the gains are %s" % (name, ", ".join(names)))
            setattr(d, name, v)
        self._holds = sorted(holds)
        for name, spec in holds.items():
            if name not in ("bank", "sideslip", "height", "airspeed", "heading"):
                raise ValueError("unknown hold %r: the holds are bank, sideslip, height, airspeed, heading" % name)
            target, t0, t1 = (spec, -1e9, 1e9) if not isinstance(spec, (tuple, list)) else tuple(spec)
            setattr(d, name, L.Hold(1, target, t0, t1))
        self._law = L.ControlLaw()
        lim = craft.definition.limits if craft is not None else None
        check(L.lib.wise_pilot_create(ctypes.byref(d), ctypes.byref(lim) if lim is not None else None,
                                      ctypes.byref(self._law)), "pilot")

    def __repr__(self):
        return "<wise.Pilot %s>" % ", ".join(self._holds) if self._holds else "<wise.Pilot, no holds>"

    def __del__(self):
        if getattr(self, "_law", None) is not None:
            L.lib.wise_control_law_release(ctypes.byref(self._law))
            self._law = None


class History:
    """A recorded time history, one column per signal: h.time, h.V, h.H (or h["V"]), each a list
    in SI units and radians. The names are History.FIELDS: wise_record's members with the
    vectors split (x y z, u v w, p q r, phi theta psi), H for the height, V for the airspeed, Cv,
    the controls, the cockpit signals in their own units (airspeed_kt, heading_deg, ...), and each
    slot's force and moment (aero_Fx ... gravity_Mz). The CSV time history has the same signals,
    with units in its header. to_numpy() gives a dict of numpy arrays, to_structured() one numpy
    structured array with these field names (numpy is optional)."""

    FIELDS = tuple(name for name, _ in record_items(L.Record()))

    def __init__(self):
        self.columns = {f: [] for f in self.FIELDS}

    def __getattr__(self, name):
        cols = self.__dict__.get("columns")
        if cols is not None and name in cols:
            return cols[name]
        raise AttributeError("History has no signal %r (History.FIELDS lists them)" % name)

    def __dir__(self):
        return list(super().__dir__()) + list(self.FIELDS)

    def __repr__(self):
        t = self.columns["time"]
        span = "t = %.3g to %.3g s" % (t[0], t[-1]) if t else "empty"
        return "<wise.History %d records, %s, %d signals>" % (len(t), span, len(self.FIELDS))

    def to_structured(self):
        import numpy  # optional: the binding works without it
        a = numpy.zeros(len(self), dtype=[(f, "f8") for f in self.FIELDS])
        for f in self.FIELDS:
            a[f] = self.columns[f]
        return a

    def _add(self, r):
        c = self.columns
        for k, v in record_items(r):
            c[k].append(v)

    def __len__(self):
        return len(self.columns["time"])

    def __getitem__(self, name):
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError("History has no signal %r (History.FIELDS lists them)" % name) from None

    def to_numpy(self):
        import numpy  # optional: the binding works without it
        return {k: numpy.asarray(v) for k, v in self.columns.items()}


def _history_sink(history, also=None):
    """A sink filling history, handing each record on to the library sink also (when given)."""
    def write(ctx, rec):
        try:
            history._add(rec.contents)
        except BaseException as e:  # the library must never see a Python exception
            return callback_status(None, e) if not isinstance(e, Exception) else -10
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
    d.t_end, d.integrator, d.dt, d.rtol, d.atol = t_end, choice("integrator", integrator, {"rk4": 0, "rk45": 1}), dt, rtol, atol
    d.schedule = schedule._h if schedule else None
    if pilot is not None:
        d.law = ctypes.pointer(pilot._law)
    evs = (L.Event * max(1, len(events)))()
    names = []
    for i, (name, height, direction, stop) in enumerate(events):
        names.append(name.encode())
        evs[i] = L.Event(0, height, choice("an event's direction", direction, {"down": -1, "either": 0, "up": 1}),
                         1 if stop else 0, None,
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
    hits = [{"name": events[h.index][0], "time": h.time, "x": h.y[0]} for h in r.hits[:min(r.nhits, 32)]]
    result = {"t_end": r.t_end, "stopped": bool(r.stopped), "events": hits, "steps": r.steps,
              "rejected": r.rejected, "records": r.records}
    if st != 0:
        reraise_pending()
        text = ctypes.create_string_buffer(256)
        L.lib.wise_run_describe(st, ctypes.byref(r), text, len(text))
        try:
            _raise_with_model_error(craft, st, "run")
        except WiseError as e:
            # the library's sentence (what failed, when), with the run up to there and a Python
            # model's own exception chained
            raise FlightError(st, "run: " + text.value.decode(), _source_name(r.source), r.source_status,
                              bool(r.diverged), history=hist, result=result) from e.__cause__
    check(replay_st, "3-D replay " + str(x3d))
    return hist, result


def _source_name(source):
    return None if source == -1 else L.lib.wise_source_name(source).decode()


class Figure(collections.namedtuple("Figure", "value unit")):
    """One summary figure: a (value, unit) pair (value NaN when not reached), with its stable key
    ('liftoff_time') and the label `wise run` prints ('lift-off (H = 0.72 m)') as attributes. A
    label may be reworded from one release to the next; a key is not."""

    def __new__(cls, value, unit, key="", label=""):
        f = super().__new__(cls, value, unit)
        f.key, f.label = key, label
        return f

    def __getnewargs__(self):
        return (self.value, self.unit, self.key, self.label)

    def __repr__(self):
        return "Figure(key=%r, value=%r, unit=%r, label=%r)" % (self.key, self.value, self.unit, self.label)


class _NoFigure(KeyError):
    def __str__(self):
        return self.args[0]


class Summary(collections.abc.Mapping):
    """A scenario run's figures in the order `wise run` prints them, looked up by key:
    summary['liftoff_time'].value, summary['end_speed'].unit. for key in summary, .items() and
    .get(key) as a dict's; by_label(label) for the printed text. A failed run has a 'run_status'
    figure (value the status, unit its name)."""

    def __init__(self, name, figures):
        self.name = name
        self._f = collections.OrderedDict((f.key, f) for f in figures)

    def __getitem__(self, key):
        try:
            return self._f[key]
        except KeyError:
            pass
        for f in self._f.values():
            if f.label == key:
                raise _NoFigure("%s: %r is the label of the figure %r: look figures up by key (labels may be "
                                "reworded)" % (self.name, key, f.key)) from None
        raise _NoFigure("%s: no summary figure %r; its keys: %s" % (self.name, key, ", ".join(self._f))) from None

    def __iter__(self):
        return iter(self._f)

    def __len__(self):
        return len(self._f)

    def by_label(self, label):
        """The figure whose printed label is label (KeyError naming the labels if none)."""
        for f in self._f.values():
            if f.label == label:
                return f
        raise _NoFigure("%s: no summary figure labelled %r; its labels: %s" % (
            self.name, label, ", ".join(repr(f.label) for f in self._f.values())))

    def __repr__(self):
        return "<wise.Summary %s: %s>" % (self.name, ", ".join(
            "%s %s" % (k, "not reached" if f.value != f.value else "%.6g %s" % (f.value, f.unit))
            for k, f in self._f.items()))


class Scenario:
    """A scenario: Scenario('takeoff') for a shipped one, Scenario(path='my.scn') for a file,
    Scenario(text='[run]...') for text (its format: man wise-scenario, docs/flights.md). set: overrides
    {'sea.kind': 'jonswap', 'sea.height': 1.5} (or 'SECTION.KEY=VALUE' strings), as wise run --set
    takes them: a key the scenario gives is replaced, one it does not is added. craft: fly another
    craft than its [craft] names, a shipped one's name or a craft folder (from the current
    directory), its options kept."""

    def __init__(self, name=None, path=None, text=None, set=None, craft=None):
        self._h = ctypes.c_void_p()
        if name is None and path is None and text is None:
            raise TypeError("Scenario needs a shipped scenario's name (Scenario('takeoff'); Scenario.builtin_names() "
                            "lists them), path= a scenario file or text= its text")
        if name is not None and not isinstance(name, str):
            raise TypeError("a scenario's name is a string, not %r" % (name,))
        sets = []
        if set:
            items = set.items() if hasattr(set, "items") else [tuple(s.split("=", 1)) if "=" in s else (s, "")
                                                                 for s in set]
            sets = [("%s=%s" % (k, v)).encode() for k, v in items]
        if path is not None or text is not None or sets:
            err = L.sized(L.ErrorInfo)
            if path is not None:
                with open(path, "rb") as f:
                    data, source = f.read(), path.encode()
            elif text is not None:
                data, source = text.encode(), b"<text>"
            else:
                data, source = self._builtin(name), name.encode()
            arr = (ctypes.c_char_p * max(1, len(sets)))(*sets)
            st = L.lib.wise_scenario_parse_set(data, len(data), source, arr, len(sets), ctypes.byref(self._h),
                                               ctypes.byref(err))
            if st != 0:
                raise WiseError(st, "%s:%d: %s" % (err.source.decode(), err.line, err.message.decode()))
        else:
            self._builtin(name)
            check(L.lib.wise_scenario_builtin(name.encode(), ctypes.byref(self._h)), "scenario '%s'" % name)
        if craft is not None:
            err = L.sized(L.ErrorInfo)
            c = os.fspath(craft)
            st = L.lib.wise_scenario_set_craft(self._h, os.fsencode(c), ctypes.byref(err))
            if st != 0:
                raise error_from(st, err, "craft %s" % os.fsdecode(c))

    @property
    def craft(self):
        """The craft it flies: a shipped craft's name or its folder's path."""
        return L.lib.wise_scenario_craft(self._h).decode()

    @classmethod
    def _builtin(cls, name):
        """A shipped scenario's text; WiseError naming the shipped ones (as wise run does) if none."""
        if not isinstance(name, str):
            raise TypeError("Scenario(name): a shipped scenario's name (str), or path= a file, or text= its text")
        raw = L.lib.wise_scenario_builtin_text(name.encode())
        if raw is None:
            raise WiseError(L.WISE_E_ARGUMENT, "Scenario(%r)" % name, "no shipped scenario %r; the shipped ones are %s "
                            "(a file of one's own: Scenario(path=...))" % (name, ", ".join(cls.builtin_names())),
                            "name", None)
        return raw

    @staticmethod
    def builtin_text(name):
        """The text of a shipped scenario, to read or to start one of one's own from."""
        raw = L.lib.wise_scenario_builtin_text(name.encode())
        if raw is None:
            raise ValueError("no shipped scenario %r; the shipped ones are %s" % (
                name, ", ".join(Scenario.builtin_names())))
        return raw.decode()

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

    def __repr__(self):
        return "<wise.Scenario %r: %s>" % (self.name, self.title)

    @property
    def name(self):
        return L.lib.wise_scenario_name(self._h).decode()

    @property
    def title(self):
        return L.lib.wise_scenario_title(self._h).decode()

    def run(self, csv=None, overwrite=False, x3d=None):
        """Flies it: (Summary, History). The Summary maps each figure's key to a Figure (value, unit;
        .key, .label). csv, x3d: paths for the time history and a 3-D replay (existing files are
        kept unless overwrite)."""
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
        figures = [Figure(s.line[i].value, s.line[i].unit.decode(), s.key[i].value.decode(), s.line[i].label.decode())
                   for i in range(s.count)]
        summary = Summary(self.name, figures)
        if s.run_status != 0:
            # a flight that stopped before its end is an error, naming what stopped it; what was
            # flown up to there comes with it
            raise FlightError(s.run_status, "scenario %s: %s" % (self.name, s.failure.decode()),
                              _source_name(s.source), s.source_status, bool(s.diverged), summary=summary, history=hist)
        return summary, hist
