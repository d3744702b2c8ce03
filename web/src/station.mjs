// The station page: the simulation worker, the 3-D view (or, without WebGL, a 2-D map and side
// view), the cockpit panel, the pilot's inputs, the autopilot, the sea and wind, and the replay of
// recorded runs.
//
// URL parameters (for links and for the tests): scenario=NAME or trim=V,H for the live start,
// schedule=off (a shipped scenario without its control schedule), sea=KIND,H,T[,TOWARD] (deg) and
// wind=SPEED,FROM (m/s, deg) for the sea and wind, replay=NAME to open a shipped flight's replay,
// craft=NAME (a shipped craft), observer=ID, warp=FACTOR, pause=T (the flight pauses by itself at T s), view=2d (the 2-D view even where WebGL works), report=PATH (the page
// posts what it shows to PATH on its own server once a second: the tests of browsers that no
// driver reaches).
import { createPanel } from './instruments.mjs';
import { OBSERVERS, eulerToQuat, setCockpit } from './frames.mjs';
import { parseHistory, sampleAt } from './csv.mjs';
import { FlatView } from './flat.mjs';

window.stationRunning = true;
const DEG = Math.PI / 180;
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

// Stick authority of the keyboard and gamepad around the scheduled (trim) controls, rad.
const AUTHORITY = { elevator: 12 * DEG, aileron: 12 * DEG, rudder: 15 * DEG };
const STICK_RATE = 1.5; // of full deflection per second while a key is held
const CENTRE_RATE = 3.0; // back to the centre when it is let go

const ui = {
  mode: 'live',
  observer: OBSERVERS.find((o) => o.id === params.get('observer')) || OBSERVERS.find((o) => o.id === 'right-front'),
  frame: null,
  start: null,
  keys: new Set(),
  stick: { elevator: 0, aileron: 0, rudder: 0 },
  sent: { elevator: 0, aileron: 0, rudder: 0 },
  throttleOwned: false,
  history: null,
  replayT: 0,
  replayPlaying: false,
  frames: [],
  displayLag: 0,
  resetting: false,
  worstDisplayLag: 0,
  events: [],
  ready: false,
  failed: null,
  view: null, // '3d' or '2d'
  viewOff: null, // why the 3-D view is off
  sea: null, // { calm, name, crest } of the flight's sea
  seaGrid: null,
  seaAsked: false,
  seaMs: 0,
  seaGrids: 0,
  lastSimT: null,
  splash: 0,
};

const panel = createPanel($('panel'));
let scene = null;
let flat = null;

function status(text) { $('status').textContent = text; }

// A start-up failure, shown with its reason where the person looks (never an endless "loading").
function fail(why) {
  ui.failed = why;
  status(`the station could not start: ${why}`);
  $('banner-text').textContent = `The station could not start: ${why}`;
  $('banner-reset').hidden = true;
  $('banner').hidden = false;
}

let worker = null;
let seaWorker = null;
try {
  worker = new Worker(new URL('./sim.worker.mjs', import.meta.url), { type: 'module' });
} catch (e) {
  fail(`the simulation thread could not be created (${e.message})`);
}
function send(msg) { if (worker) worker.postMessage(msg); }
// No answer from the simulation in 30 s: say so (a slow machine still gets its answer later).
setTimeout(() => {
  if (!ui.ready && !ui.failed) fail('the simulation has not answered in 30 s (its WebAssembly module may not load in this browser)');
}, 30000);

// ---- observers ---------------------------------------------------------------------------
for (const o of OBSERVERS) {
  const opt = document.createElement('option');
  opt.value = o.id;
  opt.textContent = `${o.label} (${o.key.toUpperCase()})`;
  $('observer').appendChild(opt);
}
function setObserver(o) {
  ui.observer = o;
  $('observer').value = o.id;
}
setObserver(ui.observer);
$('observer').addEventListener('change', (e) => setObserver(OBSERVERS.find((o) => o.id === e.target.value)));

