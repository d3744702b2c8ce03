// Reads the time history that `wise run --out FILE` writes (src/io/recorder.c): a header of
// "name [unit]" columns and one row per record. Refuses anything else with a message that says
// what is wrong and where, so a dropped file never half-loads.

// The columns the replay needs, by the names the recorder gives them.
export const REPLAY_COLUMNS = [
  'time [s]', 'x [m]', 'y [m]', 'z [m]', 'H [m]', 'V [m/s]', 'alpha [deg]', 'gamma [deg]', 'phi [deg]', 'theta [deg]',
  'psi [deg]', 'elevator [deg]', 'aileron [deg]', 'rudder [deg]', 'power [fraction]', 'airspeed [kt]',
  'vertical speed [ft/min]', 'heading [deg]', 'bank [deg]', 'sideslip [deg]', 'turn rate [deg/s]', 'altimeter [m]',
];

export class CsvError extends Error {}

const MAX_BYTES = 64 * 1024 * 1024;

// Parses the text into { columns: [...], data: { column: Float64Array }, length, t0, t1 }.
export function parseHistory(text, source = 'file') {
  if (typeof text !== 'string') throw new CsvError(`${source}: not a text file`);
  if (text.length > MAX_BYTES) throw new CsvError(`${source}: larger than 64 MiB`);
  const lines = text.split(/\r?\n/);
  while (lines.length && lines[lines.length - 1] === '') lines.pop();
  if (lines.length < 2) throw new CsvError(`${source}: needs a header and at least one row`);
  const columns = lines[0].split(',').map((s) => s.trim());
  const missing = REPLAY_COLUMNS.filter((c) => !columns.includes(c));
  if (missing.length) {
    throw new CsvError(`${source}: not a libwise time history (no column ${missing.slice(0, 3).map((m) => `"${m}"`).join(', ')}` +
      `${missing.length > 3 ? ` and ${missing.length - 3} more` : ''})`);
  }
  const n = lines.length - 1;
  const data = {};
  for (const c of columns) data[c] = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const cells = lines[i + 1].split(',');
    if (cells.length !== columns.length) {
      throw new CsvError(`${source}:${i + 2}: ${cells.length} fields where the header has ${columns.length}`);
    }
    for (let j = 0; j < cells.length; j++) {
      const s = cells[j].trim();
      const v = s === '' ? NaN : Number(s);
      if (!Number.isFinite(v)) throw new CsvError(`${source}:${i + 2}: "${s}" in column "${columns[j]}" is not a number`);
      data[columns[j]][i] = v;
    }
    if (i > 0 && !(data['time [s]'][i] > data['time [s]'][i - 1])) {
      throw new CsvError(`${source}:${i + 2}: time ${data['time [s]'][i]} s does not increase`);
    }
  }
  const t = data['time [s]'];
  return { columns, data, length: n, t0: t[0], t1: t[n - 1] };
}

// Every column at time t, interpolated linearly between the records around it (clamped at the
// ends). Angles that wrap (heading, psi) are interpolated the short way round.
export function sampleAt(h, t) {
  const T = h.data['time [s]'];
  let lo = 0;
  let hi = h.length - 1;
  if (t <= T[0]) hi = 0;
  else if (t >= T[hi]) lo = hi;
  else {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (T[mid] <= t) lo = mid; else hi = mid;
    }
  }
  const f = hi === lo ? 0 : (t - T[lo]) / (T[hi] - T[lo]);
  const out = {};
  for (const c of h.columns) {
    const a = h.data[c][lo];
    let b = h.data[c][hi];
    if (c === 'heading [deg]' || c === 'psi [deg]') {
      const period = 360;
      while (b - a > period / 2) b -= period;
      while (a - b > period / 2) b += period;
      let v = a + f * (b - a);
      if (c === 'heading [deg]') v = ((v % 360) + 360) % 360;
      out[c] = v;
    } else out[c] = a + f * (b - a);
  }
  return out;
}
