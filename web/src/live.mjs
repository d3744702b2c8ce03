// The live flight: a craft, its state and a control computer flown in real time by the station's
// worker, written over the JavaScript binding so that node tests fly it exactly as the page does.
//
// Every control period (the pilot's 100 Hz) the controls are composed as a flight-control computer
// would: the scenario's schedule (or, with the schedule switched off, the start's own controls:
// the trim, or at rest nothing) gives the base; the pilot's stick adds its deflection to it; the
// throttle, once the person has moved it, replaces the base power; the controls are kept within
// the craft's limits; then the holds that are switched on (the built-in pilot) command their
// channels. Between samples the controls are held and the state is stepped by RK4 at the
// scenario's step.

const DEG = Math.PI / 180;
const PERIOD = 0.01; // s: the pilot's rate, 100 Hz
export const HOLDS = ['bank', 'sideslip', 'height', 'airspeed', 'heading'];
// The channel each hold commands (the built-in pilot, src/run/pilot.c).
export const HOLD_CHANNEL = { bank: 'aileron', sideslip: 'rudder', height: 'elevator', airspeed: 'power', heading: 'aileron' };
const WATER_FORCE = 100; // N of hydrodynamic force: the hull touches the water
// The heading hold banks no further than keeps the lower wing tip this far above the water (m).
export const TIP_MARGIN = 0.5;

// The scenario a start describes: { scenario: name } or { trim: { speed, height } }, with
// optional overrides { set: ['sea.kind=jonswap', ...] } as `wise run --set` takes them. The
// caller destroys it. Throws the library's error (with the override at fault) on bad input.
export function buildScenario(wise, what) {
  const set = what.set || [];
  if (what.scenario) {
    if (!set.length) return wise.scenario(what.scenario);
    const text = wise.builtinText(what.scenario);
    if (text === null) return wise.scenario(what.scenario); // throws: no such scenario
    return wise.parseScenario(text, what.scenario, set);
  }
  const { speed, height } = what.trim || {};
  if (!(speed > 0) || !(height >= 0)) throw new RangeError('a trimmed start needs a speed above 0 and H of 0 or more');
  return wise.parseScenario(`[run]\nname = trimmed\ntitle = Cruise trimmed at ${speed} m/s and H = ${height} m\nend = 3600\n` +
    `dt = 0.001\n[craft]\nair = sea-level\n[initial]\nkind = trim\nspeed = ${speed}\nheight = ${height}\n`, 'trimmed cruise', set);
}

