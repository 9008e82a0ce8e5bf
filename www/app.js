// Salto's page: wires the core worker, the 3-D view, the plots, the editors and the share link together.
// All physics runs in the worker (www/worker.js); this thread only draws and edits.

import { CapturePanel } from "./capture.js";
import { Core } from "./core.js";
import { Editor } from "./editor.js";
import { language, setLanguage, t } from "./i18n.js";
import { download, Plot } from "./plots.js";
import { checkState, decodeState, defaultState, encodeState } from "./share.js";
import { View3D } from "./view3d.js";

const $ = (id) => document.getElementById(id);
const STORAGE_KEY = "salto.state.v1";
const LANGUAGE_KEY = "salto.language";
const SAMPLES = 121; // samples of a motion sent to the page (plots and playback)

const app = {
  state: defaultState(),
  moves: [],
  spec: null, // the move being shown, in full (salto-move/1)
  params: null, // the valid parameter set in use
  before: null, // {report, trajectory, view} of the keyframe interpolation
  after: null, // {report, trajectory, view} of the optimisation
  live: null, // the motion of the optimisation's latest progress report
  history: [], // progress reports of the running or last optimisation
  compare: { before: null, after: null }, // body B's interpolated and optimised motions
  capture: null, // the imported capture's view, while its move is the design on show
  optimizeRequest: null, // the request of the last optimisation (the worker keeps its motion for export)
  running: false,
  playing: true,
  time: 0,
  show: "before",
  view3d: null,
  firstFrameMs: null,
  status: "starting",
};
window.salto = app; // for the end-to-end tests and the curious

const core = new Core((reason) => message(`${t("worker_restarted")} (${reason})`));
app.core = core;

// ---------- messages ----------
function message(text, kind = "error") {
  const el = $("message");
  el.hidden = !text;
  el.textContent = text || "";
  el.className = kind;
}

// ---------- state ----------
// Keeps the last state for a reload (localStorage) and the address bar's link in step with it, so a reload or a
// bookmark never brings back an older state.
let linkUpdate = null;
function save() {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(app.state));
  } catch {
    // Private windows may refuse storage; the share link still works.
  }
  clearTimeout(linkUpdate);
  linkUpdate = setTimeout(async () => history.replaceState(null, "", await encodeState(app.state)), 200);
}

function request(extra = {}) {
  const r = { move: app.state.custom ?? app.state.move, samples: SAMPLES, ...extra };
  if (app.state.params) r.params = app.state.params;
  return r;
}

async function initialState() {
  const decoded = await decodeState(location.hash);
  if (decoded.error) {
    message(`${t("link_error")}: ${decoded.error}; ${t("default_state")}`);
    return defaultState();
  }
  if (decoded.state) return decoded.state;
  try {
    const stored = JSON.parse(localStorage.getItem(STORAGE_KEY));
    if (stored && !checkState(stored)) return stored;
  } catch {
    // A corrupt stored state is ignored.
  }
  return defaultState();
}

// Loads the state's move, body and motion; `optimise` follows the state's flag.
async function load(state) {
  app.state = state;
  app.capture = null;
  app.after = null;
  app.live = null;
  app.history = [];
  app.spec = state.custom ?? (await core.call("move_spec", state.move));
  const checked = await core.call("params", state.params ? { params: state.params } : { preset: "paper" });
  if (checked.problem) throw new Error(`parameter set: ${checked.problem.message}`);
  app.params = checked.params;
  if (state.compare) {
    const b = await core.call("params", { params: state.compare });
    if (b.problem) throw new Error(`body B: ${b.problem.message}`);
    state.compare = b.params;
  }
  showParams(checked);
  showTakeoff();
  $("move").value = state.custom ? "" : state.move;
  $("model").value = state.options.model;
  $("epsilon").value = state.options.epsilon;
  $("epsilon-box").hidden = state.options.model !== "classic";
  await evaluate();
  app.editor?.reset();
  save();
  if (state.optimized) await optimise();
}

