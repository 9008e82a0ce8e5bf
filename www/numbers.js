// The Numbers panel: the report before and after optimising, the physics check of the motion on show, the
// objective per iteration and the keyframe times before and after.
import { $, fixed, fmt } from "./dom.js";
import { fill, partName, t } from "./i18n.js";
import { Plot } from "./plots.js";

// The solver's status in words: what it promises (the core's names: optimize::run::status_name).
export function statusWords(status) {
  const key = `status_${status}`;
  const words = t(key);
  return words === key ? status : words;
}

// "1 iteration", "12 iterations".
export function iterationCount(n) {
  return n === 1 ? t("iterations_one") : fill(t("iterations_done"), { n });
}

// Rows of the report table: [label, before, after, key] (key names the row for tests and styling).
export function reportRows(b, a) {
  const rows = [
    [t("keyframes"), b?.keyframes, null],
    [t("variables"), b?.variables, null],
    [t("constraints"), b?.constraints, null],
    [t("flight"), b ? `${b.flight_time.toFixed(2)} s` : "–", null],
    [t("objective"), fmt(b?.objective), a ? fmt(a.objective_after) : "–", "objective"],
    [t("mean_wrench"), fmt(b?.mean_root_wrench), a ? fmt(a.mean_root_wrench_after) : "–", "wrench"],
  ];
  if (a) {
    rows.push([t("iterations"), "", a.iterations], [t("seconds"), "", a.seconds.toFixed(2)]);
    rows.push([t("max_violation"), "", fmt(a.max_violation)], [t("status"), "", statusWords(a.status)]);
    for (const u of a.unmet ?? []) rows.push([t("unmet"), "", unmetText(u), "unmet"]);
    for (const c of (a.technique ?? []).slice(0, TECHNIQUE_ROWS)) {
      rows.push([t("technique"), "", techniqueText(c), "technique"]);
    }
  }
  return rows;
}

// The technique's changes shown, largest first (the report has them all).
const TECHNIQUE_ROWS = 4;

// One joint axis's largest change from the design: "left shoulder: 24° more abduction at 0.62 s".
export function techniqueText(c) {
  const key = c.degrees >= 0 ? "technique_more" : "technique_less";
  return fill(t(key), {
    joint: partName(c.joint),
    degrees: Math.abs(c.degrees).toFixed(0),
    axis: word(c.axis),
    time: c.time.toFixed(2),
  });
}

// A tolerance the physical model does not meet (optimize::physical_model::Unmet), in words.
export function unmetText(u) {
  const d = (x) => (x ?? 0).toFixed(1);
  const values = {
    keyframe: u.keyframe,
    degrees: d(u.degrees),
    tolerance: u.tolerance ?? u.bound,
    s: d(u.somersault ?? 0),
    tilt: d(u.tilt ?? 0),
    twist: d(u.twist ?? 0),
    joint: u.joint ? partName(u.joint) : "",
    axis: u.axis ? word(u.axis) : "",
    share: u.share?.toFixed(2),
    time: u.time?.toFixed(2),
  };
  const text = fill(t(`unmet_${u.kind}`), values);
  return u.kind === "keyframe" && u.held ? `${text}; ${heldText(u.held)}` : text;
}

// What holds a fit from its keyframes (optimize::physical_problem::Held), in words: the constraints at their
// bounds, the keyframes whose poses are held written as runs ("3-9").
export function heldText(held) {
  if (held.length === 0) return t("held_none");
  const poses = (locked) => held.filter((h) => h.kind === "pose" && (h.bound === 0) === locked).map((h) => h.keyframe);
  const parts = [];
  const free = poses(false);
  if (free.length > 0) {
    const bound = held.find((h) => h.kind === "pose" && h.bound > 0).bound;
    parts.push(fill(t("held_poses"), { keyframes: runs(free), bound: fixed(bound, 0) }));
  }
  if (poses(true).length > 0) parts.push(fill(t("held_locked"), { keyframes: runs(poses(true)) }));
  for (const h of held) {
    if (h.kind === "gap") parts.push(fill(t("held_gap"), { a: h.keyframe, b: h.keyframe + 1, seconds: h.seconds }));
    if (h.kind === "landing_rise") parts.push(fill(t("held_landing"), { bound: h.bound }));
  }
  return fill(t("held_by"), { what: parts.join(t("list_joiner")) });
}

