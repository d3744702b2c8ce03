"""Loading libwise and mirroring its C types with ctypes (internal).

The library is libwise.so.0, found in this order: WISE_LIBRARY (that file, or an error); where
make install (or the build backend's libdir setting) recorded it; a checkout's build/ folder;
pkg-config's libdir of wise; make install's default prefix /usr/local; the system's library path.
When none loads, the ImportError lists each place and why it had none."""
import ctypes
import ctypes.util
import os

WISE_VERSION_MAJOR = 0  # the ABI this binding speaks
WISE_E_MODEL = -9  # what a Python callback returns when it raises an Exception
WISE_E_STOPPED = -18  # what it returns for a KeyboardInterrupt, SystemExit (any other BaseException)

_here = os.path.dirname(os.path.abspath(__file__))


DEFAULT_PREFIX = "/usr/local"  # make install's PREFIX when none is given
SONAME = "libwise.so.%d" % WISE_VERSION_MAJOR


def _pkg_config_libdir():
    """pkg-config's libdir of wise (wise.pc, which make install puts in PREFIX/lib/pkgconfig), or
    None, with why not."""
    import shutil
    import subprocess
    exe = shutil.which(os.environ.get("PKG_CONFIG", "pkg-config"))
    if not exe:
        return None, "pkg-config is not installed"
    try:
        out = subprocess.run([exe, "--variable=libdir", "wise"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError) as e:
        return None, "pkg-config failed (%s)" % e
    if out.returncode != 0 or not out.stdout.strip():
        where = os.environ.get("PKG_CONFIG_PATH")
        return None, "pkg-config knows no 'wise' (%s)" % (
            "PKG_CONFIG_PATH=%s" % where if where else "PKG_CONFIG_PATH is not set; set it to PREFIX/lib/pkgconfig")
    return out.stdout.strip(), None


def _candidates():
    """(what, path or None, why not) in the order they are tried: a path to load, or None with the
    reason this place has none."""
    try:
        from . import _install  # written by make install, or by the build backend's libdir setting
        yield "where make install put it", os.path.join(_install.LIBDIR, SONAME), None
    except ImportError:
        yield "where make install put it", None, ("none recorded in this copy of the package (make install records one, "
                                                 "and so does pip install --config-settings libdir=DIR)")
    # a checkout: bindings/python/wise -> the project's build/ folder
    top = os.path.normpath(os.path.join(_here, "..", "..", ".."))
    if os.path.isfile(os.path.join(top, "include", "wise", "wise.h")):
        yield "the checkout's build folder", os.path.join(top, "build", SONAME), None
    libdir, why = _pkg_config_libdir()
    yield "pkg-config --variable=libdir wise", os.path.join(libdir, SONAME) if libdir else None, why
    yield "make install's default prefix", os.path.join(DEFAULT_PREFIX, "lib", SONAME), None
    yield "the system's library path (LD_LIBRARY_PATH, ldconfig)", SONAME, None


def _load():
    env = os.environ.get("WISE_LIBRARY")
    if env:
        # A library asked for by name is the one meant: never a silent fall-back to another copy.
        try:
            return ctypes.CDLL(env), env
        except OSError as e:
            raise ImportError("WISE_LIBRARY=%s cannot be loaded (%s)" % (env, e)) from None
    tried, seen = ["WISE_LIBRARY: not set"], set()
    for what, path, why in _candidates():
        if path is None:
            tried.append("%s: %s" % (what, why))
            continue
        if path in seen:
            continue
        seen.add(path)
        if os.sep in path and not os.path.exists(path):
            tried.append("%s: %s does not exist" % (what, path))
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append("%s: %s (%s)" % (what, path, e))
    raise ImportError(
        "libwise (%s) not found. Looked in:\n  %s\n"
        "Build and install it (make, then make install PREFIX=DIR), then set WISE_LIBRARY to DIR/lib/%s, "
        "or PKG_CONFIG_PATH to DIR/lib/pkgconfig, or install this package with "
        "pip install bindings/python --config-settings libdir=DIR/lib" % (SONAME, "\n  ".join(tried), SONAME))


lib, path = _load()

c_double = ctypes.c_double
c_int = ctypes.c_int
c_size_t = ctypes.c_size_t
c_void_p = ctypes.c_void_p
c_char_p = ctypes.c_char_p
POINTER = ctypes.POINTER


class Vec3(ctypes.Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("z", c_double)]

    def __iter__(self):
        return iter((self.x, self.y, self.z))

    def __repr__(self):
        return "Vec3(%g, %g, %g)" % (self.x, self.y, self.z)


class Quat(ctypes.Structure):
    _fields_ = [("q0", c_double), ("q1", c_double), ("q2", c_double), ("q3", c_double)]


class Euler(ctypes.Structure):
    _fields_ = [("phi", c_double), ("theta", c_double), ("psi", c_double)]


class Mat3(ctypes.Structure):
    _fields_ = [("m", (c_double * 3) * 3)]


class Wrench(ctypes.Structure):
    _fields_ = [("force", Vec3), ("moment", Vec3)]


class Controls(ctypes.Structure):
    _fields_ = [("elevator", c_double), ("aileron", c_double), ("rudder", c_double), ("power", c_double)]


class Air(ctypes.Structure):
    _fields_ = [("temperature", c_double), ("pressure", c_double), ("density", c_double),
                ("sound_speed", c_double)]


class Water(ctypes.Structure):
    _fields_ = [("elevation", c_double), ("normal", Vec3), ("velocity", Vec3), ("acceleration", Vec3)]


class ErrorInfo(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("source", ctypes.c_char * 256), ("line", ctypes.c_long),
                ("message", ctypes.c_char * 256)]


class Condition(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("time", c_double), ("pos_ned", Vec3), ("vel_body", Vec3),
                ("rates_body", Vec3), ("quat", Quat), ("euler", Euler), ("dcm", Mat3), ("vel_ned", Vec3),
                ("airspeed", c_double), ("alpha", c_double), ("beta", c_double), ("altitude", c_double),
                ("height", c_double), ("air", Air), ("mach", c_double), ("g", c_double), ("mass", c_double),
                ("controls", Controls), ("wind_ned", Vec3), ("vel_air_body", Vec3), ("water", Water),
                ("wing_elevation", c_double)]


WRENCH_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Condition), POINTER(Wrench))
FUEL_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Condition), POINTER(c_double))
WRENCH_MASS_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Condition), POINTER(Wrench), POINTER(c_double))
RELEASE_FN = ctypes.CFUNCTYPE(None, c_void_p)