// The [schedule] lines of a shipped scenario's text, to show what the schedule does.
export function scheduleLines(text) {
  if (!text) return [];
  const out = [];
  let inside = false;
  for (const raw of text.split('\n')) {
    const line = raw.replace(/#.*/, '').trim();
    if (/^\[.*\]$/.test(line)) inside = line === '[schedule]';
    else if (inside && line) out.push(line);
  }
  return out;
}

// The largest bank (rad, within max) at which a craft whose CG floats floatHeight (m) above the
// water at rest keeps its lower wing tip margin (m) above calm water at height H (m), level in
// pitch: H + floatHeight - (tip.z cos(phi) + |tip.y| sin(phi)) >= margin.
export function tipLimitedBank(H, floatHeight, tip, margin, max) {
  const clear = (phi) => H + floatHeight - (tip.z * Math.cos(phi) + Math.abs(tip.y) * Math.sin(phi)) - margin;
  if (clear(0) <= 0) return 0;
  if (clear(max) >= 0) return max;
  let lo = 0;
  let hi = max;
  for (let i = 0; i < 50; i++) {
    const m = 0.5 * (lo + hi);
    if (clear(m) >= 0) lo = m; else hi = m;
  }
  return lo;
}

export class LiveFlight {
  constructor(wise) {
    this.wise = wise;
    this.craft = null;
    this.state = null;
    this.schedule = null;
    this.pilot = null;
    this.wetting = null;
    this.stick = { elevator: 0, aileron: 0, rudder: 0 };
    this.throttle = null; // null: the schedule's power
  }

  // Starts again from a shipped scenario ({ scenario: name }) or a cruise trimmed at a speed and
  // height ({ trim: { speed, height } }), with overrides { set } and the schedule on or off
  // ({ schedule: false }). Nothing changes if the new start cannot be built.
  reset(what) {
    const w = this.wise;
    const sc = buildScenario(w, what);
    try {
      const info = sc.info();
      const { craft, state } = sc.setup();
      const schedule = sc.schedule();
      const pilot = sc.pilot(craft);
      this.close();
      Object.assign(this, { craft, state, schedule, pilot, info, name: sc.name, title: sc.title });
    } finally {
      sc.destroy();
    }
    this.set = [...(what.set || [])];
    this.scheduleLines = what.scenario ? scheduleLines(w.builtinText(what.scenario)) : [];
    this.scheduleOn = what.schedule !== false;
    this.dt = Math.min(this.info.dt, PERIOD);
    this.base = this.state.controls;
    this.def = this.craft.definition();
    // What the craft's design says of it (its name, wing tip and lift-off height).
    this.craftInfo = this.craft.info();
    this.limits = this.def.limits;
    this.sea = this.craft.sea();
    this.wetting = w.wettingFor(this.craft);
    this.stick = { elevator: 0, aileron: 0, rudder: 0 };
    this.throttle = null;
    this.events = [];
    this.newEvents = [];
    this.warning = null;
    this.stopped = false;
    this.onWater = false;
    this.wasOnWater = false;
    this.liftedOff = false;
    this.touchedDown = false;
    this.lastH = null;
    this.u = this.state.controls;
    this.scheduled = this.u;
    this.observe();
    return this.describe();
  }

  describe() {
    return { name: this.name, title: this.title, dt: this.dt, holds: this.holds(), limits: this.limits,
      craft: { name: this.craftInfo.name, title: this.craftInfo.title, cruise: this.craft.definition().cruise },
      set: this.set, schedule: { on: this.scheduleOn, lines: this.scheduleLines, scheduled: this.info.scheduled },
      sea: { calm: this.sea.calm, name: this.sea.name, crest: this.sea.crest }, pilot: this.pilotInfo() };
  }

  // The holds in force: { bank: rad, ... } for each one on.
  holds() { return this.pilot ? { ...this.pilot.holds } : {}; }

  // The pilot's limits that the panel shows: the bank the heading hold may ask, rad.
  pilotInfo() { return this.pilot ? { maxBank: this.pilot.maxBank } : null; }

  // Switches holds on and off: { bank: rad | null, sideslip: rad | null, height: m | null,
  // airspeed: m/s | null, heading: rad | null }: exactly the holds given are on, each at its
  // target. The heading hold flies the aileron through a bank command of its own (the bank hold's
  // target is not used while it is on), within the bank that keeps the lower wing tip TIP_MARGIN
  // above the water at the height held (or the height now).
  setHolds(holds) {
    const h = {};
    for (const k of HOLDS) if (holds[k] !== null && holds[k] !== undefined) h[k] = holds[k];
    let next = null;
    if (Object.keys(h).length) {
      const tune = {};
      if (h.heading !== undefined) {
        const H = h.height !== undefined ? h.height : this.rec.height;
        tune.max_bank = tipLimitedBank(H, this.def.floatHeight, this.craftInfo.tip, TIP_MARGIN, this.wise.pilotDefault().max_bank);
      }
      next = this.wise.pilot(this.craft, h, null, tune);
    }
    if (this.pilot) this.pilot.destroy();
    this.pilot = next;
    return this.holds();
  }

  // Switches the scenario's schedule on or off. Switched off, the controls are the start's own
  // (plus the stick); the power stays where the schedule had it until the throttle moves.
  setSchedule(on) {
    if (!on && this.scheduleOn && this.throttle === null) this.throttle = this.scheduled.power;
    this.scheduleOn = !!on;
    return this.scheduleOn;
  }

  // The person's inputs: stick deflections added to the scheduled controls (rad), and the
  // throttle (0..1, or null to give the power back to the schedule).
  setInput({ elevator, aileron, rudder, throttle }) {
    for (const [k, v] of Object.entries({ elevator, aileron, rudder })) {
      if (v !== undefined) {
        if (!Number.isFinite(v)) throw new RangeError(`${k} must be finite`);
        this.stick[k] = v;
      }
    }
    if (throttle !== undefined) {
      if (throttle !== null && !(throttle >= 0 && throttle <= 1)) throw new RangeError('throttle within 0..1');
      this.throttle = throttle;
    }
  }

  get time() { return this.state.time; }

  // The controls commanded for the period starting now.
  compose() {
    const t = this.state.time;
    const s = this.scheduleOn ? this.schedule.controls(t + 0.5 * PERIOD, this.base) : this.base;
    const clamp = (v, [lo, hi]) => Math.min(hi, Math.max(lo, v));
    let u = {
      elevator: clamp(s.elevator + this.stick.elevator, this.limits.elevator),
      aileron: clamp(s.aileron + this.stick.aileron, this.limits.aileron),
      rudder: clamp(s.rudder + this.stick.rudder, this.limits.rudder),
      power: this.throttle === null ? s.power : this.throttle,
    };
    this.scheduled = u;
    if (this.pilot) {
      this.state.controls = u;
      u = this.pilot.update(this.craft, this.state, PERIOD, u);
    }
    return u;
  }

  // Flies whole control periods while the next one ends no later than half a period past target
  // (so the simulation stays within half a period of the clock), or until budgetMs of wall time
  // is spent. Returns the number of periods flown.
  advanceTo(target, budgetMs = Infinity, now = () => performance.now()) {
    if (this.stopped) return 0;
    const start = now();
    const n = Math.max(1, Math.round(PERIOD / this.dt));
    let periods = 0;
    while (this.state.time + 0.5 * PERIOD <= target) {
      this.u = this.compose();
      this.state.controls = this.u;
      try {
        for (let i = 0; i < n; i++) this.state.step(this.craft, PERIOD / n);
      } catch (e) {
        this.stop(`the simulation stopped: ${e.message}`);
        break;
      }
      periods++;
      this.observe();
      if (this.stopped || now() - start > budgetMs) break;
    }
    return periods;
  }

  stop(why) {
    this.stopped = true;
    this.warning = why;
  }

  event(name, rec) {
    const e = { name, time: rec.time, x: rec['pos_ned.x'], y: rec['pos_ned.y'], V: rec.airspeed, H: rec.height };
    this.events.push(e);
    this.newEvents.push(e);
  }

  // Looks at the state after a period: events, and whether the craft can fly on.
  observe() {
    const rec = this.state.record(this.craft);
    this.rec = rec;
    const hydro = Math.hypot(rec['slot[1].force.x'], rec['slot[1].force.y'], rec['slot[1].force.z']);
    const onWater = hydro > WATER_FORCE;
    if (this.lastH !== null) {
      if (onWater && !this.onWater) {
        this.event('water contact', rec);
        if (this.liftedOff && !this.touchedDown) {
          this.touchedDown = true;
          this.event('touchdown', rec);
        }
      }
      const lift = this.craftInfo.liftoffHeight;
      if (this.wasOnWater && !this.liftedOff && this.lastH < lift && rec.height >= lift) {
        this.liftedOff = true;
        this.event('lift-off', rec);
      }
    }
    if (onWater) this.wasOnWater = true;
    // Started in the air (a trimmed cruise), not at rest on waves that leave the hull dry a moment.
    if (!onWater && this.lastH === null && !(rec.height <= this.craftInfo.liftoffHeight)) this.liftedOff = true;
    this.onWater = onWater;
    this.lastH = rec.height;
    const q = this.state.quat;
    const tip = this.craftInfo.tip;
    const tipZ = (sign) => {
      const { q0, q1, q2, q3 } = q;
      // z row of the body-to-NED rotation applied to the tip (eq. 2-15 transposed).
      return 2 * (q1 * q3 - q0 * q2) * tip.x + 2 * (q2 * q3 + q0 * q1) * sign * tip.y + (q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3) * tip.z;
    };
    const tipAlt = -(rec['pos_ned.z'] + Math.max(tipZ(1), tipZ(-1)));
    if (Math.abs(rec['euler.phi']) > 90 * DEG) this.stop('the craft is upside down');
    else if (rec.height < -1.0) this.stop('the craft is in the water (H below -1 m)');
    else if (tipAlt < -0.3 && rec.airspeed > 5) this.stop('a wing tip is in the water');
    return rec;
  }

  // What each engaged hold commands now: { hold: { channel, value, from } }: the channel's
  // deflection (rad) or power, and what the stick and schedule alone would have given; the
  // heading hold also the bank it asks (rad), as the pilot's heading loop forms it (pilot.c:
  // heading_kp times the heading error, within max_bank).
  loops() {
    const out = {};
    for (const [k, target] of Object.entries(this.holds())) {
      const ch = HOLD_CHANNEL[k];
      out[k] = { target, channel: ch, value: this.u[ch], from: this.scheduled[ch] };
      if (k === 'heading') {
        const err = Math.atan2(Math.sin(target - this.rec['euler.psi']), Math.cos(target - this.rec['euler.psi']));
        out[k].bank = Math.max(-this.pilot.maxBank, Math.min(this.pilot.maxBank, this.pilot.headingGain * err));
        out[k].maxBank = this.pilot.maxBank;
      }
    }
    return out;
  }

  // What the page shows: the latest record, the controls in force, events since the last call,
  // the holds and what they command, and what of the hull is wet (for the wake and spray).
  snapshot() {
    const ev = this.newEvents;
    this.newEvents = [];
    let wet = null;
    if (this.wetting) {
      try {
        wet = this.wetting.at(this.craft, this.state);
      } catch {
        wet = null;
      }
    }
    return { rec: this.rec, controls: this.u, events: ev, warning: this.warning, stopped: this.stopped,
      holds: this.holds(), loops: this.loops(), throttle: this.throttle, onWater: this.onWater, scheduleOn: this.scheduleOn,
      wet, beam: this.def.hullBeam };
  }

  close() {
    if (this.sea) this.sea.destroy();
    this.sea = null;
    if (this.wetting) this.wetting.destroy();
    this.wetting = null;
    for (const k of ['pilot', 'schedule', 'state', 'craft']) {
      if (this[k]) this[k].destroy();
      this[k] = null;
    }
  }
}
