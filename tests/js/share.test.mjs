// The share-link codec: round trips, and random or damaged input gives an error message, never a throw.

import assert from "node:assert/strict";
import { test } from "node:test";
import { incompressible } from "../../scripts/lib/random-text.mjs";
import {
  decodeState,
  defaultState,
  encodeState,
  LINK_VERSION,
  MAX_LINK_CHARS,
  MAX_STATE_BYTES,
} from "../../www/share.js";
import { inLanguage } from "./support/language.mjs";

test("a state survives the round trip", async () => {
  const s = {
    ...defaultState(),
    move: "M7",
    optimized: true,
    options: { model: "classic", epsilon: 250 },
    params: { a: [1.5, 2] },
  };
  const hash = await encodeState(s);
  assert.match(hash, /^#s1\.[A-Za-z0-9_-]+$/);
  assert.deepEqual((await decodeState(hash)).state, s);
});

test("truncated, foreign and future links give messages", async () => {
  const hash = await encodeState(defaultState());
  for (const bad of [hash.slice(0, hash.length - 6), "#hello", "#s1.!!!", "#s1.", `#s${LINK_VERSION + 1}.abc`]) {
    const r = await decodeState(bad);
    assert.ok(typeof r.error === "string" && r.error.length > 10, `${bad}: ${JSON.stringify(r)}`);
  }
  assert.match((await decodeState(`#s${LINK_VERSION + 1}.abc`)).error, /newer version/);
  assert.equal((await decodeState("")).state, null);
});

test("a bad link is worded in the page's language", async () => {
  const hash = await encodeState(defaultState());
  const wrong = await encodeState({ ...defaultState(), optimized: "yes" });
  await inLanguage("zh", async () => {
    for (const bad of [
      hash.slice(0, hash.length - 6),
      "#hello",
      "#s1.!!!",
      `#s${LINK_VERSION + 1}.abc`,
      "#s0.abc",
      wrong,
    ]) {
      const { error } = await decodeState(bad);
      assert.ok(
        error && !/[A-Za-z]{4,}/.test(error.replace(/Salto|base64url|JSON|true|false/g, "")),
        `${bad}: ${error}`,
      );
    }
  });
});

test("a well-formed link with a wrong state is refused by field", async () => {
  const wrong = await encodeState({ ...defaultState(), options: { model: "magic", epsilon: 1 } });
  assert.match((await decodeState(wrong)).error, /model/);
});

test("random input never throws", async () => {
  let seed = 2008;
  const rand = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_.#s1=%";
  const good = await encodeState(defaultState());
  for (let i = 0; i < 400; i++) {
    let text;
    if (i % 2 === 0) {
      const n = Math.floor(rand() * 120);
      text = `#s1.${Array.from({ length: n }, () => alphabet[Math.floor(rand() * alphabet.length)]).join("")}`;
    } else {
      const chars = good.split("");
      const k = 4 + Math.floor(rand() * (chars.length - 4));
      chars[k] = alphabet[Math.floor(rand() * 64)];
      text = chars.join("");
    }
    const r = await decodeState(text);
    assert.ok(r.state !== undefined || typeof r.error === "string");
  }
});

test("the largest state makes a link within the length limit, and a longer link is refused unread", async () => {
  const base = JSON.stringify({ ...defaultState(), custom: { note: "" } }).length;
  const largest = { ...defaultState(), custom: { note: incompressible(MAX_STATE_BYTES - base) } };
  assert.equal(JSON.stringify(largest).length, MAX_STATE_BYTES);
  const hash = await encodeState(largest);
  assert.ok(hash.length <= MAX_LINK_CHARS, `${hash.length} > ${MAX_LINK_CHARS}`);
  assert.deepEqual((await decodeState(hash)).state, largest);
  const over = `#s1.${"A".repeat(MAX_LINK_CHARS - 3)}`;
  assert.equal(over.length, MAX_LINK_CHARS + 1);
  assert.match(
    (await decodeState(over)).error,
    new RegExp(`${MAX_LINK_CHARS + 1} characters.*at most ${MAX_LINK_CHARS}`),
  );
});

test("a state one byte over the limit is refused, however well it compresses", async () => {
  const base = JSON.stringify({ ...defaultState(), custom: { note: "" } }).length;
  const over = { ...defaultState(), custom: { note: "0".repeat(MAX_STATE_BYTES + 1 - base) } };
  const hash = await encodeState(over);
  assert.ok(hash.length < 10_000, "a run of zeros compresses to a short link");
  assert.match((await decodeState(hash)).error, /larger than 1048576 bytes/);
});
