#!/usr/bin/env bash
# Installs what is missing, builds the page's wasm package and serves www/ on localhost.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
. "$root/scripts/setup.sh"
"$root/scripts/build.sh" web
port="${PORT:-8080}"
echo
echo "Armature is at http://localhost:$port/  (Ctrl-C stops the server)"
exec node "$root/scripts/serve.mjs" "$root/www" "$port"
