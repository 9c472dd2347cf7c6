#!/usr/bin/env bash
# Builds the wasm packages.
#   scripts/build.sh web      -> www/pkg and www/pkg-extras (ES modules, for the pages)
#   scripts/build.sh nodejs   -> target/pkg-node and target/pkg-node-extras (CommonJS glue)
#   scripts/build.sh package  -> both of the above, then the npm package in target/package/
# Two builds, one crate:
#   lean  (pkg, pkg-node): the library that course pages load: orientation, transforms, chains and
#         inverse kinematics and URDF import, without the cargo feature "extras"; opt-level "z",
#         wasm-opt -Oz and std rebuilt for size keep it under 150 KiB of gzipped wasm: nightly's
#         -Zbuild-std with optimize_for_size, panic=immediate-abort (a panic was already a trap
#         with panic=abort; this drops the formatting of its message) and -Zlocation-detail=none
#         (no file names and lines in the wasm), and -Zfmt-debug=none (Debug formatting compiles
#         to nothing: the library's messages never use it, and serde's type errors, which quote a
#         string with Debug, are reworded by binding/input.rs from the value itself). That takes
#         27 KB off the gzipped wasm. LLVM's inliner at threshold 20 (-inline-threshold given on the
#         command line replaces opt-level z's threshold of 5 for minsize functions): nalgebra's
#         one-line vector operations (v * s, a + b, dot) are then inlined instead of called (at 10:
#         190 B smaller than at 5, ikineAll 0.92-0.94x, ikine 0.85x in node; at 20, against 10:
#         1.3 KB larger, ikine 0.94-0.98x, ikineAll 0.95x; at 25 another 0.9 KB for 0.96-1.00x).
#         --cfg armature_lean optimises the two hottest kernels, the Levenberg-Marquardt loop and
#         the forward kinematics with the Jacobian, for speed (src/lib.rs). Built in
#         target/lean, so that it never invalidates the stable builds in target/.
#   full  (pkg-extras, pkg-node-extras): everything, with the "extras" feature (Delta, five-bar,
#         frame trees, tendons, symbolic FK, workspaces), at opt-level 3 and wasm-opt -O3: about
#         twice as fast in IK, and about 230 KB gzipped. www/extras.html loads it.
# The entries that users load are hand-written, in src/binding/js/: index.js (browsers and bundlers;
# scripts/web-entry.mjs appends a load check for each export of the glue), index.cjs and index.mjs
# (node); each applies the freed-object guard of freed.js to the generated classes. The pages import www/pkg/index.js and www/pkg-extras/index.js.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
cd "$root"
features="--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue"
js=src/binding/js

# The lean build's wasm-opt passes: -O2 before -Oz (to convergence) and the producers section
# dropped came out 230 B gzipped smaller than -Oz alone (-Oz --converge alone: no gain).
# --low-memory-unused (1.4 KB smaller): binaryen may fold address arithmetic into load and store
# offsets, assuming the lowest 1 KiB of memory is never addressed. It is not: Rust lays out wasm32
# with the stack first, the stack growing down from 1 MiB towards 0, so only a stack within 1 KiB
# of overflowing (which traps a few frames later anyway) would reach it; emscripten builds make
# the same assumption by default.
lean_opt="-O2 -Oz --converge --strip-producers --low-memory-unused"

build() { # target out-dir "wasm-opt flags" [cargo args...]
  local target=$1 out=$2 level=$3; shift 3
  wasm-pack build --release --target "$target" --out-dir "$out" --no-pack "$@"
  # shellcheck disable=SC2086 # the flags are words
  wasm-opt $level $features "$out/armature_bg.wasm" -o "$out/armature_bg.wasm"
}

# the lean build's cargo settings (see the top of this file)
lean() {
  RUSTUP_TOOLCHAIN=nightly CARGO_TARGET_DIR="$root/target/lean" \
    RUSTFLAGS="-Zunstable-options -Cpanic=immediate-abort -Zlocation-detail=none -Zfmt-debug=none -Cllvm-args=-inline-threshold=20 --cfg armature_lean" \
    build "$@" -- --no-default-features -Z build-std=std,panic_abort -Z build-std-features=optimize_for_size
}

web() {
  lean web www/pkg "$lean_opt"
  CARGO_PROFILE_RELEASE_OPT_LEVEL=3 CARGO_TARGET_DIR="$root/target/full" build web www/pkg-extras -O3
  # index.js: its hand-written head with a load check appended for each export of the glue
  for out in www/pkg www/pkg-extras; do cp "$js/index.d.ts" "$js/freed.js" "$out/"; node scripts/web-entry.mjs "$out"; done
}

