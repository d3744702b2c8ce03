// The station in a real browser (Debian's Chromium, headless): it loads clean, draws, flies in
// real time, answers the pilot's keys and the autopilot, and replays a recorded run with the
// instruments reading the file. Skipped, saying so, where Chromium is not installed.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { haveChromium, CHROMIUM, startStation, viewSignature, saveShot, spread } from './browser.mjs';
import { webDir, root } from './load.mjs';

const skip = haveChromium ? false : `no Chromium at ${CHROMIUM}: the browser tests are skipped (apt-get install chromium)`;
if (skip) console.log(`station: ${skip}`);
let st = null;
test.before(async () => { if (!skip) st = await startStation(); });
test.after(async () => { if (st) await st.close(); });

const frame = (page) => page.evaluate(() => {
  const f = window.station.frame;
  return { now: performance.now(), t: f.rec.time, V: f.rec.airspeed, H: f.rec.height, heading: f.rec.heading_deg,
    power: f.controls.power, bank: f.rec.bank_deg, beta: f.rec.sideslip_deg, warning: f.warning,
    lag: f.lag, wall: f.wall, resyncs: f.resyncs, warp: f.warp };
});
// Real time, judged without timing the machine: between two frames the worker's clock (wall, s)
// and the simulation (t plus how far behind its target it was, lag) must advance together, times
// the warp. A loaded machine makes lag grow, never this identity fail; a resync (the worker more
// than 0.5 s behind) re-anchors the clock, and then only the advance is checked.
function assertPaced(a, b, warp) {
  assert.ok(b.t > a.t, `the flight advanced: ${a.t} to ${b.t} s`);
  if (a.resyncs !== b.resyncs || a.lag > 0.5 * warp) {
    console.log(`station: the worker resynced between the frames (${a.resyncs} to ${b.resyncs}): a loaded machine`);
    return;
  }
  const sim = (b.t + b.lag) - (a.t + a.lag), clock = ((b.wall - a.wall) / 1000) * warp;
  assert.ok(Math.abs(sim - clock) < 1e-6, `the simulation's target moved ${sim} s while the clock moved ${clock} s`);
  console.log(`station: ${(b.t - a.t).toFixed(3)} s flown in ${((b.wall - a.wall) / 1000).toFixed(3)} s of the worker's clock at ${warp}x`);
}
// Opens a page, runs fn on it and closes it whatever happens (a page left open would slow the
// tests after it).
async function withPage(query, viewport, fn, opts) {
  const { page, errors } = await st.open(query, viewport, opts);
  try {
    return await fn(page, errors);
  } finally {
    await page.close().catch(() => {});
  }
}
// Waits for the flight to pause itself (pause=T in the query) and the page to show it paused.
const waitPaused = (page) => page.waitForFunction(() => window.station.frame && window.station.frame.paused, null,
  { timeout: 180000, polling: 100 });
const waitSim = (page, t) => page.waitForFunction((tt) => window.station.frame && window.station.frame.rec.time >= tt, t,
  { timeout: 120000, polling: 50 });

test('loads with no console error; the view is drawn and changes with the observer', { skip }, async () => {
  const { page, errors } = await st.open('?scenario=cruise&observer=right-front');
  await waitSim(page, 1);
  const a = await viewSignature(page);
  const mean = a.reduce((s, v) => s + v, 0) / a.length;
  const spread = Math.sqrt(a.reduce((s, v) => s + (v - mean) ** 2, 0) / a.length);
  assert.ok(spread > 10, `the 3-D view is blank (grey spread ${spread.toFixed(1)})`);
  await page.keyboard.press('5'); // the observer behind
  assert.equal(await page.evaluate(() => window.station.observer), 'behind');
  await page.waitForTimeout(300);
  const b = await viewSignature(page);
  const diff = a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
  assert.ok(diff > 5, `switching the observer left the picture as it was (mean difference ${diff.toFixed(1)} grey levels)`);
  await page.selectOption('#observer', 'cockpit');
  await page.waitForTimeout(300);
  const c = await viewSignature(page);
  assert.ok(c.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / c.length > 5, 'the cockpit view looks like the one behind');
  assert.deepEqual(errors, []);
  await page.close();
});