// The editor's way in: the core accepts the design (null) or names its problem; the last valid design stays.
async function applyDesign(spec) {
  const previous = { custom: app.state.custom, spec: app.spec, optimized: app.state.optimized };
  app.capture = null;
  app.state.custom = spec;
  app.spec = spec;
  app.state.optimized = false;
  try {
    const started = performance.now();
    await evaluate({ keepView: true });
    app.lastEditMs = performance.now() - started; // edit to new motion, numbers and plots on the page
    $("move").value = "";
    showTakeoff();
    save();
    return null;
  } catch (e) {
    if (e.cancelled) return null;
    Object.assign(app.state, { custom: previous.custom, optimized: previous.optimized });
    app.spec = previous.spec;
    return e.message;
  }
}

async function loadOrDefault(state) {
  try {
    await load(state);
  } catch (e) {
    if (e.cancelled) return;
    message(`${t("link_error")}: ${e.message}; ${t("default_state")}`);
    await load(defaultState());
  }
}

async function evaluate({ keepView = false } = {}) {
  app.before = await core.call("evaluate", request());
  app.after = null;
  app.live = null;
  if (!keepView) {
    app.time = 0;
    app.view3d?.frame(app.before.view);
  }
  app.view3d?.setScene(sceneOf(app.spec));
  await evaluateCompare();
  setShow("before");
  showReport();
  showMarks();
  plotAll();
}

// Body B (state.compare) on the same move: the same keyframes, its own ballistic path and loads.
async function evaluateCompare() {
  app.compare = { before: null, after: null };
  if (app.state.compare) app.compare.before = await core.call("evaluate", { ...request(), params: app.state.compare });
  showCompareStatus();
}

function showCompareStatus() {
  const b = app.compare.before?.report;
  $("compare-status").textContent = b ? `${t("compare_set")}: ${b.total_mass.toFixed(2)} kg` : t("compare_none");
}

async function setCompare(params) {
  app.state.compare = params;
  app.state.optimized = false;
  await evaluate({ keepView: true });
  if (params) setShow("compare");
  save();
}

function sceneOf(spec) {
  // A take-off far above the bed is a platform dive.
  return spec.takeoff.com_position[1] >= 3 ? "dive" : "trampoline";
}

// ---------- optimisation ----------
async function optimise() {
  if (app.running) return;
  const o = app.state.options;
  const extra = { model: o.model };
  if (o.model === "classic") extra.epsilon = o.epsilon;
  app.running = true;
  app.history = [];
  app.status = "optimising";
  setButtons();
  const started = performance.now();
  try {
    app.optimizeRequest = request(extra);
    const r = await core.call("optimize", app.optimizeRequest, (p) => {
      app.history.push(p);
      if (p.view) app.live = p.view;
      if (app.show === "before" && app.live) setShow("after");
      $("progress-line").textContent =
        `${t("optimising")}: ${t("iteration")} ${p.iteration} · ${t("objective")} ${p.objective.toExponential(3)} · ` +
        `${t("max_violation")} ${p.max_violation.toExponential(2)} · ${p.elapsed.toFixed(1)} s`;
      plotObjective();
    });
    if (app.state.compare) {
      app.compare.after = await core.call("optimize", { ...request(extra), params: app.state.compare }, (p) => {
        $("progress-line").textContent =
          `${t("compare_set")}: ${t("iteration")} ${p.iteration} · ${t("objective")} ${p.objective.toExponential(3)}`;
      });
    }
    app.after = r;
    app.live = null;
    app.state.optimized = true;
    app.status = r.report.converged ? "converged" : r.report.status;
    $("progress-line").textContent =
      `${r.report.status} · ${r.report.iterations} ${t("iterations").toLowerCase()} · ${((performance.now() - started) / 1000).toFixed(1)} s`;
    setShow("after");
    save();
  } catch (e) {
    app.live = null;
    if (e.cancelled) {
      app.status = "cancelled";
      message(t("cancelled"), "info");
      $("progress-line").textContent = t("cancelled");
    } else {
      app.status = "failed";
      message(e.message);
    }
    app.state.optimized = false;
    setShow("before");
  } finally {
    app.running = false;
    setButtons();
    showReport();
    showMarks();
    plotAll();
  }
}

