// What the page starts from its first script, before its own modules are fetched and parsed (a quarter of a second
// or more on a fresh load): the core worker, so the core's wasm compiles meanwhile; the renderer's wasm, compiled
// meanwhile as well; and a WebGPU adapter request, so the browser's GPU side starts up meanwhile (a fresh browser's
// first request takes a second on software WebGPU; the renderer's own request then finds it ready). The page's
// client (core.js) takes the worker over; its restarts start their own.
const WORKER_URL = new URL("./worker.js", import.meta.url);

function startWorker() {
  return new Worker(WORKER_URL, { type: "module" });
}

let early = typeof Worker === "undefined" ? null : startWorker();
let failed = false;
// A worker that failed before its client listened (its script unreadable) is replaced, so the client hears the
// failure itself.
if (early) early.onerror = () => (failed = true);

// Where WebGPU is missing or refuses, the renderer finds out itself (and draws with WebGL2).
globalThis.navigator?.gpu?.requestAdapter().catch(() => {});

// The renderer's compiled module (a promise; the page's preload has already asked for the file), or null where
// this is no browser. A failure reaches the renderer's start, which reports it.
export const rendererWasm =
  typeof WebAssembly === "undefined" || typeof fetch === "undefined" || typeof document === "undefined"
    ? null
    : WebAssembly.compileStreaming(fetch(new URL("../pkg/salto_render_bg.wasm", import.meta.url)));
rendererWasm?.catch(() => {});

// The worker started early, once; a fresh one after that.
export function takeWorker() {
  const w = early && !failed ? early : startWorker();
  early = null;
  w.onerror = null;
  return w;
}
