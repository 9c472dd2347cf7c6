#!/usr/bin/env bash
# Builds the wasm package: `scripts/build.sh web` -> www/pkg (ES module for the page),
# `scripts/build.sh nodejs` -> target/pkg-node (CommonJS, for node tests and checks).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
cd "$root"
case "${1:-web}" in
  web) wasm-pack build --release --target web --out-dir www/pkg --no-pack ;;
  nodejs) wasm-pack build --release --target nodejs --out-dir target/pkg-node ;;
  *) echo "usage: scripts/build.sh web|nodejs" >&2; exit 2 ;;
esac