// ---- live controls -----------------------------------------------------------------------
const HOLDS = {
  bank: { scale: DEG }, sideslip: { scale: DEG }, height: { scale: 1 }, airspeed: { scale: 1 }, heading: { scale: DEG },
};
function sendHolds() {
  const holds = {};
  for (const [k, { scale }] of Object.entries(HOLDS)) {
    const v = Number($(`target-${k}`).value);
    holds[k] = $(`hold-${k}`).checked && Number.isFinite(v) ? v * scale : null;
  }
  send({ type: 'holds', holds });
}
// The holds the pilot has (from the worker): each box ticked exactly when its hold is on, the
// target shown where it is on, a box that is off keeps what the person typed.
function showHolds(holds) {
  for (const [k, { scale }] of Object.entries(HOLDS)) {
    const on = holds[k] !== undefined;
    $(`hold-${k}`).checked = on;
    if (on) $(`target-${k}`).value = +(holds[k] / scale).toFixed(k === 'height' ? 2 : 1);
    if (!on) $(`loop-${k}`).textContent = '';
  }
  const names = Object.keys(holds);
  let text = `engaged: ${names.length ? names.join(', ') : 'none'}`;
  if ((holds.bank !== undefined || holds.heading !== undefined) && holds.sideslip === undefined) {
    text += '. The sideslip is not held: a craft that is laterally unstable slips in a bank and may roll over.';
  }
  $('holds-engaged').textContent = text;
}
// What each engaged loop commands now (the frame's loops): its channel, and the heading hold's
// bank.
const CH = { aileron: ['aileron', DEG, '°'], rudder: ['rudder', DEG, '°'], elevator: ['elevator', DEG, '°'], power: ['power', 0.01, ' %'] };
function showLoops(loops) {
  for (const k of Object.keys(HOLDS)) {
    const l = loops && loops[k];
    const out = $(`loop-${k}`);
    if (!l) { if (out.textContent) out.textContent = ''; continue; }
    const [name, scale, unit] = CH[l.channel];
    const v = (x) => `${fmt(x / scale, 1)}${unit}`;
    let text = `${name} ${v(l.value)} (${v(l.value - l.from)} from the hold)`;
    if (k === 'heading') text = `asks bank ${fmt(l.bank / DEG, 1)}° (within ±${fmt(l.maxBank / DEG, 1)}°), ${text}`;
    if (k === 'bank' && loops.heading) text = 'flown by the heading hold';
    if (out.textContent !== text) out.textContent = text;
  }
}
for (const k of Object.keys(HOLDS)) {
  $(`hold-${k}`).addEventListener('change', sendHolds);
  $(`target-${k}`).addEventListener('change', () => { if ($(`hold-${k}`).checked) sendHolds(); });
}

// ---- the schedule, the sea and the wind ------------------------------------------------------
function showSchedule(sched) {
  const box = $('schedule-box');
  box.hidden = !sched || !sched.lines.length;
  if (box.hidden) return;
  $('schedule-on').checked = sched.on;
  box.classList.toggle('off', !sched.on);
  $('schedule-lines').textContent = '';
  for (const l of sched.lines) {
    const li = document.createElement('li');
    li.textContent = l;
    $('schedule-lines').appendChild(li);
  }
}
$('schedule-on').addEventListener('change', () => {
  const on = $('schedule-on').checked;
  $('schedule-box').classList.toggle('off', !on);
  if (ui.start) ui.start = { ...ui.start, schedule: on };
  send({ type: 'schedule', on });
});

// The craft chosen: a shipped one by name, or a folder the person loaded (craft.file).
let craftFolders = 0;
function craftSet() {
  const v = $('craft').value;
  if (!v) return [];
  return v.startsWith('/') ? [`craft.file=${v}`] : [`craft.craft=${v}`];
}
$('craft').addEventListener('change', () => {
  $('craft-msg').textContent = '';
  reset({ ...(ui.start || { scenario: $('scenario').value }), set: environmentSet() });
});
// A craft folder's files, read and sent to the simulation thread, which keeps them in the
// library's file system; the flight then starts again with that craft.
async function loadCraftFiles(list) {
  const files = [...list];
  $('craft-msg').textContent = '';
  if (!files.some((f) => f.name === 'craft.ini')) {
    $('craft-msg').textContent = 'a craft folder needs its craft.ini (choose it with the files it names)';
    return;
  }
  const data = await Promise.all(files.map(async (f) => ({ name: f.name, data: new Uint8Array(await f.arrayBuffer()) })));
  craftFolders++;
  send({ type: 'craft-folder', dir: `folder-${craftFolders}`, files: data });
}
$('craft-files').addEventListener('change', (e) => { loadCraftFiles(e.target.files); e.target.value = ''; });

// The sea and wind fields as scenario overrides (the library checks them and names a bad one),
// and the craft's.
function environmentSet() {
  const set = [...craftSet()];
  const kind = $('sea-kind').value;
  set.push(`sea.kind=${kind}`);
  if (kind !== 'calm') {
    set.push(`sea.height=${Number($('sea-height').value)}`, `sea.period=${Number($('sea-period').value)}`,
      `sea.direction=${Number($('sea-direction').value)}`);
  }
  const ws = Number($('wind-speed').value);
  if (ws > 0) set.push(`wind.speed=${ws}`, `wind.from=${Number($('wind-from').value)}`);
  return set;
}
function showEnvironment(set) {
  const get = (k) => { const o = (set || []).find((x) => x.startsWith(`${k}=`)); return o ? o.slice(k.length + 1) : null; };
  const craft = get('craft.file') || get('craft.craft');
  if (craft && [...$('craft').options].some((o) => o.value === craft)) $('craft').value = craft;
  $('sea-kind').value = get('sea.kind') || 'calm';
  for (const [k, id] of [['sea.height', 'sea-height'], ['sea.period', 'sea-period'], ['sea.direction', 'sea-direction'],
    ['wind.from', 'wind-from']]) if (get(k) !== null) $(id).value = get(k);
  $('wind-speed').value = get('wind.speed') || 0;
}
$('env-apply').addEventListener('click', () => {
  $('env-msg').textContent = '';
  reset({ ...(ui.start || { scenario: $('scenario').value }), set: environmentSet() });
});
function reset(start) {
  ui.start = start;
  ui.offerTrim = Boolean(start && start.scenario);
  ui.throttleOwned = false;
  ui.stick = { elevator: 0, aileron: 0, rudder: 0 };
  $('events').textContent = '';
  ui.events = [];
  $('banner').hidden = true;
  send({ type: 'input', elevator: 0, aileron: 0, rudder: 0, throttle: null });
  // Frames of the old flight still on their way are not shown: messages arrive in order, so
  // everything before the worker's answer to this reset is the old flight.
  ui.resetting = true;
  ui.frame = null;
  ui.seaGrid = null;
  ui.seaAsked = false;
  ui.sea = null;
  ui.lastSimT = null;
  if (scene) scene.water.clear();
  if (flat) flat.clear();
  send({ type: 'reset', ...start });
  if (seaWorker) seaWorker.postMessage({ type: 'reset', ...start });
}
$('reset').addEventListener('click', () => reset({ scenario: $('scenario').value, set: environmentSet(),
  schedule: $('schedule-on').checked || ui.start?.scenario !== $('scenario').value }));
