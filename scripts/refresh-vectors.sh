#!/usr/bin/env bash
# Copies the reference vectors from the project's shared set (../shared/vectors beside the checkout)
# into tests/data/, which is what the tests read. Refuses to run if ../shared is absent: the copies in
# tests/data stay as they are. See tests/data/README.md.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
from="$root/../shared/vectors"
if [ ! -d "$from" ]; then
  echo "refresh-vectors: $from does not exist; tests/data is left as it is" >&2
  exit 1
fi
for f in robots.json rotations.json se3.json urdf.json; do
  cp "$from/$f" "$root/tests/data/$f"
done
cp "$from/README.md" "$root/tests/data/shared-README.md"
chmod u+w "$root"/tests/data/*
cd "$root/tests/data" && sha256sum robots.json rotations.json se3.json urdf.json
echo "copied into tests/data; update the sums in tests/data/README.md, run ./scripts/test.sh, commit"
