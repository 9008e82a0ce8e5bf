// The page's first script: the two core workers it starts are handed over once each, in turn, a failed one is
// replaced, the GPU adapter is asked for where the browser has WebGPU, and the renderer's build follows its answer.
import assert from "node:assert/strict";
import { test } from "node:test";

const started = [];
globalThis.Worker = class {
  constructor(url, options) {
    this.url = String(url);
    this.options = options;
    this.messages = [];
    started.push(this);
  }

  postMessage(m) {
    this.messages.push(m);
  }
};
let adapterRequests = 0;
const gpu = {
  requestAdapter: async () => {
    adapterRequests++;
    return null;
  },
};
Object.defineProperty(globalThis, "navigator", { value: { gpu }, configurable: true });
const { takeWorker, rendererBuilds, RENDERER_BUILDS } = await import("../../www/early.js");

test("the workers started before the page's modules are the clients' first two, and later ones are fresh", () => {
  assert.equal(started.length, 2, "started on import");
  assert.match(started[0].url, /\/www\/worker\.js$/);
  assert.equal(started[0].options.type, "module");
  assert.equal(adapterRequests, 1, "the adapter asked for on import");
  assert.equal(takeWorker(), started[0]);
  assert.equal(started[0].onerror, null, "the client's handlers, not the early one's");
  assert.equal(takeWorker(), started[1]);
  const restart = takeWorker();
  assert.notEqual(restart, started[1]);
  assert.equal(started.length, 3);
});

// A compile stub that records the builds asked for and hands back a module named after each.
function compiler() {
  const asked = [];
  const compile = (name) => {
    asked.push(name);
    return Promise.resolve(`module ${name}`);
  };
  return { asked, compile };
}

const answering = (answer) => ({ requestAdapter: answer });
const settle = () => new Promise((resolve) => setTimeout(resolve, 0));

test("a browser whose WebGPU gives an adapter tries WebGPU's build first and never fetches WebGL2's", async () => {
  const { asked, compile } = compiler();
  const builds = rendererBuilds(
    answering(async () => ({})),
    compile,
  );
  assert.deepEqual(asked, [RENDERER_BUILDS.webgpu], "WebGPU's build fetched at once, beside the request");
  await settle();
  assert.deepEqual(asked, [RENDERER_BUILDS.webgpu], "and WebGL2's not once the adapter came");
  assert.equal(builds[0]().name, RENDERER_BUILDS.webgpu);
  assert.equal(await builds[0]().wasm, `module ${RENDERER_BUILDS.webgpu}`);
  assert.equal(builds[0](), builds[0](), "compiled once");
  assert.equal(builds[1]().name, RENDERER_BUILDS.webgl, "WebGL2's next, where WebGPU's cannot start");
  assert.deepEqual(asked, [RENDERER_BUILDS.webgpu, RENDERER_BUILDS.webgl]);
});

test("WebGPU without an adapter, or refusing, fetches WebGL2's build as soon as it answers", async () => {
  for (const answer of [async () => null, async () => Promise.reject(new Error("no"))]) {
    const { asked, compile } = compiler();
    const builds = rendererBuilds(answering(answer), compile);
    await settle();
    assert.deepEqual(asked, [RENDERER_BUILDS.webgpu, RENDERER_BUILDS.webgl]);
    assert.equal(await builds[1]().wasm, `module ${RENDERER_BUILDS.webgl}`);
    assert.equal(asked.length, 2, "compiled once");
  }
});

test("a browser without WebGPU has WebGL2's build alone, fetched at once", () => {
  const { asked, compile } = compiler();
  const builds = rendererBuilds(undefined, compile);
  assert.deepEqual(asked, [RENDERER_BUILDS.webgl]);
  assert.equal(builds.length, 1);
  assert.equal(builds[0]().name, RENDERER_BUILDS.webgl);
  assert.equal(asked.length, 1, "compiled once");
});

test("a build that fails to compile fails the renderer's start, not the page's first script", async () => {
  const failing = () => Promise.reject(new Error("404"));
  const builds = rendererBuilds(undefined, failing);
  await assert.rejects(builds[0]().wasm, /404/);
});
