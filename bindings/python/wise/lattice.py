"""Ground-effect aerodynamics from geometry (a vortex lattice with the ground as a mirror plane)
and Irodov's static height stability: thin wrappers over lattice.h and stability.h."""
import ctypes
import math

from . import _lib as L
from .core import WiseError, check
from .data import Table

_CONTROLS = {"elevator": 1, "aileron": 2, "rudder": 3, "flap": 4}


def _raise(st, err, what):
    where = err.source.decode()
    where = where + (":%d" % err.line if err.line else "") + ": " if where else ""
    raise WiseError(st, "%s: %s%s" % (what, where, err.message.decode() or L.lib.wise_status_str(st).decode()))


def surface(name, sections, mirror=False, naca=0, camber=None, thickness=0.0, panels=(6, 12), controls=()):
    """A lifting surface: sections as (x, y, z, chord, twist) in body axes about the CG (m, rad),
    in span order; camber a list of (x/c, z/c); controls a list of (kind, chord_fraction,
    span_start, span_end) with kind elevator, aileron, rudder or flap."""
    s = L.lib.wise_surface_def_default()
    s.name = name.encode()[:31]
    if len(sections) > 64 or len(controls) > 4 or (camber and len(camber) > 64):
        raise ValueError("at most 64 sections, 64 camber points and 4 controls")
    s.nsections = len(sections)
    for k, (x, y, z, c, t) in enumerate(sections):
        s.sections[k].x, s.sections[k].y, s.sections[k].z, s.sections[k].chord, s.sections[k].twist = x, y, z, c, t
    s.mirror = 1 if mirror else 0
    s.naca = int(naca)
    if camber:
        s.ncamber = len(camber)
        for k, (x, z) in enumerate(camber):
            s.camber_x[k], s.camber_z[k] = x, z
    s.thickness = thickness
    s.nchord, s.nspan = panels
    s.ncontrols = len(controls)
    for k, (kind, f, a, b) in enumerate(controls):
        if kind not in _CONTROLS:
            raise ValueError("control kind %r: one of %s" % (kind, ", ".join(_CONTROLS)))
        c = s.controls[k]
        c.kind, c.chord_fraction, c.span_start, c.span_end = _CONTROLS[kind], f, a, b
    return s


class Lattice:
    """A vortex lattice: Lattice.from_craft('wise8') for a craft's surfaces, Lattice.load(path) for a
    file of [reference] and [surface NAME] sections, or
    Lattice(surfaces, wing_area=, chord=, span=, float_height=, airspeed=) from surface() values.
    Not for several threads at once."""

    def __init__(self, surfaces, wing_area=1.0, chord=1.0, span=1.0, float_height=0.0, airspeed=40.0,
                 viscosity=1.46e-5, _handle=None):
        self._h = _handle
        if self._h is not None:
            return
        d = L.lib.wise_lattice_def_default()
        d.wing_area, d.chord, d.span, d.float_height, d.airspeed, d.viscosity = (
            wing_area, chord, span, float_height, airspeed, viscosity)
        arr = (L.SurfaceDef * len(surfaces))(*surfaces)
        h = ctypes.c_void_p()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_create(ctypes.byref(d), arr, len(surfaces), ctypes.byref(h), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "lattice")
        self._h = h

    @classmethod
    def from_craft(cls, craft, airspeed=None):
        """The lattice of a craft's [surface NAME] sections: a shipped craft's name ('wise8') or a
        craft folder; airspeed (m/s) for the profile drag's Reynolds number and the rate
        derivatives, by default the craft's [craft] cruise_speed (ValueError when it gives none)."""
        d = ctypes.c_void_p()
        h = ctypes.c_void_p()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_design_open(craft.encode(), ctypes.byref(d), ctypes.byref(err))
        if st == 0:
            if airspeed is None:
                cd = L.sized(L.CraftDef)
                st = L.lib.wise_design_craft_def(d, ctypes.byref(cd))
                airspeed = cd.cruise_speed
                if st == 0 and not airspeed > 0.0:
                    L.lib.wise_design_destroy(d)
                    raise ValueError("%s gives no cruise ([craft] cruise_speed): give airspeed" % craft)
            if st == 0:
                st = L.lib.wise_design_lattice(d, airspeed, ctypes.byref(h), ctypes.byref(err))
            L.lib.wise_design_destroy(d)
        if st != 0:
            _raise(st, err, "lattice")
        return cls(None, _handle=h)

    @classmethod
    def load(cls, path):
        h = ctypes.c_void_p()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_load(path.encode(), ctypes.byref(h), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "lattice")
        return cls(None, _handle=h)

    def __del__(self):
        if getattr(self, "_h", None):
            L.lib.wise_lattice_destroy(self._h)
            self._h = None

    @property
    def panels(self):
        n = ctypes.c_size_t()
        check(L.lib.wise_lattice_panels(self._h, ctypes.byref(n)), "lattice")
        return n.value

    @property
    def reference(self):
        """S, c, b, the floating CG height, the airspeed and the viscosity, as a dict."""
        d = L.sized(L.LatticeDef)
        check(L.lib.wise_lattice_get_def(self._h, ctypes.byref(d)), "lattice")
        return {k: getattr(d, k) for k, _ in L.LatticeDef._fields_[1:]}

    def solve(self, alpha, height=None, beta=0.0, p=0.0, q=0.0, r=0.0, elevator=0.0, aileron=0.0, rudder=0.0,
              flap=0.0):
        """The coefficients at one condition (rad; rates non-dimensional; height H in m, None for
        free air) as a dict: cl, cd, cdi, cd0, cy, cx, cz, croll, cm, cn, min_clearance."""
        c = L.lib.wise_lattice_condition_default()
        c.alpha, c.beta, c.p, c.q, c.r = alpha, beta, p, q, r
        c.elevator, c.aileron, c.rudder, c.flap = elevator, aileron, rudder, flap
        c.free_air = 1 if height is None else 0
        c.height = 0.0 if height is None else height
        out = L.sized(L.LatticeResult)
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_solve(self._h, ctypes.byref(c), ctypes.byref(out), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "solve")
        return {k: getattr(out, k) for k, _ in L.LatticeResult._fields_[1:]}

    def derivatives(self, alpha, height=None, rates="per-rad-s"):
        """The stability and control derivatives (aero.h's form) as a dict."""
        d = L.AeroDerivatives()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_derivatives(self._h, alpha, 0.0 if height is None else height,
                                            1 if height is None else 0, {"per-rad-s": 0, "nondimensional": 1}[rates],
                                            ctypes.byref(d), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "derivatives")
        return {k: getattr(d, k) for k in L.AERO_DERIVATIVES}

    def tables(self, alpha, height):
        """(cl, cd, cm) as wise.Table by (alpha rad, H m), and the number of grid points held at
        the least height clear of the water."""
        a = (ctypes.c_double * len(alpha))(*alpha)
        h = (ctypes.c_double * len(height))(*height)
        t = [ctypes.c_void_p(), ctypes.c_void_p(), ctypes.c_void_p()]
        raised = ctypes.c_size_t()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_tables(self._h, a, len(alpha), h, len(height), ctypes.byref(t[0]), ctypes.byref(t[1]),
                                       ctypes.byref(t[2]), None, ctypes.byref(raised), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "tables")
        return Table(t[0]), Table(t[1]), Table(t[2]), raised.value

    def write_csv(self, folder, alpha, height, overwrite=False):
        """Writes aero_cl.csv, aero_cd.csv, aero_cm.csv and aero_derivatives.csv into folder;
        returns the number of grid points held at the least clear height."""
        a = (ctypes.c_double * len(alpha))(*alpha)
        h = (ctypes.c_double * len(height))(*height)
        raised = ctypes.c_size_t()
        err = L.sized(L.ErrorInfo)
        st = L.lib.wise_lattice_write_csv(self._h, folder.encode(), a, len(alpha), h, len(height),
                                          1 if overwrite else 0, ctypes.byref(raised), ctypes.byref(err))
        if st != 0:
            _raise(st, err, "write_csv")
        return raised.value