$('banner-reset').addEventListener('click', () => reset(ui.start));
$('trim-form').addEventListener('submit', (e) => {
  e.preventDefault();
  reset({ trim: { speed: Number($('trim-speed').value), height: Number($('trim-height').value) }, set: environmentSet() });
});
$('warp').addEventListener('change', () => send({ type: 'warp', factor: Number($('warp').value) }));
let paused = false;
function setPaused(p) {
  paused = p;
  $('pause').textContent = p ? 'Run' : 'Pause';
  send({ type: 'pause', paused: p || ui.mode !== 'live' });
}
$('pause').addEventListener('click', () => setPaused(!paused));

function setThrottle(frac) {
  const f = Math.min(1, Math.max(0, frac));
  ui.throttleOwned = true;
  $('power').value = Math.round(f * 100);
  $('power-value').textContent = `${Math.round(f * 100)} %`;
  send({ type: 'input', throttle: f });
}
$('power').addEventListener('input', () => setThrottle(Number($('power').value) / 100));

// ---- keyboard and gamepad ----------------------------------------------------------------
const STICK_KEYS = {
  ArrowUp: ['elevator', 1], ArrowDown: ['elevator', -1], ArrowLeft: ['aileron', -1], ArrowRight: ['aileron', 1],
  z: ['rudder', 1], x: ['rudder', -1],
};
window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
  if (e.target instanceof HTMLSelectElement) return;
  const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  if (STICK_KEYS[k]) { ui.keys.add(k); e.preventDefault(); return; }
  if (k === 'PageUp' || k === '+' || k === '=') { setThrottle(currentPower() + 0.05); e.preventDefault(); return; }
  if (k === 'PageDown' || k === '-') { setThrottle(currentPower() - 0.05); e.preventDefault(); return; }
  if (k === 'p' || k === ' ') { setPaused(!paused); e.preventDefault(); return; }
  if (k === 'r') { reset(ui.start); return; }
  if (k === 'v') {
    const i = OBSERVERS.indexOf(ui.observer);
    setObserver(OBSERVERS[(i + 1) % OBSERVERS.length]);
    return;
  }
  const o = OBSERVERS.find((ob) => ob.key === k);
  if (o) setObserver(o);
});
window.addEventListener('keyup', (e) => ui.keys.delete(e.key.length === 1 ? e.key.toLowerCase() : e.key));
window.addEventListener('blur', () => ui.keys.clear());

function currentPower() {
  return ui.throttleOwned ? Number($('power').value) / 100 : (ui.frame ? ui.frame.controls.power : 0);
}

let gamepadPower = null;
function pollInputs(dt) {
  const pads = navigator.getGamepads ? [...navigator.getGamepads()].filter(Boolean) : [];
  const dz = (v) => (Math.abs(v) < 0.06 ? 0 : v);
  if (pads.length && pads[0].axes.length >= 2) {
    const a = pads[0].axes;
    // Stick forward (axis 1 negative) pushes the nose down: a positive elevator (Table D.4 signs).
    ui.stick.elevator = -dz(a[1]);
    ui.stick.aileron = dz(a[0]);
    ui.stick.rudder = a.length > 2 ? -dz(a[2]) : 0;
    if (a.length > 3) {
      const p = (1 - a[3]) / 2;
      if (gamepadPower === null || Math.abs(p - gamepadPower) > 0.01) {
        if (gamepadPower !== null) setThrottle(p);
        gamepadPower = p;
      }
    }
  } else {
    for (const axis of ['elevator', 'aileron', 'rudder']) {
      let dir = 0;
      for (const k of ui.keys) if (STICK_KEYS[k][0] === axis) dir += STICK_KEYS[k][1];
      const s = ui.stick[axis];
      if (dir) ui.stick[axis] = Math.min(1, Math.max(-1, s + dir * STICK_RATE * dt));
      else ui.stick[axis] = Math.sign(s) * Math.max(0, Math.abs(s) - CENTRE_RATE * dt);
    }
  }
  const out = {};
  let changed = false;
  for (const axis of ['elevator', 'aileron', 'rudder']) {
    out[axis] = ui.stick[axis] * AUTHORITY[axis];
    if (Math.abs(out[axis] - ui.sent[axis]) > 1e-4) changed = true;
  }
  if (changed) {
    ui.sent = out;
    send({ type: 'input', ...out });
  }
}

