// libwise from JavaScript: the WebAssembly build of the library (make wasm), wrapped as the Python
// binding wraps the shared library. SI units and radians, as in C; errors throw WiseError with the
// library's message. Struct layouts come from layout.mjs, generated from the headers for wasm32.
//
//   import { loadWise } from './wise.mjs';
//   const wise = await loadWise();                 // in node: loadWise({ wasmBinary })
//   const craft = wise.craft('wise8');       // a shipped craft, or a folder (writeCraftFolder)
//   const state = craft.state();
//   wise.trim(craft, { speed: 40, height: 1.7 }, state);
//   for (let i = 0; i < 1000; i++) state.step(craft, 0.01);
//   console.log(state.record(craft).airspeed);
//
// Every object that holds library memory (Craft, State, Schedule, Pilot, Scenario) gives it back
// when it is garbage-collected (a FinalizationRegistry), and at once on destroy(): a loop that
// makes many of them should destroy each, since a collector may run late or, at a page's end,
// not at all. A destroyed object is not used again.

import createWise from './libwise.mjs';
import layout from './layout.mjs';

export class WiseError extends Error {
  constructor(status, name, message, what) {
    super(what ? `${what}: ${message}` : message);
    this.status = status;
    this.code = name;
  }
}

const CHANNELS = { elevator: 0, aileron: 1, rudder: 2, power: 3 };
const INTERP = { step: 0, linear: 1 };
const TRIM = { level: 0, turn: 1, rest: 2 };
const HOLDS = ['bank', 'sideslip', 'height', 'airspeed', 'heading'];
export const SLOTS = ['aero', 'hydro', 'prop', 'gravity'];

// value's entry in a table of choices: its own keys only ('__proto__', 'constructor' and
// 'toString' are in every object, and were taken, as 0); otherwise a RangeError naming them.
function choice(table, value, what) {
  if (typeof value === 'string' && Object.prototype.hasOwnProperty.call(table, value)) return table[value];
  throw new RangeError(`${what}: one of ${Object.keys(table).join(', ')}, not ${JSON.stringify(value)}`);
}

// The first lone surrogate's index in s, or -1: UTF-8 has no encoding for one (the encoder
// joined a high surrogate with the code unit after it: a line with the next).
function loneSurrogate(s) {
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c >= 0xd800 && c <= 0xdbff) {
      const d = i + 1 < s.length ? s.charCodeAt(i + 1) : 0;
      if (d >= 0xdc00 && d <= 0xdfff) { i++; continue; }
      return i;
    }
    if (c >= 0xdc00 && c <= 0xdfff) return i;
  }
  return -1;
}

// Memory the library gave an object, given back when the object is collected unless destroy()
// gave it back first (the held function frees; it holds no reference to the object).
const reaper = typeof FinalizationRegistry === 'function'
  ? new FinalizationRegistry((give) => give()) : null;

function hold(w, obj, give) {
  w.live++;
  const once = () => { if (once.done) return; once.done = true; w.live--; give(); };
  obj.giveBack = once;
  if (reaper) reaper.register(obj, once, obj);
}

function letGo(obj) {
  if (!obj.giveBack) return;
  if (reaper) reaper.unregister(obj);
  obj.giveBack();
  obj.giveBack = null;
}

// A block of wasm memory laid out as one of the public structs.
class Struct {
  constructor(w, type, ptr) {
    this.w = w;
    this.L = layout[type];
    if (!this.L) throw new Error(`no layout for ${type}`);
    this.ptr = ptr ?? w.alloc(this.L.size);
    this.owned = ptr === undefined;
  }
  off(name) {
    const f = this.L.fields[name];
    if (!f) throw new Error(`no field ${name}`);
    return f;
  }
  get(name) {
    const [o, t] = this.off(name);
    const M = this.w.M;
    if (t === 'd') return M.HEAPF64[(this.ptr + o) >> 3];
    if (t === 'c') return M.UTF8ToString(this.ptr + o);
    return M.HEAP32[(this.ptr + o) >> 2]; // i, z and p are 32-bit on wasm32
  }
  set(name, v) {
    const [o, t] = this.off(name);
    const M = this.w.M;
    if (t === 'd') M.HEAPF64[(this.ptr + o) >> 3] = v;
    else if (t === 'c') throw new Error(`${name} is read-only`);
    else M.HEAP32[(this.ptr + o) >> 2] = v;
  }
  // Every field as a flat object ({ 'pos_ned.x': ... }); nested names keep their dots.
  flat() {
    const out = {};
    for (const k of Object.keys(this.L.fields)) out[k] = this.get(k);
    return out;
  }
  free() { if (this.owned) this.w.M._free(this.ptr); this.ptr = 0; }
}

// Calls fn with the struct filled by the library's default initialiser (which returns by value:
// the wasm32 C ABI passes the result's address first) and frees it afterwards.
function withDefault(w, type, init, fn) {
  const s = new Struct(w, type);
  try {
    w.M[`_${init}`](s.ptr);
    return fn(s);
  } finally {
    s.free();
  }
}

const vec = (s, p) => ({ x: s.get(`${p}.x`), y: s.get(`${p}.y`), z: s.get(`${p}.z`) });

