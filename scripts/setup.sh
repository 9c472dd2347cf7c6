#!/usr/bin/env bash
# Installs what building and testing need, skipping whatever is already there:
# the wasm32 target, a nightly toolchain with rust-src (the lean build rebuilds std for size), wasm-pack, wasm-bindgen-cli at the version pinned in Cargo.toml, and npm's
# binaryen (wasm-opt), playwright-core, esbuild and typescript. With --browser also Debian's chromium.
# Source it (". scripts/setup.sh") so that node_modules/.bin lands on PATH.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
say() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"; rustup target add wasm32-unknown-unknown
fi

# The lean package is built with nightly's -Zbuild-std and panic=immediate-abort (scripts/build.sh):
# std rebuilt for size takes 24 KB off its gzipped wasm, which is what lets URDF import fit the
# 150 KiB budget. The rest of the project, and every test, uses the stable toolchain.
if ! rustup run nightly rustc --version >/dev/null 2>&1; then
  say "installing a nightly toolchain for the lean build"; rustup toolchain install nightly --profile minimal
fi
if ! rustup component list --toolchain nightly --installed | grep -q '^rust-src'; then
  say "adding rust-src to nightly"; rustup component add rust-src --toolchain nightly
fi

for component in clippy rustfmt; do
  if ! rustup component list --installed | grep -q "^$component"; then
    say "adding the $component component"; rustup component add "$component"
  fi
done

if ! command -v wasm-pack >/dev/null; then
  say "installing wasm-pack (about 2.5 minutes)"; cargo install wasm-pack --locked
fi

# wasm-pack looks for the wasm-bindgen CLI matching the crate exactly; it cannot download one here.
want=$(grep -E '^wasm-bindgen = "=' "$root/Cargo.toml" | sed -E 's/.*"=([0-9.]+)".*/\1/')
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-cli $want (about 7 minutes)"
  # --locked fails when a locked dependency is missing from the registry mirror; then resolve afresh.
  cargo install wasm-bindgen-cli --version "$want" --locked || cargo install wasm-bindgen-cli --version "$want"
fi

if [ ! -x "$root/node_modules/.bin/wasm-opt" ] || [ ! -d "$root/node_modules/playwright-core" ] || [ ! -x "$root/node_modules/.bin/esbuild" ] || [ ! -x "$root/node_modules/.bin/tsc" ]; then
  say "installing npm dev tools (binaryen's wasm-opt, playwright-core, esbuild, typescript)"
  (cd "$root" && npm ci --no-audit --no-fund)
fi

if [ "${1:-}" = "--browser" ] && [ ! -x /usr/bin/chromium ]; then
  say "installing Debian's chromium for the browser tests"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  apt="$sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get"
  $apt install -y chromium || { $apt update && $apt install -y chromium; }
fi