// Increasing numbers as runs: [3, 4, 5, 8] is "3-5, 8".
export function runs(numbers) {
  const out = [];
  for (let i = 0; i < numbers.length; ) {
    let j = i;
    while (j + 1 < numbers.length && numbers[j + 1] === numbers[j] + 1) j++;
    out.push(j > i ? `${numbers[i]}-${numbers[j]}` : `${numbers[i]}`);
    i = j + 1;
  }
  return out.join(", ");
}

// The turns done beside the design's, in turns with two decimals.
function turnsText(turns) {
  const n = (deg) => fixed(deg / 360, 2);
  return fill(t("turns_line"), {
    s: n(turns.somersault),
    ds: n(turns.design_somersault),
    t: n(turns.twist),
    dt: n(turns.design_twist),
  });
}

// A word the core names ("flexion", "bed", "take-off") in the page's language.
const word = (w) => {
  const key = `word_${w}`;
  const out = t(key);
  return out === key ? w : out;
};

// Fills a template's {name} slots.

// One finding of the physics check (the core's verdict.findings) in the page's words, every number with its unit.
export function findingText(f) {
  const pct = (x) => (100 * x).toFixed(x < 0.01 ? 2 : 1);
  switch (f.kind) {
    case "residual":
      return fill(t("finding_residual"), {
        force: f.force_peak.toFixed(1),
        forcePct: pct(f.force_over_weight),
        moment: f.moment_peak.toFixed(1),
        time: f.time.toFixed(2),
        rmsPct: pct(f.over_weight),
        limitPct: pct(f.limit),
      });
    case "momentum":
      return fill(t("finding_momentum"), { change: f.change_percent.toFixed(1), limit: f.limit_percent.toFixed(1) });
    case "joint_moment":
      return fill(t("finding_joint_moment"), {
        joint: partName(f.joint),
        direction: word(f.direction),
        moment: Math.abs(f.moment).toFixed(0),
        time: f.time.toFixed(2),
        ratio: f.ratio.toFixed(2),
        limit: f.limit.toFixed(0),
      });
    case "grip":
      return fill(t("finding_grip"), {
        hand: word(f.hand),
        force: f.force.toFixed(0),
        time: f.time.toFixed(2),
        ratio: f.ratio.toFixed(1),
        limit: f.limit.toFixed(0),
      });
    case "joint_range":
      return fill(t("finding_joint_range"), {
        joint: partName(f.joint),
        axis: word(f.axis),
        least: f.least.toFixed(1),
        greatest: f.greatest.toFixed(1),
        excess: f.excess.toFixed(1),
        lo: f.range[0].toFixed(0),
        hi: f.range[1].toFixed(0),
      });
    case "takeoff_speed":
      return fill(t("finding_takeoff_speed"), {
        speed: f.speed.toFixed(1),
        rise: f.rise.toFixed(1),
        limit: f.limit,
      });
    case "contact":
      return fill(t("finding_contact"), {
        when: word(f.when),
        surface: word(f.surface),
        side: word(f.clearance > 0 ? "above" : "below"),
        clearance: Math.abs(f.clearance).toFixed(2),
        limit: f.limit,
      });
    case "turns":
      return fill(t("finding_turns"), {
        what: word(f.what),
        done: (f.done / 360).toFixed(2),
        design: (f.design / 360).toFixed(2),
        tolerance: f.tolerance.toFixed(0),
      });
    case "landing_orientation":
      return fill(t("finding_landing"), { degrees: f.degrees.toFixed(0), tolerance: f.tolerance.toFixed(0) });
    default:
      return f.kind;
  }
}

// The humanly-possible verdict with the joint nearest its strength and, where the hands hold the shins, how long and
// how hard: what a coach asks next of a "yes".
function humanText(check) {
  const v = check.verdict;
  const parts = [t(v.humanly_possible ? "human_yes" : "human_no")];
  const hardest = check.hardest_joint;
  if (v.humanly_possible && hardest) {
    parts.push(
      fill(t("hardest_joint"), {
        joint: partName(hardest.joint),
        direction: word(hardest.direction),
        moment: Math.abs(hardest.moment).toFixed(0),
        pct: (100 * hardest.ratio).toFixed(0),
      }),
    );
  }
  const held = (check.grips ?? []).filter((g) => g.held_seconds > 0);
  if (held.length) {
    parts.push(
      fill(t("grip_held"), {
        seconds: Math.max(...held.map((g) => g.held_seconds)).toFixed(2),
        force: Math.max(...held.map((g) => g.peak_force)).toFixed(0),
      }),
    );
  }
  return parts.join("; ");
}

