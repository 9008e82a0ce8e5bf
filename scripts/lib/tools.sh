# Shared by the scripts: installs what building and testing the page need, skipping what is already there.
# Everything comes from crates.io, npm or Debian packages (../shared/TOOLCHAIN.md).

WASM_BINDGEN_VERSION=0.2.130 # must equal the wasm-bindgen pinned in Cargo.toml

ensure_wasm_target() {
  rustup target list --installed | grep -q '^wasm32-unknown-unknown$' || rustup target add wasm32-unknown-unknown
}

ensure_wasm_bindgen() {
  if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
    # No --locked: one of its locked dependencies is not available from this registry (../shared/TOOLCHAIN.md).
    cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
  fi
}

ensure_npm_packages() {
  command -v npm >/dev/null || { echo "npm not found: install Node.js 18 or newer first" >&2; exit 1; }
  # package-lock.json pins uPlot, the video muxers, binaryen (wasm-opt), playwright-core and Biome (the JS formatter
  # and linter).
  if [ ! -d node_modules/uplot ] || [ ! -d node_modules/binaryen ] || [ ! -d node_modules/playwright-core ] \
    || [ ! -d node_modules/mp4-muxer ] || [ ! -d node_modules/webm-muxer ] \
    || [ ! -x node_modules/.bin/biome ] \
    || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    npm ci --no-audit --no-fund
  fi
}

# Mesa's lavapipe: a Vulkan driver on the CPU, for the renderer's native golden-image test (render/tests/golden.rs).
have_lavapipe() { compgen -G '/usr/share/vulkan/icd.d/lvp_icd*.json' >/dev/null; }

ensure_chromium() {
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null || ! have_lavapipe; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq chromium chromium-driver mesa-vulkan-drivers libvulkan1
  fi
}