function setButtons() {
  $("optimize").disabled = app.running;
  $("cancel").disabled = !app.running;
  for (const id of [
    "move",
    "model",
    "epsilon",
    "preset-paper",
    "preset-thigh",
    "scale",
    "takeoff-apply",
    "compare-thigh",
    "compare-copy",
    "compare-clear",
    "kf-add",
    "kf-dup",
    "kf-del",
    "kf-time",
    "design-load",
    "bvh-file",
    "capture-apply",
    "capture-suggest",
    "export-bvh",
  ])
    $(id).disabled = app.running;
  if (!app.running) app.editor?.refresh();
}

function setShow(which) {
  const haveAfter = !!(app.after || app.live);
  const haveB = !!app.compare.before;
  const allowed = (v) => v === "before" || (v === "compare" ? haveB : v === "capture" ? !!app.capture : haveAfter);
  const show = allowed(which) ? which : "before";
  for (const r of document.querySelectorAll("input[name=show]")) {
    r.disabled = !allowed(r.value);
    r.checked = r.value === show;
  }
  app.show = show;
}

// ---------- numbers and plots ----------
const fmt = (x, d = 3) =>
  x === undefined || x === null
    ? "–"
    : Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-2 && x !== 0)
      ? x.toExponential(d)
      : x.toFixed(d);

function showReport() {
  const b = app.before?.report;
  const a = app.after?.report;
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
    rows.push([t("max_violation"), "", fmt(a.max_violation)], [t("status"), "", a.status]);
  }
  const body = $("report").tBodies[0];
  body.innerHTML = `<tr><th></th><th>${t("before")}</th><th>${t("after")}</th></tr>`;
  for (const [name, before, after, key] of rows) {
    const tr = body.insertRow();
    if (key) tr.dataset.key = key;
    tr.insertCell().textContent = name;
    tr.insertCell().textContent = before ?? "–";
    tr.insertCell().textContent = after ?? "";
  }
}

function showMarks() {
  const marks = $("marks");
  marks.innerHTML = "";
  const v = currentView();
  if (!v) return;
  const T = v.times[v.times.length - 1];
  v.keyframe_times.forEach((tk, k) => {
    const s = document.createElement("span");
    s.style.left = `${(100 * tk) / T}%`;
    s.title = `${t("keyframe")} ${k + 1}: ${tk.toFixed(3)} s`;
    // Click selects the keyframe; dragging an interior mark of the interpolated motion retimes it (the editor
    // checks the time and keeps one undo step).
    s.addEventListener("pointerdown", (e) => {
      e.preventDefault();
      s.setPointerCapture(e.pointerId);
      const box = marks.getBoundingClientRect();
      const at = (ev) => Math.max(0, Math.min(1, (ev.clientX - box.left) / box.width)) * T;
      const draggable = app.show === "before" && !app.running && k > 0 && k < v.keyframe_times.length - 1;
      let moved = false;
      s.onpointermove = (ev) => {
        if (!draggable || Math.abs(ev.clientX - e.clientX) < 3) return;
        moved = true;
        s.style.left = `${(100 * at(ev)) / T}%`;
        $("clock").textContent = `${at(ev).toFixed(3)} s`;
      };
      s.onpointerup = (ev) => {
        s.onpointermove = s.onpointerup = null;
        app.editor?.select(k);
        if (moved) app.editor?.setTime(Number(at(ev).toFixed(3)));
      };
    });
    marks.appendChild(s);
  });
}