// ---- replay ------------------------------------------------------------------------------
function setMode(mode) {
  ui.mode = mode;
  $('mode-live').setAttribute('aria-selected', mode === 'live');
  $('mode-replay').setAttribute('aria-selected', mode === 'replay');
  $('live-controls').hidden = mode !== 'live';
  $('autopilot').hidden = mode !== 'live';
  $('environment').hidden = mode !== 'live';
  $('replay-controls').hidden = mode !== 'replay';
  $('power').disabled = mode !== 'live';
  send({ type: 'pause', paused: paused || mode !== 'live' });
}
$('mode-live').addEventListener('click', () => setMode('live'));
$('mode-replay').addEventListener('click', () => setMode('replay'));

function loadHistory(text, source) {
  try {
    const h = parseHistory(text, source);
    ui.history = h;
    ui.replayT = h.t0;
    const s = $('replay-time');
    s.min = h.t0;
    s.max = h.t1;
    s.value = h.t0;
    $('replay-msg').textContent = '';
    status(`replay: ${source}, ${h.length} records, ${h.t0.toFixed(2)} to ${h.t1.toFixed(2)} s`);
  } catch (e) {
    $('replay-msg').textContent = e.message;
  }
}
async function loadFlight(name) {
  try {
    const r = await fetch(`flights/${name}.csv`);
    if (!r.ok) throw new Error(`flights/${name}.csv: ${r.status} ${r.statusText}`);
    loadHistory(await r.text(), `${name}.csv`);
  } catch (e) {
    $('replay-msg').textContent = e.message;
  }
}
function readFile(file) {
  if (!file) return;
  const rd = new FileReader();
  rd.onload = () => loadHistory(rd.result, file.name);
  rd.onerror = () => { $('replay-msg').textContent = `${file.name}: could not be read`; };
  rd.readAsText(file);
}
$('load-flight').addEventListener('click', () => loadFlight($('flight').value));
$('file').addEventListener('change', (e) => readFile(e.target.files[0]));
// The files of a drop: a dropped folder's own files (one level: a craft folder is flat), else
// the files dropped.
async function droppedFiles(dt) {
  const entries = [...(dt.items || [])].map((i) => (i.webkitGetAsEntry ? i.webkitGetAsEntry() : null));
  const dir = entries.find((en) => en && en.isDirectory);
  if (!dir) return [...dt.files];
  const reader = dir.createReader();
  const all = [];
  for (;;) {
    const batch = await new Promise((ok, fail) => reader.readEntries(ok, fail));
    if (!batch.length) break;
    all.push(...batch.filter((en) => en.isFile));
  }
  return Promise.all(all.map((en) => new Promise((ok, fail) => en.file(ok, fail))));
}
const drop = $('drop');
for (const t of [drop, $('view')]) {
  t.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  t.addEventListener('dragleave', () => drop.classList.remove('over'));
  t.addEventListener('drop', async (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    // A craft folder (the folder itself, or its craft.ini with the files it names) flies; a CSV
    // time history is replayed.
    const files = await droppedFiles(e.dataTransfer);
    if (files.some((f) => f.name === 'craft.ini')) {
      loadCraftFiles(files);
      return;
    }
    if (ui.mode !== 'replay') setMode('replay');
    readFile(files[0]);
  });
}
$('replay-time').addEventListener('input', () => { ui.replayT = Number($('replay-time').value); });
$('replay-play').addEventListener('click', () => {
  ui.replayPlaying = !ui.replayPlaying;
  if (ui.replayPlaying && ui.history && ui.replayT >= ui.history.t1) ui.replayT = ui.history.t0;
  $('replay-play').textContent = ui.replayPlaying ? 'Pause' : 'Play';
});
for (const name of ['takeoff', 'cruise', 'turn', 'landing']) {
  const opt = document.createElement('option');
  opt.value = name;
  opt.textContent = name;
  $('flight').appendChild(opt);
}

// ---- the view: 3-D where the browser can, 2-D otherwise ---------------------------------------
// Whether this browser gives a WebGL context, and if not why (its own words, from the
// webglcontextcreationerror event, where it gives any).
function probeWebGL() {
  const c = document.createElement('canvas');
  let why = '';
  c.addEventListener('webglcontextcreationerror', (e) => { why = e.statusMessage || why; }, false);
  let gl = null;
  try {
    gl = c.getContext('webgl2') || c.getContext('webgl');
  } catch (e) {
    why = e.message;
  }
  if (gl) {
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return { ok: true };
  }
  // The browser's own words, on one line ("* a\n* b" lists become "a; b").
  why = why.replace(/\s*\n\s*\*?\s*|\s+\*\s+/g, '; ').replace(/:\s*;\s*/g, ': ').replace(/\s+/g, ' ').trim();
  return { ok: false, why: why || 'this browser gives no WebGL context (it is switched off, or there is no 3-D graphics here)' };
}

