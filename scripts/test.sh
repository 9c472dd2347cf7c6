#!/usr/bin/env bash
# Runs every test: native cargo tests (unit, doc, reference vectors), the core through the wasm
# boundary in node (wasm-pack test --node), then, on the npm package that scripts/build.sh package
# assembles in target/package: the reference check (tests/node/vectors.cjs against tests/data) and
# the node-side API tests through both builds' node entries, the size budget, the package installed
# from its tarball (tests/package/run.mjs); last the pages in headless Chromium. Installs what is
# missing first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
. "$root/scripts/setup.sh" --browser
cd "$root"
step() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

step "style: cargo fmt --check, cargo clippy -D warnings (both feature sets), cargo doc -D warnings"
cargo fmt --check
cargo clippy --quiet --all-targets -- -D warnings
cargo clippy --quiet --all-targets --no-default-features -- -D warnings
# the API docs as docs.rs builds them (default features): no broken or private links
RUSTDOCFLAGS="-D warnings" cargo doc --quiet --no-deps

step "native: cargo test"
cargo test --quiet            # unit, integration and doc tests (default features: with extras)
cargo test --quiet --no-default-features --lib --tests  # the lean build's feature set
cargo bench --no-run --quiet  # the benchmarks compile (they are run by hand: see README)

step "wasm: wasm-pack test --node"
log=$(mktemp)
wasm-pack test --node --release 2>&1 | tee "$log"
# the #[wasm_bindgen_test] tests' results, before the doc tests (which wasm-pack also runs, natively:
# counting them too would hide skipped wasm tests)
ran=$(awk '/Doc-tests/ {exit} /test result: ok\. [0-9]+ passed/ {s += $4} END {print s + 0}' "$log")
declared=$(grep -rhoE '^\s*#\[wasm_bindgen_test\]' tests src | wc -l)
echo "wasm tests that ran: $ran of $declared declared"
if [ "$ran" -ne "$declared" ] || [ "$ran" -eq 0 ]; then echo "wasm-pack test ran $ran of the $declared wasm tests (a run_in_browser configuration?)" >&2; exit 1; fi

step "build: the pages' packages, the node builds and the npm package (scripts/build.sh package)"
scripts/build.sh package
# the node tests load the package's node entries, exactly what users of the package require()
lean=target/package/node/index.cjs
full=target/package/node-extras/index.cjs

step "reference vectors through both packages' node entries"
node tests/node/vectors.cjs "$lean" tests/data
node tests/node/vectors.cjs "$full" tests/data

step "node: API tests through the package entries"
node tests/node/api.test.cjs "$lean"
node tests/node/ik.test.cjs "$lean"
node tests/node/extras.test.cjs "$full"
node tests/node/api.test.cjs "$full"  # the full build keeps the core API
node tests/node/ik.test.cjs "$full"
node tests/node/urdf.test.cjs "$lean"
node tests/node/urdf.test.cjs "$full"
node tests/node/redundant.test.cjs "$lean"
node tests/node/redundant.test.cjs "$full"
node tests/node/motion.test.cjs "$full"  # trajectories are in the full build only (size budget)

step "node: the web entry before and after the wasm is loaded (every export's load check)"
node tests/node/web-entry.test.mjs target/package/web
node tests/node/web-entry.test.mjs target/package/web-extras --async

step "node: hostile input, each sent 10 000 times, through both package entries"
node tests/node/hostile.test.cjs "$lean"
node tests/node/hostile.test.cjs "$full"
node tests/node/extras-hostile.test.cjs "$full"

step "size: the lean package's wasm, gzipped (budget 150 KiB)"
for wasm in target/package/web/armature_bg.wasm target/package/node/armature_bg.wasm; do
  size=$(gzip -9 -c "$wasm" | wc -c)
  echo "lean, $wasm: $size bytes"
  if [ "$size" -gt 153600 ]; then echo "the lean package's $wasm is over 150 KiB gzipped" >&2; exit 1; fi
done
echo "full (extras, opt-level 3): $(gzip -9 -c target/package/web-extras/armature_bg.wasm | wc -c) bytes"

step "package: npm pack, install in a fresh project, node ESM and CommonJS, a bundled page in Chromium"
node tests/package/run.mjs

step "browser: the page in headless Chromium"
for t in tests/browser/*.mjs; do node "$t"; done

echo; echo "all tests passed"
