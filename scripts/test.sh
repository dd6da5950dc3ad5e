#!/usr/bin/env bash
# Builds wecopt and runs its whole test suite. Installs what it needs first.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${WECOPT_TEST_BUILD:-build/test}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${WECOPT_TEST_BUILD_TYPE:-Release} \
  -DWECOPT_SANITIZE=${WECOPT_SANITIZE:-OFF} >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"${WECOPT_TEST_JOBS:-2}" --timeout 900 "$@"