const plots = {};
app.plots = plots;
function makePlots() {
  plots.objective = new Plot($("plot-objective"), {
    xLabel: t("iteration"),
    yLabel: t("objective"),
    log: true,
    points: true,
  });
  plots.times = new Plot($("plot-times"), { xLabel: t("keyframe"), yLabel: t("time_s"), points: true });
  plots.rootForce = new Plot($("plot-root-force"), { xLabel: t("time_s"), yLabel: t("force_n") });
  plots.rootMoment = new Plot($("plot-root-moment"), { xLabel: t("time_s"), yLabel: t("moment_nm") });
  plots.jointForce = new Plot($("plot-joint-force"), { xLabel: t("time_s"), yLabel: t("force_n") });
  plots.jointMoment = new Plot($("plot-joint-moment"), { xLabel: t("time_s"), yLabel: t("moment_nm") });
}

const norm3 = (w, k) => Math.hypot(w[k], w[k + 1], w[k + 2]);

function series(result, pick, label) {
  return { name: label, values: result.trajectory.samples.map(pick) };
}

function plotObjective() {
  if (!app.history.length) return;
  plots.objective.set(
    app.history.map((p) => p.iteration),
    [{ name: t("objective"), values: app.history.map((p) => Math.max(p.objective, 1e-12)) }],
  );
}

function plotAll() {
  if (!app.before) return;
  const x = app.before.trajectory.samples.map((s) => s.t);
  const runs = [[app.before, t("before")]];
  if (app.after) runs.push([app.after, t("after")]);
  plots.rootForce.set(
    x,
    runs.map(([r, n]) => series(r, (s) => norm3(s.root_wrench, 0), n)),
  );
  plots.rootMoment.set(
    x,
    runs.map(([r, n]) => series(r, (s) => norm3(s.root_wrench, 3), n)),
  );
  const j = Number($("joint").value || 1);
  const jointRuns = app.compare.before ? jointPairs() : runs;
  plots.jointForce.set(
    x,
    jointRuns.map(([r, n]) => series(r, (s) => norm3(s.joint_wrenches[j], 0), n)),
  );
  plots.jointMoment.set(
    x,
    jointRuns.map(([r, n]) => series(r, (s) => norm3(s.joint_wrenches[j], 3), n)),
  );
  showCompareSummary(j);
  const kb = app.before.view.keyframe_times;
  const times = [{ name: t("before"), values: kb }];
  if (app.after) times.push({ name: t("after"), values: app.after.view.keyframe_times });
  plots.times.set(
    kb.map((_, i) => i + 1),
    times,
  );
  plotObjective();
  const joint = $("joint");
  if (!joint.options.length) {
    app.before.trajectory.segments.forEach((s, i) => {
      if (i > 0) joint.add(new Option(`${app.joints?.[i] ?? s.name} (${s.parent} → ${s.name})`, String(i)));
    });
  }
}

// Bodies A and B, interpolated and (when both ran) optimised.
function jointPairs() {
  const a = t("body_a");
  const b = t("body_b_short");
  const out = [
    [app.before, `${a} ${t("before")}`],
    [app.compare.before, `${b} ${t("before")}`],
  ];
  if (app.after && app.compare.after)
    out.push([app.after, `${a} ${t("after")}`], [app.compare.after, `${b} ${t("after")}`]);
  return out;
}

// Mean joint force and moment of A and B and their ratio (the CLI's `salto compare` summary).
function showCompareSummary(j) {
  const el = $("compare-summary");
  if (!app.compare.before) {
    el.textContent = "";
    return;
  }
  const both = app.after && app.compare.after;
  const [ra, rb] = both ? [app.after, app.compare.after] : [app.before, app.compare.before];
  const mean = (r, k) =>
    r.trajectory.samples.reduce((acc, s) => acc + norm3(s.joint_wrenches[j], k), 0) / r.trajectory.samples.length;
  const [fa, fb, ma, mb] = [mean(ra, 0), mean(rb, 0), mean(ra, 3), mean(rb, 3)];
  el.textContent =
    `${both ? t("after") : t("before")}: ${t("mean_force")} ${fa.toFixed(1)} → ${fb.toFixed(1)} N (×${(fb / fa).toFixed(3)}), ` +
    `${t("mean_moment")} ${ma.toFixed(2)} → ${mb.toFixed(2)} N·m (×${(mb / ma).toFixed(3)})`;
  app.compareRatios = { force: fb / fa, moment: mb / ma };
}

