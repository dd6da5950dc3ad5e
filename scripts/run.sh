#!/usr/bin/env bash
# Builds wecopt and runs its main job. Installs what it needs first.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DWECOPT_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target wecopt
exec build/release/cli/wecopt serve "$@"
