#!/usr/bin/env bash
# Build everything and run every test (GoogleTest suites registered with CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh "$@"
# PELORUS_CTEST_ARGS: extra ctest arguments (the sanitizer step of .ci/run uses it).
# shellcheck disable=SC2086
ctest --test-dir "${PELORUS_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" --timeout 600 ${PELORUS_CTEST_ARGS:-}
