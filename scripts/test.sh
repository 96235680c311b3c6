#!/usr/bin/env bash
# Build everything and run every test (GoogleTest suites registered with CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh "$@"
ctest --test-dir "${PELORUS_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" --timeout 600
