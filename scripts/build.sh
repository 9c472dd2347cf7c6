#!/usr/bin/env bash
# Builds the wasm packages.
#   scripts/build.sh web     -> www/pkg and www/pkg-extras (ES modules, for the pages)
#   scripts/build.sh nodejs  -> target/pkg-node and target/pkg-node-extras (CommonJS, for tests)
# Two packages, one crate:
#   lean  (pkg, pkg-node): the library that course pages load: orientation, transforms, chains and
#         inverse kinematics, without the cargo feature "extras"; opt-level "s" and wasm-opt -Os
#         keep it under 150 KiB of gzipped wasm.
#   full  (pkg-extras, pkg-node-extras): everything, with the "extras" feature (Delta, five-bar,
#         frame trees, tendons, symbolic FK, workspaces), at opt-level 3 and wasm-opt -O3: about
#         twice as fast in IK, and about 230 KB gzipped. www/extras.html loads it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
cd "$root"
features="--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue"

build() { # target out-dir wasm-opt-level [cargo args...]
  local target=$1 out=$2 level=$3; shift 3
  wasm-pack build --release --target "$target" --out-dir "$out" --no-pack "$@"
  wasm-opt "$level" $features "$out/armature_bg.wasm" -o "$out/armature_bg.wasm"
}

case "${1:-web}" in
  web)
    build web www/pkg -Os -- --no-default-features
    CARGO_PROFILE_RELEASE_OPT_LEVEL=3 CARGO_TARGET_DIR="$root/target/full" build web www/pkg-extras -O3 ;;
  nodejs)
    build nodejs target/pkg-node -Os -- --no-default-features
    CARGO_PROFILE_RELEASE_OPT_LEVEL=3 CARGO_TARGET_DIR="$root/target/full" build nodejs target/pkg-node-extras -O3 ;;
  *) echo "usage: scripts/build.sh web|nodejs" >&2; exit 2 ;;
esac