class Model(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", c_char_p), ("ctx", c_void_p), ("wrench", WRENCH_FN),
                ("fuel_flow", FUEL_FN), ("release", RELEASE_FN), ("flags", ctypes.c_uint),
                ("wrench_mass", WRENCH_MASS_FN)]


class Inertia(ctypes.Structure):
    _fields_ = [(n, c_double) for n in ("ixx", "iyy", "izz", "jxy", "jxz", "jyz")]


class ControlLimits(ctypes.Structure):
    _fields_ = [(n, c_double) for n in ("elevator_min", "elevator_max", "aileron_min", "aileron_max",
                                        "rudder_min", "rudder_max")]


class CraftDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("mass", c_double), ("inertia", Inertia), ("inertia_rate", Inertia),
                ("wing_area", c_double), ("chord", c_double), ("span", c_double), ("float_height", c_double),
                ("quat_gain", c_double), ("g", c_double), ("limits", ControlLimits), ("hull_beam", c_double),
                ("wing_x", c_double), ("hull_x", c_double), ("hull_length", c_double),
                ("cruise_speed", c_double), ("cruise_height", c_double)]


SLOT_COUNT = 4


class Forces(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("total", Wrench), ("slot", Wrench * SLOT_COUNT), ("fuel_flow", c_double)]


class TrimRequest(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("kind", c_int), ("airspeed", c_double), ("height", c_double),
                ("turn_rate", c_double), ("bank", c_double), ("mass", c_double), ("tolerance", c_double),
                ("max_iterations", c_int), ("alpha_min", c_double), ("alpha_max", c_double)]


class TrimResult(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("alpha", c_double), ("beta", c_double), ("theta", c_double),
                ("phi", c_double), ("turn_rate", c_double), ("height", c_double), ("controls", Controls),
                ("thrust", c_double), ("residual", c_double), ("iterations", c_int),
                ("limit", c_int), ("limit_side", c_int), ("airspeed", c_double)]


class Mode(ctypes.Structure):
    _fields_ = [("kind", c_int), ("re", c_double), ("im", c_double), ("omega_n", c_double), ("zeta", c_double),
                ("period", c_double), ("time_to_half", c_double), ("time_to_double", c_double)]


class Hold(ctypes.Structure):
    _fields_ = [("enabled", c_int), ("target", c_double), ("t_start", c_double), ("t_end", c_double)]


class PilotDef(ctypes.Structure):
    _fields_ = ([("size", c_size_t)] + [(n, Hold) for n in ("bank", "sideslip", "height", "airspeed", "heading")] +
                [(n, c_double) for n in ("rate", "bank_kp", "bank_kd", "bank_ki", "beta_kp", "beta_kr", "beta_ki",
                                         "pitch_kp", "pitch_kq", "height_kp", "height_kd", "height_ki",
                                         "speed_kp", "speed_ki", "heading_kp", "max_bank", "max_pitch",
                                         "q_ref", "max_gain_scale", "bank_window", "beta_window", "speed_window",
                                         "max_bank_rate", "turn_elevator")])