test('live from the cruise trim: real time, and the trim holds', { skip }, async () => {
  const { page, errors } = await st.open('?trim=40,1.7');
  await waitSim(page, 0.5);
  const a = await frame(page);
  await page.waitForTimeout(5000);
  const b = await frame(page);
  assertPaced(a, b, 1);
  assert.ok(Math.abs(b.V - 40) <= 0.5 && Math.abs(b.H - 1.7) <= 0.05, `V ${b.V} m/s, H ${b.H} m`);
  // The drawn state's age on one clock: the worker's lag plus the message's age, not the gap
  // between the worker's and the page's time origins.
  const lag = await page.evaluate(() => window.station.lag());
  // (one clock: a message's age is never negative; with two origins it was off by 0.6 to 1 s either way)
  assert.ok(lag.display > -0.05 && Number.isFinite(lag.display), `display lag ${lag.display} s`);
  const strip = await page.textContent('#strip-V');
  assert.match(strip, /^40\.\d\d m\/s$/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the throttle-up key raises the power, then the airspeed', { skip }, async () => {
  const { page } = await st.open('?trim=40,1.7');
  await waitSim(page, 0.5);
  const a = await frame(page);
  for (let i = 0; i < 4; i++) await page.keyboard.press('PageUp');
  await page.waitForTimeout(300);
  const b = await frame(page);
  assert.ok(b.power > a.power + 0.15, `power ${a.power} -> ${b.power}`);
  assert.equal(await page.textContent('#power-value'), `${Math.round(b.power * 100)} %`);
  await waitSim(page, b.t + 4);
  const c = await frame(page);
  assert.ok(c.V > a.V + 0.3, `V ${a.V} -> ${c.V} m/s`);
  await page.close();
});

test('bank hold at 15 deg: the heading turns at the rate of a 600 m turn', { skip }, async () => {
  // The WiSE-8 is laterally unstable (Cn_beta < 0, thesis 4.3) and sinks in a bank with its
  // elevator held, so the pilot holds the sideslip and the height beside the bank, as the shipped
  // turn does.
  const { page } = await st.open('?trim=40,1.7&warp=4');
  await waitSim(page, 0.5);
  await page.fill('#target-bank', '15');
  await page.check('#hold-sideslip');
  await page.check('#hold-height');
  await page.check('#hold-bank');
  const t0 = (await frame(page)).t;
  await waitSim(page, t0 + 15);
  const a = await frame(page);
  await waitSim(page, a.t + 15);
  const b = await frame(page);
  let dh = b.heading - a.heading;
  if (dh < 0) dh += 360;
  const rate = dh / (b.t - a.t);
  const want = ((40 / 600) * 180) / Math.PI; // V / R, deg/s
  assert.ok(Math.abs(rate / want - 1) <= 0.1, `heading rate ${rate.toFixed(3)} deg/s against ${want.toFixed(3)} (bank ${b.bank})`);
  assert.ok(Math.abs(b.bank - 15) < 1.5, `bank ${b.bank}`);
  assert.equal(b.warning, null);
  await page.close();
});

test('a cruise trimmed at a typed V and H; a gamepad flies it; a craft rolled over says so and resets', { skip }, async () => {
  const { page, errors } = await st.open('?scenario=cruise');
  // A gamepad as the Gamepad API reports one: the left stick pulled back half way.
  await page.evaluate(() => {
    window.fakePad = { id: 'test pad', connected: true, axes: [0, 0, 0, 0], buttons: [] };
    navigator.getGamepads = () => [window.fakePad];
  });
  await page.fill('#trim-speed', '35');
  await page.fill('#trim-height', '3');
  await page.click('#trim');
  await page.waitForFunction(() => window.station.frame && Math.abs(window.station.frame.rec.airspeed - 35) < 0.01 &&
    window.station.frame.rec.time > 1);
  const a = await frame(page);
  assert.ok(Math.abs(a.V - 35) < 0.05 && Math.abs(a.H - 3) < 0.05, `trimmed at V ${a.V}, H ${a.H}`);
  const e0 = await page.evaluate(() => window.station.frame.controls.elevator);
  await page.evaluate(() => { window.fakePad.axes = [0, 0.5, 0, 0]; }); // pulled back: nose up
  // The page reads the pad once a drawn frame, the worker answers with the next frame: poll.
  await page.waitForFunction((e) => window.station.frame.controls.elevator < e - 0.05, e0, { timeout: 20000, polling: 50 }).catch(() => {});
  const e1 = await page.evaluate(() => window.station.frame.controls.elevator);
  assert.ok(e1 < e0 - 0.05, `the stick pulled back moves the elevator up: ${e0} -> ${e1} rad`);
  await page.evaluate(() => { window.fakePad.axes = [1, 0, 0, 0]; }); // full right aileron: over on its back
  await page.waitForFunction(() => !document.getElementById('banner').hidden, null, { timeout: 30000 });
  assert.match(await page.textContent('#banner-text'), /in the water|wing tip|upside down|stopped/);
  await page.evaluate(() => { window.fakePad.axes = [0, 0, 0, 0]; });
  await page.click('#banner-reset');
  await page.waitForFunction(() => document.getElementById('banner').hidden);
  await waitSim(page, 1);
  const b = await frame(page);
  assert.equal(b.warning, null);
  assert.ok(Math.abs(b.V - 35) < 0.1, `after the reset V ${b.V}`);
  assert.deepEqual(errors, []);
  await page.close();
});

// The CSV's row at a time, read independently of the station's reader.
function csvRow(file, t) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const head = lines[0].split(',');
  for (const l of lines.slice(1)) {
    const v = l.split(',').map(Number);
    if (Math.abs(v[0] - t) < 1e-6) return Object.fromEntries(head.map((h, i) => [h, v[i]]));
  }
  throw new Error(`no row at ${t} s in ${file}`);
}