export class Wise {
  constructor(M) {
    this.M = M;
    this.live = 0; // objects holding library memory not yet given back
  }
  alloc(n) {
    const p = this.M._malloc(n);
    if (!p) throw new WiseError(-5, 'WISE_E_NOMEM', 'out of memory');
    this.M.HEAPU8.fill(0, p, p + n);
    return p;
  }
  str(ptr) { return this.M.UTF8ToString(ptr); }
  cstr(s, what = 'a text') {
    if (typeof s !== 'string') throw new TypeError(`${what} must be a string`);
    const bad = loneSurrogate(s);
    if (bad >= 0) {
      const line = s.slice(0, bad).split('\n').length;
      throw new WiseError(-12, 'WISE_E_PARSE', `${what} holds a lone surrogate (U+${s.charCodeAt(bad).toString(16).toUpperCase()}) on line ${line}: it is not text`);
    }
    const n = this.M.lengthBytesUTF8(s) + 1;
    const p = this.alloc(n);
    this.M.stringToUTF8(s, p, n);
    return p;
  }
  check(status, what) {
    if (status !== 0) {
      throw new WiseError(status, this.str(this.M._wise_status_name(status)), this.str(this.M._wise_status_str(status)), what);
    }
  }
  version() { return this.str(this.M._wise_version_string()); }
  statusName(status) { return this.str(this.M._wise_status_name(status)); }

  // Runs fn(p) with a pointer-sized out slot, and returns what the library wrote there.
  outPtr(fn) {
    const p = this.alloc(4);
    try {
      fn(p);
      return this.M.HEAP32[p >> 2];
    } finally {
      this.M._free(p);
    }
  }

  // A craft by a shipped craft's name or a craft folder's path in the module's file system
  // (writeCraftFolder), built with options in the library's words ({ thrust: 'vp', hydro: 'none',
  // air: 'sea-level' }; craftOptions() lists them): wise_craft_load. A bad word throws a
  // RangeError with the library's words; a bad folder a WiseError naming its file and line.
  craft(nameOrPath = this.builtinCrafts()[0], options = {}) {
    const M = this.M;
    return withDefault(this, 'wise_craft_options', 'wise_craft_options_default', (o) => {
      for (const [key, word] of Object.entries(options)) {
        if (word === undefined || word === null) continue;
        const k = this.cstr(key);
        const v = this.cstr(String(word));
        try {
          if (M._wise_craft_option_set(o.ptr, k, v) !== 0) {
            const known = this.craftOptions().find((c) => c.key === key);
            throw new RangeError(known ? `${key}: one of ${known.words.join(', ')}, not "${word}"`
              : `no craft option "${key}"; the options: ${this.craftOptions().map((c) => c.key).join(', ')}`);
          }
        } finally {
          M._free(k); M._free(v);
        }
      }
      const name = this.cstr(nameOrPath);
      const err = new Struct(this, 'wise_error_info');
      err.set('size', layout.wise_error_info.size);
      try {
        let st = 0;
        const ptr = this.outPtr((out) => { st = M._wise_craft_load(name, o.ptr, out, err.ptr); });
        if (st !== 0) {
          const where = err.get('line') ? `${err.get('source')}:${err.get('line')}: ` : '';
          const e = new WiseError(st, this.statusName(st), `${where}${err.get('message')}`, `craft ${nameOrPath}`);
          e.line = err.get('line');
          throw e;
        }
        return new Craft(this, ptr);
      } finally {
        err.free();
        M._free(name);
      }
    });
  }

  // The craft options' vocabulary, as the library gives it: [{ key, help, words }].
  craftOptions() {
    const M = this.M;
    const list = [];
    for (let i = 0; ; i++) {
      const kp = M._wise_craft_option_key(i);
      if (!kp) return list;
      const key = this.str(kp);
      const k = this.cstr(key);
      try {
        const words = [];
        for (let j = 0; ; j++) {
          const wp = M._wise_craft_option_word(k, j);
          if (!wp) break;
          words.push(this.str(wp));
        }
        list.push({ key, help: this.str(M._wise_craft_option_help(k)), words });
      } finally {
        M._free(k);
      }
    }
  }

  // The shipped WiSE-8 (craft('wise8', ...)); seaLevel: the constant sea-level air.
  wise8({ thrust = 'esdu', hydro = 'hull', seaLevel = false } = {}) {
    return this.craft('wise8', { thrust, hydro, air: seaLevel ? 'sea-level' : 'isa' });
  }

