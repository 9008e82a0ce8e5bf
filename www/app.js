// Salto's page: start-up, the top bar (move, model, Optimise, Cancel, share, language), the tabs, and the actions
// that ask the worker for motions. The panels own their controls and redraw from the state store (state.js); all
// physics runs in the worker (worker.js); this thread only draws and edits.
import { BodyPanel } from "./body.js";
import { CapturePanel } from "./capture.js";
import { Clip, FRAME_STEP } from "./clip.js";
import { Core } from "./core.js";
import { $, withDetail } from "./dom.js";
import { Editor } from "./editor.js";
import { ForcesPanel } from "./forces.js";
import { fill, language, setLanguage, t } from "./i18n.js";
import { iterationCount, NumbersPanel, statusWords } from "./numbers.js";
import { Playback } from "./playback.js";
import { downloadBlob, onPlotSeek, setPlayhead } from "./plots.js";
import { moveProblemText, paramProblemText } from "./problems.js";
import {
  encodeFrames,
  frameEncoding,
  frameTimes,
  recordCanvas,
  VIDEO_FPS,
  videoExtension,
  videoType,
} from "./recorder.js";
import { decodeState, defaultState, validEpsilon } from "./share.js";
import { optimiseOnLoad, persist, Store, shownLabels, shownViews, startingDoc } from "./state.js";
import { TakeoffPanel } from "./takeoff.js";
import { LAYERS, View3D } from "./view3d.js";

const LANGUAGE_KEY = "salto.language";
const SAMPLES = 121; // samples of a motion sent to the page (plots and playback)
// Controls of the top bar that wait while an optimisation runs.
const TOP_CONTROLS = ["move", "model", "epsilon"];

const store = new Store();
const core = new Core((reason) => message(`${t("worker_restarted")} (${reason})`));
const page = { view3d: null, firstFrameMs: null, lastEditMs: null, panels: {} };
const flushLink = persist(store, storage(), (hash) => history.replaceState(null, "", hash));

function storage() {
  try {
    return window.localStorage;
  } catch {
    return null; // storage refused: links still work
  }
}

function message(text, kind = "error") {
  const el = $("message");
  el.hidden = !text;
  el.textContent = text || "";
  el.className = kind;
}

// ---------- asking the worker ----------
function request(extra = {}, doc = store.get("doc")) {
  const r = { move: doc.custom ?? doc.move, samples: SAMPLES, ...extra };
  if (doc.params) r.params = doc.params;
  return r;
}

// The keyframe interpolations of a doc's move for its body and body B's (null without one), both asked at once.
function interpolations(doc) {
  return Promise.all([
    core.call("evaluate", request({}, doc)),
    doc.compare ? core.call("evaluate", { ...request({}, doc), params: doc.compare }) : null,
  ]);
}

// The keyframe interpolation of the doc's move (and body B's), shown from take-off unless keepView; `motions`:
// [before, body B's before] when they came already.
async function evaluate({ keepView = false, motions = null } = {}) {
  const [before, compareBefore] = motions ?? (await interpolations(store.get("doc")));
  store.set({ before, after: null, live: null, compare: { before: compareBefore, after: null }, show: "before" });
  if (!keepView) {
    page.playback.seek(0);
    page.view3d?.frame(before.view);
  }
  page.view3d?.setScene(before.view.scene);
}

// What loading a doc asks of the worker, all at once so that the worker works through the queue while the page is
// busy (its start, the renderer's): the move, the body, body B and the keyframe interpolations.
function ask(doc) {
  const settled = (p) => Promise.allSettled([p]).then(([r]) => r);
  return {
    spec: settled(doc.custom ?? core.call("move_spec", doc.move)),
    body: settled(core.call("params", doc.params ? { params: doc.params } : { preset: "paper" })),
    compare: settled(doc.compare ? core.call("params", { params: doc.compare }) : null),
    motions: settled(interpolations(doc)),
  };
}

// The value of a settled request, or its failure thrown.
function answer({ status, value, reason }) {
  if (status === "rejected") throw reason;
  return value;
}

