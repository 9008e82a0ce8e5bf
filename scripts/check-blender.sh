#!/usr/bin/env bash
# Optional check (not in CI, Blender is large): Salto's BVH export opened in Blender (Debian's blender package)
# poses every joint as the file says, and Blender's own export of it imports back into the same motion.
#   bash scripts/check-blender.sh [MOVE]    (default M5; writes artifacts/blender/)
set -euo pipefail
cd "$(dirname "$0")/.."
move="${1:-M5}"
if ! command -v blender >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq blender
fi
cargo build --release --bin salto
mkdir -p artifacts/blender
target/release/salto export "$move" --bvh --fps 30 > "artifacts/blender/$move.bvh"
blender -b --python scripts/blender_bvh_check.py -- "artifacts/blender/$move.bvh" "artifacts/blender/$move-blender.bvh" \
  2>&1 | grep -E "WORST|EXPORTED|Error"
target/release/salto import-bvh "artifacts/blender/$move-blender.bvh" > "artifacts/blender/$move-blender.json"
target/release/salto eval "artifacts/blender/$move-blender.json"
target/release/salto eval "$move"