function exportCsv() {
  const parts = [
    plots.rootForce.csv("root force norm (N)"),
    plots.rootMoment.csv("root moment norm (N m)"),
    plots.jointForce.csv(`joint force norm (N), ${$("joint").selectedOptions[0]?.textContent ?? ""}`),
    plots.jointMoment.csv(`joint moment norm (N m), ${$("joint").selectedOptions[0]?.textContent ?? ""}`),
    plots.times.csv("keyframe times (s)"),
    plots.objective.csv("objective per iteration"),
  ];
  download(`salto-${app.spec?.id ?? "motion"}.csv`, `${parts.filter(Boolean).join("\n\n")}\n`);
}

// ---------- body parameters ----------
const FIELDS = ["mass", "inertia0", "inertia1", "inertia2", "length"];

function showParams(checked) {
  $("total-mass").textContent = checked.total_mass.toFixed(2);
  $("stature").textContent = checked.stature.toFixed(3);
  $("params-problem").hidden = true;
  const body = $("params").tBodies[0];
  body.innerHTML = "";
  for (const s of checked.params.segments) {
    const tr = body.insertRow();
    tr.dataset.segment = s.name;
    tr.insertCell().textContent = s.name;
    const values = [s.mass, ...s.inertia, s.length];
    FIELDS.forEach((f, k) => {
      const input = document.createElement("input");
      input.type = "number";
      input.step = "any";
      input.value = values[k];
      input.dataset.field = f;
      input.addEventListener("change", editParams);
      tr.insertCell().appendChild(input);
    });
  }
}

function paramsFromTable() {
  const p = structuredClone(app.params);
  for (const tr of $("params").tBodies[0].rows) {
    const s = p.segments.find((x) => x.name === tr.dataset.segment);
    const v = [...tr.querySelectorAll("input")].map((i) => (i.value.trim() === "" ? NaN : Number(i.value)));
    [s.mass, s.inertia[0], s.inertia[1], s.inertia[2], s.length] = v;
  }
  return p;
}

async function setParams(checked) {
  if (checked.problem) {
    const pr = checked.problem;
    const el = $("params-problem");
    el.hidden = false;
    el.textContent = pr.message;
    for (const i of $("params").querySelectorAll("input")) i.classList.remove("invalid");
    const row = [...$("params").tBodies[0].rows].find((r) => r.dataset.segment === pr.segment);
    const field = pr.field === "inertia" ? "inertia0" : pr.field;
    const input = row?.querySelector(`input[data-field="${field}"]`);
    if (input) {
      input.classList.add("invalid");
      input.title = pr.message;
    } else if (row) {
      for (const i of row.querySelectorAll("input")) i.classList.add("invalid");
    }
    return; // the last valid body stays in use
  }
  app.params = checked.params;
  app.state.params = checked.params;
  app.state.optimized = false;
  showParams(checked);
  await evaluate();
  save();
}

async function editParams() {
  // NaN is not JSON: an empty or non-numeric field is sent as a string so the check names it.
  const p = paramsFromTable();
  const text = JSON.stringify(p, (_k, v) => (typeof v === "number" && !Number.isFinite(v) ? "not a number" : v));
  try {
    await setParams(await core.call("params", { params: JSON.parse(text) }));
  } catch (e) {
    const el = $("params-problem");
    el.hidden = false;
    el.textContent = e.message;
  }
}

// ---------- take-off ----------
function gravity() {
  return Math.abs(app.params?.gravity?.[1] ?? -9.81);
}

function showTakeoff() {
  const s = app.spec;
  for (let k = 0; k < 3; k++) {
    $(`p${k}`).value = s.takeoff.com_position[k];
    $(`v${k}`).value = s.takeoff.com_velocity[k];
  }
  $("flight").value = s.flight_time;
  $("takeoff-problem").hidden = true;
  updateFlight();
}