// Loads a doc's move, body and motion; optimises when the doc says it was optimised. `asked`: ask(doc) when the
// requests went out earlier.
async function load(doc, asked = ask(doc)) {
  store.set({ doc, capture: null, after: null, live: null, history: [] });
  const spec = answer(await asked.spec);
  const body = answer(await asked.body);
  if (body.problem) throw new Error(`${t("param_set")}: ${paramProblemText(body.problem)}`);
  if (doc.compare) {
    const b = answer(await asked.compare);
    if (b.problem) throw new Error(`${t("body_b")}: ${paramProblemText(b.problem)}`);
    doc.compare = b.params;
  }
  store.set({ spec, body, params: body.params });
  showTopBar();
  await evaluate({ motions: answer(await asked.motions) });
  page.panels.design?.reset();
  store.set({ doc });
  if (optimiseOnLoad(doc, spec)) await optimise();
  else if (doc.optimized) {
    store.editDoc((d) => {
      d.optimized = false;
    });
    message(`${t("optimise_not_started")} (${spec.keyframes.length} ${t("keyframes")})`, "info");
  }
}

async function loadOrDefault(doc, asked = undefined) {
  try {
    await load(doc, asked);
  } catch (e) {
    if (e.cancelled) return;
    const why = doc.custom ? await refusalText(doc.custom, e.message) : e.message;
    message(`${t("link_error")}: ${why}; ${t("default_state")}`);
    await load(defaultState());
  }
}

// A new move (edited keyframes, a new take-off, an imported capture): null when the core accepts it, else its
// message, and the last valid move stays.
async function applySpec(spec, { keepView = true } = {}) {
  const doc = store.get("doc");
  const previous = { custom: doc.custom, spec: store.get("spec"), optimized: doc.optimized };
  store.editDoc((d) => Object.assign(d, { custom: spec, optimized: false }));
  store.set({ capture: null, spec });
  try {
    const started = performance.now();
    await evaluate({ keepView });
    page.lastEditMs = performance.now() - started; // edit to new motion, numbers and plots on the page
    showTopBar();
    return null;
  } catch (e) {
    if (e.cancelled) return null;
    store.editDoc((d) => Object.assign(d, { custom: previous.custom, optimized: previous.optimized }));
    store.set({ spec: previous.spec });
    return await refusalText(spec, e.message);
  }
}

// Why the core refused a move, in the page's words: its problem as data from the core, else `fallback` (the
// core's message, for a refusal that is not the move's).
async function refusalText(spec, fallback) {
  try {
    const c = await core.call("move_check", spec);
    return c.problem ? moveProblemText(c.problem, c.message) : fallback;
  } catch {
    return fallback;
  }
}

// A checked parameter set becomes the body (preset: the paper's, which links carry as no parameter set).
async function setBody(checked, { preset = false } = {}) {
  store.editDoc((d) => Object.assign(d, { params: preset ? null : checked.params, optimized: false }));
  store.set({ body: checked, params: checked.params });
  await evaluate();
}

async function setCompare(params) {
  store.editDoc((d) => Object.assign(d, { compare: params, optimized: false }));
  await evaluate({ keepView: true });
  if (params) store.set({ show: "compare" });
}

function progressLine(text) {
  $("progress-line").textContent = text;
}

