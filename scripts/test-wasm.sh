#!/usr/bin/env bash
# The wasm build of the core in headless Chromium (wasm-bindgen-test): same objectives as the native build, errors
# for bad input. Installs what it needs when missing (scripts/lib/tools.sh): the wasm32 target, Debian's chromium
# and chromium-driver, and wasm-bindgen-cli at the pinned version (a cargo install of about 6 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/tools.sh
ensure_wasm_target
ensure_chromium
ensure_wasm_bindgen

# The native numbers the browser must reproduce.
cargo build --release --bin salto
reference="{\"M1\": $(target/release/salto eval M1 --json), \"M7\": $(target/release/salto eval M7 --json)}"

# Chromium as root needs --no-sandbox; the runner adds headless, no-sandbox and disable-dev-shm-usage itself.
SALTO_NATIVE_REFERENCE="$reference" \
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
CHROMEDRIVER="$(command -v chromedriver)" \
WASM_BINDGEN_TEST_TIMEOUT=180 \
  cargo test --release --target wasm32-unknown-unknown --test web
