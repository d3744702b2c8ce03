"""Crafts, states and the force query: thin classes over the library's handles."""
import ctypes
import math

from . import _lib as L

DEG = math.pi / 180.0

SLOT_AERO, SLOT_HYDRO, SLOT_PROP, SLOT_GRAVITY = 0, 1, 2, 3
SLOTS = ("aero", "hydro", "prop", "gravity")


class WiseError(Exception):
    """A libwise call failed: status is the (negative) WISE_E_* code, name its name."""

    def __init__(self, status, what=""):
        self.status = status
        self.name = L.lib.wise_status_name(status).decode()
        msg = L.lib.wise_status_str(status).decode()
        super().__init__("%s%s (%s)" % (what + ": " if what else "", msg, self.name))


def check(status, what=""):
    if status != 0:
        raise WiseError(status, what)


def deg(x):
    """Degrees to radians."""
    return x * DEG


def to_deg(x):
    """Radians to degrees."""
    return x / DEG


def version():
    """The library's version string, e.g. '0.1.0'."""
    return L.lib.wise_version_string().decode()


class Craft:
    """A craft: mass properties, geometry and force models. Craft.wise8() gives the WiSE-8."""

    def __init__(self, handle, keep=()):
        self._h = handle
        self._keep = list(keep)  # Python models the craft calls back into

    @classmethod
    def wise8(cls, thrust="esdu", hydro="hull", rates="per-rad-s", sea_level=False):
        o = L.lib.wise_wise8_options_default()
        o.thrust = {"esdu": 0, "vp": 1}[thrust]
        o.hydro = {"hull": 0, "tables": 1, "none": 2}[hydro]
        o.rates = {"per-rad-s": 0, "nondimensional": 1}[rates]
        o.sea_level_air = 1 if sea_level else 0
        h = ctypes.c_void_p()
        check(L.lib.wise_wise8_create(ctypes.byref(o), ctypes.byref(h)), "WiSE-8")
        return cls(h)

    @classmethod
    def create(cls, mass=1.0, inertia=(1.0, 1.0, 1.0, 0.0, 0.0, 0.0), wing_area=1.0, chord=1.0, span=1.0,
               float_height=0.0):
        """An empty craft: inertia (Ixx, Iyy, Izz, Jxy, Jxz, Jyz) in kg m^2, lengths in m."""
        d = L.lib.wise_craft_def_default()
        d.mass = mass
        for name, v in zip(("ixx", "iyy", "izz", "jxy", "jxz", "jyz"), inertia):
            setattr(d.inertia, name, v)
        d.wing_area, d.chord, d.span, d.float_height = wing_area, chord, span, float_height
        h = ctypes.c_void_p()
        check(L.lib.wise_craft_create(ctypes.byref(d), ctypes.byref(h)), "craft")
        return cls(h)

    def __del__(self):
        self.close()

    def close(self):
        if getattr(self, "_h", None):
            L.lib.wise_craft_destroy(self._h)
            self._h = None

    @property
    def definition(self):
        d = L.sized(L.CraftDef)
        check(L.lib.wise_craft_get_def(self._h, ctypes.byref(d)))
        return d

    def set_model(self, slot, model):
        """Puts a model (a wise.models object, or None to empty) into a slot ('aero', 'hydro',
        'prop', 'gravity' or its number)."""
        slot = SLOTS.index(slot) if isinstance(slot, str) else slot
        if model is None:
            check(L.lib.wise_craft_set_model(self._h, slot, None), "set_model")
            return
        table = model._give()
        st = L.lib.wise_craft_set_model(self._h, slot, ctypes.byref(table))
        if st != 0:
            model._take_back(table)
            check(st, "set_model")
        if hasattr(model, "_owned"):
            model._owned = False  # the craft releases a built-in model now
        self._keep.append(model)

    def state(self):
        """A new state at rest for this craft."""
        return State(self)


