// The static server serves its root and nothing else: traversal (encoded, double-encoded, into a sibling folder
// whose name starts with the root's), symbolic links out of the root, methods other than GET and HEAD; and every
// response carries the page's security headers. The page's meta policy is the server's.
import assert from "node:assert/strict";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from "node:fs";
import { request } from "node:http";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { CONTENT_SECURITY_POLICY, serve } from "../../scripts/serve.mjs";

let dir;
let server;
let port;

before(async () => {
  dir = mkdtempSync(join(tmpdir(), "salto-serve-"));
  mkdirSync(join(dir, "dist", "www"), { recursive: true });
  mkdirSync(join(dir, "dist-other"));
  writeFileSync(join(dir, "dist", "index.html"), "<!doctype html>home");
  writeFileSync(join(dir, "dist", "www", "app.js"), "export {};");
  writeFileSync(join(dir, "dist-other", "secret.txt"), "secret");
  writeFileSync(join(dir, "outside.txt"), "outside");
  symlinkSync(join(dir, "outside.txt"), join(dir, "dist", "link-out.txt"));
  symlinkSync(join(dir, "dist", "www", "app.js"), join(dir, "dist", "link-in.js"));
  server = await serve(join(dir, "dist"), 0);
  port = server.address().port;
});

after(() => {
  server.close();
  rmSync(dir, { recursive: true, force: true });
});

// A raw request: the path goes out exactly as written (no client-side normalisation).
function get(path, method = "GET") {
  return new Promise((ok, fail) => {
    const req = request({ host: "127.0.0.1", port, path, method }, (res) => {
      let body = "";
      res.on("data", (c) => {
        body += c;
      });
      res.on("end", () => ok({ status: res.statusCode, headers: res.headers, body }));
    });
    req.on("error", fail);
    req.end();
  });
}

test("files under the root are served with their type and the security headers", async () => {
  const home = await get("/");
  assert.equal(home.status, 200);
  assert.equal(home.body, "<!doctype html>home");
  assert.equal(home.headers["content-type"], "text/html; charset=utf-8");
  assert.equal(home.headers["x-content-type-options"], "nosniff");
  assert.equal(home.headers["content-security-policy"], CONTENT_SECURITY_POLICY);
  const js = await get("/www/app.js");
  assert.equal(js.status, 200);
  assert.match(js.headers["content-type"], /^text\/javascript/);
  assert.equal((await get("/link-in.js")).status, 200, "a link that stays inside the root is fine");
});

test("nothing outside the root is served, however the path is written", async () => {
  for (const path of [
    "/../dist-other/secret.txt",
    "/..%2fdist-other%2fsecret.txt",
    "/%2e%2e/dist-other/secret.txt",
    "/%2e%2e%2fdist-other%2fsecret.txt",
    "/%252e%252e%252fdist-other%252fsecret.txt",
    "/..%5cdist-other%5csecret.txt",
    "/link-out.txt",
    "/www/../../outside.txt",
    "/%00",
    "/%zz",
    "/missing.js",
  ]) {
    const r = await get(path);
    assert.equal(r.status === 404 || r.status === 400, true, `${path}: ${r.status}`);
    assert.ok(!r.body.includes("secret") && !r.body.includes("outside"), `${path} leaked: ${r.body}`);
    assert.equal(r.headers["x-content-type-options"], "nosniff");
  }
});

test("only GET and HEAD are answered", async () => {
  for (const method of ["POST", "PUT", "DELETE", "PATCH", "TRACE", "OPTIONS"]) {
    const r = await get("/", method);
    assert.equal(r.status, 405, method);
    assert.equal(r.headers.allow, "GET, HEAD");
    assert.ok(!r.body.includes("home"), method);
  }
  const head = await get("/", "HEAD");
  assert.equal(head.status, 200);
  assert.equal(head.body, "");
});

test("the page's meta policy is the server's, less what only a header can carry", () => {
  const html = readFileSync(new URL("../../index.html", import.meta.url), "utf8");
  const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]+)">/.exec(html);
  assert.ok(meta, "index.html has a CSP meta tag");
  const headerOnly = ["frame-ancestors"];
  const expected = CONTENT_SECURITY_POLICY.split("; ").filter((d) => !headerOnly.some((h) => d.startsWith(h)));
  assert.deepEqual(meta[1].split("; "), expected);
  assert.ok(!/<script(?![^>]*\bsrc=)/.test(html), "no inline script");
});