LAW_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Condition), c_double, POINTER(Controls), POINTER(Controls))


class ControlLaw(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", c_char_p), ("ctx", c_void_p), ("update", LAW_FN),
                ("reset", RELEASE_FN), ("release", RELEASE_FN), ("rate", c_double)]


EVENT_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Condition), POINTER(c_double))


class Event(ctypes.Structure):
    _fields_ = [("kind", c_int), ("value", c_double), ("direction", c_int), ("stop", c_int), ("ctx", c_void_p),
                ("fn", EVENT_FN), ("name", c_char_p)]


STATE_DIM = 14


class EventHit(ctypes.Structure):
    _fields_ = [("index", c_int), ("time", c_double), ("y", c_double * STATE_DIM)]


class Record(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("time", c_double), ("pos_ned", Vec3), ("height", c_double),
                ("altitude", c_double), ("vel_body", Vec3), ("airspeed", c_double), ("alpha", c_double),
                ("beta", c_double), ("gamma", c_double), ("euler", Euler), ("rates_body", Vec3), ("cv", c_double),
                ("mass", c_double), ("controls", Controls), ("slot", Wrench * SLOT_COUNT), ("fuel_flow", c_double),
                ("airspeed_kt", c_double), ("altitude_m", c_double), ("vertical_speed_fpm", c_double),
                ("heading_deg", c_double), ("bank_deg", c_double), ("path_angle_deg", c_double),
                ("sideslip_deg", c_double), ("turn_rate_dps", c_double), ("wave", c_double), ("wind_ned", Vec3),
                ("ground_speed", c_double), ("water_speed", c_double)]


WRITE_FN = ctypes.CFUNCTYPE(c_int, c_void_p, POINTER(Record))


FINISH_FN = ctypes.CFUNCTYPE(c_int, c_void_p)


class Sink(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("ctx", c_void_p), ("write", WRITE_FN), ("close", RELEASE_FN),
                ("finish", FINISH_FN)]


class RunDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("t_end", c_double), ("integrator", c_int), ("dt", c_double),
                ("rtol", c_double), ("atol", c_double), ("max_step", c_double), ("schedule", c_void_p),
                ("law", POINTER(ControlLaw)), ("events", POINTER(Event)), ("nevents", c_size_t),
                ("sink", POINTER(Sink)), ("output_rate", c_double), ("max_steps", ctypes.c_long),
                ("progress", ctypes.CFUNCTYPE(c_int, c_void_p, c_double)), ("progress_ctx", c_void_p),
                ("sinks", POINTER(POINTER(Sink))), ("nsinks", c_size_t)]


MAX_EVENT_HITS = 32


class RunResult(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("t_end", c_double), ("stopped", c_int), ("nhits", c_size_t),
                ("hits", EventHit * MAX_EVENT_HITS), ("steps", ctypes.c_long), ("rejected", ctypes.c_long),
                ("evaluations", ctypes.c_long), ("records", ctypes.c_long), ("controls", Controls),
                ("source", c_int), ("source_status", c_int), ("fail_time", c_double), ("diverged", c_int)]


class SummaryLine(ctypes.Structure):
    _fields_ = [("label", ctypes.c_char * 64), ("value", c_double), ("unit", ctypes.c_char * 16)]


SUMMARY_MAX = 40
SUMMARY_KEY_MAX = 64


class Summary(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("run_status", c_int), ("t_end", c_double), ("count", c_size_t),
                ("line", SummaryLine * SUMMARY_MAX), ("source", c_int), ("source_status", c_int),
                ("fail_time", c_double), ("steps", ctypes.c_long), ("diverged", c_int),
                ("failure", ctypes.c_char * 256), ("circular", ctypes.c_ubyte * SUMMARY_MAX),
                ("key", (ctypes.c_char * SUMMARY_KEY_MAX) * SUMMARY_MAX)]


SEA_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, c_double, c_double, POINTER(Water))
SEA_MANY_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, c_int, POINTER(c_double), POINTER(c_double),
                               POINTER(Water))
WIND_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, Vec3, POINTER(Vec3))


class SeaDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("kind", c_int), ("height", c_double), ("period", c_double),
                ("direction", c_double), ("gamma", c_double), ("spreading", c_double), ("components", c_int),
                ("seed", ctypes.c_uint64), ("phase", c_double)]


class SeaPatch(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_double) for n in ("x", "y", "ax", "ay", "bx", "by", "length", "width")] + \
        [("along", c_int), ("across", c_int), ("elevation_only", c_int)]


class SeaMoments(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("elevation", c_double), ("elevation_along", c_double),
                ("elevation_across", c_double), ("velocity", Vec3), ("velocity_along", Vec3),
                ("velocity_across", Vec3), ("acceleration", Vec3)]


SEA_PATCH_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, c_int, POINTER(SeaPatch), POINTER(SeaMoments))