  // Trims a craft (kind 'level', 'turn' or 'rest') at speed (m/s) and H (m), by default the
  // craft's cruise (its [craft] cruise_speed and cruise_height); state, if given, receives the
  // trimmed state.
  trim(craft, { kind = 'level', speed, height, turnRate = 0, bank = 0, mass = 0 } = {}, state = null) {
    const k = choice(TRIM, kind, 'kind');
    // the library reads NaN as "the craft's cruise": a NaN given is a mistake, said so
    for (const [name, v] of [['speed', speed], ['height', height]]) {
      if (v !== undefined && Number.isNaN(Number(v))) throw new RangeError(`trim: ${name} is not a number`);
    }
    if (speed === undefined) speed = NaN;
    if (height === undefined) height = NaN;
    return withDefault(this, 'wise_trim_request', 'wise_trim_request_default', (q) => {
      q.set('kind', k);
      q.set('airspeed', speed);
      q.set('height', height);
      q.set('turn_rate', turnRate);
      q.set('bank', bank);
      q.set('mass', mass);
      return withDefault(this, 'wise_trim_result', 'wise_trim_result_default', (r) => {
        this.check(this.M._wise_trim(craft.ptr, q.ptr, r.ptr, state ? state.ptr : 0), 'trim');
        const f = r.flat();
        return {
          airspeed: f.airspeed, alpha: f.alpha, beta: f.beta, theta: f.theta, phi: f.phi, turnRate: f.turn_rate,
          height: f.height,
          controls: { elevator: f['controls.elevator'], aileron: f['controls.aileron'], rudder: f['controls.rudder'],
            power: f['controls.power'] },
          thrust: f.thrust, residual: f.residual, iterations: f.iterations,
        };
      });
    });
  }

  builtinScenarios() {
    const names = [];
    for (let i = 0; ; i++) {
      const p = this.M._wise_scenario_builtin_name(i);
      if (!p) return names;
      names.push(this.str(p));
    }
  }

  // A shipped scenario by name.
  scenario(name) {
    const s = this.cstr(name, 'a scenario\'s name');
    try {
      return new Scenario(this, this.outPtr((out) => this.check(this.M._wise_scenario_builtin(s, out), `scenario ${name}`)));
    } finally {
      this.M._free(s);
    }
  }

  // The text of a shipped scenario (data/scenarios/NAME.scn), or null for no such name.
  builtinText(name) {
    const s = this.cstr(name);
    try {
      const p = this.M._wise_scenario_builtin_text(s);
      return p ? this.str(p) : null;
    } finally {
      this.M._free(s);
    }
  }

  // A scenario from text, with overrides "SECTION.KEY=VALUE" applied first (as `wise run --set`);
  // errors name the source and the line (0 and the override for a fault in an override).
  parseScenario(text, source = 'scenario', set = []) {
    const t = this.cstr(text, 'the scenario text');
    const src = this.cstr(source, 'the source\'s name');
    const err = new Struct(this, 'wise_error_info');
    err.set('size', layout.wise_error_info.size);
    const strs = set.map((o) => this.cstr(String(o)));
    const arr = this.alloc(4 * strs.length + 4);
    strs.forEach((p, i) => { this.M.HEAP32[(arr >> 2) + i] = p; });
    try {
      const n = this.M.lengthBytesUTF8(text);
      let st = 0;
      const ptr = this.outPtr((out) => {
        st = strs.length ? this.M._wise_scenario_parse_set(t, n, src, arr, strs.length, out, err.ptr)
          : this.M._wise_scenario_parse(t, n, src, out, err.ptr);
      });
      if (st !== 0) {
        const e = new WiseError(st, this.statusName(st), `${err.get('source')}:${err.get('line')}: ${err.get('message')}`);
        e.line = err.get('line');
        throw e;
      }
      return new Scenario(this, ptr);
    } finally {
      err.free();
      this.M._free(t);
      this.M._free(src);
      for (const p of strs) this.M._free(p);
      this.M._free(arr);
    }
  }

  schedule() { return new Schedule(this); }

  // The pilot's default definition (wise_pilot_def_default): { rate, heading_kp, max_bank, max_pitch }.
  pilotDefault() {
    return withDefault(this, 'wise_pilot_def', 'wise_pilot_def_default', (d) => ({ rate: d.get('rate'),
      heading_kp: d.get('heading_kp'), max_bank: d.get('max_bank'), max_pitch: d.get('max_pitch') }));
  }

  // What of a craft's hull is wet at a state (a Wetting to destroy; null for a craft with no
  // hull): the hull rebuilt from the craft's "hull" and "floats" parts (wise_hull_create_mesh),
  // the floats' triangles as WISE_SURFACE_FLOAT, the others as WISE_SURFACE_OTHER.
  wettingFor(craft, parts = craft.parts()) {
    const M = this.M;
    const hull = parts.filter((p) => (p.name === 'hull' || p.name === 'floats') && p.ntri > 0);
    if (!hull.length || !hull[0].ntri) return null;
    const verts = hull[0].vertices; // both parts carry the hull's whole vertex array
    if (hull.some((p) => p.vertices.length !== verts.length)) return null;
    const tris = [];
    const surf = [];
    for (const p of hull) {
      for (const i of p.triangles) tris.push(i);
      for (let k = 0; k < p.ntri; k++) surf.push(p.name === 'floats' ? 3 : 4);
    }
    const v = this.alloc(8 * verts.length);
    const t = this.alloc(4 * tris.length);
    const s = this.alloc(4 * surf.length);
    try {
      M.HEAPF64.set(verts, v >> 3);
      M.HEAP32.set(tris, t >> 2);
      M.HEAP32.set(surf, s >> 2);
      const ptr = this.outPtr((out) => this.check(M._wise_hull_create_mesh(v, verts.length / 3, t, s, surf.length, out), 'hull'));
      return new Wetting(this, ptr);
    } finally {
      M._free(v); M._free(t); M._free(s);
    }
  }