function updateFlight() {
  const y0 = Number($("p1").value);
  const vy = Number($("v1").value);
  const T = Number($("flight").value);
  const g = gravity();
  const peak = vy > 0 ? y0 + (vy * vy) / (2 * g) : y0;
  $("peak").textContent = Number.isFinite(peak) ? peak.toFixed(2) : "–";
  const landing = y0 + vy * T - 0.5 * g * T * T;
  $("landing").textContent = Number.isFinite(landing) ? landing.toFixed(2) : "–";
}

async function applyTakeoff() {
  const p = [0, 1, 2].map((k) => Number($(`p${k}`).value));
  const v = [0, 1, 2].map((k) => Number($(`v${k}`).value));
  const T = Number($("flight").value);
  const problem = $("takeoff-problem");
  if (![...p, ...v].every(Number.isFinite)) {
    problem.hidden = false;
    problem.textContent = "every take-off component must be a number";
    return;
  }
  if (!(T > 0.1 && T < 10)) {
    problem.hidden = false;
    problem.textContent = "the flight time must be between 0.1 and 10 s";
    return;
  }
  const spec = structuredClone(app.spec);
  const scale = T / spec.flight_time;
  spec.keyframes.forEach((k, i) => {
    k.t = i === spec.keyframes.length - 1 ? T : k.t * scale;
  });
  spec.flight_time = T;
  spec.takeoff = { com_position: p, com_velocity: v };
  const previous = { custom: app.state.custom, spec: app.spec };
  app.state.custom = spec;
  app.spec = spec;
  app.state.optimized = false;
  try {
    await evaluate();
    problem.hidden = true;
    save();
  } catch (e) {
    app.state.custom = previous.custom;
    app.spec = previous.spec;
    problem.hidden = false;
    problem.textContent = e.message;
  }
}

// ---------- playback ----------
function currentView() {
  if (app.show === "capture" && app.capture) return app.capture;
  if (app.show === "compare") return (app.after ?? app.before)?.view;
  if (app.show === "before" || !(app.after || app.live)) return app.before?.view;
  return app.live ?? app.after.view;
}

// The motion drawn beside the main one: the interpolation (side by side) or body B.
function otherView() {
  if (app.show === "both" || app.show === "capture") return app.before.view;
  if (app.show === "compare") return ((app.after && app.compare.after) || app.compare.before)?.view ?? null;
  return null;
}

function duration() {
  const v = currentView();
  return v ? v.times[v.times.length - 1] : 1;
}

function stepFrame(dir) {
  const v = currentView();
  if (!v) return;
  app.playing = false;
  const n = v.times.length - 1;
  const f = Math.round((app.time / duration()) * n) + dir;
  app.time = (Math.max(0, Math.min(n, f)) / n) * duration();
}

let last = performance.now();
function tick(now) {
  const dt = (now - last) / 1000;
  last = now;
  const T = duration();
  if (app.playing && !$("timeline").matches(":active")) {
    app.time += dt * Number($("speed").value);
    if (app.time > T) {
      if ($("loop").checked) app.time %= T;
      else {
        app.time = T;
        app.playing = false;
      }
    }
    $("timeline").value = String(Math.round((1000 * app.time) / T));
  }
  $("play").textContent = app.playing ? "❚❚" : "▶";
  $("clock").textContent = `${app.time.toFixed(2)} s`;
  const v = currentView();
  if (app.view3d && v) {
    try {
      const f = (app.time / T) * (v.times.length - 1);
      const other = otherView();
      app.view3d.draw(v, other, f);
      placeHandle();
      if (app.firstFrameMs === null) {
        app.firstFrameMs = performance.now();
        $("timing").textContent =
          `${app.view3d.backend} (${app.view3d.adapter}) · ${t("first_frame")} ${Math.round(app.firstFrameMs)} ms`;
      }
    } catch (e) {
      message(`${t("renderer_failed")}: ${e.message || e}`);
      app.view3d = null;
    }
  }
  requestAnimationFrame(tick);
}

// ---------- the 3-D view's joint picking and drag handle ----------
const designOpen = () => !$("panel-design").hidden;

