// The 3-D view: the renderer's wasm module (wgpu: WebGPU, or WebGL2, each its own build, www/early.js), the orbit
// camera and the pose of the current playback time, interpolated between the core's samples.
import { rendererBuildsHere } from "./early.js";
import { sampleAt } from "./samples.js";

// The view data's float layout, read from the renderer's module (one definition, in the layout crate): floats per
// segment pose (origin, then rotation [w, x, y, z] from ROT) and per solid (centre, then semi-axes).
let POSE = 0;
let ROT = 0;
let SHAPE = 0;
const PRESETS = { side: [0, 0.12], front: [Math.PI / 2, 0.12], top: [0, 1.5] };
const SIDE_BY_SIDE = 1.2; // m between the two athletes shown side by side
const LABEL_RISE = 1.2; // m above a figure's centre of mass where its label sits
// Camera distance (m) while it follows the athlete: a standing athlete fills about half the view's height (the
// vertical field of view is the renderer's 0.75 rad), a tucked one more than a third.
const FOLLOW_DISTANCE = 4;
// What the view draws besides the athlete, and whether the camera follows it; the page's toggles start so.
export const LAYERS = { follow: true, ghosts: false, path: true, floor: true, mass: false };
const CLICK_SLOP = 4; // px a press may move and still count as a click
const PICK_RADIUS = 40; // px from a segment's centre within which a click picks it
const KEY_TURN = 0.1; // rad of orbit per arrow key press on the view
const KEY_ZOOM = 1.15; // distance factor per + or - press

// Pose of every segment at sample position `f` (fractional index): positions lerped, rotations nlerped.
export function poseAt(view, f) {
  const segments = view.shapes.length / SHAPE;
  const stride = segments * POSE;
  const n = view.poses.length / stride;
  const i = Math.max(0, Math.min(n - 1, Math.floor(f)));
  const j = Math.min(n - 1, i + 1);
  const a = Math.max(0, Math.min(1, f - i));
  const out = new Float32Array(stride);
  for (let s = 0; s < segments; s++) {
    const p = i * stride + s * POSE;
    const q = j * stride + s * POSE;
    for (let k = 0; k < ROT; k++) out[s * POSE + k] = view.poses[p + k] * (1 - a) + view.poses[q + k] * a;
    let dot = 0;
    for (let k = ROT; k < ROT + 4; k++) dot += view.poses[p + k] * view.poses[q + k];
    const sign = dot < 0 ? -1 : 1;
    let norm = 0;
    for (let k = ROT; k < ROT + 4; k++) {
      const v = view.poses[p + k] * (1 - a) + sign * view.poses[q + k] * a;
      out[s * POSE + k] = v;
      norm += v * v;
    }
    norm = Math.sqrt(norm) || 1;
    for (let k = ROT; k < ROT + 4; k++) out[s * POSE + k] /= norm;
  }
  return out;
}

// Centre of mass at sample position `f`, lerped between samples.
export function comAt(view, f) {
  return sampleAt(view.com, 3, 0, view, f);
}

// Rotation of vector v by the unit quaternion q = [w, x, y, z].
function rotate(q, v) {
  const [w, x, y, z] = q;
  const [a, b, c] = v;
  // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const t = [2 * (y * c - z * b), 2 * (z * a - x * c), 2 * (x * b - y * a)];
  return [
    a + w * t[0] + (y * t[2] - z * t[1]),
    b + w * t[1] + (z * t[0] - x * t[2]),
    c + w * t[2] + (x * t[1] - y * t[0]),
  ];
}

// Records of `stride` floats, each starting with a position, moved across the ground by [dx, dz]: segment poses
// (stride POSE) or path points (stride 3).
function shifted(records, [dx, dz], stride = POSE) {
  const out = Float32Array.from(records);
  for (let i = 0; i < out.length; i += stride) {
    out[i] += dx;
    out[i + 2] += dz;
  }
  return out;
}

export class View3D {
  // The first of the renderer's builds that starts on the canvas (WebGPU's, then WebGL2's; www/early.js). A build
  // that cannot start leaves the canvas untouched for the next; the last one's error is the view's.
  static async open(canvas, builds = rendererBuildsHere) {
    for (const [i, build] of builds.entries()) {
      const { name, wasm } = build();
      try {
        const glue = await import(`../pkg/${name}.js`);
        await glue.default({ module_or_path: wasm });
        [POSE, ROT, SHAPE] = [glue.poseFloats(), glue.poseRotation(), glue.shapeFloats()];
        return new View3D(canvas, await glue.Renderer.create(canvas));
      } catch (e) {
        if (i === builds.length - 1) throw e;
      }
    }
    throw new Error("no renderer build for this page");
  }