  // Puts a craft folder's files ([{ name, data: string | Uint8Array }], one of them craft.ini)
  // into the module's in-memory file system under /crafts/DIR and returns that folder's path,
  // for a scenario's craft.file (the WebAssembly build has no disk). DIR: letters, digits, - _.
  writeCraftFolder(dir, files) {
    if (!/^[A-Za-z0-9_-]{1,40}$/.test(dir)) throw new RangeError(`a craft folder's name: letters, digits, - and _, not "${dir}"`);
    if (!files.some((f) => f.name === 'craft.ini')) throw new RangeError('a craft folder needs its craft.ini');
    const FS = this.M.FS;
    const path = `/crafts/${dir}`;
    FS.mkdirTree(path);
    for (const f of files) {
      const base = String(f.name).split(/[\\/]/).pop();
      if (!base || base.startsWith('.')) continue;
      FS.writeFile(`${path}/${base}`, f.data);
    }
    return path;
  }

  // The shipped crafts' names (wise_design_builtin_name).
  builtinCrafts() {
    const names = [];
    for (let i = 0; ; i++) {
      const p = this.M._wise_design_builtin_name(i);
      if (!p) return names;
      names.push(this.str(p));
    }
  }

  // The built-in pilot with the given holds ({ bank: deg... } are in SI: rad, m, m/s); tune sets
  // wise_pilot_def's numbers by name ({ max_bank: rad }).
  pilot(craft, holds = {}, def = null, tune = {}) { return new Pilot(this, craft, holds, def, tune); }
}

export class Craft {
  constructor(w, ptr) {
    this.w = w;
    this.ptr = ptr;
    const M = w.M;
    hold(w, this, () => M._wise_craft_destroy(ptr));
  }
  destroy() { letGo(this); this.ptr = 0; }
  // A new state at rest for this craft.
  state() { return new State(this.w, this.w.outPtr((out) => this.w.check(this.w.M._wise_state_create(this.ptr, out), 'state'))); }
  definition() {
    return withDefault(this.w, 'wise_craft_def', 'wise_craft_def_default', (d) => {
      this.w.check(this.w.M._wise_craft_get_def(this.ptr, d.ptr), 'definition');
      const f = d.flat();
      return {
        mass: f.mass, wingArea: f.wing_area, chord: f.chord, span: f.span, floatHeight: f.float_height, g: f.g,
        hullBeam: f.hull_beam, cruise: { speed: f.cruise_speed, height: f.cruise_height },
        limits: { elevator: [f['limits.elevator_min'], f['limits.elevator_max']],
          aileron: [f['limits.aileron_min'], f['limits.aileron_max']], rudder: [f['limits.rudder_min'], f['limits.rudder_max']] },
      };
    });
  }
  // What the craft remembers of its design (wise_craft_get_info): { name, title, tip (body axes,
  // m), liftoffHeight (m, NaN when not given), engines, parts, cockpit (body axes, m) }.
  info() {
    return withDefault(this.w, 'wise_craft_info', 'wise_craft_info_default', (d) => {
      this.w.check(this.w.M._wise_craft_get_info(this.ptr, d.ptr), 'craft info');
      return { name: d.get('name'), title: d.get('title'), tip: vec(d, 'tip'), liftoffHeight: d.get('liftoff_height'),
        engines: d.get('engines'), parts: d.get('parts'), cockpit: vec(d, 'cockpit') };
    });
  }
  // Its engines (wise_craft_get_engine): [{ name, position, direction, powerMax (W), rpmMax (rad/s), diameter (m) }].
  engines() {
    const n = this.info().engines;
    return Array.from({ length: n }, (_, i) => withDefault(this.w, 'wise_engine_info', 'wise_engine_info_default', (e) => {
      this.w.check(this.w.M._wise_craft_get_engine(this.ptr, i, e.ptr), 'engine');
      return { name: e.get('name'), position: vec(e, 'position'), direction: vec(e, 'direction'), powerMax: e.get('power_max'),
        rpmMax: e.get('rpm_max'), diameter: e.get('diameter') };
    }));
  }
  // Its parts to draw (wise_craft_get_part, wise_craft_get_part_mesh): [{ name, material, control
  // (a channel index or -1), gain, engine, hingeA, hingeB, vertices (body axes, m), triangles }].
  parts() {
    const M = this.w.M;
    const n = this.info().parts;
    const out = [];
    for (let i = 0; i < n; i++) {
      const p = withDefault(this.w, 'wise_part', 'wise_part_default', (d) => {
        this.w.check(M._wise_craft_get_part(this.ptr, i, d.ptr), 'part');
        return { name: d.get('name'), material: d.get('material'), control: d.get('control'), gain: d.get('gain'),
          engine: d.get('engine'), hingeA: vec(d, 'hinge_a'), hingeB: vec(d, 'hinge_b'), nvert: d.get('nvert'), ntri: d.get('ntri') };
      });
      const v = this.w.alloc(24 * p.nvert + 8);
      const t = this.w.alloc(12 * p.ntri + 4);
      try {
        this.w.check(M._wise_craft_get_part_mesh(this.ptr, i, v, p.nvert, t, p.ntri), 'part mesh');
        p.vertices = Float64Array.from(M.HEAPF64.subarray(v >> 3, (v >> 3) + 3 * p.nvert));
        p.triangles = Int32Array.from(M.HEAP32.subarray(t >> 2, (t >> 2) + 3 * p.ntri));
      } finally {
        M._free(v);
        M._free(t);
      }
      out.push(p);
    }
    return out;
  }
  // The water surface the craft's forces work against (wise_craft_get_sea), to sample and draw;
  // valid while the craft lives.
  sea() { return new Sea(this.w, this); }
  // Every slot's force and moment (body axes about the CG, N and N m), the total and the fuel flow.
  forces(state) {
    return withDefault(this.w, 'wise_forces', 'wise_forces_default', (f) => {
      this.w.check(this.w.M._wise_craft_forces(this.ptr, state.ptr, f.ptr), 'forces');
      const wr = (p) => ({ force: vec(f, `${p}.force`), moment: vec(f, `${p}.moment`) });
      const out = { total: wr('total'), fuelFlow: f.get('fuel_flow') };
      SLOTS.forEach((name, i) => { out[name] = wr(`slot[${i}]`); });
      return out;
    });
  }
}

