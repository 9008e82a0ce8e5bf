// What the page starts from its first script, before its own modules are fetched and parsed (a quarter of a second
// or more on a fresh load): the core's first two workers, so the core's wasm compiles meanwhile; the renderer's
// wasm, compiled meanwhile as well; and a WebGPU adapter request, which picks the renderer's build and starts the
// browser's GPU side meanwhile (a fresh browser's first request takes a second on software WebGPU; the renderer's
// own request then finds it ready). The page's clients (core.js, solver.js) take the workers over; their restarts
// start their own.
const WORKER_URL = new URL("./worker.js", import.meta.url);

export function startWorker() {
  return new Worker(WORKER_URL, { type: "module" });
}

// Started now, handed out in turn: the first to the core's client, the second to body A's live solves (the default
// model solves as soon as the move is read). A worker that failed before its client listened (its script
// unreadable) is replaced, so the client hears the failure itself.
const early = typeof Worker === "undefined" ? [] : [startWorker(), startWorker()];
for (const w of early) w.onerror = () => (w.failedEarly = true);

// The renderer's two builds (render/Cargo.toml): WebGPU's, a thin layer over the browser's own, and WebGL2's, which
// carries wgpu's GL backend and shader translator, most of the bytes.
export const RENDERER_BUILDS = { webgpu: "salto_render_webgpu", webgl: "salto_render_webgl" };

// The renderer's builds to try, in order, for a browser with `gpu` (navigator.gpu, or undefined), their modules
// compiled by `compile(name)`: functions each giving { name, wasm }, wasm a promise, compiled once. Where the
// browser has WebGPU its build comes first, compiled at once (the page's preload has already asked for the file)
// and tried without waiting for the adapter request, whose answer the renderer's own request then finds ready;
// WebGL2's is compiled as soon as that request finds no adapter (Chromium on Linux can show navigator.gpu without
// one), or when the WebGPU build cannot start. The request also starts the browser's GPU side.
export function rendererBuilds(gpu, compile) {
  const once = (name) => {
    let build = null;
    return () => {
      if (!build) {
        const wasm = compile(name);
        // Its failure is the renderer's start's to report; unheard until then.
        wasm.catch(() => {});
        build = { name, wasm };
      }
      return build;
    };
  };
  const webgl = once(RENDERER_BUILDS.webgl);
  if (!gpu) {
    webgl();
    return [webgl];
  }
  const webgpu = once(RENDERER_BUILDS.webgpu);
  webgpu();
  gpu
    .requestAdapter()
    .catch(() => null)
    .then((adapter) => adapter || webgl());
  return [webgpu, webgl];
}

const inBrowser = typeof WebAssembly !== "undefined" && typeof fetch !== "undefined" && typeof document !== "undefined";
const compileBuild = (name) => WebAssembly.compileStreaming(fetch(new URL(`../pkg/${name}_bg.wasm`, import.meta.url)));

// The renderer's builds for this browser, or none where this is no browser (where WebGPU is asked for an adapter
// all the same, to start its GPU side).
export const rendererBuildsHere = inBrowser ? rendererBuilds(globalThis.navigator?.gpu, compileBuild) : [];
if (!inBrowser) globalThis.navigator?.gpu?.requestAdapter().catch(() => {});

// The next worker started early, else a fresh one.
export function takeWorker() {
  const w = early.shift();
  const fresh = !w || w.failedEarly ? startWorker() : w;
  fresh.onerror = null;
  return fresh;
}
