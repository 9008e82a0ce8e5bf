#!/usr/bin/env bash
# Optimisation time per move in a browser web worker (wasm, headless Chromium) beside native, on this machine.
# Needs what scripts/test-wasm.sh installs; run that once first.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --bin salto
echo "== native (salto table1)"
target/release/salto table1 2>/dev/null | grep -E '^\| M'
target/release/salto table1 --model physical 2>/dev/null | grep -E '^\| M'
echo "== wasm in a dedicated worker"
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
CHROMEDRIVER="$(command -v chromedriver)" \
WASM_BINDGEN_TEST_TIMEOUT=1200 \
  cargo test --release --target wasm32-unknown-unknown --bench wasm_worker -- --nocapture 2>&1 | grep -E 'wasm-worker|test result'