// A craft's sea (wise_craft_get_sea): a copy of its table that owns nothing, sampled through
// wise_sea_eval; calm is true for calm water (every elevation 0).
export class Sea {
  constructor(w, craft) {
    this.w = w;
    this.craft = craft;
    this.table = new Struct(w, 'wise_sea');
    this.water = new Struct(w, 'wise_water');
    w.check(w.M._wise_craft_get_sea(craft.ptr, this.table.ptr), 'sea');
    this.calm = this.table.get('eval') === 0;
    this.crest = this.table.get('crest');
    const name = this.table.get('name');
    this.name = name ? w.str(name) : (this.calm ? 'calm' : '');
  }
  // The surface at (x, y) north and east (m) at time t (s): { elevation (m, up), normal (NED) }.
  at(t, x, y) {
    this.w.check(this.w.M._wise_sea_eval(this.table.ptr, t, x, y, this.water.ptr), 'sea');
    const f = this.water;
    return { elevation: f.get('elevation'), normal: { x: f.get('normal.x'), y: f.get('normal.y'), z: f.get('normal.z') } };
  }
  // The elevations (m, up) at n points x[i], y[i] at time t into out (any array of length n).
  elevations(t, x, y, out) {
    const M = this.w.M;
    const e = this.water.ptr >> 3;
    for (let i = 0; i < out.length; i++) {
      const st = M._wise_sea_eval(this.table.ptr, t, x[i], y[i], this.water.ptr);
      if (st !== 0) this.w.check(st, 'sea');
      out[i] = M.HEAPF64[e];
    }
    return out;
  }
  destroy() { this.table.free(); this.water.free(); }
}

// What of a hull is wet at a state: the hull clipped at the craft's local water plane
// (wise_craft_condition, then wise_hull_immersion_on), for the wake and the spray.
export class Wetting {
  constructor(w, hullPtr) {
    this.w = w;
    this.hull = hullPtr;
    this.cond = new Struct(w, 'wise_condition');
    this.imm = new Struct(w, 'wise_immersion');
  }
  // { volume (m^3), area: [per wise_surface, m^2], xMin, xMax (body x, m), wet (any area) }.
  at(craft, state) {
    const M = this.w.M;
    this.cond.set('size', layout.wise_condition.size);
    this.w.check(M._wise_craft_condition(craft.ptr, state.ptr, this.cond.ptr), 'condition');
    this.imm.set('size', layout.wise_immersion.size);
    const c = this.cond.ptr;
    const F = layout.wise_condition.fields;
    // wise_vec3 pos_ned passes by value: the wasm32 C ABI passes a struct argument by address.
    this.w.check(M._wise_hull_immersion_on(this.hull, c + F['pos_ned.x'][0], c + F.dcm[0], c + F.water[0], this.imm.ptr), 'immersion');
    const i = this.imm;
    const area = [0, 1, 2, 3, 4].map((k) => i.get(`wetted_area[${k}]`));
    return { volume: i.get('volume'), area, xMin: i.get('wetted_x_min'), xMax: i.get('wetted_x_max'),
      wet: area.some((a) => a > 0) };
  }
  destroy() {
    this.cond.free();
    this.imm.free();
    if (this.hull) this.w.M._wise_hull_destroy(this.hull);
    this.hull = 0;
  }
}

// The names of a record's fields, as in the C struct (wise_record), flattened.
function recordObject(r) {
  const f = r.flat();
  delete f.size;
  return f;
}

