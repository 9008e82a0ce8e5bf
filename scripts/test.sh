#!/usr/bin/env bash
# Runs every check: formatting and lints (Rust native and wasm32, the page's JS with Biome), the Rust tests, the
# page's JS unit tests (node --test), the wasm core's tests in headless Chromium, then builds the page and runs the
# end-to-end tests against it (WebGPU and WebGL2). Installs what the checks need when missing (rustfmt, clippy, the
# wasm32 target, wasm-bindgen-cli, npm packages, Debian's chromium, chromium-driver and lavapipe:
# scripts/lib/tools.sh). Screenshots land in artifacts/e2e/, a failing golden image's actual and difference
# pictures in artifacts/golden/.
#
# --fast: the edit loop's check (formats, lints, the native Rust tests, the JS unit tests; the golden image only
# where a Vulkan driver is found); no browser, no wasm build, no Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/tools.sh

fast=0
case "${1:-}" in
  --fast) fast=1 ;;
  "") ;;
  *) echo "usage: bash scripts/test.sh [--fast]" >&2; exit 2 ;;
esac

have_component() { rustup component list --installed 2>/dev/null | grep -q "^$1"; }
if command -v rustup >/dev/null; then
  for c in rustfmt clippy; do have_component "$c" || rustup component add "$c"; done
  [ "$fast" = 1 ] || ensure_wasm_target
fi
ensure_npm_packages
[ "$fast" = 1 ] || ensure_chromium

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== biome check (the page's JS: format and lints)"
node_modules/.bin/biome check
echo "== cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== the page's JS unit tests (node --test)"
node --import ./tests/js/support/register.mjs --test tests/js/
if [ "$fast" = 1 ]; then
  echo "== cargo test --workspace (the renderer's golden image runs only where a Vulkan driver is found)"
  cargo test --workspace
  echo "== fast checks passed (the full run adds wasm32 lints, the golden image, the wasm core and the page)"
  exit 0
fi
echo "== cargo clippy, wasm32"
cargo clippy --release --target wasm32-unknown-unknown -p salto --lib -p salto-render \
  --features salto-render/webgpu,salto-render/webgl -- -D warnings
echo "== cargo test --workspace (the renderer's golden image on lavapipe included: no skipping here)"
SALTO_REQUIRE_GPU_TEST=1 cargo test --workspace
echo "== the wasm core in headless Chromium"
bash scripts/test-wasm.sh
echo "== build the page"
bash scripts/build-web.sh
echo "== end-to-end tests of the page (playwright-core, Chromium: WebGPU, then WebGL2)"
node tests/e2e/run.mjs
echo "== all checks passed"