async function optimise() {
  if (store.get("running")) return;
  const o = store.get("doc").options;
  const extra = { model: o.model };
  if (o.model === "classic") extra.epsilon = o.epsilon;
  store.set({ running: true, history: [], status: "optimising" });
  const started = performance.now();
  // Said at once and counted up until the solver's first iteration reports (the physical model's first takes
  // seconds: it scans the take-off spin before it iterates).
  const waiting = () =>
    progressLine(
      `${t("optimising")} · ${t(`model_${o.model}`)} · ${((performance.now() - started) / 1000).toFixed(1)} s`,
    );
  waiting();
  const ticker = setInterval(waiting, 250);
  const stopTicker = () => clearInterval(ticker);
  try {
    const optimizeRequest = request(extra);
    store.set({ optimizeRequest });
    const r = await core.call("optimize", optimizeRequest, (p) => {
      stopTicker();
      const patch = { history: [...store.get("history"), p] };
      if (p.view) patch.live = p.view;
      if (store.get("show") === "before" && (patch.live ?? store.get("live"))) patch.show = "after";
      store.set(patch);
      progressLine(
        `${t("optimising")}: ${t("iteration")} ${p.iteration} · ${t("objective")} ${p.objective.toExponential(3)} · ` +
          `${t("max_violation")} ${p.max_violation.toExponential(2)} · ${p.elapsed.toFixed(1)} s`,
      );
    });
    const doc = store.get("doc");
    let compareAfter = null;
    if (doc.compare) {
      compareAfter = await core.call("optimize", { ...request(extra), params: doc.compare }, (p) =>
        progressLine(
          `${t("compare_set")}: ${t("iteration")} ${p.iteration} · ${t("objective")} ${p.objective.toExponential(3)}`,
        ),
      );
    }
    store.editDoc((d) => {
      d.optimized = true;
    });
    store.set({
      after: r,
      live: null,
      compare: { ...store.get("compare"), after: compareAfter },
      status: r.report.status,
      show: "after",
    });
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    progressLine(`${statusWords(r.report.status)} · ${iterationCount(r.report.iterations)} · ${seconds} s`);
  } catch (e) {
    if (e.cancelled) {
      message(t("cancelled"), "info");
      progressLine(t("cancelled"));
    } else message(e.message);
    store.editDoc((d) => {
      d.optimized = false;
    });
    store.set({ live: null, status: e.cancelled ? "cancelled" : "failed", show: "before" });
  } finally {
    stopTicker();
    store.set({ running: false });
  }
}

// ---------- the top bar ----------
function showTopBar() {
  const doc = store.get("doc");
  showMovePick(doc);
  $("model").value = doc.options.model;
  $("epsilon").value = doc.options.epsilon;
  $("epsilon-box").hidden = doc.options.model !== "classic";
}

function fillMoves() {
  const sel = $("move");
  sel.innerHTML = "";
  for (const m of page.moves) {
    const name = language() === "zh" && m.name_zh ? m.name_zh : m.name;
    sel.add(new Option(`${m.id} · ${name} (${m.keyframes} ${t("keyframes")})`, m.id));
  }
  // An edited or imported move: its own entry, named after the move it came from, picked only by editing.
  const edited = new Option("", "");
  edited.hidden = true;
  sel.add(edited);
  showMovePick(store.get("doc"));
}

// The picker shows the move on show: a shipped one by its entry, an edited one as "M5 (edited)".
function showMovePick(doc) {
  const sel = $("move");
  const edited = sel.options[sel.options.length - 1];
  if (edited) edited.textContent = `${doc.custom?.id || doc.move} (${t("edited")})`;
  sel.value = doc.custom ? "" : doc.move;
}