export class State {
  constructor(w, ptr) {
    this.w = w;
    this.ptr = ptr;
    const scratch = this.scratch = w.alloc(8 * 16);
    const M = w.M;
    hold(w, this, () => { M._wise_state_destroy(ptr); M._free(scratch); });
  }
  destroy() { letGo(this); this.ptr = 0; }
  get time() { return this.getDoubles('_wise_state_get_time', 1)[0]; }
  set time(t) { this.w.check(this.w.M._wise_state_set_time(this.ptr, t), 'time'); }
  getDoubles(fn, n) {
    this.w.check(this.w.M[fn](this.ptr, this.scratch), fn.slice(1));
    return Array.from(this.w.M.HEAPF64.subarray(this.scratch >> 3, (this.scratch >> 3) + n));
  }
  setDoubles(fn, values) {
    this.w.M.HEAPF64.set(values, this.scratch >> 3);
    this.w.check(this.w.M[fn](this.ptr, this.scratch), fn.slice(1));
  }
  get posNed() { const [x, y, z] = this.getDoubles('_wise_state_get_pos_ned', 3); return { x, y, z }; }
  set posNed(p) { this.setDoubles('_wise_state_set_pos_ned', [p.x, p.y, p.z]); }
  get velBody() { const [x, y, z] = this.getDoubles('_wise_state_get_vel_body', 3); return { x, y, z }; }
  set velBody(v) { this.setDoubles('_wise_state_set_vel_body', [v.x, v.y, v.z]); }
  get ratesBody() { const [x, y, z] = this.getDoubles('_wise_state_get_rates_body', 3); return { x, y, z }; }
  set ratesBody(v) { this.setDoubles('_wise_state_set_rates_body', [v.x, v.y, v.z]); }
  get euler() { const [phi, theta, psi] = this.getDoubles('_wise_state_get_euler', 3); return { phi, theta, psi }; }
  set euler(e) { this.setDoubles('_wise_state_set_euler', [e.phi, e.theta, e.psi]); }
  get quat() { const [q0, q1, q2, q3] = this.getDoubles('_wise_state_get_quat', 4); return { q0, q1, q2, q3 }; }
  get controls() {
    const [elevator, aileron, rudder, power] = this.getDoubles('_wise_state_get_controls', 4);
    return { elevator, aileron, rudder, power };
  }
  set controls(c) { this.setDoubles('_wise_state_set_controls', [c.elevator, c.aileron, c.rudder, c.power]); }
  get vector() { return this.getDoubles('_wise_state_get_vector', 14); }
  set vector(v) {
    if (v.length !== 14) throw new RangeError('a state vector has 14 entries');
    this.setDoubles('_wise_state_set_vector', v);
  }
  copyFrom(other) { this.w.check(this.w.M._wise_state_copy(this.ptr, other.ptr), 'copy'); }
  // One RK4 step of dt seconds, controls held; on error the state is unchanged.
  step(craft, dt) { this.w.check(this.w.M._wise_step(craft.ptr, this.ptr, dt), 'step'); }
  // Every recorded signal of this state (wise_record's fields: SI, and the cockpit's kt, ft/min, deg).
  record(craft) {
    const r = new Struct(this.w, 'wise_record');
    try {
      r.set('size', layout.wise_record.size);
      this.w.check(this.w.M._wise_record_state(craft.ptr, this.ptr, r.ptr), 'record');
      return recordObject(r);
    } finally {
      r.free();
    }
  }
}

export class Schedule {
  constructor(w, ptr) {
    this.w = w;
    const p = this.ptr = ptr ?? w.outPtr((out) => w.check(w.M._wise_schedule_create(out), 'schedule'));
    const buf = this.buf = w.alloc(64);
    const M = w.M;
    hold(w, this, () => { M._wise_schedule_destroy(p); M._free(buf); });
  }
  destroy() { letGo(this); this.ptr = 0; }
  // points: [[t, value], ...] in s and rad (power 0..1).
  set(channel, points, interp = 'step') {
    const ch = choice(CHANNELS, channel, 'channel'), how = choice(INTERP, interp, 'interp');
    const n = points.length;
    const t = this.w.alloc(8 * n + 8);
    const v = this.w.alloc(8 * n + 8);
    try {
      points.forEach(([ti, vi], i) => { this.w.M.HEAPF64[(t >> 3) + i] = ti; this.w.M.HEAPF64[(v >> 3) + i] = vi; });
      this.w.check(this.w.M._wise_schedule_set(this.ptr, ch, t, v, n, how), `schedule ${channel}`);
    } finally {
      this.w.M._free(t);
      this.w.M._free(v);
    }
  }
  // The controls at time t: scheduled channels from the schedule, the others from base.
  controls(t, base) {
    const H = this.w.M.HEAPF64;
    const b = this.buf >> 3;
    H.set([base.elevator, base.aileron, base.rudder, base.power], b);
    this.w.check(this.w.M._wise_schedule_eval(this.ptr, t, this.buf, this.buf + 32), 'schedule');
    return { elevator: H[b + 4], aileron: H[b + 5], rudder: H[b + 6], power: H[b + 7] };
  }
}

