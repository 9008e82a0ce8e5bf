// How the worker reports a failure. A wasm trap (a panic or an abort inside the core) leaves the core's memory in an
// unknown state, so it is said in words and the page replaces the worker; any other error is the core's own
// message, which names the problem, with the problem as data where the core gave it (for the page's words).
export function errorReply(id, err) {
  if (typeof WebAssembly !== "undefined" && err instanceof WebAssembly.RuntimeError) {
    return {
      id,
      ok: false,
      crashed: true,
      error: `the computation stopped on an internal error (${err.message}); the worker was restarted and nothing on the page changed`,
    };
  }
  const reply = { id, ok: false, error: String(err?.message ? err.message : err) };
  if (err?.problem) reply.problem = err.problem;
  return reply;
}
