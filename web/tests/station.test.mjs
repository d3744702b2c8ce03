// The station in a real browser (Debian's Chromium, headless): it loads clean, draws, flies in
// real time, answers the pilot's keys and the autopilot, and replays a recorded run with the
// instruments reading the file. Skipped, saying so, where Chromium is not installed.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { haveChromium, CHROMIUM, startStation, viewSignature, saveShot } from './browser.mjs';
import { webDir } from './load.mjs';

const skip = haveChromium ? false : `no Chromium at ${CHROMIUM}: the browser tests are skipped (apt-get install chromium)`;
if (skip) console.log(`station: ${skip}`);
let st = null;
test.before(async () => { if (!skip) st = await startStation(); });
test.after(async () => { if (st) await st.close(); });

const frame = (page) => page.evaluate(() => {
  const f = window.station.frame;
  return { now: performance.now(), t: f.rec.time, V: f.rec.airspeed, H: f.rec.height, heading: f.rec.heading_deg,
    power: f.controls.power, bank: f.rec.bank_deg, beta: f.rec.sideslip_deg, warning: f.warning };
});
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
  const rate = (b.t - a.t) / ((b.now - a.now) / 1000);
  assert.ok(Math.abs(rate - 1) <= 0.05, `5 s of wall time advanced the simulation ${(rate * 5).toFixed(3)} s`);
  assert.ok(Math.abs(b.V - 40) <= 0.5 && Math.abs(b.H - 1.7) <= 0.05, `V ${b.V} m/s, H ${b.H} m`);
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
  await page.waitForTimeout(400);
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
  const { page } = await st.open('?scenario=takeoff&warp=8&observer=left-front', { width: 1400, height: 860 });
  await waitSim(page, 26.6);
  await page.keyboard.press('p');
  await page.waitForFunction(() => window.station.frame.paused);
  const t = (await frame(page)).t;
  assert.ok(t >= 26.6 && t < 29, `paused at ${t} s`);
  assert.ok((await page.evaluate(() => window.station.events)).some((e) => e.startsWith('lift-off at 25.7')));
  await page.waitForTimeout(300);
  await page.screenshot({ path: saveShot('station-liftoff.png') });
  await page.close();
  const p2 = (await st.open('?scenario=turn&warp=4&observer=front', { width: 1400, height: 860 })).page;
  await waitSim(p2, 15.85);
  await p2.keyboard.press('p');
  await p2.waitForFunction(() => window.station.frame.paused);
  await p2.waitForTimeout(300);
  await p2.screenshot({ path: saveShot('station-turn.png') });
  await p2.locator('#panel').screenshot({ path: saveShot('station-turn-panel.png') });
  await p2.close();
  for (const f of ['station-liftoff.png', 'station-turn.png', 'station-turn-panel.png']) assert.ok(fs.statSync(saveShot(f)).size > 20000, f);
});
