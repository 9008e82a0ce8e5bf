// A static file server for dist/, used by scripts/serve.sh and by the end-to-end tests. It serves files under its
// root and nothing else: paths are resolved and compared by their relation to the root (not by a string prefix),
// symbolic links that lead outside the root are refused, only GET and HEAD are answered, and every response
// carries the page's Content-Security-Policy (also set as a meta tag in index.html, for other static hosts) and
// X-Content-Type-Options: nosniff.

import { createReadStream } from "node:fs";
import { realpath, stat } from "node:fs/promises";
import { createServer } from "node:http";
import { extname, isAbsolute, join, relative, resolve, sep } from "node:path";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
};

// What the page may load and run: its own files, its wasm modules (compiled by the browser, hence
// 'wasm-unsafe-eval'), data: and blob: images (the favicon, exports), blob: media (a video the page recorded, a
// local video opened beside the model); no inline script, no plugins, no framing.
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "media-src 'self' blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  "frame-ancestors 'none'",
].join("; ");

const SECURITY_HEADERS = {
  "content-security-policy": CONTENT_SECURITY_POLICY,
  "x-content-type-options": "nosniff",
  "referrer-policy": "no-referrer",
};

// Is `file` (absolute) the root itself or inside it?
function inside(root, file) {
  const r = relative(root, file);
  return r === "" || (!r.startsWith(`..${sep}`) && r !== ".." && !isAbsolute(r));
}

// The file a request path names, or null when it names nothing we serve.
async function fileFor(root, realRoot, urlPath) {
  let path;
  try {
    path = decodeURIComponent(urlPath);
  } catch {
    return null; // malformed percent-encoding
  }
  if (path.includes("\0")) return null;
  let file = resolve(root, `.${path.startsWith("/") ? path : `/${path}`}`);
  if (!inside(root, file)) return null;
  try {
    if ((await stat(file)).isDirectory()) file = join(file, "index.html");
    const real = await realpath(file);
    if (!inside(realRoot, real)) return null; // a symbolic link out of the root
    return (await stat(real)).isFile() ? real : null;
  } catch {
    return null;
  }
}

function answer(res, status, text, headers = {}) {
  res.writeHead(status, { ...SECURITY_HEADERS, "content-type": "text/plain; charset=utf-8", ...headers });
  res.end(text);
}

export async function serve(root, port = 8000, host = "127.0.0.1") {
  const base = resolve(root);
  const realBase = await realpath(base);
  const server = createServer(async (req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      answer(res, 405, "method not allowed", { allow: "GET, HEAD" });
      return;
    }
    let urlPath;
    try {
      urlPath = new URL(req.url, "http://localhost").pathname;
    } catch {
      answer(res, 400, "bad request");
      return;
    }
    const file = await fileFor(base, realBase, urlPath);
    if (!file) {
      answer(res, 404, "not found");
      return;
    }
    res.writeHead(200, {
      ...SECURITY_HEADERS,
      "content-type": TYPES[extname(file)] ?? "application/octet-stream",
      "cache-control": "no-cache",
    });
    if (req.method === "HEAD") {
      res.end();
      return;
    }
    createReadStream(file)
      .on("error", () => res.destroy())
      .pipe(res);
  });
  return new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(port, host, () => ok(server));
  });
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [root = "dist", port = "8000"] = process.argv.slice(2);
  await serve(root, Number(port));
  console.log(`Salto is served at http://127.0.0.1:${port}/ (Ctrl-C stops)`);
}
