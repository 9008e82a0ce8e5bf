#!/usr/bin/env bash
# Sets up a fresh machine for the command line, builds it, and runs the main job: the seven moves and the
# objective of their keyframe interpolation. Safe to rerun: steps already done are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cargo >/dev/null || { echo "cargo not found: install Rust (https://rustup.rs) first" >&2; exit 1; }
cargo build --release --bin salto
salto=target/release/salto
"$salto" moves
echo
for m in M1 M2 M3 M4 M5 M6 M7; do
  "$salto" eval "$m"
done
echo
echo "More: $salto help"
