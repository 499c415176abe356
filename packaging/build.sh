#!/usr/bin/env bash
# Installs the Debian packages (packaging/install-deps.sh) and builds Gyroprint into ./build.
# Extra arguments go to the CMake configure step (e.g. -DGYROPRINT_STRICT=ON).
# Compiled with Debian's hardening flags (packaging/hardening-flags.sh), so the tree tests/run.sh
# tests is also the one packaging/ci-package.sh packages.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/install-deps.sh"
# shellcheck source=hardening-flags.sh
. "$root/packaging/hardening-flags.sh"
build="${GYROPRINT_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${GYROPRINT_HARDENING_ARGS[@]}" "$@"
cmake --build "$build" --parallel "$(nproc)"
