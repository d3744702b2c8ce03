// The live flight: a craft, its state and a control computer flown in real time by the station's
// worker, written over the JavaScript binding so that node tests fly it exactly as the page does.
//
// Every control period (the pilot's 100 Hz) the controls are composed as a flight-control computer
// would: the scenario's schedule (or the trim) gives the base; the pilot's stick adds its
// deflection to it; the throttle, once the person has moved it, replaces the scheduled power; the
// controls are kept within the craft's limits; then the holds that are switched on (the built-in
// pilot) command their channels. Between samples the controls are held and the state is stepped
// by RK4 at the scenario's step.

const DEG = Math.PI / 180;
const PERIOD = 0.01; // s: the pilot's rate, 100 Hz
const HOLDS = ['bank', 'sideslip', 'height', 'airspeed', 'heading'];
// Lift-off and touchdown as the thesis and the shipped scenarios define them.
const LIFTOFF_H = 0.72; // m
const WATER_FORCE = 100; // N of hydrodynamic force: the hull touches the water
// A wing tip (body axes, m), as the turn scenario's report checks its clearance.
const TIP = { x: -1.0, y: 5.65, z: 0.4 };

export class LiveFlight {
  constructor(wise) {
    this.wise = wise;
    this.craft = null;
    this.state = null;
    this.schedule = null;
    this.pilot = null;
    this.stick = { elevator: 0, aileron: 0, rudder: 0 };
    this.throttle = null; // null: the schedule's power
  }

  // Starts again from a shipped scenario ({ scenario: name }) or a cruise trimmed at a speed and
  // height ({ trim: { speed, height } }). Nothing changes if the new start cannot be built.
  reset(what) {
    const w = this.wise;
    let sc;
    if (what.scenario) sc = w.scenario(what.scenario);
    else {
      const { speed, height } = what.trim;
      if (!(speed > 0) || !(height >= 0)) throw new RangeError('a trimmed start needs a speed above 0 and H of 0 or more');
      sc = w.parseScenario(`[run]\nname = trimmed\ntitle = Cruise trimmed at ${speed} m/s and H = ${height} m\nend = 3600\n` +
        `dt = 0.001\n[craft]\nair = sea-level\n[initial]\nkind = trim\nspeed = ${speed}\nheight = ${height}\n`, 'trimmed cruise');
    }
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
    this.dt = Math.min(this.info.dt, PERIOD);
    this.base = this.state.controls;
    this.limits = this.craft.definition().limits;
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
    this.observe();
    return this.describe();
  }

  describe() {
    return { name: this.name, title: this.title, dt: this.dt, holds: this.holds(), limits: this.limits };
  }

  // The holds in force: { bank: rad, ... } for each one on.
  holds() { return this.pilot ? { ...this.pilot.holds } : {}; }

  // Switches holds on and off: { bank: rad | null, sideslip: rad | null, height: m | null,
  // airspeed: m/s | null, heading: rad | null }; the heading hold flies through the bank hold,
  // so it switches that on too (at the bank limit's target 0, which the heading loop overrides).
  setHolds(holds) {
    const h = {};
    for (const k of HOLDS) if (holds[k] !== null && holds[k] !== undefined) h[k] = holds[k];
    if (h.heading !== undefined && h.bank === undefined) h.bank = 0;
    const next = Object.keys(h).length ? this.wise.pilot(this.craft, h) : null;
    if (this.pilot) this.pilot.destroy();
    this.pilot = next;
    return this.holds();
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
    const s = this.schedule.controls(t + 0.5 * PERIOD, this.base);
    const clamp = (v, [lo, hi]) => Math.min(hi, Math.max(lo, v));
    let u = {
      elevator: clamp(s.elevator + this.stick.elevator, this.limits.elevator),
      aileron: clamp(s.aileron + this.stick.aileron, this.limits.aileron),
      rudder: clamp(s.rudder + this.stick.rudder, this.limits.rudder),
      power: this.throttle === null ? s.power : this.throttle,
    };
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
      if (this.wasOnWater && !this.liftedOff && this.lastH < LIFTOFF_H && rec.height >= LIFTOFF_H) {
        this.liftedOff = true;
        this.event('lift-off', rec);
      }
    }
    if (onWater) this.wasOnWater = true;
    if (!onWater && this.lastH === null) this.liftedOff = true; // started in the air
    this.onWater = onWater;
    this.lastH = rec.height;
    const q = this.state.quat;
    const tipZ = (sign) => {
      const { q0, q1, q2, q3 } = q;
      // z row of the body-to-NED rotation applied to the tip (eq. 2-15 transposed).
      return 2 * (q1 * q3 - q0 * q2) * TIP.x + 2 * (q2 * q3 + q0 * q1) * sign * TIP.y + (q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3) * TIP.z;
    };
    const tipAlt = -(rec['pos_ned.z'] + Math.max(tipZ(1), tipZ(-1)));
    if (Math.abs(rec['euler.phi']) > 90 * DEG) this.stop('the craft is upside down');
    else if (rec.height < -1.0) this.stop('the craft is in the water (H below -1 m)');
    else if (tipAlt < -0.3 && rec.airspeed > 5) this.stop('a wing tip is in the water');
    return rec;
  }

  // What the page shows: the latest record, the controls in force, events since the last call.
  snapshot() {
    const ev = this.newEvents;
    this.newEvents = [];
    return { rec: this.rec, controls: this.u, events: ev, warning: this.warning, stopped: this.stopped,
      holds: this.holds(), throttle: this.throttle, onWater: this.onWater };
  }

  close() {
    for (const k of ['pilot', 'schedule', 'state', 'craft']) {
      if (this[k]) this[k].destroy();
      this[k] = null;
    }
  }
}