// The built-in pilot as a control law sampled by the host (wise_control_law_update).
export class Pilot {
  constructor(w, craft, holds, def, tune = {}) {
    this.w = w;
    this.law = new Struct(w, 'wise_control_law');
    this.cond = new Struct(w, 'wise_condition');
    this.buf = w.alloc(64);
    const d = new Struct(w, 'wise_pilot_def');
    try {
      if (def) w.M.HEAPU8.copyWithin(d.ptr, def.ptr, def.ptr + layout.wise_pilot_def.size);
      else w.M._wise_pilot_def_default(d.ptr);
      for (const [name, target] of Object.entries(holds)) {
        if (!HOLDS.includes(name)) throw new RangeError(`hold ${name}: one of ${HOLDS.join(', ')}`);
        if (target === null || target === undefined) { d.set(`${name}.enabled`, 0); continue; }
        d.set(`${name}.enabled`, 1);
        d.set(`${name}.target`, target);
        d.set(`${name}.t_start`, 0);
        d.set(`${name}.t_end`, 1e300);
      }
      for (const [k, v] of Object.entries(tune)) d.set(k, v);
      this.rate = d.get('rate');
      this.maxBank = d.get('max_bank');
      this.headingGain = d.get('heading_kp');
      const lim = craft ? this.limits(craft) : 0;
      try {
        w.check(w.M._wise_pilot_create(d.ptr, lim, this.law.ptr), 'pilot');
      } finally {
        if (lim) w.M._free(lim);
      }
      this.holds = {};
      for (const h of HOLDS) if (d.get(`${h}.enabled`)) this.holds[h] = d.get(`${h}.target`);
      const M = w.M, law = this.law, cond = this.cond, buf = this.buf;
      hold(w, this, () => { M._wise_control_law_release(law.ptr); law.free(); cond.free(); M._free(buf); });
    } catch (e) {
      this.law.free(); this.cond.free(); w.M._free(this.buf);
      throw e;
    } finally {
      d.free();
    }
  }
  limits(craft) {
    const l = craft.definition().limits;
    const p = this.w.alloc(48);
    this.w.M.HEAPF64.set([...l.elevator, ...l.aileron, ...l.rudder], p >> 3);
    return p;
  }
  // The controls the pilot commands now, for the state on craft, from the scheduled controls.
  update(craft, state, dt, scheduled) {
    const M = this.w.M;
    const H = M.HEAPF64;
    const b = this.buf >> 3;
    this.cond.set('size', layout.wise_condition.size);
    this.w.check(M._wise_craft_condition(craft.ptr, state.ptr, this.cond.ptr), 'condition');
    H.set([scheduled.elevator, scheduled.aileron, scheduled.rudder, scheduled.power], b);
    this.w.check(M._wise_control_law_update(this.law.ptr, this.cond.ptr, dt, this.buf, this.buf + 32), 'pilot');
    return { elevator: H[b + 4], aileron: H[b + 5], rudder: H[b + 6], power: H[b + 7] };
  }
  reset() { this.w.M._wise_control_law_reset(this.law.ptr); }
  destroy() { letGo(this); }
}

export class Scenario {
  constructor(w, ptr) {
    this.w = w;
    this.ptr = ptr;
    const M = w.M;
    hold(w, this, () => M._wise_scenario_destroy(ptr));
  }
  destroy() { letGo(this); this.ptr = 0; }
  get name() { return this.w.str(this.w.M._wise_scenario_name(this.ptr)); }
  get title() { return this.w.str(this.w.M._wise_scenario_title(this.ptr)); }
  info() {
    return withDefault(this.w, 'wise_scenario_info', 'wise_scenario_info_default', (s) => {
      this.w.check(this.w.M._wise_scenario_get_info(this.ptr, s.ptr), 'info');
      const f = s.flat();
      return { tEnd: f.t_end, integrator: f.integrator ? 'rk45' : 'rk4', dt: f.dt, rtol: f.rtol, atol: f.atol,
        outputRate: f.output_rate, scheduled: !!f.scheduled, pilot: !!f.pilot };
    });
  }
  // The scenario's craft and initial state, for a host that flies it itself.
  setup() {
    const M = this.w.M;
    const p = this.w.alloc(8);
    try {
      this.w.check(M._wise_scenario_setup(this.ptr, p, p + 4), `setup ${this.name}`);
      return { craft: new Craft(this.w, M.HEAP32[p >> 2]), state: new State(this.w, M.HEAP32[(p >> 2) + 1]) };
    } finally {
      M._free(p);
    }
  }
  schedule() {
    return new Schedule(this.w, this.w.outPtr((out) => this.w.check(this.w.M._wise_scenario_schedule(this.ptr, out), 'schedule')));
  }
  // The scenario's pilot (its holds on the default gains), or null when it holds nothing.
  pilot(craft) {
    const d = new Struct(this.w, 'wise_pilot_def');
    try {
      d.set('size', layout.wise_pilot_def.size);
      this.w.check(this.w.M._wise_scenario_pilot(this.ptr, d.ptr), 'pilot');
      if (!HOLDS.some((h) => d.get(`${h}.enabled`))) return null;
      return new Pilot(this.w, craft, {}, d);
    } finally {
      d.free();
    }
  }
  // Flies the scenario as `wise run` does and returns its summary: { status, tEnd, lines: [{key, label, value,
  // unit, circular (a heading, 0 to 360 deg)}], figure(key), failure }. Look figures up by key
  // ('liftoff_time'): a label may be reworded, a key is not. failure is null when the flight went to
  // its end, else the library's sentence for what stopped it (the model's slot and its status, or
  // the integration diverging, and when).
  run() {
    const M = this.w.M;
    return withDefault(this.w, 'wise_summary', 'wise_summary_default', (s) => {
      this.w.check(M._wise_scenario_run(this.ptr, 0, 0, 0, s.ptr), `run ${this.name}`);
      const L = layout.wise_summary_line;
      const base = s.ptr + layout.wise_summary.fields.line[0];
      const keys = s.ptr + layout.wise_summary.fields.key[0];
      const keySize = layout.wise_summary_key.size; // one key of wise_summary.key
      const circ = s.ptr + layout.wise_summary.fields.circular[0];
      const lines = [];
      for (let i = 0; i < s.get('count'); i++) {
        const p = base + i * L.size;
        lines.push({ key: this.w.str(keys + i * keySize), label: this.w.str(p + L.fields.label[0]),
          value: M.HEAPF64[(p + L.fields.value[0]) >> 3], unit: this.w.str(p + L.fields.unit[0]),
          circular: M.HEAPU8[circ + i] !== 0 });
      }
      const name = this.name;
      const figure = (key) => {
        const f = lines.find((l) => l.key === key);
        if (!f) throw new RangeError(`${name}: no summary figure '${key}'; its keys: ${lines.map((l) => l.key).join(', ')}`);
        return f;
      };
      const st = s.get('run_status');
      return { status: st, statusName: this.w.statusName(st), tEnd: s.get('t_end'), lines, figure,
        failure: st === 0 ? null : s.get('failure') };
    });
  }
}