function wireTopBar() {
  $("move").addEventListener("change", () => {
    message("");
    loadOrDefault({ ...store.get("doc"), move: $("move").value, custom: null, optimized: false });
  });
  $("model").addEventListener("change", () => {
    store.editDoc((d) => {
      d.options.model = $("model").value;
    });
    showTopBar();
  });
  $("epsilon").addEventListener("change", () => {
    const e = Number($("epsilon").value);
    if (validEpsilon(e)) {
      store.editDoc((d) => {
        d.options.epsilon = e;
      });
    } else message("epsilon must be a positive number");
  });
  $("optimize").addEventListener("click", () => {
    message("");
    optimise();
  });
  $("cancel").addEventListener("click", () => core.cancel());
  $("share").addEventListener("click", async () => {
    await flushLink();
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
    storage()?.setItem(LANGUAGE_KEY, language());
    fillMoves();
    store.set({ language: language() });
  });
  const tabs = [...document.querySelectorAll("#tabs button")];
  const openTab = (b) => {
    for (const x of tabs) {
      x.classList.toggle("active", x === b);
      x.setAttribute("aria-selected", String(x === b));
      x.tabIndex = x === b ? 0 : -1;
    }
    for (const p of document.querySelectorAll(".panel")) p.hidden = p.id !== `panel-${b.dataset.tab}`;
  };
  for (const b of tabs) {
    b.addEventListener("click", () => openTab(b));
    // The tab list's keys: left and right move between tabs (and open the one reached), Home and End to the ends.
    b.addEventListener("keydown", (e) => {
      const i = tabs.indexOf(b);
      const to = { ArrowRight: i + 1, ArrowLeft: i - 1, Home: 0, End: tabs.length - 1 }[e.key];
      if (to === undefined) return;
      e.preventDefault();
      const next = tabs[(to + tabs.length) % tabs.length];
      openTab(next);
      next.focus();
    });
  }
  openTab(tabs.find((b) => b.classList.contains("active")) ?? tabs[0]);
  for (const b of document.querySelectorAll("#views button")) {
    b.addEventListener("click", () => page.view3d?.preset(b.dataset.view));
  }
  for (const box of document.querySelectorAll("#layers input")) {
    box.checked = LAYERS[box.dataset.layer];
    box.addEventListener("change", () => {
      page.view3d?.setLayer(box.dataset.layer, box.checked);
      if (box.dataset.layer === "follow" && !box.checked) page.view3d?.frame(shownViews(store.state)[0]);
    });
  }
  store.subscribe(["running"], (s) => {
    $("optimize").disabled = s.running;
    $("cancel").disabled = !s.running;
    for (const id of TOP_CONTROLS) $(id).disabled = s.running;
  });
  // Undo and redo from the keyboard, wherever the focus is but in a text field (which keeps its own undo).
  document.addEventListener("keydown", (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const el = document.activeElement;
    if (el?.tagName === "TEXTAREA" || (el?.tagName === "INPUT" && !["range", "checkbox", "radio"].includes(el.type)))
      return;
    const key = e.key.toLowerCase();
    const editor = page.panels.design;
    if (!editor || store.get("running")) return;
    if (key === "z" && !e.shiftKey) editor.undoStep();
    else if ((key === "z" && e.shiftKey) || key === "y") editor.redoStep();
    else return;
    e.preventDefault();
  });
  window.addEventListener("hashchange", async () => {
    const d = await decodeState(location.hash);
    if (d.error) message(`${t("link_error")}: ${d.error}; ${t("default_state")}`);
    if (d.state || d.error) loadOrDefault(d.state ?? defaultState());
  });
}

// ---------- stills and videos of the view ----------
// The export line says `words()`, again whenever the language changes.
function exportStatus(words) {
  page.exportWords = typeof words === "function" ? words : () => words;
  $("export-status").textContent = page.exportWords();
}

async function savePng() {
  if (!page.view3d) return exportStatus(t("no_view"));
  const name = `${store.get("spec")?.id ?? "salto"}-${page.playback.time.toFixed(2)}s.png`;
  page.lastStill = await page.view3d.still();
  downloadBlob(name, page.lastStill);
  exportStatus(() => `${t("png_saved")}: ${name}`);
}

// A video of the motion on show from take-off, at the speed on show: frame by frame where the browser encodes so
// (each frame drawn at its own time, so the video lasts the motion's time), else recorded in real time while the
// motion plays once, loop off. The playback's state (time, loop, playing) comes back afterwards.
async function recordVideo() {
  if (!page.view3d || page.recording) return exportStatus(() => (page.view3d ? "" : t("no_view")));
  const canvas = page.view3d.canvas;
  const encoding = await frameEncoding(canvas.width, canvas.height);
  const type = encoding ? null : videoType();
  if (!encoding && !type) return exportStatus(() => t("video_unsupported"));
  const pb = page.playback;
  const kept = { time: pb.time, playing: pb.playing, loop: $("loop").checked };
  const speed = Number($("speed").value);
  const duration = pb.duration();
  page.recording = new AbortController();
  $("video-cancel").hidden = false;
  $("export-video").disabled = true;
  const started = performance.now();
  const recording = (share) =>
    exportStatus(() => `${t(encoding ? "recording" : "recording_live")}: ${Math.round(100 * share)} %`);
  try {
    let blob;
    let seconds;
    if (encoding) {
      pb.playing = false;
      page.drawingFrames = true;
      const times = frameTimes(duration / speed);
      blob = await encodeFrames(canvas, {
        encoding,
        times,
        signal: page.recording.signal,
        onProgress: recording,
        draw: (t) => {
          pb.seek(t * speed);
          const [main, other] = shownViews(store.state);
          page.view3d.draw(main, other, pb.advance(0));
        },
      });
      seconds = times.length / VIDEO_FPS;
    } else {
      $("loop").checked = false;
      pb.seek(0);
      pb.playing = true;
      blob = await recordCanvas(canvas, {
        type,
        signal: page.recording.signal,
        progress: () => ({ share: pb.time / duration, done: !pb.playing }),
        onProgress: recording,
      });
      seconds = (performance.now() - started) / 1000;
    }
    page.lastVideo = blob;
    page.lastVideoMove = store.get("spec")?.id ?? null;
    const name = `${store.get("spec")?.id ?? "salto"}.${encoding ? encoding.container : videoExtension(type)}`;
    downloadBlob(name, blob);
    const made = ((performance.now() - started) / 1000).toFixed(1);
    exportStatus(() =>
      fill(t("video_saved_as"), { name, mb: (blob.size / 1e6).toFixed(2), seconds: seconds.toFixed(2), made }),
    );
  } catch (e) {
    exportStatus(() => (e.name === "AbortError" ? t("video_cancelled") : `${e.message || e}`));
  } finally {
    page.recording = null;
    page.drawingFrames = false;
    $("video-cancel").hidden = true;
    $("export-video").disabled = false;
    $("loop").checked = kept.loop;
    pb.seek(kept.time);
    pb.playing = kept.playing;
  }
}

