// Writes the page's preload hints into a built index.html: every module of the page's static import graph (from
// www/app.js) as a modulepreload, and the renderer's wasm as a fetch preload, so the browser asks for all of them
// at once instead of discovering them one import level at a time. The graph itself is the only list.
// Usage: node scripts/preloads.mjs DIST_DIR
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join, normalize, relative } from "node:path";

const MARKER = "<!-- preloads -->";
const ENTRY = "www/app.js";
// The renderer's WebGPU build, which the page's first script fetches while WebGPU is asked for an adapter
// (www/early.js), and its glue, imported when the 3-D view opens; a browser without a WebGPU adapter fetches the
// WebGL2 build then.
const WASM = ["pkg/salto_render_webgpu_bg.wasm"];
const LAZY_MODULES = ["pkg/salto_render_webgpu.js"];

// Static imports of one module, as paths relative to the page.
export function importsOf(text, path) {
  const out = [];
  for (const m of text.matchAll(/^\s*(?:import|export)\s[^;]*?from\s+"(\.{1,2}\/[^"]+)"/gm)) {
    out.push(normalize(join(dirname(path), m[1])));
  }
  for (const m of text.matchAll(/^\s*import\s+"(\.{1,2}\/[^"]+)"/gm)) out.push(normalize(join(dirname(path), m[1])));
  return out;
}

export function moduleGraph(dist, entry = ENTRY) {
  const seen = new Set([entry]);
  const queue = [entry];
  while (queue.length) {
    const path = queue.shift();
    for (const dep of importsOf(readFileSync(join(dist, path), "utf8"), path)) {
      if (!seen.has(dep)) {
        seen.add(dep);
        queue.push(dep);
      }
    }
  }
  return [...seen].map((p) => relative(".", p));
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const dist = process.argv[2];
  const page = join(dist, "index.html");
  const html = readFileSync(page, "utf8");
  if (!html.includes(MARKER)) throw new Error(`${page} has no ${MARKER} marker`);
  const links = [
    ...moduleGraph(dist)
      .filter((p) => p !== ENTRY)
      .concat(LAZY_MODULES)
      .map((p) => `<link rel="modulepreload" href="${p}">`),
    ...WASM.map((p) => `<link rel="preload" href="${p}" as="fetch" type="application/wasm" crossorigin>`),
  ];
  writeFileSync(page, html.replace(MARKER, links.join("\n  ")));
  console.log(`preloads: ${links.length} in ${page}`);
}
