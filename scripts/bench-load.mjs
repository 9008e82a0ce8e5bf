// Load to first frame of the built page (dist/) in Debian's Chromium, WebGPU (SwiftShader) and WebGL2, three page
// loads each in one browser (the first of a fresh browser is the slowest): prints each time (ms) and, for the
// first load, when each resource was fetched. Run: bash scripts/build-web.sh && node scripts/bench-load.mjs
import { BACKENDS, launch } from "./lib/browser.mjs";
import { serve } from "./serve.mjs";

const server = await serve("dist", 0);
const BASE = `http://127.0.0.1:${server.address().port}/`;
for (const [label, flags] of BACKENDS) {
  const browser = await launch(flags);
  for (let i = 0; i < 3; i++) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    await page.goto(BASE);
    await page.waitForFunction(() => window.salto && window.salto.firstFrameMs() !== null, null, { timeout: 60000 });
    const r = await page.evaluate(() => ({
      ff: salto.firstFrameMs(),
      res: performance
        .getEntriesByType("resource")
        .map((e) => `${e.name.split("/").pop()} ${Math.round(e.startTime)}-${Math.round(e.responseEnd)}`),
    }));
    console.log(`${label}: first frame after ${Math.round(r.ff)} ms`);
    if (i === 0) console.log("  ", r.res.join(" | "));
    await page.close();
  }
  await browser.close();
}
server.close();