// ---------- the athlete's own video beside the model ----------
function showClipOffset() {
  $("clip-offset").value = page.clip.offset.toFixed(3);
}

function wireClip() {
  page.clip = new Clip($("clip"));
  $("clip-file").addEventListener("change", async () => {
    const file = $("clip-file").files[0];
    if (!file) return;
    try {
      await page.clip.load(file);
      $("clip-box").hidden = false;
      $("stage").classList.add("with-clip");
      showClipOffset();
      message("");
    } catch (e) {
      message(`${file.name}: ${t("clip_failed")} (${e.message})`);
    }
  });
  const nudge = (frames) => {
    page.clip.offset = Math.max(0, page.clip.offset + frames * FRAME_STEP);
    showClipOffset();
  };
  $("clip-offset").addEventListener("change", () => {
    const s = Number($("clip-offset").value);
    if (Number.isFinite(s) && s >= 0) page.clip.offset = s;
    showClipOffset();
  });
  $("clip-over").addEventListener("change", () => $("stage").classList.toggle("clip-over", $("clip-over").checked));
  $("clip-back").addEventListener("click", () => nudge(-1));
  $("clip-forward").addEventListener("click", () => nudge(1));
  $("clip-close").addEventListener("click", () => {
    page.clip.close();
    $("clip-box").hidden = true;
    $("stage").classList.remove("with-clip", "clip-over");
    $("clip-over").checked = false;
    $("clip-file").value = "";
  });
}

function wireExports() {
  store.subscribe(["language"], () => page.exportWords && exportStatus(page.exportWords));
  $("export-png").addEventListener("click", () => savePng());
  $("export-video").addEventListener("click", () => recordVideo());
  $("video-cancel").addEventListener("click", () => page.recording?.abort());
}

// ---------- the 3-D view: drawing, joint picking and the drag handle ----------
const designOpen = () => !$("panel-design").hidden;

let last = performance.now();
function tick(now) {
  const f = page.playback.advance((now - last) / 1000);
  setPlayhead(page.playback.time);
  page.clip?.sync(page.playback.time, page.playback.playing, Number($("speed").value));
  last = now;
  const [main, other] = shownViews(store.state);
  // While a video is made frame by frame, it draws every frame itself: a second drawing here would only halve its
  // speed.
  if (page.view3d && main && f !== null && !page.drawingFrames) {
    try {
      page.view3d.draw(main, other, f);
      placeHandle();
      placeLabels();
      if (page.firstFrameMs === null) {
        page.firstFrameMs = performance.now();
        $("timing").textContent =
          `${withDetail(page.view3d.backend, page.view3d.adapter)} · ${t("first_frame")} ${Math.round(page.firstFrameMs)} ms`;
      }
    } catch (e) {
      message(`${t("renderer_failed")}: ${e.message || e}`);
      page.view3d = null;
    }
  }
  requestAnimationFrame(tick);
}

// With two figures drawn, each carries its name (before/after, A/B, capture/keyframes) above it.
function placeLabels() {
  const points = page.view3d.labelPoints;
  const names = points && shownLabels(store.get("show"));
  for (const k of [0, 1]) {
    const el = $(`figure-label-${k}`);
    const at = names && page.view3d.screenOf(points[k]);
    el.hidden = !at || at.depth <= 0 || at.depth >= 1;
    if (el.hidden) continue;
    el.textContent = t(names[k]);
    Object.assign(el.style, { left: `${at.x}px`, top: `${Math.max(at.y, 16)}px` });
  }
}

