#!/usr/bin/env bash
# End-to-end test of the Signal K plugin against a real signalk-server (CTest: signalk_e2e).
# Installs the server pinned in test/npm/package-lock.json with `npm ci` into
# $SIGNALK_NPM_DIR (once per lock file; later runs reuse it), then runs test/e2e.cjs.
# Exit 77 (skipped) only if node or npm is missing.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
: "${PELORUS_BIN:?}" "${PELORUS_SOURCE_DIR:?}" "${SIGNALK_NPM_DIR:?}"
for tool in node npm; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: '$tool' is not installed (Debian: apt-get install nodejs npm); the Signal K" \
         "end-to-end test needs it to run signalk-server" >&2
    exit 77
  fi
done
mkdir -p "$SIGNALK_NPM_DIR"
lock="$here/npm/package-lock.json"
stamp="$SIGNALK_NPM_DIR/installed.sha256"
want="$(sha256sum "$lock" | cut -d' ' -f1)"
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$want" || ! -d "$SIGNALK_NPM_DIR/node_modules/signalk-server" ]]; then
  echo "installing signalk-server (npm ci, $(node --version)) into $SIGNALK_NPM_DIR"
  cp "$here/npm/package.json" "$lock" "$SIGNALK_NPM_DIR/"
  start=$SECONDS
  # --ignore-scripts: no native builds (serial ports, ...); the server runs without them.
  (cd "$SIGNALK_NPM_DIR" && npm ci --prefer-offline --no-audit --no-fund --ignore-scripts --loglevel=error)
  echo "npm ci took $((SECONDS - start)) s"
  echo "$want" > "$stamp"
fi
exec node "$here/e2e.cjs"