test('the trim fields and hold targets offer the craft\'s own cruise, and follow the craft chosen', { skip }, async () => {
  // a flight from rest offers no start of its own: what the fields show is the craft's cruise
  const { page, errors } = await st.open('?scenario=petrel-takeoff&pause=0.5');
  await page.waitForFunction(() => window.station.craft && window.station.craft.name === 'petrel', null, { timeout: 60000 });
  await page.waitForFunction(() => document.getElementById('trim-speed').value !== '');
  const fields = async () => Promise.all(['#trim-speed', '#trim-height', '#target-airspeed', '#target-height'].map((id) => page.inputValue(id)));
  assert.deepEqual(await fields(), ['35', '0.6', '35', '0.6'], 'the Petrel\'s 35 m/s at H 0.6 m');
  await page.selectOption('#craft', 'wise8');
  await page.waitForFunction(() => window.station.craft && window.station.craft.name === 'wise8', null, { timeout: 60000 });
  await page.waitForFunction(() => document.getElementById('trim-speed').value === '40', null, { timeout: 30000 });
  const [v, h, holdV, holdH] = await fields();
  assert.deepEqual([v, h], ['40', '1.7'], 'the WiSE-8\'s 40 m/s at H 1.7 m');
  // a hold that is on keeps its target (the Petrel's take-off holds its climb-out); one off offers the cruise
  const on = await page.evaluate(() => [document.getElementById('hold-airspeed').checked, document.getElementById('hold-height').checked]);
  if (!on[0]) assert.equal(holdV, '40');
  if (!on[1]) assert.equal(holdH, '1.7');
  assert.deepEqual(errors, []);
  await page.close();
});