def _point(p):
    return {"alpha": p.alpha, "height": p.height, "cl": p.cl, "cm": p.cm, "cl_alpha": p.cl_alpha,
            "cm_alpha": p.cm_alpha, "cl_h": p.cl_h, "cm_h": p.cm_h, "x_alpha": p.x_alpha, "x_h": p.x_h,
            "margin": p.margin, "verdict": L.lib.wise_height_verdict_name(p.verdict).decode()}


def height_stability(craft, airspeed, alpha, height):
    """Irodov's height stability of the craft's aerodynamics at (alpha rad, H m): a dict with
    x_alpha, x_h, margin (chords aft of the CG) and the verdict ('stable', 'unstable',
    'no ground effect')."""
    p = L.HeightStability()
    check(L.lib.wise_height_stability_at(craft._h, airspeed, alpha, height, ctypes.byref(p)), "height stability")
    return _point(p)


def height_stability_map(craft, airspeed, alphas, heights):
    """The same over a grid: a list (by alpha) of lists (by H) of dicts."""
    a = (ctypes.c_double * len(alphas))(*alphas)
    h = (ctypes.c_double * len(heights))(*heights)
    out = (L.HeightStability * (len(alphas) * len(heights)))()
    check(L.lib.wise_height_stability_map(craft._h, airspeed, a, len(alphas), h, len(heights), out), "height stability")
    return [[_point(out[i * len(heights) + j]) for j in range(len(heights))] for i in range(len(alphas))]


def height_stability_trim(craft, speed=None, height=None, mass=0.0):
    """Trims level flight at speed (m/s) and H (m), by default the craft's cruise, and reports its
    height stability and its longitudinal roots (u, w, q, theta, z) with and without the height's
    coupling, and the named modes."""
    for name, v in (("speed", speed), ("height", height)):
        if v is not None and math.isnan(v):  # the library reads NaN as "the cruise"
            raise ValueError("%s = nan is not a number (leave it out for the craft's cruise)" % name)
    q = L.lib.wise_trim_request_default()
    q.airspeed = math.nan if speed is None else speed
    q.height = math.nan if height is None else height
    q.mass = mass
    t = L.lib.wise_stability_trim_default()
    check(L.lib.wise_height_stability_trim(craft._h, ctypes.byref(q), ctypes.byref(t)), "height stability trim")
    return {"alpha": t.alpha, "elevator": t.elevator, "power": t.power, "point": _point(t.point),
            "roots": [complex(t.re[i], t.im[i]) for i in range(5)],
            "roots_height_fixed": [complex(t.re_fixed[i], t.im_fixed[i]) for i in range(5)],
            "modes": [{"name": L.lib.wise_mode_name(m.kind).decode(), "eigenvalue": complex(m.re, m.im)}
                      for m in t.modes[:t.nmodes]]}
