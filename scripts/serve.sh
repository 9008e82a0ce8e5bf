#!/usr/bin/env bash
# Sets up a fresh machine, builds the wasm modules and the page, and serves it on http://127.0.0.1:8000.
# Needs Rust (rustup) and Node.js with npm; installs the rest. PORT=8080 bash scripts/serve.sh picks another port.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo >/dev/null || { echo "cargo not found: install Rust (https://rustup.rs) first" >&2; exit 1; }
bash scripts/build-web.sh
exec node scripts/serve.mjs dist "${PORT:-8000}"
