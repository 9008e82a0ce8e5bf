#!/usr/bin/env bash
# Runs every check: formatting, lints, the test suite, the wasm32 build of the core, and the wasm core's tests in
# headless Chromium. Installs what the checks need (rustfmt, clippy, the wasm32 target; for the browser tests
# Debian's chromium and chromium-driver and wasm-bindgen-cli, see scripts/test-wasm.sh) when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

have_component() { rustup component list --installed 2>/dev/null | grep -q "^$1"; }
if command -v rustup >/dev/null; then
  for c in rustfmt clippy; do have_component "$c" || rustup component add "$c"; done
  rustup target list --installed | grep -q '^wasm32-unknown-unknown$' || rustup target add wasm32-unknown-unknown
fi

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --all-targets -- -D warnings
echo "== cargo test"
cargo test
echo "== the core builds for wasm32"
cargo build --lib --release --target wasm32-unknown-unknown
echo "== the wasm core in headless Chromium"
bash scripts/test-wasm.sh
echo "== all checks passed"
