// The DOM helpers every panel uses: element lookup, problem boxes next to a control, number formatting.

export const $ = (id) => document.getElementById(id);

// Shows `text` in the problem box `id` (hidden when text is empty).
export function problem(id, text) {
  const el = $(id);
  el.hidden = !text;
  el.textContent = text || "";
}

// Fixed or exponential notation, whichever reads; "–" for a missing value.
export function fmt(x, digits = 3) {
  if (x === undefined || x === null) return "–";
  return Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-2 && x !== 0) ? x.toExponential(digits) : x.toFixed(digits);
}

// `x` to `digits` decimals, without a minus sign where it rounds to zero ("0.00", not "-0.00", for a landing's
// -1e-9 turns of twist).
export function fixed(x, digits) {
  const s = x.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

// "name (detail)", or the name alone when there is no detail.
export function withDetail(name, detail) {
  return detail ? `${name} (${detail})` : name;
}

// Enables or disables every listed control.
export function setDisabled(ids, disabled) {
  for (const id of ids) $(id).disabled = disabled;
}
