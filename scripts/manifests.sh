#!/usr/bin/env bash
# Regenerates every plugin's manifest (plugins/<name>/<name>.plugin.yaml) from the
# descriptors compiled into build/plugins/pelorus_<name>.so. The manifests are
# generated files: CTest's manifest.<name> checks fail when one is stale.
#   scripts/manifests.sh            # builds first if the host is missing
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${PELORUS_BIN:-build/bin/pelorus}
libdir=${PELORUS_PLUGIN_DIR:-build/plugins}
[ -x "$bin" ] || ./scripts/build.sh
n=0
for m in plugins/*/*.plugin.yaml; do
  name=$(basename "$(dirname "$m")")
  lib="$libdir/pelorus_$name.so"
  if [ ! -f "$lib" ]; then
    echo "manifests.sh: $lib not built (optional dependency missing?), $m left as is" >&2
    continue
  fi
  "$bin" plugins --manifest "$lib" > "$m.tmp" && mv "$m.tmp" "$m"
  n=$((n + 1))
done
echo "manifests.sh: regenerated $n manifests" >&2
