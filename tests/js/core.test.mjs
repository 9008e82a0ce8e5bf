// The worker client and the worker's error replies: a trap inside the core reads as words and replaces the worker.
import assert from "node:assert/strict";
import { test } from "node:test";
import { Core } from "../../www/core.js";
import { errorReply } from "../../www/errors.js";
import { t } from "../../www/i18n.js";

// (module (func (export "trap") unreachable)): a real wasm trap.
const TRAP = new Uint8Array([
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, 0x01, 0x04, 0x01, 0x60, 0x00, 0x00, 0x03, 0x02, 0x01, 0x00, 0x07,
  0x08, 0x01, 0x04, 0x74, 0x72, 0x61, 0x70, 0x00, 0x00, 0x0a, 0x05, 0x01, 0x03, 0x00, 0x00, 0x0b,
]);

test("a trap in the core is reported in words and marked for a restart; other errors keep their message", () => {
  const { trap } = new WebAssembly.Instance(new WebAssembly.Module(TRAP)).exports;
  let caught;
  try {
    trap();
  } catch (e) {
    caught = e;
  }
  const reply = errorReply(7, caught);
  assert.equal(reply.crashed, true);
  assert.match(reply.error, /internal error \(unreachable\).*restarted/);
  assert.deepEqual(errorReply(8, new Error("move 'M9': unknown move")), {
    id: 8,
    ok: false,
    error: "move 'M9': unknown move",
  });
  const problem = { kind: "no_legs" };
  const refused = errorReply(9, Object.assign(new Error("the capture's legs have zero length"), { problem }));
  assert.deepEqual(refused.problem, problem, "the core's problem travels as data beside its English");
});

test("a crashed reply replaces the worker and rejects the call with the page's words for it", async () => {
  const workers = [];
  globalThis.Worker = class {
    constructor() {
      this.sent = [];
      this.terminated = false;
      workers.push(this);
    }
    postMessage(m) {
      this.sent.push(m);
    }
    terminate() {
      this.terminated = true;
    }
  };
  const crashes = [];
  const logged = [];
  const consoleError = console.error;
  console.error = (...a) => logged.push(a.join(" "));
  const core = new Core((reason) => crashes.push(reason));
  const call = core.call("evaluate", { move: "M1" });
  const [first] = workers;
  first.onmessage({ data: { id: first.sent[0].id, ok: false, crashed: true, error: "internal error (unreachable)" } });
  await assert.rejects(call, (e) => e.message === t("core_trapped") && !e.cancelled);
  assert.equal(first.terminated, true);
  assert.equal(workers.length, 2, "a fresh worker");
  assert.deepEqual(crashes, [t("core_trapped")]);
  assert.deepEqual(logged, ["internal error (unreachable)"], "the core's own words go to the console");
  console.error = consoleError;
  delete globalThis.Worker;
});