// A shipped craft's files ([{ name, data: Uint8Array }], wise_design_builtin_file): to start a
// folder of one's own from (writeCraftFolder). An unknown name gives an empty list.
export function craftFiles(w, name) {
  const M = w.M;
  const F = layout.wise_file;
  const n = w.cstr(name);
  try {
    const files = [];
    for (let i = 0; ; i++) {
      const p = M._wise_design_builtin_file(n, i);
      if (!p) return files;
      const data = M.HEAPU32[(p + F.fields.data[0]) >> 2];
      const length = M.HEAPU32[(p + F.fields.length[0]) >> 2];
      files.push({ name: w.str(M.HEAPU32[(p + F.fields.name[0]) >> 2]), data: M.HEAPU8.slice(data, data + length) });
    }
  } finally {
    M._free(n);
  }
}

// A craft's stepped hull as a wise_hull pointer, built from its design's stepped-hull keys
// (wise_design_stepped_hull) — a craft whose hull is a mesh of its own is refused — for a
// Wetting that destroys it. name: a shipped craft's name or a folder's path.
export function steppedHull(w, name) {
  const M = w.M;
  const err = new Struct(w, 'wise_error_info');
  err.set('size', layout.wise_error_info.size);
  const n = w.cstr(name);
  let design = 0;
  try {
    let st = 0;
    design = w.outPtr((out) => { st = M._wise_design_open(n, out, err.ptr); });
    if (st !== 0) throw new WiseError(st, w.statusName(st), err.get('message'), `craft ${name}`);
    return withDefault(w, 'wise_stepped_hull_def', 'wise_stepped_hull_def_default', (d) => {
      w.check(M._wise_design_stepped_hull(design, d.ptr), `craft ${name}: its stepped hull`);
      return w.outPtr((out) => w.check(M._wise_hull_create_stepped(d.ptr, out), `craft ${name}: its hull`));
    });
  } finally {
    if (design) M._wise_design_destroy(design);
    M._free(n);
    err.free();
  }
}

// A craft's stepped hull's mesh (body axes, m) and each triangle's surface, to draw it.
export function hullMesh(w, name) {
  const M = w.M;
  const hull = steppedHull(w, name);
  const p = w.alloc(8);
  try {
    w.check(M._wise_hull_mesh_size(hull, p, p + 4), 'hull');
    const nv = M.HEAP32[p >> 2];
    const nt = M.HEAP32[(p >> 2) + 1];
    const v = w.alloc(24 * nv);
    const t = w.alloc(12 * nt);
    const s = w.alloc(4 * nt);
    try {
      w.check(M._wise_hull_get_mesh(hull, v, nv, t, s, nt), 'hull');
      return { vertices: Float64Array.from(M.HEAPF64.subarray(v >> 3, (v >> 3) + 3 * nv)),
        triangles: Int32Array.from(M.HEAP32.subarray(t >> 2, (t >> 2) + 3 * nt)),
        surfaces: Int32Array.from(M.HEAP32.subarray(s >> 2, (s >> 2) + nt)) };
    } finally {
      M._free(v); M._free(t); M._free(s);
    }
  } finally {
    M._free(p);
    M._wise_hull_destroy(hull);
  }
}

// The shipped WiSE-8's hull mesh and hull: hullMesh(w, 'wise8'), steppedHull(w, 'wise8').
export function wise8HullMesh(w) { return hullMesh(w, 'wise8'); }
export function wise8Hull(w) { return steppedHull(w, 'wise8'); }

// Loads the WebAssembly library; options go to the emscripten factory (node: { wasmBinary }).
export async function loadWise(options = {}) {
  return new Wise(await createWise(options));
}
