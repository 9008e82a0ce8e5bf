// The build's preload hints follow the page's static imports, multi-line ones included.
import assert from "node:assert/strict";
import { test } from "node:test";
import { importsOf } from "../../scripts/preloads.mjs";

test("every static import of a module is found, relative to the page", () => {
  const text = `import { a } from "./a.js";
import {
  b,
  c,
} from "../pkg/b.js";
export { d } from "./d.js";
import "./side.js";
const lazy = await import("./lazy.js");
// import { e } from "./commented.js" is not at the start of a line of code
`;
  assert.deepEqual(importsOf(text, "www/app.js"), ["www/a.js", "pkg/b.js", "www/d.js", "www/side.js"]);
});
