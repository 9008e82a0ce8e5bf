// Times the share-link decoder (www/share.js) on the links that cost it most: the largest state a link may carry,
// made incompressible so the link is as long as any valid one; a compression bomb that inflates past the limit; a
// link one character over the length limit. Prints the median of several decodes of each.
// Usage: node scripts/bench-share.mjs [--repeat N]

import { decodeState, defaultState, encodeState, MAX_LINK_CHARS, MAX_STATE_BYTES } from "../www/share.js";
import { incompressible } from "./lib/random-text.mjs";

const at = process.argv.indexOf("--repeat");
const repeat = at > 0 ? Number(process.argv[at + 1]) : 9;
if (!Number.isInteger(repeat) || repeat < 1 || repeat > 1000) {
  console.error("usage: node scripts/bench-share.mjs [--repeat N] (N from 1 to 1000)");
  process.exit(2);
}

function withNote(note) {
  return { ...defaultState(), custom: { note } };
}

const base = JSON.stringify(withNote("")).length;
const cases = [
  ["default state", await encodeState(defaultState())],
  ["largest state (1 MiB, incompressible)", await encodeState(withNote(incompressible(MAX_STATE_BYTES - base)))],
  ["bomb (64 MiB of zeros, refused at 1 MiB)", await encodeState(withNote("0".repeat(64 << 20)))],
  ["one character over the length limit", `#s1.${"A".repeat(MAX_LINK_CHARS - 3)}`],
];

console.log(`share-link decode, median of ${repeat} (node ${process.version})`);
for (const [name, hash] of cases) {
  const times = [];
  let outcome = "";
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    const r = await decodeState(hash);
    times.push(performance.now() - t0);
    outcome = r.error ? `refused: ${r.error}` : "decoded";
  }
  times.sort((a, b) => a - b);
  const median = times[Math.floor(times.length / 2)];
  console.log(`  ${name}: ${hash.length} chars, ${median.toFixed(1)} ms (${outcome.slice(0, 70)})`);
}
