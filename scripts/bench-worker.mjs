// The core's solves in a bare module worker of Debian's Chromium, no page around it (no renderer, no UI): per
// move, under the physical model, the solve's seconds as the core reports them, the first time the worker runs it
// (its wasm freshly compiled) and the second. Beside the page's live-physics figures (scripts/bench-live.mjs) and
// the native command line's, it tells the browser's own cost from the page's. Prints each figure (s).
// Run: bash scripts/build-web.sh && node scripts/bench-worker.mjs [MOVE ...] (default: M1-M7 and the dive).
import { parseArgs } from "node:util";
import { launch } from "./lib/browser.mjs";
import { serve } from "./serve.mjs";

const { positionals } = parseArgs({ allowPositionals: true });
const moves = positionals.length ? positionals : ["M1", "M2", "M3", "M4", "M5", "M6", "M7", "dive5m"];

const server = await serve("dist", 0);
const BASE = `http://127.0.0.1:${server.address().port}/`;
const browser = await launch([]);
const page = await browser.newPage();
// A document of the page's origin that starts nothing itself: the worker's own script, shown as text.
await page.goto(`${BASE}www/worker.js`);
try {
  for (const move of moves) {
    const seconds = await page.evaluate(async (move) => {
      const worker = new Worker("/www/worker.js", { type: "module" });
      const solve = (id) =>
        new Promise((resolve, reject) => {
          worker.onmessage = (e) => {
            if (e.data.id !== id || e.data.progress) return;
            if (e.data.ok) resolve(e.data.result.report.seconds);
            else reject(new Error(e.data.error));
          };
          worker.postMessage({ id, op: "optimize", request: { move, model: "physical" } });
        });
      const out = [await solve(1), await solve(2)];
      worker.terminate();
      return out;
    }, move);
    console.log(`${move}: first solve ${seconds[0].toFixed(2)} s, second ${seconds[1].toFixed(2)} s`);
  }
} finally {
  await browser.close();
  server.close();
}
