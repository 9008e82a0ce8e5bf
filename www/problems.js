// The core's problems and warnings, which it gives as data, in the page's words: a parameter refused, a move
// refused, a capture refused or warned about.
import { fill, partName, t, WORDS } from "./i18n.js";

// A parameter problem in the page's language, from the worker's data (`reason`); a file's structural problem
// (its format, names, order) keeps the core's own message.
export function paramProblemText(pr) {
  const field = t(`param_field_${pr.field}`);
  const where = pr.segment ? fill(t("param_where"), { segment: partName(pr.segment), field }) : field;
  const r = pr.reason ?? { kind: "other" };
  switch (r.kind) {
    case "not_finite":
      return fill(t("param_not_finite"), { where });
    case "not_positive":
      return fill(t("param_not_positive"), { where, value: r.value });
    case "too_large":
      return fill(t("param_too_large"), { where, max: r.max, unit: t(`unit_${r.unit}`), value: r.value });
    case "inertia":
      return fill(t("param_inertia"), { where, axis: r.axis });
    default:
      return pr.message;
  }
}

// A warning of the import (the core's data) in the page's language.
export function warningText(w) {
  switch (w.kind) {
    case "not_ballistic":
      return fill(t("capture_not_ballistic"), { rms: w.rms.toFixed(3), limit: w.limit.toFixed(2) });
    default:
      return w.kind;
  }
}

// Why the core refused to make a capture a move (its `CaptureProblem`) in the page's language; `message` (the
// core's English) where the page has no words for it. Segments keep their names too: the joint map is written
// with them.
export function captureProblemText(p, message = "") {
  if (p.kind === "bvh") {
    // The core's message names the line already: it stands whole where the page has no words for the problem.
    const problem = bvhProblemText(p.problem);
    return problem === null ? message : fill(t("bvh_line"), { line: p.line, problem });
  }
  if (p.kind === "move") return moveProblemText(p.problem, message);
  return worded(`capture_problem_${p.kind}`, () => captureValues(p)) ?? message;
}

function captureValues(p) {
  const segment = (s) => (partName(s) === s ? s : `${partName(s)} (${s})`);
  const v = { ...rounded(p) };
  for (const k of ["segment", "first", "second"]) if (typeof p[k] === "string") v[k] = segment(p[k]);
  if (p.segments) v.segments = p.kind === "unmapped" ? p.segments.map(segment).join(", ") : p.segments.join(", ");
  if (p.joints) v.joints = p.joints.join(", ");
  return v;
}

// A BVH file's problem (the core's `BvhProblem`), null where the page has no words for it; what the parser was
// reading is itself data (`Item`).
function bvhProblemText(p) {
  return worded(`bvh_${p.kind}`, () => {
    const v = { ...p };
    for (const k of ["item", "expected"]) if (p[k] && typeof p[k] === "object") v[k] = bvhItemText(p[k]);
    return v;
  });
}

function bvhItemText(item) {
  return fill(t(`bvh_item_${item.kind}`), item);
}

// A move's problem (the core's `MoveProblem`) in the page's language; `message` (the core's English) where the
// page has no words for it.
export function moveProblemText(p, message = "") {
  if (p.kind === "times") return timesText(p.problem, message);
  const values = () => {
    const v = { ...rounded(p), joint: p.joint ? partName(p.joint) : "", next: (p.keyframe ?? 0) + 1 };
    if (p.kind === "turns_too_far") Object.assign(v, { from: p.from.join(", "), to: p.to.join(", ") });
    return v;
  };
  return worded(`move_${p.kind}`, values) ?? message;
}

function timesText(p, message) {
  return worded(`times_${p.kind}`, () => ({ ...rounded(p), previous: p.keyframe - 1 })) ?? message;
}

// The page's words for `key` filled with `values()`; null where the page has none (a problem kind newer than its
// words), so that the caller can fall back to the core's English. The values are made only for words that exist:
// an unknown kind's fields need not have the shape a known one's have.
function worded(key, values) {
  return key in WORDS.en ? fill(t(key), values()) : null;
}

// Every number of a problem to at most two decimals (170.00000000000003 degrees reads 170).
function rounded(p) {
  const out = { ...p };
  for (const [k, x] of Object.entries(p)) {
    if (typeof x === "number") out[k] = Math.round(x * 100) / 100;
  }
  return out;
}
