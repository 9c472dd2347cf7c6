#!/usr/bin/env bash
# Armature beside its peers on the same arms and targets (README, "Inverse kinematics speed"):
# natively rs-opw-kinematics and ik-geo (bench/peers, its own cargo package: the peers never become
# dependencies of armature), and in node closed-chain-ik (bench/peers-js, its own npm package).
# Installs what it needs and skips what is there: cmake (Debian's, for ik-geo's nlopt) and the
# peers' packages. Not part of scripts/test.sh: these are measurements, not tests (the native bench
# does assert that all three libraries agree on forward kinematics and on every solution).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$root/node_modules/.bin:$PATH"
say() { printf '\033[1m[bench-peers]\033[0m %s\n' "$*"; }

if ! command -v cmake >/dev/null; then
  say "installing Debian's cmake (ik-geo builds nlopt with it)"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  apt="$sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get"
  $apt install -y cmake || { $apt update && $apt install -y cmake; }
fi

say "native: Armature, rs-opw-kinematics and ik-geo (about 3 minutes to build the first time)"
(cd "$root/bench/peers" && cargo run --release --locked --quiet)

say "node: Armature's lean and full packages and closed-chain-ik (about a minute)"
if [ ! -f "$root/target/pkg-node/armature.js" ] || [ ! -f "$root/target/pkg-node-extras/armature.js" ]; then
  . "$root/scripts/setup.sh"
  "$root/scripts/build.sh" nodejs
fi
if [ ! -d "$root/bench/peers-js/node_modules/closed-chain-ik" ]; then
  (cd "$root/bench/peers-js" && npm ci --no-audit --no-fund)
fi
(cd "$root/bench/peers-js" && node closed-chain-ik.mjs)
