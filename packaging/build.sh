#!/usr/bin/env bash
# Installs the Debian packages (packaging/install-deps.sh) and builds Gyroprint into ./build.
# Extra arguments go to the CMake configure step (e.g. -DGYROPRINT_STRICT=ON).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/install-deps.sh"
build="${GYROPRINT_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" --parallel "$(nproc)"