class Sea(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", c_char_p), ("ctx", c_void_p), ("eval", SEA_FN),
                ("eval_many", SEA_MANY_FN), ("release", RELEASE_FN), ("crest", c_double),
                ("eval_patch", SEA_PATCH_FN)]


class WindDef(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_double) for n in (
        "speed", "from", "roughness", "sea_hs", "sea_tp", "turbulence", "turbulence_speed",
        "turbulence_height")] + [("seed", ctypes.c_uint64), ("gust_start", c_double), ("gust_length", c_double),
                                 ("gust", Vec3)]


class Wind(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", c_char_p), ("ctx", c_void_p), ("eval", WIND_FN),
                ("release", RELEASE_FN)]


def sized(cls):
    """A zeroed struct of cls with its size member set, as the C initialisers do."""
    s = cls()
    s.size = ctypes.sizeof(cls)
    return s


def _proto(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


P = POINTER
_proto("wise_version", c_int)
_proto("wise_version_string", c_char_p)
_proto("wise_status_str", c_char_p, c_int)
_proto("wise_status_name", c_char_p, c_int)

# The status codes by name, as the library names them (WISE_E_RANGE = -3, ...): into this module.
for _code in range(0, -64, -1):
    _name = lib.wise_status_name(_code).decode()
    if _name.startswith("WISE_E_"):
        globals()[_name] = _code
_proto("wise_craft_def_default", CraftDef)
_proto("wise_craft_create", c_int, P(CraftDef), P(c_void_p))
_proto("wise_craft_destroy", None, c_void_p)
_proto("wise_craft_get_def", c_int, c_void_p, P(CraftDef))
_proto("wise_craft_set_def", c_int, c_void_p, P(CraftDef))
_proto("wise_craft_set_model", c_int, c_void_p, c_int, P(Model))
_proto("wise_craft_get_model", c_int, c_void_p, c_int, P(Model))
_proto("wise_state_create", c_int, c_void_p, P(c_void_p))
_proto("wise_state_destroy", None, c_void_p)
_proto("wise_state_copy", c_int, c_void_p, c_void_p)
for _n in ("time", "mass"):
    _proto("wise_state_set_" + _n, c_int, c_void_p, c_double)
    _proto("wise_state_get_" + _n, c_int, c_void_p, P(c_double))
for _n in ("pos_ned", "vel_body", "rates_body"):
    _proto("wise_state_set_" + _n, c_int, c_void_p, Vec3)
    _proto("wise_state_get_" + _n, c_int, c_void_p, P(Vec3))
_proto("wise_state_get_vel_ned", c_int, c_void_p, P(Vec3))
_proto("wise_state_set_quat", c_int, c_void_p, Quat)
_proto("wise_state_get_quat", c_int, c_void_p, P(Quat))
_proto("wise_state_set_euler", c_int, c_void_p, Euler)
_proto("wise_state_get_euler", c_int, c_void_p, P(Euler))
_proto("wise_state_get_dcm", c_int, c_void_p, P(Mat3))
_proto("wise_state_set_controls", c_int, c_void_p, Controls)
_proto("wise_state_get_controls", c_int, c_void_p, P(Controls))
_proto("wise_step", c_int, c_void_p, c_void_p, c_double)
_proto("wise_craft_forces", c_int, c_void_p, c_void_p, P(Forces))
_proto("wise_craft_condition", c_int, c_void_p, c_void_p, P(Condition))
_proto("wise_condition_default", Condition)
_proto("wise_condition_set_air", c_int, P(Condition), c_double, c_double, c_double)
_proto("wise_condition_set_attitude", c_int, P(Condition), Euler)
_proto("wise_model_default", Model)
_proto("wise_model_gravity", Model)
_proto("wise_model_eval", c_int, P(Model), P(Condition), P(Wrench), P(c_double))
_proto("wise_model_release", None, P(Model))
_proto("wise_trim_request_default", TrimRequest)
_proto("wise_trim_result_default", TrimResult)
_proto("wise_trim", c_int, c_void_p, P(TrimRequest), P(TrimResult), c_void_p)
_proto("wise_trim_limit_name", ctypes.c_char_p, c_int)
_proto("wise_linearize", c_int, c_void_p, c_void_p, P(c_double), P(c_double))
_proto("wise_eigenvalues", c_int, P(c_double), c_size_t, P(c_double), P(c_double))
_proto("wise_modes", c_int, c_void_p, c_void_p, P(Mode), P(c_size_t))
_proto("wise_mode_name", c_char_p, c_int)
_proto("wise_schedule_create", c_int, P(c_void_p))
_proto("wise_schedule_destroy", None, c_void_p)
_proto("wise_schedule_set", c_int, c_void_p, c_int, P(c_double), P(c_double), c_size_t, c_int)
_proto("wise_pilot_def_default", PilotDef)
_proto("wise_pilot_create", c_int, P(PilotDef), P(ControlLimits), P(ControlLaw))
_proto("wise_control_law_release", None, P(ControlLaw))
_proto("wise_run_def_default", RunDef)
_proto("wise_run_result_default", RunResult)
_proto("wise_run_describe", c_int, c_int, P(RunResult), ctypes.c_char_p, c_size_t)
_proto("wise_source_name", c_char_p, c_int)
_proto("wise_run", c_int, c_void_p, c_void_p, P(RunDef), P(RunResult))
_proto("wise_scenario_load", c_int, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_scenario_builtin", c_int, c_char_p, P(c_void_p))
_proto("wise_scenario_builtin_name", c_char_p, c_size_t)
_proto("wise_scenario_destroy", None, c_void_p)
_proto("wise_scenario_name", c_char_p, c_void_p)
_proto("wise_scenario_title", c_char_p, c_void_p)
_proto("wise_sink_x3d", c_int, c_char_p, c_int, P(Sink))
_proto("wise_sink_close", None, P(Sink))
_proto("wise_sink_finish", c_int, P(Sink))
_proto("wise_sink_default", Sink)
_proto("wise_scenario_run", c_int, c_void_p, c_char_p, c_int, P(Sink), P(Summary))
_proto("wise_study_load", c_int, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_study_parse", c_int, c_char_p, c_size_t, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_study_destroy", None, c_void_p)
_proto("wise_study_runs", c_size_t, c_void_p)
_proto("wise_study_param_count", c_size_t, c_void_p)
_proto("wise_study_param_name", c_char_p, c_void_p, c_size_t)
_proto("wise_study_point", c_int, c_void_p, c_size_t, P(c_double))
_proto("wise_study_run", c_int, c_void_p, c_size_t, P(c_double), P(Summary))
_proto("wise_study_figures", c_int, c_void_p, P(Summary))
_proto("wise_study_batch", c_int, c_void_p, c_size_t, c_size_t, P(c_double), P(Summary))
_proto("wise_isa", c_int, c_double, P(Air))


class Immersion(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("volume", c_double), ("buoyancy_centre", Vec3), ("waterplane_area", c_double),
                ("waterplane_x", c_double), ("waterplane_y", c_double), ("waterplane_xx", c_double),
                ("waterplane_yy", c_double), ("waterplane_xy", c_double), ("wetted_area", c_double * 5),
                ("wetted_centre", Vec3 * 5), ("wetted_length", c_double * 5), ("wetted_x_min", c_double),
                ("wetted_x_max", c_double)]


class SteppedHullDef(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_double) for n in (
        "beam", "deadrise", "step_x", "keel_z", "step_height", "forebody_angle", "run_length", "bow_angle",
        "bow_length", "bow_beam", "afterbody_angle", "afterbody_length", "deck_z", "float_y", "float_x",
        "float_length", "float_width", "float_height", "float_bottom_z")]


class PlaningCase(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_double) for n in (
        "displacement", "lcg", "beam", "deadrise", "speed", "g", "nu", "rho_lift", "rho_drag", "dcf", "vcg", "epsilon",
        "f")] + [("friction", c_int)]