// Reasons shown before the rest are folded into a count.
const SHOWN_REASONS = 6;

// The physics check in words: a headline per question with the numbers that decide Newton's, and the reasons
// (each naming a joint or a quantity) under them.
export function verdictLines(check) {
  if (!check) return { lines: [], reasons: [], hidden: 0 };
  const { residual: r, angular_momentum: h, verdict: v } = check;
  const newton =
    `${t(v.newton ? "newton_yes" : "newton_no")}: ${t("residual_rms")} ${fmt(r.wrench_rms)} ` +
    `(${(100 * r.wrench_rms_over_weight).toFixed(2)} % ${t("of_weight")}), ` +
    `${t("momentum_change")} ${h.change_percent.toFixed(2)} %`;
  const lines = [
    { key: "newton", ok: v.newton, text: newton },
    { key: "human", ok: v.humanly_possible, text: humanText(check) },
    {
      key: "skill",
      ok: v.skill_kept,
      text: `${t(v.skill_kept ? "skill_yes" : "skill_no")}: ${turnsText(check.turns)}`,
    },
  ];
  const reasons = v.findings.slice(0, SHOWN_REASONS).map(findingText);
  return { lines, reasons, hidden: v.findings.length - reasons.length };
}

export class NumbersPanel {
  constructor({ store }) {
    this.store = store;
    this.plots = {
      objective: new Plot($("plot-objective"), { ...this.labels().objective, log: true, points: true }),
      times: new Plot($("plot-times"), { ...this.labels().times, points: true }),
    };
    store.subscribe(["before", "after", "language"], () => this.showReport());
    store.subscribe(["before", "after", "language"], () => this.showVerdict());
    store.subscribe(["before", "after", "language"], () => this.plotTimes());
    store.subscribe(["history"], () => this.plotObjective());
    store.subscribe(["language"], () => {
      for (const [k, p] of Object.entries(this.plots)) p.relabel(this.labels()[k]);
    });
  }

  labels() {
    return {
      objective: { xLabel: t("iteration"), yLabel: t("objective") },
      times: { xLabel: t("keyframe"), yLabel: t("time_s") },
    };
  }

  showReport() {
    const body = $("report").tBodies[0];
    body.innerHTML = `<tr><th></th><th>${t("before")}</th><th>${t("after")}</th></tr>`;
    for (const [name, before, after, key] of reportRows(
      this.store.get("before")?.report,
      this.store.get("after")?.report,
    )) {
      const tr = body.insertRow();
      if (key) tr.dataset.key = key;
      tr.insertCell().textContent = name;
      tr.insertCell().textContent = before ?? "–";
      tr.insertCell().textContent = after ?? "";
    }
  }

  // The check of the motion on show: the optimised one once there is one.
  showVerdict() {
    const after = this.store.get("after");
    const check = (after ?? this.store.get("before"))?.check;
    const box = $("verdict");
    box.replaceChildren();
    if (!check) return;
    const title = document.createElement("h3");
    title.textContent = `${t("physics_check")} ${t(after ? "of_optimised" : "of_keyframes")}`;
    box.append(title);
    const { lines, reasons, hidden } = verdictLines(check);
    for (const { key, ok, text } of lines) {
      const p = document.createElement("p");
      p.dataset.key = key;
      p.className = ok ? "ok" : "fails";
      p.textContent = `${ok ? "✓" : "✗"} ${text}`;
      box.append(p);
    }
    if (!reasons.length) return;
    const list = document.createElement("ul");
    for (const reason of reasons) list.append(Object.assign(document.createElement("li"), { textContent: reason }));
    if (hidden)
      list.append(Object.assign(document.createElement("li"), { textContent: `… ${hidden} ${t("more_reasons")}` }));
    box.append(list);
  }

  plotObjective() {
    const h = this.store.get("history");
    if (!h.length) return;
    this.plots.objective.set(
      h.map((p) => p.iteration),
      [{ name: t("objective"), values: h.map((p) => Math.max(p.objective, 1e-12)) }],
    );
  }

  plotTimes() {
    const [before, after] = [this.store.get("before"), this.store.get("after")];
    if (!before) return;
    const kb = before.view.keyframe_times;
    const times = [{ name: t("before"), values: kb }];
    if (after) times.push({ name: t("after"), values: after.view.keyframe_times });
    this.plots.times.set(
      kb.map((_, i) => i + 1),
      times,
    );
  }
}
