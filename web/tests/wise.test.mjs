// The JavaScript binding over the WebAssembly library: handles, trim, step, forces, scenarios,
// the pilot and the recorder, and refusals that leave things as they were.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { load, root } from './load.mjs';

const { wise, mod } = await load();
const DEG = Math.PI / 180;
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} against ${b} within ${tol}`);

test('version is the header\'s', () => {
  const h = fs.readFileSync(path.join(root, 'include/wise/base.h'), 'utf8');
  assert.equal(wise.version(), h.match(/WISE_VERSION_STRING "([^"]+)"/)[1]);
});

test('cruise trim at 40 m/s and H 1.7 m is the thesis\' (Table 4.2)', () => {
  const craft = wise.wise8({ seaLevel: true });
  const state = craft.state();
  const r = wise.trim(craft, { speed: 40, height: 1.7 }, state);
  // The native trim gives -1.420 deg, +0.710 deg, 29.66 % (docs/guide-control.md); the thesis -1.41, +0.7, 30 %.
  close(r.alpha / DEG, -1.4214, 5e-4, 'alpha');
  close(r.controls.elevator / DEG, 0.7106, 5e-4, 'elevator');
  close(r.controls.power, 0.2966, 1e-4, 'power');
  assert.ok(r.residual < 1e-8);
  const rec = state.record(craft);
  close(rec.airspeed, 40, 1e-9, 'V');
  close(rec.height, 1.7, 1e-9, 'H');
  for (let i = 0; i < 1000; i++) state.step(craft, 0.01);
  const end = state.record(craft);
  close(end.time, 10, 1e-9, 't');
  close(end.airspeed, 40, 1e-3, 'V after 10 s');
  close(end.height, 1.7, 1e-3, 'H after 10 s');
  assert.equal(end.airspeed_kt.toFixed(1), (end.airspeed / 0.514444).toFixed(1));
  state.destroy();
  craft.destroy();
});

test('forces: the slots add up to the total; gravity is m g', () => {
  const craft = wise.wise8();
  const state = craft.state();
  wise.trim(craft, { kind: 'rest' }, state);
  const f = craft.forces(state);
  for (const ax of ['x', 'y', 'z']) {
    const sum = mod.SLOTS.reduce((s, k) => s + f[k].force[ax], 0);
    close(sum, f.total.force[ax], 1e-6, `F${ax}`);
  }
  close(f.gravity.force.z, 3200 * 9.80665, 1, 'gravity');
  close(f.hydro.force.z, -f.gravity.force.z, 1, 'buoyancy carries the weight at rest');
  state.destroy();
  craft.destroy();
});

test('state setters refuse bad values and change nothing', () => {
  const craft = wise.wise8();
  const state = craft.state();
  state.velBody = { x: 10, y: 0, z: 1 };
  assert.throws(() => { state.velBody = { x: NaN, y: 0, z: 0 }; }, (e) => e.code === 'WISE_E_NONFINITE');
  assert.deepEqual(state.velBody, { x: 10, y: 0, z: 1 });
  assert.throws(() => { state.controls = { elevator: 0, aileron: 0, rudder: 0, power: 1.5 }; },
    (e) => e.code === 'WISE_E_RANGE');
  assert.equal(state.controls.power, 0);
  assert.throws(() => state.step(craft, -1), (e) => e.code === 'WISE_E_TIMESTEP' && /time step/.test(e.message));
  close(state.time, 0, 0, 't');
  assert.throws(() => { state.vector = [1, 2]; }, RangeError);
  state.euler = { phi: 10 * DEG, theta: 2 * DEG, psi: -30 * DEG };
  close(state.euler.psi, -30 * DEG, 1e-12, 'psi');
  state.destroy();
  craft.destroy();
});

test('scenarios: the shipped ones, and text refused with its line', () => {
  const names = wise.builtinScenarios();
  for (const n of ['takeoff', 'cruise', 'turn', 'landing']) assert.ok(names.includes(n), n);
  const sc = wise.scenario('cruise');
  assert.equal(sc.name, 'cruise');
  assert.match(sc.title, /Cruise/);
  const info = sc.info();
  assert.equal(info.dt, 0.1); // the largest step that keeps cruise's figures (tools/step_study.py)
  assert.equal(info.tEnd, 40);
  sc.destroy();
  assert.throws(() => wise.scenario('nonesuch'), (e) => e.code === 'WISE_E_ARGUMENT');
  assert.throws(() => wise.parseScenario('[run]\nend = 10\nbogus = 1\n', 'mine.scn'),
    (e) => e.code === 'WISE_E_PARSE' && e.line === 3 && /mine\.scn:3/.test(e.message));
  const own = wise.parseScenario('[run]\nname = mine\nend = 2\n[initial]\nkind = trim\nspeed = 40\nheight = 1.7\n', 'mine.scn');
  const s = own.run();
  assert.equal(s.statusName, 'WISE_OK');
  close(s.tEnd, 2, 1e-12, 'end');
  // figures by their stable keys, beside the labels
  assert.equal(s.lines[0].key, 'end_time');
  assert.equal(s.figure('end_time').label, 'end time');
  close(s.figure('end_speed').value, 40, 0.01, 'end V');
  assert.equal(s.figure('end_speed').unit, 'm/s');
  assert.throws(() => s.figure('end V'), /no summary figure 'end V'; its keys: end_time, end_speed, /);
  own.destroy();
});

test('a host loop with the scenario\'s schedule and pilot flies the turn', () => {
  const sc = wise.scenario('turn');
  const { craft, state } = sc.setup();
  const sched = sc.schedule();
  const pilot = sc.pilot(craft);
  assert.ok(pilot, 'the turn holds bank, sideslip, height and airspeed');
  close(pilot.holds.bank, 15.2 * DEG, 1e-12, 'bank target');
  const base = state.controls;
  for (let k = 0; k < 2000; k++) {
    const u = pilot.update(craft, state, 0.01, sched.controls(k * 0.01 + 0.005, base));
    state.controls = u;
    for (let j = 0; j < 10; j++) state.step(craft, 0.001);
  }
  const r = state.record(craft);
  close(r.bank_deg, 15.2, 1.0, 'bank after 20 s');
  close(r.height, 2, 0.2, 'H');
  assert.ok(r.heading_deg > 40 && r.heading_deg < 90, `heading ${r.heading_deg}`);
  for (const o of [pilot, sched, state, craft, sc]) o.destroy();
});

test('pilot refuses unknown holds; schedule refuses bad points', () => {
  const craft = wise.wise8();
  assert.throws(() => wise.pilot(craft, { roll: 0 }), RangeError);
  const p = wise.pilot(craft, { bank: 10 * DEG, height: 2 });
  assert.deepEqual(Object.keys(p.holds).sort(), ['bank', 'height']);
  p.destroy();
  const s = wise.schedule();
  assert.throws(() => s.set('power', [[0, 0.5], [0, 1]]), (e) => e.code === 'WISE_E_ARGUMENT');
  assert.throws(() => s.set('power', [[0, 2]]), (e) => e.code === 'WISE_E_RANGE');
  s.set('elevator', [[0, 0], [10, -0.2]], 'linear');
  close(s.controls(5, { elevator: 0, aileron: 0, rudder: 0, power: 0.3 }).elevator, -0.1, 1e-15, 'ramp');
  s.destroy();
  craft.destroy();
});

test('the WiSE-8 hull mesh comes out closed and of the hull\'s volume', () => {
  const m = mod.wise8HullMesh(wise);
  assert.equal(m.triangles.length % 3, 0);
  assert.equal(m.surfaces.length * 3, m.triangles.length);
  // Divergence theorem over the triangles: the volume the mesh encloses.
  let vol = 0;
  const v = m.vertices;
  for (let i = 0; i < m.triangles.length; i += 3) {
    const [a, b, c] = [m.triangles[i], m.triangles[i + 1], m.triangles[i + 2]].map((k) => [v[3 * k], v[3 * k + 1], v[3 * k + 2]]);
    vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
  }
  // The floating WiSE-8 displaces 3200 kg / 1000 kg/m^3 = 3.2 m^3: the hull holds more than that.
  assert.ok(vol > 3.2 && vol < 40, `volume ${vol}`);
});

test('the craft as its design gives it: name, tip, lift-off height, engine, parts to draw, and the hull that floats', () => {
  const sc = wise.scenario('takeoff');
  const { craft, state } = sc.setup();
  sc.destroy();
  const info = craft.info();
  assert.equal(info.name, 'wise8');
  assert.equal(info.liftoffHeight, 0.72);
  assert.deepEqual(info.tip, { x: -2.2, y: 5.65, z: 0.4 });
  const [engine] = craft.engines();
  assert.ok(Math.abs(engine.rpmMax - (2500 * 2 * Math.PI) / 60) < 1e-9, `${engine.rpmMax} rad/s`);
  const parts = craft.parts();
  assert.equal(parts.length, info.parts);
  const byName = Object.fromEntries(parts.map((p) => [p.name, p]));
  for (const n of ['hull', 'floats', 'wing-inner-right', 'wing-inner-left', 'elevator', 'rudder', 'propeller']) assert.ok(byName[n], n);
  assert.equal(byName['aileron-left'].control, 1, 'the aileron channel');
  assert.equal(byName.propeller.engine, 0);
  for (const p of parts) {
    assert.equal(p.vertices.length, 3 * p.nvert);
    assert.equal(p.triangles.length, 3 * p.ntri);
    assert.ok(p.triangles.every((i) => i >= 0 && i < p.nvert), p.name);
  }
  // The hull rebuilt from its parts floats the craft at rest: it displaces m / rho = 3.2 m^3.
  const wet = wise.wettingFor(craft, parts);
  const at = wet.at(craft, state);
  assert.ok(Math.abs(at.volume - 3.2) < 1e-6, `displaced ${at.volume} m^3`);
  assert.ok(at.area[3] === 0 && at.area[4] > 0, 'floats clear of the water at rest, the hull wet');
  wet.destroy();
  assert.equal(wise.builtinCrafts()[0], 'wise8', 'the default craft first');
  assert.ok(wise.builtinCrafts().includes('petrel'));
  assert.throws(() => wise.writeCraftFolder('../x', [{ name: 'craft.ini', data: '' }]), RangeError);
  assert.throws(() => wise.writeCraftFolder('x', [{ name: 'aero_cl.csv', data: '' }]), /needs its craft\.ini/);
  state.destroy();
  craft.destroy();
});

test('any craft by name or folder, with the library\'s option words; bad ones refused with the words', () => {
  const opts = wise.craftOptions();
  const hydro = opts.find((o) => o.key === 'hydro');
  assert.deepEqual(hydro.words, ['hull', 'tables', 'hull-table', 'none']);
  assert.ok(hydro.help.length > 20);
  // The Petrel trims as its shipped cruise says (35 m/s, H 0.6 m: alpha 4.37 deg, elevator -4.33 deg).
  const petrel = wise.craft('petrel');
  assert.equal(petrel.info().name, 'petrel');
  assert.equal(petrel.engines().length, 2);
  const r = wise.trim(petrel, { speed: 35, height: 0.6 });
  close(r.alpha / DEG, 4.37, 0.01, 'Petrel alpha');
  close(r.controls.elevator / DEG, -4.33, 0.01, 'Petrel elevator');
  // its cruise is the default: the same trim, to the last bit, when no speed or height is given
  assert.deepEqual(petrel.definition().cruise, { speed: 35, height: 0.6 });
  assert.deepEqual(wise.trim(petrel), r);
  assert.equal(r.airspeed, 35);
  assert.equal(wise.trim(petrel, { speed: 30 }).airspeed, 30);
  assert.throws(() => wise.trim(petrel, { speed: NaN }), /speed is not a number/);
  petrel.destroy();
  // wise8() is craft('wise8') with the same words: the same trim to the last bit.
  const a = wise.wise8({ seaLevel: true });
  const b = wise.craft('wise8', { air: 'sea-level', thrust: 'esdu', hydro: 'hull' });
  assert.deepEqual(wise.trim(a, { speed: 40, height: 1.7 }), wise.trim(b, { speed: 40, height: 1.7 }));
  a.destroy();
  b.destroy();
  assert.throws(() => wise.craft('wise8', { hydro: 'wet' }), /hydro: one of hull, tables, hull-table, none/);
  assert.throws(() => wise.craft('wise8', { colour: 'red' }), /no craft option "colour"/);
  assert.throws(() => wise.craft('nonesuch'), (e) => e instanceof mod.WiseError && /nonesuch/.test(e.message));
  // A folder in the module's file system: the WiSE-8's own files with the mass changed.
  const files = mod.craftFiles(wise, 'wise8');
  const main = files.find((f) => f.name === 'craft.ini');
  const text = new TextDecoder().decode(main.data).replace(/^mass = 3200 kg/m, 'mass = -1 kg');
  const dir = wise.writeCraftFolder('bad', files.map((f) => (f === main ? { name: f.name, data: text } : f)));
  assert.throws(() => wise.craft(dir), (e) => /craft\.ini:\d+: the mass must be positive/.test(e.message));
  const good = wise.writeCraftFolder('good', files);
  const c = wise.craft(good);
  assert.equal(c.definition().mass, 3200);
  c.destroy();
  const m = mod.hullMesh(wise, 'petrel');
  assert.ok(m.triangles.length > 0 && m.surfaces.includes(3), 'the Petrel\'s hull with its floats');
});

test('choices are the tables\' own keys: prototype keys are refused, not taken as 0', () => {
  for (const bad of ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 7, undefined]) {
    if (bad !== undefined) assert.throws(() => wise.wise8({ hydro: bad }), RangeError, `hydro ${String(bad)}`);
    if (bad !== undefined) assert.throws(() => wise.wise8({ thrust: bad }), RangeError, `thrust ${String(bad)}`);
  }
  const craft = wise.wise8();
  assert.throws(() => wise.trim(craft, { kind: 'constructor' }), RangeError);
  const s = wise.schedule();
  assert.throws(() => s.set('__proto__', [[0, 0]]), RangeError);
  assert.throws(() => s.set('elevator', [[0, 0]], 'valueOf'), RangeError);
  s.set('elevator', [[0, 0], [1, 0.1]], 'linear');
  s.destroy();
  craft.destroy();
});

test('a lone surrogate in scenario text is refused with its line, not joined with the next', () => {
  // the encoder took a high surrogate and the newline after it for one character: the comment
  // swallowed the next line, here a duplicate 'end' that must be seen
  for (const text of ['[run]\nend = 5 # \uD83D\nend = 10\n', '[run]\nname = a\uDC00b\n']) {
    assert.throws(() => wise.parseScenario(text, 'lone.scn'), (e) => e.code === 'WISE_E_PARSE' && /lone surrogate/.test(e.message)
      && /line 2/.test(e.message));
  }
  assert.throws(() => wise.scenario('take\uD800off'), (e) => /lone surrogate/.test(e.message));
  // a surrogate pair is text: the reader sees it (in a comment here) and the next line too
  assert.throws(() => wise.parseScenario('[run]\nend = 5 # \uD83D\uDE80\nend = 10\n', 'pair.scn'),
    (e) => e.code === 'WISE_E_PARSE' && /already given/.test(e.message));
  const sc = wise.parseScenario('[run]\nname = pair\nend = 1 # \uD83D\uDE80\n', 'pair.scn');
  assert.equal(sc.info().tEnd, 1);
  sc.destroy();
});

test('states left to the collector give their memory back (100,000 made, none destroyed)', async () => {
  const v8 = await import('node:v8');
  const vm = await import('node:vm');
  v8.setFlagsFromString('--expose_gc');
  const gc = vm.runInNewContext('gc');
  const craft = wise.wise8();
  const live0 = wise.live;
  const heap0 = wise.M.HEAPU8.length;
  for (let batch = 0; batch < 10; batch++) {
    for (let i = 0; i < 10000; i++) craft.state().time = i;
    gc();
    await new Promise((r) => setTimeout(r, 0));
  }
  // the collector's callbacks come after it: wait for them, a bounded time
  for (let k = 0; k < 200 && wise.live > live0 + 1000; k++) {
    gc();
    await new Promise((r) => setTimeout(r, 10));
  }
  assert.ok(wise.live <= live0 + 1000, `${wise.live - live0} states still hold memory`);
  // 100,000 states held were 41 MB of the wasm heap; given back, the heap stays about where it was
  assert.ok(wise.M.HEAPU8.length - heap0 < 8 * 1024 * 1024, `the heap grew by ${wise.M.HEAPU8.length - heap0} bytes`);
  const s = craft.state();
  const n = wise.live;
  s.destroy();
  assert.equal(wise.live, n - 1);
  s.destroy(); // twice is once
  assert.equal(wise.live, n - 1);
  craft.destroy();
});

test('a flight that stops early says what stopped it', () => {
  const sc = wise.parseScenario('[run]\nend = 40\ndt = 0.1\n[initial]\nkind = trim\nspeed = 40\nheight = 1.7\n[wind]\nspeed = 60\nturbulence = severe\n', 'stormy.scn');
  const r = sc.run();
  assert.notEqual(r.status, 0);
  assert.match(r.failure, /^the integration diverged by step \d+/);
  assert.ok(r.tEnd < 40);
  const calm = wise.scenario('cruise').run();
  assert.equal(calm.failure, null);
  sc.destroy();
});