class PlaningResult(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_double) for n in (
        "cv", "clbeta", "cl0", "lambda_", "trim", "vm", "re", "cf", "df", "drag", "normal", "lever_c", "lever_a",
        "moment")] + [("limit", c_int)]


_proto("wise_table_create_1d", c_int, P(c_double), c_size_t, P(c_double), c_int, P(c_void_p))
_proto("wise_table_create_2d", c_int, P(c_double), c_size_t, P(c_double), c_size_t, P(c_double), c_int, c_int,
       P(c_void_p))
_proto("wise_table_destroy", None, c_void_p)
_proto("wise_table_eval", c_int, c_void_p, c_double, c_double, P(c_double))
_proto("wise_table_shape", c_int, c_void_p, P(c_size_t), P(c_size_t))
_proto("wise_table_load_csv", c_int, c_char_p, c_size_t, P(c_void_p), P(ErrorInfo))
_proto("wise_unit_scale", c_int, c_char_p, P(c_double))
_proto("wise_immersion_default", Immersion)
_proto("wise_hull_destroy", None, c_void_p)
_proto("wise_hull_volume", c_int, c_void_p, P(c_double), P(Vec3))
_proto("wise_hull_immersion", c_int, c_void_p, Vec3, P(Mat3), P(Immersion))
_proto("wise_hull_float", c_int, c_void_p, c_double, c_double, P(c_double), P(c_double))
_proto("wise_hull_create_mesh", c_int, P(c_double), c_size_t, P(c_int), P(c_int), c_size_t, P(c_void_p))
_proto("wise_stepped_hull_def_default", SteppedHullDef)
_proto("wise_hull_create_stepped", c_int, P(SteppedHullDef), P(c_void_p))
_proto("wise_model_hydro_hull", c_int, c_void_p, c_int, c_void_p, P(Model))
_proto("wise_dcm_from_euler", c_int, Euler, P(Mat3))
_proto("wise_schoenherr_cf", c_int, c_double, P(c_double))
_proto("wise_planing_case_default", PlaningCase)
_proto("wise_planing_result_default", PlaningResult)
_proto("wise_planing_equilibrium", c_int, P(PlaningCase), P(PlaningResult))
_proto("wise_planing_general", c_int, P(PlaningCase), P(PlaningResult))
_proto("wise_planing_limit_name", c_char_p, c_int)


