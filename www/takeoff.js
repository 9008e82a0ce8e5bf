// The Take-off panel: the centre of mass's position and velocity at take-off and the flight time, with the peak and
// landing heights they give; applying them rescales the keyframe times to the new flight.
import { $, problem } from "./dom.js";
import { fill, t } from "./i18n.js";

const FIELDS = ["p0", "p1", "p2", "v0", "v1", "v2", "flight"];
// The flight times a move may have (s), both ends included: the core's FLIGHT_TIME_RANGE (src/limits.rs), which
// checks again whatever the page sends.
export const FLIGHT_RANGE = [0.1, 10];

// Peak and landing heights of the centre of mass (m) for take-off height y0, vertical speed vy, flight T.
export function flightHeights(y0, vy, T, g) {
  return { peak: vy > 0 ? y0 + (vy * vy) / (2 * g) : y0, landing: y0 + vy * T - 0.5 * g * T * T };
}

// The move with a new take-off and flight time, its keyframe times scaled to the new flight (a changed flight time
// kept by the physical model); or {problem}.
export function withTakeoff(spec, p, v, T) {
  if (![...p, ...v].every(Number.isFinite)) return { problem: t("move_takeoff_not_finite") };
  if (!(T >= FLIGHT_RANGE[0] && T <= FLIGHT_RANGE[1])) {
    return { problem: fill(t("move_flight_time"), { lo: FLIGHT_RANGE[0], hi: FLIGHT_RANGE[1], got: T }) };
  }
  const out = structuredClone(spec);
  const scale = T / out.flight_time;
  out.keyframes.forEach((k, i) => {
    k.t = i === out.keyframes.length - 1 ? T : k.t * scale;
  });
  // A flight time the user sets is kept by the physical model, which otherwise flies until the landing pose
  // reaches its surface.
  if (T !== spec.flight_time) out.keep_flight_time = true;
  out.flight_time = T;
  out.takeoff = { com_position: p, com_velocity: v };
  return { spec: out };
}

export class TakeoffPanel {
  // actions.applySpec(spec): resolves to null when the core accepts the move, else to its message.
  constructor({ store, actions }) {
    Object.assign(this, { store, actions });
    for (const id of FIELDS) $(id).addEventListener("input", () => this.updateHeights());
    $("takeoff-apply").addEventListener("click", () => this.apply());
    store.subscribe(["spec"], (s) => s.spec && this.show(s.spec));
    store.subscribe(["running"], (s) => {
      $("takeoff-apply").disabled = s.running;
    });
  }

  show(spec) {
    for (let k = 0; k < 3; k++) {
      $(`p${k}`).value = spec.takeoff.com_position[k];
      $(`v${k}`).value = spec.takeoff.com_velocity[k];
    }
    $("flight").value = spec.flight_time;
    problem("takeoff-problem", "");
    this.updateHeights();
  }

  gravity() {
    return Math.abs(this.store.get("params")?.gravity?.[1] ?? -9.81);
  }

  updateHeights() {
    const h = flightHeights(Number($("p1").value), Number($("v1").value), Number($("flight").value), this.gravity());
    $("peak").textContent = Number.isFinite(h.peak) ? h.peak.toFixed(2) : "–";
    $("landing").textContent = Number.isFinite(h.landing) ? h.landing.toFixed(2) : "–";
  }

  async apply() {
    const p = [0, 1, 2].map((k) => Number($(`p${k}`).value));
    const v = [0, 1, 2].map((k) => Number($(`v${k}`).value));
    const r = withTakeoff(this.store.get("spec"), p, v, Number($("flight").value));
    problem("takeoff-problem", r.problem ?? (await this.actions.applySpec(r.spec)));
  }
}