test('replay of the take-off at t = 31 s: the instruments read the CSV', { skip }, async () => {
  const { page, errors } = await st.open('?replay=takeoff&observer=left-front');
  await page.waitForFunction(() => window.station.history, null, { timeout: 20000 });
  await page.evaluate(() => window.station.setReplayTime(31));
  await page.waitForFunction(() => document.getElementById('replay-clock').textContent === '31.00 s');
  const row = csvRow(path.join(webDir, 'flights/takeoff.csv'), 31);
  const shown = await page.evaluate(() => ({
    asi: document.querySelector('#asi').dataset.value, asiText: document.querySelector('#asi-readout').textContent,
    vsi: document.querySelector('#vsi').dataset.value, hsi: document.querySelector('#hsi').dataset.value,
    bank: document.querySelector('#horizon').dataset.bank, alt: document.querySelector('#altimeter').dataset.value,
  }));
  const within = (s, v, k, what) => assert.ok(Math.abs(Number(s) - v) <= 0.5 * 10 ** -k + 1e-9, `${what}: shows ${s}, the CSV has ${v}`);
  within(shown.asi, row['airspeed [kt]'], 1, 'airspeed');
  assert.equal(shown.asiText, `${shown.asi} kt`);
  within(shown.vsi, row['vertical speed [ft/min]'], 0, 'vertical speed');
  within(shown.hsi, row['heading [deg]'], 1, 'heading');
  within(shown.bank, row['bank [deg]'], 1, 'bank');
  within(shown.alt, row['H [m]'], 2, 'H');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a malformed CSV dropped on the page is refused clearly, and the page keeps working', { skip }, async () => {
  const { page, errors } = await st.open('?replay=takeoff');
  await page.waitForFunction(() => window.station.history);
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['time [s],x [m]\n0,1\n1,2\n'], 'broken.csv', { type: 'text/csv' }));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => document.getElementById('replay-msg').textContent !== '');
  assert.match(await page.textContent('#replay-msg'), /^broken\.csv: not a libwise time history \(no column "y \[m\]"/);
  await page.setInputFiles('#file', { name: 'garbled.csv', mimeType: 'text/csv',
    buffer: Buffer.from(`${fs.readFileSync(path.join(webDir, 'flights/cruise.csv'), 'utf8').split('\n')[0]}\n0,oops\n`) });
  await page.waitForFunction(() => /garbled/.test(document.getElementById('replay-msg').textContent));
  assert.match(await page.textContent('#replay-msg'), /garbled\.csv:2: 2 fields where the header has \d+/);
  // The take-off loaded before is still there and still plays; another flight loads.
  assert.equal((await page.evaluate(() => window.station.history)).t1, 35);
  await page.selectOption('#flight', 'cruise');
  await page.click('#load-flight');
  await page.waitForFunction(() => window.station.history && window.station.history.t1 === 40);
  assert.equal(await page.textContent('#replay-msg'), '');
  assert.deepEqual(errors, []);
  await page.close();
});

test('screenshots for people: just after lift-off from the left-front observer, the panel in the turn', { skip }, async () => {
  const { page } = await st.open('?scenario=takeoff&warp=8&observer=left-front&pause=27', { width: 1400, height: 860 });
  await waitPaused(page);
  const t = (await frame(page)).t;
  assert.ok(t >= 26.6 && t < 29, `paused at ${t} s`);
  assert.ok((await page.evaluate(() => window.station.events)).some((e) => e.startsWith('lift-off at 25.7')));
  await page.waitForTimeout(300);
  await page.screenshot({ path: saveShot('station-liftoff.png') });
  await page.close();
  const p2 = (await st.open('?scenario=turn&warp=4&observer=front&pause=15.85', { width: 1400, height: 860 })).page;
  await waitPaused(p2);
  await p2.waitForTimeout(300);
  await p2.screenshot({ path: saveShot('station-turn.png') });
  await p2.locator('#panel').screenshot({ path: saveShot('station-turn-panel.png') });
  await p2.close();
  for (const f of ['station-liftoff.png', 'station-turn.png', 'station-turn-panel.png']) assert.ok(fs.statSync(saveShot(f)).size > 20000, f);
});

test('the sea in a sea state: the library\'s waves drawn around the craft, the same surface the hull floats on', { skip }, async () => {
  const at = async (q) => withPage(q, { width: 1400, height: 860 }, async (page, errors) => {
    await waitPaused(page);
    await page.waitForFunction(() => window.station.sea && (window.station.sea.calm || window.station.sea.grids >= 1), null,
      { timeout: 120000, polling: 100 });
    await page.waitForTimeout(600);
    const sea = await page.evaluate(() => {
      const s = window.station.sea;
      const f = window.station.frame.rec;
      return { calm: s.calm, name: s.name, grids: s.grids, wave: f.wave, drawn: window.station.water.heightAt(f['pos_ned.x'], f['pos_ned.y']),
        dt: s.grid ? f.time - s.grid.t : 0, hmin: s.grid ? Math.min(...s.grid.heights) : 0, hmax: s.grid ? Math.max(...s.grid.heights) : 0 };
    });
    const sig = await viewSignature(page);
    if (!sea.calm) await page.screenshot({ path: saveShot('station-sea.png') });
    assert.deepEqual(errors, []);
    return { sea, sig };
  });
  const waves = await at('?scenario=takeoff&schedule=off&observer=right-front&sea=jonswap,1.0,5,200&pause=5');
  const s = waves.sea;
  assert.equal(s.calm, false);
  assert.equal(s.name, 'jonswap');
  assert.ok(s.hmax - s.hmin > 1.0 && s.hmax - s.hmin < 5, `crest to trough on the grid ${s.hmin}..${s.hmax} m`);
  // The hull's plane under the CG (the record's wave) against the drawn surface there: the plane
  // averages the hull's 7.9 m, and the grid may be a frame older than the record.
  assert.ok(Math.abs(s.drawn - s.wave) < 0.3, `drawn ${s.drawn} m, the hull's plane ${s.wave} m (grid ${s.dt} s old)`);
  // The same moment on calm water: the water's part of the picture is plainer.
  const calm = await at('?scenario=takeoff&schedule=off&observer=right-front&pause=5');
  assert.equal(calm.sea.calm, true);
  const a = spread(waves.sig, 16, 27);
  const b = spread(calm.sig, 16, 27);
  assert.ok(a > 1.25 * b, `the water's grey spread: ${a.toFixed(1)} in the sea state, ${b.toFixed(1)} calm`);
});

