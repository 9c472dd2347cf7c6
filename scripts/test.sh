#!/usr/bin/env bash
# Runs every test: native cargo tests (unit, doc, reference vectors), the core through the wasm
# boundary in node (wasm-pack test --node), the reference check (tests/node/vectors.cjs against
# tests/data) on both --target nodejs builds, node-side API tests, and the page in headless Chromium.
# Installs what is missing first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
. "$root/scripts/setup.sh" --browser
cd "$root"
step() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

step "native: cargo test"
cargo test --quiet            # unit, integration and doc tests
cargo bench --no-run --quiet  # the benchmarks compile (they are run by hand: see README)

step "wasm: wasm-pack test --node"
log=$(mktemp)
wasm-pack test --node --release 2>&1 | tee "$log"
ran=$(grep -Eo 'test result: ok\. [0-9]+ passed' "$log" | awk '{s += $4} END {print s + 0}')
declared=$(grep -rhoE '^\s*#\[wasm_bindgen_test\]' tests src | wc -l)
echo "wasm tests that ran: $ran of $declared declared"
if [ "$ran" -lt "$declared" ] || [ "$ran" -eq 0 ]; then echo "wasm-pack test skipped tests (a run_in_browser configuration?)" >&2; exit 1; fi

step "reference vectors through the nodejs package"
scripts/build.sh nodejs
node tests/node/vectors.cjs target/pkg-node/armature.js tests/data

step "node: API tests through the generated JS"
node tests/node/api.test.cjs target/pkg-node/armature.js
node tests/node/ik.test.cjs target/pkg-node/armature.js
node tests/node/extras.test.cjs target/pkg-node-extras/armature.js
node tests/node/api.test.cjs target/pkg-node-extras/armature.js  # the full build keeps the core API
node tests/node/ik.test.cjs target/pkg-node-extras/armature.js
node tests/node/vectors.cjs target/pkg-node-extras/armature.js tests/data

step "size: the lean package's wasm, gzipped (budget 150 KiB)"
size=$(gzip -9 -c target/pkg-node/armature_bg.wasm | wc -c)
echo "lean: $size bytes; full (extras, opt-level 3): $(gzip -9 -c target/pkg-node-extras/armature_bg.wasm | wc -c) bytes"
if [ "$size" -gt 153600 ]; then echo "the lean package is over 150 KiB gzipped" >&2; exit 1; fi

step "browser: the page in headless Chromium"
scripts/build.sh web
for t in tests/browser/*.mjs; do node "$t"; done

echo; echo "all tests passed"
