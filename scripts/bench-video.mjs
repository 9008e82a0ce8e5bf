// The page's video of a move, made frame by frame, in Debian's Chromium with WebGPU (SwiftShader) and WebGL2: per
// backend one browser and one page at 1280 x 800; each round clicks "Video of the motion on show" and prints how
// long the page took and what it saved (the container, the video's length against the motion's).
// Run: bash scripts/build-web.sh && node scripts/bench-video.mjs [--rounds N] [--move ID] (default: 3 rounds of M1).
import { parseArgs } from "node:util";
import { BACKENDS, launch } from "./lib/browser.mjs";
import { serve } from "./serve.mjs";

const { values } = parseArgs({
  options: { rounds: { type: "string", default: "3" }, move: { type: "string", default: "M1" } },
});
const rounds = Number(values.rounds);
if (!(Number.isInteger(rounds) && rounds > 0))
  throw new Error(`--rounds must be a whole number above 0, got ${values.rounds}`);
const server = await serve("dist", 0);
const base = `http://127.0.0.1:${server.address().port}/`;

for (const [label, flags] of BACKENDS) {
  const browser = await launch(flags);
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(base);
  await page.waitForFunction(() => window.salto && window.salto.firstFrameMs() !== null, null, { timeout: 60000 });
  await page.selectOption("#move", values.move);
  await page.waitForFunction((m) => salto.report("before")?.move === m, values.move);
  await page.click('#tabs button[data-tab="capture"]');
  for (let r = 0; r < rounds; r++) {
    const made = await page.evaluate(async () => {
      const before = salto.lastVideo();
      const t0 = performance.now();
      document.getElementById("export-video").click();
      while (salto.recording() || salto.lastVideo() === before) await new Promise((s) => setTimeout(s, 50));
      const v = document.createElement("video");
      v.src = salto.lastVideoUrl();
      await new Promise((s) => {
        v.onloadedmetadata = s;
      });
      const c = document.getElementById("view");
      return { ms: performance.now() - t0, seconds: v.duration, of: salto.duration(), size: `${c.width}x${c.height}` };
    });
    const status = await page.$eval("#export-status", (el) => el.textContent);
    console.log(
      `${label} ${values.move} ${made.size}: ${(made.ms / 1000).toFixed(1)} s for ${made.seconds.toFixed(3)} s of video (motion ${made.of.toFixed(3)} s); ${status}`,
    );
  }
  await browser.close();
}
server.close();