test('the wake and spray while planing, and none in the air', { skip }, async () => {
  await withPage('?scenario=takeoff&warp=4&observer=right-behind&pause=18.5', { width: 1400, height: 860 }, async (page, errors) => {
    await waitPaused(page);
    await page.waitForTimeout(600);
    const w = await page.evaluate(() => ({ ...window.station.water, wet: window.station.frame.wet, V: window.station.frame.rec.water_speed,
      t: window.station.frame.rec.time }));
    assert.ok(Math.abs(w.t - 18.5) < 0.01, `paused at ${w.t} s`);
    assert.ok(w.V > 15, `planing at ${w.V} m/s`);
    assert.ok(w.wet.wet && w.wet.area.reduce((a, b) => a + b, 0) > 0, JSON.stringify(w.wet));
    assert.ok(w.trail > 10, `${w.trail} wake points`);
    assert.ok(w.spray > 50, `${w.spray} spray droplets`);
    await page.screenshot({ path: saveShot('station-wake.png') });
    await page.keyboard.press('p');
    await waitSim(page, 31);
    const air = await page.evaluate(() => ({ ...window.station.water, wet: window.station.frame.wet, H: window.station.frame.rec.height }));
    assert.ok(air.H > 1 && !air.wet.wet, `H ${air.H} m, wet ${JSON.stringify(air.wet)}`);
    await page.waitForFunction(() => window.station.water.spray === 0, null, { timeout: 10000 });
    assert.deepEqual(errors, []);
  });
});
test('the holds: each box does what it says, the panel shows what is engaged and what each loop commands', { skip }, async () => {
  await withPage('?trim=40,2&warp=2', { width: 1400, height: 860 }, async (page, errors) => {
    await waitSim(page, 0.5);
    await page.fill('#target-bank', '15');
    await page.fill('#target-heading', '60');
    await page.fill('#target-height', '2');
    await page.check('#hold-sideslip');
    await page.check('#hold-height');
    await page.check('#hold-heading');
    await page.waitForFunction(() => document.getElementById('loop-heading').textContent !== '');
    assert.equal(await page.isChecked('#hold-bank'), false, 'the heading hold leaves the bank box alone');
    assert.equal(await page.inputValue('#target-bank'), '15', 'and the bank target as typed');
    assert.match(await page.textContent('#holds-engaged'), /^engaged: sideslip, height, heading$/);
    assert.match(await page.textContent('#loop-heading'), /^asks bank 21\.8° \(within ±21\.8°\), aileron -?\d+\.\d° \(-?\d+\.\d° from the hold\)$/);
    assert.match(await page.textContent('#loop-height'), /^elevator -?\d+\.\d°/);
    const t0 = (await frame(page)).t;
    let maxBank = 0;
    let minH = Infinity;
    while ((await frame(page)).t < t0 + 30) {
      const f = await frame(page);
      maxBank = Math.max(maxBank, Math.abs(f.bank));
      minH = Math.min(minH, f.H);
      await page.waitForTimeout(100);
    }
    const b = await frame(page);
    assert.ok(Math.abs(b.heading - 60) < 2, `heading ${b.heading}`);
    assert.ok(maxBank < 24 && minH > 1.7, `bank up to ${maxBank} deg, H down to ${minH} m`);
    assert.equal(b.warning, null);
    await page.locator('#autopilot').screenshot({ path: saveShot('station-holds.png') });
    // Everything off: nothing held, the controls back to the trim's.
    for (const k of ['sideslip', 'height', 'heading']) await page.uncheck(`#hold-${k}`);
    await page.waitForFunction(() => /^engaged: none/.test(document.getElementById('holds-engaged').textContent));
    await page.waitForFunction(() => Object.keys(window.station.frame.holds).length === 0);
    const off = await page.evaluate(() => window.station.frame.loops);
    assert.deepEqual(off, {});
    assert.equal(await page.isChecked('#hold-bank'), false);
    assert.deepEqual(errors, []);
  });
});
test('a free take-off: the schedule shown and off, the pilot\'s throttle and stick alone', { skip }, async () => {
  await withPage('?scenario=takeoff&schedule=off&warp=4', undefined, async (page, errors) => {
    await waitSim(page, 1);
    assert.equal(await page.isVisible('#schedule-box'), true);
    assert.equal(await page.isChecked('#schedule-on'), false);
    assert.deepEqual(await page.$$eval('#schedule-lines li', (l) => l.map((x) => x.textContent)),
      ['power = step 0:1.0', 'elevator = step 0:0 25:-12']);
    assert.equal((await frame(page)).power, 0, 'no scheduled power');
    await page.$eval('#power', (e) => { e.value = '100'; e.dispatchEvent(new Event('input')); });
    await waitSim(page, 27);
    const f = await page.evaluate(() => window.station.frame);
    assert.equal(f.controls.power, 1);
    assert.equal(f.controls.elevator, 0, 'no -12 deg step at 25 s');
    assert.ok(f.rec.airspeed > 15, `V ${f.rec.airspeed}`);
    await page.check('#schedule-on');
    await page.waitForFunction(() => window.station.frame.controls.elevator < -0.2);
    assert.deepEqual(errors, []);
  });
});
test('the height dial above 20 m: the long needle at 8.24, the short one past 2 (28.24 m)', { skip }, async () => {
  await withPage('?trim=40,28.24&pause=0.5', undefined, async (page, errors) => {
    await waitPaused(page);
    const alt = await page.evaluate(() => ({ ...document.getElementById('altimeter').dataset, H: window.station.frame.rec.height }));
    const long = ((alt.H % 10) / 10) * 360;
    const short = (alt.H / 100) * 360;
    assert.ok(Math.abs(alt.H - 28.24) < 0.05, `H ${alt.H}`);
    assert.equal(alt.value, alt.H.toFixed(2));
    assert.ok(Math.abs(Number(alt.long) - long) < 0.06 && Math.abs(long - 296.6) < 2, `long needle at ${alt.long} deg`);
    assert.ok(Math.abs(Number(alt.short) - short) < 0.06 && Math.abs(short - 101.7) < 1, `short needle at ${alt.short} deg`);
    await page.locator('#altimeter').screenshot({ path: saveShot('station-altimeter.png') });
    assert.deepEqual(errors, []);
  });
});
test('the replay plays at its speed whatever the frame rate: 4x covers 4 s of flight a second', { skip }, async () => {
  await withPage('?replay=takeoff', undefined, async (page, errors) => {
    await page.waitForFunction(() => window.station.history);
    await page.selectOption('#replay-speed', '4');
    await page.evaluate(() => window.station.setReplayTime(0));
    // The wall time between the two clicks as the page handles them, and the replay time then.
    await page.evaluate(() => {
      window.clicks = [];
      document.getElementById('replay-play').addEventListener('click', () => window.clicks.push({ now: performance.now(),
        t: Number(document.getElementById('replay-time').value) }));
    });
    await page.click('#replay-play');
    await page.waitForTimeout(5000);
    await page.click('#replay-play');
    await page.waitForTimeout(300);
    const [a, b] = await page.evaluate(() => window.clicks);
    const t1 = await page.evaluate(() => Number(document.getElementById('replay-time').value));
    const fps = await page.evaluate(() => window.station.fps());
    const wall = (b.now - a.now) / 1000;
    // Within one frame's worth at either end.
    const frameS = 4 / Math.max(fps, 1);
    assert.ok(Math.abs(t1 - a.t - 4 * wall) < 2 * frameS + 0.5, `${(t1 - a.t).toFixed(2)} s of flight in ${wall.toFixed(2)} s at ${fps.toFixed(1)} fps`);
    assert.deepEqual(errors, []);
  });
});

