// Seeded text for the share-link tests and benchmark: the same characters every run.

// Characters that deflate cannot shrink much (mulberry32, seeded, so every run sees the same text).
export function incompressible(n) {
  const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  let a = 2008;
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    out[i] = alphabet[((t ^ (t >>> 14)) >>> 0) % 62];
  }
  return out.join("");
}
