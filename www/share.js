// Share links: the whole page state in the URL fragment, as "#s1." + base64url(deflate-raw(JSON)).
// Version 1 carries {move, custom, params, options, optimized, compare?}. Decoding never throws: it returns {state} or
// {error} with a message naming the problem, so a bad link shows the message and the default state.
import { fill, t } from "./i18n.js";

export const LINK_VERSION = 1;
const PREFIX = `#s${LINK_VERSION}.`;
// The models a link may name (the core's api::MODEL_NAMES).
export const MODELS = ["paper", "classic", "physical"];
// Largest decoded state accepted (a link is typed or pasted; this bounds the inflate).
export const MAX_STATE_BYTES = 1 << 20;
// Longest link read at all: the base64url of the largest state stored uncompressed (deflate's stored blocks add
// 5 bytes per 64 KiB; 1 KiB covers them), so a link no valid state could make is refused before any decoding.
export const MAX_LINK_CHARS = PREFIX.length + Math.ceil((MAX_STATE_BYTES + 1024) / 3) * 4;

// A new page starts with the physical model: its motion obeys Newton's laws exactly. A link keeps the model it names.
export function defaultState() {
  return {
    v: LINK_VERSION,
    move: "M1",
    custom: null,
    params: null,
    options: { model: "physical", epsilon: 100 },
    optimized: false,
  };
}

function toBase64Url(bytes) {
  let s = "";
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(text) {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error(t("link_not_base64"));
  const b = atob(text.replace(/-/g, "+").replace(/_/g, "/") + "===".slice((text.length + 3) % 4));
  const bytes = new Uint8Array(b.length);
  for (let i = 0; i < b.length; i++) bytes[i] = b.charCodeAt(i);
  return bytes;
}

class TooLarge extends Error {}

async function pipe(bytes, stream) {
  const reader = new Blob([bytes]).stream().pipeThrough(stream).getReader();
  const chunks = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > MAX_STATE_BYTES) {
      await reader.cancel();
      throw new TooLarge(fill(t("link_too_large"), { max: MAX_STATE_BYTES }));
    }
    chunks.push(value);
  }
  const all = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    all.set(c, at);
    at += c.length;
  }
  return all;
}

// The fragment (with its leading "#") for a state.
export async function encodeState(state) {
  const json = new TextEncoder().encode(JSON.stringify({ ...state, v: LINK_VERSION }));
  return PREFIX + toBase64Url(await pipe(json, new CompressionStream("deflate-raw")));
}

// Checks the shape of a decoded state; returns a message or null. The worker checks the contents (move, body).
// The classic model's bound as the page accepts it (the core checks the same rule again: optimize::run::check_epsilon).
export function validEpsilon(e) {
  return typeof e === "number" && Number.isFinite(e) && e > 0;
}

export function checkState(s) {
  if (typeof s !== "object" || s === null || Array.isArray(s)) return t("state_not_object");
  if (s.v !== LINK_VERSION) return fill(t("state_version"), { version: s.v, ours: LINK_VERSION });
  if (typeof s.move !== "string" || s.move.length === 0 || s.move.length > 64) return t("state_no_move");
  if (s.custom !== null && (typeof s.custom !== "object" || Array.isArray(s.custom))) return t("state_custom");
  if (s.params !== null && (typeof s.params !== "object" || Array.isArray(s.params))) return t("state_params");
  const o = s.options;
  if (typeof o !== "object" || o === null) return t("state_no_options");
  if (!MODELS.includes(o.model))
    return fill(t("state_model"), { models: MODELS.join(", "), got: JSON.stringify(o.model) });
  if (!validEpsilon(o.epsilon)) return t("state_epsilon");
  if (typeof s.optimized !== "boolean") return t("state_optimized");
  // Added within version 1 (older links lack it): a second body to compare.
  if (s.compare !== undefined && s.compare !== null && (typeof s.compare !== "object" || Array.isArray(s.compare))) {
    return t("state_body_b");
  }
  return null;
}

// Decodes a fragment: {state} (state null when there is no fragment at all) or {error}.
export async function decodeState(hash) {
  if (!hash || hash === "#") return { state: null };
  if (hash.length > MAX_LINK_CHARS) {
    return { error: fill(t("link_too_long"), { chars: hash.length, max: MAX_LINK_CHARS }) };
  }
  const m = /^#s(\d+)\.(.*)$/s.exec(hash);
  if (!m) return { error: t("link_not_salto") };
  if (Number(m[1]) > LINK_VERSION) {
    return {
      error: fill(t("link_newer"), { version: m[1], ours: LINK_VERSION }),
    };
  }
  if (Number(m[1]) !== LINK_VERSION) return { error: fill(t("link_unknown_version"), { version: m[1] }) };
  let text;
  try {
    text = new TextDecoder("utf-8", { fatal: true }).decode(
      await pipe(fromBase64Url(m[2]), new DecompressionStream("deflate-raw")),
    );
  } catch (e) {
    if (e instanceof TooLarge) return { error: e.message };
    return { error: fill(t("link_damaged"), { detail: e.message || e }) };
  }
  let state;
  try {
    state = JSON.parse(text);
  } catch {
    return { error: t("link_not_json") };
  }
  const problem = checkState(state);
  return problem ? { error: problem } : { state };
}