test('a start-up failure is shown with its reason, never an endless loading', { skip }, async () => {
  // The WebAssembly module refused by the server.
  const a = await st.open('?scenario=cruise', undefined, { wait: false, before: (p) => p.route('**/libwise.wasm', (r) => r.fulfill({ status: 404, body: 'gone' })) });
  await a.page.waitForFunction(() => window.station && window.station.failed, null, { timeout: 30000 });
  assert.match(await a.page.textContent('#status'), /^the station could not start: the simulation did not load: /);
  assert.equal(await a.page.isVisible('#banner'), true);
  await a.page.close();
  // The simulation thread's script missing.
  const b = await st.open('?scenario=cruise', undefined, { wait: false, before: (p) => p.route('**/sim.worker.mjs', (r) => r.abort()) });
  await b.page.waitForFunction(() => window.station && window.station.failed, null, { timeout: 30000 });
  assert.match(await b.page.textContent('#status'), /^the station could not start: the simulation thread failed/);
  await b.page.close();
  // The page's own script missing.
  const c = await st.open('', undefined, { wait: false, before: (p) => p.route('**/js/station.mjs', (r) => r.abort()) });
  await c.page.waitForFunction(() => /could not start/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  assert.match(await c.page.textContent('#status'), /js\/station\.mjs did not load/);
  await c.page.close();
});
test('Chromium with WebGL disabled: the station flies, the panel and holds work, and it says the 3-D view is off', { skip }, async () => {
  const nogl = await startStation(['--disable-webgl']);
  try {
    const { page, errors } = await nogl.open('?scenario=turn&warp=2', { width: 1400, height: 860 });
    await waitSim(page, 1);
    const s = await page.evaluate(() => ({ view: window.station.view, off: window.station.viewOff }));
    assert.equal(s.view, '2d');
    assert.match(s.off, /./, 'the browser\'s reason');
    assert.match(await page.textContent('#status'), /3-D view off/);
    // Real time, and the instruments read the record.
    const a = await frame(page);
    await page.waitForTimeout(3000);
    const b = await frame(page);
    assert.equal(b.warp, 2);
    assertPaced(a, b, 2);
    const shown = await page.evaluate(() => ({ asi: Number(document.querySelector('#asi').dataset.value), kt: window.station.frame.rec.airspeed_kt }));
    assert.ok(Math.abs(shown.asi - shown.kt) < 0.3, JSON.stringify(shown));
    assert.deepEqual(await page.evaluate(() => Object.keys(window.station.frame.holds).sort()), ['airspeed', 'bank', 'height', 'sideslip']);
    assert.ok(spread(await viewSignature(page)) > 10, 'the 2-D view is drawn');
    await waitSim(page, 12);
    assert.ok(Math.abs(b.bank - 15.2) < 2 || Math.abs((await frame(page)).bank - 15.2) < 1.5, 'the turn\'s bank hold');
    await page.screenshot({ path: saveShot('station-no-webgl.png') });
    // A hold switched off and the replay work too.
    await page.uncheck('#hold-bank');
    await page.waitForFunction(() => window.station.frame.holds.bank === undefined);
    await page.click('#mode-replay');
    await page.click('#load-flight');
    await page.waitForFunction(() => window.station.history && window.station.history.t1 === 35);
    await page.evaluate(() => window.station.setReplayTime(31));
    await page.waitForFunction(() => document.getElementById('replay-clock').textContent === '31.00 s');
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await nogl.close();
  }
});

// A craft folder of one's own: the WiSE-8's files with another name and a fin twice as tall.
function craftFolder(edit) {
  const dir = path.join(root, 'data/crafts/wise8');
  return fs.readdirSync(dir).map((name) => {
    let buffer = fs.readFileSync(path.join(dir, name));
    if (name === 'craft.ini') buffer = Buffer.from(edit(buffer.toString('utf8')));
    return { name, mimeType: 'text/plain', buffer };
  });
}

test('a craft folder picked by the person: flown and drawn from its own parts; a broken one is refused with its file and line', { skip }, async () => {
  await withPage('?scenario=cruise&observer=left&pause=3', { width: 1400, height: 860 }, async (page, errors) => {
    assert.deepEqual(await page.$$eval('#craft option', (o) => o.map((x) => x.value)), ['wise8', 'petrel']);
    const before = await page.evaluate(() => window.station.craft);
    assert.equal(before.name, 'wise8');
    for (const p of ['hull', 'floats', 'wing-inner-right', 'aileron-left', 'fin', 'rudder', 'elevator', 'propeller']) {
      assert.ok(before.parts.includes(p), `the WiSE-8 draws its ${p}`);
    }
    await page.setInputFiles('#craft-files', craftFolder((t) => t.replace('name = wise8', 'name = tall-fin')
      .replace('title = WiSE-8,', 'title = Tall fin,')
      .replace('corners = -7 0 -0.8  -8.4 0 -3.4  -9.1 0 -3.4  -9 0 -0.8 m', 'corners = -7 0 -0.8  -8.4 0 -6.4  -9.1 0 -6.4  -9 0 -0.8 m')));
    await page.waitForFunction(() => window.station.craft && window.station.craft.name === 'tall-fin', null, { timeout: 60000 });
    assert.match(await page.textContent('#craft-name'), /^Tall fin$/);
    assert.equal(await page.inputValue('#craft'), '/crafts/folder-1');
    await waitPaused(page);
    const f = await frame(page);
    assert.ok(Math.abs(f.V - 40) < 0.5 && f.warning === null, JSON.stringify(f));
    await page.waitForTimeout(500);
    await page.screenshot({ path: saveShot('station-craft-folder.png') });
    // A craft file with a negative mass: refused with the file, the line and the reason; the
    // flight keeps its craft.
    await page.setInputFiles('#craft-files', craftFolder((t) => t.replace('mass = 3200 kg', 'mass = -5 kg')));
    await page.waitForFunction(() => document.getElementById('craft-msg').textContent !== '', null, { timeout: 60000 });
    assert.match(await page.textContent('#craft-msg'), /craft\.ini:\d+/);
    assert.equal((await page.evaluate(() => window.station.craft)).name, 'tall-fin');
    assert.equal(await page.inputValue('#craft'), '/crafts/folder-1');
    await page.setInputFiles('#craft-files', [{ name: 'aero_cl.csv', mimeType: 'text/plain', buffer: Buffer.from('x') }]);
    await page.waitForFunction(() => /needs its craft\.ini/.test(document.getElementById('craft-msg').textContent));
    assert.deepEqual(errors, []);
  });
});

test('a craft folder dropped on the view flies; the Petrel flies its own cruise, drawn from its parts', { skip }, async () => {
  await withPage('?scenario=petrel-cruise&observer=left&pause=3', { width: 1400, height: 860 }, async (page, errors) => {
    await page.waitForFunction(() => window.station.craft && window.station.craft.name === 'petrel', null, { timeout: 60000 });
    const petrel = await page.evaluate(() => window.station.craft);
    assert.equal(await page.inputValue('#craft'), 'petrel', 'the menu shows the scenario\'s craft');
    for (const p of ['hull', 'floats', 'endplate-left', 'endplate-right', 'tailplane', 'elevator', 'fin', 'rudder', 'canopy']) {
      assert.ok(petrel.parts.some((x) => x.startsWith(p)), `the Petrel draws its ${p}: ${petrel.parts.join(', ')}`);
    }
    assert.equal(petrel.parts.filter((x) => x.startsWith('propeller')).length, 2, 'two propellers');
    await waitPaused(page);
    const f = await frame(page);
    assert.ok(Math.abs(f.V - 35) < 0.3 && Math.abs(f.H - 0.6) < 0.05 && f.warning === null, JSON.stringify(f));
    // the trim fields offer the scenario's own speed and height, not the WiSE-8's 40 m/s and 1.7 m
    assert.equal(await page.inputValue('#trim-speed'), '35');
    assert.equal(await page.inputValue('#trim-height'), '0.6');
    await page.waitForTimeout(500);
    await page.screenshot({ path: saveShot('station-petrel.png') });
    // The WiSE-8's folder, renamed, dropped on the view as files (what a folder's drop gives too)
    const files = craftFolder((t) => t.replace('name = wise8', 'name = dropped').replace('title = WiSE-8,', 'title = Dropped,'))
      .map((f) => ({ name: f.name, text: f.buffer.toString('latin1') }));
    await page.evaluate((list) => {
      const dt = new DataTransfer();
      for (const f of list) dt.items.add(new File([Uint8Array.from(f.text, (c) => c.charCodeAt(0))], f.name));
      document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, files);
    await page.waitForFunction(() => window.station.craft && window.station.craft.name === 'dropped', null, { timeout: 60000 });
    assert.match(await page.textContent('#craft-name'), /^Dropped$/);
    assert.deepEqual(errors, []);
  });
});