// The ring sits on the selected joint (the proximal joint of the segment it moves) while the Design tab is open.
function placeHandle() {
  const el = $("joint-handle");
  const editor = page.panels.design;
  const segment = page.joints?.indexOf(editor?.joint) ?? -1;
  const points = segment >= 0 && designOpen() && !store.get("running") ? page.view3d.segmentPoints(segment) : null;
  const at = points && page.view3d.screenOf(segment === 0 ? points.centre : points.joint);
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
    page.playback.pause();
    page.panels.design.beginHandleDrag();
  });
  el.addEventListener(
    "pointermove",
    (e) => from && page.panels.design.handleDrag(e.clientX - from.x, e.clientY - from.y),
  );
  const end = (e) => {
    if (!from) return;
    const click = Math.hypot(e.clientX - from.x, e.clientY - from.y) < 4;
    from = null;
    page.panels.design.endHandleDrag();
    // A click on the ring picks what lies under it, as a click on the athlete does.
    const segment = click ? page.view3d.pick(e.clientX, e.clientY) : -1;
    if (segment >= 0) page.panels.design.selectJoint(page.joints[segment]);
  };
  el.addEventListener("pointerup", end);
  el.addEventListener("pointercancel", end);
}

// ---------- what the end-to-end tests may read and do (nothing else of the page's internals) ----------
function testFacade() {
  const s = store.state;
  return {
    status: () => s.status,
    ready: () => s.status !== "starting" && page.firstFrameMs !== null,
    firstFrameMs: () => page.firstFrameMs,
    frames: () => [page.view3d?.frames ?? 0, page.view3d?.drawMs ?? 0],
    running: () => s.running,
    report: (which) => s[which]?.report ?? null,
    check: (which) => s[which]?.check ?? null,
    compareReport: (which) => s.compare[which]?.report ?? null,
    history: () => ({ iterations: s.history.length, snapshots: s.history.filter((p) => p.view).length }),
    doc: () => structuredClone(s.doc),
    spec: () => structuredClone(s.spec),
    show: () => s.show,
    plotted: () =>
      Object.fromEntries(
        Object.entries({ ...page.panels.numbers.plots, ...page.panels.forces.plots }).map(([k, p]) => [
          k,
          { points: p.points(), series: p.names.length, data: p.data },
        ]),
      ),
    compareRatios: () => page.panels.forces.ratios,
    lastEditMs: () => page.lastEditMs,
    editorBusy: () => page.panels.design.busy,
    selected: () => ({ joint: page.panels.design.joint, keyframe: page.panels.design.k }),
    captureReport: () => (s.capture ? (page.panels.capture.result?.report ?? null) : null),
    // Where a segment's solid's centre is on the page (client px), as last drawn.
    segmentOnPage: (segment) => {
      const v = page.view3d;
      const c = v.screenOf(v.segmentPoints(segment).centre);
      const b = v.canvas.getBoundingClientRect();
      return { x: b.left + c.x, y: b.top + c.y };
    },
    playing: () => page.playback.playing,
    camera: () => ({ yaw: page.view3d.yaw, pitch: page.view3d.pitch, distance: page.view3d.distance }),
    time: () => page.playback.time,
    seek: (time) => {
      page.playback.pause();
      page.playback.seek(time);
    },
    pause: () => page.playback.pause(),
    killWorker: (reason) => core.restart(reason),
    // The next request `op` waits `ms` in the worker before it runs: a long operation to catch in the act.
    holdNext: (op, ms) => core.holds.set(op, ms),
    // An edited move as the editors apply it: null when the core takes it, else why not, in the page's words.
    applySpec: (spec) => applySpec(spec),
    // The last video and still the page made, as object URLs (null before any).
    lastVideoUrl: () => (page.lastVideo ? URL.createObjectURL(page.lastVideo) : null),
    lastVideo: () => page.lastVideo ?? null,
    // The id of the move the last video shows, and the duration (s) of the motion on show.
    lastVideoMove: () => page.lastVideoMove ?? null,
    duration: () => page.playback.duration(),
    // Writes the share link now, as the Share button does, instead of after the edit's short delay.
    flushLink: () => flushLink(),
    lastStillUrl: () => (page.lastStill ? URL.createObjectURL(page.lastStill) : null),
    recording: () => !!page.recording,
    clip: () => ({
      open: page.clip.open,
      offset: page.clip.offset,
      time: $("clip").currentTime,
      paused: $("clip").paused,
    }),
    setClipOffset: (s) => {
      page.clip.offset = s;
      showClipOffset();
    },
  };
}

