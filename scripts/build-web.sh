#!/usr/bin/env bash
# Builds the page into dist/: the core's wasm for the web worker and the renderer's wasm for the page (separate
# modules, so the worker carries no renderer; the renderer in a WebGPU and a WebGL2 build), wasm-bindgen glue,
# wasm-opt -Os, the HTML/JS/CSS, uPlot and the video muxers.
# Installs the wasm32 target, wasm-bindgen-cli and the npm packages when missing. Prints the modules' sizes.
# SALTO_WASM_OPT=0 skips wasm-opt (faster, larger).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/tools.sh

ensure_wasm_target
ensure_wasm_bindgen
ensure_npm_packages

# The core built for speed, the renderer for size (Cargo.toml, profile web-render), once per backend: the page
# loads WebGPU's build, and WebGL2's only where WebGPU gives no adapter (render/Cargo.toml, www/early.js).
# Each build in its own target directory: one directory would relink the other build's module on every run.
wasm=target/wasm32-unknown-unknown
cargo build --release --target wasm32-unknown-unknown -p salto --lib
for backend in webgpu webgl; do
  cargo build --profile web-render --target wasm32-unknown-unknown -p salto-render --features "$backend" \
    --target-dir "target/render-$backend"
  cp "target/render-$backend/wasm32-unknown-unknown/web-render/salto_render.wasm" \
    "$wasm/salto_render_$backend.wasm"
done
rm -rf dist.tmp && mkdir -p dist.tmp/pkg dist.tmp/vendor dist.tmp/www
for built in release/salto salto_render_webgpu salto_render_webgl; do
  module="${built#*/}"
  wasm-bindgen --target web --no-typescript --out-dir dist.tmp/pkg "$wasm/$built.wasm"
  if [ "${SALTO_WASM_OPT:-1}" != 0 ]; then
    node_modules/.bin/wasm-opt -Os "dist.tmp/pkg/${module}_bg.wasm" -o "dist.tmp/pkg/${module}_bg.wasm"
  fi
done
cp index.html dist.tmp/
cp www/*.js www/*.css dist.tmp/www/
cp node_modules/uplot/dist/uPlot.esm.js node_modules/uplot/dist/uPlot.min.css dist.tmp/vendor/
cp node_modules/uplot/LICENSE dist.tmp/vendor/uPlot.LICENSE
# The video muxers, loaded only when a video is made (www/recorder.js).
for muxer in mp4-muxer webm-muxer; do
  cp "node_modules/$muxer/build/$muxer.mjs" dist.tmp/vendor/
  cp "node_modules/$muxer/LICENSE" "dist.tmp/vendor/$muxer.LICENSE"
done
node scripts/preloads.mjs dist.tmp
rm -rf dist && mv dist.tmp dist

for module in salto salto_render_webgpu salto_render_webgl; do
  f="dist/pkg/${module}_bg.wasm"
  printf '%-24s %8d bytes, %8d gzipped\n' "$module.wasm" "$(stat -c %s "$f")" "$(gzip -9 -c "$f" | wc -c)"
done
echo "built dist/"