class Derivative(ctypes.Structure):
    _fields_ = [("pos_ned_dot", Vec3), ("vel_body_dot", Vec3), ("rates_body_dot", Vec3), ("quat_dot", Quat),
                ("mass_dot", c_double)]


AERO_DERIVATIVES = ("cxq", "czq", "cmq", "cyp", "clp", "cnp", "cyr", "clr", "cnr", "cybeta", "clbeta", "cnbeta",
                    "cxde", "czde", "cmde", "cyda", "clda", "cnda", "cydr", "cldr", "cndr")


class AeroDerivatives(ctypes.Structure):
    _fields_ = [(n, c_double) for n in AERO_DERIVATIVES]


AIR_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, POINTER(Air))


class Atmosphere(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", c_char_p), ("ctx", c_void_p), ("eval", AIR_FN),
                ("release", RELEASE_FN)]


STATE_DIM = 14
_proto("wise_derivatives", c_int, c_void_p, c_void_p, P(Derivative))
_proto("wise_state_get_vector", c_int, c_void_p, P(c_double))
_proto("wise_state_set_vector", c_int, c_void_p, P(c_double))
_proto("wise_record_state", c_int, c_void_p, c_void_p, P(Record))
_proto("wise_craft_mass", c_double, c_void_p)
_proto("wise_craft_slot_wrench", c_int, c_void_p, c_void_p, c_int, P(Wrench))
_proto("wise_atmosphere_default", Atmosphere)
_proto("wise_atmosphere_isa", Atmosphere)
_proto("wise_atmosphere_sea_level", Atmosphere)
_proto("wise_craft_set_atmosphere", c_int, c_void_p, P(Atmosphere))
_proto("wise_schedule_eval", c_int, c_void_p, c_double, P(Controls), P(Controls))
_proto("wise_scenario_parse", c_int, c_char_p, c_size_t, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_scenario_parse_set", c_int, c_char_p, c_size_t, c_char_p, P(c_char_p), c_size_t, P(c_void_p),
       P(ErrorInfo))
_proto("wise_scenario_builtin_text", c_char_p, c_char_p)
_proto("wise_sea_def_default", SeaDef)
_proto("wise_sea_create", c_int, P(SeaDef), P(Sea))
_proto("wise_sea_eval", c_int, P(Sea), c_double, c_double, c_double, P(Water))
_proto("wise_sea_release", None, P(Sea))
_proto("wise_sea_patch_default", SeaPatch)
_proto("wise_sea_moments_default", SeaMoments)
_proto("wise_sea_eval_patch", c_int, P(Sea), c_double, P(SeaPatch), P(SeaMoments))
_proto("wise_sea_spectrum", c_int, P(SeaDef), c_double, P(c_double))
_proto("wise_wind_def_default", WindDef)
_proto("wise_wind_create", c_int, P(WindDef), P(Wind))
_proto("wise_wind_eval", c_int, P(Wind), c_double, Vec3, P(Vec3))
_proto("wise_wind_release", None, P(Wind))
_proto("wise_wind_roughness", c_int, P(WindDef), P(c_double))
_proto("wise_wind_spectrum", c_int, P(WindDef), c_int, c_double, P(c_double), P(c_double))
_proto("wise_craft_set_sea", c_int, c_void_p, P(Sea))
_proto("wise_craft_set_wind", c_int, c_void_p, P(Wind))
_proto("wise_quat_from_euler", c_int, Euler, P(Quat))
_proto("wise_euler_from_quat", c_int, Quat, P(Euler))
_proto("wise_dcm_from_quat", c_int, Quat, P(Mat3))
_proto("wise_savitsky_cl0", c_int, c_double, c_double, c_double, P(c_double))
_proto("wise_savitsky_clbeta", c_int, c_double, c_double, P(c_double))
_proto("wise_savitsky_cl0_from_clbeta", c_int, c_double, c_double, P(c_double))
_proto("wise_savitsky_lambda", c_int, c_double, c_double, c_double, P(c_double))
_proto("wise_savitsky_centre", c_int, c_double, c_double, P(c_double))


class AeroTablesDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("cl", c_void_p), ("cd", c_void_p), ("cm", c_void_p),
                ("derivatives", AeroDerivatives), ("wing_area", c_double), ("chord", c_double), ("span", c_double),
                ("rates", c_int)]


class PropellerDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("law", c_int), ("thrust", c_void_p), ("fuel", c_void_p),
                ("power_max", c_double), ("eta_p", c_double), ("v_static", c_double), ("thrust_arm", c_double),
                ("position", Vec3), ("direction", Vec3)]


_proto("wise_aero_tables_def_default", AeroTablesDef)
_proto("wise_model_aero_tables", c_int, P(AeroTablesDef), P(Model))
_proto("wise_propeller_def_default", PropellerDef)
_proto("wise_model_propeller", c_int, P(PropellerDef), P(Model))


# --- the vortex lattice and height stability (lattice.h, stability.h) ---
class LatticeSection(ctypes.Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("z", c_double), ("chord", c_double), ("twist", c_double)]


class LatticeControl(ctypes.Structure):
    _fields_ = [("kind", c_int), ("chord_fraction", c_double), ("span_start", c_double), ("span_end", c_double)]


class SurfaceDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", ctypes.c_char * 32), ("nsections", c_int),
                ("sections", LatticeSection * 64), ("mirror", c_int), ("naca", c_int), ("ncamber", c_int),
                ("camber_x", c_double * 64), ("camber_z", c_double * 64), ("thickness", c_double),
                ("nchord", c_int), ("nspan", c_int), ("ncontrols", c_int), ("controls", LatticeControl * 4)]


class LatticeDef(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("wing_area", c_double), ("chord", c_double), ("span", c_double),
                ("float_height", c_double), ("airspeed", c_double), ("viscosity", c_double)]


class LatticeCondition(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("alpha", c_double), ("beta", c_double), ("height", c_double),
                ("free_air", c_int), ("p", c_double), ("q", c_double), ("r", c_double), ("elevator", c_double),
                ("aileron", c_double), ("rudder", c_double), ("flap", c_double)]


class LatticeResult(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("cl", c_double), ("cd", c_double), ("cdi", c_double), ("cd0", c_double),
                ("cy", c_double), ("cx", c_double), ("cz", c_double), ("croll", c_double), ("cm", c_double),
                ("cn", c_double), ("min_clearance", c_double)]


class HeightStability(ctypes.Structure):
    _fields_ = [("alpha", c_double), ("height", c_double), ("cl", c_double), ("cm", c_double),
                ("cl_alpha", c_double), ("cm_alpha", c_double), ("cl_h", c_double), ("cm_h", c_double),
                ("x_alpha", c_double), ("x_h", c_double), ("margin", c_double), ("verdict", c_int)]


class StabilityTrim(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("alpha", c_double), ("elevator", c_double), ("power", c_double),
                ("point", HeightStability), ("re", c_double * 5), ("im", c_double * 5),
                ("re_fixed", c_double * 5), ("im_fixed", c_double * 5), ("nmodes", c_size_t), ("modes", Mode * 12)]