nodejs() {
  lean nodejs target/pkg-node "$lean_opt"
  CARGO_PROFILE_RELEASE_OPT_LEVEL=3 CARGO_TARGET_DIR="$root/target/full" build nodejs target/pkg-node-extras -O3
}

# target/package/ (what `npm pack` ships; package.json "files" lists these four folders):
#   web/  web-extras/    from www/pkg, www/pkg-extras: index.js (+ .d.ts), freed.js, the web glue
#                        armature.js (+ .d.ts), its snippets/ and armature_bg.wasm (+ wasm.d.ts, the
#                        types of the ./wasm subpath)
#   node/ node-extras/   from target/pkg-node(-extras): index.cjs, index.mjs (+ index.d.mts),
#                        freed.cjs, the nodejs glue as armature.cjs (+ armature.d.cts), its snippets/
#                        and armature_bg.wasm
# The package is "type": "module", so the CommonJS files end in .cjs. The nodejs glue require()s
# its ES-module snippets, which needs node's require(esm): hence engines ^20.19 || >=22.12.
# The package's README: the repository README's opening, its conventions and its library
# sections (JS, URDF, inverse kinematics up to its speed tables), then where the rest is. The
# repository README stays the one source; this is a cut of it.
package_readme() {
  awk '
    /^## Two commands/ { skip = 1 }
    /^## Conventions/ { skip = 0 }
    /^### Inverse kinematics speed/ { exit }
    !skip { print }
  ' README.md
  printf '%s\n' '' '## More' '' \
    'The repository'"'"'s README has the rest: the page and how to embed it in a course page,' \
    '`<armature-arm>`, motion, the extras of the full build (symbolic kinematics, parallel' \
    'manipulators, tendons, workspaces), speed and size against the peers, and the lecture'"'"'s slips.'
}

package() {
  local pkg=target/package
  rm -rf "$pkg"; mkdir -p "$pkg"
  for build in "" -extras; do
    local web=www/pkg$build node=target/pkg-node$build
    mkdir -p "$pkg/web$build" "$pkg/node$build"
    cp -r "$web/index.js" "$web/index.d.ts" "$web/freed.js" "$web/armature.js" "$web/armature.d.ts" \
      "$web/armature_bg.wasm" "$web/snippets" "$js/wasm.d.ts" "$pkg/web$build/"
    sed 's|/\* @ts-self-types="./armature.d.ts" \*/|/* @ts-self-types="./armature.d.cts" */|' "$node/armature.js" > "$pkg/node$build/armature.cjs"
    cp "$node/armature.d.ts" "$pkg/node$build/armature.d.cts"
    cp -r "$node/armature_bg.wasm" "$node/snippets" "$js/index.cjs" "$js/index.mjs" "$js/index.d.mts" "$pkg/node$build/"
    esbuild "$js/freed.js" --format=cjs --log-level=warning --outfile="$pkg/node$build/freed.cjs" \
      --banner:js="// Made by scripts/build.sh from src/binding/js/freed.js (esbuild --format=cjs): edit that file."
  done
  # version, description and repository come from Cargo.toml, the one place they are written
  cargo_field() { sed -nE "0,/^\[dependencies\]/s/^$1 = \"(.*)\"$/\1/p" Cargo.toml; }
  VERSION=$(cargo_field version) DESCRIPTION=$(cargo_field description) REPOSITORY=$(cargo_field repository) \
    node -e '
      const fs = require("fs");
      const p = JSON.parse(fs.readFileSync(process.argv[1], "utf8"));
      Object.assign(p, { version: process.env.VERSION, description: process.env.DESCRIPTION, repository: process.env.REPOSITORY });
      for (const [k, v] of Object.entries(p)) if (v === "(from Cargo.toml)" || v === "") throw new Error(`package.json: no ${k} in Cargo.toml`);
      fs.writeFileSync(process.argv[2], JSON.stringify(p, null, 2) + "\n");
    ' "$js/package.template.json" "$pkg/package.json"
  package_readme > "$pkg/README.md"
  cp LICENSE "$pkg/"
  echo "npm package $(node -p 'const p = require("./target/package/package.json"); p.name + "@" + p.version') in $pkg/"
}

case "${1:-web}" in
  web) web ;;
  nodejs) nodejs ;;
  package) web; nodejs; package ;;
  *) echo "usage: scripts/build.sh web|nodejs|package" >&2; exit 2 ;;
esac