async function startView() {
  let why = null;
  if (params.get('view') === '2d') why = 'asked for by the link (view=2d)';
  else {
    const p = probeWebGL();
    if (!p.ok) why = p.why;
  }
  if (!why) {
    try {
      const { StationScene } = await import('./scene.mjs');
      scene = new StationScene($('scene'));
      ui.view = '3d';
    } catch (e) {
      why = `the 3-D view could not start (${e.message})`;
      scene = null;
    }
  }
  if (why) {
    ui.view = '2d';
    ui.viewOff = why;
    $('scene').hidden = true;
    $('flat').hidden = false;
    flat = new FlatView($('flat'), why);
    $('view-note').hidden = true;
    status(`3-D view off: ${why}`);
  } else {
    startSea();
  }
}

// The sea's own thread, for the 3-D view only: the same scenario, the library's sea on a grid.
function startSea() {
  try {
    seaWorker = new Worker(new URL('./sea.worker.mjs', import.meta.url), { type: 'module' });
  } catch {
    seaWorker = null;
    return;
  }
  seaWorker.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'sea') {
      ui.sea = { calm: m.calm, name: m.name, crest: m.crest };
      ui.seaAsked = false;
    } else if (m.type === 'grid') {
      ui.seaAsked = false;
      if (ui.sea && !ui.sea.calm) {
        ui.seaGrid = { cx: m.cx, cy: m.cy, heights: m.heights, t: m.t };
        ui.seaMs = m.ms;
        ui.seaGrids++;
        if (scene) scene.water.setGrid(ui.seaGrid);
      }
    } else if (m.type === 'error') {
      $('env-msg').textContent = `the sea is not drawn: ${m.message}`;
    }
  };
  seaWorker.onerror = (e) => { $('env-msg').textContent = `the sea is not drawn: ${e.message || 'its thread failed'}`; };
  if (ui.start) seaWorker.postMessage({ type: 'reset', ...ui.start });
}

// Asks the sea thread for the surface at the frame's time around the craft, one request at a time.
function askSea(rec) {
  if (!seaWorker || !ui.sea || ui.sea.calm || ui.seaAsked) return;
  ui.seaAsked = true;
  seaWorker.postMessage({ type: 'sample', t: rec.time, x: rec['pos_ned.x'], y: rec['pos_ned.y'] });
}

// The craft flown: its name in the header, its parts in the 3-D view, its cockpit's eye.
function showCraft(c) {
  ui.craft = { name: c.name, title: c.title };
  $('craft-name').textContent = c.title ? c.title.split(',')[0] : c.name;
  $('craft-name').title = c.title;
  document.title = `libwise station: ${c.name} live`;
  if (c.parts) {
    if (scene) scene.setCraft(c);
    setCockpit(c.cockpit);
  }
}

// A craft new to the page offers its own cruise ([craft] cruise_speed and cruise_height) to trim
// at and to hold: the Petrel's 35 m/s and 0.6 m, the WiSE-8's 40 and 1.7. A start trimmed by the
// link keeps the link's numbers, a hold that is on its target; a scenario that starts in the air
// offers its own start after this (offerTrim).
function offerCruise(c) {
  const cruise = c.cruise;
  if (!cruise || !(cruise.speed > 0) || ui.cruiseFor === c.name) return;
  ui.cruiseFor = c.name;
  if (!(ui.start && ui.start.trim)) {
    $('trim-speed').value = Number(cruise.speed.toFixed(1));
    $('trim-height').value = Number(cruise.height.toFixed(2));
  }
  if (!$('hold-airspeed').checked) $('target-airspeed').value = Number(cruise.speed.toFixed(1));
  if (!$('hold-height').checked) $('target-height').value = Number(cruise.height.toFixed(2));
}

// ---- worker messages ---------------------------------------------------------------------
function addEvent(text) {
  ui.events.push(text);
  const li = document.createElement('li');
  li.textContent = text;
  $('events').appendChild(li);
  while ($('events').children.length > 6) $('events').firstChild.remove();
}

// The start the link asks for.
function startFromParams() {
  const set = [];
  if (params.get('craft')) {
    $('craft').value = params.get('craft');
    set.push(`craft.craft=${params.get('craft')}`);
  }
  if (params.get('sea')) {
    const [kind, h, T, toward] = params.get('sea').split(',');
    set.push(`sea.kind=${kind}`);
    if (h !== undefined) set.push(`sea.height=${h}`);
    if (T !== undefined) set.push(`sea.period=${T}`);
    if (toward !== undefined) set.push(`sea.direction=${toward}`);
  }
  if (params.get('wind')) {
    const [speed, from] = params.get('wind').split(',');
    set.push(`wind.speed=${speed}`);
    if (from !== undefined) set.push(`wind.from=${from}`);
  }
  showEnvironment(set);
  const trim = params.get('trim');
  if (trim) {
    const [v, h] = trim.split(',').map(Number);
    $('trim-speed').value = v;
    $('trim-height').value = h;
    return { trim: { speed: v, height: h }, set };
  }
  const name = params.get('scenario') || 'cruise';
  $('scenario').value = name;
  return { scenario: name, set, schedule: params.get('schedule') !== 'off' };
}

