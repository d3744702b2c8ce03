// The station page: the simulation worker, the 3-D view, the cockpit panel, the pilot's inputs,
// the autopilot and the replay of recorded runs.
//
// URL parameters (for links and for the tests): scenario=NAME or trim=V,H for the live start,
// replay=NAME to open a shipped flight's replay, observer=ID, warp=FACTOR.
import { StationScene } from './scene.mjs';
import { createPanel } from './instruments.mjs';
import { OBSERVERS, eulerToQuat } from './frames.mjs';
import { parseHistory, sampleAt } from './csv.mjs';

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
};

const worker = new Worker(new URL('./sim.worker.mjs', import.meta.url), { type: 'module' });
let scene = null;
const panel = createPanel($('panel'));

function send(msg) { worker.postMessage(msg); }

function status(text) { $('status').textContent = text; }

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
function showHolds(holds) {
  for (const [k, { scale }] of Object.entries(HOLDS)) {
    const on = holds[k] !== undefined;
    $(`hold-${k}`).checked = on;
    if (on) $(`target-${k}`).value = +(holds[k] / scale).toFixed(k === 'height' ? 2 : 1);
  }
}
for (const k of Object.keys(HOLDS)) {
  $(`hold-${k}`).addEventListener('change', sendHolds);
  $(`target-${k}`).addEventListener('change', () => { if ($(`hold-${k}`).checked) sendHolds(); });
}