class State:
    """The state of a craft: time, position (NED, z down), body velocity and rates, attitude,
    mass and controls. SI units and radians."""

    def __init__(self, craft):
        self._h = ctypes.c_void_p()
        check(L.lib.wise_state_create(craft._h, ctypes.byref(self._h)), "state")

    def __del__(self):
        if getattr(self, "_h", None):
            L.lib.wise_state_destroy(self._h)
            self._h = None

    def copy_from(self, other):
        check(L.lib.wise_state_copy(self._h, other._h))

    def _get(self, name, ctype):
        v = ctype()
        check(getattr(L.lib, "wise_state_get_" + name)(self._h, ctypes.byref(v)), name)
        return v

    def _set(self, name, value):
        check(getattr(L.lib, "wise_state_set_" + name)(self._h, value), name)

    time = property(lambda s: s._get("time", ctypes.c_double).value, lambda s, v: s._set("time", v))
    mass = property(lambda s: s._get("mass", ctypes.c_double).value, lambda s, v: s._set("mass", v))
    pos_ned = property(lambda s: tuple(s._get("pos_ned", L.Vec3)), lambda s, v: s._set("pos_ned", L.Vec3(*v)))
    vel_body = property(lambda s: tuple(s._get("vel_body", L.Vec3)), lambda s, v: s._set("vel_body", L.Vec3(*v)))
    rates_body = property(lambda s: tuple(s._get("rates_body", L.Vec3)),
                          lambda s, v: s._set("rates_body", L.Vec3(*v)))
    vel_ned = property(lambda s: tuple(s._get("vel_ned", L.Vec3)))

    @property
    def euler(self):
        e = self._get("euler", L.Euler)
        return (e.phi, e.theta, e.psi)

    @euler.setter
    def euler(self, v):
        self._set("euler", L.Euler(*v))

    @property
    def quat(self):
        q = self._get("quat", L.Quat)
        return (q.q0, q.q1, q.q2, q.q3)

    @quat.setter
    def quat(self, v):
        self._set("quat", L.Quat(*v))

    @property
    def dcm(self):
        m = self._get("dcm", L.Mat3)
        return [[m.m[i][j] for j in range(3)] for i in range(3)]

    @property
    def controls(self):
        c = self._get("controls", L.Controls)
        return {"elevator": c.elevator, "aileron": c.aileron, "rudder": c.rudder, "power": c.power}

    @controls.setter
    def controls(self, c):
        cur = self.controls
        cur.update(c)
        self._set("controls", L.Controls(cur["elevator"], cur["aileron"], cur["rudder"], cur["power"]))

    def step(self, craft, dt):
        """One RK4 step of dt seconds. A failed step raises WiseError and leaves the state as it was;
        an exception inside a Python model is re-raised with it."""
        st = L.lib.wise_step(craft._h, self._h, dt)
        if st != 0:
            _raise_with_model_error(craft, st, "step")

    def condition(self, craft):
        """The flight condition the models see (a ctypes Condition)."""
        c = L.sized(L.Condition)
        check(L.lib.wise_craft_condition(craft._h, self._h, ctypes.byref(c)), "condition")
        return c

    def forces(self, craft):
        """Each slot's force and moment and the total: {'aero': (F, M), ..., 'total': (F, M)}."""
        f = L.sized(L.Forces)
        st = L.lib.wise_craft_forces(craft._h, self._h, ctypes.byref(f))
        if st != 0:
            _raise_with_model_error(craft, st, "forces")
        out = {name: (tuple(f.slot[i].force), tuple(f.slot[i].moment)) for i, name in enumerate(SLOTS)}
        out["total"] = (tuple(f.total.force), tuple(f.total.moment))
        out["fuel_flow"] = f.fuel_flow
        return out


def _raise_with_model_error(craft, status, what):
    for m in craft._keep:
        exc = getattr(m, "last_error", None)
        if exc is not None:
            m.last_error = None
            raise WiseError(status, what) from exc
    raise WiseError(status, what)