if (worker) {
  worker.onmessage = async (ev) => {
    const m = ev.data;
    if (m.type === 'ready') {
      ui.ready = true;
      $('version').textContent = m.version;
      for (const c of m.crafts) {
        const opt = document.createElement('option');
        opt.value = c;
        opt.textContent = c;
        $('craft').appendChild(opt);
      }
      for (const s of m.scenarios) {
        const opt = document.createElement('option');
        opt.value = s.name;
        opt.textContent = s.name;
        opt.title = s.title;
        $('scenario').appendChild(opt);
      }
      const start = startFromParams();
      await startView();
      reset(start);
      if (params.get('warp')) {
        $('warp').value = params.get('warp');
        send({ type: 'warp', factor: Number(params.get('warp')) });
      }
      if (params.get('pause')) send({ type: 'pauseAt', t: Number(params.get('pause')) });
      if (params.get('replay')) {
        setMode('replay');
        $('flight').value = params.get('replay');
        loadFlight(params.get('replay'));
      }
      requestAnimationFrame(render);
    } else if (m.type === 'reset') {
      status(`live: ${m.title}${ui.viewOff ? `  (3-D view off: ${ui.viewOff})` : ''}`);
      showCraft(m.craft);
      showHolds(m.holds);
      showSchedule(m.schedule);
      showEnvironment(m.set);
      // a scenario that names its own shipped craft (the Petrel's) shows it in the menu
      if (!(m.set || []).some((x) => x.startsWith('craft.')) && [...$('craft').options].some((o) => o.value === m.craft.name)) {
        $('craft').value = m.craft.name;
      }
      ui.craftValue = $('craft').value;
      offerCruise(m.craft);
      ui.liveSea = m.sea;
      ui.resetting = false;
    } else if (m.type === 'holds') {
      showHolds(m.holds);
    } else if (m.type === 'craft-folder') {
      const opt = document.createElement('option');
      opt.value = m.path;
      opt.textContent = `${m.dir} (loaded)`;
      $('craft').appendChild(opt);
      $('craft').value = m.path;
      reset({ ...(ui.start || { scenario: $('scenario').value }), set: environmentSet() });
    } else if (m.type === 'paused') {
      paused = true;
      $('pause').textContent = 'Run';
    } else if (m.type === 'schedule') {
      $('schedule-on').checked = m.on;
      $('schedule-box').classList.toggle('off', !m.on);
    } else if (m.type === 'frame') {
      if (ui.resetting) return;
      const prev = ui.frame;
      ui.frame = m;
      // A scenario that starts in the air offers its own speed and height to trim at (the
      // Petrel's cruise 35 m/s and 0.6 m, not the WiSE-8's 40 and 1.7); one from rest leaves them.
      if (ui.offerTrim) {
        ui.offerTrim = false;
        if (m.rec.height > 0.05 && m.rec.airspeed > 5) {
          $('trim-speed').value = Number(m.rec.airspeed.toFixed(1));
          $('trim-height').value = Number(m.rec.height.toFixed(2));
        }
      }
      for (const e of m.events) {
        addEvent(`${e.name} at ${e.time.toFixed(2)} s, ${e.x.toFixed(0)} m, V ${e.V.toFixed(1)} m/s`);
        // A hard hit on the water throws a splash (its size from the sink rate, m/s).
        if (e.name === 'water contact' || e.name === 'touchdown') ui.splash = Math.max(ui.splash, Math.max(0, -m.rec.vertical_speed_fpm * 0.00508));
      }
      if (m.warning) {
        $('banner-text').textContent = m.warning;
        $('banner-reset').hidden = false;
        $('banner').hidden = false;
        if (prev && !prev.stopped && /water|tip/.test(m.warning)) ui.splash = Math.max(ui.splash, 4);
      }
      if (!ui.throttleOwned && document.activeElement !== $('power')) {
        $('power').value = Math.round(m.controls.power * 100);
        $('power-value').textContent = `${Math.round(m.controls.power * 100)} %`;
      }
      showLoops(m.loops);
      askSea(m.rec);
      if (scene) scene.water.lay(waterOf(m));
    } else if (m.type === 'error') {
      ui.resetting = false;
      if (m.fatal) { fail(m.message.replace(/^the simulation could not start: /, 'the simulation did not load: ')); return; }
      status(m.message);
      if (m.reset) {
        $(/craft|\.ini|\.obj|\.csv/.test(m.message) ? 'craft-msg' : 'env-msg').textContent = m.message;
        if (ui.craftValue !== undefined) $('craft').value = ui.craftValue; // the craft still flown
      }
      $('banner-text').textContent = m.message;
      $('banner-reset').hidden = false;
      $('banner').hidden = false;
    }
  };
  worker.onerror = (e) => {
    e.preventDefault?.();
    fail(`the simulation thread failed: ${e.message || 'its script could not be loaded or run (js/sim.worker.mjs, js/libwise.mjs)'}`);
  };
}