// The ring sits on the selected joint (the proximal joint of the segment it moves) while the Design tab is open.
function placeHandle() {
  const el = $("joint-handle");
  const segment = app.joints?.indexOf(app.editor?.joint) ?? -1;
  const points = segment >= 0 && designOpen() && !app.running ? app.view3d.segmentPoints(segment) : null;
  const at = points && app.view3d.screenOf(segment === 0 ? points.centre : points.joint);
  el.hidden = !(at && at.depth > 0 && at.depth < 1);
  if (!el.hidden) {
    el.style.left = `${at.x}px`;
    el.style.top = `${at.y}px`;
  }
}

function wireHandle() {
  const el = $("joint-handle");
  let from = null;
  el.addEventListener("pointerdown", (e) => {
    e.preventDefault();
    e.stopPropagation();
    el.setPointerCapture(e.pointerId);
    from = { x: e.clientX, y: e.clientY };
    app.playing = false;
    app.editor.beginHandleDrag();
  });
  el.addEventListener("pointermove", (e) => from && app.editor.handleDrag(e.clientX - from.x, e.clientY - from.y));
  const end = (e) => {
    if (!from) return;
    const click = Math.hypot(e.clientX - from.x, e.clientY - from.y) < 4;
    from = null;
    app.editor.endHandleDrag();
    // A click on the ring picks what lies under it, as a click on the athlete does.
    const segment = click ? app.view3d.pick(e.clientX, e.clientY) : -1;
    if (segment >= 0) app.editor.selectJoint(app.joints[segment]);
  };
  el.addEventListener("pointerup", end);
  el.addEventListener("pointercancel", end);
}

// ---------- wiring ----------
function wire() {
  $("move").addEventListener("change", () => {
    message("");
    loadOrDefault({ ...app.state, move: $("move").value, custom: null, optimized: false });
  });
  $("model").addEventListener("change", () => {
    app.state.options.model = $("model").value;
    $("epsilon-box").hidden = app.state.options.model !== "classic";
    save();
  });
  $("epsilon").addEventListener("change", () => {
    const e = Number($("epsilon").value);
    if (e > 0 && Number.isFinite(e)) {
      app.state.options.epsilon = e;
      save();
    } else message("epsilon must be a positive number");
  });
  $("optimize").addEventListener("click", () => {
    message("");
    optimise();
  });
  $("cancel").addEventListener("click", () => core.cancel());
  $("share").addEventListener("click", async () => {
    clearTimeout(linkUpdate);
    const hash = await encodeState(app.state);
    history.replaceState(null, "", hash);
    try {
      await navigator.clipboard.writeText(location.href);
      message(t("copied"), "info");
    } catch {
      message(location.href, "info");
    }
  });
  $("lang").addEventListener("click", () => {
    setLanguage(language() === "en" ? "zh" : "en");
    $("lang").textContent = language() === "en" ? "中文" : "English";
    localStorage.setItem(LANGUAGE_KEY, language());
    fillMoves();
    makePlots();
    showReport();
    plotAll();
    app.editor?.refresh();
  });
  for (const b of document.querySelectorAll("#views button"))
    b.addEventListener("click", () => app.view3d?.preset(b.dataset.view));
  for (const r of document.querySelectorAll("input[name=show]")) {
    r.addEventListener("change", () => {
      setShow(r.value);
      showMarks();
    });
  }
  for (const b of document.querySelectorAll("#tabs button")) {
    b.addEventListener("click", () => {
      for (const x of document.querySelectorAll("#tabs button")) x.classList.toggle("active", x === b);
      for (const p of document.querySelectorAll(".panel")) p.hidden = p.id !== `panel-${b.dataset.tab}`;
    });
  }
  $("play").addEventListener("click", () => (app.playing = !app.playing));
  $("timeline").addEventListener("input", () => {
    app.playing = false;
    app.time = (Number($("timeline").value) / 1000) * duration();
  });
  $("joint").addEventListener("change", plotAll);
  $("csv").addEventListener("click", exportCsv);
  $("preset-paper").addEventListener("click", async () => {
    app.state.params = null;
    await setParams(await core.call("params", { preset: "paper" }));
    app.state.params = null;
    save();
  });
  $("preset-thigh").addEventListener("click", async () => setParams(await core.call("params", { preset: "thigh+50" })));
  $("compare-thigh").addEventListener("click", async () =>
    setCompare((await core.call("params", { preset: "thigh+50" })).params),
  );
  $("compare-copy").addEventListener("click", () => setCompare(structuredClone(app.params)));
  $("compare-clear").addEventListener("click", () => setCompare(null));
  $("scale").addEventListener("click", async () => {
    const r = { params: app.params, height: Number($("scale-height").value), mass: Number($("scale-mass").value) };
    try {
      await setParams(await core.call("params", r));
    } catch (e) {
      message(e.message);
    }
  });
  for (const id of ["p0", "p1", "p2", "v0", "v1", "v2", "flight"]) $(id).addEventListener("input", updateFlight);
  $("takeoff-apply").addEventListener("click", applyTakeoff);
  document.addEventListener("keydown", (e) => {
    if (e.target.closest("input, select, textarea")) return;
    if (e.code === "Space") {
      e.preventDefault();
      app.playing = !app.playing;
    } else if (e.code === "ArrowRight" || e.code === "ArrowLeft") {
      e.preventDefault();
      stepFrame(e.code === "ArrowRight" ? 1 : -1);
    }
  });
  window.addEventListener("hashchange", async () => {
    const d = await decodeState(location.hash);
    if (d.error) message(`${t("link_error")}: ${d.error}; ${t("default_state")}`);
    if (d.state || d.error) loadOrDefault(d.state ?? defaultState());
  });
}