_proto("wise_surface_def_default", SurfaceDef)
_proto("wise_lattice_def_default", LatticeDef)
_proto("wise_lattice_condition_default", LatticeCondition)
_proto("wise_lattice_result_default", LatticeResult)
_proto("wise_lattice_create", c_int, P(LatticeDef), P(SurfaceDef), c_size_t, P(c_void_p), P(ErrorInfo))
_proto("wise_lattice_destroy", None, c_void_p)
_proto("wise_lattice_panels", c_int, c_void_p, P(c_size_t))
_proto("wise_lattice_get_def", c_int, c_void_p, P(LatticeDef))
_proto("wise_lattice_load", c_int, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_lattice_solve", c_int, c_void_p, P(LatticeCondition), P(LatticeResult), P(ErrorInfo))
_proto("wise_lattice_derivatives", c_int, c_void_p, c_double, c_double, c_int, c_int, P(AeroDerivatives),
       P(ErrorInfo))
_proto("wise_lattice_tables", c_int, c_void_p, P(c_double), c_size_t, P(c_double), c_size_t, P(c_void_p),
       P(c_void_p), P(c_void_p), P(c_double), P(c_size_t), P(ErrorInfo))
_proto("wise_lattice_write_csv", c_int, c_void_p, c_char_p, P(c_double), c_size_t, P(c_double), c_size_t, c_int,
       P(c_size_t), P(ErrorInfo))
_proto("wise_height_verdict_name", c_char_p, c_int)
_proto("wise_height_stability_at", c_int, c_void_p, c_double, c_double, c_double, P(HeightStability))
_proto("wise_height_stability_map", c_int, c_void_p, c_double, P(c_double), c_size_t, P(c_double), c_size_t,
       P(HeightStability))
_proto("wise_stability_trim_default", StabilityTrim)
_proto("wise_height_stability_trim", c_int, c_void_p, P(TrimRequest), P(StabilityTrim))
_proto("wise_design_lattice", c_int, c_void_p, c_double, P(c_void_p), P(ErrorInfo))
_proto("wise_model_propellers", c_int, P(PropellerDef), c_size_t, P(Model))


# Crafts as data (design.h): a craft folder read into a design, built with the options of the
# library's one vocabulary (wise_craft_option_*), and what a built craft remembers of it.
OPTION_OWN = -1


class CraftOptions(ctypes.Structure):
    _fields_ = [("size", c_size_t)] + [(n, c_int) for n in (
        "thrust", "hydro", "rates", "sea_level", "planing", "added_mass", "manoeuvring", "wave_making")]


class File(ctypes.Structure):
    _fields_ = [("name", c_char_p), ("data", c_void_p), ("length", c_size_t)]


class CraftInfo(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", ctypes.c_char * 64), ("title", ctypes.c_char * 160), ("tip", Vec3),
                ("liftoff_height", c_double), ("engines", c_size_t), ("parts", c_size_t), ("thrust", c_int),
                ("hydro", c_int), ("rates", c_int), ("sea_level", c_int), ("cockpit", Vec3)]


class EngineInfo(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", ctypes.c_char * 32), ("position", Vec3), ("direction", Vec3),
                ("power_max", c_double), ("rpm_max", c_double), ("diameter", c_double)]


class Part(ctypes.Structure):
    _fields_ = [("size", c_size_t), ("name", ctypes.c_char * 40), ("material", c_int), ("control", c_int),
                ("gain", c_double), ("engine", c_int), ("hinge_a", Vec3), ("hinge_b", Vec3), ("nvert", c_size_t),
                ("ntri", c_size_t)]


# wise_material, in the order of its values (a part's material as a word)
MATERIALS = ("hull", "float", "wing", "control", "dark", "glass")

_proto("wise_craft_options_default", CraftOptions)
_proto("wise_craft_option_set", c_int, P(CraftOptions), c_char_p, c_char_p)
_proto("wise_craft_option_key", c_char_p, c_size_t)
_proto("wise_craft_option_word", c_char_p, c_char_p, c_size_t)
_proto("wise_craft_option_help", c_char_p, c_char_p)
_proto("wise_craft_option_get", c_char_p, P(CraftOptions), c_char_p)
_proto("wise_design_load", c_int, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_design_parse", c_int, P(File), c_size_t, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_design_builtin", c_int, c_char_p, P(c_void_p))
_proto("wise_design_builtin_name", c_char_p, c_size_t)
_proto("wise_design_builtin_file", P(File), c_char_p, c_size_t)
_proto("wise_design_open", c_int, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_design_destroy", None, c_void_p)
_proto("wise_design_name", c_char_p, c_void_p)
_proto("wise_design_title", c_char_p, c_void_p)
_proto("wise_design_craft_def", c_int, c_void_p, P(CraftDef))
_proto("wise_design_stepped_hull", c_int, c_void_p, P(SteppedHullDef))
_proto("wise_design_build", c_int, c_void_p, P(CraftOptions), P(c_void_p), P(ErrorInfo))
_proto("wise_craft_load", c_int, c_char_p, P(CraftOptions), P(c_void_p), P(ErrorInfo))
_proto("wise_craft_info_default", CraftInfo)
_proto("wise_craft_get_info", c_int, c_void_p, P(CraftInfo))
_proto("wise_engine_info_default", EngineInfo)
_proto("wise_craft_get_engine", c_int, c_void_p, c_size_t, P(EngineInfo))
_proto("wise_part_default", Part)
_proto("wise_craft_get_part", c_int, c_void_p, c_size_t, P(Part))
_proto("wise_craft_get_part_mesh", c_int, c_void_p, c_size_t, P(c_double), c_size_t, P(c_int), c_size_t)
_proto("wise_craft_pilot_def", c_int, c_void_p, P(PilotDef))
_proto("wise_scenario_set_craft", c_int, c_void_p, c_char_p, P(ErrorInfo))
_proto("wise_scenario_craft", c_char_p, c_void_p)
_proto("wise_study_set_craft", c_int, c_void_p, c_char_p, P(ErrorInfo))

# The CSV reader, for the shipped crafts' tables held in memory (wise_design_builtin_file).
_proto("wise_csv_parse", c_int, c_void_p, c_size_t, c_char_p, P(c_void_p), P(ErrorInfo))
_proto("wise_csv_destroy", None, c_void_p)
_proto("wise_csv_columns", c_size_t, c_void_p)
_proto("wise_csv_header", c_char_p, c_void_p, c_size_t)
_proto("wise_csv_directive", c_char_p, c_void_p, c_char_p)
_proto("wise_table_from_csv", c_int, c_void_p, c_size_t, P(c_void_p), P(ErrorInfo))