// ---- drawing -----------------------------------------------------------------------------
function fromRecord(r) {
  return {
    pos: { x: r['pos_ned.x'], y: r['pos_ned.y'], z: r['pos_ned.z'] },
    euler: { phi: r['euler.phi'], theta: r['euler.theta'], psi: r['euler.psi'] },
    controls: { elevator: r['controls.elevator'], aileron: r['controls.aileron'], rudder: r['controls.rudder'], power: r['controls.power'] },
    sig: { airspeedKt: r.airspeed_kt, vsFpm: r.vertical_speed_fpm, headingDeg: r.heading_deg, bankDeg: r.bank_deg,
      pitchDeg: r['euler.theta'] / DEG, turnRateDps: r.turn_rate_dps, sideslipDeg: r.sideslip_deg, heightM: r.height },
    strip: { V: r.airspeed, H: r.height, alpha: r.alpha / DEG, gamma: r.gamma / DEG, t: r.time },
    wave: r.wave,
  };
}
function fromCsv(s) {
  return {
    pos: { x: s['x [m]'], y: s['y [m]'], z: s['z [m]'] },
    euler: { phi: s['phi [deg]'] * DEG, theta: s['theta [deg]'] * DEG, psi: s['psi [deg]'] * DEG },
    controls: { elevator: s['elevator [deg]'] * DEG, aileron: s['aileron [deg]'] * DEG, rudder: s['rudder [deg]'] * DEG,
      power: s['power [fraction]'] },
    sig: { airspeedKt: s['airspeed [kt]'], vsFpm: s['vertical speed [ft/min]'], headingDeg: s['heading [deg]'],
      bankDeg: s['bank [deg]'], pitchDeg: s['theta [deg]'], turnRateDps: s['turn rate [deg/s]'], sideslipDeg: s['sideslip [deg]'],
      heightM: s['H [m]'] },
    strip: { V: s['V [m/s]'], H: s['H [m]'], alpha: s['alpha [deg]'], gamma: s['gamma [deg]'], t: s['time [s]'] },
    wave: s['wave [m]'] ?? 0,
  };
}

const fmt = (v, k) => (Number.isFinite(v) ? (Object.is(Number(v.toFixed(k)), -0) ? 0 : v).toFixed(k) : '–');
let last = performance.now();
function render(now) {
  // The wall time since the last frame: the stick's rates take it within 0.1 s; the replay the
  // whole of it (within 1 s, for a tab that slept), so that a slow frame rate never slows it.
  const wall = Math.max(0, (now - last) / 1000);
  const dt = Math.min(0.1, wall);
  last = now;
  ui.frames.push(now);
  while (ui.frames.length && ui.frames[0] < now - 2000) ui.frames.shift();
  let view = null;
  let water = null;
  let simDt = 0;
  if (ui.mode === 'live') {
    pollInputs(dt);
    if (ui.frame) {
      const f = ui.frame;
      view = fromRecord(f.rec);
      if (!f.paused && !f.stopped) {
        // How far the drawn state is behind the clock: the worker's lag plus the message's age,
        // both on the epoch clock (the worker's performance.now() has another origin).
        ui.displayLag = Math.max(0, f.lag) / f.warp + (performance.timeOrigin + now - f.wall) / 1000;
      }
      simDt = ui.lastSimT === null ? 0 : Math.max(0, f.rec.time - ui.lastSimT);
      ui.lastSimT = f.rec.time;
      water = { ...waterOf(f), splash: ui.splash };
      ui.splash = 0;
      status(`live ${f.paused ? '(paused) ' : ''}${f.warp}×  t ${fmt(f.rec.time, 2)} s  lag ${fmt(Math.max(0, f.lag / f.warp) * 1000, 1)} ms` +
        `${f.stopped ? '  stopped' : ''}${ui.viewOff ? '  · 3-D view off' : ''}`);
    }
  } else if (ui.history) {
    if (ui.replayPlaying) {
      ui.replayT = Math.min(ui.history.t1, ui.replayT + Math.min(1, wall) * Number($('replay-speed').value));
      if (ui.replayT >= ui.history.t1) {
        ui.replayPlaying = false;
        $('replay-play').textContent = 'Play';
      }
      $('replay-time').value = ui.replayT;
    }
    view = fromCsv(sampleAt(ui.history, ui.replayT));
    $('replay-clock').textContent = `${fmt(ui.replayT, 2)} s`;
  }
  if (view) {
    const quat = eulerToQuat(view.euler.phi, view.euler.theta, view.euler.psi);
    if (scene) {
      scene.update({ pos: view.pos, quat, psi: view.euler.psi, controls: view.controls, water: ui.mode === 'live' ? { ...water, dt: simDt } : null,
        dt: ui.mode === 'live' ? dt * (ui.frame && !ui.frame.paused ? ui.frame.warp : 0) : dt }, ui.observer);
    } else if (flat) {
      flat.update({ t: view.strip.t, pos: view.pos, psi: view.euler.psi, theta: view.euler.theta, H: view.strip.H, wave: view.wave });
    }
    panel.update(view.sig);
    $('strip-V').textContent = `${fmt(view.strip.V, 2)} m/s`;
    $('strip-H').textContent = `${fmt(view.strip.H, 3)} m`;
    $('strip-alpha').textContent = `${fmt(view.strip.alpha, 2)}°`;
    $('strip-gamma').textContent = `${fmt(view.strip.gamma, 2)}°`;
    $('strip-time').textContent = `${fmt(view.strip.t, 2)} s`;
    if (ui.mode === 'replay') {
      $('power').value = Math.round(view.controls.power * 100);
      $('power-value').textContent = `${Math.round(view.controls.power * 100)} %`;
    }
  }
  requestAnimationFrame(render);
}