function fillMoves() {
  const sel = $("move");
  sel.innerHTML = "";
  for (const m of app.moves) {
    const name = language() === "zh" && m.name_zh ? m.name_zh : m.name;
    sel.add(new Option(`${m.id} · ${name} (${m.keyframes} ${t("keyframes")})`, m.id));
  }
  sel.add(new Option("—", ""));
  sel.options[sel.options.length - 1].hidden = true;
  sel.value = app.state.custom ? "" : app.state.move;
}

async function main() {
  const lang = localStorage.getItem(LANGUAGE_KEY) ?? "en";
  setLanguage(lang);
  $("lang").textContent = language() === "en" ? "中文" : "English";
  makePlots();
  wire();
  wireHandle();
  setButtons();
  const viewReady = View3D.open($("view")).then(
    (v) => {
      app.view3d = v;
      v.onPick = (segment) => designOpen() && app.editor?.selectJoint(app.joints[segment]);
      $("backend").textContent = v.backend;
      if (app.before) {
        v.frame(app.before.view);
        v.setScene(sceneOf(app.spec));
      }
    },
    (e) => {
      $("backend").textContent = "–";
      message(`${t("renderer_failed")}: ${e.message || e}`);
    },
  );
  requestAnimationFrame(tick);
  app.moves = await core.call("moves");
  app.joints = await core.call("joints");
  fillMoves();
  const state = await initialState();
  await loadOrDefault(state);
  app.editor = new Editor({
    joints: app.joints,
    getSpec: () => app.spec,
    apply: applyDesign,
    onSelect: (time) => {
      app.playing = false;
      app.time = time;
    },
  });
  app.editor.reset();
  app.capturePanel = new CapturePanel({
    core,
    adopt: (spec) => app.editor.replace(spec),
    getTime: () => app.time,
    getSpec: () => app.spec,
    exportRequest: () => {
      const optimized = !!app.after && ["after", "both"].includes(app.show);
      return { request: optimized ? app.optimizeRequest : request(), optimized };
    },
    onImported: (r) => {
      app.capture = r.capture_view;
      setShow("capture");
      showMarks();
      app.time = 0;
    },
  });
  if (app.status === "starting") app.status = "ready";
  await viewReady;
}

main().catch((e) => message(e.message || String(e)));