  constructor(canvas, renderer) {
    this.canvas = canvas;
    this.r = renderer;
    this.backend = renderer.backend();
    this.adapter = renderer.adapter();
    this.yaw = PRESETS.side[0];
    this.pitch = PRESETS.side[1];
    this.distance = 9;
    this.target = [0, 2.5, 0];
    this.frames = 0;
    this.drawMs = 0;
    this.layers = { ...LAYERS };
    this.r.set_surroundings(this.layers.floor);
    this.r.set_mass_view(this.layers.mass);
    this.listen();
    new ResizeObserver(() => this.fit()).observe(canvas);
    this.fit();
  }

  fit() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this.r.resize(w, h);
  }

  listen() {
    let drag = null;
    this.canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY };
      this.canvas.setPointerCapture(e.pointerId);
    });
    this.canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      this.yaw -= (e.clientX - drag.x) * 0.008;
      this.pitch = Math.max(-1.5, Math.min(1.5, this.pitch + (e.clientY - drag.y) * 0.008));
      Object.assign(drag, { x: e.clientX, y: e.clientY });
    });
    this.canvas.addEventListener("pointerup", (e) => {
      // A press that did not orbit is a click: on a segment of the athlete, it picks it.
      const click = drag && Math.hypot(e.clientX - drag.x0, e.clientY - drag.y0) < CLICK_SLOP;
      drag = null;
      if (click && this.onPick) {
        const segment = this.pick(e.clientX, e.clientY);
        if (segment >= 0) this.onPick(segment);
      }
    });
    // The keyboard's orbit and zoom, while the view has the focus (the playback's keys act elsewhere).
    this.canvas.addEventListener("keydown", (e) => {
      const turn = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
      const zoom = { "+": 1 / KEY_ZOOM, "=": 1 / KEY_ZOOM, "-": KEY_ZOOM, _: KEY_ZOOM }[e.key];
      if (!turn && !zoom) return;
      e.preventDefault();
      e.stopPropagation();
      if (turn) {
        this.yaw += turn[0] * KEY_TURN;
        this.pitch = Math.max(-1.5, Math.min(1.5, this.pitch + turn[1] * KEY_TURN));
      } else this.distance = Math.max(1.5, Math.min(60, this.distance * zoom));
    });
    this.canvas.addEventListener(
      "wheel",
      (e) => {
        e.preventDefault();
        this.distance = Math.max(1.5, Math.min(60, this.distance * Math.exp(e.deltaY * 0.001)));
      },
      { passive: false },
    );
  }

  // Canvas position (CSS px from its top left) and depth of a world point, through the last camera.
  screenOf([x, y, z]) {
    const [nx, ny, depth] = this.r.project(x, y, z);
    return { x: ((nx + 1) / 2) * this.canvas.clientWidth, y: ((1 - ny) / 2) * this.canvas.clientHeight, depth };
  }

  // World position of a segment's proximal joint (its frame's origin) and of its solid's centre, as last drawn.
  segmentPoints(segment) {
    const d = this.drawn;
    if (!d) return null;
    const p = d.poses.subarray(segment * POSE, segment * POSE + POSE);
    const c = d.shapes.subarray(segment * SHAPE, segment * SHAPE + 3);
    return { joint: [p[0], p[1], p[2]], centre: rotate(p.subarray(ROT, ROT + 4), c).map((v, k) => v + p[k]) };
  }

  // The main athlete's segment whose solid's centre is nearest the canvas point (within PICK_RADIUS), or -1.
  pick(clientX, clientY) {
    if (!this.drawn) return -1;
    const box = this.canvas.getBoundingClientRect();
    const [x, y] = [clientX - box.left, clientY - box.top];
    let best = -1;
    let bestDistance = PICK_RADIUS;
    for (let s = 0; s < this.drawn.shapes.length / SHAPE; s++) {
      const q = this.screenOf(this.segmentPoints(s).centre);
      const d = Math.hypot(q.x - x, q.y - y);
      if (q.depth > 0 && q.depth < 1 && d < bestDistance) [best, bestDistance] = [s, d];
    }
    return best;
  }

  preset(name) {
    [this.yaw, this.pitch] = PRESETS[name];
  }

  // The next frame drawn, as a PNG.
  still() {
    return new Promise((resolve, reject) => {
      this.onDrawn = (canvas) =>
        canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error("the canvas gave no picture"))), "image/png");
    });
  }

  // Turns a layer (follow, ghosts, path, floor, mass view) on or off. Following starts close to the athlete.
  setLayer(name, on) {
    this.layers[name] = on;
    if (name === "follow" && on) this.distance = FOLLOW_DISTANCE;
    this.r.set_surroundings(this.layers.floor);
    this.r.set_mass_view(this.layers.mass);
  }

  // Frames the motion: close to the athlete while following it, else the whole centre-of-mass path.
  frame(view) {
    if (this.layers.follow) {
      this.distance = FOLLOW_DISTANCE;
      return;
    }
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < view.com.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k], view.com[i + k]);
        hi[k] = Math.max(hi[k], view.com[i + k]);
      }
    }
    this.target = lo.map((v, k) => (v + hi[k]) / 2);
    const extent = Math.max(2.5, ...hi.map((v, k) => v - lo[k])) + 1.5;
    this.distance = extent / Math.tan(0.375) / 1.6;
  }

  setScene(name) {
    this.r.set_scene(name);
  }

  // The design alone, drawn faintly at f: what the view shows while the first exact motion of a move is solved.
  drawDesign(design, f) {
    if (this.layers.follow) this.target = comAt(design, f);
    this.drawn = null;
    this.labelPoints = null;
    this.r.clear_athlete(0);
    this.r.clear_athlete(1);
    this.r.set_ghosts(design.shapes, poseAt(design, f));
    this.r.set_path(new Float32Array(0));
    this.render();
  }

  // main: the view shown; other: a second motion drawn beside it (or null); f: fractional sample index.
  draw(main, other, f) {
    if (!main) return;
    const start = performance.now();
    if (this.layers.follow) this.target = comAt(main, f);
    const a = poseAt(main, f);
    if (other) {
      // Apart across the line of sight, whatever the view.
      const h = SIDE_BY_SIDE / 2;
      const right = [-Math.sin(this.yaw) * h, Math.cos(this.yaw) * h];
      const fb = f * ((other.times.length - 1) / (main.times.length - 1));
      const shown = shifted(
        a,
        right.map((v) => -v),
      );
      this.drawn = { poses: shown, shapes: main.shapes };
      // Where each figure's label goes: above its centre of mass, shifted as the figure is.
      const above = (c, [dx, dz]) => [c[0] + dx, c[1] + LABEL_RISE, c[2] + dz];
      this.labelPoints = [
        above(
          comAt(main, f),
          right.map((v) => -v),
        ),
        above(comAt(other, fb), right),
      ];
      this.r.set_athlete(0, main.shapes, shown);
      this.r.set_athlete(1, other.shapes, shifted(poseAt(other, fb), right));
      this.r.set_ghosts(main.shapes, new Float32Array(0));
    } else {
      this.drawn = { poses: a, shapes: main.shapes };
      this.labelPoints = null;
      this.pathShift = null;
      this.r.set_athlete(0, main.shapes, a);
      this.r.clear_athlete(1);
      this.r.set_ghosts(main.shapes, this.layers.ghosts ? main.keyframe_poses : new Float32Array(0));
    }
    // The path goes with the main figure: shifted with it when two are drawn.
    const path = this.pathShift ? shifted(main.com, this.pathShift, 3) : main.com;
    this.r.set_path(this.layers.path ? path : new Float32Array(0));
    this.render();
    // Main-thread time spent drawing (poses, uploads, command encoding; the GPU's own work runs elsewhere).
    this.drawMs += performance.now() - start;
  }

  render() {
    const [tx, ty, tz] = this.target;
    this.r.set_camera(this.yaw, this.pitch, this.distance, tx, ty, tz);
    this.r.render();
    // A still is read in the task that drew it, while the canvas still holds the frame.
    const still = this.onDrawn;
    this.onDrawn = null;
    still?.(this.canvas);
    this.frames++;
  }
}