// What the water needs of a frame: where the hull is, how it moves, what of it is wet.
function waterOf(f) {
  const r = f.rec;
  const quat = eulerToQuat(r['euler.phi'], r['euler.theta'], r['euler.psi']);
  const vb = { x: r['vel_body.x'], y: r['vel_body.y'], z: r['vel_body.z'] };
  return { t: r.time, pos: { x: r['pos_ned.x'], y: r['pos_ned.y'], z: r['pos_ned.z'] }, quat, psi: r['euler.psi'],
    velNed: bodyVelToNed(quat, vb), wet: f.wet, beam: f.beam, speed: r.water_speed };
}

function bodyVelToNed(q, v) {
  const { q0, q1, q2, q3 } = q;
  return {
    x: (q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3) * v.x + 2 * (q1 * q2 - q0 * q3) * v.y + 2 * (q1 * q3 + q0 * q2) * v.z,
    y: 2 * (q1 * q2 + q0 * q3) * v.x + (q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3) * v.y + 2 * (q2 * q3 - q0 * q1) * v.z,
  };
}

// A coarse grey picture (48 x 27) of what the view canvas shows: for the tests' checks.
function viewSignature() {
  const src = scene ? $('scene') : $('flat');
  const c = document.createElement('canvas');
  c.width = 48;
  c.height = 27;
  const g = c.getContext('2d');
  g.drawImage(src, 0, 0, 48, 27);
  const d = g.getImageData(0, 0, 48, 27).data;
  const out = [];
  for (let i = 0; i < d.length; i += 4) out.push(Math.round((d[i] + d[i + 1] + d[i + 2]) / 3));
  return out;
}

// For people and tests that look from outside: what the station shows now.
window.station = {
  get mode() { return ui.mode; },
  get observer() { return ui.observer.id; },
  get frame() { return ui.frame; },
  get events() { return [...ui.events]; },
  get history() { return ui.history ? { t0: ui.history.t0, t1: ui.history.t1, length: ui.history.length } : null; },
  get view() { return ui.view; },
  get craft() { return ui.craft ? { ...ui.craft, parts: scene ? [...scene.partNames] : null } : null; },
  get viewOff() { return ui.viewOff; },
  get failed() { return ui.failed; },
  get sea() { return ui.sea ? { ...ui.sea, grids: ui.seaGrids, ms: ui.seaMs, grid: ui.seaGrid } : null; },
  get water() { return scene ? { ...scene.water.counts, heightAt: (x, y) => scene.water.heightAt(x, y) } : null; },
  fps() { return ui.frames.length > 1 ? (ui.frames.length - 1) / ((ui.frames[ui.frames.length - 1] - ui.frames[0]) / 1000) : 0; },
  lag() { return ui.frame ? { worker: ui.frame.worstLag, display: ui.displayLag, resyncs: ui.frame.resyncs } : null; },
  setReplayTime(t) { ui.replayT = t; $('replay-time').value = t; },
  loadHistoryText(text, name) { loadHistory(text, name); },
  viewSignature,
};

// report=PATH: once a second, what the page shows goes to PATH on the page's own server as JSON
// (the view as a PNG once it has drawn), for a test whose browser no driver reaches.
const errors = [];
window.addEventListener('error', (e) => errors.push(e.message));
window.addEventListener('unhandledrejection', (e) => errors.push(String(e.reason && e.reason.message || e.reason)));
if (params.get('report')) {
  const path = params.get('report');
  let shots = 0;
  setInterval(() => {
    const f = ui.frame;
    const q = (sel) => document.querySelector(sel);
    const body = {
      ua: navigator.userAgent, now: performance.now(), failed: ui.failed, view: ui.view, viewOff: ui.viewOff, fps: window.station.fps(), errors,
      status: $('status').textContent, lag: window.station.lag(),
      frame: f ? { t: f.rec.time, V: f.rec.airspeed, H: f.rec.height, heading: f.rec.heading_deg, warning: f.warning,
        lag: f.lag, wall: f.wall, resyncs: f.resyncs, warp: f.warp } : null,
      shown: { asi: q('#asi').dataset.value, hsi: q('#hsi').dataset.value, alt: q('#altimeter').dataset.value, strip: $('strip-V').textContent },
      signature: ui.view ? viewSignature() : null,
    };
    if (ui.view && f && f.rec.time > 2 && shots < 1) {
      shots++;
      body.png = (scene ? $('scene') : $('flat')).toDataURL('image/png');
    }
    fetch(path, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) }).catch(() => {});
  }, 1000);
}