function reset(start) {
  ui.start = start;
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
  send({ type: 'reset', ...start });
}
$('reset').addEventListener('click', () => reset({ scenario: $('scenario').value }));
$('banner-reset').addEventListener('click', () => reset(ui.start));
$('trim-form').addEventListener('submit', (e) => {
  e.preventDefault();
  reset({ trim: { speed: Number($('trim-speed').value), height: Number($('trim-height').value) } });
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
const drop = $('drop');
for (const t of [drop, $('view')]) {
  t.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  t.addEventListener('dragleave', () => drop.classList.remove('over'));
  t.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    if (ui.mode !== 'replay') setMode('replay');
    readFile(e.dataTransfer.files[0]);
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

// ---- worker messages ---------------------------------------------------------------------
function addEvent(text) {
  ui.events.push(text);
  const li = document.createElement('li');
  li.textContent = text;
  $('events').appendChild(li);
  while ($('events').children.length > 6) $('events').firstChild.remove();
}

worker.onmessage = (ev) => {
  const m = ev.data;
  if (m.type === 'ready') {
    $('version').textContent = m.version;
    scene = new StationScene($('scene'), m.hull);
    for (const s of m.scenarios) {
      const opt = document.createElement('option');
      opt.value = s.name;
      opt.textContent = s.name;
      opt.title = s.title;
      $('scenario').appendChild(opt);
    }
    const trim = params.get('trim');
    if (trim) {
      const [v, h] = trim.split(',').map(Number);
      $('trim-speed').value = v;
      $('trim-height').value = h;
      reset({ trim: { speed: v, height: h } });
    } else {
      const name = params.get('scenario') || 'cruise';
      $('scenario').value = name;
      reset({ scenario: name });
    }
    if (params.get('warp')) {
      $('warp').value = params.get('warp');
      send({ type: 'warp', factor: Number(params.get('warp')) });
    }
    if (params.get('replay')) {
      setMode('replay');
      $('flight').value = params.get('replay');
      loadFlight(params.get('replay'));
    }
    requestAnimationFrame(render);
  } else if (m.type === 'reset') {
    status(`live: ${m.title}`);
    showHolds(m.holds);
    ui.resetting = false;
  } else if (m.type === 'holds') {
    showHolds(m.holds);
  } else if (m.type === 'frame') {
    if (ui.resetting) return;
    ui.frame = m;
    for (const e of m.events) addEvent(`${e.name} at ${e.time.toFixed(2)} s, ${e.x.toFixed(0)} m, V ${e.V.toFixed(1)} m/s`);
    if (m.warning) {
      $('banner-text').textContent = m.warning;
      $('banner').hidden = false;
    }
    if (!ui.throttleOwned && document.activeElement !== $('power')) {
      $('power').value = Math.round(m.controls.power * 100);
      $('power-value').textContent = `${Math.round(m.controls.power * 100)} %`;
    }
  } else if (m.type === 'error') {
    ui.resetting = false;
    status(m.message);
    $('banner-text').textContent = m.message;
    $('banner').hidden = false;
  }
};
worker.onerror = (e) => status(`the simulation thread failed: ${e.message}`);

// ---- drawing -----------------------------------------------------------------------------
function fromRecord(r) {
  return {
    pos: { x: r['pos_ned.x'], y: r['pos_ned.y'], z: r['pos_ned.z'] },
    euler: { phi: r['euler.phi'], theta: r['euler.theta'], psi: r['euler.psi'] },
    controls: { elevator: r['controls.elevator'], aileron: r['controls.aileron'], rudder: r['controls.rudder'], power: r['controls.power'] },
    sig: { airspeedKt: r.airspeed_kt, vsFpm: r.vertical_speed_fpm, headingDeg: r.heading_deg, bankDeg: r.bank_deg,
      pitchDeg: r['euler.theta'] / DEG, turnRateDps: r.turn_rate_dps, sideslipDeg: r.sideslip_deg, heightM: r.height },
    strip: { V: r.airspeed, H: r.height, alpha: r.alpha / DEG, gamma: r.gamma / DEG, t: r.time },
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
  };
}

const fmt = (v, k) => (Number.isFinite(v) ? (Object.is(Number(v.toFixed(k)), -0) ? 0 : v).toFixed(k) : '–');
let last = performance.now();
function render(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  ui.frames.push(now);
  while (ui.frames.length && ui.frames[0] < now - 2000) ui.frames.shift();
  let view = null;
  if (ui.mode === 'live') {
    pollInputs(dt);
    if (ui.frame) {
      view = fromRecord(ui.frame.rec);
      if (!ui.frame.paused && !ui.frame.stopped) {
        // How far the drawn state is behind the clock: the worker's lag plus the message's age.
        ui.displayLag = ui.frame.lag / ui.frame.warp + (performance.timeOrigin + now - (performance.timeOrigin + ui.frame.wall)) / 1000;
      }
      const f = ui.frame;
      status(`live ${f.paused ? '(paused) ' : ''}${f.warp}×  t ${fmt(f.rec.time, 2)} s  lag ${fmt(Math.max(0, f.lag / f.warp) * 1000, 1)} ms` +
        `${f.stopped ? '  stopped' : ''}`);
    }
  } else if (ui.history) {
    if (ui.replayPlaying) {
      ui.replayT = Math.min(ui.history.t1, ui.replayT + dt * Number($('replay-speed').value));
      if (ui.replayT >= ui.history.t1) {
        ui.replayPlaying = false;
        $('replay-play').textContent = 'Play';
      }
      $('replay-time').value = ui.replayT;
    }
    view = fromCsv(sampleAt(ui.history, ui.replayT));
    $('replay-clock').textContent = `${fmt(ui.replayT, 2)} s`;
  }
  if (view && scene) {
    scene.update({ pos: view.pos, quat: eulerToQuat(view.euler.phi, view.euler.theta, view.euler.psi), psi: view.euler.psi,
      controls: view.controls, dt: ui.mode === 'live' ? dt * (ui.frame && !ui.frame.paused ? ui.frame.warp : 0) : dt },
    ui.observer);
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

// For people and tests that look from outside: what the station shows now.
window.station = {
  get mode() { return ui.mode; },
  get observer() { return ui.observer.id; },
  get frame() { return ui.frame; },
  get events() { return [...ui.events]; },
  get history() { return ui.history ? { t0: ui.history.t0, t1: ui.history.t1, length: ui.history.length } : null; },
  fps() { return ui.frames.length > 1 ? (ui.frames.length - 1) / ((ui.frames[ui.frames.length - 1] - ui.frames[0]) / 1000) : 0; },
  lag() { return ui.frame ? { worker: ui.frame.worstLag, display: ui.displayLag, resyncs: ui.frame.resyncs } : null; },
  setReplayTime(t) { ui.replayT = t; $('replay-time').value = t; },
  loadHistoryText(text, name) { loadHistory(text, name); },
};
