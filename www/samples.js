// A view's per-sample records (poses, centre of mass, root and joint angles) read between samples.

// Three floats from offset `at` of each `per`-float sample record of `arr`, lerped at the fractional sample index
// f of the view (clamped to its samples).
export function sampleAt(arr, per, at, view, f) {
  const n = view.times.length;
  const x = Math.max(0, Math.min(n - 1, f));
  const lo = Math.floor(x);
  const hi = Math.min(n - 1, lo + 1);
  const w = x - lo;
  return [0, 1, 2].map((k) => arr[lo * per + at + k] * (1 - w) + arr[hi * per + at + k] * w);
}
