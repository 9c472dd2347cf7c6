#!/usr/bin/env bash
# Builds the wasm packages.
#   scripts/build.sh web     -> www/pkg (lean: the library course pages load) and www/pkg-extras
#                               (with the "extras" feature, for www/extras.html), ES modules
#   scripts/build.sh nodejs  -> target/pkg-node (lean) and target/pkg-node-extras, CommonJS
# The lean package leaves out the beyond-the-serial-arm modules (cargo feature "extras") to stay
# under 150 KiB of gzipped wasm.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
cd "$root"
case "${1:-web}" in
  web)
    wasm-pack build --release --target web --out-dir www/pkg --no-pack -- --no-default-features
    wasm-pack build --release --target web --out-dir www/pkg-extras --no-pack ;;
  nodejs)
    wasm-pack build --release --target nodejs --out-dir target/pkg-node -- --no-default-features
    wasm-pack build --release --target nodejs --out-dir target/pkg-node-extras ;;
  *) echo "usage: scripts/build.sh web|nodejs" >&2; exit 2 ;;
esac