async function main() {
  setLanguage(storage()?.getItem(LANGUAGE_KEY) ?? "en");
  $("lang").textContent = language() === "en" ? "中文" : "English";
  store.set({ language: language() });
  wireTopBar();
  wireHandle();
  wireExports();
  wireClip();
  page.playback = new Playback({
    store,
    onSelectKeyframe: (k) => page.panels.design?.select(k),
    onRetime: (_k, time) => page.panels.design?.setTime(time),
    selectedJoint: () => {
      const name = page.panels.design?.joint;
      const index = page.joints?.indexOf(name) ?? -1;
      return name && name !== "root" && index > 0 ? { name, index } : null;
    },
  });
  onPlotSeek((time) => {
    page.playback.pause();
    page.playback.seek(time);
  });
  page.panels.numbers = new NumbersPanel({ store });
  // The worker is asked for all the first frame needs before the renderer starts: the renderer's start holds this
  // thread (a quarter of a second with WebGL2) while the worker answers. The motion first, the lists the panels
  // are built from after it.
  const starting = startingDoc(location.hash, storage()).then((start) => ({ ...start, asked: ask(start.doc) }));
  const lists = starting.then(() =>
    Promise.all(["moves", "joints", "joint_ranges", "segments"].map((op) => core.call(op))),
  );
  const viewReady = View3D.open($("view")).then(
    (v) => {
      page.view3d = v;
      v.onPick = (segment) => designOpen() && page.panels.design?.selectJoint(page.joints[segment]);
      $("backend").textContent = v.backend;
      if (store.get("before")) {
        v.frame(store.get("before").view);
        v.setScene(store.get("before").view.scene);
      }
    },
    (e) => {
      $("backend").textContent = "–";
      message(`${t("renderer_failed")}: ${e.message || e}`);
    },
  );
  requestAnimationFrame(tick);
  const [moves, joints, jointRanges, segments] = await lists;
  Object.assign(page, { moves, joints });
  page.panels.forces = new ForcesPanel({
    store,
    joints: page.joints,
    segments,
    // The CSV carries every plot of the page.
    extraPlots: () => [
      ["keyframe times (s)", page.panels.numbers.plots.times],
      ["objective per iteration", page.panels.numbers.plots.objective],
    ],
  });
  page.panels.body = new BodyPanel({ store, core, actions: { setBody, setCompare } });
  page.panels.takeoff = new TakeoffPanel({
    store,
    actions: { applySpec: (spec) => applySpec(spec, { keepView: false }) },
  });
  fillMoves();
  const start = await starting;
  if (start.error) message(`${t("link_error")}: ${start.error}; ${t("default_state")}`);
  await loadOrDefault(start.doc, start.asked);
  page.panels.design = new Editor({
    store,
    joints: page.joints,
    ranges: jointRanges,
    apply: (spec) => applySpec(spec),
    onSelect: (time) => {
      page.playback.pause();
      page.playback.seek(time);
    },
  });
  page.panels.design.reset();
  page.panels.capture = new CapturePanel({
    store,
    core,
    adopt: (spec) => page.panels.design.replace(spec),
    getTime: () => page.playback.time,
    exportRequest: () => {
      const s = store.state;
      const optimized = !!s.after && ["after", "both"].includes(s.show);
      return { request: optimized ? s.optimizeRequest : request(), optimized };
    },
    onImported: (r) => {
      store.set({ capture: r.capture_view, show: "capture" });
      page.playback.seek(0);
    },
  });
  if (store.get("status") === "starting") store.set({ status: "ready" });
  await viewReady;
}

window.salto = testFacade();
main().catch((e) => message(e.message || String(e)));
