#!/usr/bin/env bash
# The wasm build of the core in headless Chromium (wasm-bindgen-test): same objectives as the native build, errors
# for bad input. Installs what it needs when missing: the wasm32 target, Debian's chromium and chromium-driver, and
# wasm-bindgen-cli at the version Cargo.lock pins (a cargo install of about 6 minutes on 2 cores, skipped when the
# installed one matches).
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=0.2.130
rustup target list --installed | grep -q '^wasm32-unknown-unknown$' || rustup target add wasm32-unknown-unknown
if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq chromium chromium-driver
fi
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
  # No --locked: one of its locked dependencies is not available from this registry (../shared/TOOLCHAIN.md).
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi

# The native numbers the browser must reproduce.
cargo build --release --bin salto
reference="{\"M1\": $(target/release/salto eval M1 --json), \"M7\": $(target/release/salto eval M7 --json)}"

# Chromium as root needs --no-sandbox; the runner adds headless, no-sandbox and disable-dev-shm-usage itself.
SALTO_NATIVE_REFERENCE="$reference" \
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
CHROMEDRIVER="$(command -v chromedriver)" \
WASM_BINDGEN_TEST_TIMEOUT=180 \
  cargo test --release --target wasm32-unknown-unknown --test web
